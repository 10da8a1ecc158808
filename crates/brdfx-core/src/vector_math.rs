//! `exp`, `ln`, `pow`, `atan2`, `sin_cos` (of radians or of turns), `tan`, `ln_1p` and `exp_m1` in plain `f32` arithmetic (no call, no table, no branch), so
//! that a loop calling them vectorises ([`crate::columns::eval_columns`]) and its scalar form
//! gives the same bits ([`crate::Brdf::f`]).
//!
//! The polynomials are those of Cephes' `expf.c`, `logf.c` and `atanf.c` (S. L. Moshier, Cephes
//! Math Library 2.2, 1992): `exp` by `x = n ln 2 + r`, `|r| ≤ ln 2 / 2`, with a degree-5
//! polynomial for `e^r`; `ln` by `x = m · 2^e`, `m ∈ [√½, √2)`, with a degree-8 polynomial in
//! `m − 1`; `atan` reduced to `|t| ≤ tan(π/8)` with a degree-4 polynomial in `t²`. Measured
//! against `f64` here (tests): `exp` and `ln` within 2 ulp of the correctly rounded value (over
//! `[−87, 88]`, and from `10⁻⁴⁴` to `10³⁸`), `atan2` within 3 · 10⁻⁷ radians. They replace
//! `libm`'s `expf`, `logf`, `powf` and `atan2f` where a model's formula would otherwise be
//! evaluated pair by pair. `pow` serves only the columns of the models whose lobe is a cosine
//! raised to a parameter ([`crate::columns::PowerFormula`]): their `f` keeps libm's `powf`,
//! which is faster one value at a time.
//!
//! `sin_cos` is Cephes' `sinf.c`/`cosf.c` (reduction by `π/2` in three Cody–Waite parts,
//! degree-7 and degree-8 polynomials on `[−π/4, π/4]`); `ln_1p` is Kahan's
//! compensated form over `ln` (Goldberg, "What every computer scientist should know about
//! floating-point arithmetic", 1991, Theorem 4) and `exp_m1` is `exp`'s reduction with `e^r − 1`
//! kept apart from the 1: both keep a small argument's relative accuracy, which `ln(1 + y)` and
//! `exp(z) − 1` lose. They serve the
//! vectorised samplers ([`crate::sampling::columns`]), whose scalar twins call libm.
//!
//! `exp` and `ln` evaluate their polynomials by Estrin's scheme (pairs of terms combined with
//! powers of the argument) rather than Horner's: the same operations to within two, but a chain
//! of dependent operations half as long, which a scalar caller ([`crate::Brdf::f`], one pair at
//! a time) waits on.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, LOG2_E, PI};

/// `1.5 · 2²³`: adding and subtracting it rounds an `f32` of magnitude below `2²²` to the
/// nearest integer (ties to even), without `round`'s call on targets without SSE4.1.
const ROUND: f32 = 12_582_912.0;

/// `e^x`: `0` below `ln(2⁻¹²⁶)` ≈ −87.34 (no subnormals), `+∞` above `ln(f32::MAX)` ≈ 88.72, NaN
/// for NaN.
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    let (e_r_minus_1, scale) = exp_reduced(x);
    exp_ends(x, (e_r_minus_1 + 1.0) * scale, 0.0)
}

