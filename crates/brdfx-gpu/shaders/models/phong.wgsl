// Phong's mirror lobe: diffuse/pi + specular * max(0, R.V)^n, unnormalised (Phong 1975).
// params: n@0 diffuse@1 specular@4
fn brdf_phong_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let lobe = pow(clamp(dot3(mirror(L), V), 0.0, 1.0), param(p, 0u));
    return lambert_term(param_rgb(p, 1u)) + param_rgb(p, 4u) * lobe;
}
