//! Half-vector samplers of the microfacet and anisotropic-Phong models, and the mirror-lobe
//! sampler of Phong. Each returns a unit half vector (or, for the mirror lobe, `L` itself) and has
//! a matching density per unit solid angle; combine with [`super::half_vector::light_pdf`].

use crate::microfacet::{beckmann, ggx, ggx_lambda};
use crate::vector_math::{Libm, Maths};
use glam::Vec3;
use std::f32::consts::{FRAC_PI_2, PI};

/// A visible normal of the GGX distribution for the view `v`, anisotropic roughness: the
/// density of Heitz, "Sampling the GGX Distribution of Visible Normals" (JCGT 7(4), 2018),
/// drawn by Dupuy & Benyoub's spherical caps ("Sound and Complete Sampling of Visible GGX
/// Normals with Spherical Caps", Computer Graphics Forum 42(8), 2023, listing 3). In the
/// configuration stretched by `1/α` the view is `v'` and the visible normals are `c + v'/|v'|`
/// for `c` uniform on the part `z > −v'_z/|v'|` of the unit sphere:
/// `z = (1 − u₀)(1 + v'_z/|v'|) − v'_z/|v'|`, azimuth `2π u₁`; unstretched and normalised.
pub fn ggx_visible_normal(v: Vec3, alpha_x: f32, alpha_y: f32, u: [f32; 2]) -> Vec3 {
    ggx_visible_normal_multiple_with::<Libm>(v, alpha_x, alpha_y, u).normalize()
}

/// A positive multiple of [`ggx_visible_normal`] (`+Z` where the visible normal is the zero
/// vector, as `normalize_or(Z)` reads it), with the trigonometry of `M`
/// ([`crate::vector_math::Maths`]): the construction scaled by `|v'|`, so that the stretched
/// view is never normalised (`|v'| c + v'`, with `|v'| z = (1 − u₀)(|v'| + v'_z) − v'_z` and
/// `|v'| sin θ = √((|v'| − |v'| z)(|v'| + |v'| z))`), and the result left for
/// [`reflect_about_multiple`]: two square roots and no division, where normalising `v'` and the
/// normal takes two more and two divisions. `|v'|` is written as [`ggx_visible_reflection_pdf`]
/// writes it, so that a loop computing both takes its square root once.
#[inline(always)]
pub fn ggx_visible_normal_multiple_with<M: Maths>(
    v: Vec3,
    alpha_x: f32,
    alpha_y: f32,
    u: [f32; 2],
) -> Vec3 {
    let stretched = Vec3::new(alpha_x * v.x, alpha_y * v.y, v.z);
    let r = stretched.length();
    let (sin_phi, cos_phi) = M::sin_cos_turns(u[1]);
    let z = (1.0 - u[0]) * (r + stretched.z) - stretched.z;
    let sin_theta = ((r - z) * (r + z)).max(0.0).sqrt();
    let h = Vec3::new(sin_theta * cos_phi, sin_theta * sin_phi, z) + stretched;
    let h = Vec3::new(alpha_x * h.x, alpha_y * h.y, h.z.max(0.0));
    let s = h.length_squared();
    if s > 0.0 && s.is_finite() { h } else { Vec3::Z }
}

/// `L = 2(V·H)H/|H|² − V`: the reflection of `v` about the direction of `h` (any non-zero
/// length), with one division where normalising `h` first takes a square root and a division.
#[inline(always)]
pub fn reflect_about_multiple(v: Vec3, h: Vec3) -> Vec3 {
    (2.0 * v.dot(h) / h.length_squared()) * h - v
}

/// The density per unit solid angle of the GGX visible normals of `v` (isotropic `α`):
/// `D_V(H) = G1(V) max(0, V·H) D(H)/(N·V)`, `G1 = 1/(1 + Λ(V))` (Heitz 2018, eq. 3).
#[inline(always)]
pub fn ggx_visible_normal_pdf(v: Vec3, h: Vec3, alpha: f32) -> f32 {
    let vh = v.dot(h);
    let g1 = 1.0 / (1.0 + ggx_lambda(v.z, alpha));
    let pdf = g1 * vh * ggx(h.z, alpha) / v.z;
    if vh <= 0.0 || h.z <= 0.0 { 0.0 } else { pdf }
}

