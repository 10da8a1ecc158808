//! Where the two pieces of a combined lobe meet (`merge(n)`) and where the lobe ends (`lim(n)`).
//!
//! Angles are radians, measured between the normal and the half vector. See `docs/paper.md` §4
//! (our notes on the paper): the near and far members never cross inside the lobe, so the join is
//! put where they differ by `δ = 1/128`. Both depend on `c` and `n` only through `x = n(1 − c)`,
//! so the join is a constant `x*` and `merge(n) = acos((n − x*)/n)`.

use crate::chebyshev::eval_polynomial;
use crate::lobe::CosinePower;
use std::sync::OnceLock;

/// The difference `f_far − f_near = δ` that defines the join (reconstructed: `1/128`).
pub const JOIN_DELTA: f64 = 1.0 / 128.0;

/// The largest `n` the paper's approximations of `merge(n)` are defined for; beyond it every
/// rule falls back to the exact join (the last published piece would turn negative at n ≈ 1643).
pub const APPROX_MAX_N: f64 = 1000.0;

/// The constant of the paper's approximation `lim(n) ≈ k/√n` as the extracted text shows it.
pub const LIM_APPROX_K_PAPER: f64 = 6.0;

/// The small-angle limit of `lim(n)`: `acos(1 − 16/n) ≈ √(32/n)`.
pub const LIM_APPROX_K_SMALL_ANGLE: f64 = 5.656_854_249_492_381;

/// The join `x*` in the `x = n(1 − c)` variable: the first `x > 0` where
/// `f_far(x) − f_near(x) = delta`, solved by bisection in `f64`. Returns `None` when the two
/// members never differ by `delta` before the near one reaches zero.
pub fn join_x(near: CosinePower, far: CosinePower, delta: f64) -> Option<f64> {
    let gap = |x: f64| far.eval_x(x) - near.eval_x(x);
    // The gap rises from 0 at x = 0 to a maximum, then falls; scan for the first crossing.
    let end = f64::from(near.exponent());
    let steps = 4096;
    let mut lo = 0.0;
    let mut hi = None;
    for i in 1..=steps {
        let x = end * f64::from(i) / f64::from(steps);
        if gap(x) >= delta {
            hi = Some(x);
            break;
        }
        lo = x;
    }
    let mut hi = hi?;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if gap(mid) < delta {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// `x*` for the paper's `f_416` with `δ = 1/128`, solved once (≈ 0.3301).
pub fn f416_join_x() -> f64 {
    static X: OnceLock<f64> = OnceLock::new();
    *X.get_or_init(|| {
        join_x(CosinePower::A4, CosinePower::A16, JOIN_DELTA).expect("f_4 and f_16 separate")
    })
}

/// The angle whose cosine is `1 − x/n`, clamped to `[0, π]` (no NaN for small `n`).
pub fn angle_of_x(x: f64, n: f64) -> f64 {
    (1.0 - x / n).clamp(-1.0, 1.0).acos()
}

/// The exact join `merge(n) = acos((n − x*)/n)` for the pair `(near, far)`, radians.
pub fn merge_angle_exact(near: CosinePower, far: CosinePower, n: f64) -> f64 {
    let x = if (near, far) == (CosinePower::A4, CosinePower::A16) {
        f416_join_x()
    } else {
        join_x(near, far, JOIN_DELTA).unwrap_or(0.0)
    };
    angle_of_x(x, n)
}

/// `lim(n) = acos((n − a)/n)`, where the far member `f_a` reaches zero. `None` for `n ≤ a/2`,
/// where the argument is `≤ −1` and the lobe never reaches zero; for `a/2 < n < a` the angle
/// exceeds `π/2`, so no cut falls on the hemisphere.
pub fn lim_angle(far: CosinePower, n: f64) -> Option<f64> {
    let a = f64::from(far.exponent());
    let arg = (n - a) / n;
    (arg > -1.0).then(|| arg.acos())
}

/// The paper's approximation `lim(n) ≈ k/√n`, capped at `π`.
pub fn lim_angle_approx(n: f64, k: f64) -> f64 {
    (k / n.sqrt()).min(std::f64::consts::PI)
}

/// One piece of a piecewise-polynomial approximation of `merge(n)` on `(n_min, n_max]`.
#[derive(Clone, Debug, PartialEq)]
pub struct MergePiece {
    pub n_min: f64,
    pub n_max: f64,
    /// Ordinary polynomial coefficients in `n`, lowest degree first.
    pub coefficients: Vec<f64>,
}

/// The breakpoints of the paper's four pieces, with the number of Chebyshev nodes of each.
pub const PAPER_PIECES: [(f64, f64, usize); 4] = [
    (1.0, 8.0, 4),
    (8.0, 30.0, 2),
    (30.0, 150.0, 2),
    (150.0, 1000.0, 2),
];

/// The paper's published approximation of `merge(n)` (its Chebyshev pieces).
pub fn paper_merge_pieces() -> [MergePiece; 4] {
    let piece = |(n_min, n_max, _): (f64, f64, usize), coefficients: Vec<f64>| MergePiece {
        n_min,
        n_max,
        coefficients,
    };
    [
        piece(PAPER_PIECES[0], vec![1.16, -0.3934, 0.0663, -0.0039]),
        piece(PAPER_PIECES[1], vec![0.305, -5.526e-3]),
        piece(PAPER_PIECES[2], vec![0.144, -5.567e-4]),
        piece(PAPER_PIECES[3], vec![0.059, -3.591e-5]),
    ]
}

/// A real number written as `sign_p·2^−p + sign_q·2^−q`, the paper's shift-friendly form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PowerOfTwoPair {
    pub negative: bool,
    pub p: i32,
    /// Whether the second term is subtracted from the first.
    pub minus: bool,
    pub q: i32,
}

impl PowerOfTwoPair {
    /// The best such pair for `k` (smallest absolute error), with exponents `0 ≤ p ≤ q ≤ 30`.
    pub fn best(k: f64) -> Self {
        Self::search(k, &[false, true])
    }

    /// The best pair for `k` whose second term has the given sign (`minus`: subtracted), for
    /// matching a printed form such as `2^−p − 2^−q`; exponents `0 ≤ p ≤ q ≤ 30`.
    pub fn best_with_sign(k: f64, minus: bool) -> Self {
        Self::search(k, &[minus])
    }

    fn search(k: f64, signs: &[bool]) -> Self {
        let mut best = (f64::INFINITY, Self::ZERO);
        for p in 0..=30 {
            for q in p..=30 {
                for &minus in signs {
                    let pair = Self {
                        negative: k < 0.0,
                        p,
                        minus,
                        q,
                    };
                    let err = (pair.value() - k).abs();
                    if err < best.0 {
                        best = (err, pair);
                    }
                }
            }
        }
        best.1
    }

    const ZERO: Self = Self {
        negative: false,
        p: 0,
        minus: true,
        q: 0,
    };

    pub fn value(self) -> f64 {
        let second = if self.minus { -1.0 } else { 1.0 } * 2f64.powi(-self.q);
        let magnitude = 2f64.powi(-self.p) + second;
        if self.negative { -magnitude } else { magnitude }
    }
}

impl std::fmt::Display for PowerOfTwoPair {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sign = if self.negative { "−" } else { "" };
        let op = if self.minus { "−" } else { "+" };
        write!(f, "{sign}(2^-{} {op} 2^-{})", self.p, self.q)
    }
}

