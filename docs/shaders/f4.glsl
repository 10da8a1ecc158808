// Cosine-power f_4: diffuse/pi + specular * max(0, 1 - n (1 - N.H)/4)^4 (Lyon 1993).
// brdfx model `f4` (`brdfx shader f4`). f(L, V) in 1/sr, linear RGB, no N.L.

struct F4Params {
    float n; // shininess exponent (dimensionless) [1, 10000]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

// x = n (1 - c), the variable every cosine-power lobe depends on.
float lobe_x(float c, float n) {
    return n * (1.0 - min(c, 1.0));
}

// v / |v| as glam writes it: v times the reciprocal of the length.
vec3 unit(vec3 v) {
    return v * (1.0 / length(v));
}

// The cosine N.H of the normalised half vector.
float half_cosine(vec3 L, vec3 V) {
    return unit(L + V).z;
}

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

float cosine_power_4_of_x(float x) {
    float t = max(1.0 - x / 4.0, 0.0);
    float t2 = t * t;
    return t2 * t2;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_f4(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, F4Params p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float x = lobe_x(half_cosine(l, v), p.n);
    return lambert_term(p.diffuse) + p.specular * cosine_power_4_of_x(x);
}
