// Torrance-Sparrow / Cook-Torrance in Walter et al.'s normalisation:
// diffuse/pi + specular * D(H) F(V.H) G(L, V) / (4 N.L N.V), D Beckmann (0) or Gaussian (1),
// F Schlick (0) or exact dielectric (1), V-groove G (Cook & Torrance 1982).
// brdfx model `cook_torrance` (`brdfx shader cook_torrance`). f(L, V) in 1/sr, linear RGB, no N.L.
// Options fixed at export: distribution = beckmann, fresnel = schlick.

struct CookTorranceParams {
    float roughness; // facet slope m (Beckmann alpha, or Gaussian width in radians) [0.02, 0.7]
    float ior; // relative index of refraction eta [1.01, 4]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
};

// v / |v| as glam writes it: v times the reciprocal of the length.
float3 unit(float3 v) {
    return v * (1.0 / length(v));
}

static const float PI = 3.14159265358979;

// Beckmann's anisotropic distribution (Beckmann & Spizzichino 1963; Walter et al. 2007).
float beckmann(float3 h, float alpha_x, float alpha_y) {
    float cos2 = h.z * h.z;
    if (cos2 <= 0.0) {
        return 0.0;
    }
    float sx = h.x / alpha_x;
    float sy = h.y / alpha_y;
    float exponent = (sx * sx + sy * sy) / cos2;
    return exp(-exponent) / (PI * alpha_x * alpha_y * cos2 * cos2);
}

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
float3 fresnel_schlick(float3 f0, float cos_theta) {
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m5 = m * m * m * m * m;
    return f0 + (((float3)(1.0)) - f0) * m5;
}

// F0 = ((eta - 1)/(eta + 1))^2.
float f0_from_ior(float eta) {
    float r = (eta - 1.0) / (eta + 1.0);
    return r * r;
}

// The V-groove shadowing-masking of Torrance & Sparrow (1967).
float v_groove_g(float3 l, float3 v, float3 h) {
    float vh = max(dot(v, h), 1e-7);
    float both = 2.0 * h.z / vh;
    return min(min(1.0, both * v.z), both * l.z);
}

static const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_cook_torrance(float3 L, float3 V, float3 N, float3 X, float3 Y, CookTorranceParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    float roughness = p.roughness;
    float ior = p.ior;
    float3 h = unit(l + v);
    float d = beckmann(h, roughness, roughness);
    float cos_d = dot(v, h);
    float f = fresnel_schlick(((float3)(f0_from_ior(ior))), cos_d).x;
    float g = v_groove_g(l, v, h);
    return lambert_term(p.diffuse) + p.specular * (d * f * g / (4.0 * l.z * v.z));
}
