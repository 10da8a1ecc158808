// Lambert: diffuse/pi (Lambert 1760).
// brdfx model `lambert` (`brdfx shader lambert`). f(L, V) in 1/sr, linear RGB, no N.L.

struct LambertParams {
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_lambert(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: LambertParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    return lambert_term(p.diffuse);
}
