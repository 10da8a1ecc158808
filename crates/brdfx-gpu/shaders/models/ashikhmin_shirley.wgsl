// Ashikhmin & Shirley's anisotropic Phong (JGT 2000), specular with Schlick F plus the coupled
// diffuse 28 Rd/(23 pi) (1 - Rs)(1 - (1 - N.L/2)^5)(1 - (1 - N.V/2)^5); nu runs along X.
// params: nu@0 nv@1 diffuse@2 specular@5
fn pow5(x: f32) -> f32 {
    return x * x * x * x * x;
}

fn brdf_ashikhmin_shirley_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {
    let nu = param(p, 0u);
    let nv = param(p, 1u);
    let rd = param_rgb(p, 2u);
    let rs = param_rgb(p, 5u);
    let h = unit(L + V);
    let sin2 = h.x * h.x + h.y * h.y;
    var exponent = 0.5 * (nu + nv);
    if (sin2 > 1e-12) {
        exponent = (nu * h.x * h.x + nv * h.y * h.y) / sin2;
    }
    let hl = max(dot3(h, L), 1e-6);
    let norm = sqrt((nu + 1.0) * (nv + 1.0)) / (8.0 * PI);
    let lobe = norm * pow(h.z, exponent) / (hl * max(L.z, V.z));
    let specular = fresnel_schlick(rs, hl) * lobe;
    let diffuse = rd * (vec3<f32>(1.0) - rs) * (28.0 / (23.0 * PI))
        * (1.0 - pow5(1.0 - 0.5 * L.z)) * (1.0 - pow5(1.0 - 0.5 * V.z));
    return specular + diffuse;
}
