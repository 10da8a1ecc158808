// Cosine-power f_64: diffuse/pi + specular * max(0, 1 - n (1 - N.H)/64)^64 (Lyon 1993).
// brdfx model `f64` (`brdfx shader f64`). f(L, V) in 1/sr, linear RGB, no N.L.

struct F64Params {
    float n; // shininess exponent (dimensionless) [1, 10000]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

// x = n (1 - c), the variable every cosine-power lobe depends on.
float lobe_x(float c, float n) {
    return n * (1.0 - min(c, 1.0));
}

// v / |v| as glam writes it: v times the reciprocal of the length.
float3 unit(float3 v) {
    return v * (1.0 / length(v));
}

// The cosine N.H of the normalised half vector.
float half_cosine(float3 L, float3 V) {
    return unit(L + V).z;
}

constant float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

float cosine_power_64_of_x(float x) {
    float t = max(1.0 - x / 64.0, 0.0);
    float t2 = t * t;
    float t4 = t2 * t2;
    float t8 = t4 * t4;
    float t16 = t8 * t8;
    float t32 = t16 * t16;
    return t32 * t32;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_f64(float3 L, float3 V, float3 N, float3 X, float3 Y, F64Params p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return float3(0.0); }
    float x = lobe_x(half_cosine(l, v), p.n);
    return lambert_term(p.diffuse) + p.specular * cosine_power_64_of_x(x);
}
