//! Measured BRDFs: MERL tables as a model like any other.
//!
//! * [`grid`]: the half/difference angles and the 90 × 90 × 180 bins of the MERL grid;
//! * [`merl`]: the `.binary` file format, read with every check and written back;
//! * [`tabulate`](mod@tabulate): any model sampled at the bin centres, as a MERL table;
//! * [`Measured`]: a table behind the [`Brdf`] trait, looked up in the bin (as MERL's reference
//!   reader does) or trilinearly interpolated between bin centres (the default).
//!
//! The format and the conventions are described in `docs/merl-format.md`.

pub mod grid;
pub mod merl;
pub mod tabulate;

#[cfg(test)]
mod tests;

pub use grid::{Bin, MerlAngles};
pub use merl::{MerlError, MerlTable};
pub use tabulate::tabulate;

use crate::model::Brdf;
use glam::Vec3;
use grid::{PHI_D_BINS, THETA_D_BINS, THETA_H_BINS};
use std::sync::Arc;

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
/// trilinear interpolation weighs only the measured neighbours (zero when none is). Sampling is
/// the default cosine-weighted one.
#[derive(Clone, Debug)]
pub struct Measured {
    table: Arc<MerlTable>,
    interpolation: Interpolation,
}

impl Measured {
    pub fn new(table: Arc<MerlTable>, interpolation: Interpolation) -> Self {
        Self {
            table,
            interpolation,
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
}
