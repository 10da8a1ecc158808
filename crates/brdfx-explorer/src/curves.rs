//! The data of the plots: which `(L, V)` pairs each plot evaluates, and the plotted values.
//!
//! Conventions (as Disney's BRDF Explorer): angles in degrees on the plots' axes; the
//! incident direction `L` is the global (θi, φi); a signed view angle `θ ∈ [−90°, 90°]` lies in
//! the plane of azimuth φ for `θ ≥ 0` and of φ + 180° for `θ < 0`; half/difference angles are
//! Rusinkiewicz's ([`HalfDiffAngles`]). Values are [`GlobalControls::plotted`] of `f(L, V)`:
//! one channel, times `N·L` of each pair's own `L` if asked, `log10(1 + x)` if asked.

use crate::reflectance::Reflectance;
use crate::state::{Channel, GlobalControls, ViewSettings};
use brdfx_core::geometry::{HalfDiffAngles, direction_from_spherical};
use glam::Vec3;

/// Points of the θ axes: every degree.
pub const STEPS: usize = 181;

/// The abscissae of a plot and the direction pair evaluated at each.
#[derive(Clone, Debug, Default)]
pub struct Abscissae {
    pub x: Vec<f64>,
    pub pairs: Vec<(Vec3, Vec3)>,
}

impl Abscissae {
    fn from_fn(x: impl Iterator<Item = f64>, pair: impl Fn(f64) -> (Vec3, Vec3)) -> Self {
        let x: Vec<f64> = x.collect();
        let pairs = x.iter().map(|&x| pair(x)).collect();
        Self { x, pairs }
    }
}

/// `count` evenly spaced values from `start` to `end`, both included.
pub fn linspace(start: f64, end: f64, count: usize) -> impl Iterator<Item = f64> {
    let step = (end - start) / (count.max(2) - 1) as f64;
    (0..count.max(2)).map(move |k| start + step * k as f64)
}

/// The direction at signed polar angle `theta_deg` in the plane of azimuth `phi_deg`.
pub fn signed_direction(theta_deg: f64, phi_deg: f64) -> Vec3 {
    let phi = if theta_deg < 0.0 {
        phi_deg + 180.0
    } else {
        phi_deg
    };
    direction_from_spherical(
        (theta_deg.abs() as f32).to_radians(),
        (phi as f32).to_radians(),
    )
}

/// The view angles of the polar plot and the θV plot: `θV ∈ [−90°, 90°]` at azimuth
/// `phi_v_deg` (positive angles on that side).
pub fn theta_v(globals: &GlobalControls, phi_v_deg: f64) -> Abscissae {
    let l = globals.incident();
    Abscissae::from_fn(linspace(-90.0, 90.0, STEPS), |theta| {
        (l, signed_direction(theta, phi_v_deg))
    })
}

/// The view azimuth of the θV plot: the mirror azimuth `φi + 180°` when locked.
pub fn theta_v_azimuth(globals: &GlobalControls, settings: &ViewSettings) -> f64 {
    if settings.theta_v_lock_phi {
        f64::from(globals.phi_i_deg) + 180.0
    } else {
        f64::from(settings.theta_v_phi_deg)
    }
}

/// The polar plot's views: the plane of incidence, mirror side positive.
pub fn polar(globals: &GlobalControls) -> Abscissae {
    theta_v(globals, f64::from(globals.phi_i_deg) + 180.0)
}

/// θH from 0° to 90° at fixed θD and φD.
pub fn theta_h(settings: &ViewSettings) -> Abscissae {
    let (theta_d, phi_d) = (settings.theta_h_theta_d_deg, settings.theta_h_phi_d_deg);
    Abscissae::from_fn(linspace(0.0, 90.0, 91), |theta_h| {
        half_diff_pair(theta_h as f32, theta_d, phi_d)
    })
}

/// θD from 0° to 90° at fixed θH and φD.
pub fn theta_d(settings: &ViewSettings) -> Abscissae {
    let (theta_h, phi_d) = (settings.theta_d_theta_h_deg, settings.theta_d_phi_d_deg);
    Abscissae::from_fn(linspace(0.0, 90.0, 91), |theta_d| {
        half_diff_pair(theta_h, theta_d as f32, phi_d)
    })
}

/// The pair with these half/difference angles (degrees), φH = 0.
pub fn half_diff_pair(theta_h_deg: f32, theta_d_deg: f32, phi_d_deg: f32) -> (Vec3, Vec3) {
    HalfDiffAngles {
        theta_h: theta_h_deg.to_radians(),
        phi_h: 0.0,
        theta_d: theta_d_deg.to_radians(),
        phi_d: phi_d_deg.to_radians(),
    }
    .to_directions()
}

