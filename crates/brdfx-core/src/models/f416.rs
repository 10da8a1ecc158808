//! The paper's combined model: `f = diffuse/π + specular · f_416(N·H)`, unnormalised, where
//! `f_416` is `f_4` in the highlight's epicentre (`γ ≤ merge(n)`), `f_16` in the attenuation
//! zone and zero past `lim(n)` (Romanyuk et al. 2023; see `docs/paper.md` §4).
//! The `join` parameter picks how `merge(n)` is found (exact `x*`, the published Chebyshev
//! pieces, or their power-of-two form). Sampled through the half vector with density exactly
//! proportional to the lobe, each piece inverted in closed form and the piece picked by the
//! pieces' integrals ([`crate::sampling::cosine_power`], which states the derivation).

use crate::batch::{dispatch_two_piece, two_piece_at};
use crate::columns::{Guards, PairsAndValues};
use crate::join::JoinRule;
use crate::lobe::{TwoPieceLobe, lobe_x};
use crate::model::{
    Brdf, DIFFUSE, DiffusePlusLobe, HalfVectorLobe, LOBE_SCALE, ModelInfo, SHININESS, lambert_term,
};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::cosine_power::CosinePowerSampler;
use crate::sampling::half_vector::HalfVectorDensity;
use glam::Vec3;

/// [`HalfVectorLobe::diffuse_plus`] of a two-piece lobe with members `2^NEAR`, `2^FAR`.
fn two_piece_pairs<const NEAR: u32, const FAR: u32>(
    lobe: &TwoPieceLobe,
    diffuse: Vec3,
    specular: Vec3,
    data: PairsAndValues<'_>,
    guards: Guards,
) {
    let (n, x_merge) = (lobe.n, lobe.x_merge);
    guards.run(data, |l: Vec3, v: Vec3| {
        let x = lobe_x((l + v).normalize().z, n);
        lambert_term(diffuse) + specular * two_piece_at::<NEAR, FAR>(x, x_merge)
    });
}

impl HalfVectorLobe for TwoPieceLobe {
    /// `eval` picks its members at run time (a `match` per call), which does not vectorise:
    /// here the members are dispatched once and each pair runs `batch`'s branch-free form,
    /// equal to `eval` within float rounding.
    fn diffuse_plus(
        &self,
        diffuse: Vec3,
        specular: Vec3,
        data: PairsAndValues<'_>,
        guards: Guards,
    ) {
        dispatch_two_piece!(two_piece_pairs, self, self, diffuse, specular, data, guards);
    }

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

const PARAMS: &[ParamSpec] = &[SHININESS, JOIN, DIFFUSE, LOBE_SCALE];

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
