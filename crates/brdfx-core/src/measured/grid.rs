//! The MERL grid: Rusinkiewicz's half/difference angles `(θh, θd, φd)` and the 90 × 90 × 180
//! bins they fall in (W. Matusik, H. Pfister, M. Brand, L. McMillan, "A Data-Driven Reflectance
//! Model", SIGGRAPH 2003; the layout is described in `docs/merl-format.md`).
//!
//! * `θh ∈ [0, π/2]` is binned on a square-root scale, `u = √(θh / (π/2)) · 90`, so bins crowd
//!   near the specular peak;
//! * `θd ∈ [0, π/2]` linearly, `u = θd / (π/2) · 90`;
//! * `φd` is folded to `[0, π)` (`φd ≡ φd + π` by reciprocity) and binned linearly,
//!   `u = φd / π · 180`.
//!
//! Bin `i` of an axis covers `u ∈ [i, i + 1)`; its **centre** is `u = i + ½`, where
//! [`tabulate`](fn@crate::measured::tabulate::tabulate) samples a model and where trilinear interpolation reproduces the
//! stored value. `φh` is ignored: the data are isotropic.
//!
//! The angles are computed in `f64` here (unlike [`crate::geometry::HalfDiffAngles`], which is
//! `f32`): the first `θh` bins are 0.011° wide, finer than `acos` of an `f32` resolves.

use glam::{DVec3, Vec3};
use std::f64::consts::{FRAC_PI_2, PI};

/// Bins along `θh`.
pub const THETA_H_BINS: usize = 90;
/// Bins along `θd`.
pub const THETA_D_BINS: usize = 90;
/// Bins along `φd` (over `[0, π)`).
pub const PHI_D_BINS: usize = 180;
/// Bins in the whole table, `90 · 90 · 180 = 1 458 000`.
pub const BIN_COUNT: usize = THETA_H_BINS * THETA_D_BINS * PHI_D_BINS;

/// Half/difference angles in radians (Rusinkiewicz 1998), `φd` folded to `[0, π)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MerlAngles {
    pub theta_h: f64,
    pub theta_d: f64,
    pub phi_d: f64,
}

/// `v` rotated by `angle` about `+Z`.
fn rotate_z(v: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    DVec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// `v` rotated by `angle` about `+Y`.
fn rotate_y(v: DVec3, angle: f64) -> DVec3 {
    let (s, c) = angle.sin_cos();
    DVec3::new(c * v.x + s * v.z, v.y, -s * v.x + c * v.z)
}

/// Polar angle (accurate near 0, unlike `acos`) and azimuth of a unit vector.
fn polar(d: DVec3) -> (f64, f64) {
    (d.x.hypot(d.y).atan2(d.z), d.y.atan2(d.x))
}

/// `φ` folded into `[0, π)`.
fn fold_phi(phi: f64) -> f64 {
    let folded = phi.rem_euclid(PI);
    if folded >= PI { 0.0 } else { folded }
}

impl MerlAngles {
    /// The angles of the pair `(L, V)`; `None` when either is zero or not finite, or `L = −V`.
    pub fn from_directions(l: Vec3, v: Vec3) -> Option<Self> {
        let l = l.as_dvec3().try_normalize()?;
        let v = v.as_dvec3().try_normalize()?;
        let h = (l + v).try_normalize()?;
        let (theta_h, phi_h) = polar(h);
        // d = Rot_y(−θh) · Rot_z(−φh) · L: L in the frame whose pole is H.
        let d = rotate_y(rotate_z(l, -phi_h), -theta_h);
        let (theta_d, phi_d) = polar(d);
        Some(Self {
            theta_h,
            theta_d,
            phi_d: fold_phi(phi_d),
        })
    }

    /// A pair `(L, V)` with these angles and `φh = 0` (the inverse of
    /// [`Self::from_directions`] up to the fold of `φd` and the ignored `φh`).
    pub fn to_directions(self) -> (Vec3, Vec3) {
        let (st, ct) = self.theta_d.sin_cos();
        let (sp, cp) = self.phi_d.sin_cos();
        let d = DVec3::new(st * cp, st * sp, ct);
        let l = rotate_y(d, self.theta_h);
        let h = DVec3::new(self.theta_h.sin(), 0.0, self.theta_h.cos());
        let v = 2.0 * l.dot(h) * h - l;
        (l.as_vec3(), v.as_vec3())
    }

    /// The continuous bin coordinates `(u_h, u_d, u_φ)`: bin `i` covers `[i, i + 1)`.
    pub fn bin_coordinates(self) -> [f64; 3] {
        [
            (self.theta_h.max(0.0) / FRAC_PI_2).sqrt() * THETA_H_BINS as f64,
            self.theta_d.max(0.0) / FRAC_PI_2 * THETA_D_BINS as f64,
            self.phi_d / PI * PHI_D_BINS as f64,
        ]
    }

    /// The bin the angles fall in, clamped to the table, as MERL's reference reader finds it
    /// (`floor` of each coordinate).
    pub fn bin(self) -> Bin {
        let [h, d, p] = self.bin_coordinates();
        let index = |u: f64, n: usize| (u.floor().max(0.0) as usize).min(n - 1);
        Bin {
            theta_h: index(h, THETA_H_BINS),
            theta_d: index(d, THETA_D_BINS),
            phi_d: index(p, PHI_D_BINS),
        }
    }
}

/// One bin of the table, by its three indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bin {
    pub theta_h: usize,
    pub theta_d: usize,
    pub phi_d: usize,
}

