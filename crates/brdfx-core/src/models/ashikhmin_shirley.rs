//! Ashikhmin & Shirley's anisotropic Phong model ("An Anisotropic Phong BRDF Model", JGT 2000),
//! specular plus its coupled diffuse:
//! `f_s = √((nu+1)(nv+1))/(8π) · (N·H)^((nu cos²φh + nv sin²φh)/(1 − (N·H)²)) / ((H·L) max(N·L, N·V)) · F(H·L)`
//! with Schlick's `F = Rs + (1 − Rs)(1 − H·L)^5`, and
//! `f_d = 28 Rd/(23π) (1 − Rs)(1 − (1 − N·L/2)^5)(1 − (1 − N·V/2)^5)`.
//! `Rs` is the `specular` colour, `Rd` the `diffuse` colour; `nu` runs along the tangent X.
//!
//! Sampled ([`SamplingPlan`]) as a one-sample mixture of cosine-weighted directions and the
//! paper's own anisotropic half-vector sampling (Ashikhmin & Shirley 2000, eq. 9 and §5), with
//! albedo estimates `A_d = mean(Rd (1 − Rs))`, `A_s = mean(F(N·V))`.

use crate::columns::{Power, PowerFormula, power_formula_evaluation};
use crate::microfacet::fresnel_schlick;
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR};
use crate::params::{ParamError, ParamSpec, ParamValue, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use glam::Vec3;
use std::f32::consts::PI;

#[derive(Clone, Copy, Debug)]
pub struct AshikhminShirley {
    pub nu: f32,
    pub nv: f32,
    pub rd: Vec3,
    pub rs: Vec3,
}

#[inline(always)]
fn pow5(x: f32) -> f32 {
    x * x * x * x * x
}

impl PowerFormula for AshikhminShirley {
    #[inline(always)]
    fn eval_with_pow<P: Power>(&self, l: Vec3, v: Vec3) -> Vec3 {
        let h = (l + v).normalize();
        let sin2 = h.x * h.x + h.y * h.y;
        let exponent = if sin2 > 1e-12 {
            (self.nu * h.x * h.x + self.nv * h.y * h.y) / sin2
        } else {
            0.5 * (self.nu + self.nv)
        };
        let hl = h.dot(l).max(1e-6);
        let norm = ((self.nu + 1.0) * (self.nv + 1.0)).sqrt() / (8.0 * PI);
        let lobe = norm * P::pow(h.z, exponent) / (hl * l.z.max(v.z));
        let specular = fresnel_schlick(self.rs, hl) * lobe;
        let diffuse = self.rd
            * (Vec3::ONE - self.rs)
            * (28.0 / (23.0 * PI))
            * (1.0 - pow5(1.0 - 0.5 * l.z))
            * (1.0 - pow5(1.0 - 0.5 * v.z));
        specular + diffuse
    }
}

impl Brdf for AshikhminShirley {
    power_formula_evaluation!();

    /// `mean(F(N·V))` is Schlick's Fresnel of `mean(Rs)` (the formula is affine in `Rs`).
    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan {
            diffuse_albedo: mean(self.rd * (Vec3::ONE - self.rs)),
            specular_albedo: 1.0,
            view_factor: ViewFactor::Schlick { f0: mean(self.rs) },
            strategy: SpecularStrategy::AshikhminShirley {
                nu: self.nu,
                nv: self.nv,
            },
        }
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "nu",
        "Phong exponent along the tangent X",
        1.0,
        10000.0,
        100.0,
    )
    .admitting(1.0, 1e6),
    ParamSpec::float(
        "nv",
        "Phong exponent along the bitangent Y",
        1.0,
        10000.0,
        500.0,
    )
    .admitting(1.0, 1e6),
    ParamSpec {
        description: "Rd, diffuse reflectance (linear RGB)",
        default: ParamValue::Colour([0.5, 0.5, 0.5]),
        ..DIFFUSE
    },
    ParamSpec {
        description: "Rs, specular reflectance at normal incidence (linear RGB)",
        default: ParamValue::Colour([0.05, 0.05, 0.05]),
        ..SPECULAR
    },
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(AshikhminShirley {
        nu: values.float("nu"),
        nv: values.float("nv"),
        rd: values.colour("diffuse"),
        rs: values.colour("specular"),
    }))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "ashikhmin_shirley",
    name: "Ashikhmin-Shirley (anisotropic)",
    source: "anisotropic Phong specular with Schlick F plus coupled diffuse; Ashikhmin & Shirley 2000",
    reciprocal: true,
    energy_normalised: true,
    anisotropic: true,
    params: PARAMS,
    build,
};
