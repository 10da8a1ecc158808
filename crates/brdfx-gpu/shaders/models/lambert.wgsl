// Lambert: diffuse/pi (Lambert 1760).
// params: diffuse@0
fn brdf_lambert_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    return lambert_term(param_rgb(p, 0u));
}
