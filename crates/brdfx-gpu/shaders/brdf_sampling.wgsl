// A model's importance sampler on the GPU: the WGSL twin of brdfx_core::sampling::plan
// (SamplingPlan::sample and ::pdf) and of the warps it uses (half_vector.rs, cosine_power.rs,
// microfacet.rs, mixture.rs, tabulated.rs), with the same conventions: local frame (normal +Z),
// densities per unit solid angle. The host packs the plan into `brdf_sampling`
// (brdfx_gpu::brdf_sampling::SamplingBlock); tabulated strategies read their tables through
// sampling.wgsl's `distribution_value`. Needs the library prelude and sampling.wgsl, and from
// the including module `brdf_sampling: BrdfSampling`.

struct BrdfSampling {
    // x: strategy (0 diffuse only, 1 half vector, 2 GGX visible normals, 3 Beckmann,
    // 4 Ashikhmin-Shirley, 5 mirror lobe, 6 tabulated); y: the half-vector density (0 power,
    // 1 cosine power, 2 Schlick, 3 Rayleigh); z: view factor (0 one, 1 Schlick, 2 dielectric,
    // 3 mirror lobe); w: unused.
    kind: vec4<u32>,
    // x: A_d, y: A_s, z: the view factor's parameter (F0, ior or n); w: unused.
    albedo: vec4<f32>,
    // The strategy's parameters: x: n (half-vector densities, mirror lobe), alpha (GGX), alpha_x
    // (Beckmann) or nu (Ashikhmin-Shirley); y: alpha_y or nv; z: the Rayleigh density's mass
    // M = 1 - exp(-n pi^2/8); w: unused.
    shape: vec4<f32>,
    // The cosine-power sampler: x: near member, y: far member (0..5 for a = 2..64),
    // z: the near piece's probability, w: I_near + I_far.
    power: vec4<f32>,
    // Its pieces: x0, x1, t0, q.
    near: vec4<f32>,
    far: vec4<f32>,
    // x: x_merge of the cosine-power sampler.
    join: vec4<f32>,
    // Tabulated: x: the first table's offset in the distribution table, y: view bins,
    // z: theta cells, w: phi cells.
    table: vec4<u32>,
};

// ln(1 + x), accurate for small x (Goldberg 1991, theorem 4).
fn brdf_ln1p(x: f32) -> f32 {
    let u = 1.0 + x;
    if (u == 1.0) {
        return x;
    }
    return log(u) * (x / (u - 1.0));
}

// exp(x) - 1, accurate for small x (Kahan's trick).
fn brdf_expm1(x: f32) -> f32 {
    let u = exp(x);
    if (u == 1.0) {
        return x;
    }
    let um1 = u - 1.0;
    if (um1 == -1.0) {
        return -1.0;
    }
    return um1 * (x / log(u));
}

// half_vector::from_one_minus_cos.
fn from_one_minus_cos(one_minus_c: f32, phi: f32) -> vec3<f32> {
    let d = clamp(one_minus_c, 0.0, 1.0);
    let s = sqrt(max(d * (2.0 - d), 0.0));
    return vec3<f32>(s * cos(phi), s * sin(phi), 1.0 - d);
}

// half_vector::one_minus_cos.
fn one_minus_cos(h: vec3<f32>) -> f32 {
    return (h.x * h.x + h.y * h.y) / (1.0 + h.z);
}

// cosine_power::PowerPiece::sample for the member `member` (a = 2^(member + 1)).
fn power_piece_sample(member: f32, piece: vec4<f32>, u: f32) -> f32 {
    let a = exp2(member + 1.0);
    let x = piece.x - a * piece.z * brdf_expm1(brdf_ln1p(-u * piece.w) / (a + 1.0));
    return clamp(x, piece.x, piece.y);
}

// cosine_power::CosinePowerSampler::sample_x.
fn cosine_power_sample_x(u: f32) -> f32 {
    let s = brdf_sampling;
    let p = s.power.z;
    if (u < p || p >= 1.0) {
        return power_piece_sample(s.power.x, s.near, min(u / p, 1.0));
    }
    return power_piece_sample(s.power.y, s.far, clamp((u - p) / (1.0 - p), 0.0, 1.0));
}

// cosine_power::CosinePowerSampler::density_x.
fn cosine_power_density_x(x: f32) -> f32 {
    let s = brdf_sampling;
    let n = s.shape.x;
    if (x < 0.0 || x > n || s.power.w <= 0.0) {
        return 0.0;
    }
    var member = s.power.y;
    if (x <= s.join.x) {
        member = s.power.x;
    }
    return cosine_power_member_of_x(u32(member), x) / s.power.w;
}

