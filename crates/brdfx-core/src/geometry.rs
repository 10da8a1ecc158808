//! Directions and angles in the local shading frame.
//!
//! Convention (used by every model in this crate): the surface normal is `+Z`, the tangent `+X`
//! and the bitangent `+Y`. Both `L` (towards the light) and `V` (towards the viewer) are unit
//! vectors pointing *away* from the surface. Angles are in radians; `θ` is measured from `+Z`
//! and `φ` counter-clockwise from `+X` in the tangent plane.
//!
//! The half/difference parameterisation follows S. Rusinkiewicz, "A New Change of Variables for
//! Efficient BRDF Representation", EGWR 1998.

use glam::Vec3;

/// Unit direction for polar angle `theta` (from the normal) and azimuth `phi`, both radians.
pub fn direction_from_spherical(theta: f32, phi: f32) -> Vec3 {
    let (sin_t, cos_t) = theta.sin_cos();
    let (sin_p, cos_p) = phi.sin_cos();
    Vec3::new(sin_t * cos_p, sin_t * sin_p, cos_t)
}

/// Polar angle and azimuth `(θ, φ)` of a direction (need not be unit; must be non-zero).
/// `φ` is in `(-π, π]`.
pub fn spherical_from_direction(d: Vec3) -> (f32, f32) {
    let d = d.normalize_or_zero();
    (d.z.clamp(-1.0, 1.0).acos(), d.y.atan2(d.x))
}

/// How far from 1 a squared length may be for [`unit_vector`] to read the vector as unit
/// already (2⁻¹⁹, sixteen ulps of 1): `d/|d|` in `f32` has a squared length within about 12
/// half-ulps of 1 (rounding of `d·d`, the root, the reciprocal, the three products and the
/// squared length itself), so every vector [`unit_vector`] returns is one it keeps as it is.
pub const UNIT_TOLERANCE: f32 = 1.0 / 524_288.0;

/// `d` as a unit vector, or `None` for a zero, non-finite or overflowing `d` (as glam's
/// `try_normalize`): `d` itself where `|d|² − 1` is within [`UNIT_TOLERANCE`] (a unit vector to
/// rounding), else `d/|d|` as glam computes it (`d` times `1/√(d·d)`). Normalising twice gives
/// the vector normalising once gives (tested), so a sampler that returns a direction it
/// normalised has its density computed, by [`crate::Brdf::pdf`], at that very direction.
#[inline]
pub fn unit_vector(d: Vec3) -> Option<Vec3> {
    let unit = unit_or_zero(d);
    (unit != Vec3::ZERO).then_some(unit)
}

/// [`unit_vector`] without a branch (so that a loop over it vectorises): zero where that is
/// `None`.
#[inline(always)]
pub fn unit_or_zero(d: Vec3) -> Vec3 {
    let s = d.length_squared();
    let unit = if (s - 1.0).abs() <= UNIT_TOLERANCE {
        d
    } else {
        d * (1.0 / s.sqrt())
    };
    if s > 0.0 && s.is_finite() {
        unit
    } else {
        Vec3::ZERO
    }
}

/// The normalised half vector `H = (L + V) / |L + V|`.
///
/// Returns `None` when `L + V` is (numerically) zero, i.e. `L = −V`, where `H` is undefined.
pub fn half_vector(l: Vec3, v: Vec3) -> Option<Vec3> {
    let sum = l + v;
    let len2 = sum.length_squared();
    (len2 > 1e-12).then(|| sum / len2.sqrt())
}

/// The angle between two non-zero vectors, radians, accurate near 0 and π (unlike `acos`).
pub fn angle_between(a: Vec3, b: Vec3) -> f32 {
    a.cross(b).length().atan2(a.dot(b))
}

/// Mirror of `d` about the normal `+Z`: `R = 2 (d·N) N − d`.
pub fn mirror(d: Vec3) -> Vec3 {
    Vec3::new(-d.x, -d.y, d.z)
}

/// Rusinkiewicz's half/difference angles, radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfDiffAngles {
    /// Angle between the normal and the half vector, `[0, π]`.
    pub theta_h: f32,
    /// Azimuth of the half vector, `(−π, π]`.
    pub phi_h: f32,
    /// Angle between the half vector and `L`, `[0, π/2]` for valid pairs.
    pub theta_d: f32,
    /// Azimuth of `L` in the frame where the half vector is the pole, `(−π, π]`.
    pub phi_d: f32,
}

