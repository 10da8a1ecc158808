//! Phong's mirror lobe, `f = diffuse/π + specular · max(0, R·V)^n` with `R` the mirror of `L`
//! about the normal, unnormalised (B. T. Phong, "Illumination for computer generated pictures",
//! CACM 1975). Reciprocal, since `mirror(L)·V = mirror(V)·L`.

use crate::geometry::mirror;
use crate::model::{Brdf, DIFFUSE, ModelInfo, SHININESS, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use glam::Vec3;

/// `max(0, R·V)^n`: the cosine of the angle between `V` and the mirror direction of `L`, powered.
pub fn mirror_lobe(l: Vec3, v: Vec3, n: f32) -> f32 {
    mirror(l).dot(v).clamp(0.0, 1.0).powf(n)
}

#[derive(Clone, Copy, Debug)]
pub struct Phong {
    pub n: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Brdf for Phong {
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        lambert_term(self.diffuse) + self.specular * mirror_lobe(l, v, self.n)
    }
}

pub(crate) const PARAMS: &[ParamSpec] = &[SHININESS, DIFFUSE, SPECULAR];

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
