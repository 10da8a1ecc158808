//! `summary.json`: the study's numbers in a stable, machine-readable shape.
//!
//! Keys (all errors against Blinn's `c^n`, `n ∈ [4, 1000]` unless stated):
//! * `merge_x_star`: the join in `x = n(1 − cos γ)`;
//! * `efficiency_gain_percent.{mean_approx_merge, mean_exact_merge, mean_pow2_merge}`: the mean
//!   over `n = 1…1000` of the arc-length share (Fig. 5), and `published`;
//! * `max_rel_error_epicentre_percent.{f4,f16,f416}`: max over `n` of the per-`n` maximum;
//!   `median_max_rel_error_epicentre_percent`, `majority_max_rel_error_epicentre_percent`
//!   (max over `n ∈ [16, 1000]`) likewise;
//! * `max_abs_error`, `median_max_abs_error`, `majority_max_abs_error`: the same for the
//!   absolute error over `γ ∈ [0, π/2]`;
//! * `joins`: those metrics for `f_416` with each join rule;
//! * `coverage_mean_percent`: arc-length, angle and solid-angle shares per join rule;
//! * `merge_study`: refit pieces, power-of-two forms, merge and lim errors;
//! * `cost_table`: one row per lobe (see [`crate::study::CostRow`]);
//! * `timing_setup`: present when timing ran.

use crate::coverage::mean;
use crate::lobes::LobeKind;
use crate::study::{Aggregate, MAJORITY_N_MIN, Study};
use brdfx_core::join::JoinRule;
use serde_json::{Map, Value, json};

/// The published numbers the report compares against.
pub mod published {
    pub const MEAN_GAIN_PERCENT: f64 = 27.3;
    pub const F4_MAX_REL_EPICENTRE_PERCENT: f64 = 3.3;
    pub const F416_MAX_REL_EPICENTRE_PERCENT: f64 = 2.4;
    pub const F4_MAX_ABS: f64 = 0.07;
    pub const F416_MAX_ABS: f64 = 0.02;
}

/// Builds the summary object.
pub fn summary(study: &Study) -> Value {
    let main = [LobeKind::F4, LobeKind::F16, LobeKind::F416];
    let per_lobe = |metric: &dyn Fn(LobeKind) -> f64| {
        let mut map = Map::new();
        for kind in main {
            map.insert(kind.label(), json!(metric(kind)));
        }
        Value::Object(map)
    };
    let rel = |k: LobeKind| Aggregate::of(study.accuracy.rel(k));
    let abs = |k: LobeKind| Aggregate::of(study.accuracy.abs(k));
    let gain = |rule: JoinRule| mean(study.coverage(rule), |c| c.arc_length_share_percent);
    let joins: Map<String, Value> = JoinRule::ALL
        .iter()
        .map(|&rule| {
            let kind = LobeKind::f416(rule);
            (
                rule.name().to_string(),
                json!({
                    "mean_gain_percent": gain(rule),
                    "max_rel_error_epicentre_percent": rel(kind),
                    "max_abs_error": abs(kind),
                }),
            )
        })
        .collect();
    let coverage: Map<String, Value> = JoinRule::ALL
        .iter()
        .map(|&rule| {
            let curve = study.coverage(rule);
            (
                rule.name().to_string(),
                json!({
                    "arc_length_share": mean(curve, |c| c.arc_length_share_percent),
                    "angle_share": mean(curve, |c| c.angle_share_percent),
                    "solid_angle_share": mean(curve, |c| c.solid_angle_share_percent),
                }),
            )
        })
        .collect();
    json!({
        "merge_x_star": study.merge.x_star,
        "efficiency_gain_percent": {
            "mean_approx_merge": gain(JoinRule::PaperChebyshev),
            "mean_exact_merge": gain(JoinRule::Exact),
            "mean_pow2_merge": gain(JoinRule::PowerOfTwo),
            "published": published::MEAN_GAIN_PERCENT,
        },
        "max_rel_error_epicentre_percent": per_lobe(&|k| rel(k).max),
        "median_max_rel_error_epicentre_percent": per_lobe(&|k| rel(k).median),
        "majority_max_rel_error_epicentre_percent": per_lobe(&|k| rel(k).max_majority),
        "max_abs_error": per_lobe(&|k| abs(k).max),
        "median_max_abs_error": per_lobe(&|k| abs(k).median),
        "majority_max_abs_error": per_lobe(&|k| abs(k).max_majority),
        "majority_reading": format!(
            "\"at the majority of n\" read as the max over n ∈ [{MAJORITY_N_MIN}, 1000], where lim(n) ≤ π/2"
        ),
        "published": {
            "mean_gain_percent": published::MEAN_GAIN_PERCENT,
            "f4_max_rel_error_epicentre_percent": published::F4_MAX_REL_EPICENTRE_PERCENT,
            "f416_max_rel_error_epicentre_percent": published::F416_MAX_REL_EPICENTRE_PERCENT,
            "f4_max_abs_error": published::F4_MAX_ABS,
            "f416_max_abs_error": published::F416_MAX_ABS,
        },
        "joins": joins,
        "coverage_mean_percent": coverage,
        "merge_study": study.merge,
        "cost_table": study.cost,
        "timing_setup": study.timing_setup,
    })
}
