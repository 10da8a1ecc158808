//! Every model fitted to each material, ranked by the minimised metric on the report grid, as
//! CSV (one row per material and model) and Markdown (models ranked over all materials).

use crate::fit::{FitOptions, fit_isotropic};
use crate::grid::Reference;
use crate::metric::{Errors, Metric};
use crate::report::{bounds_line, set_line};
use brdfx_core::ModelInfo;
use brdfx_core::timing::median;
use brdfx_io::csv::record;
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
    /// The coordinates at a bound of their admissible range, as [`bounds_line`] writes them.
    pub at_bounds: String,
    pub iterations: usize,
    pub evaluations: usize,
    pub seconds: f64,
}

/// Fits every model in `models` to one material (in parallel; anisotropic models tied first,
/// as the data are isotropic: [`fit_isotropic`]) and ranks them by `options.metric` on
/// `report`; `options.grey` applies to the models that have those colours. A model that cannot
/// be fitted is left out with its reason.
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
            // `--grey NAME` applies to the models that have a colour NAME.
            let options = FitOptions {
                grey: (options.grey.iter())
                    .filter(|name| {
                        (info.params.iter()).any(|p| {
                            p.name == name.as_str()
                                && matches!(p.kind, brdfx_core::params::ParamKind::Colour { .. })
                        })
                    })
                    .cloned()
                    .collect(),
                ..options.clone()
            };
            let found = fit_isotropic(info, &defaults, &defaults, fit_reference, &options)
                .map_err(|e| format!("{material}: {}: {e}", info.id))?;
            Ok(Row {
                material: material.to_string(),
                model: info.id,
                rank: 0,
                errors: found.errors(report),
                values: set_line(&found.values),
                at_bounds: bounds_line(&found.at_bounds),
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

/// One line per row: `material,model,rank,ngan,low-l2,low-log,relative,iterations,evaluations,seconds,at_bounds,values`
/// (records quoted as [`brdfx_io::csv`] writes them).
pub fn csv(rows: &[Row]) -> String {
    let mut header = vec!["material", "model", "rank"];
    header.extend(Metric::ALL.iter().map(|metric| metric.name()));
    header.extend([
        "iterations",
        "evaluations",
        "seconds",
        "at_bounds",
        "values",
    ]);
    let mut out = record(header);
    for row in rows {
        let mut fields = vec![
            row.material.clone(),
            row.model.to_string(),
            row.rank.to_string(),
        ];
        fields.extend(row.errors.0.iter().map(|e| format!("{e:.6e}")));
        fields.extend([
            row.iterations.to_string(),
            row.evaluations.to_string(),
            format!("{:.3}", row.seconds),
            row.at_bounds.clone(),
            row.values.clone(),
        ]);
        out.push_str(&record(fields));
    }
    out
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
            (model, mean_rank, wins, median(&mut errors), mine.len())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_a_material_or_values_with_commas() {
        let row = Row {
            material: "gold, metallic \"paint\".binary".to_string(),
            model: "blinn",
            rank: 1,
            errors: Errors([0.5, 0.25, 0.125, 1.0]),
            values: "n=120 diffuse=0.1,0.1,0.1".to_string(),
            iterations: 7,
            evaluations: 90,
            seconds: 1.23456,
            at_bounds: "n=upper".to_string(),
        };
        let text = csv(&[row]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "material,model,rank,ngan,low-l2,low-log,relative,iterations,evaluations,seconds,at_bounds,values"
        );
        assert_eq!(
            lines[1],
            "\"gold, metallic \"\"paint\"\".binary\",blinn,1,5.000000e-1,2.500000e-1,1.250000e-1,\
             1.000000e0,7,90,1.235,n=upper,\"n=120 diffuse=0.1,0.1,0.1\""
        );
    }
}
