//! Lobes over slices: `c = N·H` values in, lobe values out, written so that the compiler
//! vectorises the loops (no branches in the loop bodies, selects instead).
//!
//! The combined lobe `f_ab` is evaluated without branches as
//! `t = max(0, 1 − x·k)`, `k = 1/a` in the epicentre and `1/b` beyond; `p = t^a`;
//! `q = p^(b/a)`; result `p` in the epicentre, `q` beyond. That costs the squarings of `f_b`
//! plus one compare and two selects: on SIMD hardware, where lanes cannot skip work, this is
//! the cheapest exact form, and it shows why the paper's scalar saving cannot appear there.

use crate::lobe::{CosinePower, TwoPieceLobe, blinn, cosine_power_of_x, gauss, lobe_x, schlick};
use crate::real::Real;

/// A lobe chosen at run time, for benchmarks and tables that iterate over lobes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lobe {
    /// `c^n` by `powf`.
    Blinn { n: f32 },
    /// `f_a`.
    CosinePower { power: CosinePower, n: f32 },
    /// `f_416` or `f_ab`.
    TwoPiece(TwoPieceLobe),
    /// `c/(n − nc + c)`.
    Schlick { n: f32 },
    /// `exp(−n acos(c)²/2)`.
    Gauss { n: f32 },
}

impl Lobe {
    /// A short label for tables (`powf`, `f16`, `f416`, `f2,8`, …).
    pub fn label(&self) -> String {
        match self {
            Lobe::Blinn { .. } => "powf".to_string(),
            Lobe::CosinePower { power, .. } => format!("f{}", power.exponent()),
            Lobe::TwoPiece(t) if (t.near, t.far) == (CosinePower::A4, CosinePower::A16) => {
                "f416".to_string()
            }
            Lobe::TwoPiece(t) => format!("f{},{}", t.near.exponent(), t.far.exponent()),
            Lobe::Schlick { .. } => "schlick".to_string(),
            Lobe::Gauss { .. } => "gauss".to_string(),
        }
    }

    /// The lobe at one `c` (scalar path; the two-piece lobe branches here).
    #[inline]
    pub fn eval(&self, c: f32) -> f32 {
        match *self {
            Lobe::Blinn { n } => blinn(c, n),
            Lobe::CosinePower { power, n } => power.eval(c, n),
            Lobe::TwoPiece(t) => t.eval(c),
            Lobe::Schlick { n } => schlick(c, n),
            Lobe::Gauss { n } => gauss(c, n),
        }
    }

    /// The lobe at one `c` in `f64`, for error analysis: the same formulas as [`Self::eval`]
    /// with the lobe's parameters widened to `f64` (a two-piece lobe keeps its `f32` join,
    /// see [`TwoPieceLobe::eval_f64`]).
    pub fn eval_f64(&self, c: f64) -> f64 {
        match *self {
            Lobe::Blinn { n } => blinn(c, f64::from(n)),
            Lobe::CosinePower { power, n } => power.eval(c, f64::from(n)),
            Lobe::TwoPiece(t) => t.eval_f64(c),
            Lobe::Schlick { n } => schlick(c, f64::from(n)),
            Lobe::Gauss { n } => gauss(c, f64::from(n)),
        }
    }

    /// The lobe over a slice. Panics if the lengths differ (a programming error).
    pub fn eval_batch(&self, c: &[f32], out: &mut [f32]) {
        assert_eq!(c.len(), out.len(), "batch input and output lengths differ");
        match *self {
            Lobe::Blinn { n } => map(c, out, move |c| blinn(c, n)),
            Lobe::CosinePower { power, n } => cosine_power_batch(power, n, c, out),
            Lobe::TwoPiece(t) => two_piece_batch(&t, c, out),
            Lobe::Schlick { n } => map(c, out, move |c| schlick(c, n)),
            Lobe::Gauss { n } => map(c, out, move |c| gauss(c, n)),
        }
    }
}

