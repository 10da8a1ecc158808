// Ashikhmin & Shirley's anisotropic Phong (JGT 2000), specular with Schlick F plus the coupled
// diffuse 28 Rd/(23 pi) (1 - Rs)(1 - (1 - N.L/2)^5)(1 - (1 - N.V/2)^5); nu runs along X.
// brdfx model `ashikhmin_shirley` (`brdfx shader ashikhmin_shirley`). f(L, V) in 1/sr, linear RGB, no N.L.

struct AshikhminShirleyParams {
    nu: f32, // Phong exponent along the tangent X [1, 10000]
    nv: f32, // Phong exponent along the bitangent Y [1, 10000]
    diffuse: vec3<f32>, // Rd, diffuse reflectance (linear RGB) [0, 1]
    specular: vec3<f32>, // Rs, specular reflectance at normal incidence (linear RGB) [0, 1]
}

// v / |v| as glam writes it: v times the reciprocal of the length.
fn unit(v: vec3<f32>) -> vec3<f32> {
    return v * (1.0 / length(v));
}

const PI: f32 = 3.14159265358979;

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
fn fresnel_schlick(f0: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let m = clamp(1.0 - cos_theta, 0.0, 1.0);
    let m5 = m * m * m * m * m;
    return f0 + (vec3<f32>(1.0) - f0) * m5;
}

fn pow5(x: f32) -> f32 {
    return x * x * x * x * x;
}

// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.
fn brdf_ashikhmin_shirley(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>, p: AshikhminShirleyParams) -> vec3<f32> {
    let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));
    let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));
    if (l.z <= 0.0 || v.z <= 0.0) { return vec3<f32>(0.0); }
    let nu = p.nu;
    let nv = p.nv;
    let rd = p.diffuse;
    let rs = p.specular;
    let h = unit(l + v);
    let sin2 = h.x * h.x + h.y * h.y;
    var exponent = 0.5 * (nu + nv);
    if (sin2 > 1e-12) {
        exponent = (nu * h.x * h.x + nv * h.y * h.y) / sin2;
    }
    let hl = max(dot(h, l), 1e-6);
    let norm = sqrt((nu + 1.0) * (nv + 1.0)) / (8.0 * PI);
    let lobe = norm * pow(h.z, exponent) / (hl * max(l.z, v.z));
    let specular = fresnel_schlick(rs, hl) * lobe;
    let diffuse = rd * (vec3<f32>(1.0) - rs) * (28.0 / (23.0 * PI))
        * (1.0 - pow5(1.0 - 0.5 * l.z)) * (1.0 - pow5(1.0 - 0.5 * v.z));
    return specular + diffuse;
}