fn rotate_z(v: Vec3, angle: f32) -> Vec3 {
    let (s, c) = angle.sin_cos();
    Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

fn rotate_y(v: Vec3, angle: f32) -> Vec3 {
    let (s, c) = angle.sin_cos();
    Vec3::new(c * v.x + s * v.z, v.y, -s * v.x + c * v.z)
}

impl HalfDiffAngles {
    /// Angles of the pair `(L, V)`. Returns `None` where the half vector is undefined (`L = −V`).
    pub fn from_directions(l: Vec3, v: Vec3) -> Option<Self> {
        let h = half_vector(l.normalize_or_zero(), v.normalize_or_zero())?;
        let (theta_h, phi_h) = spherical_from_direction(h);
        // d = Rot_y(−θh) · Rot_z(−φh) · L: L expressed in the frame whose pole is H.
        let d = rotate_y(rotate_z(l.normalize(), -phi_h), -theta_h);
        let (theta_d, phi_d) = spherical_from_direction(d);
        Some(Self {
            theta_h,
            phi_h,
            theta_d,
            phi_d,
        })
    }

    /// The pair `(L, V)` with these angles (the inverse of [`Self::from_directions`]).
    pub fn to_directions(self) -> (Vec3, Vec3) {
        let d = direction_from_spherical(self.theta_d, self.phi_d);
        let l = rotate_z(rotate_y(d, self.theta_h), self.phi_h);
        let h = direction_from_spherical(self.theta_h, self.phi_h);
        let v = 2.0 * l.dot(h) * h - l;
        (l, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Normalising twice gives what normalising once gives, over directions of every octant
    /// at lengths from 10⁻¹⁸ to 10¹⁸ and within a few ulps of 1; away from unit length the
    /// result is glam's `try_normalize`, within the tolerance it is the vector itself.
    #[test]
    fn unit_vectors_are_kept_as_they_are() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        for k in 0..1_000_000 {
            let d = Vec3::new(next() - 0.5, next() - 0.5, next() - 0.5);
            let scale = if k % 2 == 0 {
                10f32.powf(36.0 * next() - 18.0)
            } else {
                1.0 + (next() - 0.5) * 8.0 * f32::EPSILON
            };
            let d = if k % 2 == 0 {
                d * scale
            } else {
                d.normalize() * scale
            };
            let Some(once) = unit_vector(d) else {
                assert!(d.try_normalize().is_none(), "{d}");
                continue;
            };
            assert_eq!(unit_vector(once), Some(once), "{d:?}");
            if (d.length_squared() - 1.0).abs() > UNIT_TOLERANCE {
                assert_eq!(Some(once), d.try_normalize(), "{d:?}");
            } else {
                assert_eq!(once, d);
            }
        }
        for d in [
            Vec3::ZERO,
            Vec3::splat(f32::NAN),
            Vec3::new(f32::INFINITY, 0.0, 0.0),
        ] {
            assert_eq!(unit_vector(d), None);
            assert_eq!(unit_or_zero(d), Vec3::ZERO);
        }
        assert_eq!(unit_vector(Vec3::splat(1e30)), None, "d·d overflows");
    }

    #[test]
    fn spherical_axes() {
        assert!((direction_from_spherical(0.0, 0.0) - Vec3::Z).length() < 1e-6);
        let x = direction_from_spherical(std::f32::consts::FRAC_PI_2, 0.0);
        assert!((x - Vec3::X).length() < 1e-6);
        let y = direction_from_spherical(std::f32::consts::FRAC_PI_2, std::f32::consts::FRAC_PI_2);
        assert!((y - Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn half_vector_of_opposite_directions_is_none() {
        assert!(half_vector(Vec3::X, -Vec3::X).is_none());
        assert!(HalfDiffAngles::from_directions(Vec3::X, -Vec3::X).is_none());
    }

    #[test]
    fn mirror_configuration_has_zero_theta_h() {
        let l = direction_from_spherical(0.7, 0.3);
        let hd = HalfDiffAngles::from_directions(l, mirror(l)).unwrap();
        assert!(hd.theta_h.abs() < 1e-3);
        assert!((hd.theta_d - 0.7).abs() < 1e-4);
    }

    proptest! {
        #[test]
        fn half_diff_round_trip(t1 in 0.01f32..1.5, p1 in -3.1f32..3.1, t2 in 0.01f32..1.5, p2 in -3.1f32..3.1) {
            let l = direction_from_spherical(t1, p1);
            let v = direction_from_spherical(t2, p2);
            prop_assume!((l + v).length() > 0.1);
            let hd = HalfDiffAngles::from_directions(l, v).unwrap();
            let (l2, v2) = hd.to_directions();
            prop_assert!((l - l2).length() < 1e-3, "{l} vs {l2}");
            prop_assert!((v - v2).length() < 1e-3, "{v} vs {v2}");
            // θd is the angle between H and L (and H and V).
            let h = half_vector(l, v).unwrap();
            prop_assert!((h.dot(l).clamp(-1.0, 1.0).acos() - hd.theta_d).abs() < 1e-3);
        }
    }
}
