//! Measured BRDFs: MERL tables as a model like any other.
//!
//! * [`grid`]: the half/difference angles and the 90 × 90 × 180 bins of the MERL grid;
//! * [`merl`]: the `.binary` file format, read with every check and written back;
//! * [`tabulate`](mod@tabulate): any model sampled at the bin centres, as a MERL table;
//! * [`Measured`]: a table behind the [`Brdf`] trait, looked up in the bin (as MERL's reference
//!   reader does) or trilinearly interpolated between bin centres (the default), importance
//!   sampled through a [`TabulatedSampler`] built from the table on first use.
//!
//! The format and the conventions are described in `docs/merl-format.md`.

pub mod grid;
pub mod merl;
pub mod tabulate;

#[cfg(test)]
mod sampling_tests;
#[cfg(test)]
mod tests;

pub use grid::{Bin, MerlAngles};
pub use merl::{MerlError, MerlTable};
pub use tabulate::tabulate;

use crate::model::{Brdf, sample_towards};
use crate::sampling::Sample;
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy};
use crate::sampling::tabulated::{TableResolution, TabulatedSampler};
use glam::Vec3;
use grid::{PHI_D_BINS, THETA_D_BINS, THETA_H_BINS};
use std::sync::{Arc, OnceLock};

/// How [`Measured`] reads its table between bins.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// The value of the bin the angles fall in (`floor` of each bin coordinate), as MERL's
    /// `BRDFRead.cpp` looks it up.
    Nearest,
    /// Trilinear interpolation between the eight surrounding bin centres in the bin coordinates
    /// (`√θh`, `θd`, `φd`), `φd` wrapping around at `π`; exact at the centres.
    #[default]
    Trilinear,
}

/// A measured BRDF: a MERL table in sr⁻¹ (no cosine), isotropic, looked up by the half/difference
/// angles of `(L, V)`. Reciprocal by construction: the pair is put in a fixed order before the
/// lookup, so `f(L, V)` and `f(V, L)` are the same computation. An unmeasured bin reads as zero;
/// trilinear interpolation weighs only the measured neighbours (zero when none is).
///
/// Sampling: a [`TabulatedSampler`] of `mean(f) cos θ_L` over the RGB channels, at
/// [`SAMPLER_RESOLUTION`], as pbrt-v4's `PiecewiseConstant2D` inverts an environment map and as
/// measured BRDFs are sampled by tabulated inversion (Matusik et al. 2003); see
/// [`crate::sampling::tabulated`]. [`Brdf::pdf`] is that table's density per unit solid angle
/// (sr⁻¹), and a sample's weight is `f(L, V) cos θ_L / pdf` (through [`sample_towards`], so
/// `sample` and `pdf` agree exactly). The table is built on the first `sample` or `pdf` and shared
/// by every clone of the value (an `Arc<OnceLock>`); [`Measured::new`] starts a fresh one. A
/// table with no positive value anywhere (all zero or unmeasured, so `f ≡ 0`) has no sampler:
/// `sample` gives `None` and `pdf` zero, which still integrates to the probability of a sample.
#[derive(Clone, Debug)]
pub struct Measured {
    table: Arc<MerlTable>,
    interpolation: Interpolation,
    /// The sampler (`None` for a table without a positive value), built on first use.
    sampler: Arc<OnceLock<Option<TabulatedSampler>>>,
}

