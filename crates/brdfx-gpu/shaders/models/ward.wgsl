// Ward, isotropic (Ward 1992; Walter 2005):
// diffuse/pi + specular * exp(-tan^2(theta_h)/alpha^2) / (4 pi alpha^2 sqrt(cos_i cos_o)).
// params: alpha@0 diffuse@1 specular@4
fn brdf_ward_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let alpha = param(p, 0u);
    return ward_model(L, V, alpha, alpha, param_rgb(p, 1u), param_rgb(p, 4u));
}
