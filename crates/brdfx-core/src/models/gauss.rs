//! The Gaussian lobe: `f = diffuse/π + specular · exp(−n γ²/2)`, `γ = acos(N·H)`, unnormalised;
//! matches `(N·H)^n` near the peak since `ln cos γ ≈ −γ²/2` (the paper's survey; Blinn 1977 "D3").

use crate::lobe::gauss;
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};

pub const INFO: ModelInfo = ModelInfo {
    id: "gauss",
    name: "Gaussian exp(−nγ²/2)",
    source: "diffuse/π + specular·exp(−n·acos(N·H)²/2), unnormalised; Blinn 1977, the paper's survey",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: SHININESS_LOBE_PARAMS,
    build: |values| build_shininess_lobe(values, gauss::<f32>),
};