impl Bin {
    /// The position in a channel's array: `φd` is the fastest index, `θh` the slowest.
    pub fn index(self) -> usize {
        self.phi_d + PHI_D_BINS * (self.theta_d + THETA_D_BINS * self.theta_h)
    }

    /// The bin at a position in a channel's array (the inverse of [`Self::index`]).
    pub fn from_index(index: usize) -> Self {
        Self {
            theta_h: index / (PHI_D_BINS * THETA_D_BINS),
            theta_d: (index / PHI_D_BINS) % THETA_D_BINS,
            phi_d: index % PHI_D_BINS,
        }
    }

    /// The angles at the bin's centre (each coordinate at `i + ½`).
    pub fn centre(self) -> MerlAngles {
        let u_h = (self.theta_h as f64 + 0.5) / THETA_H_BINS as f64;
        MerlAngles {
            theta_h: u_h * u_h * FRAC_PI_2,
            theta_d: (self.theta_d as f64 + 0.5) / THETA_D_BINS as f64 * FRAC_PI_2,
            phi_d: (self.phi_d as f64 + 0.5) / PHI_D_BINS as f64 * PI,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{HalfDiffAngles, direction_from_spherical};
    use proptest::prelude::*;
    use proptest::test_runner::TestCaseError;

    #[test]
    fn index_follows_the_reference_layout() {
        // idx = iφd + 180 (iθd + 90 iθh), as in MERL's BRDFRead.cpp.
        let bin = Bin {
            theta_h: 2,
            theta_d: 3,
            phi_d: 5,
        };
        assert_eq!(bin.index(), 5 + 180 * (3 + 90 * 2));
        assert_eq!(Bin::from_index(bin.index()), bin);
        assert_eq!(
            Bin::from_index(BIN_COUNT - 1),
            Bin {
                theta_h: 89,
                theta_d: 89,
                phi_d: 179
            }
        );
    }

    #[test]
    fn theta_h_bins_follow_the_square_root_scale() {
        // Bin i starts at θh = (i/90)² · 90° (libbsdf's setHalfTheta): bin 9 at 0.9°, bin 10 at
        // 1.11°.
        let at = |theta_h_degrees: f64| {
            MerlAngles {
                theta_h: theta_h_degrees.to_radians(),
                theta_d: 0.1,
                phi_d: 0.1,
            }
            .bin()
            .theta_h
        };
        assert_eq!(at(0.0), 0);
        assert_eq!(at(0.89), 8);
        assert_eq!(at(0.91), 9);
        assert_eq!(at(1.0), 9);
        assert_eq!(at(1.12), 10);
        assert_eq!(at(89.99), 89);
        assert_eq!(at(90.0), 89, "the end is clamped into the last bin");
    }

    #[test]
    fn centres_fall_in_their_own_bins() {
        for index in (0..BIN_COUNT).step_by(997) {
            let bin = Bin::from_index(index);
            assert_eq!(bin.centre().bin(), bin);
        }
    }

    #[test]
    fn phi_d_is_folded() {
        let a = MerlAngles::from_directions(
            direction_from_spherical(0.4, 0.0),
            direction_from_spherical(0.9, 2.0),
        )
        .unwrap();
        assert!((0.0..PI).contains(&a.phi_d));
        assert_eq!(fold_phi(-0.25), PI - 0.25);
        assert_eq!(fold_phi(PI), 0.0);
    }

    /// How far f32 rounding of the directions (~6e-8 per component) can move φd: φd is measured
    /// from φh = atan2(h.y, h.x), and `H = (L + V)/|L + V|` moves by about 6e-8 / |L + V| =
    /// 6e-8 / (2 cos θd), which turns φh by that over sin θh; and d's own azimuth moves by about
    /// 6e-8 / sin θd. Both blow up at the edges (θh → 0, θd → 0, θd → π/2); the factor 2e-7
    /// covers a few roundings.
    fn phi_d_conditioning(theta_h: f64, theta_d: f64) -> f64 {
        2e-7 / (theta_h.sin() * theta_d.cos()) + 2e-7 / theta_d.sin()
    }

    /// The checks of `agrees_with_the_f32_geometry` at one pair, with φd's tolerance widened by
    /// [`phi_d_conditioning`].
    fn agrees_with_f32(l: Vec3, v: Vec3) -> Result<(), TestCaseError> {
        let a = MerlAngles::from_directions(l, v).unwrap();
        let b = HalfDiffAngles::from_directions(l, v).unwrap();
        prop_assert!((a.theta_h - b.theta_h as f64).abs() < 2e-3);
        prop_assert!((a.theta_d - b.theta_d as f64).abs() < 2e-3);
        let dphi = (a.phi_d - fold_phi(b.phi_d as f64)).abs();
        let tolerance = 2e-3 + phi_d_conditioning(a.theta_h, a.theta_d);
        prop_assert!(
            dphi < tolerance || (PI - dphi) < tolerance,
            "{} {}",
            a.phi_d,
            b.phi_d
        );
        Ok(())
    }

    /// The checks of `round_trips_through_directions` at one set of angles. φd is undefined
    /// at θd = 0 and ill-conditioned at the edges of [`phi_d_conditioning`] (a case proptest
    /// found: θh = 1.4e-5 moved φd by 7e-4).
    fn round_trips(th: f64, td: f64, pd: f64) -> Result<(), TestCaseError> {
        let a = MerlAngles {
            theta_h: th,
            theta_d: td,
            phi_d: pd,
        };
        let (l, v) = a.to_directions();
        let b = MerlAngles::from_directions(l, v).unwrap();
        prop_assert!((a.theta_h - b.theta_h).abs() < 1e-5, "{a:?} {b:?}");
        prop_assert!((a.theta_d - b.theta_d).abs() < 1e-5, "{a:?} {b:?}");
        let dphi = (a.phi_d - b.phi_d).abs();
        let tolerance = 1e-4 + phi_d_conditioning(th, td);
        prop_assert!(
            td < 1e-2 || dphi < tolerance || (PI - dphi) < tolerance,
            "{a:?} {b:?}"
        );
        Ok(())
    }

    /// The edges the random draws almost never reach: θh and θd at and near 0 (mirror pairs,
    /// `L = V`), φd at the fold (0 and π, in the plane of incidence) and θ near the horizon.
    #[test]
    fn angle_properties_hold_at_the_ill_conditioned_edges() {
        let small = [0.0, 1e-9, 1e-7, 1e-5, 1e-3];
        for th in small.into_iter().chain([0.5, 1.5]) {
            for td in small.into_iter().chain([0.5, 1.5]) {
                for pd in [0.0, 1e-9, 1e-4, FRAC_PI_2, PI - 1e-4, PI - 1e-9] {
                    round_trips(th, td, pd).unwrap();
                }
            }
        }
        let d = direction_from_spherical;
        for theta in [0.05f32, 0.7, 1.5] {
            for tiny in [0.0f32, 1e-6, 1e-4] {
                for phi in [0.0f32, 0.3, -3.1] {
                    let l = d(theta, phi);
                    for v in [
                        // θh → 0: V mirrors L about the normal, up to `tiny`.
                        d(theta + tiny, phi + PI as f32),
                        // θd → 0: V = L up to `tiny`.
                        d(theta + tiny, phi),
                        // In the plane of incidence, on one side: φd at the fold.
                        d(0.5 * theta + tiny, phi),
                    ] {
                        agrees_with_f32(l, v)
                            .unwrap_or_else(|e| panic!("θ {theta} φ {phi} +{tiny}: {e}"));
                    }
                }
            }
        }
    }

    proptest! {
        #[test]
        fn agrees_with_the_f32_geometry(t1 in 0.05f32..1.5, p1 in -3.1f32..3.1, t2 in 0.05f32..1.5, p2 in -3.1f32..3.1) {
            let (l, v) = (direction_from_spherical(t1, p1), direction_from_spherical(t2, p2));
            prop_assume!((l + v).length() > 0.1);
            agrees_with_f32(l, v)?;
        }

        #[test]
        fn round_trips_through_directions(th in 0.0f64..1.5, td in 0.0f64..1.5, pd in 0.0f64..3.1) {
            round_trips(th, td, pd)?;
        }
    }
}