/// The density per unit solid angle of `L = reflect(V, H)` for `H` a GGX visible normal of unit
/// `v` ([`ggx_visible_normal_pdf`] times the reflection's Jacobian `1/(4 V·H)`), at unit `l`:
/// `G1(V) D(H)/(4 N·V)` (Heitz 2018, eq. 17), zero where `V·H ≤ 0`, `N·H ≤ 0` or `l = −v`.
/// Written, as GGX's `f` is (`models/ggx.rs`), from the unnormalised half vector `h = l + v`
/// (`s = |h|²`, `t = α² h_z² + h_x² + h_y²`, `D = α² s²/(π t²)`, no cancellation near the
/// peak) and `G1(V)/(4 N·V) = 1/(2 (N·V + |v'|))`, `v' = (α V_x, α V_y, V_z)` (from
/// `1 + Λ = (N·V + √(α² + (1 − α²)(N·V)²))/(2 N·V)`, the root being `|v'|` for a unit `V`):
/// one square root and one division, where normalising `h`, `Λ`, `G1`, `D` and the Jacobian
/// take three and five. `|v'|` is written as [`ggx_visible_normal_multiple_with`] writes it.
#[inline(always)]
pub fn ggx_visible_reflection_pdf(v: Vec3, l: Vec3, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let h = l + v;
    let s = h.length_squared();
    let t = a2 * h.z * h.z + (h.x * h.x + h.y * h.y);
    let visible = v.z + Vec3::new(alpha * v.x, alpha * v.y, v.z).length();
    let pdf = a2 * s * s / (2.0 * PI * t * t * visible);
    let valid = v.dot(h) > 0.0 && h.z > 0.0 && s > 0.0;
    if valid { pdf } else { 0.0 }
}

/// A half vector with density `D_Beckmann(H) · (N·H)` for anisotropic slopes `αx`, `αy`:
/// `φ = atan2(αy sin 2πu₁, αx cos 2πu₁)`, `tan²θ = −ln(1 − u₀)/(cos²φ/αx² + sin²φ/αy²)`
/// (Walter, "Notes on the Ward BRDF", 2005, eqs. 6–7; Walter et al. 2007, eq. 28 isotropic).
/// We use `D·cos` sampling rather than Beckmann's visible normals, whose inversion needs an
/// iterative `erf⁻¹` (Jakob 2014); the weight stays bounded by the shadowing term.
pub fn beckmann_half_vector(alpha_x: f32, alpha_y: f32, u: [f32; 2]) -> Vec3 {
    beckmann_half_vector_with::<Libm>(alpha_x, alpha_y, u)
}

/// [`beckmann_half_vector`] with the functions of `M` ([`crate::vector_math::Maths`]); the
/// horizontal half vector of `u₀ = 1` is selected, not returned early, so that a loop over it
/// vectorises.
#[inline(always)]
pub fn beckmann_half_vector_with<M: Maths>(alpha_x: f32, alpha_y: f32, u: [f32; 2]) -> Vec3 {
    let (sin_angle, cos_angle) = M::sin_cos_turns(u[1]);
    let phi = M::atan2(alpha_y * sin_angle, alpha_x * cos_angle);
    let (sp, cp) = M::sin_cos(phi);
    let denom = cp * cp / (alpha_x * alpha_x) + sp * sp / (alpha_y * alpha_y);
    let tan2 = -M::ln_1p(-u[0]) / denom;
    let cos = 1.0 / (1.0 + tan2).sqrt();
    let sin = (tan2 / (1.0 + tan2)).sqrt();
    if tan2.is_finite() {
        Vec3::new(sin * cp, sin * sp, cos)
    } else {
        Vec3::new(cp, sp, 0.0)
    }
}

