//! GPU/CPU parity of every built-in model (the GPU evaluator against `Brdf::f`).

use super::*;
use crate::context::test_context;
use crate::direction_pairs::random_pairs;
use brdfx_core::models::REGISTRY;
use brdfx_core::{ModelInfo, ParamKind, ParamValue};

/// Pairs per parameter set.
const PAIRS: usize = 100_000;
/// Relative tolerance where the CPU value exceeds [`FLOOR`].
const RELATIVE: f32 = 1e-4;
const FLOOR: f32 = 1e-6;

/// The parameter sets a model is checked with: its defaults; every colour changed to distinct
/// channels; every option of every choice; every float at a tenth and at nine tenths of its
/// range. Sets the model refuses (e.g. `fab` with `b ≤ a`) are left out.
pub(crate) fn parameter_sets(info: &ModelInfo) -> Vec<ParamValues> {
    let mut coloured = info.defaults();
    for (k, spec) in info.params.iter().enumerate() {
        if let ParamKind::Colour { .. } = spec.kind {
            let base = 0.15 * k as f32 % 0.5;
            let rgb = [0.2 + base, 0.5 + base * 0.5, 0.8 - base];
            coloured.set(spec.name, ParamValue::Colour(rgb)).unwrap();
        }
    }
    let mut sets = vec![info.defaults(), coloured.clone()];
    for spec in info.params {
        match spec.kind {
            ParamKind::Choice { options } => {
                for option in 0..options.len() {
                    let mut set = coloured.clone();
                    set.set(spec.name, ParamValue::Choice(option)).unwrap();
                    sets.push(set);
                }
            }
            ParamKind::Float { min, max } => {
                for t in [0.1, 0.9] {
                    let mut set = coloured.clone();
                    set.set(spec.name, ParamValue::Float(min + t * (max - min)))
                        .unwrap();
                    sets.push(set);
                }
            }
            ParamKind::Bool => {
                let mut set = coloured.clone();
                set.set(
                    spec.name,
                    ParamValue::Bool(spec.default != ParamValue::Bool(true)),
                )
                .unwrap();
                sets.push(set);
            }
            ParamKind::Colour { .. } => {}
        }
    }
    sets.retain(|set| info.instantiate(set).is_ok());
    sets
}

/// Extra relative tolerance for models whose GPU value goes through a transcendental that
/// neither WGSL nor lavapipe evaluates to 1e-4 after the model amplifies its error (measured on
/// llvmpipe, LLVM 15; see the report in the crate docs):
///
/// * `pow(x, e)` is `exp2(e · log2 x)`, and WGSL bounds `log2` only by an *absolute* error of
///   2⁻²¹ on `[0.5, 2]`, so `pow` may be off by `e · 2⁻²¹ · ln 2` relatively (lavapipe: 7.9e-4
///   for Blinn at `n = 9000`). Applies to `blinn`, `phong`, `lafortune` (exponent `n`) and
///   `ashikhmin_shirley` (exponent up to `max(nu, nv)`).
/// * Gaussians in an angle, `exp(−k γ²)` with `γ` from `acos` or `atan2`, multiply the angle's
///   relative error by `2 k γ² = 2 |ln lobe|`, at most `2 ln 10⁶ ≈ 27.6` where values are
///   checked (down to 1e-6). WGSL allows `atan2` 4096 ULP; lavapipe's `acos` was measured at
///   ≈ 4e-5 relative, so 2⁻¹⁴ is assumed. Applies to `gauss`, `cook_torrance` with the Gaussian
///   distribution and `beard_maxwell`.
fn transcendental_allowance(info: &ModelInfo, values: &ParamValues) -> f32 {
    let pow = |exponent: f32| exponent * 2f32.powi(-21) * std::f32::consts::LN_2;
    let angle_gaussian = 2.0 * 1e6f32.ln() * 2f32.powi(-14);
    match info.id {
        "blinn" | "phong" | "lafortune" => pow(values.float("n")),
        "ashikhmin_shirley" => pow(values.float("nu").max(values.float("nv"))),
        "gauss" | "beard_maxwell" => angle_gaussian,
        "cook_torrance" if values.choice("distribution") == 1 => angle_gaussian,
        _ => 0.0,
    }
}

