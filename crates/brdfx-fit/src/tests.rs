//! Recovery: MERL tables tabulated from analytic models, with 1 % multiplicative noise, fitted
//! back by the same model from its default start; every free parameter must come back within 2 %,
//! and the reported error is recomputed here without the optimiser's code.

use crate::bins::Bins;
use crate::grid::{Grid, Reference};
use crate::metric::Metric;
use crate::space::Tie;
use crate::{Fit, FitOptions, fit, fit_isotropic};
use brdfx_core::measured::{Bin, Interpolation, Measured, tabulate};
use brdfx_core::models::lookup;
use brdfx_core::params::ParamValue;
use brdfx_core::sampling::random::uniform_pair;
use brdfx_core::{Brdf, ModelInfo, ParamValues};
use std::sync::Arc;

/// A coarser grid than the default fitting grid, to keep the tests short: 24 × 24 × 48 cells
/// (3.75°, 3.75°, 7.5°), 21 × 21 × 48 = 21 168 pairs below 80°.
const TEST_GRID: Grid = Grid {
    theta: 24,
    phi: 48,
    cutoff_degrees: Grid::DEFAULT_CUTOFF_DEGREES,
};

fn values(id: &str, assignments: &[(&str, &str)]) -> ParamValues {
    let mut values = lookup(id).unwrap().defaults();
    for (name, text) in assignments {
        values.set_text(name, text).unwrap();
    }
    values
}

/// The model tabulated into the MERL grid, each channel of each bin multiplied by
/// `1 + 0.01 · N(0, 1)` (Box–Muller on the counter-based random pairs, fixed seed).
fn noisy_measurement(truth: &ParamValues) -> Measured {
    let model = lookup(truth.model_id())
        .unwrap()
        .instantiate(truth)
        .unwrap();
    let mut table = tabulate(model.as_ref());
    for index in 0..table.values().len() {
        let rgb = table.values()[index];
        let noisy: [f32; 3] = std::array::from_fn(|k| {
            let [u1, u2] = uniform_pair(12, index as u32, 0, k as u32);
            let gauss = (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f32::consts::TAU * u2).cos();
            if rgb[k] < 0.0 {
                rgb[k]
            } else {
                rgb[k] * (1.0 + 0.01 * gauss)
            }
        });
        table.set(Bin::from_index(index), noisy);
    }
    Measured::new(Arc::new(table), Interpolation::Trilinear)
}

fn reference(data: &Measured) -> Reference {
    Reference::measured(data, &TEST_GRID).expect("the test data are measured")
}

/// For the sharp lobes: 30 × 30 × 180 cells (3°, 3°, 2°), 27 × 27 × 180 = 131 220 pairs, so
/// that the cells' centres around the mirror direction pass through a peak a few tenths of a
/// degree wide.
const SHARP_GRID: Grid = Grid {
    theta: 30,
    phi: 180,
    cutoff_degrees: Grid::DEFAULT_CUTOFF_DEGREES,
};

/// `info` fitted to `reference` under `options`, every parameter free, from its defaults.
fn fit_from_defaults(info: &'static ModelInfo, reference: &Reference, options: &FitOptions) -> Fit {
    let defaults = info.defaults();
    fit(info, &defaults, &defaults, reference, options).unwrap()
}

/// Ngan's `E` written out directly from its definition, evaluating both BRDFs afresh.
fn ngan_error(model: &dyn Brdf, data: &dyn Brdf, reference: &Reference) -> f64 {
    let mut sum = 0.0f64;
    for pair in reference.pairs() {
        let (f, g) = (model.f(pair.l, pair.v), data.f(pair.l, pair.v));
        let weight = pair.sin_i as f64 * pair.sin_o as f64 * pair.cell as f64;
        for k in 0..3 {
            sum += ((f[k] as f64 - g[k] as f64) * pair.cos_i as f64).powi(2) * weight;
        }
    }
    sum.sqrt()
}

/// Fits `truth`'s model to its noisy table from the defaults and checks every free parameter
/// (within 2 %) and the reported error. Returns the fitted error and the error of the truth.
fn recovers(truth: ParamValues, fixed: &[&str]) -> (f64, f64) {
    let data = noisy_measurement(&truth);
    recovers_from(&data, &reference(&data), truth, fixed, &[], 0.02)
}

