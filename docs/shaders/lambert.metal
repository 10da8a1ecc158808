// Lambert: diffuse/pi (Lambert 1760).
// brdfx model `lambert` (`brdfx shader lambert`). f(L, V) in 1/sr, linear RGB, no N.L.

struct LambertParams {
    float3 diffuse; // Lambert albedo of the diffuse term (linear RGB) [0, 1]
};

constant float FRAC_1_PI = 0.318309886183791;

// The Lambert term diffuse/pi.
float3 lambert_term(float3 diffuse) {
    return diffuse * FRAC_1_PI;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
float3 brdf_lambert(float3 L, float3 V, float3 N, float3 X, float3 Y, LambertParams p) {
    float3 l = float3(dot(L, X), dot(L, Y), dot(L, N));
    float3 v = float3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return float3(0.0); }
    return lambert_term(p.diffuse);
}
