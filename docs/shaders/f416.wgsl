// The paper's combined model: diffuse/pi + specular * f_416(N.H) (Romanyuk et al. 2023).
// brdfx model `f416` (`brdfx shader f416`; join = exact). f(L, V) in 1/sr, linear RGB, no N.L.

struct F416Params {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

const JOIN_X_F416: f32 = 0.33007374;

// x = n (1 - c), the variable every cosine-power lobe depends on.
fn lobe_x(c: f32, n: f32) -> f32 {
    return n * (1.0 - min(c, 1.0));
}

fn cosine_power_4_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 4.0, 0.0);
    let t2 = t * t;
    return t2 * t2;
}

fn cosine_power_16_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 16.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    return t8 * t8;
}

// f_416(c): f_4 where x <= x_merge (the epicentre), f_16 beyond (zero past lim(n)).
fn lobe_f416(c: f32, n: f32, x_merge: f32) -> f32 {
    let x = lobe_x(c, n);
    if (x <= x_merge) {
        return cosine_power_4_of_x(x);
    }
    return cosine_power_16_of_x(x);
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

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_f416(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: F416Params) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let x_merge = min(JOIN_X_F416, 2.0 * p.n);
    let lobe = lobe_f416(half_cosine(l, v), p.n, x_merge);
    return lambert_term(p.diffuse) + p.specular * lobe;
}
