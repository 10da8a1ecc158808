// Schlick's rational lobe: diffuse/pi + specular * c/(n - n c + c), c = N.H (Schlick 1994).
// brdfx model `schlick` (`brdfx shader schlick`). f(L, V) in 1/sr, linear RGB, no N.L.

struct SchlickParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

static const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// Schlick's rational lobe c / (n - n c + c) (Schlick 1994).
float lobe_schlick(float c, float n) {
    float cc = clamp(c, 0.0, 1.0);
    return cc / (n - n * cc + cc);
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
float3 brdf_schlick(float3 L, float3 V, float3 N, float3 X, float3 Y, SchlickParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    return lambert_term(p.diffuse) + p.specular * lobe_schlick(half_cosine(l, v), p.n);
}
