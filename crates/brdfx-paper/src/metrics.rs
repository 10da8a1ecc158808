//! Accuracy of a lobe against Blinn's `f_B = c^n`, per shininess, in `f64`.
//!
//! Definitions (`docs/paper.md` §5, Figs. 6 and 7):
//! * the maximum relative error in the glare's epicentre, `max |f − f_B| / f_B` over
//!   `γ ∈ [0, 1/√n]`, in percent;
//! * the maximum absolute error, `max |f − f_B|` over `γ ∈ [0, π/2]` (lobe values peak at 1).
//!
//! Both are maxima over a fine uniform grid in `γ` (radians); the reference `f_B` is computed
//! once per `n` and shared by every lobe.

use crate::lobes::LobeKind;
use crate::sampling::linspace;
use brdfx_core::timing::median_of;
use std::f64::consts::FRAC_PI_2;

/// Points of the `γ ∈ [0, π/2]` grid of the absolute error.
pub const FULL_GRID_POINTS: usize = 4001;
/// Points of the `γ ∈ [0, 1/√n]` grid of the epicentre's relative error.
pub const EPICENTRE_GRID_POINTS: usize = 2001;

/// One per-`n` metric of one lobe: `values[i]` belongs to `n[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorCurve {
    pub kind: LobeKind,
    pub n: Vec<u32>,
    pub values: Vec<f64>,
}

impl ErrorCurve {
    /// The largest value and the `n` where it occurs.
    pub fn max(&self) -> (u32, f64) {
        self.max_from(0)
    }

    /// The largest value over `n ≥ n_min`, and its `n`.
    pub fn max_from(&self, n_min: u32) -> (u32, f64) {
        self.n
            .iter()
            .zip(&self.values)
            .filter(|(n, _)| **n >= n_min)
            .fold((0, f64::NEG_INFINITY), |best, (&n, &v)| {
                if v > best.1 { (n, v) } else { best }
            })
    }

    /// The median over `n` of the per-`n` values.
    pub fn median(&self) -> f64 {
        median_of(&self.values)
    }

    /// The value at `n`, if `n` is on the curve.
    pub fn at(&self, n: u32) -> Option<f64> {
        self.n.iter().position(|&m| m == n).map(|i| self.values[i])
    }
}

/// Both metrics for a set of lobes over a range of `n`.
#[derive(Clone, Debug, PartialEq)]
pub struct Accuracy {
    /// Maximum relative error in the epicentre, percent, one curve per lobe.
    pub rel_epicentre_percent: Vec<ErrorCurve>,
    /// Maximum absolute error over `[0, π/2]`, one curve per lobe.
    pub abs: Vec<ErrorCurve>,
}

impl Accuracy {
    /// Evaluates both metrics for every lobe at every `n` of `shininess`.
    pub fn measure(kinds: &[LobeKind], shininess: impl Iterator<Item = u32>) -> Self {
        let full_cos: Vec<f64> = linspace(0.0, FRAC_PI_2, FULL_GRID_POINTS)
            .into_iter()
            .map(f64::cos)
            .collect();
        let unit = linspace(0.0, 1.0, EPICENTRE_GRID_POINTS);
        let curve = |kind| ErrorCurve {
            kind,
            n: Vec::new(),
            values: Vec::new(),
        };
        let mut rel: Vec<ErrorCurve> = kinds.iter().copied().map(curve).collect();
        let mut abs = rel.clone();
        let mut full_ref = vec![0.0; full_cos.len()];
        let mut epi_cos = vec![0.0; unit.len()];
        let mut epi_ref = vec![0.0; unit.len()];
        for n in shininess {
            let blinn = LobeKind::Blinn.at(n);
            for (r, &c) in full_ref.iter_mut().zip(&full_cos) {
                *r = blinn.eval_f64(c);
            }
            let epicentre = 1.0 / f64::from(n).sqrt();
            for ((c, r), &u) in epi_cos.iter_mut().zip(epi_ref.iter_mut()).zip(&unit) {
                *c = (u * epicentre).cos();
                *r = blinn.eval_f64(*c);
            }
            for (kind_index, &kind) in kinds.iter().enumerate() {
                let lobe = kind.at(n);
                let max_abs = full_cos
                    .iter()
                    .zip(&full_ref)
                    .map(|(&c, &r)| (lobe.eval_f64(c) - r).abs())
                    .fold(0.0, f64::max);
                let max_rel = epi_cos
                    .iter()
                    .zip(&epi_ref)
                    .map(|(&c, &r)| (lobe.eval_f64(c) - r).abs() / r)
                    .fold(0.0, f64::max);
                abs[kind_index].n.push(n);
                abs[kind_index].values.push(max_abs);
                rel[kind_index].n.push(n);
                rel[kind_index].values.push(100.0 * max_rel);
            }
        }
        Self {
            rel_epicentre_percent: rel,
            abs,
        }
    }

    /// The relative-error curve of `kind` (panics if it was not measured: a programming error).
    pub fn rel(&self, kind: LobeKind) -> &ErrorCurve {
        find(&self.rel_epicentre_percent, kind)
    }

    /// The absolute-error curve of `kind` (panics if it was not measured).
    pub fn abs(&self, kind: LobeKind) -> &ErrorCurve {
        find(&self.abs, kind)
    }
}

fn find(curves: &[ErrorCurve], kind: LobeKind) -> &ErrorCurve {
    curves
        .iter()
        .find(|c| c.kind == kind)
        .unwrap_or_else(|| panic!("{} was not measured", kind.label()))
}

/// `|f − f_B|` of `kind` on the grid `n × γ`: `rows[i][j]` is at `n[i]`, `gamma[j]`.
pub fn abs_error_surface(kind: LobeKind, n: &[u32], gamma: &[f64]) -> Vec<Vec<f64>> {
    n.iter()
        .map(|&n| {
            let (lobe, blinn) = (kind.at(n), LobeKind::Blinn.at(n));
            gamma
                .iter()
                .map(|g| {
                    let c = g.cos();
                    (lobe.eval_f64(c) - blinn.eval_f64(c)).abs()
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_limits_for_large_n() {
        // For large n, f_4 − f_B → (1 − x/4)^4 − e^{−x}: relative error at x = 1/2 is 3.35 %,
        // the absolute error peaks at 0.0736 near x ≈ 1.8 (computed independently).
        let acc = Accuracy::measure(&[LobeKind::F4, LobeKind::F16], [1000].into_iter());
        let rel = acc.rel(LobeKind::F4).at(1000).unwrap();
        assert!((rel - 3.342).abs() < 0.005, "{rel}");
        let abs = acc.abs(LobeKind::F4).at(1000).unwrap();
        assert!((abs - 0.0736).abs() < 0.001, "{abs}");
        assert!(acc.abs(LobeKind::F16).at(1000).unwrap() < 0.02);
    }

    #[test]
    fn error_vanishes_where_the_member_is_the_power() {
        // f_4 at n = 4 is c^4 exactly.
        let acc = Accuracy::measure(&[LobeKind::F4], [4].into_iter());
        assert!(acc.abs(LobeKind::F4).at(4).unwrap() < 1e-14);
        assert!(acc.rel(LobeKind::F4).at(4).unwrap() < 1e-12);
    }

    #[test]
    fn curve_aggregates() {
        let curve = ErrorCurve {
            kind: LobeKind::F4,
            n: vec![4, 5, 6],
            values: vec![3.0, 1.0, 2.0],
        };
        assert_eq!(curve.max(), (4, 3.0));
        assert_eq!(curve.max_from(5), (6, 2.0));
        assert_eq!(curve.median(), 2.0);
    }
}
