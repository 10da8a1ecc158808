//! A MERL table's own bins as the points a fit sums over: the values stored at the bin centres,
//! without interpolation (Ngan, Durand & Matusik 2005 fitted the MERL materials' measured values,
//! leaving out those beyond 80°).
//!
//! [`crate::grid`] samples a table at the centres of a regular `θi × θo × φo` grid, which reads
//! it by trilinear interpolation in `√θh` between bin centres: a peak a few bins wide comes out
//! wider than the data (a GGX α = 0.004 came back 3.9 % off, `docs/fitting.md`). Here the
//! points are the bin centres themselves, where [`brdfx_core::measured::tabulate()`] writes a model
//! and where the data were measured:
//!
//! * every `θh` bin (the 90 bins of the square-root scale, which resolve the specular peak:
//!   the first seven centres lie within 0.5° of the mirror direction);
//! * every `theta_d_stride`-th `θd` bin and every `phi_d_stride`-th `φd` bin, the middle bin of
//!   each group of that many (the strides are odd, so its centre is the group's). The value
//!   depends slowly on `θd` and `φd` (Fresnel, shadowing, the diffuse term; a lobe of `θh`
//!   alone does not depend on them at all), and the full table, 1 458 000 bins (909 696 of
//!   them measured and below the cut-off on a tabulated table), makes a fit 25 times as long.
//!   [`Bins::DEFAULT`] (5, 5: 5° of `θd` and of `φd`) keeps 58 320 bins, 36 436 of them below
//!   the cut-off, fewer points than the regular fitting grid's 43 740. On the sharp materials of
//!   the recovery tests (GGX α 0.004, `f416` n 20 000, Ward α 0.005, 1 % noise) every parameter
//!   came back within 0.26 % at strides 5 × 5, within 0.24 % at 3 × 9 (33 700 points), 0.08 % at
//!   3 × 5 (60 676), 0.42 % at 9 × 15 (6 770) and 0.04 % at 1 × 1, the whole table, in 23 to 26
//!   times the time of 5 × 5 (measured once, `cargo test -p brdfx-fit recovers_a_sharp` with
//!   the strides varied, 2026-12-21);
//! * a bin is left out when its centre puts `L` or `V` above the grazing cut-off (or below the
//!   horizon), or when it is unmeasured in a channel.
//!
//! **Weights.** A point stands for its group of bins. The metrics weigh a point by the measure
//! `dωi dωo` per unit incident azimuth, `sin θi sin θo Δθi Δθo Δφo` on the regular grid. In the
//! half/difference angles (Rusinkiewicz 1998) `dωi dωo = 4 cos θd dωh dωd`; integrated over
//! `φh` (isotropic data) and divided by `2π` (per unit azimuth), with the fold `φd ≡ φd + π`
//! (reciprocity: a bin holds both orders of the pair) counted twice, a group's measure is
//!
//! `M = 8 · (cos θh₀ − cos θh₁) · (sin² θd₁ − sin² θd₀)/2 · Δφd`,
//!
//! exact over the group (`θh₀, θh₁` the bin's edges, `θd₀, θd₁` the group's, `Δφd` its width).
//! A [`Pair`]'s `cell` is then `M / (sin θi sin θo)` at the centre, so that `sin θi sin θo cell
//! = M` for Ngan's and the relative metric, and Löw's metrics (which leave out `sin θo`) weigh
//! by `M / sin θo`. Over both hemispheres the `M` add up to `2π`, as the grid's cells do.
//!
//! The directions are the centre's pair ([`Bin::centre`], `φh = 0`) turned about the normal
//! so that `L` is at `φi = 0`, the grid's convention; an isotropic model gives the same value,
//! and an anisotropic one (the untied step of [`crate::fit_isotropic`]) sees half vectors at
//! every azimuth rather than along the tangent alone.

