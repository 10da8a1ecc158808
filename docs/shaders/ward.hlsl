// Ward, isotropic (Ward 1992; Walter 2005):
// diffuse/pi + specular * exp(-tan^2(theta_h)/alpha^2) / (4 pi alpha^2 sqrt(cos_i cos_o)).
// brdfx model `ward` (`brdfx shader ward`). f(L, V) in 1/sr, linear RGB, no N.L.

struct WardParams {
    float alpha; // RMS facet slope alpha [0.01, 1]
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    float3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
};

static const float PI = 3.14159265358979;

static const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

float3 ward_model(float3 l, float3 v, float alpha_x, float alpha_y, float3 diffuse, float3 specular) {
    float3 h = l + v;
    float sx = h.x / alpha_x;
    float sy = h.y / alpha_y;
    float exponent = (sx * sx + sy * sy) / (h.z * h.z);
    float lobe = exp(-exponent) / (4.0 * PI * alpha_x * alpha_y * sqrt(l.z * v.z));
    return lambert_term(diffuse) + specular * lobe;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_ward(float3 L, float3 V, float3 N, float3 X, float3 Y, WardParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return ((float3)(0.0)); }
    float alpha = p.alpha;
    return ward_model(l, v, alpha, alpha, p.diffuse, p.specular);
}
