// Random numbers, hemisphere warps and piecewise-constant 2D sampling: the WGSL twins of
// brdfx_core::sampling (random.rs, mod.rs, distribution.rs), bit for bit for the integer hash
// and the warps, and with f32 CDFs (the core accumulates in f64) for the distribution.

// The PCG hash of one word (Jarzynski & Olano, JCGT 9(3), 2020). u32 arithmetic wraps.
fn pcg_hash(input: u32) -> u32 {
    let state = input * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// A float in [0, 1) from the top 24 bits.
fn unit_float(bits: u32) -> f32 {
    return f32(bits >> 8u) * (1.0 / 16777216.0);
}

// Pair `dimension` of sample `index` of `stream` under `seed` (random::uniform_pair).
fn uniform_pair(seed: u32, stream: u32, index: u32, dimension: u32) -> vec2<f32> {
    let key = pcg_hash(seed ^ pcg_hash(stream ^ pcg_hash(index ^ pcg_hash(dimension))));
    return vec2<f32>(unit_float(key), unit_float(pcg_hash(key)));
}

// Shirley & Chiu's concentric map of [0, 1)^2 onto the unit disc.
fn concentric_disc(u: vec2<f32>) -> vec2<f32> {
    let p = 2.0 * u - vec2<f32>(1.0);
    if (p.x == 0.0 && p.y == 0.0) {
        return vec2<f32>(0.0);
    }
    var r = p.y;
    var theta = 1.5707964 - 0.7853982 * (p.x / p.y);
    if (abs(p.x) > abs(p.y)) {
        r = p.x;
        theta = 0.7853982 * (p.y / p.x);
    }
    return r * vec2<f32>(cos(theta), sin(theta));
}

// Cosine-weighted direction on the upper hemisphere (Malley's method); density cos θ / π.
fn cosine_hemisphere(u: vec2<f32>) -> vec3<f32> {
    let d = concentric_disc(u);
    return vec3<f32>(d, sqrt(max(1.0 - dot(d, d), 0.0)));
}

// Veach's power heuristic (β = 2).
fn power_heuristic(pdf_f: f32, pdf_g: f32) -> f32 {
    let a = pdf_f * pdf_f;
    let b = pdf_g * pdf_g;
    if (a + b > 0.0) {
        return a / (a + b);
    }
    return 0.0;
}

// A piecewise-constant 2D distribution lives in the table that `distribution_value(i)`
// (defined by the module that includes this file) reads, as: marginal CDF (height + 1 floats), then each row's CDF
// (width + 1 floats), from `base`.

// The last cell i of the CDF at `start` (cells `count`) with cdf[i] <= u, skipping empty cells.
fn cdf_cell(start: u32, count: u32, u: f32) -> u32 {
    var lo = 0u;
    var hi = count;
    while (hi - lo > 1u) {
        let mid = (lo + hi) / 2u;
        if (distribution_value(start + mid) <= u) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    var i = lo;
    while (i + 1u < count && distribution_value(start + i + 1u) <= distribution_value(start + i)) {
        i += 1u;
    }
    return i;
}

// The density of cell i of the CDF at `start` relative to [0, 1).
fn cdf_cell_pdf(start: u32, count: u32, i: u32) -> f32 {
    return (distribution_value(start + i + 1u) - distribution_value(start + i)) * f32(count);
}

// Samples the CDF at `start`: (x, pdf, cell).
fn cdf_sample(start: u32, count: u32, u_in: f32) -> vec3<f32> {
    let u = min(clamp(u_in, 0.0, 1.0), 0.99999994);
    let i = cdf_cell(start, count, u);
    let lo = distribution_value(start + i);
    let width = distribution_value(start + i + 1u) - lo;
    var t = 0.5;
    if (width > 0.0) {
        t = clamp((u - lo) / width, 0.0, 1.0);
    }
    let x = clamp((f32(i) + t) / f32(count), f32(i) / f32(count), (f32(i) + 0.99999) / f32(count));
    return vec3<f32>(x, cdf_cell_pdf(start, count, i), f32(i));
}

// (x, y, pdf relative to the unit square) for u in [0, 1]^2; u.y picks the row.
fn distribution_sample(base: u32, width: u32, height: u32, u: vec2<f32>) -> vec3<f32> {
    let row = cdf_sample(base, height, u.y);
    let start = base + height + 1u + u32(row.z) * (width + 1u);
    let column = cdf_sample(start, width, u.x);
    return vec3<f32>(column.x, row.x, row.y * column.y);
}

// The density at p in [0, 1)^2 relative to the unit square.
fn distribution_pdf(base: u32, width: u32, height: u32, p: vec2<f32>) -> f32 {
    let y = min(u32(max(p.y, 0.0) * f32(height)), height - 1u);
    let x = min(u32(max(p.x, 0.0) * f32(width)), width - 1u);
    let start = base + height + 1u + y * (width + 1u);
    return cdf_cell_pdf(base, height, y) * cdf_cell_pdf(start, width, x);
}