// HalfVectorDensity::sample.
fn half_vector_sample(u: vec2<f32>) -> vec3<f32> {
    let s = brdf_sampling;
    let n = s.shape.x;
    let phi = 2.0 * PI * u.y;
    let density = s.kind.y;
    if (density == 0u) {
        return from_one_minus_cos(1.0 - pow(u.x, 1.0 / (n + 1.0)), phi);
    }
    if (density == 1u) {
        return from_one_minus_cos(cosine_power_sample_x(u.x) / n, phi);
    }
    if (density == 2u) {
        if (n - 1.0 > 1e-4) {
            return from_one_minus_cos(brdf_expm1(u.x * log(n)) / (n - 1.0), phi);
        }
        return from_one_minus_cos(u.x, phi);
    }
    let gamma = min(sqrt(max(-2.0 * brdf_ln1p(-u.x * s.shape.z) / n, 0.0)), 0.5 * PI);
    return vec3<f32>(sin(gamma) * cos(phi), sin(gamma) * sin(phi), max(cos(gamma), 0.0));
}

// HalfVectorDensity::pdf_h.
fn half_vector_pdf_h(h: vec3<f32>) -> f32 {
    if (h.z < 0.0) {
        return 0.0;
    }
    let s = brdf_sampling;
    let n = s.shape.x;
    let density = s.kind.y;
    var p = 0.0;
    if (density == 0u) {
        p = (n + 1.0) * pow(h.z, n);
    } else if (density == 1u) {
        p = n * cosine_power_density_x(n * one_minus_cos(h));
    } else if (density == 2u) {
        let k = n - 1.0;
        p = 1.0;
        if (k > 1e-4) {
            p = k / ((n - k * h.z) * log(n));
        }
    } else {
        let sin_h = sqrt(h.x * h.x + h.y * h.y);
        let gamma = atan2(sin_h, h.z);
        var ratio = 1.0;
        if (sin_h > 1e-7) {
            ratio = gamma / sin_h;
        }
        p = n * ratio * exp(-0.5 * n * gamma * gamma) / s.shape.z;
    }
    return p / (2.0 * PI);
}

// microfacet::ggx_visible_normal (Heitz 2018's density by Dupuy & Benyoub 2023's spherical
// caps, isotropic alpha).
fn ggx_visible_normal(v: vec3<f32>, alpha: f32, u: vec2<f32>) -> vec3<f32> {
    let stretched = normalize(vec3<f32>(alpha * v.x, alpha * v.y, v.z));
    let phi = 2.0 * PI * u.y;
    let z = (1.0 - u.x) * (1.0 + stretched.z) - stretched.z;
    let sin_theta = sqrt(max(1.0 - z * z, 0.0));
    let h = vec3<f32>(sin_theta * cos(phi), sin_theta * sin(phi), z) + stretched;
    let m = vec3<f32>(alpha * h.x, alpha * h.y, max(h.z, 0.0));
    let len = length(m);
    if (len > 0.0) {
        return m / len;
    }
    return vec3<f32>(0.0, 0.0, 1.0);
}

// microfacet::ggx_visible_normal_pdf.
fn ggx_visible_normal_pdf(v: vec3<f32>, h: vec3<f32>, alpha: f32) -> f32 {
    let vh = dot(v, h);
    if (vh <= 0.0 || h.z <= 0.0) {
        return 0.0;
    }
    let g1 = 1.0 / (1.0 + ggx_lambda(v.z, alpha));
    return g1 * vh * ggx(h.z, alpha) / v.z;
}

// microfacet::beckmann_half_vector (Walter 2005).
fn beckmann_half_vector(alpha_x: f32, alpha_y: f32, u: vec2<f32>) -> vec3<f32> {
    let angle = 2.0 * PI * u.y;
    let phi = atan2(alpha_y * sin(angle), alpha_x * cos(angle));
    let sp = sin(phi);
    let cp = cos(phi);
    let denom = cp * cp / (alpha_x * alpha_x) + sp * sp / (alpha_y * alpha_y);
    let tan2 = -brdf_ln1p(-u.x) / denom;
    if (!(tan2 < 3.0e38)) {
        return vec3<f32>(cp, sp, 0.0);
    }
    let c = 1.0 / sqrt(1.0 + tan2);
    let s = sqrt(tan2 / (1.0 + tan2));
    return vec3<f32>(s * cp, s * sp, c);
}

// microfacet::beckmann_half_vector_pdf: D(H) (N.H).
fn beckmann_half_vector_pdf(h: vec3<f32>, alpha_x: f32, alpha_y: f32) -> f32 {
    if (h.z <= 0.0) {
        return 0.0;
    }
    return beckmann(h, alpha_x, alpha_y) * h.z;
}

