//! Figures of a fit (`brdfx fit --figures DIR`): the data and the fitted model along `θh` for a
//! few `θd` (at `φd = 90°`), with their difference, and the `θh × θd` slice of the data, the fit
//! and their difference as heat maps. Values are the mean of the three channels, in sr⁻¹, at the
//! half/difference angles of the MERL grid (`docs/merl-format.md`). The slices sample `θh` on
//! the grid's square-root scale, the heat maps in 1° cells.

use crate::PaperError;
use crate::plot::{ColourScale, Figure, HeatMap, LineChart, PALETTE, Series, StackedCharts};
use brdfx_core::Brdf;
use brdfx_core::measured::MerlAngles;
use plotters::prelude::SeriesLabelPosition;
use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

/// The `θd` of the slices, degrees.
const SLICE_THETA_D: [f64; 3] = [10.0, 45.0, 75.0];
/// Samples along each axis.
const SAMPLES: usize = 90;
/// The floor of the logarithmic colour scales, sr⁻¹.
const FLOOR: f64 = 1e-3;

/// The mean of the channels of `f` at `(θh, θd)` in degrees, `φd = 90°`; NaN where a direction
/// falls below the horizon (not drawn).
fn value(brdf: &dyn Brdf, theta_h: f64, theta_d: f64) -> f64 {
    let (l, v) = MerlAngles {
        theta_h: theta_h.to_radians(),
        theta_d: theta_d.to_radians(),
        phi_d: FRAC_PI_2,
    }
    .to_directions();
    if l.z <= 0.0 || v.z <= 0.0 {
        return f64::NAN;
    }
    let f = brdf.f(l, v);
    f64::from(f.x + f.y + f.z) / 3.0
}

/// `θh` of sample `i`, degrees, on the square-root scale of the MERL grid (dense at the peak).
fn theta_h(i: usize) -> f64 {
    let u = (i as f64 + 0.5) / SAMPLES as f64;
    u * u * 90.0
}

/// Writes `fit-slices`, `fit-data`, `fit-model` and `fit-difference` (each `.svg` and `.png`)
/// into `dir`; `title` names the data and the model.
pub fn write_fit_figures(
    data: &dyn Brdf,
    fitted: &dyn Brdf,
    title: &str,
    dir: &Path,
) -> Result<Vec<PathBuf>, PaperError> {
    let mut files = Vec::new();
    let mut curves = Vec::new();
    let mut differences = Vec::new();
    let (mut low, mut high, mut spread) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for (k, &theta_d) in SLICE_THETA_D.iter().enumerate() {
        let points: Vec<(f64, f64, f64)> = (0..SAMPLES)
            .map(|i| {
                let t = theta_h(i);
                (t, value(data, t, theta_d), value(fitted, t, theta_d))
            })
            .filter(|(_, d, m)| d.is_finite() && m.is_finite())
            .collect();
        let log = |x: f64| x.max(FLOOR).log10();
        for &(_, d, m) in &points {
            low = low.min(log(d)).min(log(m));
            high = high.max(log(d)).max(log(m));
            spread = spread.max((m - d).abs());
        }
        let colour = PALETTE[k + 1];
        curves.push(Series {
            label: format!("data, θd = {theta_d}°"),
            points: points.iter().map(|&(t, d, _)| (t, log(d))).collect(),
            colour,
            dashed: false,
        });
        curves.push(Series {
            label: format!("fit, θd = {theta_d}°"),
            points: points.iter().map(|&(t, _, m)| (t, log(m))).collect(),
            colour,
            dashed: true,
        });
        differences.push(Series {
            label: format!("fit − data, θd = {theta_d}°"),
            points: points.iter().map(|&(t, d, m)| (t, m - d)).collect(),
            colour,
            dashed: false,
        });
    }
    if !low.is_finite() {
        (low, high) = (FLOOR.log10(), 0.0);
    }
    let spread = if spread > 0.0 { spread } else { 1.0 };
    let slices = StackedCharts {
        panels: vec![
            (
                LineChart {
                    title: format!("{title}: θh slices at φd = 90°"),
                    x_label: "θh (degrees)".to_string(),
                    y_label: format!("log10 f (sr⁻¹, mean of RGB, floor {FLOOR:.0e})"),
                    x_range: 0.0..90.0,
                    y_range: low - 0.1..high + 0.1,
                    series: curves,
                    legend_position: SeriesLabelPosition::UpperRight,
                    log_x: false,
                },
                4,
            ),
            (
                LineChart {
                    title: "difference".to_string(),
                    x_label: "θh (degrees)".to_string(),
                    y_label: "fit − data (sr⁻¹)".to_string(),
                    x_range: 0.0..90.0,
                    y_range: -1.1 * spread..1.1 * spread,
                    series: differences,
                    legend_position: SeriesLabelPosition::UpperRight,
                    log_x: false,
                },
                2,
            ),
        ],
    };
    files.extend(slices.render(&dir.join("fit-slices"))?);

    // Heat-map cells are regular: 1° along both axes.
    let theta_d: Vec<f64> = (0..SAMPLES).map(|j| j as f64 + 0.5).collect();
    let theta_hs = theta_d.clone();
    let grid = |brdf: &dyn Brdf| -> Vec<Vec<f64>> {
        theta_hs
            .iter()
            .map(|&h| theta_d.iter().map(|&d| value(brdf, h, d)).collect())
            .collect()
    };
    let (data_values, fit_values) = (grid(data), grid(fitted));
    let difference: Vec<Vec<f64>> = data_values
        .iter()
        .zip(&fit_values)
        .map(|(d, m)| d.iter().zip(m).map(|(d, m)| (m - d).abs()).collect())
        .collect();
    for (stem, what, values) in [
        ("fit-data", "data", data_values),
        ("fit-model", "fit", fit_values),
        ("fit-difference", "|fit − data|", difference),
    ] {
        let map = HeatMap {
            title: format!("{title}: {what}, φd = 90°"),
            x_label: "θh (degrees)".to_string(),
            y_label: "θd (degrees)".to_string(),
            colour_label: format!(
                "{what} (sr⁻¹, log scale; < {FLOOR:.0e} and below the horizon at the floor)"
            ),
            x: theta_hs.clone(),
            y: theta_d.clone(),
            values: values
                .into_iter()
                .map(|row| {
                    row.into_iter()
                        .map(|v| if v.is_finite() { v } else { 0.0 })
                        .collect()
                })
                .collect(),
            scale: ColourScale::Log10 { floor: FLOOR },
        };
        files.extend(map.render(&dir.join(stem))?);
    }
    Ok(files)
}