/// The plotted values of `reflectance` at `abscissae`, as `[x, y]` points.
pub fn curve(
    reflectance: &Reflectance,
    abscissae: &Abscissae,
    globals: &GlobalControls,
    channel: Channel,
) -> Result<Vec<[f64; 2]>, String> {
    let values = reflectance.eval_pairs(&abscissae.pairs)?;
    Ok(abscissae
        .x
        .iter()
        .zip(&abscissae.pairs)
        .zip(values)
        .map(|((&x, (l, _)), f)| [x, globals.plotted(f, l.z, channel)])
        .collect())
}

/// A θV curve drawn in polar form: the value `r` at signed angle θ at `(r sin θ, r cos θ)`.
pub fn polar_points(curve: &[[f64; 2]]) -> Vec<[f64; 2]> {
    curve
        .iter()
        .map(|&[theta, r]| {
            let t = theta.to_radians();
            [r * t.sin(), r * t.cos()]
        })
        .collect()
}

/// The side of the image slice, in bins (θH across, θD down, one degree each).
pub const SLICE_SIDE: usize = 90;

/// The image slice's direction pairs, row-major: θH along a row (squared axis if asked:
/// column `i` is θH = 90°·(i/89)²), θD down the rows, at the view's φD and φH = 0.
///
/// Rusinkiewicz's construction as [`HalfDiffAngles::to_directions`] makes it (the difference
/// vector rotated by θH about the binormal; `V` is `L` mirrored about the half vector, which
/// in the half-vector frame negates `x` and `y`), with each row's and column's sines and
/// cosines computed once instead of per pair.
pub fn slice_pairs(settings: &ViewSettings) -> Vec<(Vec3, Vec3)> {
    let last = (SLICE_SIDE - 1) as f32;
    let phi_d = settings.slice_phi_d_deg.to_radians();
    let columns: Vec<(f32, f32)> = (0..SLICE_SIDE)
        .map(|col| {
            let t = col as f32 / last;
            let t = if settings.slice_theta_h_squared {
                t * t
            } else {
                t
            };
            (t * 90.0).to_radians().sin_cos()
        })
        .collect();
    let mut pairs = Vec::with_capacity(SLICE_SIDE * SLICE_SIDE);
    for row in 0..SLICE_SIDE {
        let d = direction_from_spherical((row as f32 / last * 90.0).to_radians(), phi_d);
        let mirrored = Vec3::new(-d.x, -d.y, d.z);
        for &(s, c) in &columns {
            let rotate = |v: Vec3| Vec3::new(c * v.x + s * v.z, v.y, -s * v.x + c * v.z);
            pairs.push((rotate(d), rotate(mirrored)));
        }
    }
    pairs
}

/// The θH × θD image slice at φD over [`slice_pairs`]: row-major linear RGB, `SLICE_SIDE²`
/// values, `N·L` applied if the global control says so.
pub fn image_slice(
    reflectance: &Reflectance,
    pairs: &[(Vec3, Vec3)],
    globals: &GlobalControls,
) -> Result<Vec<Vec3>, String> {
    let values = reflectance.eval_pairs(pairs)?;
    Ok(values
        .into_iter()
        .zip(pairs)
        .map(|(f, (l, _))| {
            let f = if globals.multiply_n_dot_l {
                f * l.z.max(0.0)
            } else {
                f
            };
            if f.is_finite() { f } else { Vec3::ZERO }
        })
        .collect())
}

/// The 3D lobe's grid: `rings` polar angles from 0 to 90° by `segments` azimuths, the view
/// directions for the global incident direction.
pub fn lobe_grid(globals: &GlobalControls, rings: usize, segments: usize) -> Abscissae {
    let l = globals.incident();
    let mut x = Vec::with_capacity(rings * segments);
    let mut pairs = Vec::with_capacity(rings * segments);
    for ring in 0..rings {
        let theta = 90.0 * ring as f32 / (rings - 1) as f32;
        for segment in 0..segments {
            let phi = 360.0 * segment as f32 / segments as f32;
            x.push((ring * segments + segment) as f64);
            pairs.push((
                l,
                direction_from_spherical(theta.to_radians(), phi.to_radians()),
            ));
        }
    }
    Abscissae { x, pairs }
}

/// The zones of a two-piece lobe (`f_416`, `f_ab`) along the half angle θH, degrees: the
/// epicentre `[0, merge(n)]` (near member), the attenuation zone `[merge(n), lim(n)]` (far
/// member) and the cut beyond `lim(n)` (zero; `None` when the lobe never reaches zero on the
/// hemisphere). See `docs/paper.md` §4.
#[derive(Clone, Debug, PartialEq)]
pub struct LobeZones {
    pub label: String,
    pub colour: [u8; 3],
    pub merge_deg: f64,
    pub lim_deg: Option<f64>,
}

