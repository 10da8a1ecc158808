// Phong's mirror lobe: diffuse/pi + specular * max(0, R.V)^n, unnormalised (Phong 1975).
// brdfx model `phong` (`brdfx shader phong`). f(L, V) in 1/sr, linear RGB, no N.L.

struct PhongParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

// Mirror of d about the normal +Z.
float3 mirror(float3 d) {
    return float3(-d.x, -d.y, d.z);
}

static const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_phong(float3 L, float3 V, float3 N, float3 X, float3 Y, PhongParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    float lobe = pow(clamp(dot(mirror(l), v), 0.0, 1.0), p.n);
    return lambert_term(p.diffuse) + p.specular * lobe;
}
