// Cosine-power f_2: diffuse/pi + specular * max(0, 1 - n (1 - N.H)/2)^2 (Lyon 1993).
// brdfx model `f2` (`brdfx shader f2`). f(L, V) in 1/sr, linear RGB, no N.L.

struct F2Params {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

// x = n (1 - c), the variable every cosine-power lobe depends on.
fn lobe_x(c: f32, n: f32) -> f32 {
    return n * (1.0 - min(c, 1.0));
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

// The cosine N.H of the normalised half vector.
fn half_cosine(L: vec3<f32>, V: vec3<f32>) -> f32 {
    return unit(L + V).z;
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

fn cosine_power_2_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 2.0, 0.0);
    return t * t;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_f2(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: F2Params) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let x = lobe_x(half_cosine(l, v), p.n);
    return lambert_term(p.diffuse) + p.specular * cosine_power_2_of_x(x);
}
