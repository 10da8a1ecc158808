// The Gaussian lobe: diffuse/pi + specular * exp(-n acos(N.H)^2 / 2) (Blinn 1977).
// params: n@0 diffuse@1 specular@4
fn brdf_gauss_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    return lambert_term(param_rgb(p, 1u)) + param_rgb(p, 4u) * lobe_gauss(half_cosine(L, V), param(p, 0u));
}