/// Fits `truth`'s model to `reference` (sampled from `data`) from the defaults and checks every
/// free parameter within `tolerance` (relative) and the reported error.
fn recovers_from(
    data: &dyn Brdf,
    reference: &Reference,
    truth: ParamValues,
    fixed: &[&str],
    ties: &[Tie],
    tolerance: f32,
) -> (f64, f64) {
    let info = lookup(truth.model_id()).unwrap();
    let mut base = info.defaults();
    for name in fixed {
        base.set(name, truth.get(name).unwrap()).unwrap();
    }
    let options = FitOptions {
        fixed: fixed.iter().map(|s| s.to_string()).collect(),
        ties: ties.to_vec(),
        ..FitOptions::default()
    };
    let found = fit(info, &base, &base, reference, &options).unwrap();
    let fitted = info.instantiate(&found.values).unwrap();
    let recomputed = ngan_error(fitted.as_ref(), data, reference);
    assert!(
        (recomputed - found.error).abs() <= 1e-5 * recomputed,
        "{}: reported {} but the values give {recomputed}",
        info.id,
        found.error
    );
    let truth_error = ngan_error(info.instantiate(&truth).unwrap().as_ref(), data, reference);
    let mut worst = (0.0f32, "");
    for (spec, (&want, &got)) in info
        .params
        .iter()
        .zip(truth.values().iter().zip(found.values.values()))
    {
        let pairs: Vec<(f32, f32)> = match (want, got) {
            (ParamValue::Float(a), ParamValue::Float(b)) => vec![(a, b)],
            (ParamValue::Colour(a), ParamValue::Colour(b)) => a.into_iter().zip(b).collect(),
            _ => continue,
        };
        for (a, b) in pairs {
            if (a - b).abs() > worst.0 * a.abs() {
                worst = ((a - b).abs() / a.abs(), spec.name);
            }
            assert!(
                (a - b).abs() <= tolerance * a.abs(),
                "{}: {} = {b}, truth {a} (fitted {}, truth {truth_error})",
                info.id,
                spec.name,
                found.error
            );
        }
    }
    eprintln!(
        "{}: E_ngan {:.4e} (truth {truth_error:.4e}), worst {} {:.2} % off, {} iterations, {} evaluations, {:.2} s, start {}, {}",
        info.id,
        found.error,
        worst.1,
        100.0 * worst.0,
        found.iterations,
        found.evaluations,
        found.seconds,
        found.best_start,
        found.termination
    );
    (found.error, truth_error)
}

#[test]
fn recovers_ggx() {
    recovers(
        values(
            "ggx",
            &[("alpha", "0.2"), ("diffuse", "0.1"), ("specular", "0.7")],
        ),
        &[],
    );
}

#[test]
fn recovers_ward() {
    recovers(
        values(
            "ward",
            &[("alpha", "0.15"), ("diffuse", "0.1"), ("specular", "0.7")],
        ),
        &[],
    );
}

#[test]
fn recovers_cook_torrance() {
    recovers(
        values(
            "cook_torrance",
            &[
                ("roughness", "0.3"),
                ("diffuse", "0.15"),
                ("specular", "0.7"),
            ],
        ),
        &[],
    );
}

#[test]
fn recovers_ashikhmin_shirley() {
    // The MERL grid is isotropic, so the truth is too (nu = nv).
    recovers(
        values(
            "ashikhmin_shirley",
            &[
                ("nu", "200"),
                ("nv", "200"),
                ("diffuse", "0.3"),
                ("specular", "0.05"),
            ],
        ),
        &[],
    );
}

#[test]
fn recovers_blinn_and_reports_f416_beside_it() {
    let truth = values(
        "blinn",
        &[("n", "120"), ("diffuse", "0.1"), ("specular", "0.7")],
    );
    let (blinn_error, _) = recovers(truth.clone(), &[]);
    let data = noisy_measurement(&truth);
    let reference = reference(&data);
    let info = lookup("f416").unwrap();
    let found = fit_from_defaults(info, &reference, &FitOptions::default());
    let model = info.instantiate(&found.values).unwrap();
    let recomputed = ngan_error(model.as_ref(), &data, &reference);
    assert!((recomputed - found.error).abs() <= 1e-5 * recomputed);
    eprintln!(
        "Blinn n = 120 data: E_ngan blinn {blinn_error:.4e}, f416 {:.4e} at n = {}",
        found.error,
        found.values.float("n")
    );
    assert!(
        found.error >= 0.99 * blinn_error,
        "the true model fits best"
    );
    assert!(
        found.error < 10.0 * blinn_error,
        "f416 stays close to Blinn"
    );
}

