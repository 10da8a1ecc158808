//! Importance sampling: what a model's sampler returns ([`Sample`]), the standard warps from
//! `[0, 1)²` to the hemisphere, the multiple-importance-sampling heuristics, piecewise-constant
//! distributions ([`distribution`]) and the counter-based random numbers that make every
//! renderer deterministic for a seed whatever the thread count ([`random`]); the models'
//! strategies: half-vector sampling ([`half_vector`]) with the exact cosine-power inversion
//! ([`cosine_power`]), microfacet and mirror-lobe samplers ([`microfacet`]), the diffuse/specular
//! mixture ([`mixture`]) and tabulated sampling ([`tabulated`]), and a model's choice among
//! them as data ([`plan`]); and the χ² goodness-of-fit test
//! that checks them ([`chi2`]).
//!
//! Conventions: directions are in the local frame (normal `+Z`); a pdf is a density **per unit
//! solid angle** (sr⁻¹); a sample's `weight` is `f(L, V) · cos θ_L / pdf`, so an estimator of
//! `∫ f cos θ_L g dω_L` is the mean of `weight · g(L)`.

pub mod chi2;
pub mod columns;
pub mod cosine_power;
pub mod distribution;
pub mod half_vector;
pub mod microfacet;
pub mod mixture;
pub mod plan;
pub mod random;
pub mod tabulated;

use crate::vector_math::{Libm, Maths};
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, PI};

pub use distribution::{Distribution1D, Distribution2D};

/// A direction `L` drawn for a given `V`, with its density and estimator weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The sampled direction, unit length, above the horizon (`z > 0`).
    pub l: Vec3,
    /// Its density per unit solid angle (sr⁻¹), `> 0`, equal to `Brdf::pdf(V, L)`.
    pub pdf: f32,
    /// `f(L, V) · cos θ_L / pdf`, finite and non-negative.
    pub weight: Vec3,
}

impl Sample {
    /// The sample for direction `l` with density `pdf` and BRDF value `f` (no cosine), or `None`
    /// when `l` is at or below the horizon, the density is not positive or the weight would not
    /// be finite.
    pub fn new(l: Vec3, pdf: f32, f: Vec3) -> Option<Self> {
        if l.z.is_nan() || l.z <= 0.0 || pdf.is_nan() || pdf <= 0.0 || !pdf.is_finite() {
            return None;
        }
        let weight = f * (l.z / pdf);
        (weight.is_finite() && weight.min_element() >= 0.0).then_some(Self { l, pdf, weight })
    }
}

/// Cosine-weighted direction on the upper hemisphere (Malley's method: a uniform point on the
/// unit disc, concentric mapping of Shirley & Chiu 1997, lifted to the hemisphere). Density
/// `cos θ / π` ([`cosine_hemisphere_pdf`]).
pub fn cosine_hemisphere(u: [f32; 2]) -> Vec3 {
    cosine_hemisphere_with::<Libm>(u)
}

/// [`cosine_hemisphere`] with the trigonometry of `M` ([`crate::vector_math::Maths`]).
#[inline(always)]
pub fn cosine_hemisphere_with<M: Maths>(u: [f32; 2]) -> Vec3 {
    let d = concentric_disc_with::<M>(u);
    Vec3::new(d.x, d.y, (1.0 - d.length_squared()).max(0.0).sqrt())
}

/// A uniform number `x` clamped into `[0, 1]`, NaN read as 0: how [`crate::Brdf::sample`] and
/// the loops over columns take their `u`. Two comparisons that NaN fails (`x > 0`, then
/// `x < 1`), each a single `max` or `min` instruction on x86 (which yields its second operand
/// for NaN), where `is_nan` and `clamp` compiled to four. `−0` reads as `+0`.
#[inline(always)]
pub(crate) fn clamp_unit(x: f32) -> f32 {
    let x = if x > 0.0 { x } else { 0.0 };
    if x < 1.0 { x } else { 1.0 }
}

/// The density of [`cosine_hemisphere`] at a direction with `cos θ = z` (sr⁻¹); zero below the
/// horizon.
pub fn cosine_hemisphere_pdf(z: f32) -> f32 {
    z.max(0.0) * FRAC_1_PI
}