#[inline(always)]
fn map_portable(c: &[f32], out: &mut [f32], f: impl Fn(f32) -> f32) {
    for (o, &c) in out.iter_mut().zip(c) {
        *o = f(c);
    }
}

/// The same loop compiled for AVX2 (8 lanes, one-instruction selects).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn map_avx2(c: &[f32], out: &mut [f32], f: impl Fn(f32) -> f32) {
    map_portable(c, out, f);
}

/// The same loop compiled for AVX-512 (16 lanes, masked selects).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn map_avx512(c: &[f32], out: &mut [f32], f: impl Fn(f32) -> f32) {
    map_portable(c, out, f);
}

/// Applies `f` elementwise, with the loop compiled for the widest vector unit this CPU has
/// (checked at run time, so one binary runs everywhere; results are bit-identical, since no
/// operation is fused or reordered).
#[inline(always)]
fn map(c: &[f32], out: &mut [f32], f: impl Fn(f32) -> f32) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the CPU supports AVX-512F, checked just above.
        unsafe { map_avx512(c, out, f) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        unsafe { map_avx2(c, out, f) };
        return;
    }
    map_portable(c, out, f);
}

fn cosine_power_kernel<const S: u32>(n: f32, c: &[f32], out: &mut [f32]) {
    map(c, out, move |c| cosine_power_of_x::<S, f32>(lobe_x(c, n)));
}

/// `f_a` over a slice.
pub fn cosine_power_batch(power: CosinePower, n: f32, c: &[f32], out: &mut [f32]) {
    match power {
        CosinePower::A2 => cosine_power_kernel::<1>(n, c, out),
        CosinePower::A4 => cosine_power_kernel::<2>(n, c, out),
        CosinePower::A8 => cosine_power_kernel::<3>(n, c, out),
        CosinePower::A16 => cosine_power_kernel::<4>(n, c, out),
        CosinePower::A32 => cosine_power_kernel::<5>(n, c, out),
        CosinePower::A64 => cosine_power_kernel::<6>(n, c, out),
    }
}

/// `x^(2^times)`; `times` is a constant after monomorphisation, so this unrolls.
#[inline(always)]
fn square_repeatedly(mut x: f32, times: u32) -> f32 {
    let mut i = 0;
    while i < times {
        x *= x;
        i += 1;
    }
    x
}

/// `f_ab` at `x = n(1 − c)` without branches (see the module documentation): `NEAR` and `FAR`
/// are the members' numbers of squarings (`a = 2^NEAR`, `b = 2^FAR`).
#[inline(always)]
pub(crate) fn two_piece_at<const NEAR: u32, const FAR: u32>(x: f32, x_merge: f32) -> f32 {
    let epicentre = x <= x_merge;
    // Constants written here fold to immediates; captured ones would make LLVM turn this
    // select into a gather from a closure's environment.
    let k = if epicentre {
        1.0 / (1u32 << NEAR) as f32
    } else {
        1.0 / (1u32 << FAR) as f32
    };
    // Flush bases whose far power would be subnormal (see `cosine_power_of_x`); epicentre
    // bases are near 1, far above this floor, so one floor serves both lanes.
    let t = 1.0 - x * k;
    let t = if t < f32::normal_power_floor(FAR) {
        0.0
    } else {
        t
    };
    let p = square_repeatedly(t, NEAR);
    let q = square_repeatedly(p, FAR - NEAR);
    if epicentre { p } else { q }
}

fn two_piece_kernel<const NEAR: u32, const FAR: u32>(
    lobe: &TwoPieceLobe,
    c: &[f32],
    out: &mut [f32],
) {
    let (n, x_merge) = (lobe.n, lobe.x_merge);
    map(c, out, move |c| {
        two_piece_at::<NEAR, FAR>(lobe_x(c, n), x_merge)
    });
}

