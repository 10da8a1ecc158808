// Beard-Maxwell (Maxwell et al. 1973, in Westlund & Meyer's form, GI 2002):
// R(beta)/R(0) rho_fs(theta_N) cos^2(theta_N)/(cos_i cos_o) SO(theta_N, beta) + rho_D
// + 2 rho_V/(cos_i + cos_o), rho_fs = B exp(-(theta_N/S)^2) scaled by `specular`,
// SO = (1 + (theta_N/Omega) exp(-2 beta/tau)) / (1 + theta_N/Omega) (NIST SCATMECH).
// brdfx model `beard_maxwell` (`brdfx shader beard_maxwell`). f(L, V) in 1/sr, linear RGB, no N.L.

struct BeardMaxwellParams {
    n: f32, // real part of the surface's refractive index [1.01, 5]
    k: f32, // extinction coefficient (imaginary part of the index) [0, 10]
    b: f32, // height B of the first-surface distribution (sr^-1) [0, 100]
    s: f32, // width S of the first-surface distribution (radians) [0.01, 1.5]
    tau: f32, // shadowing parameter tau (radians) [0.01, 10]
    omega: f32, // obscuration parameter Omega (radians) [0.01, 10]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // colour the specular lobe is multiplied by (linear RGB) [0, 1]
    volume: vec3<f32>, // rhoV, directional-diffuse volume reflectance (sr^-1) [0, 1]
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

// The angle between two non-zero vectors, accurate near 0 and pi.
fn angle_between(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return atan2(length(cross(a, b)), dot(a, b));
}

// Unpolarised Fresnel reflectance for the complex index n - i k (pbrt-v3's FrConductor).
fn fresnel_conductor(cos_theta: f32, n: f32, k: f32) -> f32 {
    let c = clamp(cos_theta, 0.0, 1.0);
    let c2 = c * c;
    let s2 = 1.0 - c2;
    let t0 = n * n - k * k - s2;
    let a2b2 = sqrt(t0 * t0 + 4.0 * n * n * k * k);
    let t1 = a2b2 + c2;
    let a = sqrt(max(0.5 * (a2b2 + t0), 0.0));
    let t2 = 2.0 * c * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = c2 * a2b2 + s2 * s2;
    let t4 = t2 * s2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    return 0.5 * (rp + rs);
}

fn shadowing_obscuration(theta_n: f32, beta: f32, tau: f32, omega: f32) -> f32 {
    let t = theta_n / omega;
    return (1.0 + t * exp(-2.0 * beta / tau)) / (1.0 + t);
}

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_beard_maxwell(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: BeardMaxwellParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let n = p.n;
    let k = p.k;
    let h = unit(l + v);
    let cos_n = clamp(h.z, -1.0, 1.0);
    let theta_n = angle_between(h, vec3<f32>(0.0, 0.0, 1.0));
    let beta = 0.5 * angle_between(l, v);
    let cos_beta = min(0.5 * length(l + v), 1.0);
    let fresnel_ratio = fresnel_conductor(cos_beta, n, k) / max(fresnel_conductor(1.0, n, k), 1e-8);
    let t = theta_n / p.s;
    let rho_fs = p.b * exp(-(t * t));
    let first_surface = fresnel_ratio * rho_fs * cos_n * cos_n / (l.z * v.z)
        * shadowing_obscuration(theta_n, beta, p.tau, p.omega);
    return p.specular * first_surface + lambert_term(p.diffuse)
        + p.volume * (2.0 / (l.z + v.z));
}
