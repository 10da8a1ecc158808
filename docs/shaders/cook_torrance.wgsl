// Torrance-Sparrow / Cook-Torrance in Walter et al.'s normalisation:
// diffuse/pi + specular * D(H) F(V.H) G(L, V) / (4 N.L N.V), D Beckmann (0) or Gaussian (1),
// F Schlick (0) or exact dielectric (1), V-groove G (Cook & Torrance 1982).
// brdfx model `cook_torrance` (`brdfx shader cook_torrance`). f(L, V) in 1/sr, linear RGB, no N.L.
// Options fixed at export: distribution = beckmann, fresnel = schlick.

struct CookTorranceParams {
    roughness: f32, // facet slope m (Beckmann alpha, or Gaussian width in radians) [0.02, 0.7]
    ior: f32, // relative index of refraction eta [1.01, 4]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // colour the specular lobe is multiplied by (linear RGB) [0, 1]
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

const PI: f32 = 3.14159265358979;

// Beckmann's anisotropic distribution (Beckmann & Spizzichino 1963; Walter et al. 2007).
fn beckmann(h: vec3<f32>, alpha_x: f32, alpha_y: f32) -> f32 {
    let cos2 = h.z * h.z;
    if (cos2 <= 0.0) {
        return 0.0;
    }
    let sx = h.x / alpha_x;
    let sy = h.y / alpha_y;
    let exponent = (sx * sx + sy * sy) / cos2;
    return exp(-exponent) / (PI * alpha_x * alpha_y * cos2 * cos2);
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

// The V-groove shadowing-masking of Torrance & Sparrow (1967).
fn v_groove_g(l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 {
    let vh = max(dot(v, h), 1e-7);
    let both = 2.0 * h.z / vh;
    return min(min(1.0, both * v.z), both * l.z);
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_cook_torrance(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: CookTorranceParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let roughness = p.roughness;
    let ior = p.ior;
    let h = unit(l + v);
    let d = beckmann(h, roughness, roughness);
    let cos_d = dot(v, h);
    let f = fresnel_schlick(vec3<f32>(f0_from_ior(ior)), cos_d).x;
    let g = v_groove_g(l, v, h);
    return lambert_term(p.diffuse) + p.specular * (d * f * g / (4.0 * l.z * v.z));
}
