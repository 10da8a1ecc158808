//! Schlick's rational lobe: `f = diffuse/π + specular · c/(n − n c + c)`, `c = N·H`,
//! unnormalised (C. Schlick, "A Fast Alternative to Phong's Specular Model", Graphics Gems IV, 1994).

use crate::lobe::schlick;
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};

pub const INFO: ModelInfo = ModelInfo {
    id: "schlick",
    name: "Schlick rational c/(n − nc + c)",
    source: "diffuse/π + specular·c/(n − n c + c), unnormalised; Schlick 1994 (Graphics Gems IV)",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: SHININESS_LOBE_PARAMS,
    build: |values| build_shininess_lobe(values, schlick::<f32>),
};
