// Ward, anisotropic (Ward 1992; Walter 2005): diffuse/pi + specular *
// exp(-tan^2(theta_h)(cos^2(phi_h)/ax^2 + sin^2(phi_h)/ay^2)) / (4 pi ax ay sqrt(cos_i cos_o)).
// params: alpha_x@0 alpha_y@1 diffuse@2 specular@5
fn brdf_ward_aniso_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    return ward_model(L, V, param(p, 0u), param(p, 1u), param_rgb(p, 2u), param_rgb(p, 5u));
}
