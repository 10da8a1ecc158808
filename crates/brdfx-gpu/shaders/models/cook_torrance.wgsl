// Torrance-Sparrow / Cook-Torrance in Walter et al.'s normalisation:
// diffuse/pi + specular * D(H) F(V.H) G(L, V) / (4 N.L N.V), D Beckmann (0) or Gaussian (1),
// F Schlick (0) or exact dielectric (1), V-groove G (Cook & Torrance 1982).
// params: roughness@0 distribution@1 fresnel@2 ior@3 diffuse@4 specular@7
fn brdf_cook_torrance_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let roughness = param(p, 0u);
    let ior = param(p, 3u);
    let h = unit(L + V);
    var d: f32;
    if (param_choice(p, 1u) == 0u) {
        d = beckmann(h, roughness, roughness);
    } else {
        d = gaussian_angle(h, roughness);
    }
    let cos_d = dot3(V, h);
    var f: f32;
    if (param_choice(p, 2u) == 0u) {
        f = fresnel_schlick(vec3<f32>(f0_from_ior(ior)), cos_d).x;
    } else {
        f = fresnel_dielectric(cos_d, ior);
    }
    let g = v_groove_g(L, V, h);
    return lambert_term(param_rgb(p, 4u)) + param_rgb(p, 7u) * (d * f * g / (4.0 * L.z * V.z));
}
