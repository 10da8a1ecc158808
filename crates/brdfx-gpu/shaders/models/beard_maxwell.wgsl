// Beard-Maxwell (Maxwell et al. 1973, in Westlund & Meyer's form, GI 2002):
// R(beta)/R(0) rho_fs(theta_N) cos^2(theta_N)/(cos_i cos_o) SO(theta_N, beta) + rho_D
// + 2 rho_V/(cos_i + cos_o), rho_fs = B exp(-(theta_N/S)^2) scaled by `specular`,
// SO = (1 + (theta_N/Omega) exp(-2 beta/tau)) / (1 + theta_N/Omega) (NIST SCATMECH).
// params: n@0 k@1 b@2 s@3 tau@4 omega@5 diffuse@6 specular@9 volume@12
fn shadowing_obscuration(theta_n: f32, beta: f32, tau: f32, omega: f32) -> f32 {
    let t = theta_n / omega;
    return (1.0 + t * exp(-2.0 * beta / tau)) / (1.0 + t);
}

fn brdf_beard_maxwell_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let n = param(p, 0u);
    let k = param(p, 1u);
    let h = unit(L + V);
    let cos_n = clamp(h.z, -1.0, 1.0);
    let theta_n = angle_between(h, vec3<f32>(0.0, 0.0, 1.0));
    let beta = 0.5 * angle_between(L, V);
    let cos_beta = min(0.5 * length3(L + V), 1.0);
    let fresnel_ratio = fresnel_conductor(cos_beta, n, k) / max(fresnel_conductor(1.0, n, k), 1e-8);
    let t = theta_n / param(p, 3u);
    let rho_fs = param(p, 2u) * exp(-(t * t));
    let first_surface = fresnel_ratio * rho_fs * cos_n * cos_n / (L.z * V.z)
        * shadowing_obscuration(theta_n, beta, param(p, 4u), param(p, 5u));
    return param_rgb(p, 9u) * first_surface + lambert_term(param_rgb(p, 6u))
        + param_rgb(p, 12u) * (2.0 / (L.z + V.z));
}
