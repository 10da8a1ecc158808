// Blinn-Phong: diffuse/pi + specular * (N.H)^n, unnormalised (Blinn 1977).
// brdfx model `blinn` (`brdfx shader blinn`). f(L, V) in 1/sr, linear RGB, no N.L.

struct BlinnParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

constant float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// Blinn's lobe c^n with pow (Blinn 1977): the reference.
float lobe_blinn(float c, float n) {
    return pow(clamp(c, 0.0, 1.0), n);
}

// v / |v| as glam writes it: v times the reciprocal of the length.
float3 unit(float3 v) {
    return v * (1.0 / length(v));
}

// The cosine N.H of the normalised half vector.
float half_cosine(float3 L, float3 V) {
    return unit(L + V).z;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_blinn(float3 L, float3 V, float3 N, float3 X, float3 Y, BlinnParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return float3(0.0); }
    return lambert_term(p.diffuse) + p.specular * lobe_blinn(half_cosine(l, v), p.n);
}
