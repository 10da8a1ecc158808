//! Building blocks of the microfacet models: facet distributions `D`, Fresnel factors `F` and
//! shadowing-masking `G`. Angles and vectors in the local frame (normal `+Z`).
//!
//! Distributions are normalised so that `∫ D(h) (N·H) dω_h = 1` (Walter et al. 2007).

use crate::vector_math::exp;
use glam::Vec3;
use std::f32::consts::PI;

/// Beckmann's distribution, anisotropic: `exp(−tan²θh (cos²φh/αx² + sin²φh/αy²)) / (π αx αy cos⁴θh)`
/// (Beckmann & Spizzichino 1963; as in Walter et al. 2007); the exponential is
/// [`crate::vector_math::exp`], so that loops over pairs vectorise it.
#[inline(always)]
pub fn beckmann(h: Vec3, alpha_x: f32, alpha_y: f32) -> f32 {
    let cos2 = h.z * h.z;
    if cos2 <= 0.0 {
        return 0.0;
    }
    let exponent = ((h.x / alpha_x).powi(2) + (h.y / alpha_y).powi(2)) / cos2;
    exp(-exponent) / (PI * alpha_x * alpha_y * cos2 * cos2)
}

/// Gaussian distribution in the angle, `exp(−(θh/m)²) / (π m²)` (Cook & Torrance 1982's
/// Gaussian, with the small-`m` normalisation constant).
pub fn gaussian_angle(h: Vec3, m: f32) -> f32 {
    let theta = h.z.clamp(-1.0, 1.0).acos();
    (-(theta / m).powi(2)).exp() / (PI * m * m)
}

/// GGX / Trowbridge-Reitz, isotropic: `α² / (π ((N·H)²(α² − 1) + 1)²)` (Walter et al. 2007).
#[inline]
pub fn ggx(cos_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = cos_h * cos_h * (a2 - 1.0) + 1.0;
    a2 / (PI * d * d)
}

/// Smith's `Λ` for GGX: `(−1 + √(1 + α² tan²θ)) / 2`.
#[inline]
pub fn ggx_lambda(cos_theta: f32, alpha: f32) -> f32 {
    let cos2 = cos_theta * cos_theta;
    let tan2 = (1.0 - cos2).max(0.0) / cos2;
    0.5 * (-1.0 + (1.0 + alpha * alpha * tan2).sqrt())
}

/// Height-correlated Smith shadowing-masking for GGX, `1 / (1 + Λ(L) + Λ(V))` (Heitz 2014).
#[inline]
pub fn ggx_smith_g(cos_l: f32, cos_v: f32, alpha: f32) -> f32 {
    1.0 / (1.0 + ggx_lambda(cos_l, alpha) + ggx_lambda(cos_v, alpha))
}

/// `4 (N·L)(N·V) / G(L, V)` for [`ggx_smith_g`], without a division:
/// `2 ((N·V) √(α² + (1 − α²)(N·L)²) + (N·L) √(α² + (1 − α²)(N·V)²))`, since
/// `1 + Λ(θ) = √(α² + (1 − α²) cos²θ) / (2 cos θ) + ½` sums to that over `4 (N·L)(N·V)`
/// (Heitz 2014, eq. 99; the "visibility" form of Lagarde & de Rousiers 2014). The cosines are
/// positive; `cos²θ` is capped at 1 as [`ggx_lambda`] caps `tan²θ` at 0.
#[inline]
pub fn ggx_smith_denominator(cos_l: f32, cos_v: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let root = |c: f32| (a2 + (1.0 - a2) * (c * c).min(1.0)).sqrt();
    2.0 * (cos_v * root(cos_l) + cos_l * root(cos_v))
}

/// The V-groove shadowing-masking of Torrance & Sparrow (1967) as Blinn (1977) and Cook &
/// Torrance (1982) write it: `min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H))`.
#[inline]
pub fn v_groove_g(l: Vec3, v: Vec3, h: Vec3) -> f32 {
    let vh = v.dot(h).max(1e-7);
    let both = 2.0 * h.z / vh;
    1.0f32.min(both * v.z).min(both * l.z)
}

/// Schlick's Fresnel approximation, `F0 + (1 − F0)(1 − cos θ)^5` (Schlick 1994).
#[inline]
pub fn fresnel_schlick(f0: Vec3, cos_theta: f32) -> Vec3 {
    let m = (1.0 - cos_theta).clamp(0.0, 1.0);
    let m5 = m * m * m * m * m;
    f0 + (Vec3::ONE - f0) * m5
}

/// `F0 = ((η − 1)/(η + 1))²` for a dielectric of relative index `η`.
#[inline]
pub fn f0_from_ior(eta: f32) -> f32 {
    ((eta - 1.0) / (eta + 1.0)).powi(2)
}

