// Phong's mirror lobe: diffuse/pi + specular * max(0, R.V)^n, unnormalised (Phong 1975).
// brdfx model `phong` (`brdfx shader phong`). f(L, V) in 1/sr, linear RGB, no N.L.

struct PhongParams {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

// Mirror of d about the normal +Z.
fn mirror(d: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(-d.x, -d.y, d.z);
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_phong(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: PhongParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let lobe = pow(clamp(dot(mirror(l), v), 0.0, 1.0), p.n);
    return lambert_term(p.diffuse) + p.specular * lobe;
}
