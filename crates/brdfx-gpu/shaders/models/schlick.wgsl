// Schlick's rational lobe: diffuse/pi + specular * c/(n - n c + c), c = N.H (Schlick 1994).
// params: n@0 diffuse@1 specular@4
fn brdf_schlick_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    return lambert_term(param_rgb(p, 1u)) + param_rgb(p, 4u) * lobe_schlick(half_cosine(L, V), param(p, 0u));
}
