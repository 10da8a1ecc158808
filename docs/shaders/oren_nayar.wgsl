// Oren-Nayar, qualitative form: diffuse/pi (A + B max(0, cos dphi) sin alpha tan beta),
// A = 1 - 0.5 s2/(s2 + 0.33), B = 0.45 s2/(s2 + 0.09), s2 = sigma^2 (Oren & Nayar 1994).
// brdfx model `oren_nayar` (`brdfx shader oren_nayar`). f(L, V) in 1/sr, linear RGB, no N.L.

struct OrenNayarParams {
    sigma: f32, // roughness sigma, standard deviation of facet angles (radians) [0, 1.5]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_oren_nayar(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: OrenNayarParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let sigma = p.sigma;
    let s2 = sigma * sigma;
    let a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    let b = 0.45 * s2 / (s2 + 0.09);
    let sin_l = sqrt(max(1.0 - l.z * l.z, 0.0));
    let sin_v = sqrt(max(1.0 - v.z * v.z, 0.0));
    let sin_product = sin_l * sin_v;
    var cos_dphi = 0.0;
    if (sin_product > 1e-8) {
        cos_dphi = max((l.x * v.x + l.y * v.y) / sin_product, 0.0);
    }
    // cos beta at least the smallest normal f32, as on the CPU: finite at the horizon.
    var sin_alpha = sin_v;
    var tan_beta = sin_l / max(l.z, 1.17549435e-38);
    if (l.z < v.z) {
        sin_alpha = sin_l;
        tan_beta = sin_v / max(v.z, 1.17549435e-38);
    }
    return lambert_term(p.diffuse) * (a + b * cos_dphi * sin_alpha * tan_beta);
}
