//! GGX microfacet model (B. Walter, S. Marschner, H. Li, K. Torrance, "Microfacet Models for
//! Refraction through Rough Surfaces", EGSR 2007), with height-correlated Smith shadowing
//! (E. Heitz 2014) and Schlick's Fresnel from `ior`:
//! `f = diffuse/π + specular · D(H) F(L·H) G(L, V) / (4 (N·L)(N·V))`.
//!
//! Sampled ([`SamplingPlan`]) as a one-sample mixture of cosine-weighted directions and GGX
//! visible normals (Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 2018),
//! with albedo estimates `A_d = mean(diffuse)`, `A_s = mean(specular) · F_Schlick(F0, N·V)`.

use crate::microfacet::{f0_from_ior, fresnel_schlick, ggx_smith_denominator};
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use glam::Vec3;
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct Ggx {
    pub alpha: f32,
    pub ior: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Brdf for Ggx {
    /// `D F G / (4 (N·L)(N·V))` with one division and three square roots, from the unnormalised
    /// half vector `h = l + v` (`|h|² = s`, `(N·H)² = h_z²/s`, `L·H = √s / 2` for unit `l`,
    /// `v`): [`crate::microfacet::ggx`] is `α² s² / (π t²)` with
    /// `t = s ((N·H)² (α² − 1) + 1) = α² h_z² + h_x² + h_y²` (no cancellation near the peak of a
    /// sharp lobe), and `G / (4 (N·L)(N·V)) = 1 / `[`ggx_smith_denominator`]. Equal to the
    /// textbook composition of [`crate::microfacet::ggx`], [`crate::microfacet::ggx_smith_g`]
    /// and [`fresnel_schlick`] within float rounding (tested below against it in `f64`).
    #[inline]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let a2 = self.alpha * self.alpha;
        let h = l + v;
        let s = h.length_squared();
        let t = a2 * h.z * h.z + (h.x * h.x + h.y * h.y);
        let f = fresnel_schlick(Vec3::splat(f0_from_ior(self.ior)), 0.5 * s.sqrt()).x;
        let smith = ggx_smith_denominator(l.z, v.z, self.alpha);
        let specular = a2 * s * s * f / (PI * t * t * smith);
        lambert_term(self.diffuse) + self.specular * specular
    }

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan {
            diffuse_albedo: mean(self.diffuse),
            specular_albedo: mean(self.specular),
            view_factor: ViewFactor::Schlick {
                f0: f0_from_ior(self.ior),
            },
            strategy: SpecularStrategy::GgxVisible { alpha: self.alpha },
        }
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "alpha",
        "GGX roughness α (= perceptual roughness²)",
        0.01,
        1.0,
        0.2,
    )
    .admitting(1e-4, 1.0),
    ParamSpec::float(
        "ior",
        "relative index of refraction η, for F0",
        1.01,
        4.0,
        1.5,
    ),
    DIFFUSE,
    SPECULAR,
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(Ggx {
        alpha: values.float("alpha"),
        ior: values.float("ior"),
        diffuse: values.colour("diffuse"),
        specular: values.colour("specular"),
    }))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "ggx",
    name: "GGX (Walter 2007, Smith G)",
    source: "diffuse/π + specular·D_GGX F_Schlick G_Smith/(4 N·L N·V); Walter et al. 2007, Heitz 2014",
    reciprocal: true,
    energy_normalised: true,
    anisotropic: false,
    params: PARAMS,
    build,
};

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    /// The textbook composition `D F G / (4 (N·L)(N·V))` that `eval_local` rearranges, in
    /// `f64` ([`crate::microfacet::ggx`], [`crate::microfacet::ggx_lambda`]'s Smith `G`,
    /// [`fresnel_schlick`]), the specular term alone.
    fn textbook(alpha: f64, ior: f64, l: DVec3, v: DVec3) -> f64 {
        let h = (l + v).normalize();
        let a2 = alpha * alpha;
        let d = a2 / (std::f64::consts::PI * (h.z * h.z * (a2 - 1.0) + 1.0).powi(2));
        let lambda = |c: f64| 0.5 * (-1.0 + (1.0 + a2 * (1.0 - c * c).max(0.0) / (c * c)).sqrt());
        let g = 1.0 / (1.0 + lambda(l.z) + lambda(v.z));
        let f0 = ((ior - 1.0) / (ior + 1.0)).powi(2);
        let f = f0 + (1.0 - f0) * (1.0 - l.dot(h)).clamp(0.0, 1.0).powi(5);
        d * g * f / (4.0 * l.z * v.z)
    }

    #[test]
    fn equals_the_textbook_composition_within_rounding() {
        let directions: Vec<Vec3> = (0..40)
            .map(|k| crate::albedo::cosine_sample(crate::albedo::fibonacci_point(k, 40)))
            .chain([Vec3::Z, Vec3::new(1.0, 0.0, 1e-3).normalize()])
            .collect();
        for alpha in [0.01f32, 0.05, 0.2, 0.6, 1.0] {
            for ior in [1.01f32, 1.5, 4.0] {
                let m = Ggx {
                    alpha,
                    ior,
                    diffuse: Vec3::ZERO,
                    specular: Vec3::ONE,
                };
                for &l in &directions {
                    for &v in &directions {
                        let got = f64::from(m.eval_local(l, v).x);
                        let want = textbook(alpha.into(), ior.into(), l.as_dvec3(), v.as_dvec3());
                        assert!(
                            (got - want).abs() <= 1e-5 * want,
                            "α={alpha} η={ior} l={l} v={v}: {got} vs {want}"
                        );
                    }
                }
            }
        }
    }
}
