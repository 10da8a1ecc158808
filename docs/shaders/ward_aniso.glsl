// Ward, anisotropic (Ward 1992; Walter 2005): diffuse/pi + specular *
// exp(-tan^2(theta_h)(cos^2(phi_h)/ax^2 + sin^2(phi_h)/ay^2)) / (4 pi ax ay sqrt(cos_i cos_o)).
// brdfx model `ward_aniso` (`brdfx shader ward_aniso`). f(L, V) in 1/sr, linear RGB, no N.L.

struct WardAnisoParams {
    float alpha_x; // RMS slope along the tangent X [0.01, 1]
    float alpha_y; // RMS slope along the bitangent Y [0.01, 1]
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
    vec3 specular; // colour the specular lobe is multiplied by (linear RGB) [0, 1]
};

const float PI = 3.14159265358979;

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

vec3 ward_model(vec3 l, vec3 v, float alpha_x, float alpha_y, vec3 diffuse, vec3 specular) {
    vec3 h = l + v;
    float sx = h.x / alpha_x;
    float sy = h.y / alpha_y;
    float exponent = (sx * sx + sy * sy) / (h.z * h.z);
    float lobe = exp(-exponent) / (4.0 * PI * alpha_x * alpha_y * sqrt(l.z * v.z));
    return lambert_term(diffuse) + specular * lobe;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_ward_aniso(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, WardAnisoParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    return ward_model(l, v, p.alpha_x, p.alpha_y, p.diffuse, p.specular);
}