/// Calls `$kernel::<NEAR, FAR>($args…)` for the lobe's members (`NEAR`, `FAR` as in
/// [`two_piece_at`]).
macro_rules! dispatch_two_piece {
    ($kernel:ident, $lobe:expr, $($args:expr),*) => {
        match $lobe.near {
            $crate::lobe::CosinePower::A2 => dispatch_two_piece!(@far 1, $kernel, $lobe, $($args),*),
            $crate::lobe::CosinePower::A4 => dispatch_two_piece!(@far 2, $kernel, $lobe, $($args),*),
            $crate::lobe::CosinePower::A8 => dispatch_two_piece!(@far 3, $kernel, $lobe, $($args),*),
            $crate::lobe::CosinePower::A16 => dispatch_two_piece!(@far 4, $kernel, $lobe, $($args),*),
            $crate::lobe::CosinePower::A32 => dispatch_two_piece!(@far 5, $kernel, $lobe, $($args),*),
            $crate::lobe::CosinePower::A64 => dispatch_two_piece!(@far 6, $kernel, $lobe, $($args),*),
        }
    };
    (@far $near:literal, $kernel:ident, $lobe:expr, $($args:expr),*) => {
        match $lobe.far {
            $crate::lobe::CosinePower::A2 => $kernel::<$near, 1>($($args),*),
            $crate::lobe::CosinePower::A4 => $kernel::<$near, 2>($($args),*),
            $crate::lobe::CosinePower::A8 => $kernel::<$near, 3>($($args),*),
            $crate::lobe::CosinePower::A16 => $kernel::<$near, 4>($($args),*),
            $crate::lobe::CosinePower::A32 => $kernel::<$near, 5>($($args),*),
            $crate::lobe::CosinePower::A64 => $kernel::<$near, 6>($($args),*),
        }
    };
}
pub(crate) use dispatch_two_piece;

/// `f_416` / `f_ab` over a slice, branch-free (see the module documentation).
pub fn two_piece_batch(lobe: &TwoPieceLobe, c: &[f32], out: &mut [f32]) {
    dispatch_two_piece!(two_piece_kernel, lobe, lobe, c, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::join::JoinRule;

    fn all_lobes(n: f32) -> Vec<Lobe> {
        let mut lobes = vec![Lobe::Blinn { n }, Lobe::Schlick { n }, Lobe::Gauss { n }];
        for power in CosinePower::ALL {
            lobes.push(Lobe::CosinePower { power, n });
            for far in CosinePower::ALL.into_iter().filter(|f| *f > power) {
                lobes.push(Lobe::TwoPiece(TwoPieceLobe::new(
                    power,
                    far,
                    n,
                    JoinRule::Exact,
                )));
            }
        }
        lobes.push(Lobe::TwoPiece(TwoPieceLobe::f416(
            n,
            JoinRule::PaperChebyshev,
        )));
        lobes
    }

    #[test]
    fn f64_matches_f32() {
        let c: Vec<f32> = (0..1001).map(|i| -0.1 + 1.1 * i as f32 / 1000.0).collect();
        for n in [1.0, 16.0, 120.0, 1000.0] {
            for lobe in all_lobes(n) {
                for &ci in &c {
                    let (single, double) = (lobe.eval(ci), lobe.eval_f64(f64::from(ci)));
                    assert!(
                        (f64::from(single) - double).abs() <= 1e-5,
                        "{} n={n} c={ci}: {single} vs {double}",
                        lobe.label()
                    );
                }
            }
        }
    }

    #[test]
    fn batch_matches_scalar() {
        let c: Vec<f32> = (0..1001).map(|i| -0.1 + 1.1 * i as f32 / 1000.0).collect();
        let mut out = vec![0.0; c.len()];
        for n in [1.0, 7.5, 16.0, 120.0, 1000.0, 10000.0] {
            for lobe in all_lobes(n) {
                lobe.eval_batch(&c, &mut out);
                for (&ci, &o) in c.iter().zip(&out) {
                    let s = lobe.eval(ci);
                    assert!(
                        (s - o).abs() <= 1e-6 * s.max(1.0),
                        "{} n={n} c={ci}: {s} vs {o}",
                        lobe.label()
                    );
                }
            }
        }
    }
}