/// How much the CPU model itself moves when `L` and `V` move by a few f32 ulps: the largest
/// change of each channel over [`PERTURBATIONS`] perturbations of every component by
/// `±2⁻²²·|d|`.
///
/// This is the documented reason for a tolerance beyond the fixed 1e-4: two correct f32
/// implementations differ by an ulp in intermediates such as `N·H` (normalisation order, FMA
/// contraction on the GPU), and some configurations amplify that far beyond 1e-4 — a
/// cosine-power lobe with `n = 9000` (`∂ln f/∂c ≈ n`, so one ulp of `c` near 1 is
/// `9000 · 6e-8 ≈ 5e-4`), any lobe near its cut-off, or the half vector of nearly opposite
/// `L` and `V`. Where the model is well conditioned the spread is far below 1e-4 and the
/// fixed tolerance alone applies; a wrong formula or constant shows up as an error much larger
/// than the spread.
fn conditioning_spread(model: &dyn brdfx_core::Brdf, l: Vec3, v: Vec3, value: Vec3) -> Vec3 {
    let eps = 2f32.powi(-22);
    let mut spread = Vec3::ZERO;
    for k in 0..PERTURBATIONS {
        let sign = |bit: u32| if (k >> bit) & 1 == 0 { eps } else { -eps };
        let dl = Vec3::new(sign(0), sign(1), sign(2)) * l.length();
        let dv = Vec3::new(sign(3), sign(4), -sign(0)) * v.length();
        let moved = model.f(l + dl, v + dv);
        spread = spread.max((moved - value).abs());
    }
    spread
}

/// Perturbations per pair in [`conditioning_spread`].
const PERTURBATIONS: u32 = 8;

/// `pairs` followed by `table`, six floats to a pair (three to a direction slot), for probe
/// shaders that read a table from the direction buffer: float `i` of the table is component
/// `i % 3` of `vec4` number `2 · pairs.len() + i / 3`.
pub(crate) fn pairs_then_table(pairs: &[(Vec3, Vec3)], table: &[f32]) -> Vec<(Vec3, Vec3)> {
    let mut all = pairs.to_vec();
    for chunk in table.chunks(6) {
        let mut six = [0.0f32; 6];
        six[..chunk.len()].copy_from_slice(chunk);
        all.push((
            Vec3::new(six[0], six[1], six[2]),
            Vec3::new(six[3], six[4], six[5]),
        ));
    }
    all
}

/// Compares GPU values with the CPU model: below the horizon both must be exactly zero;
/// elsewhere every channel must agree to [`RELATIVE`] (plus the [`transcendental_allowance`])
/// of `max(|cpu|, FLOOR)`, plus twice the CPU's own [`conditioning_spread`]. This is the
/// tolerance README.md states for the evaluator and the exported WGSL. Returns descriptions
/// of the mismatches, worst last.
pub(crate) fn mismatches(
    info: &ModelInfo,
    values: &ParamValues,
    pairs: &[(Vec3, Vec3)],
    gpu: &[Vec3],
) -> Vec<String> {
    let model = info.instantiate(values).unwrap();
    let relative = RELATIVE + transcendental_allowance(info, values);
    let mut bad = Vec::new();
    let mut worst = 0.0f32;
    for (&(l, v), &g) in pairs.iter().zip(gpu) {
        let c = model.f(l, v);
        let below = l.z <= 0.0 || v.z <= 0.0;
        if below || c == Vec3::ZERO && g == Vec3::ZERO {
            if c != Vec3::ZERO || g != Vec3::ZERO {
                bad.push(format!("below horizon L={l} V={v}: cpu {c} gpu {g}"));
            }
            continue;
        }
        let difference = (g - c).abs();
        let allowance = |axis: usize| relative * c[axis].max(FLOOR);
        if (0..3).all(|axis| difference[axis] <= allowance(axis)) {
            continue;
        }
        let spread = conditioning_spread(model.as_ref(), l, v, c);
        for axis in 0..3 {
            if difference[axis] > allowance(axis) + 2.0 * spread[axis] {
                let rel = difference[axis] / c[axis].abs().max(FLOOR);
                if rel >= worst || bad.len() < 5 {
                    worst = worst.max(rel);
                    bad.push(format!(
                        "L={l} V={v} channel {axis}: cpu {:e} gpu {:e} (relative {rel:e}, cpu spread {:e})",
                        c[axis], g[axis], spread[axis]
                    ));
                }
            }
        }
    }
    bad
}

