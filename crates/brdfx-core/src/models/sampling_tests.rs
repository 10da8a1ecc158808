//! Every registered model's sampler, checked by the χ² test ([`crate::sampling::chi2`]) for
//! several parameter sets and views, plus the properties `sample` and `pdf` must have.

use super::REGISTRY;
use super::sampling_cases::{SAMPLING_CASES, sampling_case, sampling_case_models};
use crate::columns::PairColumns;
use crate::geometry::direction_from_spherical;
use crate::model::Brdf;
use crate::sampling::Sample;
use crate::sampling::chi2::{
    Chi2Config, chi2_test_brdf, chi2_test_brdf_columns, sidak_significance,
};
use crate::sampling::columns::{DrawColumns, DrawRows, SampleColumns, SampleRows};
use crate::sampling::random::uniform_pair;
use glam::Vec3;
use proptest::prelude::*;

/// View directions: normal, oblique and grazing (85°), off the tangent's azimuth.
const VIEW_THETA_DEGREES: [f32; 4] = [0.0, 30.0, 60.0, 85.0];

fn view(theta_degrees: f32) -> Vec3 {
    direction_from_spherical(theta_degrees.to_radians(), 0.4)
}

/// The χ² configuration for a model: the tabulated sampler's piecewise-constant density needs
/// the fine plain quadrature.
fn config_for(label: &str) -> Chi2Config {
    if label.starts_with("beard_maxwell") {
        Chi2Config::TABULATED
    } else {
        Chi2Config::DEFAULT
    }
}

#[test]
fn every_registered_model_has_sampling_cases() {
    for info in REGISTRY {
        assert!(
            SAMPLING_CASES.iter().any(|(id, _)| *id == info.id),
            "{} has no χ² case",
            info.id
        );
    }
}

