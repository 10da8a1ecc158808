// The combined lobe f_ab: f_a in the epicentre, f_b beyond, joined where f_b - f_a = 1/128
// (brdfx's generalisation of f_416). `a` and `b` are member indices 0..5 (a = 2..64).
// brdfx model `fab` (`brdfx shader fab`; a = 4, b = 16). f(L, V) in 1/sr, linear RGB, no N.L.

struct FabParams {
    float n; // shininess exponent (dimensionless) [1, 10000]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

// x* of f_4,16: f_16 - f_4 = 1/128 at x = n (1 - N.H) = x*.
const float JOIN_X_FAB = 0.33007374;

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

float cosine_power_16_of_x(float x) {
    float t = max(1.0 - x / 16.0, 0.0);
    float t2 = t * t;
    float t4 = t2 * t2;
    float t8 = t4 * t4;
    return t8 * t8;
}

float cosine_power_4_of_x(float x) {
    float t = max(1.0 - x / 4.0, 0.0);
    float t2 = t * t;
    return t2 * t2;
}

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_fab(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, FabParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float x_merge = min(JOIN_X_FAB, 2.0 * p.n);
    float x = lobe_x(half_cosine(l, v), p.n);
    float lobe = cosine_power_16_of_x(x);
    if (x <= x_merge) {
        lobe = cosine_power_4_of_x(x);
    }
    return lambert_term(p.diffuse) + p.specular * lobe;
}