use crate::grid::{Pair, Reference};
use brdfx_core::glam::{Quat, Vec3};
use brdfx_core::measured::grid::{PHI_D_BINS, THETA_D_BINS, THETA_H_BINS};
use brdfx_core::measured::{Bin, MerlTable};
use rayon::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Which bins of the table a fit sums over (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bins {
    /// One `θd` bin in this many (odd, dividing 90).
    pub theta_d_stride: usize,
    /// One `φd` bin in this many (odd, dividing 180).
    pub phi_d_stride: usize,
    /// Bins whose centre has `θi` or `θo` above this angle (degrees) are left out.
    pub cutoff_degrees: f32,
}

impl Bins {
    /// Every `θh` bin, one `θd` bin in 5 and one `φd` bin in 5, below 80°.
    pub const DEFAULT: Bins = Bins {
        theta_d_stride: 5,
        phi_d_stride: 5,
        cutoff_degrees: crate::Grid::DEFAULT_CUTOFF_DEGREES,
    };

    /// These strides and cut-off, or an error naming the value out of range (strides odd and
    /// dividing 90 and 180, cut-off in [1°, 90°]).
    pub fn new(
        theta_d_stride: usize,
        phi_d_stride: usize,
        cutoff_degrees: f32,
    ) -> Result<Self, String> {
        let fits = |stride: usize, bins: usize| stride % 2 == 1 && bins.is_multiple_of(stride);
        if !fits(theta_d_stride, THETA_D_BINS) || !fits(phi_d_stride, PHI_D_BINS) {
            return Err(format!(
                "bin strides {theta_d_stride}x{phi_d_stride}: the θd stride must be odd and divide {THETA_D_BINS} (1, 3, 5, 9, 15, 45), the φd stride odd and divide {PHI_D_BINS} (1, 3, 5, 9, 15, 45)"
            ));
        }
        if !(1.0..=90.0).contains(&cutoff_degrees) {
            return Err(format!(
                "cut-off {cutoff_degrees}°: the grazing cut-off must be in [1, 90] degrees"
            ));
        }
        Ok(Self {
            theta_d_stride,
            phi_d_stride,
            cutoff_degrees,
        })
    }

    /// The bins kept before the cut-off and the horizon: `90 · (90 / θd stride) · (180 / φd
    /// stride)`.
    pub fn count(&self) -> usize {
        THETA_H_BINS * (THETA_D_BINS / self.theta_d_stride) * (PHI_D_BINS / self.phi_d_stride)
    }

    /// The `i`-th kept bin, `i < self.count()`, `φd` fastest, and its group's measure `M`.
    fn bin(&self, i: usize) -> (Bin, f64) {
        let (d_groups, p_groups) = (
            THETA_D_BINS / self.theta_d_stride,
            PHI_D_BINS / self.phi_d_stride,
        );
        let (h, d, p) = (
            i / (d_groups * p_groups),
            (i / p_groups) % d_groups,
            i % p_groups,
        );
        let bin = Bin {
            theta_h: h,
            theta_d: d * self.theta_d_stride + self.theta_d_stride / 2,
            phi_d: p * self.phi_d_stride + self.phi_d_stride / 2,
        };
        let theta_h_edge = |u: usize| {
            let s = u as f64 / THETA_H_BINS as f64;
            s * s * FRAC_PI_2
        };
        let theta_d_edge = |u: usize| u as f64 / THETA_D_BINS as f64 * FRAC_PI_2;
        let sin_squared = |t: f64| t.sin().powi(2);
        let (d0, d1) = (
            theta_d_edge(d * self.theta_d_stride),
            theta_d_edge((d + 1) * self.theta_d_stride),
        );
        let measure = 8.0
            * (theta_h_edge(h).cos() - theta_h_edge(h + 1).cos())
            * 0.5
            * (sin_squared(d1) - sin_squared(d0))
            * (self.phi_d_stride as f64 * PI / PHI_D_BINS as f64);
        (bin, measure)
    }

    /// The kept bins' points below the cut-off and above the horizon (measured or not), with
    /// the bins they read.
    pub fn pairs(&self) -> Vec<(Pair, Bin)> {
        let cutoff = self.cutoff_degrees.to_radians().cos();
        (0..self.count())
            .into_par_iter()
            .filter_map(|i| {
                let (bin, measure) = self.bin(i);
                let (l, v) = bin.centre().to_directions();
                if l.z <= 0.0 || v.z <= 0.0 || l.z < cutoff || v.z < cutoff {
                    return None;
                }
                // Turned about the normal so that L lies at φi = 0.
                let turn = Quat::from_rotation_z(-l.y.atan2(l.x));
                let (l, v) = (turn * l, turn * v);
                let (sin_i, sin_o) = (l.x.hypot(l.y), v.x.hypot(v.y));
                Some((
                    Pair {
                        l,
                        v,
                        cos_i: l.z,
                        sin_i,
                        sin_o,
                        cell: (measure / (f64::from(sin_i) * f64::from(sin_o))) as f32,
                    },
                    bin,
                ))
            })
            .collect()
    }
}

impl Reference {
    /// `table`'s values at the bins `bins` keeps, where measured in every channel, or an error
    /// when none is.
    pub fn bins(table: &MerlTable, bins: &Bins) -> Result<Self, String> {
        let (pairs, values): (Vec<Pair>, Vec<Vec3>) = bins
            .pairs()
            .into_iter()
            .filter_map(|(pair, bin)| {
                let rgb = table.get(bin);
                rgb.iter()
                    .all(|&c| c >= 0.0)
                    .then(|| (pair, Vec3::from_array(rgb)))
            })
            .unzip();
        if pairs.is_empty() {
            return Err("the data have no measured bin below the cut-off".to_string());
        }
        Ok(Self::new(pairs, values))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::measured::{MerlAngles, tabulate};
    use brdfx_core::models::lookup;

    #[test]
    fn the_measures_cover_the_two_hemispheres() {
        // Σ M over the pairs with both directions above the horizon → ∫∫ dωi dωo / 2π = 2π;
        // the pairs' own sin θi sin θo cell give the same sum.
        // Groups cut by the horizon count whole or not at all: an error of a group's size (the
        // sums are 2π · (1 + 1.5·10⁻⁴), 2π · (1 − 6.4·10⁻⁴) and 2π · (1 − 4.9·10⁻³)).
        for (stride, tolerance) in [
            ((1, 1), 2e-4),
            ((3, 5), 1e-3),
            ((5, 5), 1e-3),
            ((9, 15), 6e-3),
        ] {
            let bins = Bins::new(stride.0, stride.1, 90.0).unwrap();
            let total: f64 = bins
                .pairs()
                .iter()
                .map(|(p, _)| f64::from(p.sin_i) * f64::from(p.sin_o) * f64::from(p.cell))
                .sum();
            assert!(
                (total - 2.0 * PI).abs() < tolerance * 2.0 * PI,
                "{stride:?}: {total}"
            );
        }
    }

    #[test]
    fn a_group_is_centred_on_its_middle_bin() {
        let bins = Bins::DEFAULT;
        assert_eq!(bins.count(), 90 * 18 * 36);
        let (first, _) = bins.bin(0);
        assert_eq!((first.theta_h, first.theta_d, first.phi_d), (0, 2, 2));
        let (last, _) = bins.bin(bins.count() - 1);
        assert_eq!((last.theta_h, last.theta_d, last.phi_d), (89, 87, 177));
        let (bin, _) = Bins::new(3, 9, 80.0).unwrap().bin(90 * 20 + 20 + 1);
        assert_eq!((bin.theta_h, bin.theta_d, bin.phi_d), (3, 4, 13));
    }

    #[test]
    fn points_read_the_bins_they_fall_in_and_respect_the_cut_off() {
        let cutoff = 80f32.to_radians().cos();
        for (pair, bin) in Bins::DEFAULT.pairs() {
            assert!(pair.l.z >= cutoff && pair.v.z >= cutoff);
            assert!(pair.l.y.abs() < 1e-6 && pair.l.x >= 0.0, "{:?}", pair.l);
            let angles = MerlAngles::from_directions(pair.l, pair.v).unwrap();
            assert_eq!(angles.bin(), bin, "{pair:?}");
        }
    }

    #[test]
    fn the_reference_holds_the_tabulated_values() {
        let model = lookup("ggx").unwrap().default_model();
        let table = tabulate(model.as_ref());
        let reference = Reference::bins(&table, &Bins::DEFAULT).unwrap();
        // Every bin kept is above the horizon, so measured in a tabulated table.
        assert_eq!(reference.len(), Bins::DEFAULT.pairs().len());
        for (pair, g) in reference.pairs().iter().zip(reference.values()).step_by(97) {
            let f = model.f(pair.l, pair.v);
            assert!(
                (f - *g).abs().max_element() <= 1e-4 * g.max_element(),
                "{f} {g}"
            );
        }
    }
}