/// `exp`'s work on `x` clamped to `[−87, 88]`: `(e^r − 1, 2ⁿ)` for `x = n ln 2 + r`,
/// `|r| ≤ ln 2 / 2` (Cody & Waite's reduction), `e^r − 1 = r + r² P(r)` by Cephes' polynomial.
#[inline(always)]
fn exp_reduced(x: f32) -> (f32, f32) {
    // ln 2 split so that n · LN_2_HI is exact for |n| < 2⁹ (Cody & Waite).
    const LN_2_HI: f32 = 0.693_359_4;
    const LN_2_LO: f32 = -2.121_944_4e-4;
    let clamped = x.clamp(-87.0, 88.0);
    // The nearest integer to x / ln 2, held in the low bits of `shifted`'s mantissa.
    let shifted = clamped * LOG2_E + ROUND;
    let n = shifted - ROUND;
    let r = (clamped - n * LN_2_HI) - n * LN_2_LO;
    // Cephes' polynomial, by Estrin's scheme (see the module documentation). Cephes writes
    // 5.0000001201e-1 for the constant term, which is 0.5 in f32.
    let r2 = r * r;
    let p01 = 1.666_666_5e-1 * r + 0.5;
    let p23 = 8.333_452e-3 * r + 4.166_579_6e-2;
    let p45 = 1.987_569_1e-4 * r + 1.398_199_9e-3;
    let p = (p45 * r2 + p23) * r2 + p01;
    // 2ⁿ from those bits, with no float-to-integer conversion (the clamp keeps it normal).
    let n_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f32::from_bits(n_bits.wrapping_add(127) << 23);
    (p * r2 + r, scale)
}

/// `value` (computed on the clamped argument) with the ends of `exp` and `exp_m1` set:
/// `below` under `ln(2⁻¹²⁶)`, `+∞` above `ln(f32::MAX)`, NaN for NaN.
#[inline(always)]
fn exp_ends(x: f32, value: f32, below: f32) -> f32 {
    let value = if x < -87.336_54 { below } else { value };
    let value = if x > 88.722_84 { f32::INFINITY } else { value };
    if x.is_nan() { x } else { value }
}

/// The angle of `(x, y)` from the `+x` axis, in `[−π, π]`, as `f32::atan2`; `0` at the origin.
/// One division.
#[inline(always)]
pub fn atan2(y: f32, x: f32) -> f32 {
    let (ay, ax) = (y.abs(), x.abs());
    // atan(small / large) ∈ [0, π/4], reduced again about π/8.
    let swap = ay > ax;
    let (small, large) = if swap { (ax, ay) } else { (ay, ax) };
    let reduce = small > 0.414_213_57 * large;
    let numerator = if reduce { small - large } else { small };
    let denominator = if reduce { small + large } else { large };
    let t = numerator / if denominator == 0.0 { 1.0 } else { denominator };
    let z = t * t;
    let poly =
        (((8.053_744_5e-2 * z - 1.387_768_6e-1) * z + 1.997_771_1e-1) * z - 3.333_295e-1) * z * t
            + t;
    let mut angle = if reduce { FRAC_PI_4 + poly } else { poly };
    if swap {
        angle = FRAC_PI_2 - angle;
    }
    if x.is_sign_negative() {
        angle = PI - angle;
    }
    let angle = angle.copysign(y);
    if x.is_nan() || y.is_nan() {
        f32::NAN
    } else {
        angle
    }
}

/// `ln x`: `−∞` at `0`, NaN below `0` and for NaN, `+∞` at `+∞`; subnormal `x` are scaled up
/// first. Cephes' `logf`: `x = m · 2^e` with `m ∈ [√½, √2)`, a degree-8 polynomial in `m − 1`.
#[inline(always)]
pub fn ln(x: f32) -> f32 {
    let subnormal = x < f32::MIN_POSITIVE;
    let scaled = if subnormal { x * 8_388_608.0 } else { x };
    let bias = if subnormal { 126 + 23 } else { 126 };
    ln_ends(x, ln_reduced(scaled, bias))
}

