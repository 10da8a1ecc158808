// GGX with height-correlated Smith G and Schlick F from ior (Walter et al. 2007; Heitz 2014):
// diffuse/pi + specular * D(H) F(L.H) G(L, V) / (4 N.L N.V).
// brdfx model `ggx` (`brdfx shader ggx`). f(L, V) in 1/sr, linear RGB, no N.L.

struct GgxParams {
    float alpha; // GGX roughness alpha (= perceptual roughness^2) [0.01, 1]
    float ior; // relative index of refraction eta, for F0 [1.01, 4]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
};

// v / |v| as glam writes it: v times the reciprocal of the length.
vec3 unit(vec3 v) {
    return v * (1.0 / length(v));
}

const float PI = 3.14159265358979;

// GGX / Trowbridge-Reitz (Walter et al. 2007).
float ggx(float cos_h, float alpha) {
    float a2 = alpha * alpha;
    float d = cos_h * cos_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith's Lambda for GGX.
float ggx_lambda(float cos_theta, float alpha) {
    float cos2 = cos_theta * cos_theta;
    float tan2 = max(1.0 - cos2, 0.0) / cos2;
    return 0.5 * (-1.0 + sqrt(1.0 + alpha * alpha * tan2));
}

// Height-correlated Smith shadowing-masking for GGX (Heitz 2014).
float ggx_smith_g(float cos_l, float cos_v, float alpha) {
    return 1.0 / (1.0 + ggx_lambda(cos_l, alpha) + ggx_lambda(cos_v, alpha));
}

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
vec3 fresnel_schlick(vec3 f0, float cos_theta) {
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m5 = m * m * m * m * m;
    return f0 + (vec3(1.0) - f0) * m5;
}

// F0 = ((eta - 1)/(eta + 1))^2.
float f0_from_ior(float eta) {
    float r = (eta - 1.0) / (eta + 1.0);
    return r * r;
}

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_ggx(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, GgxParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float alpha = p.alpha;
    vec3 h = unit(l + v);
    float d = ggx(h.z, alpha);
    float g = ggx_smith_g(l.z, v.z, alpha);
    float f = fresnel_schlick(vec3(f0_from_ior(p.ior)), dot(l, h)).x;
    return lambert_term(p.diffuse) + p.specular * (d * g * f / (4.0 * l.z * v.z));
}
