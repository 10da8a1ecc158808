//! Figs. 2–8 of the paper: each writes its CSV and its SVG and PNG into the output directory.

use crate::coverage::mean;
use crate::csv::{Cell, numbers, write_csv};
use crate::error::PaperError;
use crate::lobes::LobeKind;
use crate::merge_fit::{exact_merge, refit_pieces};
use crate::metrics::{ErrorCurve, abs_error_surface};
use crate::plot::{ColourScale, Figure, HeatMap, LineChart, PALETTE, Series, StackedCharts};
use crate::sampling::{ERROR_N_MIN, N_MAX, N_MIN, linspace};
use crate::study::Study;
use brdfx_core::join::{JoinRule, eval_pieces};
use brdfx_core::lobe::CosinePower;
use plotters::prelude::SeriesLabelPosition;
use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

/// Writes every figure and its CSV, returning the paths written.
pub fn write_all(study: &Study, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let mut files = Vec::new();
    files.extend(fig2(dir)?);
    files.extend(fig3(dir)?);
    files.extend(fig4(dir)?);
    files.extend(fig5(study, dir)?);
    files.extend(fig6(study, dir)?);
    files.extend(fig7(study, dir)?);
    files.extend(fig8(dir)?);
    Ok(files)
}

/// Curves of lobes against `γ` at one `n`: `gamma,<label>…` in the CSV, one series each.
fn lobes_against_gamma(
    dir: &Path,
    name: &str,
    title: String,
    n: u32,
    gamma_max: f64,
    kinds: &[LobeKind],
) -> Result<Vec<PathBuf>, PaperError> {
    let gamma = linspace(0.0, gamma_max, 1101);
    let lobes: Vec<_> = kinds.iter().map(|k| k.at(n)).collect();
    let values: Vec<Vec<f64>> = lobes
        .iter()
        .map(|l| gamma.iter().map(|g| l.eval_f64(g.cos())).collect())
        .collect();
    let labels: Vec<String> = kinds.iter().map(|k| k.label()).collect();
    let mut header = vec!["gamma_rad"];
    header.extend(labels.iter().map(String::as_str));
    let mut files = vec![write_csv(
        &dir.join(format!("{name}.csv")),
        &header,
        gamma
            .iter()
            .enumerate()
            .map(|(i, &g)| numbers(std::iter::once(g).chain(values.iter().map(|v| v[i])))),
    )?];
    let series = labels
        .iter()
        .zip(&values)
        .enumerate()
        .map(|(i, (label, v))| Series {
            label: legend_label(label),
            points: gamma.iter().copied().zip(v.iter().copied()).collect(),
            colour: PALETTE[i % PALETTE.len()],
            dashed: i > 0,
        })
        .collect();
    let chart = LineChart {
        title,
        x_label: "angle γ between N and H (rad)".to_string(),
        y_label: "BRDF lobe value (unnormalised, peak 1)".to_string(),
        x_range: 0.0..gamma_max,
        y_range: 0.0..1.05,
        series,
        legend_position: SeriesLabelPosition::UpperRight,
        log_x: false,
    };
    files.extend(chart.render(&dir.join(name))?);
    Ok(files)
}

/// Legend text for a lobe label (`powf` is Blinn's `f_B`).
fn legend_label(label: &str) -> String {
    match label {
        "powf" => "f_B = cos^n γ (Blinn)".to_string(),
        "f416" => "f_416 (published Chebyshev merge)".to_string(),
        "f416-exact" => "f_416 (exact merge)".to_string(),
        other => format!("f_{}", other.trim_start_matches('f')),
    }
}

fn fig2(dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    lobes_against_gamma(
        dir,
        "fig2",
        "Fig. 2: f_B, f_16 and f_4 at n = 16".to_string(),
        16,
        0.8,
        &[LobeKind::Blinn, LobeKind::F16, LobeKind::F4],
    )
}

fn fig4(dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    lobes_against_gamma(
        dir,
        "fig4",
        "Fig. 4: f_416 and f_B at n = 120".to_string(),
        120,
        0.55,
        &[
            LobeKind::Blinn,
            LobeKind::F416,
            LobeKind::f416(JoinRule::Exact),
        ],
    )
}

/// A curve of `merge(n)`: CSV column, legend, function of `n`.
type NamedCurve = (&'static str, &'static str, Box<dyn Fn(f64) -> f64>);

