//! [`Measured`]'s importance sampler on tables made from analytic models: the χ² test of
//! `sample` against `pdf`, their agreement, edge cases, and the variance it saves over cosine
//! sampling.

use super::grid::BIN_COUNT;
use super::merl::MerlTable;
use super::tests::blinn_file;
use super::{Interpolation, Measured, SAMPLER_RESOLUTION, tabulate};
use crate::geometry::direction_from_spherical;
use crate::model::Brdf;
use crate::models;
use crate::sampling::chi2::{Chi2Config, chi2_test_brdf, sidak_significance};
use crate::sampling::mixture::mean;
use crate::sampling::random::uniform_pair;
use crate::sampling::{cosine_hemisphere, cosine_hemisphere_pdf};
use glam::Vec3;
use std::sync::{Arc, OnceLock};

/// The shared Blinn fixture of `tests` (n = 120, diffuse 0.2,0.3,0.4, specular 0.6: a sharp
/// coloured lobe), its sampler built once for every test here.
fn shiny() -> &'static Measured {
    static MEASURED: OnceLock<Measured> = OnceLock::new();
    MEASURED.get_or_init(|| Measured::new(blinn_file().0.clone(), Interpolation::Trilinear))
}

/// GGX α = 0.5 with diffuse 0.3, tabulated: a broad lobe over a diffuse base.
fn rough() -> &'static Measured {
    static MEASURED: OnceLock<Measured> = OnceLock::new();
    MEASURED.get_or_init(|| {
        let info = models::lookup("ggx").unwrap();
        let mut values = info.defaults();
        values.set_text("alpha", "0.5").unwrap();
        values.set_text("diffuse", "0.3").unwrap();
        let table = tabulate(info.instantiate(&values).unwrap().as_ref());
        Measured::new(Arc::new(table), Interpolation::Trilinear)
    })
}

fn materials() -> [(&'static str, &'static Measured); 2] {
    [("blinn n=120", shiny()), ("ggx α=0.5 + diffuse", rough())]
}

/// Normal, oblique and grazing views, off the table's azimuth.
const VIEW_THETA_DEGREES: [f32; 5] = [0.0, 30.0, 60.0, 80.0, 87.0];

fn view(theta_degrees: f32) -> Vec3 {
    direction_from_spherical(theta_degrees.to_radians(), 0.4)
}

