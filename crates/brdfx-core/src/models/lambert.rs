//! Lambert's diffuse BRDF, `f = diffuse/π` (J. H. Lambert, *Photometria*, 1760).
//! Energy-normalised: the directional albedo equals `diffuse`. Sampled by the trait's default,
//! cosine-weighted hemisphere sampling (Malley's method), which is exactly proportional to
//! `f cos θ`: every weight equals `diffuse`.

use crate::model::{Brdf, DIFFUSE, ModelInfo, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use glam::Vec3;

#[derive(Clone, Copy, Debug)]
pub struct Lambert {
    pub diffuse: Vec3,
}

impl Brdf for Lambert {
    #[inline]
    fn eval_local(&self, _l: Vec3, _v: Vec3) -> Vec3 {
        lambert_term(self.diffuse)
    }
}

const PARAMS: &[ParamSpec] = &[ParamSpec {
    default: crate::params::ParamValue::Colour([0.8, 0.8, 0.8]),
    ..DIFFUSE
}];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(Lambert {
        diffuse: values.colour("diffuse"),
    }))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "lambert",
    name: "Lambert",
    source: "diffuse/π; Lambert 1760",
    reciprocal: true,
    energy_normalised: true,
    anisotropic: false,
    params: PARAMS,
    build,
};
