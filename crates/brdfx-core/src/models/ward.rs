//! Ward's anisotropic Gaussian model (G. J. Ward, "Measuring and modeling anisotropic
//! reflection", SIGGRAPH 1992), in the form of Walter's "Notes on the Ward BRDF" (2005):
//! `f = diffuse/π + specular · exp(−tan²θh (cos²φh/αx² + sin²φh/αy²)) / (4π αx αy √(cosθi cosθo))`.
//! The lobe integrates to about 1 at normal incidence but is not bounded at grazing angles, so it
//! is not declared energy-normalised. `ward` is the isotropic case `αx = αy = α`.
//!
//! Sampled ([`SamplingPlan`]) as a one-sample mixture of cosine-weighted directions and Walter's
//! (2005) half-vector sampling, density `D_Beckmann(H; αx, αy) cos θh` (his eqs. 6–9, anisotropic
//! included); albedo estimates `A_d = mean(diffuse)`, `A_s = mean(specular)` (the lobe integrates
//! to about 1 at normal incidence).

use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use crate::vector_math::exp;
use glam::Vec3;
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct Ward {
    pub alpha_x: f32,
    pub alpha_y: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Brdf for Ward {
    /// The exponential is [`crate::vector_math::exp`], so that `f_columns` vectorises.
    #[inline(always)]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let h = l + v; // unnormalised: the exponent is a ratio
        let exponent = ((h.x / self.alpha_x).powi(2) + (h.y / self.alpha_y).powi(2)) / (h.z * h.z);
        let lobe = exp(-exponent) / (4.0 * PI * self.alpha_x * self.alpha_y * (l.z * v.z).sqrt());
        lambert_term(self.diffuse) + self.specular * lobe
    }

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan {
            diffuse_albedo: mean(self.diffuse),
            specular_albedo: mean(self.specular),
            view_factor: ViewFactor::One,
            strategy: SpecularStrategy::Beckmann {
                alpha_x: self.alpha_x,
                alpha_y: self.alpha_y,
            },
        }
    }
}

const ALPHA_RANGE: (f32, f32) = (0.01, 1.0);

/// The admissible `α`: any RMS slope the formula evaluates finitely, from mirror-like
/// (`10⁻⁴`) to slopes above 1 (facets steeper than 45°, as foams and fabrics measure).
const ALPHA_ADMISSIBLE: (f32, f32) = (1e-4, 2.0);

const ISO_PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "alpha",
        "RMS facet slope α",
        ALPHA_RANGE.0,
        ALPHA_RANGE.1,
        0.15,
    )
    .admitting(ALPHA_ADMISSIBLE.0, ALPHA_ADMISSIBLE.1),
    DIFFUSE,
    SPECULAR,
];

const ANISO_PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "alpha_x",
        "RMS slope along the tangent X",
        ALPHA_RANGE.0,
        ALPHA_RANGE.1,
        0.1,
    )
    .admitting(ALPHA_ADMISSIBLE.0, ALPHA_ADMISSIBLE.1),
    ParamSpec::float(
        "alpha_y",
        "RMS slope along the bitangent Y",
        ALPHA_RANGE.0,
        ALPHA_RANGE.1,
        0.3,
    )
    .admitting(ALPHA_ADMISSIBLE.0, ALPHA_ADMISSIBLE.1),
    DIFFUSE,
    SPECULAR,
];

fn build(values: &ParamValues, alpha_x: &str, alpha_y: &str) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(Ward {
        alpha_x: values.float(alpha_x),
        alpha_y: values.float(alpha_y),
        diffuse: values.colour("diffuse"),
        specular: values.colour("specular"),
    }))
}

pub const ISOTROPIC: ModelInfo = ModelInfo {
    id: "ward",
    name: "Ward (isotropic)",
    source: "diffuse/π + specular·exp(−tan²θh/α²)/(4πα²√(cosθi cosθo)); Ward 1992, Walter 2005",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: ISO_PARAMS,
    build: |values| build(values, "alpha", "alpha"),
};

pub const ANISOTROPIC: ModelInfo = ModelInfo {
    id: "ward_aniso",
    name: "Ward (anisotropic)",
    source: "diffuse/π + specular·exp(−tan²θh(cos²φh/αx²+sin²φh/αy²))/(4παxαy√(cosθi cosθo)); Ward 1992",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: true,
    params: ANISO_PARAMS,
    build: |values| build(values, "alpha_x", "alpha_y"),
};
