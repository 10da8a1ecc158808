//! GGX microfacet model (B. Walter, S. Marschner, H. Li, K. Torrance, "Microfacet Models for
//! Refraction through Rough Surfaces", EGSR 2007), with height-correlated Smith shadowing
//! (E. Heitz 2014) and Schlick's Fresnel from `ior`:
//! `f = diffuse/π + specular · D(H) F(L·H) G(L, V) / (4 (N·L)(N·V))`.
//!
//! Sampled ([`SamplingPlan`]) as a one-sample mixture of cosine-weighted directions and GGX
//! visible normals (Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 2018),
//! with albedo estimates `A_d = mean(diffuse)`, `A_s = mean(specular) · F_Schlick(F0, N·V)`.

use crate::microfacet::{f0_from_ior, fresnel_schlick, ggx, ggx_smith_g};
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use glam::Vec3;

#[derive(Clone, Copy, Debug)]
pub struct Ggx {
    pub alpha: f32,
    pub ior: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Brdf for Ggx {
    #[inline]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let h = (l + v).normalize();
        let d = ggx(h.z, self.alpha);
        let g = ggx_smith_g(l.z, v.z, self.alpha);
        let f = fresnel_schlick(Vec3::splat(f0_from_ior(self.ior)), l.dot(h)).x;
        lambert_term(self.diffuse) + self.specular * (d * g * f / (4.0 * l.z * v.z))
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
    ),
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