/// `merge(n)`: exact, published Chebyshev, its power-of-two form and our refit, on a grid of
/// real `n` (step 1/4, so that the cubic on `[1, 8]` shows).
fn fig3(dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let n = linspace(
        f64::from(N_MIN),
        f64::from(N_MAX),
        4 * (N_MAX - N_MIN) as usize + 1,
    );
    let refit = refit_pieces();
    let rule = |r: JoinRule| move |n: f64| r.merge_angle(CosinePower::A4, CosinePower::A16, n);
    let curves: [NamedCurve; 4] = [
        (
            "merge_exact",
            "merge(n) exact, acos((n − x*)/n)",
            Box::new(exact_merge),
        ),
        (
            "merge_chebyshev",
            "published Chebyshev pieces",
            Box::new(rule(JoinRule::PaperChebyshev)),
        ),
        (
            "merge_pow2",
            "power-of-two coefficients",
            Box::new(rule(JoinRule::PowerOfTwo)),
        ),
        (
            "merge_refit",
            "our Chebyshev refit",
            Box::new(move |n| eval_pieces(&refit, n).unwrap_or_else(|| exact_merge(n))),
        ),
    ];
    let values: Vec<Vec<f64>> = curves
        .iter()
        .map(|(_, _, f)| n.iter().map(|&n| f(n)).collect())
        .collect();
    let mut header = vec!["n"];
    header.extend(curves.iter().map(|c| c.0));
    let mut files = vec![write_csv(
        &dir.join("fig3.csv"),
        &header,
        n.iter()
            .enumerate()
            .map(|(i, &n)| numbers(std::iter::once(n).chain(values.iter().map(|v| v[i])))),
    )?];
    let series = |i: usize, label: &str, v: Vec<f64>| Series {
        label: label.to_string(),
        points: n.iter().copied().zip(v).collect(),
        colour: PALETTE[i],
        dashed: i > 0,
    };
    let exact = &values[0];
    // The approximations lie within a few mrad of the exact join, invisible at the scale of
    // the curves, so a second panel shows each one's difference from it.
    let differences: Vec<Vec<f64>> = values[1..]
        .iter()
        .map(|v| v.iter().zip(exact).map(|(a, e)| 1e3 * (a - e)).collect())
        .collect();
    let spread = differences
        .iter()
        .flatten()
        .fold(0.0f64, |m, d| m.max(d.abs()));
    let charts = StackedCharts {
        panels: vec![
            (
                LineChart {
                    title: "Fig. 3: the join merge(n) of f_4 and f_16, exact and approximated"
                        .to_string(),
                    x_label: "shininess n (log scale)".to_string(),
                    y_label: "merge(n) (rad)".to_string(),
                    x_range: f64::from(N_MIN)..f64::from(N_MAX),
                    y_range: 0.0..0.9,
                    series: curves
                        .iter()
                        .zip(&values)
                        .enumerate()
                        .map(|(i, ((_, label, _), v))| series(i, label, v.clone()))
                        .collect(),
                    legend_position: SeriesLabelPosition::UpperRight,
                    log_x: true,
                },
                4,
            ),
            (
                LineChart {
                    title: "difference from the exact join".to_string(),
                    x_label: "shininess n (log scale)".to_string(),
                    y_label: "approximation − exact (mrad)".to_string(),
                    x_range: f64::from(N_MIN)..f64::from(N_MAX),
                    y_range: -1.1 * spread..1.1 * spread,
                    series: curves[1..]
                        .iter()
                        .zip(differences)
                        .enumerate()
                        .map(|(i, ((_, label, _), d))| series(i + 1, label, d))
                        .collect(),
                    legend_position: SeriesLabelPosition::LowerRight,
                    log_x: true,
                },
                3,
            ),
        ],
    };
    files.extend(charts.render(&dir.join("fig3"))?);
    Ok(files)
}

/// The efficiency gain (arc-length share of `f_4`, published Chebyshev join) for every integer
/// `n`, with its mean.
fn fig5(study: &Study, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let curve = study.coverage(JoinRule::PaperChebyshev);
    let mut files = vec![write_csv(
        &dir.join("fig5.csv"),
        &["n", "gain_percent"],
        curve
            .iter()
            .map(|c| numbers([f64::from(c.n), c.arc_length_share_percent])),
    )?];
    let gain_mean = mean(curve, |c| c.arc_length_share_percent);
    let points: Vec<(f64, f64)> = curve
        .iter()
        .map(|c| (f64::from(c.n), c.arc_length_share_percent))
        .collect();
    let chart = LineChart {
        title: "Fig. 5: efficiency gain, share of the f_416 curve length computed as f_4"
            .to_string(),
        x_label: "shininess n".to_string(),
        y_label: "efficiency gain (% of arc length)".to_string(),
        x_range: 0.0..f64::from(N_MAX),
        y_range: 0.0..points.iter().map(|p| p.1).fold(0.0, f64::max) * 1.1,
        series: vec![
            Series {
                label: "gain, published Chebyshev merge(n)".to_string(),
                points,
                colour: PALETTE[1],
                dashed: false,
            },
            Series {
                label: format!("mean over n = 1…1000: {gain_mean:.2} % (published 27.3 %)"),
                points: vec![(f64::from(N_MIN), gain_mean), (f64::from(N_MAX), gain_mean)],
                colour: PALETTE[0],
                dashed: true,
            },
        ],
        legend_position: SeriesLabelPosition::LowerRight,
        log_x: false,
    };
    files.extend(chart.render(&dir.join("fig5"))?);
    Ok(files)
}