#[test]
fn every_metric_is_zero_for_the_data_itself_and_grows_with_the_error() {
    let truth = values("blinn", &[("diffuse", "0.2"), ("specular", "0.5")]);
    let model = lookup("blinn").unwrap().instantiate(&truth).unwrap();
    let reference = Reference::sample(model.as_ref(), &|_, _| true, &TEST_GRID);
    let exact = reference.errors(model.as_ref());
    assert!(exact.0.iter().all(|&e| e == 0.0), "{exact:?}");
    let mut off = truth.clone();
    off.set_text("diffuse", "0.22").unwrap();
    let off = lookup("blinn").unwrap().instantiate(&off).unwrap();
    let errors = reference.errors(off.as_ref());
    // Diffuse off by 0.02: f − g = 0.02/π everywhere, so Ngan's E² = 3 (0.02/π)² ∫∫ cos²θi
    // sinθi sinθo = 3 (0.02/π)² · (1 − cos³θm)/3 · (1 − cos θm) · 2π, θm the grid's edge.
    // The 21 cells below the cut-off end at 21 · 3.75° = 78.75°.
    let c = 78.75f64.to_radians().cos();
    let expected = (3.0 * (0.02 / std::f64::consts::PI).powi(2) * (1.0 - c.powi(3)) / 3.0
        * (1.0 - c)
        * std::f64::consts::TAU)
        .sqrt();
    let ngan = errors.get(Metric::Ngan);
    assert!(
        (ngan - expected).abs() < 0.02 * expected,
        "{ngan} vs {expected}"
    );
    assert!(errors.0.iter().all(|&e| e > 0.0), "{errors:?}");
    // The relative error: 0.02/π over f = 0.2/π + lobe, at most 10 %.
    let relative = errors.get(Metric::Relative);
    assert!(relative > 0.0 && relative < 0.1, "{relative}");
}

/// A start that reaches `max_iterations` stops there, says so, and keeps values whose error is
/// the reported one (recomputed here) and no worse than the start's.
#[test]
fn the_iteration_limit_stops_a_fit_at_its_last_accepted_values() {
    let truth = values("ggx", &[("alpha", "0.2"), ("diffuse", "0.1")]);
    let data = noisy_measurement(&truth);
    let reference = reference(&data);
    let info = lookup("ggx").unwrap();
    let start = info.defaults();
    let start_error = ngan_error(
        info.instantiate(&start).unwrap().as_ref(),
        &data,
        &reference,
    );
    let options = FitOptions {
        start_fractions: Vec::new(),
        max_iterations: 2,
        ..FitOptions::default()
    };
    let found = fit_from_defaults(info, &reference, &options);
    assert_eq!(found.iterations, 2);
    assert_eq!(found.termination, "stopped at the iteration limit");
    let model = info.instantiate(&found.values).unwrap();
    let recomputed = ngan_error(model.as_ref(), &data, &reference);
    assert!((recomputed - found.error).abs() <= 1e-5 * recomputed);
    assert!(
        found.error < start_error,
        "{} vs {start_error}",
        found.error
    );
    // Unlimited, the same start converges further.
    let full = fit_from_defaults(
        info,
        &reference,
        &FitOptions {
            start_fractions: Vec::new(),
            ..FitOptions::default()
        },
    );
    assert!(full.iterations > 2 && full.error <= found.error);
}

