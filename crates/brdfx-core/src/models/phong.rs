//! Phong's mirror lobe, `f = diffuse/π + specular · max(0, R·V)^n` with `R` the mirror of `L`
//! about the normal, unnormalised (B. T. Phong, "Illumination for computer generated pictures",
//! CACM 1975). Reciprocal, since `mirror(L)·V = mirror(V)·L`.
//!
//! Sampled as a one-sample mixture ([`LobeMixture`](crate::sampling::mixture::LobeMixture)) of cosine-weighted directions and the lobe
//! itself around the mirror direction `R = mirror(V)`, density `(n+1)/(2π) (R·L)^n` (Lafortune &
//! Willems 1994; draws behind the horizon are lost). Albedo estimates: `A_d = mean(diffuse)`,
//! `A_s = mean(specular) · k · min(2π/(n+1) · N·V, π)` with `k` the lobe's scale (1 here,
//! `(n+2)/(2π)` for Lafortune): `∫ (R·L)^n cos θ_L dω ≈ cos θ_R · 2π/(n+1)` for a narrow lobe.

use crate::columns::{Power, PowerFormula, power_formula_evaluation};
use crate::geometry::mirror;
use crate::model::{Brdf, DIFFUSE, LOBE_SCALE, ModelInfo, SHININESS, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use glam::Vec3;

/// `max(0, R·V)^n`: the cosine of the angle between `V` and the mirror direction of `L`, powered
/// by `P` (see [`PowerFormula`]).
#[inline]
pub fn mirror_lobe<P: Power>(l: Vec3, v: Vec3, n: f32) -> f32 {
    P::pow(mirror(l).dot(v).clamp(0.0, 1.0), n)
}

#[derive(Clone, Copy, Debug)]
pub struct Phong {
    pub n: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl PowerFormula for Phong {
    #[inline(always)]
    fn eval_with_pow<P: Power>(&self, l: Vec3, v: Vec3) -> Vec3 {
        lambert_term(self.diffuse) + self.specular * mirror_lobe::<P>(l, v, self.n)
    }
}

impl Brdf for Phong {
    power_formula_evaluation!();

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        self.plan(1.0)
    }
}

impl Phong {
    /// A mixture of cosine-weighted directions and the mirror lobe (Lafortune & Willems
    /// 1994), the specular lobe scaled by `lobe_scale`: `A_d = mean(diffuse)`,
    /// `A_s = mean(specular) · lobe_scale · min(2π cos θ_V/(n + 1), π)`.
    pub(crate) fn plan(&self, lobe_scale: f32) -> SamplingPlan<'static> {
        SamplingPlan {
            diffuse_albedo: mean(self.diffuse),
            specular_albedo: mean(self.specular) * lobe_scale,
            view_factor: ViewFactor::MirrorLobe { n: self.n },
            strategy: SpecularStrategy::MirrorLobe { n: self.n },
        }
    }
}

const PARAMS: &[ParamSpec] = &[SHININESS, DIFFUSE, LOBE_SCALE];

pub(crate) fn read(values: &ParamValues) -> Phong {
    Phong {
        n: values.float("n"),
        diffuse: values.colour("diffuse"),
        specular: values.colour("specular"),
    }
}

pub const INFO: ModelInfo = ModelInfo {
    id: "phong",
    name: "Phong (R·V)^n",
    source: "diffuse/π + specular·max(0, R·V)^n, unnormalised; Phong 1975",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: PARAMS,
    build: |values: &ParamValues| -> Result<Box<dyn Brdf>, ParamError> {
        Ok(Box::new(read(values)))
    },
};