/// Per-`n` errors of `f_4`, `f_16`, `f_416`: CSV `n,f4,f16,f416` and a chart.
fn error_figure(
    dir: &Path,
    name: &str,
    title: &str,
    y_label: &str,
    curves: [&ErrorCurve; 3],
) -> Result<Vec<PathBuf>, PaperError> {
    let mut files = vec![write_csv(
        &dir.join(format!("{name}.csv")),
        &["n", "f4", "f16", "f416"],
        curves[0].n.iter().enumerate().map(|(i, &n)| {
            let mut row = vec![Cell::from(n)];
            row.extend(curves.iter().map(|c| Cell::from(c.values[i])));
            row
        }),
    )?];
    let y_max = curves
        .iter()
        .flat_map(|c| c.values.iter())
        .copied()
        .fold(0.0, f64::max);
    let series = curves
        .iter()
        .enumerate()
        .map(|(i, c)| Series {
            label: legend_label(&c.kind.label()),
            points: c
                .n
                .iter()
                .map(|&n| f64::from(n))
                .zip(c.values.iter().copied())
                .collect(),
            colour: PALETTE[i + 1],
            // f_416 coincides with f_16 wherever the attenuation zone decides the error.
            dashed: c.kind == LobeKind::F416,
        })
        .collect();
    let chart = LineChart {
        title: title.to_string(),
        x_label: "shininess n".to_string(),
        y_label: y_label.to_string(),
        x_range: 0.0..f64::from(N_MAX),
        y_range: 0.0..y_max * 1.1,
        series,
        legend_position: SeriesLabelPosition::LowerRight,
        log_x: false,
    };
    files.extend(chart.render(&dir.join(name))?);
    Ok(files)
}

fn fig6(study: &Study, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let acc = &study.accuracy;
    error_figure(
        dir,
        "fig6",
        "Fig. 6: max relative error against f_B in the epicentre γ ≤ 1/√n",
        "max relative error |f − f_B| / f_B (%)",
        [LobeKind::F4, LobeKind::F16, LobeKind::F416].map(|k| acc.rel(k)),
    )
}

fn fig7(study: &Study, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let acc = &study.accuracy;
    error_figure(
        dir,
        "fig7",
        "Fig. 7: max absolute error against f_B over γ ∈ [0, π/2]",
        "max absolute error |f − f_B| (lobe units, peak 1)",
        [LobeKind::F4, LobeKind::F16, LobeKind::F416].map(|k| acc.abs(k)),
    )
}

/// Shininess values of the Fig. 8 grid: `4, 12, …, 996` (125 columns).
pub fn fig8_shininess() -> Vec<u32> {
    (ERROR_N_MIN..=N_MAX).step_by(8).collect()
}

/// Angles of the Fig. 8 grid: 201 rows over `[0, π/2]`.
pub fn fig8_gamma() -> Vec<f64> {
    linspace(0.0, FRAC_PI_2, 201)
}

/// The bottom of Fig. 8's logarithmic colour scale.
const FIG8_FLOOR: f64 = 1e-4;

fn fig8(dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
    let (n, gamma) = (fig8_shininess(), fig8_gamma());
    let values = abs_error_surface(LobeKind::F416, &n, &gamma);
    let mut files = vec![write_csv(
        &dir.join("fig8.csv"),
        &["n", "gamma_rad", "abs_error"],
        n.iter().zip(&values).flat_map(|(&n, column)| {
            gamma
                .iter()
                .zip(column)
                .map(move |(&g, &v)| numbers([f64::from(n), g, v]))
        }),
    )?];
    let map = HeatMap {
        title: "Fig. 8: absolute error |f_416 − f_B| (published Chebyshev merge)".to_string(),
        x_label: "shininess n".to_string(),
        y_label: "angle γ between N and H (rad)".to_string(),
        colour_label: format!(
            "|f_416 − f_B|, log scale (< {FIG8_FLOOR:.0e} shown as {FIG8_FLOOR:.0e})"
        ),
        x: n.iter().map(|&n| f64::from(n)).collect(),
        y: gamma,
        values,
        // A linear scale is dominated by the largest errors (n = 4); a log scale shows the
        // main error band, down to a stated floor.
        scale: ColourScale::Log10 { floor: FIG8_FLOOR },
    };
    files.extend(map.render(&dir.join("fig8"))?);
    Ok(files)
}
