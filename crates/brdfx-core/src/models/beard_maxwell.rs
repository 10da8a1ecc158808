//! The Beard-Maxwell model (J. R. Maxwell, J. Beard et al., "Bidirectional reflectance model
//! validation and utilization", AFAL-TR-73-303, 1973) in the form of Westlund & Meyer
//! ("Applying appearance standards to light reflection models", GI 2002, eq. 10):
//!
//! `f = [R(β)/R(0)] · ρ_fs(θN) cos²θN/(cosθi cosθo) · SO(θN, β; τ, Ω) + ρD + 2ρV/(cosθi + cosθo)`
//!
//! * `θN = angle(N, H)`, `β = angle(L, H)` (half the bistatic angle);
//! * `R` is the unpolarised Fresnel reflectance for the complex index `n − i k`;
//! * the first-surface distribution is the Gaussian `ρ_fs(θN) = B·exp(−(θN/S)²)` (as one public
//!   reimplementation writes it; NEF fits use other shapes), scaled by the `specular` colour;
//! * `SO = (1 + (θN/Ω) e^(−2β/τ)) / (1 + θN/Ω)`, the shadowing/obscuration function as NIST
//!   SCATMECH implements it (`Maxwell_Beard_Shadow_Function`); `τ` and `Ω` are in **radians**
//!   here (SCATMECH's code; its HTML docs say degrees);
//! * `ρD = diffuse/π` (Lambertian volume term) and `ρV` the directional-diffuse volume term, sr⁻¹.
//!
//! No analytic inverse exists for the whole model, so it is sampled by a table
//! ([`TabulatedSampler`], 16 view bins × 64 × 64 cells of `mean(f) cos θ`, see its module),
//! built on first use and shared by clones of the material.

use crate::columns::{EvalLocal, PairColumns, RgbColumns, eval_columns};
use crate::microfacet::fresnel_conductor;
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy};
use crate::sampling::tabulated::{TableResolution, TabulatedSampler};
use crate::vector_math::{angle_between, exp};
use glam::Vec3;
use std::sync::{Arc, OnceLock};

#[derive(Clone, Debug)]
pub struct BeardMaxwell {
    pub n: f32,
    pub k: f32,
    pub b: f32,
    pub s: f32,
    pub tau: f32,
    pub omega: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
    pub volume: Vec3,
    /// The tabulated sampler, built on the first `sample` or `pdf`.
    pub table: Arc<OnceLock<TabulatedSampler>>,
}

/// The shadowing/obscuration function `SO(θN, β; τ, Ω)`, all angles in radians.
#[inline(always)]
pub fn shadowing_obscuration(theta_n: f32, beta: f32, tau: f32, omega: f32) -> f32 {
    let t = theta_n / omega;
    (1.0 + t * exp(-2.0 * beta / tau)) / (1.0 + t)
}

impl Brdf for BeardMaxwell {
    /// Vectorised: the angles and exponentials are [`crate::vector_math`]'s, in plain arithmetic.
    fn f_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        eval_columns(pairs, out, EvalLocal(self));
    }

    /// Always inlined, so that the loop of `f_columns` vectorises it.
    #[inline(always)]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let h = (l + v).normalize();
        let cos_n = h.z.clamp(-1.0, 1.0);
        let theta_n = angle_between(h, Vec3::Z);
        // β = angle(L, H) = half the angle between L and V; written symmetrically in L and V
        // so that f stays reciprocal in floating point.
        let beta = 0.5 * angle_between(l, v);
        let cos_beta = (0.5 * (l + v).length()).min(1.0);
        let fresnel_ratio = fresnel_conductor(cos_beta, self.n, self.k)
            / fresnel_conductor(1.0, self.n, self.k).max(1e-8);
        let rho_fs = self.b * exp(-(theta_n / self.s).powi(2));
        let first_surface = fresnel_ratio * rho_fs * cos_n * cos_n / (l.z * v.z)
            * shadowing_obscuration(theta_n, beta, self.tau, self.omega);
        self.specular * first_surface
            + lambert_term(self.diffuse)
            + self.volume * (2.0 / (l.z + v.z))
    }

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan::only(SpecularStrategy::Tabulated(self.table()))
    }
}

impl BeardMaxwell {
    /// The tabulated sampler (built on first use).
    pub fn table(&self) -> &TabulatedSampler {
        self.table.get_or_init(|| {
            TabulatedSampler::build(TableResolution::DEFAULT, |l, v| mean(self.f(l, v)))
        })
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "n",
        "real part of the surface's refractive index",
        1.01,
        5.0,
        1.5,
    ),
    ParamSpec::float(
        "k",
        "extinction coefficient (imaginary part of the index)",
        0.0,
        10.0,
        0.0,
    ),
    ParamSpec::float(
        "b",
        "height B of the first-surface distribution (sr⁻¹)",
        0.0,
        100.0,
        1.0,
    ),
    ParamSpec::float(
        "s",
        "width S of the first-surface distribution (radians)",
        0.01,
        1.5,
        0.2,
    ),
    ParamSpec::float("tau", "shadowing parameter τ (radians)", 0.01, 10.0, 0.25),
    ParamSpec::float(
        "omega",
        "obscuration parameter Ω (radians)",
        0.01,
        10.0,
        0.7,
    ),
    DIFFUSE,
    SPECULAR,
    ParamSpec::colour(
        "volume",
        "ρV, directional-diffuse volume reflectance (sr⁻¹)",
        [0.0, 0.0, 0.0],
    ),
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(BeardMaxwell {
        n: values.float("n"),
        k: values.float("k"),
        b: values.float("b"),
        s: values.float("s"),
        tau: values.float("tau"),
        omega: values.float("omega"),
        diffuse: values.colour("diffuse"),
        specular: values.colour("specular"),
        volume: values.colour("volume"),
        table: Arc::default(),
    }))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "beard_maxwell",
    name: "Beard-Maxwell",
    source: "R(β)/R(0)·ρfs cos²θN/(cosθi cosθo)·SO + ρD + 2ρV/(cosθi+cosθo); Maxwell et al. 1973, Westlund & Meyer 2002",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: PARAMS,
    build,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shadowing_obscuration_limits() {
        // At β = 0 nothing is shadowed; at the normal (θN = 0) SO = 1 whatever β.
        assert!((shadowing_obscuration(0.4, 0.0, 0.25, 0.7) - 1.0).abs() < 1e-6);
        assert!((shadowing_obscuration(0.0, 1.0, 0.25, 0.7) - 1.0).abs() < 1e-6);
        // Large β: SO → 1/(1 + θN/Ω). SCATMECH defaults Ω = 0.7, τ = 0.25.
        let so = shadowing_obscuration(0.7, 1.5, 0.25, 0.7);
        assert!((so - (1.0 + (-12.0f32).exp()) / 2.0).abs() < 1e-6);
    }
}
