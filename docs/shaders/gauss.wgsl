// The Gaussian lobe: diffuse/pi + specular * exp(-n acos(N.H)^2 / 2) (Blinn 1977).
// brdfx model `gauss` (`brdfx shader gauss`). f(L, V) in 1/sr, linear RGB, no N.L.

struct GaussParams {
    n: f32, // shininess exponent (dimensionless) [1, 10000]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

fn acos_squared(c: f32) -> f32 {
    let cc = clamp(c, -1.0, 1.0);
    let x = 1.0 - cc;
    if (x <= 0.125) {
        return x * (2.0 + x * (1.0 / 3.0 + x * (4.0 / 45.0 + x * (1.0 / 35.0 + x * (16.0 / 1575.0 + x * (8.0 / 2079.0))))));
    }
    let gamma = acos(cc);
    return gamma * gamma;
}

// The Gaussian lobe exp(-n gamma^2 / 2), gamma = acos c.
fn lobe_gauss(c: f32, n: f32) -> f32 {
    return exp(-(n * acos_squared(c)) / 2.0);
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
fn brdf_gauss(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: GaussParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    return lambert_term(p.diffuse) + p.specular * lobe_gauss(half_cosine(l, v), p.n);
}