fn check_model(info: &ModelInfo) {
    let Some(ctx) = test_context() else {
        return;
    };
    let kernel = EvalKernel::builtin(ctx, info.id).unwrap_or_else(|e| panic!("{e}"));
    let pairs = random_pairs(PAIRS, 0x5eed ^ info.id.len() as u64);
    for values in parameter_sets(info) {
        let block = pack_params(&values).unwrap();
        let gpu = kernel
            .evaluate(ctx, bytemuck::cast_slice(&block), &pairs)
            .unwrap();
        assert_eq!(gpu.len(), pairs.len());
        let bad = mismatches(info, &values, &pairs, &gpu);
        assert!(
            bad.is_empty(),
            "{} with {:?}: {} mismatches, e.g.\n{}",
            info.id,
            values.values(),
            bad.len(),
            bad.iter()
                .rev()
                .take(8)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}

macro_rules! parity_tests {
    ($($test:ident => $id:literal),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                check_model(brdfx_core::models::lookup($id).unwrap());
            }
        )*

        #[test]
        fn every_model_has_a_parity_test() {
            let tested = [$($id),*];
            for info in REGISTRY {
                assert!(tested.contains(&info.id), "no parity test for {}", info.id);
            }
        }
    };
}

parity_tests! {
    parity_f416 => "f416",
    parity_fab => "fab",
    parity_blinn => "blinn",
    parity_f2 => "f2",
    parity_f4 => "f4",
    parity_f8 => "f8",
    parity_f16 => "f16",
    parity_f32 => "f32",
    parity_f64 => "f64",
    parity_schlick => "schlick",
    parity_gauss => "gauss",
    parity_phong => "phong",
    parity_lafortune => "lafortune",
    parity_lambert => "lambert",
    parity_oren_nayar => "oren_nayar",
    parity_ward => "ward",
    parity_ward_aniso => "ward_aniso",
    parity_cook_torrance => "cook_torrance",
    parity_ggx => "ggx",
    parity_ashikhmin_shirley => "ashikhmin_shirley",
    parity_beard_maxwell => "beard_maxwell",
}

/// The join of `f_416` and `f_ab` is a jump of 1/128; evaluate just either side of the CPU's
/// `x_merge` for every rule so that a wrong join constant on the GPU cannot hide.
#[test]
fn f416_join_matches_either_side() {
    let Some(ctx) = test_context() else {
        return;
    };
    let info = brdfx_core::models::lookup("f416").unwrap();
    let kernel = EvalKernel::builtin(ctx, "f416").unwrap();
    for rule in 0..3 {
        for n in [1.0f32, 5.0, 8.0, 20.0, 120.0, 700.0, 5000.0] {
            let mut values = info.defaults();
            values.set("n", ParamValue::Float(n)).unwrap();
            values.set("join", ParamValue::Choice(rule)).unwrap();
            let lobe = brdfx_core::lobe::TwoPieceLobe::f416(
                n,
                brdfx_core::join::JoinRule::from_index(rule),
            );
            let mut pairs = Vec::new();
            for scale in [0.9f32, 0.99, 1.01, 1.1] {
                let c = 1.0 - lobe.x_merge * scale / n;
                let gamma = c.clamp(-1.0, 1.0).acos();
                // H is the normal tilted by γ towards +X; L and V lie 0.3 rad either side of
                // H along ±Y, so their half vector is H and N·H = cos γ.
                let h = Vec3::new(gamma.sin(), 0.0, gamma.cos());
                let t = Vec3::new(0.0, 1.0, 0.0);
                let l = (h * 0.3f32.cos() + t * 0.3f32.sin()).normalize();
                let v = (h * 0.3f32.cos() - t * 0.3f32.sin()).normalize();
                pairs.push((l, v));
            }
            let block = pack_params(&values).unwrap();
            let gpu = kernel
                .evaluate(ctx, bytemuck::cast_slice(&block), &pairs)
                .unwrap();
            let bad = mismatches(info, &values, &pairs, &gpu);
            assert!(bad.is_empty(), "rule {rule} n {n}: {bad:?}");
        }
    }
}

