// Ashikhmin & Shirley's anisotropic Phong (JGT 2000), specular with Schlick F plus the coupled
// diffuse 28 Rd/(23 pi) (1 - Rs)(1 - (1 - N.L/2)^5)(1 - (1 - N.V/2)^5); nu runs along X.
// brdfx model `ashikhmin_shirley` (`brdfx shader ashikhmin_shirley`). f(L, V) in 1/sr, linear RGB, no N.L.

struct AshikhminShirleyParams {
    float nu; // Phong exponent along the tangent X [1, 10000]
    float nv; // Phong exponent along the bitangent Y [1, 10000]
    vec3 diffuse; // Rd, diffuse reflectance (linear RGB) [0, 1]
    vec3 specular; // Rs, specular reflectance at normal incidence (linear RGB) [0, 1]
};

// v / |v| as glam writes it: v times the reciprocal of the length.
vec3 unit(vec3 v) {
    return v * (1.0 / length(v));
}

const float PI = 3.14159265358979;

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
vec3 fresnel_schlick(vec3 f0, float cos_theta) {
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m5 = m * m * m * m * m;
    return f0 + (vec3(1.0) - f0) * m5;
}

float pow5(float x) {
    return x * x * x * x * x;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
vec3 brdf_ashikhmin_shirley(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, AshikhminShirleyParams p) {
    vec3 l = vec3(dot(L, X), dot(L, Y), dot(L, N));
    vec3 v = vec3(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3(0.0); }
    float nu = p.nu;
    float nv = p.nv;
    vec3 rd = p.diffuse;
    vec3 rs = p.specular;
    vec3 h = unit(l + v);
    float sin2 = h.x * h.x + h.y * h.y;
    float exponent = 0.5 * (nu + nv);
    if (sin2 > 1e-12) {
        exponent = (nu * h.x * h.x + nv * h.y * h.y) / sin2;
    }
    float hl = max(dot(h, l), 1e-6);
    float norm = sqrt((nu + 1.0) * (nv + 1.0)) / (8.0 * PI);
    float lobe = norm * pow(h.z, exponent) / (hl * max(l.z, v.z));
    vec3 specular = fresnel_schlick(rs, hl) * lobe;
    vec3 diffuse = rd * (vec3(1.0) - rs) * (28.0 / (23.0 * PI))
        * (1.0 - pow5(1.0 - 0.5 * l.z)) * (1.0 - pow5(1.0 - 0.5 * v.z));
    return specular + diffuse;
}
