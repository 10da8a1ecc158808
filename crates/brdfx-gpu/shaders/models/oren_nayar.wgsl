// Oren-Nayar, qualitative form: diffuse/pi (A + B max(0, cos dphi) sin alpha tan beta),
// A = 1 - 0.5 s2/(s2 + 0.33), B = 0.45 s2/(s2 + 0.09), s2 = sigma^2 (Oren & Nayar 1994).
// params: sigma@0 diffuse@1
fn brdf_oren_nayar_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let sigma = param(p, 0u);
    let s2 = sigma * sigma;
    let a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    let b = 0.45 * s2 / (s2 + 0.09);
    let sin_l = sqrt(max(1.0 - L.z * L.z, 0.0));
    let sin_v = sqrt(max(1.0 - V.z * V.z, 0.0));
    let sin_product = sin_l * sin_v;
    var cos_dphi = 0.0;
    if (sin_product > 1e-8) {
        cos_dphi = max((L.x * V.x + L.y * V.y) / sin_product, 0.0);
    }
    // cos beta at least the smallest normal f32, as on the CPU: finite at the horizon.
    var sin_alpha = sin_v;
    var tan_beta = sin_l / max(L.z, 1.17549435e-38);
    if (L.z < V.z) {
        sin_alpha = sin_l;
        tan_beta = sin_v / max(V.z, 1.17549435e-38);
    }
    return lambert_term(param_rgb(p, 1u)) * (a + b * cos_dphi * sin_alpha * tan_beta);
}