/// A lobe model fitted to a table with no lobe (Lambert, without noise) stops as exact once its
/// error is below [`crate::fit::EXACT_FRACTION`] of the data's own, long before the iteration
/// limit, and its error then is that small when recomputed from the definition.
#[test]
fn a_model_that_matches_the_data_exactly_stops_as_exact() {
    let truth = values("lambert", &[("diffuse", "0.5,0.4,0.3")]);
    let lambert = lookup("lambert").unwrap().instantiate(&truth).unwrap();
    let data = Measured::new(
        Arc::new(tabulate(lambert.as_ref())),
        Interpolation::Trilinear,
    );
    let reference = reference(&data);
    let info = lookup("blinn").unwrap();
    let options = FitOptions {
        start_fractions: Vec::new(),
        ..FitOptions::default()
    };
    let found = fit_from_defaults(info, &reference, &options);
    assert_eq!(found.termination, crate::fit::EXACT);
    assert!(
        found.iterations < options.max_iterations / 2,
        "{} iterations",
        found.iterations
    );
    let zero = values("lambert", &[("diffuse", "0")]);
    let zero = lookup("lambert").unwrap().instantiate(&zero).unwrap();
    let own = ngan_error(zero.as_ref(), &data, &reference);
    let model = info.instantiate(&found.values).unwrap();
    let recomputed = ngan_error(model.as_ref(), &data, &reference);
    assert!(
        recomputed <= 2.0 * crate::fit::EXACT_FRACTION * own,
        "E {recomputed} against the data's {own}"
    );
}

/// The same fit twice gives the same numbers, bit for bit: the parallel sums are added in the
/// grid's order, whatever the scheduling.
#[test]
fn a_fit_is_reproducible() {
    let truth = values("ward", &[("alpha", "0.15"), ("diffuse", "0.1")]);
    let data = noisy_measurement(&truth);
    let reference = reference(&data);
    let info = lookup("ward").unwrap();
    let run = || {
        let found = fit_from_defaults(info, &reference, &FitOptions::default());
        let errors = found.errors(&reference);
        (format!("{:?}", found.values), found.error.to_bits(), errors)
    };
    let first = run();
    for _ in 0..2 {
        assert_eq!(run(), first);
    }
}

/// The peak `f(L = V = N)` of `values`' model, sr⁻¹ (mean of the channels).
fn peak(values: &ParamValues) -> f32 {
    let model = lookup(values.model_id())
        .unwrap()
        .instantiate(values)
        .unwrap();
    let f = model.f(brdfx_core::glam::Vec3::Z, brdfx_core::glam::Vec3::Z);
    (f.x + f.y + f.z) / 3.0
}

/// A sharp material, far outside the sliders' ranges (`α ≥ 0.01`, `specular ≤ 1`, `n ≤ 10⁴`),
/// fitted within the admissible ranges (issue 23): from the analytic model itself on
/// [`SHARP_GRID`], and from its noisy MERL table at the table's own bins ([`Bins::DEFAULT`]),
/// every parameter within 2 %.
fn recovers_sharp(truth: ParamValues, fixed: &[&str]) {
    let model = lookup(truth.model_id())
        .unwrap()
        .instantiate(&truth)
        .unwrap();
    let exact = Reference::sample(model.as_ref(), &|_, _| true, &SHARP_GRID);
    recovers_from(model.as_ref(), &exact, truth.clone(), fixed, &[], 0.02);
    let data = noisy_measurement(&truth);
    let tabulated = Reference::bins(data.table(), &Bins::DEFAULT).unwrap();
    // Each point reads the bin it falls in (`bins`' tests), as the reference lookup does.
    let in_the_bin = Measured::new(Arc::clone(data.table()), Interpolation::Nearest);
    recovers_from(&in_the_bin, &tabulated, truth, fixed, &[], 0.02);
}

#[test]
fn recovers_a_sharp_ggx() {
    let truth = values(
        "ggx",
        &[
            ("alpha", "0.004"),
            ("ior", "4"),
            ("diffuse", "0.1"),
            ("specular", "0.9"),
        ],
    );
    assert!(peak(&truth) > 1000.0, "{}", peak(&truth));
    recovers_sharp(truth, &["ior"]);
}

#[test]
fn recovers_a_sharp_f416() {
    let truth = values(
        "f416",
        &[("n", "20000"), ("diffuse", "0.1"), ("specular", "500")],
    );
    recovers_sharp(truth, &[]);
}

#[test]
fn recovers_a_sharp_ward() {
    let truth = values(
        "ward",
        &[("alpha", "0.005"), ("diffuse", "0.1"), ("specular", "0.7")],
    );
    recovers_sharp(truth, &[]);
}

