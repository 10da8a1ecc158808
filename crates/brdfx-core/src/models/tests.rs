//! Invariants every registered model must satisfy, checked for all of them at once.

use super::REGISTRY;
use super::parameter_sweep::sweep;
use crate::albedo::directional_albedo;
use crate::geometry::direction_from_spherical;
use crate::params::ParamValue;
use glam::Vec3;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// A direction from a (θ, φ) pair where θ may run past the horizon.
fn dir(theta: f32, phi: f32) -> Vec3 {
    direction_from_spherical(theta, phi)
}

#[test]
fn ids_are_unique_and_defaults_build() {
    let mut ids: Vec<&str> = REGISTRY.iter().map(|m| m.id).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), REGISTRY.len());
    for info in REGISTRY {
        assert!(!info.params.is_empty(), "{}", info.id);
        for spec in info.params {
            spec.validate(spec.default)
                .unwrap_or_else(|e| panic!("{}: {e}", info.id));
            assert!(
                spec.name
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_')
            );
        }
        info.default_model();
    }
}

/// `f` is finite, non-negative and zero below the horizon at one pair, for every model over
/// its parameter sweep.
fn finite_non_negative_at(l: Vec3, v: Vec3) -> Result<(), TestCaseError> {
    for info in REGISTRY {
        for (params, model) in sweep(info).models {
            let f = model.f(l, v);
            prop_assert!(
                f.is_finite() && f.min_element() >= 0.0,
                "{} {params:?}: {f}",
                info.id
            );
            if l.z <= 0.0 || v.z <= 0.0 {
                prop_assert_eq!(f, Vec3::ZERO, "{} below the horizon", info.id);
            }
        }
    }
    Ok(())
}