/// The zones of a model's lobe, for the two-piece models only.
pub fn lobe_zones(values: &brdfx_core::ParamValues) -> Option<(f64, Option<f64>)> {
    use brdfx_core::join::{JoinRule, lim_angle};
    use brdfx_core::lobe::{CosinePower, TwoPieceLobe};
    let lobe = match values.model_id() {
        "f416" => TwoPieceLobe::f416(
            values.float("n"),
            JoinRule::from_index(values.choice("join")),
        ),
        "fab" => TwoPieceLobe::new(
            CosinePower::ALL[values.choice("a")],
            CosinePower::ALL[values.choice("b")],
            values.float("n"),
            JoinRule::Exact,
        ),
        _ => return None,
    };
    let lim = lim_angle(lobe.far, f64::from(lobe.n))
        .filter(|l| *l <= std::f64::consts::FRAC_PI_2)
        .map(f64::to_degrees);
    Some((f64::from(lobe.merge_angle()).to_degrees(), lim))
}

/// The abscissae at which the half angle θH of the plot's pairs crosses `angle_deg`,
/// interpolated linearly between neighbouring samples (pairs without a half vector skipped).
pub fn half_angle_crossings(abscissae: &Abscissae, angle_deg: f64) -> Vec<f64> {
    let theta_h: Vec<Option<f64>> = abscissae
        .pairs
        .iter()
        .map(|(l, v)| {
            let h = (*l + *v).try_normalize()?;
            Some(f64::from(h.z.clamp(-1.0, 1.0)).acos().to_degrees())
        })
        .collect();
    let mut crossings = Vec::new();
    for i in 1..abscissae.x.len() {
        let (Some(a), Some(b)) = (theta_h[i - 1], theta_h[i]) else {
            continue;
        };
        let (da, db) = (a - angle_deg, b - angle_deg);
        if da == 0.0 {
            crossings.push(abscissae.x[i - 1]);
        } else if da * db < 0.0 {
            let t = da / (da - db);
            crossings.push(abscissae.x[i - 1] + t * (abscissae.x[i] - abscissae.x[i - 1]));
        }
    }
    crossings
}