// microfacet::ashikhmin_shirley_half_vector (Ashikhmin & Shirley 2000, eq. 9).
fn ashikhmin_shirley_half_vector(nu: f32, nv: f32, u: vec2<f32>) -> vec3<f32> {
    let quarter = min(u.y * 4.0, 3.999999);
    let quadrant = u32(quarter);
    let t = quarter - f32(quadrant);
    let base = atan(sqrt((nu + 1.0) / (nv + 1.0)) * tan(0.5 * PI * t));
    var phi = base;
    if (quadrant == 1u) {
        phi = PI - base;
    } else if (quadrant == 2u) {
        phi = PI + base;
    } else if (quadrant == 3u) {
        phi = 2.0 * PI - base;
    }
    let sp = sin(phi);
    let cp = cos(phi);
    let exponent = nu * cp * cp + nv * sp * sp;
    let c = pow(max(1.0 - u.x, 0.0), 1.0 / (exponent + 1.0));
    let s = sqrt(max(1.0 - c * c, 0.0));
    return vec3<f32>(s * cp, s * sp, c);
}

// microfacet::ashikhmin_shirley_half_vector_pdf.
fn ashikhmin_shirley_half_vector_pdf(h: vec3<f32>, nu: f32, nv: f32) -> f32 {
    if (h.z <= 0.0) {
        return 0.0;
    }
    let sin2 = h.x * h.x + h.y * h.y;
    var exponent = 0.5 * (nu + nv);
    if (sin2 > 1e-12) {
        exponent = (nu * h.x * h.x + nv * h.y * h.y) / sin2;
    }
    return sqrt((nu + 1.0) * (nv + 1.0)) / (2.0 * PI) * pow(min(h.z, 1.0), exponent);
}

// Two unit vectors completing unit `axis` to an orthonormal frame: Duff et al., "Building an
// Orthonormal Basis, Revisited" (JCGT 6(1), 2017), as microfacet::frame_around and glam's
// Vec3::any_orthonormal_pair compute it (the sign from z's sign bit, so -0 counts as negative).
fn orthonormal_pair(axis: vec3<f32>) -> array<vec3<f32>, 2> {
    let sign = select(1.0, -1.0, (bitcast<u32>(axis.z) >> 31u) != 0u);
    let a = -1.0 / (sign + axis.z);
    let b = axis.x * axis.y * a;
    return array<vec3<f32>, 2>(
        vec3<f32>(1.0 + sign * axis.x * axis.x * a, sign * b, -sign * axis.x),
        vec3<f32>(b, sign + axis.y * axis.y * a, -axis.y),
    );
}

// microfacet::cosine_lobe_around (Lafortune & Willems 1994).
fn cosine_lobe_around(axis: vec3<f32>, n: f32, u: vec2<f32>) -> vec3<f32> {
    let c = pow(u.x, 1.0 / (n + 1.0));
    let s = sqrt(max(1.0 - c * c, 0.0));
    let phi = 2.0 * PI * u.y;
    let frame = orthonormal_pair(axis);
    return normalize(c * axis + s * (cos(phi) * frame[0] + sin(phi) * frame[1]));
}

// microfacet::cosine_lobe_around_pdf.
fn cosine_lobe_around_pdf(axis: vec3<f32>, n: f32, l: vec3<f32>) -> f32 {
    let c = dot(axis, l);
    if (c <= 0.0) {
        return 0.0;
    }
    return (n + 1.0) / (2.0 * PI) * pow(min(c, 1.0), n);
}

// tabulated.rs's `angles`: (theta, phi in [0, 2 pi)) of a unit direction.
fn tabulated_angles(d: vec3<f32>) -> vec2<f32> {
    let a = polar_angles(d);
    return vec2<f32>(a.x, select(a.y, a.y + 2.0 * PI, a.y < 0.0));
}

// The offset of the table of v's view bin.
fn tabulated_table(v: vec3<f32>) -> u32 {
    let t = brdf_sampling.table;
    let bins = t.y;
    let k = min(u32(tabulated_angles(v).x / (0.5 * PI) * f32(bins)), bins - 1u);
    return t.x + k * (t.z + 1u + t.z * (t.w + 1u));
}

