// Microfacet building blocks (brdfx-core `microfacet`): distributions D normalised so that
// the integral of D(h) (N.H) over the hemisphere is 1 (Walter et al. 2007), Fresnel factors F,
// shadowing-masking G.

// Beckmann's anisotropic distribution (Beckmann & Spizzichino 1963; Walter et al. 2007).
fn beckmann(h: vec3<f32>, alpha_x: f32, alpha_y: f32) -> f32 {
    let cos2 = h.z * h.z;
    if (cos2 <= 0.0) {
        return 0.0;
    }
    let sx = h.x / alpha_x;
    let sy = h.y / alpha_y;
    let exponent = (sx * sx + sy * sy) / cos2;
    return exp(-exponent) / (PI * alpha_x * alpha_y * cos2 * cos2);
}

// Gaussian in the angle, exp(-(theta_h/m)^2) / (pi m^2) (Cook & Torrance 1982).
fn gaussian_angle(h: vec3<f32>, m: f32) -> f32 {
    return exp(-acos_squared(h.z) / (m * m)) / (PI * m * m);
}

// GGX / Trowbridge-Reitz (Walter et al. 2007).
fn ggx(cos_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = cos_h * cos_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Smith's Lambda for GGX.
fn ggx_lambda(cos_theta: f32, alpha: f32) -> f32 {
    let cos2 = cos_theta * cos_theta;
    let tan2 = max(1.0 - cos2, 0.0) / cos2;
    return 0.5 * (-1.0 + sqrt(1.0 + alpha * alpha * tan2));
}

// Height-correlated Smith shadowing-masking for GGX (Heitz 2014).
fn ggx_smith_g(cos_l: f32, cos_v: f32, alpha: f32) -> f32 {
    return 1.0 / (1.0 + ggx_lambda(cos_l, alpha) + ggx_lambda(cos_v, alpha));
}

// The V-groove shadowing-masking of Torrance & Sparrow (1967).
fn v_groove_g(l: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> f32 {
    let vh = max(dot3(v, h), 1e-7);
    let both = 2.0 * h.z / vh;
    return min(min(1.0, both * v.z), both * l.z);
}

// Schlick's Fresnel approximation F0 + (1 - F0)(1 - cos)^5 (Schlick 1994).
fn fresnel_schlick(f0: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let m = clamp(1.0 - cos_theta, 0.0, 1.0);
    let m5 = m * m * m * m * m;
    return f0 + (vec3<f32>(1.0) - f0) * m5;
}

// F0 = ((eta - 1)/(eta + 1))^2.
fn f0_from_ior(eta: f32) -> f32 {
    let r = (eta - 1.0) / (eta + 1.0);
    return r * r;
}

// Exact unpolarised dielectric Fresnel reflectance (Cook & Torrance 1982); 1 under total
// internal reflection.
fn fresnel_dielectric(cos_theta: f32, eta: f32) -> f32 {
    let c = clamp(cos_theta, 0.0, 1.0);
    let g2 = eta * eta + c * c - 1.0;
    if (g2 <= 0.0) {
        return 1.0;
    }
    let g = sqrt(g2);
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return 0.5 * a * a * (1.0 + b * b);
}

// Unpolarised Fresnel reflectance for the complex index n - i k (pbrt-v3's FrConductor).
fn fresnel_conductor(cos_theta: f32, n: f32, k: f32) -> f32 {
    let c = clamp(cos_theta, 0.0, 1.0);
    let c2 = c * c;
    let s2 = 1.0 - c2;
    let t0 = n * n - k * k - s2;
    let a2b2 = sqrt(t0 * t0 + 4.0 * n * n * k * k);
    let t1 = a2b2 + c2;
    let a = sqrt(max(0.5 * (a2b2 + t0), 0.0));
    let t2 = 2.0 * c * a;
    let rs = (t1 - t2) / (t1 + t2);
    let t3 = c2 * a2b2 + s2 * s2;
    let t4 = t2 * s2;
    let rp = rs * (t3 - t4) / (t3 + t4);
    return 0.5 * (rp + rs);
}

// Ward's anisotropic Gaussian model in Walter's form (Ward 1992; Walter 2005), with the
// unnormalised half vector (the exponent is a ratio).
fn ward_model(l: vec3<f32>, v: vec3<f32>, alpha_x: f32, alpha_y: f32, diffuse: vec3<f32>, specular: vec3<f32>) -> vec3<f32> {
    let h = l + v;
    let sx = h.x / alpha_x;
    let sy = h.y / alpha_y;
    let exponent = (sx * sx + sy * sy) / (h.z * h.z);
    let lobe = exp(-exponent) / (4.0 * PI * alpha_x * alpha_y * sqrt(l.z * v.z));
    return lambert_term(diffuse) + specular * lobe;
}