/// Uniform direction on the upper hemisphere; density `1/(2π)`.
pub fn uniform_hemisphere(u: [f32; 2]) -> Vec3 {
    let z = 1.0 - u[0].clamp(0.0, 1.0);
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u[1];
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// The density of [`uniform_hemisphere`] (sr⁻¹) for a direction with `cos θ = z`.
pub fn uniform_hemisphere_pdf(z: f32) -> f32 {
    if z > 0.0 { 0.5 * FRAC_1_PI } else { 0.0 }
}

/// Uniform direction on the whole sphere; density `1/(4π)`.
pub fn uniform_sphere(u: [f32; 2]) -> Vec3 {
    let z = 1.0 - 2.0 * u[0].clamp(0.0, 1.0);
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u[1];
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// A uniform point on the unit disc by Shirley & Chiu's concentric mapping (1997), which keeps
/// strata compact.
pub fn concentric_disc(u: [f32; 2]) -> Vec2 {
    concentric_disc_with::<Libm>(u)
}

/// [`concentric_disc`] with the trigonometry of `M`; written without an early return, so
/// that a loop over it vectorises.
#[inline(always)]
pub fn concentric_disc_with<M: Maths>(u: [f32; 2]) -> Vec2 {
    let p = Vec2::new(2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
    // One division, its operands selected (a loop over columns computes both branches).
    let wide = p.x.abs() > p.y.abs();
    let (r, across) = if wide { (p.x, p.y) } else { (p.y, p.x) };
    let angle = std::f32::consts::FRAC_PI_4 * (across / r);
    let theta = if wide {
        angle
    } else {
        std::f32::consts::FRAC_PI_2 - angle
    };
    let (sin, cos) = M::sin_cos(theta);
    let d = r * Vec2::new(cos, sin);
    if p == Vec2::ZERO { Vec2::ZERO } else { d }
}

/// Veach's power heuristic (β = 2) for one sample of strategy `f` against one of `g`
/// (Veach 1997, §9.2.4): `pf² / (pf² + pg²)`, with 0 when both densities are zero.
pub fn power_heuristic(pdf_f: f32, pdf_g: f32) -> f32 {
    let (a, b) = (pdf_f * pdf_f, pdf_g * pdf_g);
    if a.is_infinite() {
        return 1.0;
    }
    if a + b > 0.0 { a / (a + b) } else { 0.0 }
}

/// Veach's balance heuristic for one sample of each strategy: `pf / (pf + pg)`.
pub fn balance_heuristic(pdf_f: f32, pdf_g: f32) -> f32 {
    if pdf_f + pdf_g > 0.0 {
        pdf_f / (pdf_f + pdf_g)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warps_stay_on_the_hemisphere_at_the_corners_of_the_square() {
        for u in [[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0], [0.5, 0.5]] {
            for d in [cosine_hemisphere(u), uniform_hemisphere(u)] {
                assert!(d.is_finite() && d.z >= 0.0, "{u:?} -> {d}");
                assert!((d.length() - 1.0).abs() < 1e-5, "{u:?} -> {d}");
            }
            let s = uniform_sphere(u);
            assert!((s.length() - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn cosine_warp_has_the_mean_cosine_of_its_density() {
        // E[cos θ] under cos θ/π is ∫cos²θ/π dω = 2/3.
        let n = 256;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let u = [(i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32];
                sum += cosine_hemisphere(u).z as f64;
            }
        }
        let mean = sum / (n * n) as f64;
        assert!((mean - 2.0 / 3.0).abs() < 1e-3, "{mean}");
    }

    #[test]
    fn heuristics_sum_to_one_and_handle_zero_densities() {
        assert!((power_heuristic(1.0, 3.0) + power_heuristic(3.0, 1.0) - 1.0).abs() < 1e-6);
        assert!((balance_heuristic(2.0, 5.0) + balance_heuristic(5.0, 2.0) - 1.0).abs() < 1e-6);
        assert_eq!(power_heuristic(0.0, 0.0), 0.0);
        assert_eq!(power_heuristic(f32::INFINITY, 1.0), 1.0);
    }

    #[test]
    fn a_sample_refuses_what_an_estimator_cannot_use() {
        let up = Vec3::Z;
        assert!(Sample::new(up, 1.0, Vec3::ONE).is_some());
        assert!(Sample::new(-up, 1.0, Vec3::ONE).is_none());
        assert!(Sample::new(up, 0.0, Vec3::ONE).is_none());
        assert!(Sample::new(up, f32::NAN, Vec3::ONE).is_none());
        assert!(Sample::new(up, 1e-40, Vec3::splat(1e30)).is_none());
    }
}
