// Phong's mirror lobe: diffuse/pi + specular * max(0, R.V)^n, unnormalised (Phong 1975).
// brdfx model `phong` (`brdfx shader phong`). f(L, V) in 1/sr, linear RGB, no N.L.

struct PhongParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

// Mirror of d about the normal +Z.
vec3 mirror(vec3 d) {
    return vec3(-d.x, -d.y, d.z);
}

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_phong(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, PhongParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float lobe = pow(clamp(dot(mirror(l), v), 0.0, 1.0), p.n);
    return lambert_term(p.diffuse) + p.specular * lobe;
}
