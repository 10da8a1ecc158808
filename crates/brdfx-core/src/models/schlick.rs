//! Schlick's rational lobe: `f = diffuse/π + specular · c/(n − n c + c)`, `c = N·H`,
//! unnormalised (C. Schlick, "A Fast Alternative to Phong's Specular Model", Graphics Gems IV, 1994).
//! Sampled through the half vector with density `∝ 1/(n − (n − 1)c)` (the lobe divided by `c`),
//! inverted analytically as `c = 1 − expm1(u ln n)/(n − 1)` (`HalfVectorDensity::Schlick`;
//! brdfx's inversion, as no published one for this lobe was found), so no table is needed.

use crate::lobe::schlick;
use crate::model::{ModelInfo, SHININESS_LOBE_PARAMS, build_shininess_lobe};
use crate::sampling::half_vector::HalfVectorDensity;

pub const INFO: ModelInfo = ModelInfo {
    id: "schlick",
    name: "Schlick rational c/(n − nc + c)",
    source: "diffuse/π + specular·c/(n − n c + c), unnormalised; Schlick 1994 (Graphics Gems IV)",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: SHININESS_LOBE_PARAMS,
    build: |values| {
        build_shininess_lobe(values, schlick::<f32>, |n| HalfVectorDensity::Schlick { n })
    },
};
