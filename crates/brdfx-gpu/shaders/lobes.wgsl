// Specular lobes as scalar functions of c = N.H and the shininess n (brdfx-core `lobe`):
// unnormalised, peak 1 at c = 1. The cosine-power family f_a = max(0, 1 - x/a)^a with
// x = n (1 - c) is R. F. Lyon, Apple TR #43 (1993); f_416 is Romanyuk et al. (2023).
// The join constants (JOIN_X_*, MERGE_*) are generated from brdfx-core and prepended.

// Blinn's lobe c^n with pow (Blinn 1977): the reference.
fn lobe_blinn(c: f32, n: f32) -> f32 {
    return pow(clamp(c, 0.0, 1.0), n);
}

// x = n (1 - c), the variable every cosine-power lobe depends on.
fn lobe_x(c: f32, n: f32) -> f32 {
    return n * (1.0 - min(c, 1.0));
}

fn cosine_power_2_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 2.0, 0.0);
    return t * t;
}

fn cosine_power_4_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 4.0, 0.0);
    let t2 = t * t;
    return t2 * t2;
}

fn cosine_power_8_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 8.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    return t4 * t4;
}

fn cosine_power_16_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 16.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    return t8 * t8;
}

fn cosine_power_32_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 32.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    let t16 = t8 * t8;
    return t16 * t16;
}

fn cosine_power_64_of_x(x: f32) -> f32 {
    let t = max(1.0 - x / 64.0, 0.0);
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    let t16 = t8 * t8;
    let t32 = t16 * t16;
    return t32 * t32;
}

// The member f_a of the family with a = 2^(member + 1) (member 0..5 = a 2..64). An if-chain
// rather than a switch: naga's GLSL round trip turns returning switch cases into fall-through
// cases that its WGSL back end cannot write.
fn cosine_power_member_of_x(member: u32, x: f32) -> f32 {
    if (member == 0u) {
        return cosine_power_2_of_x(x);
    } else if (member == 1u) {
        return cosine_power_4_of_x(x);
    } else if (member == 2u) {
        return cosine_power_8_of_x(x);
    } else if (member == 3u) {
        return cosine_power_16_of_x(x);
    } else if (member == 4u) {
        return cosine_power_32_of_x(x);
    }
    return cosine_power_64_of_x(x);
}

// f_4(c) for shininess n.
fn lobe_f4(c: f32, n: f32) -> f32 {
    return cosine_power_4_of_x(lobe_x(c, n));
}

// f_16(c) for shininess n.
fn lobe_f16(c: f32, n: f32) -> f32 {
    return cosine_power_16_of_x(lobe_x(c, n));
}

// f_416(c): f_4 where x <= x_merge (the epicentre), f_16 beyond (zero past lim(n)).
fn lobe_f416(c: f32, n: f32, x_merge: f32) -> f32 {
    let x = lobe_x(c, n);
    if (x <= x_merge) {
        return cosine_power_4_of_x(x);
    }
    return cosine_power_16_of_x(x);
}

// Schlick's rational lobe c / (n - n c + c) (Schlick 1994).
fn lobe_schlick(c: f32, n: f32) -> f32 {
    let cc = clamp(c, 0.0, 1.0);
    return cc / (n - n * cc + cc);
}

// acos(c)^2 to f32 precision. GPU acos loses relative precision as c nears 1 (lavapipe's
// computes 1 - c^2), which exp(-n gamma^2 / 2) amplifies by n gamma^2 (0.23 % at n = 10000);
// there x = 1 - c is exact and acos(1 - x)^2 = 2 sum_k (2x)^k / (k^2 C(2k, k)), six terms of
// which are within 3e-9 relative for x <= 1/8 (gamma <= 0.5).
fn acos_squared(c: f32) -> f32 {
    let cc = clamp(c, -1.0, 1.0);
    let x = 1.0 - cc;
    if (x <= 0.125) {
        return x * (2.0 + x * (1.0 / 3.0 + x * (4.0 / 45.0 + x * (1.0 / 35.0 + x * (16.0 / 1575.0 + x * (8.0 / 2079.0))))));
    }
    let gamma = acos(cc);
    return gamma * gamma;
}

// The Gaussian lobe exp(-n gamma^2 / 2), gamma = acos c.
fn lobe_gauss(c: f32, n: f32) -> f32 {
    return exp(-(n * acos_squared(c)) / 2.0);
}

// x_merge = n (1 - cos merge) for a join angle in radians, written as 2 n sin^2(merge/2) so
// that small angles keep their precision in f32.
fn x_of_angle(angle: f32, n: f32) -> f32 {
    let s = sin(0.5 * angle);
    return 2.0 * n * s * s;
}

// The exact join x* moved back from an angle clamped to [0, pi] (brdfx-core `angle_of_x`).
fn x_merge_exact(x_star: f32, n: f32) -> f32 {
    return min(x_star, 2.0 * n);
}

// A piecewise-polynomial merge(n) (cubic coefficients, lowest first) on MERGE_PIECE_RANGES,
// for n inside the pieces' span (they are contiguous; the last piece serves anything past it).
fn merge_angle_pieces(coefficients: array<vec4<f32>, 4>, n: f32) -> f32 {
    var i = 0u;
    while (i < 3u && !(n >= MERGE_PIECE_RANGES[i].x && n <= MERGE_PIECE_RANGES[i].y)) {
        i++;
    }
    let k = coefficients[i];
    return ((k.w * n + k.z) * n + k.y) * n + k.x;
}

// The join of f_416 in the x variable for a join rule (0 exact, 1 the paper's Chebyshev
// pieces, 2 their power-of-two form), as brdfx-core `JoinRule::merge_angle` finds it: the
// approximations serve n inside their pieces, the exact join everything else.
fn f416_x_merge(n: f32, rule: u32) -> f32 {
    if (rule == 0u || n < MERGE_PIECE_RANGES[0].x || n > MERGE_PIECE_RANGES[3].y) {
        return x_merge_exact(JOIN_X_F416, n);
    }
    var merge: f32;
    if (rule == 1u) {
        merge = merge_angle_pieces(MERGE_CHEBYSHEV, n);
    } else {
        merge = merge_angle_pieces(MERGE_POW2, n);
    }
    return x_of_angle(clamp(merge, 0.0, PI), n);
}

// The combined lobe f_ab: member `near` where x <= x_merge, member `far` beyond.
fn lobe_two_piece(near: u32, far: u32, c: f32, n: f32, x_merge: f32) -> f32 {
    let x = lobe_x(c, n);
    if (x <= x_merge) {
        return cosine_power_member_of_x(near, x);
    }
    return cosine_power_member_of_x(far, x);
}