// TabulatedSampler::sample.
fn tabulated_sample(v: vec3<f32>, u: vec2<f32>) -> vec3<f32> {
    let t = brdf_sampling.table;
    let p = distribution_sample(tabulated_table(v), t.w, t.z, u);
    let theta = p.y * 0.5 * PI;
    let phi = p.x * 2.0 * PI;
    let l = vec3<f32>(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    return rotate_z(l, tabulated_angles(v).y);
}

// TabulatedSampler::pdf.
fn tabulated_pdf(v: vec3<f32>, l: vec3<f32>) -> f32 {
    let t = brdf_sampling.table;
    let a = tabulated_angles(rotate_z(l, -tabulated_angles(v).y));
    let s = sin(a.x);
    if (l.z <= 0.0 || s <= 0.0) {
        return 0.0;
    }
    let p = vec2<f32>(a.y / (2.0 * PI), a.x / (0.5 * PI));
    return distribution_pdf(tabulated_table(v), t.w, t.z, p) / (PI * PI * s);
}

// LobeMixture::from_albedos with the view factor: the specular strategy's probability q.
fn brdf_specular_probability(v: vec3<f32>) -> f32 {
    let s = brdf_sampling;
    if (s.kind.x == 0u) {
        return 0.0;
    }
    var factor = 1.0;
    let c = v.z;
    if (s.kind.z == 1u) {
        factor = fresnel_schlick(vec3<f32>(s.albedo.z), c).x;
    } else if (s.kind.z == 2u) {
        factor = fresnel_dielectric(c, s.albedo.z);
    } else if (s.kind.z == 3u) {
        factor = min(2.0 * PI / (s.albedo.z + 1.0) * c, PI);
    }
    var d = s.albedo.x;
    var a = s.albedo.y * factor;
    if (!(d > 0.0 && d < 3.0e38)) {
        d = 0.0;
    }
    if (!(a > 0.0 && a < 3.0e38)) {
        a = 0.0;
    }
    if (d + a > 0.0) {
        return a / (d + a);
    }
    return 0.5;
}

// The specular strategy's direction for u (before normalisation).
fn brdf_specular_sample(v: vec3<f32>, u: vec2<f32>) -> vec3<f32> {
    let s = brdf_sampling;
    let strategy = s.kind.x;
    if (strategy == 5u) {
        return cosine_lobe_around(mirror(v), s.shape.x, u);
    }
    if (strategy == 6u) {
        return tabulated_sample(v, u);
    }
    var h = vec3<f32>(0.0, 0.0, 1.0);
    if (strategy == 1u) {
        h = half_vector_sample(u);
    } else if (strategy == 2u) {
        h = ggx_visible_normal(v, s.shape.x, u);
    } else if (strategy == 3u) {
        h = beckmann_half_vector(s.shape.x, s.shape.y, u);
    } else {
        h = ashikhmin_shirley_half_vector(s.shape.x, s.shape.y, u);
    }
    return 2.0 * dot(v, h) * h - v;
}

// The specular strategy's density at unit l.
fn brdf_specular_pdf(v: vec3<f32>, l: vec3<f32>) -> f32 {
    let s = brdf_sampling;
    let strategy = s.kind.x;
    if (strategy == 5u) {
        return cosine_lobe_around_pdf(mirror(v), s.shape.x, l);
    }
    if (strategy == 6u) {
        return tabulated_pdf(v, l);
    }
    let sum = l + v;
    let len = length(sum);
    if (!(len > 0.0)) {
        return 0.0;
    }
    let h = sum / len;
    var ph = 0.0;
    if (strategy == 1u) {
        ph = half_vector_pdf_h(h);
    } else if (strategy == 2u) {
        ph = ggx_visible_normal_pdf(v, h, s.shape.x);
    } else if (strategy == 3u) {
        ph = beckmann_half_vector_pdf(h, s.shape.x, s.shape.y);
    } else {
        ph = ashikhmin_shirley_half_vector_pdf(h, s.shape.x, s.shape.y);
    }
    let vh = abs(dot(v, h));
    if (vh > 0.0) {
        return ph / (4.0 * vh);
    }
    return 0.0;
}

// SamplingPlan::sample then sample_towards' normalisation: (unit l, 1) for unit v above the
// horizon and u in [0, 1]^2, or (0, 0) when the draw is lost below the horizon.
fn brdf_sample(v: vec3<f32>, u: vec2<f32>) -> vec4<f32> {
    let q = brdf_specular_probability(v);
    var l = vec3<f32>(0.0);
    if (q > 0.0 && (u.x < q || q >= 1.0)) {
        l = brdf_specular_sample(v, vec2<f32>(min(u.x / q, 1.0), u.y));
    } else {
        l = cosine_hemisphere(vec2<f32>(clamp((u.x - q) / (1.0 - q), 0.0, 1.0), u.y));
    }
    let len = length(l);
    if (!(len > 0.0 && len < 3.0e38)) {
        return vec4<f32>(0.0);
    }
    l = l / len;
    if (!(l.z > 0.0)) {
        return vec4<f32>(0.0);
    }
    return vec4<f32>(l, 1.0);
}

// SamplingPlan::pdf: the density (1/sr) of brdf_sample at unit l above the horizon.
fn brdf_pdf(v: vec3<f32>, l: vec3<f32>) -> f32 {
    let q = brdf_specular_probability(v);
    var p = (1.0 - q) * max(l.z, 0.0) * FRAC_1_PI;
    if (q > 0.0) {
        p = p + q * brdf_specular_pdf(v, l);
    }
    if (p > 0.0 && p < 3.0e38) {
        return p;
    }
    return 0.0;
}
