//! The Gaussian lobe: `f = diffuse/π + specular · exp(−n γ²/2)`, `γ = acos(N·H)`, unnormalised;
//! matches `(N·H)^n` near the peak since `ln cos γ ≈ −γ²/2` (the paper's survey; Blinn 1977 "D3").
//! Sampled through the half vector with a truncated Rayleigh density in `γ`,
//! `∝ γ exp(−nγ²/2)`, inverted analytically (`HalfVectorDensity::Rayleigh`): within a factor
//! `π/2` of proportional to the lobe per solid angle, so no table is needed.

use crate::lobe::gauss;
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};
use crate::sampling::half_vector::HalfVectorDensity;

pub const INFO: ModelInfo = ModelInfo {
    id: "gauss",
    name: "Gaussian exp(−nγ²/2)",
    source: "diffuse/π + specular·exp(−n·acos(N·H)²/2), unnormalised; Blinn 1977, the paper's survey",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: SHININESS_LOBE_PARAMS,
    build: |values| {
        build_shininess_lobe(values, gauss::<f32>, |n| HalfVectorDensity::Rayleigh { n })
    },
};
