//! Round trips and refusals of the MERL reader, writer, lookup and tabulation.

use super::grid::{BIN_COUNT, Bin, MerlAngles};
use super::merl::{CHANNEL_SCALES, FILE_BYTES, HEADER_BYTES, MerlTable};
use super::{Interpolation, Measured, tabulate};
use crate::geometry::direction_from_spherical;
use crate::model::Brdf;
use crate::models;
use glam::Vec3;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::sync::{Arc, OnceLock};

/// Blinn, n = 120, diffuse 0.2,0.3,0.4, specular 0.6: a sharp coloured lobe.
fn blinn() -> Box<dyn Brdf> {
    let info = models::lookup("blinn").unwrap();
    let mut values = info.defaults();
    values.set_text("diffuse", "0.2,0.3,0.4").unwrap();
    values.set_text("specular", "0.6").unwrap();
    info.instantiate(&values).unwrap()
}

/// The Blinn table and its file bytes, made once for every test here and in `sampling_tests`.
pub(super) fn blinn_file() -> &'static (Arc<MerlTable>, Vec<u8>) {
    static FILE: OnceLock<(Arc<MerlTable>, Vec<u8>)> = OnceLock::new();
    FILE.get_or_init(|| {
        let table = tabulate(blinn().as_ref());
        let bytes = table.to_bytes();
        (Arc::new(table), bytes)
    })
}

fn measured(interpolation: Interpolation) -> Measured {
    Measured::new(blinn_file().0.clone(), interpolation)
}

fn refusal(bytes: &[u8]) -> String {
    MerlTable::parse(bytes).unwrap_err().to_string()
}

#[test]
fn a_file_is_34_992_012_bytes_and_reads_back() {
    let (table, bytes) = blinn_file();
    assert_eq!(bytes.len(), 34_992_012);
    assert_eq!(FILE_BYTES, 34_992_012);
    assert_eq!(
        &bytes[..HEADER_BYTES],
        &[90, 0, 0, 0, 90, 0, 0, 0, 180, 0, 0, 0]
    );
    let read = MerlTable::parse(bytes).unwrap();
    for (a, b) in read.values().iter().zip(table.values()) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() <= 1e-7 * b[k].abs(), "{a:?} vs {b:?}");
        }
    }
    assert_eq!(read.unmeasured_bins(), table.unmeasured_bins());
}

#[test]
fn stored_values_carry_the_channel_scales() {
    // Lambert 0.5: every measured bin holds 0.5/π sr⁻¹, stored as 0.5/π · 1500 / (1, 1.15, 1.66).
    // Independently: python3 -c "from math import pi; print(0.5/pi*1500, 0.5/pi*1500/1.66)"
    // gives 238.73241463784302 and 143.81470761315845.
    let info = models::lookup("lambert").unwrap();
    let mut values = info.defaults();
    values.set_text("diffuse", "0.5").unwrap();
    let bytes = tabulate(info.instantiate(&values).unwrap().as_ref()).to_bytes();
    let stored = |channel: usize, index: usize| {
        let at = HEADER_BYTES + 8 * (channel * BIN_COUNT + index);
        f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap())
    };
    assert!((stored(0, 0) - 238.732_414_637_843).abs() < 1e-4);
    assert!((stored(2, 0) - 143.814_707_613_158).abs() < 1e-4);
    assert!((CHANNEL_SCALES[1] - 1.15 / 1500.0).abs() < 1e-18);
}

#[test]
fn bins_match_the_reference_lookup() {
    // (θi, φi, θo, φo) in degrees and the bin MERL's BRDFRead.cpp finds for it, from a Python
    // transcription of its std_coords_to_half_diff_coords and index functions:
    // (30,0,50,120) → (46,34,60); (10,45,14,230) → (13,11,165); (60,-30,20,100) → (48,36,147);
    // (75,10,80,200) → (44,76,96).
    let cases = [
        ([30.0, 0.0, 50.0, 120.0], [46, 34, 60]),
        ([10.0, 45.0, 14.0, 230.0], [13, 11, 165]),
        ([60.0, -30.0, 20.0, 100.0], [48, 36, 147]),
        ([75.0, 10.0, 80.0, 200.0], [44, 76, 96]),
    ];
    for ([ti, pi, to, po], [h, d, p]) in cases {
        let dir = |t: f32, p: f32| direction_from_spherical(t.to_radians(), p.to_radians());
        let bin = MerlAngles::from_directions(dir(ti, pi), dir(to, po))
            .unwrap()
            .bin();
        let expected = Bin {
            theta_h: h,
            theta_d: d,
            phi_d: p,
        };
        assert_eq!(bin, expected, "({ti}, {pi}, {to}, {po})");
    }
}

