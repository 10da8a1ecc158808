//! Every number of the reproduction, computed once: accuracy curves, coverage shares, the
//! `merge`/`lim` study and the cost–accuracy table. Figures, `summary.json` and `report.md`
//! only read from here.

use crate::cost::{LobeOps, Timing, TimingSetup, op_count};
use crate::coverage::{Coverage, coverage_curve};
use crate::lobes::LobeKind;
use crate::merge_fit::MergeStudy;
use crate::metrics::{Accuracy, ErrorCurve};
use crate::sampling::{ERROR_N_MIN, N_MAX, N_MIN};
use brdfx_core::join::{JOIN_DELTA, JoinRule, join_x};
use serde::Serialize;

/// The lower end of the "majority of n" reading: from `n = 16` on, `lim(n) ≤ π/2`, so all three
/// zones of `f_416` lie on the hemisphere (985 of the 997 values `n ∈ [4, 1000]`).
pub const MAJORITY_N_MIN: u32 = 16;

/// Aggregates over `n ∈ [4, 1000]` of one per-`n` error metric.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Aggregate {
    /// The largest per-`n` value and the `n` where it occurs.
    pub max: f64,
    pub argmax_n: u32,
    /// The largest per-`n` value over `n ∈ [16, 1000]` (the "majority of n" reading).
    pub max_majority: f64,
    /// The median over `n` of the per-`n` values.
    pub median: f64,
}

impl Aggregate {
    pub fn of(curve: &ErrorCurve) -> Self {
        let (argmax_n, max) = curve.max();
        Self {
            max,
            argmax_n,
            max_majority: curve.max_from(MAJORITY_N_MIN).1,
            median: curve.median(),
        }
    }
}

/// One row of the cost–accuracy table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CostRow {
    pub label: String,
    /// Maximum absolute error over `γ ∈ [0, π/2]`, aggregated over `n ∈ [4, 1000]`.
    pub max_abs_error: Aggregate,
    /// Maximum relative error in the epicentre, percent, aggregated over `n ∈ [4, 1000]`.
    pub max_rel_error_epicentre_percent: Aggregate,
    pub ops: LobeOps,
    /// For two-piece lobes with a cut: the share of the lobe's solid angle (γ-cap up to
    /// `lim`) served by the near member, percent, `100 x*/b` (exact join, `n ≥ b`).
    pub near_solid_angle_share_percent: Option<f64>,
    /// Present when timing was requested.
    pub timing: Option<Timing>,
}

/// The whole study.
#[derive(Clone, Debug)]
pub struct Study {
    /// Accuracy of every lobe of [`LobeKind::cost_study`] over `n ∈ [4, 1000]`.
    pub accuracy: Accuracy,
    /// Coverage of `f_416` for `n ∈ [1, 1000]`, one curve per join rule, in the order of
    /// [`JoinRule::ALL`].
    pub coverage: Vec<(JoinRule, Vec<Coverage>)>,
    pub merge: MergeStudy,
    pub cost: Vec<CostRow>,
    pub timing_setup: Option<TimingSetup>,
}

impl Study {
    /// Computes everything; times the lobes only when `timing` is true.
    pub fn run(timing: bool) -> Self {
        let kinds = LobeKind::cost_study();
        let accuracy = Accuracy::measure(&kinds, ERROR_N_MIN..=N_MAX);
        let coverage = JoinRule::ALL
            .map(|rule| (rule, coverage_curve(N_MIN, N_MAX, rule)))
            .to_vec();
        let timing_setup = timing.then(TimingSetup::standard);
        let timings = timing_setup.as_ref().map(|setup| setup.time_all(&kinds));
        let cost = kinds
            .iter()
            .enumerate()
            .map(|(i, &kind)| CostRow {
                label: kind.label(),
                max_abs_error: Aggregate::of(accuracy.abs(kind)),
                max_rel_error_epicentre_percent: Aggregate::of(accuracy.rel(kind)),
                ops: op_count(kind),
                near_solid_angle_share_percent: near_share(kind),
                timing: timings.as_ref().map(|t| t[i]),
            })
            .collect();
        Self {
            accuracy,
            coverage,
            merge: MergeStudy::measure(),
            cost,
            timing_setup,
        }
    }

    /// The coverage curve of `rule`.
    pub fn coverage(&self, rule: JoinRule) -> &[Coverage] {
        self.coverage
            .iter()
            .find(|(r, _)| *r == rule)
            .map(|(_, c)| c.as_slice())
            .expect("every join rule is measured")
    }

    /// The cost row labelled `label`.
    pub fn cost_row(&self, label: &str) -> Option<&CostRow> {
        self.cost.iter().find(|r| r.label == label)
    }
}

fn near_share(kind: LobeKind) -> Option<f64> {
    match kind {
        LobeKind::Pair {
            near,
            far,
            join: JoinRule::Exact,
        } => join_x(near, far, JOIN_DELTA).map(|x| 100.0 * x / f64::from(far.exponent())),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summary::published;

    /// The published numbers under the readings documented in the report: `f_4` as the max
    /// over n ∈ [4, 1000], `f_416` as the max over n ∈ [16, 1000] ("the majority of n").
    #[test]
    fn published_errors_are_reproduced() {
        let acc = Accuracy::measure(&[LobeKind::F4, LobeKind::F416], ERROR_N_MIN..=N_MAX);
        let f4_rel = Aggregate::of(acc.rel(LobeKind::F4));
        let f4_abs = Aggregate::of(acc.abs(LobeKind::F4));
        let f416_rel = Aggregate::of(acc.rel(LobeKind::F416));
        let f416_abs = Aggregate::of(acc.abs(LobeKind::F416));
        assert!(
            (f4_rel.max - published::F4_MAX_REL_EPICENTRE_PERCENT).abs() < 0.05,
            "{f4_rel:?}"
        );
        assert!(
            (f4_abs.max - published::F4_MAX_ABS).abs() < 0.005,
            "{f4_abs:?}"
        );
        assert!(
            (f416_rel.max_majority - published::F416_MAX_REL_EPICENTRE_PERCENT).abs() < 0.05,
            "{f416_rel:?}"
        );
        assert!(
            (f416_abs.max_majority - published::F416_MAX_ABS).abs() < 0.005,
            "{f416_abs:?}"
        );
        // The medians, reported beside: f_4 the same, f_416 lower in the epicentre.
        assert!((f4_rel.median - 3.33).abs() < 0.01);
        assert!(f416_rel.median < 2.0 && f416_abs.median < 0.02);
    }
}