/// [`ln`]'s work on a normal `x` (or on `x · 2²³` for a subnormal one, with `bias` 126 + 23
/// rather than 126, the exponent's bias less one).
#[inline(always)]
fn ln_reduced(x: f32, bias: i32) -> f32 {
    let bits = x.to_bits();
    let e = ((bits >> 23) & 0xff) as i32 - bias;
    let m = f32::from_bits((bits & 0x007f_ffff) | 0x3f00_0000);
    let below = m < std::f32::consts::FRAC_1_SQRT_2;
    let fe = (e - i32::from(below)) as f32;
    let m = if below { m + m } else { m } - 1.0;
    let z = m * m;
    // Cephes' degree-8 polynomial, by Estrin's scheme (see the module documentation).
    let z2 = z * z;
    let p01 = -2.499_999_4e-1 * m + 3.333_333e-1;
    let p23 = -1.666_805_8e-1 * m + 2.000_071_4e-1;
    let p45 = -1.242_014_1e-1 * m + 1.424_932_3e-1;
    let p67 = -1.151_461e-1 * m + 1.167_699_9e-1;
    let p = (p23 * z + p01) + (p67 * z + p45) * z2 + 7.037_683_6e-2 * (z2 * z2);
    let mut y = p * m * z;
    y += -2.121_944_4e-4 * fe;
    y += -0.5 * z;
    m + y + 0.693_359_4 * fe
}

/// `value` (computed by [`ln_reduced`]) with the ends of `ln` set: `−∞` at `0`, `+∞` at `+∞`,
/// NaN below `0` and for NaN.
#[inline(always)]
fn ln_ends(x: f32, value: f32) -> f32 {
    let value = if x == 0.0 { f32::NEG_INFINITY } else { value };
    let value = if x == f32::INFINITY { x } else { value };
    if x < 0.0 || x.is_nan() {
        f32::NAN
    } else {
        value
    }
}

/// `x^y` for `x ≥ 0` as `e^(y ln x)` ([`exp`], [`ln`]): `1` for `y = 0`, `0` for `x = 0` and
/// `y > 0`. Its relative error grows with `|y ln x|` (about `(2 + |y ln x|)` ulp), unlike
/// `powf`'s; for lobes of a few hundred and values above `10⁻³⁰` that is within `10⁻⁵`.
#[inline(always)]
pub fn pow(x: f32, y: f32) -> f32 {
    let value = exp(y * ln(x));
    let value = if x == 0.0 && y > 0.0 { 0.0 } else { value };
    if y == 0.0 { 1.0 } else { value }
}

/// `(sin x, cos x)` for `|x| ≤ 2¹⁵` (a sampler's azimuth, `2πu`): `x = nπ/2 + r`,
/// `|r| ≤ π/4`, with Cephes' `sinf`/`cosf` polynomials for `r` and the quadrant `n mod 4`
/// picking signs and order. Within 2 ulp of `sin` and `cos`, or `10⁻⁷` absolute near their
/// zeros (tested).
#[inline(always)]
pub fn sin_cos(x: f32) -> (f32, f32) {
    // π/2 in three parts, each product with n exact for |n| < 2¹⁰ (Cody & Waite).
    const PIO2_1: f32 = 1.570_312_5;
    const PIO2_2: f32 = 4.837_513e-4;
    const PIO2_3: f32 = 7.549_79e-8;
    let shifted = x * std::f32::consts::FRAC_2_PI + ROUND;
    let n = shifted - ROUND;
    let quadrant = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    sin_cos_reduced(r, quadrant)
}

/// `(sin 2πt, cos 2πt)` for an angle of `t` turns, `|t| ≤ 2¹⁸` (a sampler's azimuth `u`):
/// reduced in turns, `4t = n + f` with `f = 4t − n` exact (`4t` is, and `n` is the integer
/// nearest it), so the one rounding is of `r = f · π/2`; then [`sin_cos`]'s polynomials. Five
/// operations where `sin_cos(2πt)` takes eleven (the product `2πt` and the three-part
/// reduction), and more accurate: `2πt` rounded is up to `4 · 10⁻⁷` from the angle near a full
/// turn. Within 2 ulp of `sin 2πt` and `cos 2πt`, or `10⁻⁷` absolute near their zeros (tested).
#[inline(always)]
pub fn sin_cos_turns(t: f32) -> (f32, f32) {
    let quarters = 4.0 * t;
    let shifted = quarters + ROUND;
    let n = shifted - ROUND;
    let quadrant = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    sin_cos_reduced((quarters - n) * FRAC_PI_2, quadrant)
}

