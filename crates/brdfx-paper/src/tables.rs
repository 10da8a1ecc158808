//! The tables behind the report that are not figures: `coverage.csv` and `cost_table.csv`.

use crate::csv::{Cell, write_csv};
use crate::error::PaperError;
use crate::study::Study;
use brdfx_core::join::JoinRule;
use std::path::{Path, PathBuf};

/// Writes both tables, returning their paths.
pub fn write_all(study: &Study, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    Ok(vec![coverage(study, dir)?, cost_table(study, dir)?])
}

/// `coverage.csv`: per `n ∈ [1, 1000]` and join rule, `merge`, the lobe's end angle and the
/// three shares of `f_416` served by `f_4` (percent; see [`crate::coverage`]).
fn coverage(study: &Study, dir: &Path) -> Result<PathBuf, PaperError> {
    let rows = JoinRule::ALL.iter().flat_map(|&rule| {
        study.coverage(rule).iter().map(move |c| {
            vec![
                Cell::from(c.n),
                Cell::from(rule.name().to_string()),
                Cell::from(c.merge),
                Cell::from(c.end),
                Cell::from(c.arc_length_share_percent),
                Cell::from(c.angle_share_percent),
                Cell::from(c.solid_angle_share_percent),
            ]
        })
    });
    write_csv(
        &dir.join("coverage.csv"),
        &[
            "n",
            "join",
            "merge_rad",
            "end_rad",
            "arc_length_share_percent",
            "angle_share_percent",
            "solid_angle_share_percent",
        ],
        rows,
    )
}

/// `cost_table.csv`: one row per lobe; errors aggregated over `n ∈ [4, 1000]`, operation
/// counts by [`crate::cost`]'s rule, timings in ns per evaluation (empty without timing).
fn cost_table(study: &Study, dir: &Path) -> Result<PathBuf, PaperError> {
    let optional = |v: Option<f64>| v.map_or(Cell::Text(String::new()), Cell::Number);
    let rows = study.cost.iter().map(|r| {
        vec![
            Cell::from(r.label.clone()),
            Cell::from(r.max_abs_error.max),
            Cell::from(r.max_abs_error.median),
            Cell::from(r.max_rel_error_epicentre_percent.max),
            Cell::from(r.max_rel_error_epicentre_percent.median),
            Cell::from(r.ops.scalar_epicentre.arithmetic),
            Cell::from(r.ops.scalar_attenuation.arithmetic),
            Cell::from(r.ops.batch.arithmetic),
            Cell::from(r.ops.batch.compare),
            Cell::from(r.ops.batch.transcendental.to_string()),
            optional(r.near_solid_angle_share_percent),
            optional(r.timing.map(|t| t.scalar_ns)),
            optional(r.timing.map(|t| t.scalar_coherent_ns)),
            optional(r.timing.map(|t| t.batch_ns)),
        ]
    });
    write_csv(
        &dir.join("cost_table.csv"),
        &[
            "lobe",
            "max_abs_error_max_over_n",
            "max_abs_error_median_over_n",
            "max_rel_error_epicentre_percent_max_over_n",
            "max_rel_error_epicentre_percent_median_over_n",
            "arith_scalar_epicentre",
            "arith_scalar_attenuation",
            "arith_batch",
            "compare_batch",
            "transcendental",
            "near_solid_angle_share_percent",
            "scalar_ns",
            "scalar_coherent_ns",
            "batch_ns",
        ],
        rows,
    )
}