/// The density per unit solid angle of [`beckmann_half_vector`]: `D(H) (N·H)` (its
/// exponential [`crate::vector_math::exp`], so that it vectorises as it is).
#[inline(always)]
pub fn beckmann_half_vector_pdf(h: Vec3, alpha_x: f32, alpha_y: f32) -> f32 {
    let pdf = beckmann(h, alpha_x, alpha_y) * h.z;
    if h.z <= 0.0 { 0.0 } else { pdf }
}

/// The Ashikhmin-Shirley half vector (Ashikhmin & Shirley, "An Anisotropic Phong BRDF Model",
/// JGT 5(2), 2000, eq. 9): `φ = atan(√((nu+1)/(nv+1)) tan(πu₁/2))` in each quadrant,
/// `cos θ = (1 − u₀)^(1/(nu cos²φ + nv sin²φ + 1))`.
pub fn ashikhmin_shirley_half_vector(nu: f32, nv: f32, u: [f32; 2]) -> Vec3 {
    ashikhmin_shirley_half_vector_with::<Libm>(nu, nv, u)
}

/// [`ashikhmin_shirley_half_vector`] with the functions of `M`
/// ([`crate::vector_math::Maths`]); the quadrant's azimuth is selected, not matched, so that a
/// loop over it vectorises.
#[inline(always)]
pub fn ashikhmin_shirley_half_vector_with<M: Maths>(nu: f32, nv: f32, u: [f32; 2]) -> Vec3 {
    let quarter = (u[1] * 4.0).min(3.999_999);
    let quadrant = quarter as u32;
    let t = quarter - quadrant as f32;
    let base = M::atan(((nu + 1.0) / (nv + 1.0)).sqrt() * M::tan(FRAC_PI_2 * t));
    let phi = if quadrant == 0 {
        base
    } else if quadrant == 1 {
        PI - base
    } else if quadrant == 2 {
        PI + base
    } else {
        2.0 * PI - base
    };
    let (sp, cp) = M::sin_cos(phi);
    let exponent = nu * cp * cp + nv * sp * sp;
    let cos = M::pow((1.0 - u[0]).max(0.0), 1.0 / (exponent + 1.0));
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    Vec3::new(sin * cp, sin * sp, cos)
}

/// The density per unit solid angle of [`ashikhmin_shirley_half_vector`]:
/// `√((nu+1)(nv+1))/(2π) · (N·H)^(nu cos²φ + nv sin²φ)` (Ashikhmin & Shirley 2000, eq. 9).
pub fn ashikhmin_shirley_half_vector_pdf(h: Vec3, nu: f32, nv: f32) -> f32 {
    ashikhmin_shirley_half_vector_pdf_with::<Libm>(h, nu, nv)
}

/// [`ashikhmin_shirley_half_vector_pdf`] with the `pow` of `M`.
#[inline(always)]
pub fn ashikhmin_shirley_half_vector_pdf_with<M: Maths>(h: Vec3, nu: f32, nv: f32) -> f32 {
    let sin2 = h.x * h.x + h.y * h.y;
    let exponent = if sin2 > 1e-12 {
        (nu * h.x * h.x + nv * h.y * h.y) / sin2
    } else {
        0.5 * (nu + nv)
    };
    let pdf = ((nu + 1.0) * (nv + 1.0)).sqrt() / (2.0 * PI) * M::pow(h.z.min(1.0), exponent);
    if h.z <= 0.0 { 0.0 } else { pdf }
}

/// A unit vector `t, b` pair completing `axis` (unit) to an orthonormal frame (Duff et al.,
/// "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017).
#[inline]
pub fn frame_around(axis: Vec3) -> (Vec3, Vec3) {
    let sign = 1.0f32.copysign(axis.z);
    let a = -1.0 / (sign + axis.z);
    let b = axis.x * axis.y * a;
    (
        Vec3::new(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x),
        Vec3::new(b, sign + axis.y * axis.y * a, -axis.y),
    )
}

