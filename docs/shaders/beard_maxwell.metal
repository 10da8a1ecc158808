// Beard-Maxwell (Maxwell et al. 1973, in Westlund & Meyer's form, GI 2002):
// R(beta)/R(0) rho_fs(theta_N) cos^2(theta_N)/(cos_i cos_o) SO(theta_N, beta) + rho_D
// + 2 rho_V/(cos_i + cos_o), rho_fs = B exp(-(theta_N/S)^2) scaled by `specular`,
// SO = (1 + (theta_N/Omega) exp(-2 beta/tau)) / (1 + theta_N/Omega) (NIST SCATMECH).
// brdfx model `beard_maxwell` (`brdfx shader beard_maxwell`). f(L, V) in 1/sr, linear RGB, no N.L.

struct BeardMaxwellParams {
    float n; // real part of the surface's refractive index [1.01, 5]
    float k; // extinction coefficient (imaginary part of the index) [0, 10]
    float b; // height B of the first-surface distribution (sr^-1) [0, 100]
    float s; // width S of the first-surface distribution (radians) [0.01, 1.5]
    float tau; // shadowing parameter tau (radians) [0.01, 10]
    float omega; // obscuration parameter Omega (radians) [0.01, 10]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
    float3 volume; // rhoV, directional-diffuse volume reflectance (sr^-1) [0, 1]
};

// v / |v| as glam writes it: v times the reciprocal of the length.
float3 unit(float3 v) {
    return v * (1.0 / length(v));
}

// The angle between two non-zero vectors, accurate near 0 and pi.
float angle_between(float3 a, float3 b) {
    return atan2(length(cross(a, b)), dot(a, b));
}

// Unpolarised Fresnel reflectance for the complex index n - i k (pbrt-v3's FrConductor).
float fresnel_conductor(float cos_theta, float n, float k) {
    float c = clamp(cos_theta, 0.0, 1.0);
    float c2 = c * c;
    float s2 = 1.0 - c2;
    float t0 = n * n - k * k - s2;
    float a2b2 = sqrt(t0 * t0 + 4.0 * n * n * k * k);
    float t1 = a2b2 + c2;
    float a = sqrt(max(0.5 * (a2b2 + t0), 0.0));
    float t2 = 2.0 * c * a;
    float rs = (t1 - t2) / (t1 + t2);
    float t3 = c2 * a2b2 + s2 * s2;
    float t4 = t2 * s2;
    float rp = rs * (t3 - t4) / (t3 + t4);
    return 0.5 * (rp + rs);
}

float shadowing_obscuration(float theta_n, float beta, float tau, float omega) {
    float t = theta_n / omega;
    return (1.0 + t * exp(-2.0 * beta / tau)) / (1.0 + t);
}

constant float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_beard_maxwell(float3 L, float3 V, float3 N, float3 X, float3 Y, BeardMaxwellParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return float3(0.0); }
    float n = p.n;
    float k = p.k;
    float3 h = unit(l + v);
    float cos_n = clamp(h.z, -1.0, 1.0);
    float theta_n = angle_between(h, float3(0.0, 0.0, 1.0));
    float beta = 0.5 * angle_between(l, v);
    float cos_beta = min(0.5 * length(l + v), 1.0);
    float fresnel_ratio = fresnel_conductor(cos_beta, n, k) / max(fresnel_conductor(1.0, n, k), 1e-8);
    float t = theta_n / p.s;
    float rho_fs = p.b * exp(-(t * t));
    float first_surface = fresnel_ratio * rho_fs * cos_n * cos_n / (l.z * v.z)
        * shadowing_obscuration(theta_n, beta, p.tau, p.omega);
    return p.specular * first_surface + lambert_term(p.diffuse)
        + p.volume * (2.0 / (l.z + v.z));
}