/// The resolution of [`Measured`]'s sampler: 32 view bins (2.8° of `θ_V` each) of 64 `θ_L` ×
/// 256 `φ_L − φ_V` cells (1.4° each), 524 288 cells, about 6 MB (a `f32` value and a `f64` CDF
/// entry per cell) beside the table's 17.5 MB.
///
/// Why not [`TableResolution::DEFAULT`] (16 × 64 × 64): a sharp lobe at a grazing view is narrow
/// in azimuth (its width in `L` across the plane of incidence is about `2 cos θ_V` times its width
/// in `θh`, against 2 times within it), so 64 `φ` cells of 5.6°, each sampled at 2 × 2 points,
/// miss it, and it falls into cells that hold only the 1 % floor (weights up to 10⁴ times their
/// mean). Relative variance `Var(w)/E(w)²` of one sample's weight `w` (mean over RGB), on tables
/// made by [`tabulate()`], against cosine sampling; 40 000 samples × 3 seeds per view, `φ_V = 0.4`,
/// averaged over the views of each range (0°–60°: 21 views, 60°–80°: 7, 80°–88°: 5), measured
/// with a throwaway program against the release library:
///
/// | material       | θ_V       | cosine | 16 × 64 × 64 | 16 × 64 × 256 | 32 × 64 × 256 |
/// |----------------|-----------|--------|--------------|---------------|---------------|
/// | Blinn n = 1000 | 0°–60°    | 104    | 0.44         | 0.28          | 0.094         |
/// |                | 60°–80°   | 709    | 2.9          | 0.43          | 0.20          |
/// |                | 80°–88°   | 6491   | 572          | 2.4           | 2.1           |
/// | GGX α = 0.05   | 0°–60°    | 55     | 0.21         | 0.13          | 0.048         |
/// |                | 60°–80°   | 464    | 1.4          | 0.23          | 0.12          |
/// |                | 80°–88°   | 5397   | 41           | 1.5           | 1.6           |
/// | GGX α = 0.02   | 0°–60°    | 344    | 1.6          | 0.93          | 0.29          |
/// |                | 60°–80°   | 2461   | 7.7          | 1.8           | 0.77          |
/// |                | 80°–88°   | 13333  | 297          | 15            | 20            |
///
/// So the default serves such lobes up to `θ_V ≈ 60°`, but near grazing its variance is 15 to 270
/// times that of 256 `φ` cells; 32 view bins (the lobe moves with `θ_V` inside a bin, whose centre
/// the table is built for) cut the variance about threefold below 80° (above, the two are equal
/// within the noise of these heavy-tailed estimates). Lobes sharper still (the mirror-like MERL
/// metals) would need finer cells than any uniform grid affordably gives.
///
/// Cost: 4 evaluations of `f` per cell, 2.1 M in all, built in 1.45 s (16 × 64 × 64: 0.21 s;
/// 16 × 64 × 256: 0.70 s): best of 3 builds over a GGX α = 0.05 table, `rustc -C opt-level=3`
/// against the release library, on a shared 2-core VM under load (another build running). The
/// evaluation of `f` dominates, about 0.7 µs each there, 0.45 µs of it the `f64`
/// half/difference angles.
pub const SAMPLER_RESOLUTION: TableResolution = TableResolution {
    view_bins: 32,
    theta_cells: 64,
    phi_cells: 256,
};

impl Measured {
    pub fn new(table: Arc<MerlTable>, interpolation: Interpolation) -> Self {
        Self {
            table,
            interpolation,
            sampler: Arc::default(),
        }
    }

    /// A measured BRDF from the bytes of a `.binary` file (see [`MerlTable::parse`]).
    pub fn from_bytes(bytes: &[u8], interpolation: Interpolation) -> Result<Self, MerlError> {
        Ok(Self::new(Arc::new(MerlTable::parse(bytes)?), interpolation))
    }

    pub fn table(&self) -> &Arc<MerlTable> {
        &self.table
    }

    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// The importance sampler ([`SAMPLER_RESOLUTION`], built on first use and shared by clones),
    /// or `None` when no bin holds a positive value.
    pub fn sampler(&self) -> Option<&TabulatedSampler> {
        self.sampler
            .get_or_init(|| {
                let reflects = self.table.values().iter().flatten().any(|&c| c > 0.0);
                reflects
                    .then(|| TabulatedSampler::build(SAMPLER_RESOLUTION, |l, v| mean(self.f(l, v))))
            })
            .as_ref()
    }

    /// `f` at these angles (sr⁻¹), by [`Self::interpolation`].
    pub fn eval_angles(&self, angles: MerlAngles) -> Vec3 {
        match self.interpolation {
            Interpolation::Nearest => {
                Vec3::from_array(self.table.get(angles.bin())).max(Vec3::ZERO)
            }
            Interpolation::Trilinear => self.trilinear(angles),
        }
    }

