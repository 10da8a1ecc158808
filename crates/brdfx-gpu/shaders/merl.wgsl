// Measured BRDFs on the GPU: the WGSL twin of brdfx_core::measured (grid.rs:
// MerlAngles::from_directions and bin_coordinates; mod.rs: Measured::eval_angles, nearest bin
// or trilinear interpolation, and the reciprocal ordering of eval_local), in f32. The table is
// the MERL grid of 90 x 90 x 180 bins (theta_h on a square-root scale, theta_d linear, phi_d
// folded to [0, pi)), each bin's RGB triple in 1/sr (a negative channel: unmeasured), read
// through `merl_value(i)` (float i = 3 * bin + channel), which the including module defines.
// theta_h comes from atan2 of the half vector, accurate near the pole in f32 (the first bins
// are 0.011 degrees wide; acos would not resolve them).

const MERL_PI: f32 = 3.14159265358979;
const MERL_THETA_H_BINS: u32 = 90u;
const MERL_THETA_D_BINS: u32 = 90u;
const MERL_PHI_D_BINS: u32 = 180u;

// The continuous bin coordinates (u_h, u_d, u_phi) of the pair (l, v), both unit; w = 0 when
// l = -v.
fn merl_coordinates(l: vec3<f32>, v: vec3<f32>) -> vec4<f32> {
    let sum = l + v;
    let len = length(sum);
    if (!(len > 0.0)) {
        return vec4<f32>(0.0);
    }
    let h = polar_angles(sum / len);
    // d = Rot_y(-theta_h) Rot_z(-phi_h) l: l in the frame whose pole is the half vector.
    let a = rotate_z(l, -h.y);
    let sy = sin(-h.x);
    let cy = cos(-h.x);
    let d = polar_angles(vec3<f32>(cy * a.x + sy * a.z, a.y, -sy * a.x + cy * a.z));
    var phi_d = d.y;
    if (phi_d < 0.0) {
        phi_d = phi_d + MERL_PI;
    }
    if (phi_d >= MERL_PI || phi_d < 0.0) {
        phi_d = 0.0;
    }
    return vec4<f32>(
        sqrt(max(h.x, 0.0) / (0.5 * MERL_PI)) * f32(MERL_THETA_H_BINS),
        max(d.x, 0.0) / (0.5 * MERL_PI) * f32(MERL_THETA_D_BINS),
        phi_d / MERL_PI * f32(MERL_PHI_D_BINS),
        1.0,
    );
}

// The stored triple of bin (th, td, pd).
fn merl_bin(th: u32, td: u32, pd: u32) -> vec3<f32> {
    let i = 3u * (pd + MERL_PHI_D_BINS * (td + MERL_THETA_D_BINS * th));
    return vec3<f32>(merl_value(i), merl_value(i + 1u), merl_value(i + 2u));
}

fn merl_floor_index(u: f32, n: u32) -> u32 {
    return min(u32(max(floor(u), 0.0)), n - 1u);
}

// Measured::eval_angles with Interpolation::Nearest: the bin MERL's reference reader reads.
fn merl_nearest(c: vec3<f32>) -> vec3<f32> {
    let rgb = merl_bin(
        merl_floor_index(c.x, MERL_THETA_H_BINS),
        merl_floor_index(c.y, MERL_THETA_D_BINS),
        merl_floor_index(c.z, MERL_PHI_D_BINS),
    );
    return max(rgb, vec3<f32>(0.0));
}

// Two neighbours along a clamped axis of n bins, and the upper one's weight.
fn merl_clamped(u: f32, n: u32) -> vec2<f32> {
    let t = clamp(u - 0.5, 0.0, f32(n - 1u));
    let lower = min(floor(t), f32(n - 2u));
    return vec2<f32>(lower, t - lower);
}

// Measured::eval_angles with Interpolation::Trilinear: the eight bin centres around c
// (phi_d wraps around), unmeasured channels left out of the weights.
fn merl_trilinear(c: vec3<f32>) -> vec3<f32> {
    let h = merl_clamped(c.x, MERL_THETA_H_BINS);
    let d = merl_clamped(c.y, MERL_THETA_D_BINS);
    let t = c.z - 0.5;
    let lower = floor(t);
    let wp = t - lower;
    let p0 = u32(((i32(lower) % 180) + 180) % 180);
    var sum = vec3<f32>(0.0);
    var weight = vec3<f32>(0.0);
    for (var a = 0u; a < 2u; a++) {
        let w_a = select(1.0 - h.y, h.y, a == 1u);
        for (var b = 0u; b < 2u; b++) {
            let w_b = select(1.0 - d.y, d.y, b == 1u);
            for (var k = 0u; k < 2u; k++) {
                let w_c = select(1.0 - wp, wp, k == 1u);
                let w = w_a * w_b * w_c;
                let rgb = merl_bin(u32(h.x) + a, u32(d.x) + b, (p0 + k) % MERL_PHI_D_BINS);
                let measured = rgb >= vec3<f32>(0.0);
                sum = sum + select(vec3<f32>(0.0), w * rgb, measured);
                weight = weight + select(vec3<f32>(0.0), vec3<f32>(w), measured);
            }
        }
    }
    return select(vec3<f32>(0.0), sum / max(weight, vec3<f32>(1e-30)), weight > vec3<f32>(1e-9));
}

// Whether a <= b in lexicographic order of (x, y, z), as Rust compares [f32; 3].
fn merl_lexicographic_le(a: vec3<f32>, b: vec3<f32>) -> bool {
    if (a.x != b.x) {
        return a.x < b.x;
    }
    if (a.y != b.y) {
        return a.y < b.y;
    }
    return a.z <= b.z;
}

// Brdf::f of a Measured model for local directions L and V (any length): zero for a zero or
// non-finite vector or one at or below the horizon; `trilinear` picks the interpolation.
fn merl_brdf(L: vec3<f32>, V: vec3<f32>, trilinear: bool) -> vec3<f32> {
    let ln = try_normalize(L);
    let vn = try_normalize(V);
    if (ln.w == 0.0 || vn.w == 0.0 || ln.z <= 0.0 || vn.z <= 0.0) {
        return vec3<f32>(0.0);
    }
    var l = ln.xyz;
    var v = vn.xyz;
    if (!merl_lexicographic_le(l, v)) {
        l = vn.xyz;
        v = ln.xyz;
    }
    let c = merl_coordinates(l, v);
    if (c.w == 0.0) {
        return vec3<f32>(0.0);
    }
    var value = merl_nearest(c.xyz);
    if (trilinear) {
        value = merl_trilinear(c.xyz);
    }
    if (all(value < vec3<f32>(3.0e38))) {
        return max(value, vec3<f32>(0.0));
    }
    return vec3<f32>(0.0);
}