/// A direction around `axis` with density `(n + 1)/(2π) · cos^n α`, `α` the angle to `axis`
/// (Lafortune & Willems 1994, the Phong lobe around the mirror direction; `cos α = u₀^(1/(n+1))`).
pub fn cosine_lobe_around(axis: Vec3, n: f32, u: [f32; 2]) -> Vec3 {
    cosine_lobe_around_with::<Libm>(axis, n, u)
}

/// [`cosine_lobe_around`] with the functions of `M` ([`crate::vector_math::Maths`]).
#[inline(always)]
pub fn cosine_lobe_around_with<M: Maths>(axis: Vec3, n: f32, u: [f32; 2]) -> Vec3 {
    let cos = M::pow(u[0], 1.0 / (n + 1.0));
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let (sin_phi, cos_phi) = M::sin_cos_turns(u[1]);
    let (t, b) = frame_around(axis);
    (cos * axis + sin * (cos_phi * t + sin_phi * b)).normalize()
}

/// The density of [`cosine_lobe_around`] at `l` (sr⁻¹); zero behind the axis.
pub fn cosine_lobe_around_pdf(axis: Vec3, n: f32, l: Vec3) -> f32 {
    cosine_lobe_around_pdf_with::<Libm>(axis, n, l)
}

/// [`cosine_lobe_around_pdf`] with the `pow` of `M`.
#[inline(always)]
pub fn cosine_lobe_around_pdf_with<M: Maths>(axis: Vec3, n: f32, l: Vec3) -> f32 {
    let cos = axis.dot(l);
    let pdf = (n + 1.0) / (2.0 * PI) * M::pow(cos.min(1.0), n);
    if cos <= 0.0 { 0.0 } else { pdf }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_orthonormal() {
        for axis in [Vec3::Z, -Vec3::Z, Vec3::new(0.6, 0.0, 0.8), Vec3::X] {
            let (t, b) = frame_around(axis);
            for (p, q) in [(t, b), (t, axis), (b, axis)] {
                assert!(p.dot(q).abs() < 1e-6);
            }
            assert!((t.length() - 1.0).abs() < 1e-6 && (b.length() - 1.0).abs() < 1e-6);
        }
    }

    /// The reflected density in one square root and one division equals the visible normals'
    /// density (Λ, G1 and D as written in the paper) times the Jacobian `1/(4 V·H)`.
    #[test]
    fn reflected_visible_normal_density_is_the_density_over_the_jacobian() {
        let directions: Vec<Vec3> = (0..30)
            .map(|k| crate::albedo::cosine_sample(crate::albedo::fibonacci_point(k, 30)))
            .collect();
        for alpha in [1e-3f32, 0.03, 0.3, 1.0] {
            for &v in &directions {
                for &l in &directions {
                    let h = (l + v).normalize();
                    let want = ggx_visible_normal_pdf(v, h, alpha) / (4.0 * v.dot(h));
                    let got = ggx_visible_reflection_pdf(v, l, alpha);
                    assert!(
                        (got - want).abs() <= 1e-4 * want,
                        "α={alpha} v={v} l={l}: {got} vs {want}"
                    );
                }
            }
            assert_eq!(
                ggx_visible_reflection_pdf(directions[3], -directions[3], alpha),
                0.0
            );
        }
    }

    #[test]
    fn corner_draws_are_finite() {
        let v = Vec3::new(0.996, 0.0, 0.087);
        for u in [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]] {
            for h in [
                ggx_visible_normal(v, 0.01, 0.01, u),
                beckmann_half_vector(0.02, 0.7, u),
                ashikhmin_shirley_half_vector(1.0, 10_000.0, u),
                cosine_lobe_around(Vec3::Z, 10_000.0, u),
            ] {
                assert!(
                    h.is_finite() && (h.length() - 1.0).abs() < 1e-4,
                    "{u:?}: {h}"
                );
            }
        }
    }
}