#[test]
fn empty_batches_and_bad_values_are_handled() {
    let Some(ctx) = test_context() else {
        return;
    };
    let info = brdfx_core::models::lookup("fab").unwrap();
    assert!(
        evaluate_builtin(ctx, "fab", &info.defaults(), &[])
            .unwrap()
            .is_empty()
    );
    let mut values = info.defaults();
    values.set("a", ParamValue::Choice(4)).unwrap();
    let err = evaluate_builtin(ctx, "fab", &values, &[(Vec3::Z, Vec3::Z)]).unwrap_err();
    assert!(err.to_string().contains("must exceed"), "{err}");
    assert!(evaluate_builtin(ctx, "nope", &values, &[]).is_err());
}

/// `gauss` at `n = 10000` keeps the fixed 1e-4 (plus the CPU's own conditioning spread)
/// across its peak, where GPU `acos` lost relative precision (0.23 % before `acos_squared`).
#[test]
fn gauss_at_n_10000_agrees_to_1e_4_across_the_peak() {
    let Some(ctx) = test_context() else {
        return;
    };
    let info = brdfx_core::models::lookup("gauss").unwrap();
    let mut values = info.defaults();
    values.set("n", ParamValue::Float(10_000.0)).unwrap();
    values.set("diffuse", ParamValue::Colour([0.0; 3])).unwrap();
    let model = info.instantiate(&values).unwrap();
    let l = Vec3::new(0.5, 0.0, 0.75f32.sqrt());
    let pairs: Vec<(Vec3, Vec3)> = (0..4000)
        .map(|k| {
            let theta = (26.0 + 8.0 * k as f32 / 4000.0).to_radians();
            let phi = (180.0 + 0.5 * (k % 7) as f32).to_radians();
            let v = Vec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            );
            (l, v)
        })
        .collect();
    let gpu = evaluate_builtin(ctx, "gauss", &values, &pairs).unwrap();
    let mut worst = 0.0f32;
    for (&(l, v), g) in pairs.iter().zip(gpu) {
        let c = model.f(l, v);
        if c.x <= FLOOR {
            continue;
        }
        let spread = conditioning_spread(model.as_ref(), l, v, c).x;
        let excess = ((g.x - c.x).abs() - 2.0 * spread).max(0.0) / c.x;
        worst = worst.max(excess);
    }
    eprintln!("gauss n = 10000: worst relative difference beyond the spread {worst:e}");
    assert!(worst <= RELATIVE, "{worst:e}");
}

/// Batches split to fit the storage bindings give the values of one batch.
#[test]
fn split_batches_give_the_values_of_one() {
    let Some(ctx) = test_context() else {
        return;
    };
    let kernel = EvalKernel::builtin(ctx, "ggx").unwrap();
    let values = brdfx_core::models::lookup("ggx").unwrap().defaults();
    let block = pack_params(&values).unwrap();
    let pairs = random_pairs(1000, 3);
    let whole = kernel
        .evaluate(ctx, bytemuck::cast_slice(&block), &pairs)
        .unwrap();
    let split = pollster::block_on(kernel.evaluate_in_batches(
        ctx,
        bytemuck::cast_slice(&block),
        &pairs,
        77,
    ))
    .unwrap();
    assert_eq!(whole, split);
    assert!(EvalKernel::max_batch(ctx) >= 1 << 20);
}
