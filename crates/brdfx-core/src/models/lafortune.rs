//! The energy-normalised Phong of Lewis (1994) and Lafortune & Willems (1994):
//! `f = diffuse/π + specular · (n + 2)/(2π) · max(0, R·V)^n`. Energy-conserving when
//! `diffuse + specular ≤ 1` (Lafortune & Willems, KU Leuven CW197). Sampled as Phong is, around
//! the mirror direction (Lafortune & Willems 1994), with the specular albedo estimate scaled by
//! the normalisation `(n+2)/(2π)`.

use super::phong::{Phong, mirror_lobe, read};
use crate::columns::{Power, PowerFormula, power_formula_evaluation};
use crate::model::{Brdf, DIFFUSE, ModelInfo, SHININESS, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::plan::SamplingPlan;
use glam::Vec3;
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct Lafortune(pub Phong);

impl PowerFormula for Lafortune {
    #[inline(always)]
    fn eval_with_pow<P: Power>(&self, l: Vec3, v: Vec3) -> Vec3 {
        let p = &self.0;
        let norm = self.scale();
        lambert_term(p.diffuse) + p.specular * (norm * mirror_lobe::<P>(l, v, p.n))
    }
}

impl Brdf for Lafortune {
    power_formula_evaluation!();

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        self.0.plan(self.scale())
    }
}

impl Lafortune {
    /// The lobe's normalisation `(n+2)/(2π)`.
    #[inline(always)]
    fn scale(&self) -> f32 {
        (self.0.n + 2.0) / (2.0 * PI)
    }
}

/// Phong's parameters, but `specular` is a reflectance (normalised lobe), in `[0, 1]`.
const PARAMS: &[ParamSpec] = &[SHININESS, DIFFUSE, SPECULAR];

pub const INFO: ModelInfo = ModelInfo {
    id: "lafortune",
    name: "Lewis/Lafortune normalised Phong",
    source: "diffuse/π + specular·(n+2)/(2π)·max(0, R·V)^n; Lewis 1994, Lafortune & Willems 1994",
    reciprocal: true,
    energy_normalised: true,
    anisotropic: false,
    params: PARAMS,
    build: |values: &ParamValues| -> Result<Box<dyn Brdf>, ParamError> {
        Ok(Box::new(Lafortune(read(values))))
    },
};