/// The χ² test for both tables × every view, Šidák-corrected at α = 1 % as the models' tests
/// are, with the tabulated configuration (plain 48 × 48 quadrature of the stepwise density);
/// the density must integrate to the fraction of draws that return a direction.
#[test]
fn measured_sampler_passes_the_chi2_test() {
    let cfg = Chi2Config::TABULATED;
    let tests = materials().len() * VIEW_THETA_DEGREES.len();
    let significance = sidak_significance(0.01, tests);
    let mut failures = Vec::new();
    for (label, model) in materials() {
        for theta in VIEW_THETA_DEGREES {
            let outcome = chi2_test_brdf(&cfg, model, view(theta));
            if !outcome.accepts(significance, cfg.samples, 6e-3) {
                failures.push(format!("{label} θv={theta}: {outcome:?}"));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {tests} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The rows sampler (draw by draw, as the columns') gives the columns' samples bit for bit, and
/// the rows density the columns' densities.
#[test]
fn rows_and_columns_samplers_agree_bit_for_bit() {
    let draws: Vec<(Vec3, [f32; 2])> = [0.0, 45.0, 89.9]
        .into_iter()
        .map(view)
        .chain([Vec3::ZERO, -Vec3::Z])
        .flat_map(|v| (0..64).map(move |k| (v, uniform_pair(3, 0, k, 0))))
        .collect();
    for (label, model) in materials() {
        crate::models::sampling_tests::assert_rows_equal_columns(label, model, &draws);
        let pairs: Vec<(Vec3, Vec3)> = draws
            .iter()
            .filter_map(|&(v, u)| Some((model.sample(v, u)?.l, v)))
            .chain(draws.iter().map(|&(v, _)| (Vec3::new(0.3, -0.2, 0.9), v)))
            .collect();
        crate::models::sampling_tests::assert_pdf_rows_equal_columns(label, model, &pairs);
    }
}

/// `sample`'s pdf is `pdf(v, l)` at the returned direction, its weight `f cos θ_L / pdf`, finite
/// and non-negative, for views up to grazing and `u` over a grid that includes 0 and 1. Every
/// draw returns a direction except `u₁ = 0`, which the table maps to the pole `θ_L = 0`, where
/// the density in solid angle is undefined (`None`, a draw of probability zero).
#[test]
fn sample_agrees_with_pdf_and_weights_are_finite() {
    let steps = [0.0, 1e-7, 0.25, 0.5, 0.75, 1.0 - 1e-7, 1.0];
    for (label, model) in materials() {
        for theta in [0.0, 1e-3, 45.0, 80.0, 89.9] {
            for phi in [0.0, 2.5, -1.0] {
                let v = direction_from_spherical(f32::to_radians(theta), phi);
                for u0 in steps {
                    for u1 in steps {
                        let Some(s) = model.sample(v, [u0, u1]) else {
                            assert_eq!(u1, 0.0, "{label} θv={theta} u=({u0}, {u1}): no draw");
                            continue;
                        };
                        let p = model.pdf(v, s.l);
                        assert!(
                            (s.pdf - p).abs() <= 1e-6 * p,
                            "{label} θv={theta} u=({u0}, {u1}): {} vs {p}",
                            s.pdf
                        );
                        assert!(s.l.z > 0.0 && (s.l.length() - 1.0).abs() < 1e-5);
                        assert!(s.weight.is_finite() && s.weight.min_element() >= 0.0);
                        let want = model.f(s.l, v) * s.l.z / s.pdf;
                        assert!(
                            (s.weight - want).abs().max_element() <= 1e-5 * want.max_element(),
                            "{label}: {} vs {want}",
                            s.weight
                        );
                    }
                }
            }
        }
        let v = view(30.0);
        assert_eq!(
            model.sample(v, [f32::NAN, 0.5]),
            model.sample(v, [0.0, 0.5])
        );
        assert_eq!(model.sample(v, [2.0, 0.5]), model.sample(v, [1.0, 0.5]));
        assert!(model.sample(v, [0.0, 0.5]).is_some());
        let grazing = Vec3::new(3.0, -4.0, 0.001);
        let s = model
            .sample(grazing, [0.5, 0.5])
            .expect("a long view is normalised");
        assert!(s.pdf.is_finite() && s.weight.is_finite(), "{label}: {s:?}");
        // Too short to normalise in f32: refused, not NaN.
        assert!(
            model
                .sample(Vec3::new(0.0, 0.0, 1e-30), [0.5, 0.5])
                .is_none()
        );
        assert!(model.sample(Vec3::splat(f32::NAN), [0.5, 0.5]).is_none());
        assert!(model.sample(-Vec3::Z, [0.5, 0.5]).is_none());
        assert_eq!(model.pdf(v, -Vec3::Z), 0.0);
        assert_eq!(model.pdf(v, Vec3::ZERO), 0.0);
    }
}

/// Tables that reflect nothing (all zero, or all unmeasured) have no sampler: `sample` gives
/// `None` and `pdf` zero, without building a table and without NaN.
#[test]
fn a_table_that_reflects_nothing_has_no_sampler() {
    for fill in [0.0, -1.0] {
        let table = MerlTable::new(vec![[fill; 3]; BIN_COUNT]).unwrap();
        let model = Measured::new(Arc::new(table), Interpolation::Trilinear);
        assert!(model.sampler().is_none());
        for theta in [0.0, 45.0, 89.0] {
            let v = view(theta);
            for u in [[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]] {
                assert!(model.sample(v, u).is_none(), "fill {fill} θv={theta} {u:?}");
            }
            assert_eq!(model.pdf(v, Vec3::Z), 0.0);
            assert_eq!(model.f(Vec3::Z, v), Vec3::ZERO);
        }
    }
}

/// Clones share the sampler (built once); a new `Measured` over the same table starts its own.
#[test]
fn clones_share_the_sampler() {
    let model = shiny();
    let clone = model.clone();
    let (a, b) = (model.sampler().unwrap(), clone.sampler().unwrap());
    assert!(std::ptr::eq(a, b));
    assert_eq!(a.resolution(), SAMPLER_RESOLUTION);
    let fresh = Measured::new(model.table().clone(), model.interpolation());
    assert!(fresh.sampler.get().is_none(), "built before first use");
}

/// The point of the sampler: the directional-albedo estimator (the mean over RGB of
/// `f cos θ_L / pdf`) of the shiny table has far less variance with `Measured`'s sampler than with
/// cosine sampling, at equal sample counts and fixed seeds, and both estimate the same albedo
/// within their standard errors.
#[test]
fn importance_sampling_lowers_the_albedo_variance() {
    let model = shiny();
    let samples = 4000u32;
    // (mean, variance of one estimate) of `estimate(u)` over fixed uniform pairs.
    let moments = |seed: u32, estimate: &dyn Fn([f32; 2]) -> f32| {
        let (mut sum, mut sum_sq) = (0.0f64, 0.0f64);
        for k in 0..samples {
            let x = f64::from(estimate(uniform_pair(seed, 0, k, 0)));
            sum += x;
            sum_sq += x * x;
        }
        let n = f64::from(samples);
        let mean = sum / n;
        (mean, (sum_sq - sum * mean) / (n - 1.0))
    };
    for theta in [10.0, 45.0, 75.0] {
        let v = view(theta);
        let (brdf_mean, brdf_var) =
            moments(11, &|u| model.sample(v, u).map_or(0.0, |s| mean(s.weight)));
        let (cosine_mean, cosine_var) = moments(11, &|u| {
            let l = cosine_hemisphere(u);
            mean(model.f(l, v)) * l.z / cosine_hemisphere_pdf(l.z)
        });
        let ratio = cosine_var / brdf_var;
        eprintln!(
            "θv={theta}: albedo {brdf_mean:.5} (sampler) vs {cosine_mean:.5} (cosine), \
             variance ratio cosine/sampler {ratio:.1}"
        );
        assert!(ratio > 10.0, "θv={theta}: variance ratio {ratio}");
        let standard_error = ((brdf_var + cosine_var) / f64::from(samples)).sqrt();
        assert!(
            (brdf_mean - cosine_mean).abs() <= 5.0 * standard_error,
            "θv={theta}: {brdf_mean} vs {cosine_mean} ± {standard_error}"
        );
    }
}
