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

/// Grid points per [`MetricColumns`], the unit of parallel work.
pub(crate) const CHUNK: usize = 2048;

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
}

/// Up to [`CHUNK`] grid points of a [`Reference`] in the columns the metrics' loops read: the
/// directions, the data, and every factor of the residuals that does not depend on the model,
/// computed once when the reference is made. A residual is then one subtraction and one
/// multiplication (a logarithm more for [`Metric::LowLog`]), in a loop the compiler vectorises.
#[derive(Clone, Debug)]
pub(crate) struct MetricColumns {
    pairs: PairColumns,
    /// `g`, per channel.
    data: [Vec<f32>; 3],
    cos_i: Vec<f32>,
    /// `cos θi · √(sin θi sin θo Δ)`.
    ngan: Vec<f32>,
    /// `cos θi · √(sin θi Δ)`.
    low_l2: Vec<f32>,
    /// `√(sin θi Δ)`.
    low_log: Vec<f32>,
    /// `ln(1 + g cos θi)`, per channel.
    log_data: [Vec<f32>; 3],
    /// `√(sin θi sin θo Δ / W) / max(g, 10⁻³)`, per channel.
    relative: [Vec<f32>; 3],
}

impl MetricColumns {
    /// The columns of `pairs` and their data `values`; `relative_weight` is `1/W`.
    pub(crate) fn new(pairs: &[Pair], values: &[Vec3], relative_weight: f32) -> Self {
        let channel = |f: &dyn Fn(&Pair, f32) -> f32| -> [Vec<f32>; 3] {
            std::array::from_fn(|k| pairs.iter().zip(values).map(|(p, g)| f(p, g[k])).collect())
        };
        let column = |f: &dyn Fn(&Pair) -> f32| -> Vec<f32> { pairs.iter().map(f).collect() };
        Self {
            pairs: pairs.iter().map(|p| (p.l, p.v)).collect(),
            data: channel(&|_, g| g),
            cos_i: column(&|p| p.cos_i),
            ngan: column(&|p| p.cos_i * (p.sin_i * p.sin_o * p.cell).sqrt()),
            low_l2: column(&|p| p.cos_i * (p.sin_i * p.cell).sqrt()),
            low_log: column(&|p| (p.sin_i * p.cell).sqrt()),
            log_data: channel(&|p, g| (g * p.cos_i).ln_1p()),
            relative: channel(&|p, g| {
                (p.sin_i * p.sin_o * p.cell * relative_weight).sqrt() / g.max(RELATIVE_FLOOR)
            }),
        }
    }

    /// `model`'s values at these points (sr⁻¹), by its vectorised structure-of-arrays path
    /// ([`Brdf::f_columns`], `f`'s values).
    fn model_values(&self, model: &dyn Brdf) -> RgbColumns {
        let mut values = RgbColumns::zeros(self.len());
        model.f_columns(&self.pairs, &mut values);
        values
    }

    /// The number of points.
    pub(crate) fn len(&self) -> usize {
        self.cos_i.len()
    }

    /// The residuals of `model` under `metric` at these points, three per point (R, G, B), into
    /// `out` (`3 · self.len()` long).
    pub(crate) fn residuals(&self, model: &dyn Brdf, metric: Metric, out: &mut [f64]) {
        let fs = self.model_values(model);
        for (k, f) in fs.rgb.iter().enumerate() {
            self.channel_residuals(metric, k, f, |i, r| out[3 * i + k] = r as f64);
        }
    }

    /// `put(i, r)` for the residual `r` of channel `k` at point `i` under `metric`, where the
    /// model's values of that channel are `f`.
    #[inline(always)]
    fn channel_residuals(
        &self,
        metric: Metric,
        k: usize,
        f: &[f32],
        mut put: impl FnMut(usize, f32),
    ) {
        let g = &self.data[k];
        match metric {
            Metric::Ngan => weighted_differences(f, g, &self.ngan, put),
            Metric::LowL2 => weighted_differences(f, g, &self.low_l2, put),
            Metric::Relative => weighted_differences(f, g, &self.relative[k], put),
            Metric::LowLog => {
                let points = f
                    .iter()
                    .zip(&self.cos_i)
                    .zip(&self.log_data[k])
                    .zip(&self.low_log);
                for (i, (((&f, &cos_i), &log_g), &w)) in points.enumerate() {
                    put(i, ((f * cos_i).ln_1p() - log_g) * w);
                }
            }
        }
    }
}

/// `put(i, (f_i − g_i) · w_i)` for every `i` the three hold.
#[inline(always)]
fn weighted_differences(f: &[f32], g: &[f32], w: &[f32], mut put: impl FnMut(usize, f32)) {
    for (i, ((&f, &g), &w)) in f.iter().zip(g).zip(w).enumerate() {
        put(i, (f - g) * w);
    }
}

impl Reference {
    /// The residuals of `model` under `metric`, three per pair (R, G, B), into `out`
    /// (`3 · self.len()` long).
    pub fn residuals(&self, model: &dyn Brdf, metric: Metric, out: &mut [f64]) {
        out.par_chunks_mut(3 * CHUNK)
            .zip(self.columns().par_iter())
            .for_each(|(out, columns)| columns.residuals(model, metric, out));
    }

    /// `model`'s error under every metric, in one pass over the grid; the chunks' sums are
    /// added in the grid's order, so the result does not depend on the scheduling.
    pub fn errors(&self, model: &dyn Brdf) -> Errors {
        let chunks: Vec<[f64; 4]> = self
            .columns()
            .par_iter()
            .map(|columns| columns.squared_sums(model))
            .collect();
        Errors::from_squared_sums(add_in_order([0.0; 4], &chunks))
    }
}

impl MetricColumns {
    /// `Σ r²` of `model` over these points under each metric, in the order of [`Metric::ALL`].
    pub(crate) fn squared_sums(&self, model: &dyn Brdf) -> [f64; 4] {
        let fs = self.model_values(model);
        Metric::ALL.map(|metric| {
            let mut sum = 0.0f64;
            for (k, f) in fs.rgb.iter().enumerate() {
                self.channel_residuals(metric, k, f, |_, r| sum += (r as f64).powi(2));
            }
            sum
        })
    }
}

/// `sums` added to `start` one after another, in order (so that sums added in pieces, each
/// piece's start the last one's result, give the whole's bits).
pub(crate) fn add_in_order(start: [f64; 4], sums: &[[f64; 4]]) -> [f64; 4] {
    sums.iter()
        .fold(start, |a, b| std::array::from_fn(|k| a[k] + b[k]))
}

/// A model's error `E` under each metric, in the order of [`Metric::ALL`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors(pub [f64; 4]);

impl Errors {
    /// The errors `E = √(Σ r²)` of the sums of squares, in the order of [`Metric::ALL`].
    pub(crate) fn from_squared_sums(sums: [f64; 4]) -> Self {
        Errors(sums.map(f64::sqrt))
    }

    pub fn get(&self, metric: Metric) -> f64 {
        self.0[Metric::ALL.iter().position(|&m| m == metric).unwrap()]
    }
}
