//! The paper's combined model: `f = diffuse/π + specular · f_416(N·H)`, unnormalised, where
//! `f_416` is `f_4` in the highlight's epicentre (`γ ≤ merge(n)`), `f_16` in the attenuation
//! zone and zero past `lim(n)` (Romanyuk et al. 2023; see `docs/paper.md` §4).
//! The `join` parameter picks how `merge(n)` is found (exact `x*`, the published Chebyshev
//! pieces, or their power-of-two form). Sampled through the half vector with density exactly
//! proportional to the lobe, each piece inverted in closed form and the piece picked by the
//! pieces' integrals ([`crate::sampling::cosine_power`], which states the derivation).

use crate::join::JoinRule;
use crate::lobe::TwoPieceLobe;
use crate::model::{
    Brdf, DIFFUSE, DiffusePlusLobe, HalfVectorLobe, ModelInfo, SHININESS, SPECULAR,
};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::cosine_power::CosinePowerSampler;
use crate::sampling::half_vector::HalfVectorDensity;

impl HalfVectorLobe for TwoPieceLobe {
    #[inline]
    fn eval(&self, c: f32) -> f32 {
        TwoPieceLobe::eval(self, c)
    }

    /// `[x_merge]`: the join, found once per material rather than per evaluation.
    fn shader_constants(&self) -> Vec<f32> {
        vec![self.x_merge]
    }

    /// Exactly proportional to the lobe: [`CosinePowerSampler::two_piece`].
    fn density(&self) -> HalfVectorDensity {
        HalfVectorDensity::CosinePower(CosinePowerSampler::two_piece(
            self.near,
            self.far,
            self.n,
            self.x_merge,
        ))
    }
}

/// The `join` parameter shared by the combined lobes.
pub const JOIN: ParamSpec = ParamSpec::choice(
    "join",
    "how merge(n) is found: exact x*, the paper's Chebyshev pieces, or their power-of-two form",
    JoinRule::NAMES,
    0,
);

const PARAMS: &[ParamSpec] = &[SHININESS, JOIN, DIFFUSE, SPECULAR];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    let lobe = TwoPieceLobe::f416(
        values.float("n"),
        JoinRule::from_index(values.choice("join")),
    );
    Ok(Box::new(DiffusePlusLobe::from_values(values, lobe)))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "f416",
    name: "combined f_416 (Romanyuk et al. 2023)",
    source: "diffuse/π + specular·{f_4 if γ ≤ merge(n); f_16 if γ ≤ lim(n); 0}; Romanyuk et al. 2023",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: PARAMS,
    build,
};