/// `(sin, cos)` of `r + nπ/2` from `r ∈ [−π/4, π/4]` and the quadrant's low bits `n mod 4`
/// (Cephes' `sinf`/`cosf` polynomials).
#[inline(always)]
fn sin_cos_reduced(r: f32, quadrant: u32) -> (f32, f32) {
    let z = r * r;
    let sin_r = ((-1.951_529_6e-4 * z + 8.332_161e-3) * z - 1.666_665_5e-1) * z * r + r;
    let cos_r =
        ((2.443_315_7e-5 * z - 1.388_731_6e-3) * z + 4.166_664_6e-2) * z * z - 0.5 * z + 1.0;
    let (s, c) = if quadrant & 1 != 0 {
        (cos_r, sin_r)
    } else {
        (sin_r, cos_r)
    };
    let s = if quadrant & 2 != 0 { -s } else { s };
    let c = if quadrant.wrapping_add(1) & 2 != 0 {
        -c
    } else {
        c
    };
    (s, c)
}

/// `tan x` for `|x| ≤ 2¹⁵` as the ratio of [`sin_cos`]'s two values (each within 2 ulp, so
/// the ratio within about 4 ulp, or `10⁻⁷` absolute near its zeros; tested).
#[inline(always)]
pub fn tan(x: f32) -> f32 {
    let (s, c) = sin_cos(x);
    s / c
}

/// `ln(1 + y)` for `y ≥ −1`, accurate for small `|y|`: `ln(w) · y/(w − 1)` with `w = 1 + y`
/// (Goldberg 1991, Theorem 4), `y` itself where `w` rounds to 1; `−∞` at `−1`, NaN below.
/// `w` is never subnormal (it is `0` or at least `2⁻²⁴`), so [`ln`]'s scaling is left out.
#[inline(always)]
pub fn ln_1p(y: f32) -> f32 {
    let w = 1.0 + y;
    let d = w - 1.0;
    let value = ln_ends(w, ln_reduced(w, 126)) * (y / if d == 0.0 { 1.0 } else { d });
    let value = if d == 0.0 { y } else { value };
    if w == f32::INFINITY { w } else { value }
}

/// `eˣ − 1`, accurate for small `|x|`: [`exp`]'s reduction `x = n ln 2 + r` and its
/// polynomial `e^r = 1 + r + r² P(r)`, with `e^r − 1 = r + r² P(r)` kept apart from the 1
/// (no cancellation), so that `eˣ − 1 = 2ⁿ (r + r² P(r)) + (2ⁿ − 1)`, where `2ⁿ − 1` is exact
/// for `|n| ≤ 24` and the sum has no cancellation (`n = 0` for `|x| ≤ ln 2 / 2`); `−1` below
/// `ln(2⁻¹²⁶)`, `+∞` above `ln(f32::MAX)`, NaN for NaN. One `exp`'s work, where Kahan's
/// `(e − 1) · x/ln e` takes an `exp`, an `ln` and a division.
#[inline(always)]
pub fn exp_m1(x: f32) -> f32 {
    let (e_r_minus_1, scale) = exp_reduced(x);
    exp_ends(x, scale * e_r_minus_1 + (scale - 1.0), -1.0)
}

/// The angle between `a` and `b` (any lengths), in `[0, π]`, by [`atan2`] of `|a × b|` and
/// `a · b` (accurate at both ends, unlike `acos`).
#[inline(always)]
pub fn angle_between(a: glam::Vec3, b: glam::Vec3) -> f32 {
    atan2(a.cross(b).length(), a.dot(b))
}

