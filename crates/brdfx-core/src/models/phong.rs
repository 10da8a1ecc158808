//! Phong's mirror lobe, `f = diffuse/π + specular · max(0, R·V)^n` with `R` the mirror of `L`
//! about the normal, unnormalised (B. T. Phong, "Illumination for computer generated pictures",
//! CACM 1975). Reciprocal, since `mirror(L)·V = mirror(V)·L`.
//!
//! Sampled as a one-sample mixture ([`LobeMixture`]) of cosine-weighted directions and the lobe
//! itself around the mirror direction `R = mirror(V)`, density `(n+1)/(2π) (R·L)^n` (Lafortune &
//! Willems 1994; draws behind the horizon are lost). Albedo estimates: `A_d = mean(diffuse)`,
//! `A_s = mean(specular) · k · min(2π/(n+1) · N·V, π)` with `k` the lobe's scale (1 here,
//! `(n+2)/(2π)` for Lafortune): `∫ (R·L)^n cos θ_L dω ≈ cos θ_R · 2π/(n+1)` for a narrow lobe.

use crate::geometry::mirror;
use crate::model::{Brdf, DIFFUSE, ModelInfo, SHININESS, SPECULAR, lambert_term, sample_towards};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::Sample;
use crate::sampling::microfacet::{cosine_lobe_around, cosine_lobe_around_pdf};
use crate::sampling::mixture::{LobeMixture, mean};
use glam::Vec3;
use std::f32::consts::PI;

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

    fn sample_local(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        sample_towards(self, v, self.sample_direction(v, u, 1.0))
    }

    fn pdf_local(&self, v: Vec3, l: Vec3) -> f32 {
        self.direction_pdf(v, l, 1.0)
    }
}

impl Phong {
    fn mixture(&self, v: Vec3, lobe_scale: f32) -> LobeMixture {
        let lobe_albedo = (2.0 * PI / (self.n + 1.0) * v.z).min(PI);
        LobeMixture::from_albedos(
            mean(self.diffuse),
            mean(self.specular) * lobe_scale * lobe_albedo,
        )
    }

    /// A direction from the mixture, the specular lobe scaled by `lobe_scale`.
    pub(crate) fn sample_direction(&self, v: Vec3, u: [f32; 2], lobe_scale: f32) -> Option<Vec3> {
        self.mixture(v, lobe_scale)
            .sample(u, |u| Some(cosine_lobe_around(mirror(v), self.n, u)))
    }

    /// The density of [`Self::sample_direction`].
    pub(crate) fn direction_pdf(&self, v: Vec3, l: Vec3, lobe_scale: f32) -> f32 {
        self.mixture(v, lobe_scale)
            .pdf(l, || cosine_lobe_around_pdf(mirror(v), self.n, l))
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
