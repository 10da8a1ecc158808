// Ward, anisotropic (Ward 1992; Walter 2005): diffuse/pi + specular *
// exp(-tan^2(theta_h)(cos^2(phi_h)/ax^2 + sin^2(phi_h)/ay^2)) / (4 pi ax ay sqrt(cos_i cos_o)).
// brdfx model `ward_aniso` (`brdfx shader ward_aniso`). f(L, V) in 1/sr, linear RGB, no N.L.

struct WardAnisoParams {
    alpha_x: f32, // RMS slope along the tangent X [0.01, 1]
    alpha_y: f32, // RMS slope along the bitangent Y [0.01, 1]
    diffuse: vec3<f32>, // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    specular: vec3<f32>, // colour the specular lobe is multiplied by (linear RGB) [0, 1]
}

const PI: f32 = 3.14159265358979;

const FRAC_1_PI: f32 = 0.318309886183791;

// The Lambert term diffuse/pi.
fn lambert_term(diffuse: vec3<f32>) -> vec3<f32> {
    return diffuse * FRAC_1_PI;
}

fn ward_model(l: vec3<f32>, v: vec3<f32>, alpha_x: f32, alpha_y: f32, diffuse: vec3<f32>, specular: vec3<f32>) -> vec3<f32> {
    let h = l + v;
    let sx = h.x / alpha_x;
    let sy = h.y / alpha_y;
    let exponent = (sx * sx + sy * sy) / (h.z * h.z);
    let lobe = exp(-exponent) / (4.0 * PI * alpha_x * alpha_y * sqrt(l.z * v.z));
    return lambert_term(diffuse) + specular * lobe;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_ward_aniso(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: WardAnisoParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    return ward_model(l, v, p.alpha_x, p.alpha_y, p.diffuse, p.specular);
}
