//! The generalisation `f_ab` of `f_416`: any two members `f_a` (epicentre) and `f_b`
//! (attenuation zone), `a < b`, joined where `f_b − f_a = δ = 1/128` (brdfx's own extension;
//! it answers whether 4 and 16 are the best pair). Unnormalised, diffuse/π added. Sampled as
//! `f416` is, exactly ([`crate::sampling::cosine_power`]).

use crate::join::JoinRule;
use crate::lobe::{CosinePower, TwoPieceLobe};
use crate::model::{Brdf, DIFFUSE, DiffusePlusLobe, LOBE_SCALE, ModelInfo, SHININESS};
use crate::params::{ParamError, ParamSpec, ParamValues};

const EXPONENTS: &[&str] = &["2", "4", "8", "16", "32", "64"];

const PARAMS: &[ParamSpec] = &[
    SHININESS,
    ParamSpec::choice("a", "exponent of the epicentre member f_a", EXPONENTS, 1),
    ParamSpec::choice(
        "b",
        "exponent of the attenuation member f_b (b > a)",
        EXPONENTS,
        3,
    ),
    DIFFUSE,
    LOBE_SCALE,
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    let near = CosinePower::ALL[values.choice("a")];
    let far = CosinePower::ALL[values.choice("b")];
    if near >= far {
        return Err(ParamError::OutOfRange {
            name: "b".to_string(),
            reason: format!("b = {} must exceed a = {}", far.exponent(), near.exponent()),
        });
    }
    let lobe = TwoPieceLobe::new(near, far, values.float("n"), JoinRule::Exact);
    Ok(Box::new(DiffusePlusLobe::from_values(values, lobe)))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "fab",
    name: "combined f_ab (two cosine-power members)",
    source: "diffuse/π + specular·{f_a if x ≤ x*_ab; f_b}; brdfx generalisation of Romanyuk et al. 2023",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: PARAMS,
    build,
};
