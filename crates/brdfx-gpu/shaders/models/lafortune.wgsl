// Lewis/Lafortune normalised Phong: diffuse/pi + specular * (n + 2)/(2 pi) * max(0, R.V)^n
// (Lewis 1994; Lafortune & Willems 1994).
// params: n@0 diffuse@1 specular@4
fn brdf_lafortune_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let n = param(p, 0u);
    let norm = (n + 2.0) / (2.0 * PI);
    let lobe = pow(clamp(dot3(mirror(L), V), 0.0, 1.0), n);
    return lambert_term(param_rgb(p, 1u)) + param_rgb(p, 4u) * (norm * lobe);
}
