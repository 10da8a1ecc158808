// Lambert: diffuse/pi (Lambert 1760).
// brdfx model `lambert` (`brdfx shader lambert`). f(L, V) in 1/sr, linear RGB, no N.L.

struct LambertParams {
    vec3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
};

const float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
vec3 lambert_term(vec3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_lambert(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, LambertParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    return lambert_term(p.diffuse);
}
