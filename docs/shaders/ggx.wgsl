// GGX with height-correlated Smith G and Schlick F from ior (Walter et al. 2007; Heitz 2014):
// diffuse/pi + specular * D(H) F(L.H) G(L, V) / (4 N.L N.V).
// brdfx model `ggx` (`brdfx shader ggx`). f(L, V) in 1/sr, linear RGB, no N.L.

struct GgxParams {
    alpha: f32, // GGX roughness alpha (= perceptual roughness^2) [0.01, 1]
    ior: f32, // relative index of refraction eta, for F0 [1.01, 4]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // colour the specular lobe is multiplied by (linear RGB) [0, 1]
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

const PI: f32 = 3.14159265358979;

// GGX / Trowbridge-Reitz (Walter et al. 2007).
fn ggx(cos_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = cos_h * cos_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith's Lambda for GGX.
fn ggx_lambda(cos_theta: f32, alpha: f32) -> f32 {
    let cos2 = cos_theta * cos_theta;
    let tan2 = max(1.0 - cos2, 0.0) / cos2;
    return 0.5 * (-1.0 + sqrt(1.0 + alpha * alpha * tan2));
}

// Height-correlated Smith shadowing-masking for GGX (Heitz 2014).
fn ggx_smith_g(cos_l: f32, cos_v: f32, alpha: f32) -> f32 {
    return 1.0 / (1.0 + ggx_lambda(cos_l, alpha) + ggx_lambda(cos_v, alpha));
}

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
fn fresnel_schlick(f0: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let m = clamp(1.0 - cos_theta, 0.0, 1.0);
    let m5 = m * m * m * m * m;
    return f0 + (vec3<f32>(1.0) - f0) * m5;
}

// F0 = ((eta - 1)/(eta + 1))^2.
fn f0_from_ior(eta: f32) -> f32 {
    let r = (eta - 1.0) / (eta + 1.0);
    return r * r;
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_ggx(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: GgxParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let alpha = p.alpha;
    let h = unit(l + v);
    let d = ggx(h.z, alpha);
    let g = ggx_smith_g(l.z, v.z, alpha);
    let f = fresnel_schlick(vec3<f32>(f0_from_ior(p.ior)), dot(l, h)).x;
    return lambert_term(p.diffuse) + p.specular * (d * g * f / (4.0 * l.z * v.z));
}