    /// Whether the bin that `(L, V)` falls in is measured in every channel (fits leave out the
    /// pairs where it is not).
    pub fn is_measured(&self, l: Vec3, v: Vec3) -> bool {
        MerlAngles::from_directions(l, v)
            .is_some_and(|a| self.table.get(a.bin()).iter().all(|&c| c >= 0.0))
    }

    fn trilinear(&self, angles: MerlAngles) -> Vec3 {
        let [u_h, u_d, u_p] = angles.bin_coordinates();
        // Two neighbours and the weight of the upper one along a clamped axis.
        let clamped = |u: f64, n: usize| {
            let t = (u - 0.5).clamp(0.0, (n - 1) as f64);
            let lower = (t.floor() as usize).min(n - 2);
            ([lower, lower + 1], t - lower as f64)
        };
        let (h, wh) = clamped(u_h, THETA_H_BINS);
        let (d, wd) = clamped(u_d, THETA_D_BINS);
        let t = u_p - 0.5;
        let lower = t.floor();
        let wp = t - lower;
        let lower = (lower as i64).rem_euclid(PHI_D_BINS as i64) as usize;
        let p = [lower, (lower + 1) % PHI_D_BINS];
        let mut sum = [0.0f64; 3];
        let mut weight = [0.0f64; 3];
        for (a, w_a) in [(0, 1.0 - wh), (1, wh)] {
            for (b, w_b) in [(0, 1.0 - wd), (1, wd)] {
                for (c, w_c) in [(0, 1.0 - wp), (1, wp)] {
                    let w = w_a * w_b * w_c;
                    let bin = Bin {
                        theta_h: h[a],
                        theta_d: d[b],
                        phi_d: p[c],
                    };
                    for (k, &value) in self.table.get(bin).iter().enumerate() {
                        if value >= 0.0 {
                            sum[k] += w * value as f64;
                            weight[k] += w;
                        }
                    }
                }
            }
        }
        let channel = |k: usize| {
            if weight[k] > 1e-9 {
                (sum[k] / weight[k]) as f32
            } else {
                0.0
            }
        };
        Vec3::new(channel(0), channel(1), channel(2))
    }
}

impl Brdf for Measured {
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let (l, v) = if l.to_array() <= v.to_array() {
            (l, v)
        } else {
            (v, l)
        };
        MerlAngles::from_directions(l, v).map_or(Vec3::ZERO, |a| self.eval_angles(a))
    }

    /// The tabulated sampler, as a plan (so the GPU renderer draws the same directions); a
    /// table that reflects nothing has no sampler and falls back to the cosine-weighted plan,
    /// although [`Brdf::sample_local`] and [`Brdf::pdf_local`] give nothing for it.
    fn sampling_plan(&self) -> SamplingPlan<'_> {
        self.sampler().map_or(SamplingPlan::DIFFUSE, |s| {
            SamplingPlan::only(SpecularStrategy::Tabulated(s))
        })
    }

    fn sample_local(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        sample_towards(self, v, self.sampler()?.sample(v, u))
    }

    fn pdf_local(&self, v: Vec3, l: Vec3) -> f32 {
        self.sampler().map_or(0.0, |s| s.pdf(v, l))
    }

    /// Pair by pair, as [`Brdf::pdf_local`] is overridden.
    fn pdf_columns(&self, pairs: &crate::columns::PairColumns, out: &mut [f32]) {
        crate::sampling::columns::pdf_by_pairs(self, pairs, out);
    }

    /// Pair by pair, as `pdf_columns`.
    fn pdf_rows(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [f32]) {
        crate::sampling::columns::pdf_rows_by_pairs(self, l, v, out);
    }

    /// Draw by draw: the table has no vectorised form.
    fn sample_columns(
        &self,
        draws: &crate::sampling::columns::DrawColumns,
        out: &mut crate::sampling::columns::SampleColumns,
    ) {
        crate::sampling::columns::sample_by_draws(self, draws, out);
    }

    /// Draw by draw, as `sample_columns`.
    fn sample_rows(
        &self,
        draws: crate::sampling::columns::DrawRows<'_>,
        out: crate::sampling::columns::SampleRows<'_>,
        _scratch: &mut crate::sampling::columns::SampleColumns,
    ) {
        crate::sampling::columns::sample_rows_by_draws(self, draws, out);
    }
}