/// The functions a sampler's formula calls that libm computes one value at a time, as a type,
/// so that one formula serves the scalar samplers ([`Libm`]) and their loops over columns
/// ([`Vectorised`], which the compiler vectorises); the two agree within these functions'
/// errors (a few ulp, see each function here).
pub trait Maths {
    fn sin_cos(x: f32) -> (f32, f32);
    /// `(sin 2πt, cos 2πt)`, an azimuth given in turns.
    fn sin_cos_turns(t: f32) -> (f32, f32);
    fn ln_1p(x: f32) -> f32;
    fn exp_m1(x: f32) -> f32;
    fn exp(x: f32) -> f32;
    fn pow(x: f32, y: f32) -> f32;
    fn atan2(y: f32, x: f32) -> f32;
    fn tan(x: f32) -> f32;
    fn atan(x: f32) -> f32;
}

/// libm's functions (`f32::sin_cos`, the same of `2πt` for `sin_cos_turns`, `ln_1p`, `exp_m1`, `exp`, `powf`, `atan2`, `tan`, `atan`).
pub struct Libm;

impl Maths for Libm {
    #[inline(always)]
    fn sin_cos(x: f32) -> (f32, f32) {
        x.sin_cos()
    }
    #[inline(always)]
    fn sin_cos_turns(t: f32) -> (f32, f32) {
        (std::f32::consts::TAU * t).sin_cos()
    }
    #[inline(always)]
    fn ln_1p(x: f32) -> f32 {
        x.ln_1p()
    }
    #[inline(always)]
    fn exp_m1(x: f32) -> f32 {
        x.exp_m1()
    }
    #[inline(always)]
    fn exp(x: f32) -> f32 {
        x.exp()
    }
    #[inline(always)]
    fn pow(x: f32, y: f32) -> f32 {
        x.powf(y)
    }
    #[inline(always)]
    fn atan2(y: f32, x: f32) -> f32 {
        y.atan2(x)
    }
    #[inline(always)]
    fn tan(x: f32) -> f32 {
        x.tan()
    }
    #[inline(always)]
    fn atan(x: f32) -> f32 {
        x.atan()
    }
}

/// This module's functions, which vectorise.
pub struct Vectorised;

