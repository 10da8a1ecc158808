// GGX with height-correlated Smith G and Schlick F from ior (Walter et al. 2007; Heitz 2014):
// diffuse/pi + specular * D(H) F(L.H) G(L, V) / (4 N.L N.V).
// params: alpha@0 ior@1 diffuse@2 specular@5
fn brdf_ggx_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let alpha = param(p, 0u);
    let h = unit(L + V);
    let d = ggx(h.z, alpha);
    let g = ggx_smith_g(L.z, V.z, alpha);
    let f = fresnel_schlick(vec3<f32>(f0_from_ior(param(p, 1u))), dot3(L, h)).x;
    return lambert_term(param_rgb(p, 2u)) + param_rgb(p, 5u) * (d * g * f / (4.0 * L.z * V.z));
}
