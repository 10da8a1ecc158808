// Lewis/Lafortune normalised Phong: diffuse/pi + specular * (n + 2)/(2 pi) * max(0, R.V)^n
// (Lewis 1994; Lafortune & Willems 1994).
// brdfx model `lafortune` (`brdfx shader lafortune`). f(L, V) in 1/sr, linear RGB, no N.L.

struct LafortuneParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
};

static const float PI = 3.14159265358979;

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
float3 brdf_lafortune(float3 L, float3 V, float3 N, float3 X, float3 Y, LafortuneParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    float n = p.n;
    float norm = (n + 2.0) / (2.0 * PI);
    float lobe = pow(clamp(dot(mirror(l), v), 0.0, 1.0), n);
    return lambert_term(p.diffuse) + p.specular * (norm * lobe);
}