impl Maths for Vectorised {
    #[inline(always)]
    fn sin_cos(x: f32) -> (f32, f32) {
        sin_cos(x)
    }
    #[inline(always)]
    fn sin_cos_turns(t: f32) -> (f32, f32) {
        sin_cos_turns(t)
    }
    #[inline(always)]
    fn ln_1p(x: f32) -> f32 {
        ln_1p(x)
    }
    #[inline(always)]
    fn exp_m1(x: f32) -> f32 {
        exp_m1(x)
    }
    #[inline(always)]
    fn exp(x: f32) -> f32 {
        exp(x)
    }
    #[inline(always)]
    fn pow(x: f32, y: f32) -> f32 {
        pow(x, y)
    }
    #[inline(always)]
    fn atan2(y: f32, x: f32) -> f32 {
        atan2(y, x)
    }
    #[inline(always)]
    fn tan(x: f32) -> f32 {
        tan(x)
    }
    #[inline(always)]
    fn atan(x: f32) -> f32 {
        atan2(x, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of the `f32` nearest to `want`.
    fn ulps(got: f32, want: f64) -> f64 {
        let nearest = want as f32;
        let ulp = (f32::from_bits(nearest.to_bits() + 1) - nearest) as f64;
        (got as f64 - want).abs() / ulp
    }

    /// The error of `got = (sin, cos)` against `want` in f64: in ulp, or in units of `10⁻⁷ / 2`
    /// absolute where the value is within `10⁻²` of zero.
    fn sin_cos_error(got: (f32, f32), want: (f64, f64)) -> f64 {
        [(got.0, want.0), (got.1, want.1)]
            .into_iter()
            .map(|(got, want)| {
                if want.abs() < 1e-2 {
                    (got as f64 - want).abs() / 1e-7 * 2.0
                } else {
                    ulps(got, want)
                }
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn sin_cos_is_within_two_ulp_over_a_turn_and_beyond() {
        let worst = (0..=200_000)
            .map(|i| {
                let x = -20.0 + 40.0 * i as f32 / 200_000.0;
                sin_cos_error(sin_cos(x), (x as f64).sin_cos())
            })
            .fold(0.0, f64::max);
        assert!(
            worst <= 2.0,
            "worst {worst} (ulp, or 10⁻⁷ units near zeros)"
        );
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn sin_cos_turns_is_within_two_ulp_of_the_turns_angle() {
        // Against f64's sin and cos of 2π t for the f32 t itself (not of 2πt rounded to f32),
        // over every draw-sized step of [−3, 3] turns, and the quarter turns exactly.
        let worst = (0..=600_000)
            .map(|i| {
                let t = -3.0 + 6.0 * i as f32 / 600_000.0;
                sin_cos_error(
                    sin_cos_turns(t),
                    (std::f64::consts::TAU * f64::from(t)).sin_cos(),
                )
            })
            .fold(0.0, f64::max);
        assert!(
            worst <= 2.0,
            "worst {worst} (ulp, or 10⁻⁷ units near zeros)"
        );
        for (t, want) in [
            (0.0, (0.0, 1.0)),
            (0.25, (1.0, 0.0)),
            (0.5, (0.0, -1.0)),
            (0.75, (-1.0, 0.0)),
        ] {
            assert_eq!(sin_cos_turns(t), want, "{t}");
        }
    }

    #[test]
    fn ln_1p_and_exp_m1_keep_small_arguments_accurate() {
        let mut worst = 0.0f64;
        for i in 0..=100_000 {
            // ±10⁻¹⁰ … ±0.999, log-uniformly, and the far ranges.
            let m = (10.0f64).powf(-10.0 + 10.0 * i as f64 / 100_000.0) * 0.999;
            for y in [m as f32, -m as f32, 30.0 * m as f32] {
                worst = worst.max(ulps(ln_1p(y), (y as f64).ln_1p()));
            }
            for x in [m as f32, -m as f32, -80.0 * m as f32, 80.0 * m as f32] {
                worst = worst.max(ulps(exp_m1(x), (x as f64).exp_m1()));
            }
        }
        assert!(worst <= 4.0, "worst {worst} ulp");
        assert_eq!(ln_1p(-1.0), f32::NEG_INFINITY);
        assert_eq!(ln_1p(0.0), 0.0);
        assert_eq!(exp_m1(f32::NEG_INFINITY), -1.0);
        assert_eq!(exp_m1(-100.0), -1.0);
        assert_eq!(exp_m1(0.0), 0.0);
        assert_eq!(exp_m1(100.0), f32::INFINITY);
    }

    #[test]
    fn exp_is_within_two_ulp_over_its_range() {
        let mut worst = 0.0f64;
        let steps = 400_000;
        for i in 0..=steps {
            let x = -87.0 + 175.0 * i as f32 / steps as f32;
            let err = ulps(exp(x), (x as f64).exp());
            worst = worst.max(err);
        }
        assert!(worst <= 2.0, "worst {worst} ulp");
        for x in [0.0f32, 1.0, -1.0, 1e-8, -1e-8, 0.5, -0.5] {
            assert!(ulps(exp(x), (x as f64).exp()) <= 1.0, "{x}");
        }
    }

    #[test]
    fn exp_has_its_ends_and_propagates_nan() {
        assert_eq!(exp(-100.0), 0.0);
        assert_eq!(exp(f32::NEG_INFINITY), 0.0);
        assert_eq!(exp(100.0), f32::INFINITY);
        assert_eq!(exp(f32::INFINITY), f32::INFINITY);
        assert!(exp(f32::NAN).is_nan());
        assert_eq!(exp(0.0), 1.0);
    }

    #[test]
    fn ln_is_within_two_ulp_and_has_its_ends() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            // x from 1e-44 (subnormal) to 1e38, log-uniformly.
            let x = (10.0f64).powf(-44.0 + 82.0 * i as f64 / 200_000.0) as f32;
            let want = (x as f64).ln();
            let ulp = if want.abs() < 1e-30 {
                f64::MIN_POSITIVE
            } else {
                ulps(ln(x), want)
            };
            worst = worst.max(ulp);
        }
        assert!(worst <= 2.0, "worst {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(ln(0.0), f32::NEG_INFINITY);
        assert_eq!(ln(f32::INFINITY), f32::INFINITY);
        assert!(ln(-1.0).is_nan() && ln(f32::NAN).is_nan());
    }

    #[test]
    fn pow_error_grows_only_with_its_logarithm() {
        let mut worst = 0.0f64;
        for i in 1..=400 {
            let x = i as f32 / 400.0;
            for y in [0.5f32, 1.0, 4.0, 16.0, 100.0, 1000.0, 10_000.0] {
                let want = (x as f64).powf(y as f64);
                if want < 1e-30 {
                    continue;
                }
                let bound = (2.0 + (y as f64 * (x as f64).ln()).abs()) * 1.2e-7;
                let err = (pow(x, y) as f64 - want).abs() / want;
                worst = worst.max(err / bound);
            }
        }
        assert!(worst <= 1.0, "worst {worst} of the bound");
        assert_eq!(pow(0.0, 3.0), 0.0);
        assert_eq!(pow(0.0, 0.0), 1.0);
        assert_eq!(pow(0.7, 0.0), 1.0);
        assert_eq!(pow(1.0, 500.0), 1.0);
    }

    #[test]
    fn atan2_is_within_3e_7_radians_everywhere() {
        let mut worst = 0.0f64;
        let n = 720;
        for i in 0..n {
            let phi = (i as f64 + 0.37) / n as f64 * std::f64::consts::TAU - std::f64::consts::PI;
            for r in [1e-30f64, 1e-3, 1.0, 7.5, 1e20] {
                let (y, x) = ((r * phi.sin()) as f32, (r * phi.cos()) as f32);
                let want = (y as f64).atan2(x as f64);
                worst = worst.max((atan2(y, x) as f64 - want).abs());
            }
        }
        assert!(worst <= 3e-7, "worst {worst} rad");
        // The axes, the origin and NaN.
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert!((atan2(1.0, 0.0) - FRAC_PI_2).abs() <= 1e-7);
        assert!((atan2(0.0, -1.0) - PI).abs() <= 1e-7);
        assert!((atan2(-1.0, 0.0) + FRAC_PI_2).abs() <= 1e-7);
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!(atan2(f32::NAN, 1.0).is_nan() && atan2(1.0, f32::NAN).is_nan());
    }

    #[test]
    fn tan_and_atan_follow_f64_over_a_quarter_turn() {
        // The Ashikhmin-Shirley azimuth's range: tan on [0, π/2), atan of what it gives.
        let n = 4000;
        for i in 0..n {
            let x = (i as f64 + 0.5) / n as f64 * std::f64::consts::FRAC_PI_2;
            let want = x.tan();
            let got = f64::from(tan(x as f32));
            let exact = (x as f32 as f64).tan();
            assert!(
                (got - exact).abs() <= 5.0 * f64::from(f32::EPSILON) * exact.abs() + 1e-7,
                "tan({x}) = {got}, want {want}"
            );
            let y = want as f32;
            let angle = f64::from(<Vectorised as Maths>::atan(y));
            assert!(
                (angle - f64::from(y).atan()).abs() <= 3e-7,
                "atan({y}) = {angle}"
            );
        }
    }

    #[test]
    fn angle_between_matches_the_f64_angle() {
        let a = glam::Vec3::new(0.3, -0.2, 0.9);
        for b in [a, -a, glam::Vec3::X, glam::Vec3::new(0.31, -0.2, 0.9)] {
            let want = (a.as_dvec3().angle_between(b.as_dvec3())) as f32;
            assert!((angle_between(a, b) - want).abs() <= 3e-7, "{b}");
        }
    }
}
