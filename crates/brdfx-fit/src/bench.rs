//! Timings of the fitting pipeline for `brdfx bench --fit`: one evaluation of every metric on the
//! report grid, one full fit, and every model fitted to ten tabulated materials, on the default
//! points of a fit ([`FitPoints::default`], the tables' own bins). Medians of one
//! run; no assertion is made about them here.

use crate::fit::{FitOptions, fit};
use crate::grid::{Grid, Reference};
use crate::metric::Metric;
use crate::points::FitPoints;
use crate::table::fit_material;
use brdfx_core::ModelInfo;
use brdfx_core::measured::{Interpolation, Measured, tabulate};
use brdfx_core::models::{REGISTRY, lookup};
use brdfx_core::timing::median_seconds;
use std::sync::Arc;
use std::time::Instant;

/// What `brdfx bench --fit` measured.
#[derive(Clone, Debug)]
pub struct FitBenchmark {
    /// Pairs of the report grid (90 × 90 × 180 cells, below the cut-off).
    pub report_pairs: usize,
    /// Median milliseconds of all four metrics of GGX on the report grid, in one pass.
    pub all_metrics_ms: f64,
    /// Median milliseconds of one metric's residual vector of GGX on the report grid.
    pub residuals_ms: f64,
    /// Points of the default fit ([`FitPoints::default`]) on a tabulated table.
    pub fit_points: usize,
    /// Seconds of one GGX fit to tabulated GGX data on the default points, 4 starts.
    pub fit_seconds: f64,
    /// Its LM iterations and residual evaluations.
    pub fit_iterations: usize,
    pub fit_evaluations: usize,
    /// Materials and models of the `fit --all` run, and its seconds (fits on the default points,
    /// errors on the report grid, as `brdfx fit --all` does).
    pub all_materials: usize,
    pub all_models: usize,
    pub all_seconds: f64,
    /// Each material of that run (its model and values) and its seconds, in order.
    pub per_material: Vec<(String, f64)>,
}

/// The ten materials: `(model, --set assignments)`.
const MATERIALS: [(&str, &[(&str, &str)]); 10] = [
    ("ggx", &[("alpha", "0.05"), ("diffuse", "0.05")]),
    ("ggx", &[("alpha", "0.3"), ("diffuse", "0.3,0.2,0.1")]),
    (
        "ward",
        &[("alpha", "0.1"), ("diffuse", "0.1"), ("specular", "0.5")],
    ),
    (
        "blinn",
        &[("n", "50"), ("diffuse", "0.2"), ("specular", "0.6")],
    ),
    (
        "blinn",
        &[("n", "800"), ("diffuse", "0.05"), ("specular", "0.9")],
    ),
    (
        "cook_torrance",
        &[("roughness", "0.15"), ("diffuse", "0.1")],
    ),
    ("ashikhmin_shirley", &[("nu", "300"), ("nv", "300")]),
    ("lambert", &[("diffuse", "0.6,0.5,0.4")]),
    ("oren_nayar", &[]),
    (
        "f416",
        &[("n", "200"), ("diffuse", "0.1"), ("specular", "0.5")],
    ),
];

fn material(id: &str, assignments: &[(&str, &str)]) -> Measured {
    let info = lookup(id).expect("a built-in model");
    let mut values = info.defaults();
    for (name, text) in assignments {
        values.set_text(name, text).expect("valid benchmark values");
    }
    let model = info.instantiate(&values).expect("valid benchmark values");
    Measured::new(Arc::new(tabulate(model.as_ref())), Interpolation::Trilinear)
}

fn reference(data: &Measured, grid: &Grid) -> Reference {
    Reference::measured(data, grid).expect("the benchmark's tables are measured")
}

/// `data` on the default points of a fit.
fn fit_reference(data: &Measured) -> Reference {
    FitPoints::default()
        .reference(data)
        .expect("the benchmark's tables are measured")
}

/// A benchmark material's label: its model and values, `ggx alpha=0.05 diffuse=0.05`.
fn label(id: &str, assignments: &[(&str, &str)]) -> String {
    let values: Vec<String> = assignments
        .iter()
        .map(|(k, v)| format!(" {k}={v}"))
        .collect();
    format!("{id}{}", values.concat())
}

/// Runs the benchmark; `quick` takes 2 materials and 3 models and fewer repeats. `on_material`
/// hears each material of the `fit --all` part as it finishes (label, seconds), so that a long
/// run shows its progress.
pub fn run(quick: bool, on_material: &mut dyn FnMut(&str, f64)) -> FitBenchmark {
    let ggx = material("ggx", MATERIALS[1].1);
    let report = reference(&ggx, &Grid::REPORT);
    let model = lookup("ggx").unwrap().default_model();
    let repeats = if quick { 3 } else { 11 };
    let all_metrics_ms = 1e3
        * median_seconds(1, repeats, || {
            std::hint::black_box(report.errors(model.as_ref()));
        });
    let mut out = vec![0.0; 3 * report.len()];
    let residuals_ms = 1e3
        * median_seconds(1, repeats, || {
            report.residuals(model.as_ref(), Metric::Ngan, &mut out);
            std::hint::black_box(&out);
        });

    let info = lookup("ggx").unwrap();
    let defaults = info.defaults();
    let ggx_points = fit_reference(&ggx);
    let one = fit(
        info,
        &defaults,
        &defaults,
        &ggx_points,
        &FitOptions::default(),
    )
    .expect("the benchmark fit runs");

    let (materials, models): (&[_], Vec<&'static ModelInfo>) = if quick {
        (
            &MATERIALS[..2],
            ["ggx", "blinn", "f416"]
                .map(|id| lookup(id).unwrap())
                .to_vec(),
        )
    } else {
        (&MATERIALS[..], REGISTRY.to_vec())
    };
    let started = Instant::now();
    let mut per_material = Vec::new();
    for (id, assignments) in materials {
        let material_started = Instant::now();
        let data = material(id, assignments);
        let (rows, _) = fit_material(
            id,
            &fit_reference(&data),
            &reference(&data, &Grid::REPORT),
            &models,
            &FitOptions::default(),
        );
        std::hint::black_box(rows);
        let seconds = material_started.elapsed().as_secs_f64();
        let label = label(id, assignments);
        on_material(&label, seconds);
        per_material.push((label, seconds));
    }
    FitBenchmark {
        report_pairs: report.len(),
        fit_points: ggx_points.len(),
        all_metrics_ms,
        residuals_ms,
        fit_seconds: one.seconds,
        fit_iterations: one.iterations,
        fit_evaluations: one.evaluations,
        all_materials: materials.len(),
        all_models: models.len(),
        all_seconds: started.elapsed().as_secs_f64(),
        per_material,
    }
}
