// Cosine-power f_4: diffuse/pi + specular * max(0, 1 - n (1 - N.H)/4)^4 (Lyon 1993).
// params: n@0 diffuse@1 specular@4
fn brdf_f4_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let x = lobe_x(half_cosine(L, V), param(p, 0u));
    return lambert_term(param_rgb(p, 1u)) + param_rgb(p, 4u) * cosine_power_4_of_x(x);
}
