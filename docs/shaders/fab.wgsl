// The combined lobe f_ab: f_a in the epicentre, f_b beyond, joined where f_b - f_a = 1/128
// (brdfx's generalisation of f_416). `a` and `b` are member indices 0..5 (a = 2..64).
// brdfx model `fab` (`brdfx shader fab`; a = 4, b = 16). f(L, V) in 1/sr, linear RGB, no N.L.

struct FabParams {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

// x* of f_4,16: f_16 - f_4 = 1/128 at x = n (1 - N.H) = x*.
const JOIN_X_FAB: f32 = 0.33007374;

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

fn cosine_power_16_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 16.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    return t8 * t8;
}

fn cosine_power_4_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 4.0, 0.0);
    let t2 = t * t;
    return t2 * t2;
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_fab(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: FabParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let x_merge = min(JOIN_X_FAB, 2.0 * p.n);
    let x = lobe_x(half_cosine(l, v), p.n);
    var lobe = cosine_power_16_of_x(x);
    if (x <= x_merge) {
        lobe = cosine_power_4_of_x(x);
    }
    return lambert_term(p.diffuse) + p.specular * lobe;
}