/// The zones of every plotted two-piece BRDF.
pub fn plotted_zones(state: &crate::state::AppState) -> Vec<LobeZones> {
    state
        .plotted_entries()
        .filter(|(_, e)| matches!(e.source, crate::entry::Source::Builtin(_)))
        .filter_map(|(_, e)| {
            lobe_zones(&e.values).map(|(merge_deg, lim_deg)| LobeZones {
                label: e.label.clone(),
                colour: e.colour,
                merge_deg,
                lim_deg,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::lookup;
    use std::sync::Arc;

    fn ggx() -> (Arc<dyn brdfx_core::Brdf>, Reflectance) {
        let info = lookup("ggx").unwrap();
        let brdf: Arc<dyn brdfx_core::Brdf> = Arc::from(info.default_model());
        (brdf.clone(), Reflectance::Cpu(brdf))
    }

    #[test]
    fn polar_values_are_the_model_at_the_plotted_angles() {
        let (brdf, reflectance) = ggx();
        let globals = GlobalControls {
            theta_i_deg: 30.0,
            phi_i_deg: 40.0,
            ..Default::default()
        };
        let abscissae = polar(&globals);
        let points = curve(&reflectance, &abscissae, &globals, Channel::Red).unwrap();
        // At exactly ±90° the view lies in the horizon, where rounding decides the side.
        for &[theta, value] in points.iter().filter(|[t, _]| t.abs() < 90.0) {
            // Independent construction of the view direction from the plotted angle.
            let (t, p) = (
                theta.abs().to_radians(),
                (40.0f64 + if theta >= 0.0 { 180.0 } else { 0.0 }).to_radians(),
            );
            let v = Vec3::new(
                (t.sin() * p.cos()) as f32,
                (t.sin() * p.sin()) as f32,
                t.cos() as f32,
            );
            let l = Vec3::new(
                30f32.to_radians().sin() * 40f32.to_radians().cos(),
                30f32.to_radians().sin() * 40f32.to_radians().sin(),
                30f32.to_radians().cos(),
            );
            let expected = f64::from(brdf.f(l, v).x);
            assert!(
                (value - expected).abs() <= 1e-4 * expected.max(1.0),
                "θ {theta}: {value} vs {expected}"
            );
        }
        // The peak is on the mirror side, at θ = θi.
        let peak = points.iter().max_by(|a, b| a[1].total_cmp(&b[1])).unwrap();
        assert!((peak[0] - 30.0).abs() <= 1.0, "peak at {}", peak[0]);
    }

    #[test]
    fn log_and_n_dot_l_transform_the_values() {
        let globals = GlobalControls {
            log_plot: true,
            multiply_n_dot_l: true,
            ..Default::default()
        };
        let rgb = Vec3::new(3.0, 3.0, 3.0);
        let x = globals.plotted(rgb, 0.5, Channel::Red);
        assert!((x - (1.0f64 + 1.5).log10()).abs() < 1e-12);
        assert_eq!(
            globals.plotted(Vec3::splat(f32::NAN), 1.0, Channel::Red),
            0.0
        );
    }

    #[test]
    fn half_difference_pairs_have_the_asked_angles() {
        for (th, td, pd) in [
            (0.0f32, 0.0f32, 90.0f32),
            (30.0, 20.0, 45.0),
            (10.0, 60.0, 90.0),
        ] {
            let (l, v) = half_diff_pair(th, td, pd);
            let h = (l + v).normalize();
            assert!((h.z.acos().to_degrees() - th).abs() < 1e-3);
            assert!((l.dot(h).clamp(-1.0, 1.0).acos().to_degrees() - td).abs() < 1e-3);
        }
    }

    #[test]
    fn f416_zones_are_where_its_pieces_change() {
        let info = lookup("f416").unwrap();
        let values = info.defaults();
        let (merge, lim) = lobe_zones(&values).unwrap();
        let n = f64::from(values.float("n"));
        // Independently: lim(n) = acos((n − 16)/n) for the far member f_16.
        let expected_lim = ((n - 16.0) / n).acos().to_degrees();
        assert!((lim.unwrap() - expected_lim).abs() < 1e-6);
        // merge(n) = acos((n − x*)/n), x* = 0.330074… (the join of f_4 and f_16).
        let expected_merge = ((n - 0.330074) / n).acos().to_degrees();
        assert!(
            (merge - expected_merge).abs() < 1e-3,
            "{merge} vs {expected_merge}"
        );
        assert!(lobe_zones(&lookup("ggx").unwrap().defaults()).is_none());
    }

    #[test]
    fn half_angle_crossings_are_found_along_any_plot() {
        // Along the θH axis the crossing is the angle itself.
        let settings = ViewSettings::default();
        let c = half_angle_crossings(&theta_h(&settings), 12.5);
        assert_eq!(c.len(), 1);
        assert!((c[0] - 12.5).abs() < 1e-3, "{c:?}");
        // In the plane of incidence at θi = 30°, θH = 10° twice: at θV = 10° and 50°.
        let globals = GlobalControls {
            theta_i_deg: 30.0,
            ..Default::default()
        };
        let c = half_angle_crossings(&polar(&globals), 10.0);
        assert_eq!(c.len(), 2, "{c:?}");
        assert!(
            (c[0] - 10.0).abs() < 0.05 && (c[1] - 50.0).abs() < 0.05,
            "{c:?}"
        );
    }

    #[test]
    fn image_slice_is_finite_and_has_the_peak_at_small_theta_h() {
        let (_, reflectance) = ggx();
        let pairs = slice_pairs(&ViewSettings::default());
        let image = image_slice(&reflectance, &pairs, &GlobalControls::default()).unwrap();
        assert_eq!(image.len(), SLICE_SIDE * SLICE_SIDE);
        assert!(image.iter().all(|p| p.is_finite()));
        assert!(image[0].x > image[SLICE_SIDE - 1].x);
    }

    #[test]
    fn slice_pairs_have_their_bins_half_and_difference_angles() {
        for (phi_d, squared) in [(90.0, false), (37.0, true)] {
            let settings = ViewSettings {
                slice_phi_d_deg: phi_d,
                slice_theta_h_squared: squared,
                ..ViewSettings::default()
            };
            let pairs = slice_pairs(&settings);
            assert_eq!(pairs.len(), SLICE_SIDE * SLICE_SIDE);
            for (k, &(l, v)) in pairs.iter().enumerate() {
                let (row, col) = ((k / SLICE_SIDE) as f32, (k % SLICE_SIDE) as f32);
                let t = col / 89.0;
                let theta_h = if squared { t * t } else { t } * 90.0;
                let expected = half_diff_pair(theta_h, row / 89.0 * 90.0, phi_d);
                assert!(
                    (l - expected.0).length() < 1e-5,
                    "{k}: {l} vs {:?}",
                    expected.0
                );
                assert!(
                    (v - expected.1).length() < 1e-5,
                    "{k}: {v} vs {:?}",
                    expected.1
                );
            }
        }
    }
}
