//! `merge(n)` and `lim(n)`: the paper's approximations against the exact forms.
//!
//! * Our Chebyshev refit of the exact `merge(n) = acos((n − x*)/n)` on the paper's four pieces
//!   with its node counts ([`brdfx_core::join::PAPER_PIECES`]), beside the published
//!   coefficients.
//! * The best two-term power-of-two form `±(2^−p ± 2^−q)` of every linear coefficient
//!   ([`brdfx_core::join::PowerOfTwoPair`]), of the published and of our refit coefficients.
//! * The error of each approximation of `merge(n)` in radians and in the join variable
//!   `x = n(1 − cos merge)` (exactly `x* ≈ 0.330` for the exact join).
//! * `lim(n) = acos((n − 16)/n)` against `k/√n` for `k = 6` (paper) and `k = √32`.
//!
//! Angles are radians; `n` is sampled on a fine grid of real values in each range.

use brdfx_core::chebyshev::ChebyshevFit;
use brdfx_core::join::{
    JoinRule, LIM_APPROX_K_PAPER, LIM_APPROX_K_SMALL_ANGLE, MergePiece, PAPER_PIECES,
    PowerOfTwoPair, eval_pieces, f416_join_x, lim_angle, lim_angle_approx, merge_angle_exact,
    paper_merge_pieces,
};
use brdfx_core::lobe::CosinePower;
use serde::Serialize;

/// Samples of `n` per piece when measuring an approximation's error.
pub const SAMPLES_PER_PIECE: usize = 4000;

/// The exact join of `f_416`, radians.
pub fn exact_merge(n: f64) -> f64 {
    merge_angle_exact(CosinePower::A4, CosinePower::A16, n)
}

/// One piece of `merge(n)`: published coefficients and ours, lowest degree first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RefitPiece {
    pub n_min: f64,
    pub n_max: f64,
    pub nodes: usize,
    pub published: Vec<f64>,
    pub refit: Vec<f64>,
    /// `max |approx − exact|` over the piece, radians.
    pub published_max_abs_error: f64,
    pub refit_max_abs_error: f64,
}

/// A linear coefficient written as a power-of-two pair.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PowerOfTwoCoefficient {
    /// `(n_min, n_max]` of the piece.
    pub piece: (f64, f64),
    /// `"slope"` or `"intercept"`.
    pub role: &'static str,
    /// Whose coefficient: `"published"` or `"refit"`.
    pub source: &'static str,
    pub value: f64,
    /// The pair as text, e.g. `−(2^-7 − 2^-9)`.
    pub form: String,
    pub form_value: f64,
    pub abs_error: f64,
    pub rel_error_percent: f64,
    /// The sign between the two terms as the extracted paper text seems to print it
    /// (`true`: `2^−p − 2^−q`), see [`TEXT_SIGNS`].
    pub text_minus: bool,
    /// The best pair with that sign, its value and its relative error.
    pub text_form: String,
    pub text_form_value: f64,
    pub text_rel_error_percent: f64,
}

/// The inner sign of each power-of-two pair as far as the extracted text shows it, per linear
/// piece `(slope, intercept)`, `true` for a difference: `−(2^−a − 2^−b)·n + 2^−c + 2^−d` on
/// (8, 30] and (30, 150], `−(2^−a + 2^−b)·n + 2^−c − 2^−d` on (150, 1000]. The exponents are lost.
pub const TEXT_SIGNS: [(bool, bool); 3] = [(true, false), (true, false), (false, true)];

/// How far an approximation of `merge(n)` is from the exact join over `n ∈ [1, 1000]`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MergeError {
    pub rule: String,
    pub max_abs_error_rad: f64,
    pub max_rel_error_percent: f64,
    /// The join in `x`: its smallest and largest value (exact: `x*` throughout).
    pub x_merge_min: f64,
    pub x_merge_max: f64,
}

/// `k/√n` against the exact `lim(n)` over `n ∈ [16, 1000]` (where `lim ≤ π/2`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LimError {
    pub k: f64,
    pub max_abs_error_rad: f64,
    pub max_rel_error_percent: f64,
    pub rel_error_at_16_percent: f64,
    pub rel_error_at_1000_percent: f64,
}

/// Everything this module measures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MergeStudy {
    pub x_star: f64,
    pub pieces: Vec<RefitPiece>,
    pub power_of_two: Vec<PowerOfTwoCoefficient>,
    pub merge_errors: Vec<MergeError>,
    pub lim_errors: Vec<LimError>,
}