/// The paper's pieces with each linear piece's coefficients replaced by their best
/// [`PowerOfTwoPair`]; the cubic on `[1, 8]` is kept as published.
pub fn power_of_two_merge_pieces() -> &'static [MergePiece; 4] {
    static PIECES: OnceLock<[MergePiece; 4]> = OnceLock::new();
    PIECES.get_or_init(|| {
        let mut pieces = paper_merge_pieces();
        for piece in pieces.iter_mut().skip(1) {
            for c in piece.coefficients.iter_mut() {
                *c = PowerOfTwoPair::best(*c).value();
            }
        }
        pieces
    })
}

/// Evaluates a piecewise approximation, `None` outside its range.
pub fn eval_pieces(pieces: &[MergePiece], n: f64) -> Option<f64> {
    pieces
        .iter()
        .find(|p| n >= p.n_min && n <= p.n_max)
        .map(|p| eval_polynomial(&p.coefficients, n))
}

/// How a combined lobe finds its join `merge(n)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JoinRule {
    /// `acos((n − x*)/n)` with `x*` solved from `δ`.
    Exact,
    /// The paper's published piecewise Chebyshev approximation.
    PaperChebyshev,
    /// The paper's pieces with power-of-two coefficients on the three linear pieces.
    PowerOfTwo,
}

impl JoinRule {
    pub const ALL: [JoinRule; 3] = [
        JoinRule::Exact,
        JoinRule::PaperChebyshev,
        JoinRule::PowerOfTwo,
    ];

