// Blinn-Phong: diffuse/pi + specular * (N.H)^n, unnormalised (Blinn 1977).
// brdfx model `blinn` (`brdfx shader blinn`). f(L, V) in 1/sr, linear RGB, no N.L.

struct BlinnParams {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// Blinn's lobe c^n with pow (Blinn 1977): the reference.
fn lobe_blinn(c: f32, n: f32) -> f32 {
    return pow(clamp(c, 0.0, 1.0), n);
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

// The cosine N.H of the normalised half vector.
fn half_cosine(L: vec3<f32>, V: vec3<f32>) -> f32 {
    return unit(L + V).z;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_blinn(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: BlinnParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    return lambert_term(p.diffuse) + p.specular * lobe_blinn(half_cosine(l, v), p.n);
}
