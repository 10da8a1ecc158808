//! The error metrics, each a weighted sum of squares over the grid of [`crate::grid`], summed over
//! the three channels, reported as `E = √(Σ r²)` with one residual `r` per pair and channel
//! (`f` the model, `g` the data, both in sr⁻¹; cells `Δ = Δθi Δθo Δφo` in radians³):
//!
//! | metric | residual `r` | unit of `E` | source |
//! |---|---|---|---|
//! | [`Metric::Ngan`] | `(f − g) cos θi · √(sin θi sin θo Δ)` | sr⁻¹ | Ngan, Durand & Matusik 2005 |
//! | [`Metric::LowL2`] | `(f − g) cos θi · √(sin θi Δ)` | sr⁻¹ | Löw et al. 2012 (L2) |
//! | [`Metric::LowLog`] | `(ln(1 + f cos θi) − ln(1 + g cos θi)) · √(sin θi Δ)` | none | Löw et al. 2012 (log) |
//! | [`Metric::Relative`] | `(f − g)/max(g, 10⁻³) · √(sin θi sin θo Δ / W)` | none (a fraction) | relative error as in the paper's Fig. 6, `docs/paper.md` §5 |
//!
//! `W = 3 Σ sin θi sin θo Δ` over the grid, so the relative metric is the solid-angle-weighted RMS
//! of the relative error. `E²` of Ngan's metric is the Riemann sum of
//! `∫∫ ((f − g) cos θi)² dωi dωo` per unit incident azimuth. Löw's metrics weigh by the incident
//! solid angle only, as the issue that specified them writes them. The floor `10⁻³ sr⁻¹` keeps the
//! relative error finite where the data are zero.

use crate::grid::{Pair, Reference};
use brdfx_core::Brdf;
use brdfx_core::columns::{PairColumns, RgbColumns};
use brdfx_core::glam::Vec3;
use rayon::prelude::*;

/// One of the error metrics (see the module documentation for the formulas).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Metric {
    Ngan,
    LowL2,
    LowLog,
    Relative,
}

/// The floor of the denominator of the relative metric, sr⁻¹.
pub const RELATIVE_FLOOR: f32 = 1e-3;

/// Pairs per parallel chunk.
const CHUNK: usize = 2048;

impl Metric {
    pub const ALL: [Metric; 4] = [
        Metric::Ngan,
        Metric::LowL2,
        Metric::LowLog,
        Metric::Relative,
    ];

    /// The name on the command line and in tables.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Ngan => "ngan",
            Metric::LowL2 => "low-l2",
            Metric::LowLog => "low-log",
            Metric::Relative => "relative",
        }
    }

    /// The metric called `name`, or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|m| m.name()).collect();
                format!("unknown metric '{name}' (known: {})", names.join(", "))
            })
    }

    /// The residual of one channel at one pair; `relative_weight` is `1/W`.
    #[inline]
    fn residual(self, f: f32, g: f32, pair: &Pair, relative_weight: f32) -> f64 {
        let r = match self {
            Metric::Ngan => (f - g) * pair.cos_i * (pair.sin_i * pair.sin_o * pair.cell).sqrt(),
            Metric::LowL2 => (f - g) * pair.cos_i * (pair.sin_i * pair.cell).sqrt(),
            Metric::LowLog => {
                ((f * pair.cos_i).ln_1p() - (g * pair.cos_i).ln_1p())
                    * (pair.sin_i * pair.cell).sqrt()
            }
            Metric::Relative => {
                (f - g) / g.max(RELATIVE_FLOOR)
                    * (pair.sin_i * pair.sin_o * pair.cell * relative_weight).sqrt()
            }
        };
        r as f64
    }
}

/// `model`'s values at `pairs` (sr⁻¹), by its vectorised structure-of-arrays path
/// ([`Brdf::f_columns`], `f`'s values).
fn values_at(model: &dyn Brdf, pairs: &[Pair]) -> RgbColumns {
    let columns: PairColumns = pairs.iter().map(|p| (p.l, p.v)).collect();
    let mut values = RgbColumns::zeros(pairs.len());
    model.f_columns(&columns, &mut values);
    values
}

impl Reference {
    /// `1/W` of the relative metric.
    fn relative_weight(&self) -> f32 {
        let total: f64 = self
            .pairs
            .iter()
            .map(|p| (p.sin_i * p.sin_o * p.cell) as f64)
            .sum();
        (1.0 / (3.0 * total)) as f32
    }

    /// The residuals of `model` under `metric`, three per pair (R, G, B), into `out`
    /// (`3 · self.len()` long).
    pub fn residuals(&self, model: &dyn Brdf, metric: Metric, out: &mut [f64]) {
        let relative_weight = self.relative_weight();
        out.par_chunks_mut(3 * CHUNK)
            .zip(
                self.pairs
                    .par_chunks(CHUNK)
                    .zip(self.values.par_chunks(CHUNK)),
            )
            .for_each(|(out, (pairs, values))| {
                let fs = values_at(model, pairs);
                for (i, ((r, pair), g)) in
                    out.chunks_exact_mut(3).zip(pairs).zip(values).enumerate()
                {
                    let f = fs.get(i);
                    for k in 0..3 {
                        r[k] = metric.residual(f[k], g[k], pair, relative_weight);
                    }
                }
            });
    }

    /// `model`'s error under every metric, in one pass over the grid.
    pub fn errors(&self, model: &dyn Brdf) -> Errors {
        let relative_weight = self.relative_weight();
        let sums = self
            .pairs
            .par_chunks(CHUNK)
            .zip(self.values.par_chunks(CHUNK))
            .map(|(pairs, values)| {
                let mut sums = [0.0f64; 4];
                let fs = values_at(model, pairs);
                for (i, (pair, g)) in pairs.iter().zip(values).enumerate() {
                    let f: Vec3 = fs.get(i);
                    for (sum, metric) in sums.iter_mut().zip(Metric::ALL) {
                        for k in 0..3 {
                            *sum += metric.residual(f[k], g[k], pair, relative_weight).powi(2);
                        }
                    }
                }
                sums
            })
            .reduce(
                || [0.0; 4],
                |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]],
            );
        Errors(sums.map(f64::sqrt))
    }
}

/// A model's error `E` under each metric, in the order of [`Metric::ALL`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors(pub [f64; 4]);

impl Errors {
    pub fn get(&self, metric: Metric) -> f64 {
        self.0[Metric::ALL.iter().position(|&m| m == metric).unwrap()]
    }
}