#[test]
fn lookups_equal_the_model_at_bin_centres() {
    let model = blinn();
    let nearest = measured(Interpolation::Nearest);
    let trilinear = measured(Interpolation::Trilinear);
    let mut checked = 0;
    for index in (0..BIN_COUNT).step_by(1009) {
        let (l, v) = Bin::from_index(index).centre().to_directions();
        if l.z <= 0.0 || v.z <= 0.0 {
            continue;
        }
        let expected = model.f(l, v);
        let close = |got: Vec3, tolerance: f32| {
            (got - expected).abs().max_element() <= tolerance * expected.max_element() + 1e-7
        };
        assert!(close(nearest.f(l, v), 1e-6), "{index}: {}", nearest.f(l, v));
        assert!(
            close(trilinear.f(l, v), 1e-4),
            "{index}: {}",
            trilinear.f(l, v)
        );
        checked += 1;
    }
    assert!(checked > 500, "{checked}");
}

#[test]
fn trilinear_interpolates_between_centres() {
    let (table, _) = blinn_file();
    let trilinear = measured(Interpolation::Trilinear);
    let nearest = measured(Interpolation::Nearest);
    for (h, d, p) in [(10, 20, 30), (40, 5, 100), (3, 60, 170)] {
        let low = Bin {
            theta_h: h,
            theta_d: d,
            phi_d: p,
        };
        let high = Bin {
            theta_d: d + 1,
            ..low
        };
        let (a, b) = (low.centre(), high.centre());
        let midway = MerlAngles {
            theta_d: 0.5 * (a.theta_d + b.theta_d) - 1e-9,
            ..a
        };
        let mean = 0.5 * (Vec3::from_array(table.get(low)) + Vec3::from_array(table.get(high)));
        let got = trilinear.eval_angles(midway);
        assert!(
            (got - mean).abs().max_element() < 1e-5 * mean.max_element(),
            "{got} vs {mean}"
        );
        assert_eq!(
            nearest.eval_angles(midway),
            Vec3::from_array(table.get(low))
        );
    }
}

#[test]
fn phi_d_wraps_around() {
    // Between the last and the first φd centres (179.5° and 0.5°, i.e. 180.5°): the mean.
    let (table, _) = blinn_file();
    let trilinear = measured(Interpolation::Trilinear);
    let first = Bin {
        theta_h: 30,
        theta_d: 40,
        phi_d: 0,
    };
    let last = Bin {
        phi_d: 179,
        ..first
    };
    let at_zero = MerlAngles {
        phi_d: 0.0,
        ..first.centre()
    };
    let mean = 0.5 * (Vec3::from_array(table.get(first)) + Vec3::from_array(table.get(last)));
    let got = trilinear.eval_angles(at_zero);
    assert!(
        (got - mean).abs().max_element() < 1e-5 * mean.max_element(),
        "{got} vs {mean}"
    );
}

#[test]
fn unmeasured_bins_read_as_zero() {
    let (table, _) = blinn_file();
    assert!(table.unmeasured_bins() > 0, "below-horizon bins are marked");
    let mut table = MerlTable::clone(table);
    let bin = Bin {
        theta_h: 20,
        theta_d: 20,
        phi_d: 20,
    };
    table.set(bin, [-1.0, f32::NAN, 0.5]);
    assert_eq!(table.get(bin), [-1.0, -1.0, 0.5]);
    let nearest = Measured::new(Arc::new(table.clone()), Interpolation::Nearest);
    let (l, v) = bin.centre().to_directions();
    assert_eq!(nearest.f(l, v), Vec3::new(0.0, 0.0, 0.5));
    assert!(!nearest.is_measured(l, v));
    // Trilinear at the centre weighs only measured neighbours: finite, non-negative, not zero.
    let trilinear = Measured::new(Arc::new(table), Interpolation::Trilinear);
    let f = trilinear.f(l, v);
    assert!(f.is_finite() && f.min_element() > 0.0, "{f}");
}

