// Oren-Nayar, qualitative form: diffuse/pi (A + B max(0, cos dphi) sin alpha tan beta),
// A = 1 - 0.5 s2/(s2 + 0.33), B = 0.45 s2/(s2 + 0.09), s2 = sigma^2 (Oren & Nayar 1994).
// brdfx model `oren_nayar` (`brdfx shader oren_nayar`). f(L, V) in 1/sr, linear RGB, no N.L.

struct OrenNayarParams {
    float sigma; // roughness sigma, standard deviation of facet angles (radians) [0, 1.5]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
};

static const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_oren_nayar(float3 L, float3 V, float3 N, float3 X, float3 Y, OrenNayarParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    float sigma = p.sigma;
    float s2 = sigma * sigma;
    float a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float b = 0.45 * s2 / (s2 + 0.09);
    float sin_l = sqrt(max(1.0 - l.z * l.z, 0.0));
    float sin_v = sqrt(max(1.0 - v.z * v.z, 0.0));
    float sin_product = sin_l * sin_v;
    float cos_dphi = 0.0;
    if (sin_product > 1e-8) {
        cos_dphi = max((l.x * v.x + l.y * v.y) / sin_product, 0.0);
    }
    // cos beta at least the smallest normal f32, as on the CPU: finite at the horizon.
    float sin_alpha = sin_v;
    float tan_beta = sin_l / max(l.z, 1.17549435e-38);
    if (l.z < v.z) {
        sin_alpha = sin_l;
        tan_beta = sin_v / max(v.z, 1.17549435e-38);
    }
    return lambert_term(p.diffuse) * (a + b * cos_dphi * sin_alpha * tan_beta);
}