impl MergeStudy {
    pub fn measure() -> Self {
        let published = paper_merge_pieces();
        let refit = refit_pieces();
        let pieces = PAPER_PIECES
            .iter()
            .zip(published.iter().zip(&refit))
            .map(|(&(n_min, n_max, nodes), (p, r))| RefitPiece {
                n_min,
                n_max,
                nodes,
                published: p.coefficients.clone(),
                refit: r.coefficients.clone(),
                published_max_abs_error: piece_error(p),
                refit_max_abs_error: piece_error(r),
            })
            .collect();
        let mut power_of_two = Vec::new();
        for (source, set) in [("published", &published[..]), ("refit", &refit[..])] {
            for (piece, &(slope_minus, intercept_minus)) in set.iter().skip(1).zip(&TEXT_SIGNS) {
                let roles = [("intercept", intercept_minus), ("slope", slope_minus)];
                for ((role, text_minus), &value) in roles.into_iter().zip(&piece.coefficients) {
                    let pair = PowerOfTwoPair::best(value);
                    let text_pair = PowerOfTwoPair::best_with_sign(value, text_minus);
                    let rel = |v: f64| 100.0 * ((v - value) / value).abs();
                    power_of_two.push(PowerOfTwoCoefficient {
                        piece: (piece.n_min, piece.n_max),
                        role,
                        source,
                        value,
                        form: pair.to_string(),
                        form_value: pair.value(),
                        abs_error: (pair.value() - value).abs(),
                        rel_error_percent: rel(pair.value()),
                        text_minus,
                        text_form: text_pair.to_string(),
                        text_form_value: text_pair.value(),
                        text_rel_error_percent: rel(text_pair.value()),
                    });
                }
            }
        }
        let refit_rule = |n: f64| eval_pieces(&refit, n).unwrap_or_else(|| exact_merge(n));
        let join_rule =
            |rule: JoinRule| move |n: f64| rule.merge_angle(CosinePower::A4, CosinePower::A16, n);
        let merge_errors = vec![
            merge_error("chebyshev (published)", join_rule(JoinRule::PaperChebyshev)),
            merge_error(
                "pow2 (published, power-of-two)",
                join_rule(JoinRule::PowerOfTwo),
            ),
            merge_error("chebyshev (our refit)", refit_rule),
        ];
        let lim_errors = [LIM_APPROX_K_PAPER, LIM_APPROX_K_SMALL_ANGLE]
            .map(lim_error)
            .to_vec();
        Self {
            x_star: f416_join_x(),
            pieces,
            power_of_two,
            merge_errors,
            lim_errors,
        }
    }
}

/// Our Chebyshev fit of the exact join on each of the paper's pieces, as polynomials in `n`.
pub fn refit_pieces() -> Vec<MergePiece> {
    PAPER_PIECES
        .iter()
        .map(|&(n_min, n_max, nodes)| MergePiece {
            n_min,
            n_max,
            coefficients: ChebyshevFit::fit(exact_merge, n_min, n_max, nodes).to_polynomial(),
        })
        .collect()
}

fn piece_samples(n_min: f64, n_max: f64) -> impl Iterator<Item = f64> {
    crate::sampling::linspace(n_min, n_max, SAMPLES_PER_PIECE).into_iter()
}

fn piece_error(piece: &MergePiece) -> f64 {
    piece_samples(piece.n_min, piece.n_max)
        .map(|n| {
            (brdfx_core::chebyshev::eval_polynomial(&piece.coefficients, n) - exact_merge(n)).abs()
        })
        .fold(0.0, f64::max)
}

fn merge_error(rule: &str, approx: impl Fn(f64) -> f64) -> MergeError {
    let mut error = MergeError {
        rule: rule.to_string(),
        max_abs_error_rad: 0.0,
        max_rel_error_percent: 0.0,
        x_merge_min: f64::INFINITY,
        x_merge_max: f64::NEG_INFINITY,
    };
    for &(n_min, n_max, _) in &PAPER_PIECES {
        for n in piece_samples(n_min, n_max) {
            let (a, e) = (approx(n), exact_merge(n));
            error.max_abs_error_rad = error.max_abs_error_rad.max((a - e).abs());
            error.max_rel_error_percent =
                error.max_rel_error_percent.max(100.0 * (a - e).abs() / e);
            let x = n * (1.0 - a.cos());
            error.x_merge_min = error.x_merge_min.min(x);
            error.x_merge_max = error.x_merge_max.max(x);
        }
    }
    error
}

fn lim_error(k: f64) -> LimError {
    // (absolute, relative) error of k/√n at n ≥ 16.
    let errors = |n: f64| {
        let exact = lim_angle(CosinePower::A16, n).expect("lim is defined for n ≥ 16");
        let abs = (lim_angle_approx(n, k) - exact).abs();
        (abs, abs / exact)
    };
    let (mut max_abs, mut max_rel) = (0.0f64, 0.0f64);
    for n in crate::sampling::linspace(16.0, 1000.0, 4 * SAMPLES_PER_PIECE) {
        let (abs, rel) = errors(n);
        max_abs = max_abs.max(abs);
        max_rel = max_rel.max(rel);
    }
    LimError {
        k,
        max_abs_error_rad: max_abs,
        max_rel_error_percent: 100.0 * max_rel,
        rel_error_at_16_percent: 100.0 * errors(16.0).1,
        rel_error_at_1000_percent: 100.0 * errors(1000.0).1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refit_is_close_to_the_published_pieces() {
        let study = MergeStudy::measure();
        for piece in &study.pieces {
            // A Chebyshev fit with the same nodes as the paper's: close to its coefficients,
            // and no worse against the exact join than the published ones by much.
            assert!(piece.refit_max_abs_error < 0.05, "{piece:?}");
            for (ours, theirs) in piece.refit.iter().zip(&piece.published) {
                assert!(
                    (ours - theirs).abs() <= 0.25 * theirs.abs() + 0.02,
                    "{piece:?}"
                );
            }
        }
        assert_eq!(study.power_of_two.len(), 12);
        for c in &study.power_of_two {
            // The unrestricted best is never worse than the best with the text's sign.
            assert!(
                c.rel_error_percent <= c.text_rel_error_percent + 1e-12,
                "{c:?}"
            );
        }
    }

    #[test]
    fn lim_approximations() {
        let study = MergeStudy::measure();
        let sqrt32 = study
            .lim_errors
            .iter()
            .find(|e| e.k > 5.0 && e.k < 6.0)
            .unwrap();
        let six = study.lim_errors.iter().find(|e| e.k == 6.0).unwrap();
        // √32/√n is the small-angle limit: much closer at n = 1000 than k = 6.
        assert!(sqrt32.rel_error_at_1000_percent < 0.2);
        assert!((six.rel_error_at_1000_percent - 6.0).abs() < 0.3, "{six:?}");
    }
}