/// `f(L, V) = f(V, L)` at one pair for every model that claims reciprocity, over its sweep.
fn reciprocal_at(l: Vec3, v: Vec3) -> Result<(), TestCaseError> {
    for info in REGISTRY.iter().filter(|m| m.reciprocal) {
        for (params, model) in sweep(info).models {
            let (a, b) = (model.f(l, v), model.f(v, l));
            let tolerance = 1e-4 * a.max(b).max_element().max(1.0);
            prop_assert!(
                (a - b).abs().max_element() <= tolerance,
                "{} {params:?}: f(L,V) = {a}, f(V,L) = {b}",
                info.id
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn finite_non_negative_and_zero_below_the_horizon(
        tl in 0.0f32..std::f32::consts::PI, pl in -3.2f32..3.2, tv in 0.0f32..std::f32::consts::PI, pv in -3.2f32..3.2,
    ) {
        finite_non_negative_at(dir(tl, pl), dir(tv, pv))?;
    }

    #[test]
    fn reciprocal_where_claimed(
        tl in 0.01f32..1.56, pl in -3.2f32..3.2, tv in 0.01f32..1.56, pv in -3.2f32..3.2,
    ) {
        reciprocal_at(dir(tl, pl), dir(tv, pv))?;
    }
}

/// The pairs random draws almost never reach: `L = V` (θd = 0), mirror pairs (θh = 0), the
/// normal itself, in-plane pairs, and directions at and just above and below the horizon.
fn edge_pairs() -> Vec<(Vec3, Vec3)> {
    use std::f32::consts::{FRAC_PI_2, PI};
    let mut pairs = Vec::new();
    for theta in [
        0.0,
        1e-6,
        0.7,
        1.5,
        FRAC_PI_2 - 1e-6,
        FRAC_PI_2,
        FRAC_PI_2 + 1e-6,
    ] {
        for phi in [0.0, 0.3] {
            let l = dir(theta, phi);
            for tiny in [0.0, 1e-6] {
                pairs.push((l, dir(theta + tiny, phi)));
                pairs.push((l, dir(theta + tiny, phi + PI)));
                pairs.push((l, dir(0.5 * theta + tiny, phi)));
            }
            pairs.push((l, Vec3::Z));
        }
    }
    pairs
}

/// Finite and non-negative at every edge pair; reciprocal where `H` is well-conditioned. Where
/// `|L + V| < 10⁻³` (a mirror pair at the horizon) the f32 rounding of `L + V` (~6e-8) turns `H`
/// by more than 6e-5 rad, and a model that uses `V·H` where `L·H` is equal only in exact
/// arithmetic is not reciprocal there (Cook-Torrance at θ = π/2 − 10⁻⁶: 2.3e12 against 1.4e8).
#[test]
fn invariants_hold_at_the_ill_conditioned_edges() {
    for (l, v) in edge_pairs() {
        finite_non_negative_at(l, v).unwrap_or_else(|e| panic!("l={l} v={v}: {e}"));
        if l.z > 0.0 && v.z > 0.0 && (l + v).length() >= 1e-3 {
            reciprocal_at(l, v).unwrap_or_else(|e| panic!("l={l} v={v}: {e}"));
        }
    }
}

#[test]
fn degenerate_inputs_give_zero() {
    let nan = Vec3::splat(f32::NAN);
    for info in REGISTRY {
        let model = info.default_model();
        for (l, v) in [
            (Vec3::ZERO, Vec3::Z),
            (Vec3::Z, Vec3::ZERO),
            (nan, Vec3::Z),
            (Vec3::X, Vec3::Z),
        ] {
            assert_eq!(model.f(l, v), Vec3::ZERO, "{}", info.id);
        }
        // Unnormalised input is normalised first.
        let f1 = model.f(Vec3::new(0.2, 0.1, 0.9), Vec3::new(-0.3, 0.0, 0.8));
        let f2 = model.f(Vec3::new(2.0, 1.0, 9.0), Vec3::new(-0.3, 0.0, 0.8) * 5.0);
        assert!(
            (f1 - f2).abs().max_element() <= 1e-4 * f1.max_element().max(1.0),
            "{}",
            info.id
        );
    }
}

/// Energy-normalised models with `diffuse + specular ≤ 1` reflect at most what arrives.
#[test]
fn albedo_is_at_most_one_where_normalised() {
    for info in REGISTRY.iter().filter(|m| m.energy_normalised) {
        for (mut params, _) in sweep(info).models {
            // Split the budget: diffuse 0.3 and specular 0.7 where the model has both.
            let has_diffuse = params.has("diffuse");
            let has_specular = params.has("specular");
            match (has_diffuse, has_specular) {
                (true, true) => {
                    params.set("diffuse", ParamValue::Colour([0.3; 3])).unwrap();
                    params
                        .set("specular", ParamValue::Colour([0.7; 3]))
                        .unwrap();
                }
                (true, false) => params.set("diffuse", ParamValue::Colour([1.0; 3])).unwrap(),
                (false, true) => params
                    .set("specular", ParamValue::Colour([1.0; 3]))
                    .unwrap(),
                (false, false) => {}
            }
            let model = info.instantiate(&params).unwrap();
            for theta in [0.0f32, 0.5, 1.0, 1.3, 1.5] {
                let v = dir(theta, 0.4);
                let albedo = directional_albedo(model.as_ref(), v, 200_000).max_element();
                assert!(
                    albedo <= 1.01,
                    "{} {params:?} θ={theta}: albedo {albedo}",
                    info.id
                );
            }
        }
    }
}

#[test]
fn shader_constants_are_the_two_piece_join_and_empty_elsewhere() {
    use crate::join::JoinRule;
    use crate::lobe::{CosinePower, TwoPieceLobe};
    for info in REGISTRY {
        let values = info.defaults();
        assert_eq!(values.model_id(), info.id);
        let constants = info.default_model().shader_constants();
        match info.id {
            "f416" | "fab" => assert_eq!(constants.len(), 1, "{}", info.id),
            _ => assert!(constants.is_empty(), "{}: {constants:?}", info.id),
        }
    }
    let f416 = super::lookup("f416").unwrap();
    for (i, rule) in JoinRule::ALL.into_iter().enumerate() {
        for n in [1.0f32, 40.0, 120.0, 900.0, 10000.0] {
            let mut values = f416.defaults();
            values.set("n", ParamValue::Float(n)).unwrap();
            values.set("join", ParamValue::Choice(i)).unwrap();
            let want = TwoPieceLobe::f416(n, rule).x_merge;
            let got = f416.instantiate(&values).unwrap().shader_constants();
            assert_eq!(got, vec![want], "{rule:?} n {n}");
        }
    }
    let fab = super::lookup("fab").unwrap();
    let mut values = fab.defaults();
    values.set("n", ParamValue::Float(300.0)).unwrap();
    values.set("a", ParamValue::Choice(0)).unwrap();
    values.set("b", ParamValue::Choice(5)).unwrap();
    let want = TwoPieceLobe::new(
        CosinePower::ALL[0],
        CosinePower::ALL[5],
        300.0,
        JoinRule::Exact,
    )
    .x_merge;
    assert_eq!(
        fab.instantiate(&values).unwrap().shader_constants(),
        vec![want]
    );
}