/// Exact unpolarised Fresnel reflectance of a dielectric of relative index `η` at incidence
/// cosine `cos θ` (Cook & Torrance 1982's form with `g = √(η² + c² − 1)`); 1 under total
/// internal reflection.
#[inline]
pub fn fresnel_dielectric(cos_theta: f32, eta: f32) -> f32 {
    let c = cos_theta.clamp(0.0, 1.0);
    let g2 = eta * eta + c * c - 1.0;
    if g2 <= 0.0 {
        return 1.0;
    }
    let g = g2.sqrt();
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    0.5 * a * a * (1.0 + b * b)
}

/// Unpolarised Fresnel reflectance of a conductor or absorbing dielectric with complex index
/// `n − i k` at incidence cosine `cos θ` (the exact form as in pbrt-v3's `FrConductor`).
pub fn fresnel_conductor(cos_theta: f32, n: f32, k: f32) -> f32 {
    let c = cos_theta.clamp(0.0, 1.0);
    let c2 = c * c;
    let s2 = 1.0 - c2;
    let t0 = n * n - k * k - s2;
    let a2b2 = (t0 * t0 + 4.0 * n * n * k * k).sqrt();
    let t1 = a2b2 + c2;
    let a = (0.5 * (a2b2 + t0)).max(0.0).sqrt();
    let t2 = 2.0 * c * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = c2 * a2b2 + s2 * s2;
    let t4 = t2 * s2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    0.5 * (rp + rs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fresnel_golden_values() {
        // Normal incidence on glass (η = 1.5): ((1.5 − 1)/(1.5 + 1))² = 0.04.
        assert!((fresnel_dielectric(1.0, 1.5) - 0.04).abs() < 1e-6);
        assert!((f0_from_ior(1.5) - 0.04).abs() < 1e-7);
        assert!((fresnel_dielectric(0.0, 1.5) - 1.0).abs() < 1e-6);
        // A conductor with k = 0 is a dielectric.
        for c in [0.1, 0.5, 0.9, 1.0] {
            assert!((fresnel_conductor(c, 1.5, 0.0) - fresnel_dielectric(c, 1.5)).abs() < 1e-5);
        }
        // Normal incidence on a conductor: ((n−1)² + k²)/((n+1)² + k²); gold-like n=0.2, k=3.
        let want = (0.8f32 * 0.8 + 9.0) / (1.2 * 1.2 + 9.0);
        assert!((fresnel_conductor(1.0, 0.2, 3.0) - want).abs() < 1e-5);
        assert_eq!(fresnel_schlick(Vec3::splat(0.04), 1.0), Vec3::splat(0.04));
    }

    /// `∫ D(h) cos θh dω_h` by a midpoint rule in (θ, φ).
    fn projected_integral(d: impl Fn(Vec3) -> f32) -> f32 {
        let (nt, np) = (2000, 64);
        let mut sum = 0.0f64;
        for i in 0..nt {
            let theta = (i as f32 + 0.5) / nt as f32 * PI / 2.0;
            for j in 0..np {
                let phi = (j as f32 + 0.5) / np as f32 * 2.0 * PI;
                let h = crate::geometry::direction_from_spherical(theta, phi);
                sum += f64::from(d(h) * h.z * theta.sin());
            }
        }
        (sum * f64::from(PI / 2.0 / nt as f32) * f64::from(2.0 * PI / np as f32)) as f32
    }

    #[test]
    fn smith_denominator_is_four_cosines_over_g() {
        for alpha in [0.01, 0.2, 0.7, 1.0] {
            for cos_l in [1e-3, 0.1, 0.5, 0.9, 1.0] {
                for cos_v in [1e-3, 0.3, 0.8, 1.0] {
                    let want = 4.0 * cos_l * cos_v / ggx_smith_g(cos_l, cos_v, alpha);
                    let got = ggx_smith_denominator(cos_l, cos_v, alpha);
                    assert!((got - want).abs() <= 2e-6 * want, "{alpha} {cos_l} {cos_v}");
                }
            }
        }
    }

    #[test]
    fn distributions_are_normalised() {
        for alpha in [0.1, 0.3, 0.6] {
            let b = projected_integral(|h| beckmann(h, alpha, alpha * 0.5));
            assert!((b - 1.0).abs() < 0.01, "beckmann {alpha}: {b}");
            let g = projected_integral(|h| ggx(h.z, alpha));
            assert!((g - 1.0).abs() < 0.02, "ggx {alpha}: {g}");
        }
        let g = projected_integral(|h| gaussian_angle(h, 0.1));
        assert!((g - 1.0).abs() < 0.02, "gaussian: {g}");
    }
}
