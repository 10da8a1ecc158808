// The paper's combined model: diffuse/pi + specular * f_416(N.H) (Romanyuk et al. 2023).
// brdfx model `f416` (`brdfx shader f416`; join = exact). f(L, V) in 1/sr, linear RGB, no N.L.

struct F416Params {
    float n; // shininess exponent (dimensionless) [1, 10000]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // peak of the specular lobe, sr^-1 (linear RGB; the lobe's peak is 1) [0, 1]
};

const float JOIN_X_F416 = 0.33007374;

// x = n (1 - c), the variable every cosine-power lobe depends on.
float lobe_x(float c, float n) {
    return n * (1.0 - min(c, 1.0));
}

float cosine_power_4_of_x(float x) {
    float t = max(1.0 - x / 4.0, 0.0);
    float t2 = t * t;
    return t2 * t2;
}

float cosine_power_16_of_x(float x) {
    float t = max(1.0 - x / 16.0, 0.0);
    float t2 = t * t;
    float t4 = t2 * t2;
    float t8 = t4 * t4;
    return t8 * t8;
}

// f_416(c): f_4 where x <= x_merge (the epicentre), f_16 beyond (zero past lim(n)).
float lobe_f416(float c, float n, float x_merge) {
    float x = lobe_x(c, n);
    if (x <= x_merge) {
        return cosine_power_4_of_x(x);
    }
    return cosine_power_16_of_x(x);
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

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_f416(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, F416Params p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float x_merge = min(JOIN_X_F416, 2.0 * p.n);
    float lobe = lobe_f416(half_cosine(l, v), p.n, x_merge);
    return lambert_term(p.diffuse) + p.specular * lobe;
}