    /// Option names, in the order of [`Self::ALL`] (for parameters and the CLI).
    pub const NAMES: &'static [&'static str] = &["exact", "chebyshev", "pow2"];

    pub fn from_index(i: usize) -> Self {
        Self::ALL[i.min(Self::ALL.len() - 1)]
    }

    pub fn name(self) -> &'static str {
        Self::NAMES[Self::ALL.iter().position(|r| *r == self).unwrap_or(0)]
    }

    /// `merge(n)` in radians for the pair `(near, far)`, never NaN, never negative.
    ///
    /// The approximations exist for the paper's pair `(4, 16)` on `n ∈ [1, 1000]` only; for
    /// other pairs and other `n` the exact join is used.
    pub fn merge_angle(self, near: CosinePower, far: CosinePower, n: f64) -> f64 {
        let exact = || merge_angle_exact(near, far, n);
        if (near, far) != (CosinePower::A4, CosinePower::A16) {
            return exact();
        }
        let approx = match self {
            JoinRule::Exact => return exact(),
            JoinRule::PaperChebyshev => eval_pieces(&paper_merge_pieces(), n),
            JoinRule::PowerOfTwo => eval_pieces(power_of_two_merge_pieces(), n),
        };
        approx.map_or_else(exact, |m| m.clamp(0.0, std::f64::consts::PI))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn join_x_matches_an_independent_solution() {
        // Solved independently (Python bisection on (1 − x/16)^16 − (1 − x/4)^4 = 1/128).
        assert!((f416_join_x() - 0.330_073_752_796_608).abs() < 1e-9);
        // At x*, the two members differ by exactly δ.
        let x = f416_join_x();
        let gap = CosinePower::A16.eval_x(x) - CosinePower::A4.eval_x(x);
        assert!((gap - JOIN_DELTA).abs() < 1e-12);
    }

    #[test]
    fn merge_matches_the_papers_formula() {
        // The paper prints merge(n) = acos((n − 0.33)/n).
        for n in [1.0f64, 8.0, 120.0, 1000.0] {
            let paper = ((n - 0.33) / n).acos();
            let ours = merge_angle_exact(CosinePower::A4, CosinePower::A16, n);
            assert!((ours - paper).abs() < 2e-4 * paper.max(1e-3), "n={n}");
        }
    }

    #[test]
    fn lim_is_defined_only_where_the_lobe_reaches_zero() {
        let far = CosinePower::A16;
        assert_eq!(lim_angle(far, 1.0), None);
        assert_eq!(lim_angle(far, 8.0), None);
        assert!(lim_angle(far, 12.0).unwrap() > std::f64::consts::FRAC_PI_2);
        assert!((lim_angle(far, 16.0).unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let lim_1000 = lim_angle(far, 1000.0).unwrap();
        assert!((lim_1000 - (0.984f64).acos()).abs() < 1e-12);
        // k/√n approaches the exact limit for large n with k = √32.
        assert!((lim_angle_approx(1000.0, LIM_APPROX_K_SMALL_ANGLE) - lim_1000).abs() < 1e-3);
        for n in [0.5, 1.0, 4.0, 9.0] {
            assert!(lim_angle_approx(n, LIM_APPROX_K_PAPER).is_finite());
        }
    }

    #[test]
    fn published_pieces_evaluate_as_printed() {
        let pieces = paper_merge_pieces();
        let at = |n: f64| eval_pieces(&pieces, n).unwrap();
        assert!((at(1.0) - (-0.0039 + 0.0663 - 0.3934 + 1.16)).abs() < 1e-12);
        assert!((at(20.0) - (-5.526e-3 * 20.0 + 0.305)).abs() < 1e-12);
        assert!((at(100.0) - (-5.567e-4 * 100.0 + 0.144)).abs() < 1e-12);
        assert!((at(500.0) - (-3.591e-5 * 500.0 + 0.059)).abs() < 1e-12);
        assert_eq!(eval_pieces(&pieces, 1001.0), None);
    }

    #[test]
    fn power_of_two_pairs() {
        // Independently searched: 0.305 ≈ 2^-2 + 2^-4 = 0.3125, 5.526e-3 ≈ 2^-7 − 2^-9.
        let p = PowerOfTwoPair::best(0.305);
        assert_eq!((p.p, p.minus, p.q), (2, false, 4));
        let k = PowerOfTwoPair::best(-5.526e-3);
        assert!(k.negative && (k.value() + 0.005_859_375).abs() < 1e-15);
        assert_eq!(PowerOfTwoPair::best(0.059).value(), 0.058_593_75);
        // With the sign fixed: 5.567e-4 as a difference is 2^-10 − 2^-11 = 4.8828125e-4
        // (independently searched), while the unrestricted best is a sum.
        let minus = PowerOfTwoPair::best_with_sign(5.567e-4, true);
        assert!(
            minus.minus && (minus.value() - 4.882_812_5e-4).abs() < 1e-15,
            "{minus}"
        );
        assert!(!PowerOfTwoPair::best(5.567e-4).minus);
        assert_eq!(PowerOfTwoPair::best_with_sign(0.305, false), p);
    }

    #[test]
    fn every_rule_is_finite_and_non_negative() {
        for rule in JoinRule::ALL {
            for i in 0..2000 {
                let n = 0.5 + i as f64 * 5.0;
                let m = rule.merge_angle(CosinePower::A4, CosinePower::A16, n);
                assert!(m.is_finite() && m >= 0.0, "{rule:?} n={n}: {m}");
            }
        }
    }
}