/// The χ² test for every model × parameter set × view, Šidák-corrected at α = 1 %, of both
/// `Brdf::sample` and `Brdf::sample_columns` (the same draws: a test of the columns' density,
/// beside the draw-by-draw comparison below); the density's integral must match the fraction of
/// draws that return a direction.
#[test]
fn every_sampler_passes_the_chi2_test() {
    let models = sampling_case_models();
    let tests = 2 * models.len() * VIEW_THETA_DEGREES.len();
    let significance = sidak_significance(0.01, tests);
    let mut failures = Vec::new();
    for (label, model) in &models {
        let cfg = config_for(label);
        for theta in VIEW_THETA_DEGREES {
            // Quadrature error: the plain rule on a tabulated density's steps is less exact.
            let quadrature_error = if cfg == Chi2Config::TABULATED {
                6e-3
            } else {
                3e-3
            };
            let paths = [
                ("sample", chi2_test_brdf(&cfg, model.as_ref(), view(theta))),
                (
                    "sample_columns",
                    chi2_test_brdf_columns(&cfg, model.as_ref(), view(theta)),
                ),
            ];
            for (path, outcome) in paths {
                if !outcome.accepts(significance, cfg.samples, quadrature_error) {
                    failures.push(format!("{label} θv={theta} ({path}): {outcome:?}"));
                }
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

/// A sampler that draws with `u₀²` instead of `u₀` but claims the model's density: the test
/// harness must catch it.
#[derive(Debug)]
struct Skewed(Box<dyn Brdf>);

impl Brdf for Skewed {
    #[inline]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        self.0.eval_local(l, v)
    }

    fn sample_local(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        self.0.sample_local(v, [u[0] * u[0], u[1]])
    }

    fn pdf_local(&self, v: Vec3, l: Vec3) -> f32 {
        self.0.pdf_local(v, l)
    }

    fn sample_columns(
        &self,
        draws: &crate::sampling::columns::DrawColumns,
        out: &mut crate::sampling::columns::SampleColumns,
    ) {
        crate::sampling::columns::sample_by_draws(self, draws, out);
    }

    /// Draw by draw, as `sample_columns`.
    fn sample_rows(
        &self,
        draws: crate::sampling::columns::DrawRows<'_>,
        out: crate::sampling::columns::SampleRows<'_>,
        _scratch: &mut crate::sampling::columns::SampleColumns,
    ) {
        crate::sampling::columns::sample_rows_by_draws(self, draws, out);
    }
}

#[test]
fn a_skewed_sampler_fails_the_chi2_test() {
    let cases: [(&str, &[(&str, &str)]); 5] = [
        ("lambert", &[]),
        ("f416", &[("n", "8")]),
        ("ggx", &[("alpha", "0.5")]),
        ("ward_aniso", &[]),
        ("beard_maxwell", &[]),
    ];
    let significance = sidak_significance(0.01, cases.len() * 2);
    for (id, set) in cases {
        let skewed = Skewed(sampling_case(id, set));
        for theta in [0.0, 60.0] {
            let outcome = chi2_test_brdf(&config_for(id), &skewed, view(theta));
            assert!(
                !outcome.passes(significance),
                "{id} θv={theta}: the skewed sampler passed: {outcome:?}"
            );
        }
    }
}

/// `Brdf::sample_columns` agrees with `Brdf::sample` draw by draw, for every model and
/// parameter set, at the χ² test's views and the edge views, over 4096 uniform pairs and the
/// corners of the square: both give no sample, or both give one with the same direction (within
/// `10⁻⁴` per component: GGX's far tail at `α = 0.03` moves `2·10⁻⁵` with the azimuth's last ulp), density and weight (within `10⁻³` of the larger, or `10⁻⁶`, where
/// `L` and `V` are both at least 0.05 above the horizon; within 5 % nearer it, where reflecting
/// about the half vector magnifies a few ulp in `L.z` into the density; within 20 % where `L`
/// is within 0.01 of `−V` (back-scattered at grazing view: the half vector is the normalised
/// `L + V`, a difference of nearly equal numbers, and one ulp of `L` moves the density by up to
/// 12 % there: Beckmann's half vectors of Ward and Cook-Torrance at `α = 0.05`). A draw within `10⁻⁴`
/// of the horizon may be kept by one and refused by the other (rounding of `L.z` there), and so
/// may a draw on the edge of its lobe's support, density below `10⁻¹²` sr⁻¹ (`f_4` at
/// `n = 500` and `u = (1, 1)`: the lobe `(1 − x/4)⁴` is `10⁻²⁵` one ulp of the azimuth inside
/// its end and zero outside, and the loops' azimuth, in turns, is libm's `2πu` less its
/// rounding); at most 0.1 % of the draws are either. Edge draws kept by both need only agree
/// in direction.
#[test]
fn columns_and_scalar_samplers_agree_draw_by_draw() {
    let draws = draws_at_every_view();
    let close =
        |a: f32, b: f32, relative: f32| (a - b).abs() <= relative * a.abs().max(b.abs()) + 1e-6;
    let on_edge = |s: &Sample| s.pdf < 1e-12;
    let mut failures = Vec::new();
    for (label, model) in sampling_case_models() {
        let mut out = SampleColumns::zeros(draws.len());
        model.sample_columns(&DrawColumns::from_draws(&draws), &mut out);
        let mut horizon = 0;
        for (i, &(v, u)) in draws.iter().enumerate() {
            let (want, got) = (model.sample(v, u), out.get(i));
            let agree = match (want, got) {
                (None, None) => true,
                (Some(w), Some(g)) if on_edge(&w) || on_edge(&g) => {
                    (w.l - g.l).abs().max_element() <= 1e-4
                }
                (Some(w), Some(g)) => {
                    let grazing = w.l.z.min(v.normalize().z) < 0.05;
                    let cancelling = (w.l + v.normalize()).length() < 0.01;
                    let relative = if cancelling {
                        0.2
                    } else if grazing {
                        0.05
                    } else {
                        1e-3
                    };
                    (w.l - g.l).abs().max_element() <= 1e-4
                        && close(w.pdf, g.pdf, relative)
                        && (0..3).all(|k| close(w.weight[k], g.weight[k], relative))
                }
                (Some(s), None) | (None, Some(s)) => {
                    horizon += 1;
                    s.l.z < 1e-4 || on_edge(&s)
                }
            };
            if !agree {
                failures.push(format!("{label} v={v} u={u:?}: {want:?} vs {got:?}"));
            }
        }
        assert!(
            horizon * 1000 <= draws.len(),
            "{label}: {horizon} draws kept by one only"
        );
    }
    assert!(
        failures.is_empty(),
        "{} disagreements:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
}

/// 4096 uniform pairs, the corners of the square and out-of-range numbers, at each of the χ²
/// test's views, the edge views and refused ones (zero, below the horizon, NaN).
fn draws_at_every_view() -> Vec<(Vec3, [f32; 2])> {
    let mut us: Vec<[f32; 2]> = (0..4096).map(|k| uniform_pair(9, 0, k, 0)).collect();
    us.extend([
        [0.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [1.0, 0.0],
        [0.5, 0.5],
        [f32::NAN, 2.0],
    ]);
    VIEW_THETA_DEGREES
        .iter()
        .map(|&t| view(t))
        .chain(edge_views())
        .chain([Vec3::ZERO, -Vec3::Z, Vec3::splat(f32::NAN)])
        .flat_map(|v| us.iter().map(move |&u| (v, u)))
        .collect()
}

/// `Brdf::sample_rows` gives `Brdf::sample_columns`' samples bit for bit for every model and
/// parameter set, at every view of the draw-by-draw test.
#[test]
fn rows_and_columns_samplers_agree_bit_for_bit() {
    let draws = draws_at_every_view();
    for (label, model) in sampling_case_models() {
        assert_rows_equal_columns(&label, &*model, &draws);
    }
}

/// `Brdf::pdf_rows` of `pairs` (`(l, v)`) equals `Brdf::pdf_columns` bit for bit, and leaves
/// the output beyond the pairs alone.
pub(crate) fn assert_pdf_rows_equal_columns(label: &str, model: &dyn Brdf, pairs: &[(Vec3, Vec3)]) {
    let mut want = vec![f32::NAN; pairs.len()];
    model.pdf_columns(&PairColumns::from_pairs(pairs), &mut want);
    let (l, v): (Vec<[f32; 3]>, Vec<[f32; 3]>) = pairs
        .iter()
        .map(|(l, v)| (l.to_array(), v.to_array()))
        .unzip();
    const UNTOUCHED: f32 = -7.0;
    let mut got = vec![UNTOUCHED; pairs.len() + 2];
    model.pdf_rows(&l, &v, &mut got);
    for (i, (&want, &got)) in want.iter().zip(&got).enumerate() {
        assert!(
            want.to_bits() == got.to_bits(),
            "{label} pair {i} {:?}: rows {got}, columns {want}",
            pairs[i]
        );
    }
    assert!(
        got[pairs.len()..].iter().all(|&x| x == UNTOUCHED),
        "{label}"
    );
}

/// `model.sample_rows(draws)` gives `model.sample_columns(draws)` bit for bit, with scratch
/// columns of another length holding NaN beforehand, and leaves the output rows beyond the
/// draws alone.
pub(crate) fn assert_rows_equal_columns(label: &str, model: &dyn Brdf, draws: &[(Vec3, [f32; 2])]) {
    let n = draws.len();
    let mut want = SampleColumns::zeros(n);
    model.sample_columns(&DrawColumns::from_draws(draws), &mut want);
    let v: Vec<[f32; 3]> = draws.iter().map(|(v, _)| v.to_array()).collect();
    let u: Vec<[f32; 2]> = draws.iter().map(|&(_, u)| u).collect();
    const UNTOUCHED: f32 = -7.0;
    let (mut l, mut pdf, mut weight) = (
        vec![[UNTOUCHED; 3]; n + 3],
        vec![UNTOUCHED; n + 2],
        vec![[UNTOUCHED; 3]; n + 1],
    );
    let mut scratch = SampleColumns::zeros(n + 17);
    let SampleColumns {
        pairs,
        pdf: scratch_pdf,
        weight: scratch_weight,
    } = &mut scratch;
    for column in [&mut pairs.l, &mut pairs.v, &mut scratch_weight.rgb]
        .into_iter()
        .flatten()
        .chain([scratch_pdf])
    {
        column.fill(f32::NAN);
    }
    let out = SampleRows {
        l: &mut l,
        pdf: &mut pdf,
        weight: &mut weight,
    };
    model.sample_rows(DrawRows { v: &v, u: &u }, out, &mut scratch);
    let bits = |x: &[f32]| x.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for i in 0..n {
        let want_l = want.pairs.l.each_ref().map(|c| c[i]);
        let want_weight = want.weight.rgb.each_ref().map(|c| c[i]);
        assert!(
            bits(&l[i]) == bits(&want_l)
                && pdf[i].to_bits() == want.pdf[i].to_bits()
                && bits(&weight[i]) == bits(&want_weight),
            "{label} draw {i} {:?}: rows {:?} {} {:?}, columns {want_l:?} {} {want_weight:?}",
            draws[i],
            l[i],
            pdf[i],
            weight[i],
            want.pdf[i],
        );
    }
    let mut untouched = l[n..]
        .iter()
        .flatten()
        .chain(&pdf[n..])
        .chain(weight[n..].iter().flatten());
    assert!(
        untouched.clone().count() == 14 && untouched.all(|&x| x == UNTOUCHED),
        "{label}"
    );
}

/// `Brdf::pdf_columns` agrees with `Brdf::pdf` pair by pair, for every model and parameter set,
/// at the χ² test's views, the edge views and refused ones, for the directions the scalar
/// sampler draws (4096 uniform pairs per view) and a grid over the whole sphere (below the
/// horizon and zero included): within `10⁻³` of the larger, or `10⁻⁶`, where `L` and `V` are
/// both at least 0.05 above the horizon, within 5 % nearer it (the draw-by-draw test's
/// tolerances, for the same reason); and `Brdf::pdf_rows` equals `pdf_columns` bit for bit.
#[test]
fn pdf_columns_agrees_with_pdf_pair_by_pair() {
    let views: Vec<Vec3> = VIEW_THETA_DEGREES
        .iter()
        .map(|&t| view(t))
        .chain(edge_views())
        .chain([Vec3::ZERO, -Vec3::Z, Vec3::splat(f32::NAN)])
        .collect();
    let grid: Vec<Vec3> = (0..24)
        .flat_map(|i| {
            (0..16).map(move |j| {
                let theta = (i as f32 + 0.5) / 24.0 * std::f32::consts::PI;
                direction_from_spherical(theta, j as f32 * 0.4)
            })
        })
        .chain([Vec3::ZERO, Vec3::splat(f32::NAN), Vec3::new(2.0, 0.0, 1e-7)])
        .collect();
    let close =
        |a: f32, b: f32, relative: f32| (a - b).abs() <= relative * a.abs().max(b.abs()) + 1e-6;
    let mut failures = Vec::new();
    for (label, model) in sampling_case_models() {
        let mut pairs = Vec::new();
        for &v in &views {
            let drawn = (0..4096).filter_map(|k| model.sample(v, uniform_pair(5, 0, k, 0)));
            pairs.extend(drawn.map(|s| (s.l, v)));
            pairs.extend(grid.iter().map(|&l| (l, v)));
        }
        assert_pdf_rows_equal_columns(&label, model.as_ref(), &pairs);
        let mut got = vec![f32::NAN; pairs.len()];
        model.pdf_columns(&PairColumns::from_pairs(&pairs), &mut got);
        for (&(l, v), &got) in pairs.iter().zip(&got) {
            let want = model.pdf(v, l);
            let grazing = l.normalize_or_zero().z.min(v.normalize_or_zero().z) < 0.05;
            let relative = if grazing { 0.05 } else { 1e-3 };
            if !(got >= 0.0 && close(want, got, relative)) {
                failures.push(format!("{label} v={v} l={l}: pdf {want} vs columns {got}"));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} disagreements:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
}

/// Views at and near the edges of the hemisphere, and unnormalised ones.
fn edge_views() -> [Vec3; 5] {
    [
        Vec3::Z,
        direction_from_spherical(89.99f32.to_radians(), 1.0),
        direction_from_spherical(1e-4, 2.0),
        Vec3::new(3.0, -4.0, 0.001),
        Vec3::new(0.0, 0.0, 1e-30),
    ]
}

#[test]
fn corners_of_the_unit_square_and_edge_views_give_no_nan() {
    let nan_free = |s: &Sample| {
        s.l.is_finite()
            && s.pdf.is_finite()
            && s.pdf > 0.0
            && s.weight.is_finite()
            && s.weight.min_element() >= 0.0
    };
    for (label, model) in sampling_case_models() {
        for v in edge_views() {
            for u in [
                [0.0, 0.0],
                [1.0, 1.0],
                [0.0, 1.0],
                [1.0, 0.0],
                [0.5, 0.5],
                [1.0, 0.5],
                [f32::NAN, 2.0],
            ] {
                if let Some(s) = model.sample(v, u) {
                    assert!(nan_free(&s), "{label} v={v} u={u:?}: {s:?}");
                    assert!(s.l.z > 0.0, "{label}: below the horizon");
                }
            }
            for l in [
                Vec3::Z,
                Vec3::new(1.0, 0.0, 1e-6),
                -Vec3::Z,
                Vec3::ZERO,
                Vec3::splat(f32::NAN),
            ] {
                let p = model.pdf(v, l);
                assert!(p.is_finite() && p >= 0.0, "{label} pdf({v}, {l}) = {p}");
            }
        }
        assert!(model.sample(Vec3::ZERO, [0.5, 0.5]).is_none());
        assert!(model.sample(-Vec3::Z, [0.5, 0.5]).is_none());
        assert!(model.sample(Vec3::splat(f32::NAN), [0.5, 0.5]).is_none());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// `sample`'s pdf equals `pdf(v, l)`, and weights are finite and non-negative, for every
    /// model, random views and random `u`.
    #[test]
    fn sample_pdf_equals_pdf_and_weights_are_finite(
        theta in 0.0f32..1.57, phi in -3.2f32..3.2, u0 in 0.0f32..=1.0, u1 in 0.0f32..=1.0,
    ) {
        let v = direction_from_spherical(theta, phi);
        for (label, model) in sampling_case_models() {
            if let Some(s) = model.sample(v, [u0, u1]) {
                let p = model.pdf(v, s.l);
                prop_assert!((s.pdf - p).abs() <= 1e-5 * p.max(s.pdf), "{label}: {} vs {p}", s.pdf);
                prop_assert!(s.weight.is_finite() && s.weight.min_element() >= 0.0, "{label}: {s:?}");
                let want = model.f(s.l, v) * s.l.z / s.pdf;
                prop_assert!((s.weight - want).abs().max_element() <= 1e-3 * want.max_element().max(1e-6), "{label}");
            }
        }
    }
}