#[test]
fn bad_files_are_refused_with_their_reason() {
    let (_, bytes) = blinn_file();
    assert!(refusal(&bytes[..bytes.len() - 8]).contains("truncated MERL file: 34992004 bytes"));
    assert!(refusal(&bytes[..HEADER_BYTES]).contains("truncated"));
    let mut padded = bytes.clone();
    padded.extend_from_slice(&[0; 16]);
    assert!(
        refusal(&padded).contains("padded MERL file"),
        "{}",
        refusal(&padded)
    );
    assert!(refusal(&bytes[..5]).contains("shorter than the 12-byte header"));
    assert!(refusal(&[]).contains("0 bytes"));

    let mut header = bytes.clone();
    header[8..12].copy_from_slice(&90i32.to_le_bytes());
    let message = refusal(&header);
    assert!(message.contains("90 × 90 × 90"), "{message}");
    header[0..4].copy_from_slice(&(-90i32).to_le_bytes());
    assert!(refusal(&header).contains("-90 × 90 × 90"));

    for (bad, name) in [(f64::NAN, "NaN"), (f64::INFINITY, "inf")] {
        let mut file = bytes.clone();
        let at = HEADER_BYTES + 8 * (BIN_COUNT + Bin::from_index(777).index());
        file[at..at + 8].copy_from_slice(&bad.to_le_bytes());
        let message = refusal(&file);
        assert!(
            message.contains(name) && message.contains("green"),
            "{message}"
        );
    }
    // Finite in f64, but beyond f32::MAX once scaled (blue: 1.66/1500): refused, not infinity.
    // The largest value that still fits is accepted and reads back as a finite f32.
    let huge_at = HEADER_BYTES + 8 * (2 * BIN_COUNT + Bin::from_index(4242).index());
    for huge in [1e42, 1e300, f64::MAX] {
        let mut file = bytes.clone();
        file[huge_at..huge_at + 8].copy_from_slice(&huge.to_le_bytes());
        let message = refusal(&file);
        assert!(
            message.contains("beyond the f32 range") && message.contains("blue"),
            "{message}"
        );
        assert!(!message.contains('\n'), "{message}");
    }
    let largest = f32::MAX as f64 / CHANNEL_SCALES[2];
    let mut file = bytes.clone();
    file[huge_at..huge_at + 8].copy_from_slice(&largest.to_le_bytes());
    let read = MerlTable::parse(&file).unwrap();
    let blue = read.values()[Bin::from_index(4242).index()][2];
    assert!(blue.is_finite() && blue > 3.0e38, "{blue}");

    let mut nan_filled = bytes[..HEADER_BYTES].to_vec();
    nan_filled.resize(FILE_BYTES, 0xff);
    assert!(
        refusal(&nan_filled).contains("NaN"),
        "{}",
        refusal(&nan_filled)
    );

    let mut empty = bytes[..HEADER_BYTES].to_vec();
    for _ in 0..3 * BIN_COUNT {
        empty.extend_from_slice(&(-1.0f64).to_le_bytes());
    }
    assert!(refusal(&empty).contains("every bin as unmeasured"));
}

#[test]
fn tabulated_bins_below_the_horizon_are_unmeasured() {
    let (table, _) = blinn_file();
    for index in (0..BIN_COUNT).step_by(331) {
        let (l, v) = Bin::from_index(index).centre().to_directions();
        let unmeasured = table.values()[index].iter().any(|&c| c < 0.0);
        assert_eq!(unmeasured, l.z <= 0.0 || v.z <= 0.0, "{index}");
    }
}

/// The lookup at one pair is finite, non-negative and exactly reciprocal, with either
/// interpolation.
fn reciprocal_and_finite_at(l: Vec3, v: Vec3) -> Result<(), TestCaseError> {
    for interpolation in [Interpolation::Nearest, Interpolation::Trilinear] {
        let m = measured(interpolation);
        let f = m.f(l, v);
        prop_assert!(f.is_finite() && f.min_element() >= 0.0, "l={l} v={v}: {f}");
        prop_assert_eq!(f, m.f(v, l), "l={} v={} {:?}", l, v, interpolation);
    }
    Ok(())
}

proptest! {
    #[test]
    fn measured_is_reciprocal_and_finite(t1 in 0.0f32..1.6, p1 in -3.2f32..3.2, t2 in 0.0f32..1.6, p2 in -3.2f32..3.2) {
        reciprocal_and_finite_at(direction_from_spherical(t1, p1), direction_from_spherical(t2, p2))?;
    }
}

/// Where the angles are ill-conditioned: `L = V` (θd = 0, φd undefined), mirror pairs (θh = 0,
/// φh undefined), and pairs in the plane of incidence, whose φd lies on the fold (0 or π), where
/// `L` and `V` swapped land on either side of it.
#[test]
fn measured_is_reciprocal_at_the_ill_conditioned_edges() {
    use std::f32::consts::PI;
    let d = direction_from_spherical;
    for theta in [0.0f32, 1e-6, 0.3, 0.7, 1.2, 1.55] {
        for phi in [0.0f32, 0.4, -2.9] {
            for tiny in [0.0f32, 1e-6, 1e-3] {
                for (l, v) in [
                    (d(theta, phi), d(theta + tiny, phi)),
                    (d(theta, phi), d(theta + tiny, phi + PI)),
                    (d(theta, phi), d(0.5 * theta + tiny, phi)),
                    (d(theta, phi), d(0.5 * theta + tiny, phi + PI)),
                ] {
                    reciprocal_and_finite_at(l, v).unwrap_or_else(|e| panic!("{e}"));
                }
            }
        }
    }
}
