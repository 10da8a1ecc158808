//! Every model fitted to each material, ranked by the minimised metric on the report grid, as
//! CSV (one row per material and model) and Markdown (models ranked over all materials).

use crate::fit::{FitOptions, fit};
use crate::grid::Reference;
use crate::metric::{Errors, Metric};
use crate::report::set_line;
use brdfx_core::ModelInfo;
use rayon::prelude::*;

/// One model fitted to one material.
#[derive(Clone, Debug)]
pub struct Row {
    pub material: String,
    pub model: &'static str,
    /// 1 for the best model on this material.
    pub rank: usize,
    /// On the report grid.
    pub errors: Errors,
    /// The fitted values as a `--set` line.
    pub values: String,
    pub iterations: usize,
    pub evaluations: usize,
    pub seconds: f64,
}

/// Fits every model in `models` to one material (in parallel) and ranks them by
/// `options.metric` on `report`. A model that cannot be fitted is left out with its reason.
pub fn fit_material(
    material: &str,
    fit_reference: &Reference,
    report: &Reference,
    models: &[&'static ModelInfo],
    options: &FitOptions,
) -> (Vec<Row>, Vec<String>) {
    let results: Vec<Result<Row, String>> = models
        .par_iter()
        .map(|&info| {
            let defaults = info.defaults();
            let found = fit(info, &defaults, &defaults, fit_reference, options)
                .map_err(|e| format!("{material}: {}: {e}", info.id))?;
            Ok(Row {
                material: material.to_string(),
                model: info.id,
                rank: 0,
                errors: found.errors(report),
                values: set_line(&found.values),
                iterations: found.iterations,
                evaluations: found.evaluations,
                seconds: found.seconds,
            })
        })
        .collect();
    let mut failures = Vec::new();
    let mut rows: Vec<Row> = results
        .into_iter()
        .filter_map(|r| r.map_err(|e| failures.push(e)).ok())
        .collect();
    rows.sort_by(|a, b| {
        a.errors
            .get(options.metric)
            .total_cmp(&b.errors.get(options.metric))
    });
    for (i, row) in rows.iter_mut().enumerate() {
        row.rank = i + 1;
    }
    (rows, failures)
}

/// One line per row: `material,model,rank,ngan,low-l2,low-log,relative,iterations,evaluations,seconds,values`.
pub fn csv(rows: &[Row]) -> String {
    let mut out = String::from("material,model,rank");
    for metric in Metric::ALL {
        out.push(',');
        out.push_str(metric.name());
    }
    out.push_str(",iterations,evaluations,seconds,values\n");
    for row in rows {
        out.push_str(&format!(
            "{},{},{}",
            csv_field(&row.material),
            row.model,
            row.rank
        ));
        for e in row.errors.0 {
            out.push_str(&format!(",{e:.6e}"));
        }
        out.push_str(&format!(
            ",{},{},{:.3},{}\n",
            row.iterations,
            row.evaluations,
            row.seconds,
            csv_field(&row.values)
        ));
    }
    out
}

/// A CSV field, quoted when it holds a comma or a quote.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The models ranked over all materials: mean rank, wins, median error under `metric`, and for
/// each material its best model.
pub fn markdown(rows: &[Row], metric: Metric) -> String {
    let mut models: Vec<&str> = rows.iter().map(|r| r.model).collect();
    models.sort_unstable();
    models.dedup();
    let mut summary: Vec<(&str, f64, usize, f64, usize)> = models
        .iter()
        .map(|&model| {
            let mine: Vec<&Row> = rows.iter().filter(|r| r.model == model).collect();
            let mean_rank = mine.iter().map(|r| r.rank as f64).sum::<f64>() / mine.len() as f64;
            let wins = mine.iter().filter(|r| r.rank == 1).count();
            let mut errors: Vec<f64> = mine.iter().map(|r| r.errors.get(metric)).collect();
            errors.sort_by(f64::total_cmp);
            (model, mean_rank, wins, errors[errors.len() / 2], mine.len())
        })
        .collect();
    summary.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut out = format!(
        "| model | mean rank | wins | median {} error | materials |\n|---|---|---|---|---|\n",
        metric.name()
    );
    for (model, mean_rank, wins, median, count) in summary {
        out.push_str(&format!(
            "| {model} | {mean_rank:.2} | {wins} | {median:.4e} | {count} |\n"
        ));
    }
    out.push_str("\n| material | best model | its error | f416 | blinn |\n|---|---|---|---|---|\n");
    let mut materials: Vec<&str> = rows.iter().map(|r| r.material.as_str()).collect();
    materials.dedup();
    for material in materials {
        let of = |model: &str| {
            rows.iter()
                .find(|r| r.material == material && r.model == model)
                .map_or("–".to_string(), |r| {
                    format!("{:.4e}", r.errors.get(metric))
                })
        };
        if let Some(best) = rows.iter().find(|r| r.material == material && r.rank == 1) {
            out.push_str(&format!(
                "| {material} | {} | {:.4e} | {} | {} |\n",
                best.model,
                best.errors.get(metric),
                of("f416"),
                of("blinn")
            ));
        }
    }
    out
}
