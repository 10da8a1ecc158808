//! How much of `f_416` is computed as `f_4`: the paper's "efficiency gain" (Fig. 5) and the
//! shares that actually decide shading cost.
//!
//! For shininess `n` the lobe spans `γ ∈ [0, end]`, `end = min(lim(n), π/2)` (no cut on the
//! hemisphere for `n < 16`). With the join angle `m = merge(n)` (clamped to `end`):
//! * **arc-length share** (`docs/paper.md` §5, our reading of Fig. 5): the length of the graph
//!   `(γ, f_4(γ))` over `[0, m]` divided by that length plus the length of `(γ, f_16(γ))` over
//!   `[m, end]`, both axes in unit scale (γ in radians); the step at `m` belongs to neither;
//! * **angle share**: `m / end`, the fraction of the angle range served by `f_4`;
//! * **solid-angle share**: `(1 − cos m)/(1 − cos end)`, the fraction of the lobe's cap of half
//!   vectors (`2π(1 − cos γ)` sr) served by `f_4`; for uniformly spread half vectors this is the
//!   fraction of evaluations that take the cheap branch. With the exact join and `n ≥ 16` it is
//!   `x*/16 ≈ 2.1 %` for every `n`.

use brdfx_core::join::{JoinRule, angle_of_x, lim_angle};
use brdfx_core::lobe::{CosinePower, TwoPieceLobe};
use std::f64::consts::FRAC_PI_2;

/// Segments of the polyline that measures each piece's arc length.
pub const ARC_SEGMENTS: usize = 2000;

/// The shares of one `n`, all in percent, with the angles they come from (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coverage {
    pub n: u32,
    /// `merge(n)` as the join rule gives it, clamped to `[0, end]`.
    pub merge: f64,
    /// `min(lim(n), π/2)`.
    pub end: f64,
    pub arc_length_share_percent: f64,
    pub angle_share_percent: f64,
    pub solid_angle_share_percent: f64,
}

impl Coverage {
    /// The shares of `f_416` at shininess `n` with the given join.
    pub fn of_f416(n: u32, join: JoinRule) -> Self {
        let lobe = TwoPieceLobe::f416(n as f32, join);
        let nf = f64::from(n);
        let end = lim_angle(CosinePower::A16, nf).map_or(FRAC_PI_2, |lim| lim.min(FRAC_PI_2));
        // The join from the lobe's own `x_merge`, converted to an angle in f64.
        let merge = angle_of_x(f64::from(lobe.x_merge), nf).min(end);
        let near = |g: f64| CosinePower::A4.eval(g.cos(), nf);
        let far = |g: f64| CosinePower::A16.eval(g.cos(), nf);
        let near_length = arc_length(near, 0.0, merge, ARC_SEGMENTS);
        let far_length = arc_length(far, merge, end, ARC_SEGMENTS);
        Self {
            n,
            merge,
            end,
            arc_length_share_percent: 100.0 * near_length / (near_length + far_length),
            angle_share_percent: 100.0 * merge / end,
            solid_angle_share_percent: 100.0 * (1.0 - merge.cos()) / (1.0 - end.cos()),
        }
    }
}

/// The length of the graph `(t, f(t))`, `t ∈ [a, b]`, as a polyline of `segments` pieces.
pub fn arc_length(f: impl Fn(f64) -> f64, a: f64, b: f64, segments: usize) -> f64 {
    if b <= a {
        return 0.0;
    }
    let step = (b - a) / segments as f64;
    let mut previous = f(a);
    let mut length = 0.0;
    for i in 1..=segments {
        let value = f(a + step * i as f64);
        length += step.hypot(value - previous);
        previous = value;
    }
    length
}

/// The shares for every integer `n` of `min ..= max`.
pub fn coverage_curve(min: u32, max: u32, join: JoinRule) -> Vec<Coverage> {
    (min..=max).map(|n| Coverage::of_f416(n, join)).collect()
}

/// The mean of one share over a curve.
pub fn mean(curve: &[Coverage], share: impl Fn(&Coverage) -> f64) -> f64 {
    curve.iter().map(share).sum::<f64>() / curve.len().max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_length_of_a_line_and_a_quarter_circle() {
        assert!((arc_length(|t| t, 0.0, 1.0, 10) - 2f64.sqrt()).abs() < 1e-12);
        let circle = arc_length(|t| (1.0 - t * t).max(0.0).sqrt(), 0.0, 1.0, 200_000);
        assert!((circle - FRAC_PI_2).abs() < 1e-3);
        assert_eq!(arc_length(|t| t, 1.0, 1.0, 10), 0.0);
    }

    #[test]
    fn solid_angle_share_of_the_exact_join_is_x_star_over_16() {
        let x_star = brdfx_core::join::f416_join_x();
        for n in [16, 120, 1000] {
            let c = Coverage::of_f416(n, JoinRule::Exact);
            // x_merge is held in f32 by the core lobe.
            assert!(
                (c.solid_angle_share_percent - 100.0 * x_star / 16.0).abs() < 1e-5,
                "{c:?}"
            );
        }
    }

    /// The README's figures at the precision it states them: mean gain 27.22 % with the
    /// published join (27.3 % published; `docs/paper.md` §5) and 25.31 % with the exact join.
    #[test]
    fn mean_gain_is_the_readmes_27_22_percent() {
        let gain = |join| {
            let curve = coverage_curve(1, 1000, join);
            format!("{:.2}", mean(&curve, |c| c.arc_length_share_percent))
        };
        assert_eq!(gain(JoinRule::PaperChebyshev), "27.22");
        assert_eq!(gain(JoinRule::Exact), "25.31");
    }
}
