//! The cosine-power family as BRDFs: `f = diffuse/π + specular · f_a(N·H)` with
//! `f_a = max(0, (n/a)(N·H − 1) + 1)^a`, `a = 2, 4, …, 64`, unnormalised (Lyon 1993, Apple TR #43;
//! the paper's reference \[8\]). `f_16` is the paper's accurate stand-in for Blinn, `f_4` its cheap one.
//! Sampled through the half vector with density exactly proportional to `f_a(c)`, inverted in
//! closed form ([`crate::sampling::cosine_power`], which states the derivation).

use crate::lobe::{CosinePower, cosine_power};
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};
use crate::sampling::cosine_power::CosinePowerSampler;
use crate::sampling::half_vector::HalfVectorDensity;

macro_rules! cosine_power_model {
    ($info:ident, $squarings:literal, $id:literal, $name:literal) => {
        pub const $info: ModelInfo = ModelInfo {
            id: $id,
            name: $name,
            source: "diffuse/π + specular·max(0, (n/a)(N·H − 1) + 1)^a, unnormalised; Lyon 1993",
            reciprocal: true,
            energy_normalised: false,
            anisotropic: false,
            params: SHININESS_LOBE_PARAMS,
            build: |values| {
                build_shininess_lobe(values, cosine_power::<$squarings, f32>, |n| {
                    HalfVectorDensity::CosinePower(CosinePowerSampler::single(
                        CosinePower::ALL[$squarings - 1],
                        n,
                    ))
                })
            },
        };
    };
}

cosine_power_model!(F2, 1, "f2", "cosine-power f_2");
cosine_power_model!(F4, 2, "f4", "cosine-power f_4");
cosine_power_model!(F8, 3, "f8", "cosine-power f_8");
cosine_power_model!(F16, 4, "f16", "cosine-power f_16");
cosine_power_model!(F32, 5, "f32", "cosine-power f_32");
cosine_power_model!(F64, 6, "f64", "cosine-power f_64");
