//! Blinn(-Phong): `f = diffuse/π + specular · (N·H)^n`, unnormalised as the paper uses it
//! (J. F. Blinn, "Models of light reflection for computer synthesized pictures", SIGGRAPH 1977).
//! Evaluated with `powf`: the reference every approximation is measured against. Sampled through
//! the half vector with density `(n + 1) c^n`, inverted with `powf` (`HalfVectorDensity::Power`).

use crate::lobe::blinn;
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};
use crate::sampling::half_vector::HalfVectorDensity;

pub const INFO: ModelInfo = ModelInfo {
    id: "blinn",
    name: "Blinn-Phong (N·H)^n",
    source: "diffuse/π + specular·(N·H)^n, unnormalised; Blinn 1977",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: SHININESS_LOBE_PARAMS,
    build: |values| build_shininess_lobe(values, blinn::<f32>, |n| HalfVectorDensity::Power { n }),
};