#[test]
fn tied_ashikhmin_shirley_recovers_an_isotropic_one() {
    let truth = values(
        "ashikhmin_shirley",
        &[
            ("nu", "300"),
            ("nv", "300"),
            ("diffuse", "0.3"),
            ("specular", "0.05"),
        ],
    );
    let data = noisy_measurement(&truth);
    let tie = Tie("nu".to_string(), "nv".to_string());
    recovers_from(&data, &reference(&data), truth, &[], &[tie], 0.02);
}

/// Isotropic data, GGX's long-tailed lobe (α 0.15), fitted by [`fit_isotropic`]: Ashikhmin–
/// Shirley stays isotropic, and fits better than Blinn and Ward but not as well as
/// Cook–Torrance (E 5.4·10⁻² against 1.6·10⁻²; 3.9·10⁻² against 7.6·10⁻³ at α 0.3): issue 23's
/// "at least as well as Cook–Torrance" does not hold for these lobes (docs/fitting.md).
#[test]
fn isotropic_ashikhmin_shirley_on_ggx_data() {
    let truth = values(
        "ggx",
        &[("alpha", "0.15"), ("diffuse", "0.2"), ("specular", "0.7")],
    );
    let data = noisy_measurement(&truth);
    let reference = reference(&data);
    let fitted = |id: &str| {
        let info = lookup(id).unwrap();
        let defaults = info.defaults();
        fit_isotropic(
            info,
            &defaults,
            &defaults,
            &reference,
            &FitOptions::default(),
        )
        .unwrap()
    };
    let shirley = fitted("ashikhmin_shirley");
    let errors = ["cook_torrance", "blinn", "ward"].map(|id| fitted(id).error);
    eprintln!(
        "GGX α 0.15 data: E_ngan ashikhmin_shirley {:.4e} ({}; untied {:.4e}), cook_torrance, blinn, ward {errors:.4?}",
        shirley.error,
        crate::report::set_line(&shirley.values),
        shirley.untied.as_ref().unwrap().0,
    );
    assert_eq!(shirley.values.float("nu"), shirley.values.float("nv"));
    assert!(shirley.at_bounds.is_empty(), "{:?}", shirley.at_bounds);
    assert!(shirley.error < errors[1] && shirley.error < errors[2]);
    assert!(
        shirley.error < 5.0 * errors[0],
        "{} vs {}",
        shirley.error,
        errors[0]
    );
    assert!(shirley.untied.unwrap().0 <= shirley.error);
}

/// Ashikhmin–Shirley's diffuse term is `Rd (1 − Rs)…`: with a strong Fresnel (GGX data with
/// `F0 = 0.36`, `ior 4`) and a bright diffuse (0.7), `Rd` needs more than 1 and ends at its
/// bound, and the error grows by half, where Cook–Torrance's does not change.
#[test]
fn ashikhmin_shirleys_coupled_diffuse_binds_on_bright_materials() {
    let fits = ["0.2", "0.7"].map(|diffuse| {
        let truth = values(
            "ggx",
            &[
                ("alpha", "0.15"),
                ("diffuse", diffuse),
                ("ior", "4"),
                ("specular", "1"),
            ],
        );
        let data = noisy_measurement(&truth);
        let reference = reference(&data);
        ["ashikhmin_shirley", "cook_torrance"].map(|id| {
            let info = lookup(id).unwrap();
            let defaults = info.defaults();
            fit_isotropic(
                info,
                &defaults,
                &defaults,
                &reference,
                &FitOptions::default(),
            )
            .unwrap()
        })
    });
    let [[dull_shirley, dull_cook], [bright_shirley, bright_cook]] = &fits;
    eprintln!(
        "diffuse 0.2: AS {:.4e}, CT {:.4e}; diffuse 0.7: AS {:.4e} ({}), CT {:.4e}",
        dull_shirley.error,
        dull_cook.error,
        bright_shirley.error,
        crate::report::set_line(&bright_shirley.values),
        bright_cook.error
    );
    assert!(dull_shirley.at_bounds.is_empty());
    let names: Vec<&str> = bright_shirley
        .at_bounds
        .iter()
        .map(|b| b.name.as_str())
        .collect();
    assert_eq!(names, ["diffuse.r", "diffuse.g", "diffuse.b"]);
    assert!(bright_shirley.error > 1.3 * dull_shirley.error);
    assert!((bright_cook.error / dull_cook.error - 1.0).abs() < 0.05);
}
