//! Energy (ours; the paper never looks at it): the directional albedo
//! `ρ(θ) = ∫ f(L, V) cos θ_L dω_L` of `f_416` beside Blinn's `cos^n`, for a few `n`, written as
//! `energy.csv`, `energy.svg`, `energy.png` and a section of `report.md`.
//!
//! Both lobes are unnormalised (peak 1, `specular = 1`, `diffuse = 0`), so `ρ` falls roughly as
//! `1/n`; the top panel therefore shows `ρ(θ) / ρ_B(0)` at each `n`, the bottom one
//! `ρ_416 / ρ_B − 1`, the energy `f_416` gains or loses against the lobe it replaces. Estimates
//! are Monte Carlo by MIS ([`brdfx_core::albedo::estimate_albedo`], fixed seed) with their
//! standard errors in the CSV.

use crate::csv::{numbers, write_csv};
use crate::error::PaperError;
use crate::plot::{Figure, LineChart, PALETTE, Series, StackedCharts};
use brdfx_core::albedo::{AlbedoEstimate, AlbedoStrategy, estimate_albedo};
use brdfx_core::glam::Vec3;
use brdfx_core::models::find;
use plotters::prelude::SeriesLabelPosition;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The shininesses shown.
pub const SHININESS: [u32; 3] = [10, 120, 1000];
/// Directions drawn per estimate.
const SAMPLES: usize = 1 << 15;
/// The incident angles, degrees (89° rather than the horizon, where ρ = 0 by convention).
fn thetas() -> Vec<f64> {
    (0..=17).map(|k| 5.0 * k as f64).chain([88.0]).collect()
}

/// The albedo of one lobe model at one `n` over [`thetas`].
#[derive(Clone, Debug)]
struct AlbedoCurve {
    estimates: Vec<AlbedoEstimate>,
}

impl AlbedoCurve {
    fn of(model_id: &str, n: u32, thetas: &[f64]) -> Self {
        let info = find(model_id).expect("the lobe models are registered");
        let mut values = info.defaults();
        values
            .set_text("n", &n.to_string())
            .expect("n is within the declared range");
        let model = info.instantiate(&values).expect("defaults build");
        let estimates = thetas
            .iter()
            .map(|t| {
                let t = t.to_radians() as f32;
                let v = Vec3::new(t.sin(), 0.0, t.cos());
                estimate_albedo(model.as_ref(), v, SAMPLES, AlbedoStrategy::Mis, n)
            })
            .collect();
        Self { estimates }
    }

    /// The red channel (the lobes are grey).
    fn value(&self, i: usize) -> f64 {
        f64::from(self.estimates[i].mean.x)
    }

    fn error(&self, i: usize) -> f64 {
        f64::from(self.estimates[i].standard_error.x)
    }
}

/// `ρ` of Blinn and `f_416` at every [`SHININESS`] and angle.
#[derive(Clone, Debug)]
pub struct Energy {
    thetas: Vec<f64>,
    /// `(n, Blinn, f_416)`.
    curves: Vec<(u32, AlbedoCurve, AlbedoCurve)>,
}

impl Energy {
    /// Estimates every curve (about 3.5 million evaluations).
    pub fn run() -> Self {
        let thetas = thetas();
        let curves = SHININESS
            .iter()
            .map(|&n| {
                (
                    n,
                    AlbedoCurve::of("blinn", n, &thetas),
                    AlbedoCurve::of("f416", n, &thetas),
                )
            })
            .collect();
        Self { thetas, curves }
    }

    /// Writes `energy.csv`, `energy.svg` and `energy.png` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, PaperError> {
        let mut header = vec!["theta_deg".to_string()];
        for (n, _, _) in &self.curves {
            for column in ["blinn", "blinn_stderr", "f416", "f416_stderr"] {
                header.push(format!("{column}_n{n}"));
            }
        }
        let header: Vec<&str> = header.iter().map(String::as_str).collect();
        let rows = self.thetas.iter().enumerate().map(|(i, &t)| {
            let mut row = vec![t];
            for (_, b, f) in &self.curves {
                row.extend([b.value(i), b.error(i), f.value(i), f.error(i)]);
            }
            numbers(row)
        });
        let mut files = vec![write_csv(&dir.join("energy.csv"), &header, rows)?];
        files.extend(self.chart().render(&dir.join("energy"))?);
        Ok(files)
    }

    fn chart(&self) -> StackedCharts {
        let points = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
            self.thetas
                .iter()
                .enumerate()
                .map(|(i, &t)| (t, f(i)))
                .collect()
        };
        let mut relative = Vec::new();
        let mut ratio = Vec::new();
        let mut spread = 0.0f64;
        for (k, (n, b, f)) in self.curves.iter().enumerate() {
            let colour = PALETTE[k % PALETTE.len()];
            let peak = b.value(0);
            relative.push(Series {
                label: format!("Blinn, n = {n}"),
                points: points(&|i| b.value(i) / peak),
                colour,
                dashed: false,
            });
            relative.push(Series {
                label: format!("f_416, n = {n}"),
                points: points(&|i| f.value(i) / peak),
                colour,
                dashed: true,
            });
            let gain = points(&|i| 100.0 * (f.value(i) / b.value(i) - 1.0));
            spread = gain.iter().fold(spread, |m, p| m.max(p.1.abs()));
            ratio.push(Series {
                label: format!("n = {n}"),
                points: gain,
                colour,
                dashed: false,
            });
        }
        let peak = relative
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(1.0f64, f64::max);
        StackedCharts {
            panels: vec![
                (
                    LineChart {
                        title: "Energy (ours): directional albedo of f_416 and Blinn".to_string(),
                        x_label: "incident angle θ (degrees)".to_string(),
                        y_label: "ρ(θ) / ρ_Blinn(0) at the same n".to_string(),
                        x_range: 0.0..90.0,
                        y_range: 0.0..1.1 * peak,
                        series: relative,
                        legend_position: SeriesLabelPosition::UpperRight,
                        log_x: false,
                    },
                    4,
                ),
                (
                    LineChart {
                        title: "energy of f_416 against Blinn".to_string(),
                        x_label: "incident angle θ (degrees)".to_string(),
                        y_label: "ρ_416 / ρ_B − 1 (%)".to_string(),
                        x_range: 0.0..90.0,
                        y_range: -1.1 * spread.max(0.1)..1.1 * spread.max(0.1),
                        series: ratio,
                        legend_position: SeriesLabelPosition::LowerLeft,
                        log_x: false,
                    },
                    3,
                ),
            ],
        }
    }

    /// The report's section: `ρ` at normal and grazing incidence and the ratio, per `n`.
    pub fn markdown(&self) -> String {
        let last = self.thetas.len() - 1;
        let mut out = format!(
            "`energy.png` shows the directional albedo `ρ(θ) = ∫ f cos θ_L dω_L` of the \
             unnormalised lobes (peak 1) by MIS, {SAMPLES} directions per value (standard errors \
             in `energy.csv`).\n\n\
             | n | ρ_B(0°) | ρ_416(0°) | ρ_416/ρ_B − 1 at 0° | ρ_B({t:.0}°) | ρ_416({t:.0}°) | ρ_416/ρ_B − 1 at {t:.0}° |\n\
             |---|---|---|---|---|---|---|\n",
            t = self.thetas[last]
        );
        for (n, b, f) in &self.curves {
            let gain = |i: usize| 100.0 * (f.value(i) / b.value(i) - 1.0);
            writeln!(
                out,
                "| {n} | {:.4e} ± {:.1e} | {:.4e} ± {:.1e} | {:+.2} % | {:.4e} ± {:.1e} | {:.4e} ± {:.1e} | {:+.2} % |",
                b.value(0),
                b.error(0),
                f.value(0),
                f.error(0),
                gain(0),
                b.value(last),
                b.error(last),
                f.value(last),
                f.error(last),
                gain(last),
            )
            .expect("writing to a String cannot fail");
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blinns_albedo_at_normal_incidence_matches_the_closed_form() {
        // At V = N, N·H = cos(θ_L/2), so ρ_B(0) = 2π ∫₀^{π/2} cos^n(θ/2) cos θ sin θ dθ.
        // Independent value by the midpoint rule in f64 (n = 10): 1.500671 (Python:
        // sum(2*pi*cos(t/2)**10*cos(t)*sin(t)*h for t in midpoints of [0, pi/2], 10^6 cells)).
        let curve = AlbedoCurve::of("blinn", 10, &[0.0]);
        let (value, error) = (curve.value(0), curve.error(0));
        let reference = {
            let cells = 100_000;
            let h = std::f64::consts::FRAC_PI_2 / cells as f64;
            (0..cells)
                .map(|k| {
                    let t = (k as f64 + 0.5) * h;
                    2.0 * std::f64::consts::PI * (t / 2.0).cos().powi(10) * t.cos() * t.sin() * h
                })
                .sum::<f64>()
        };
        assert!((reference - 1.500_671).abs() < 1e-5, "{reference}");
        assert!(
            (value - reference).abs() < 4.0 * error + 1e-4,
            "{value} ± {error}"
        );
    }

    #[test]
    fn the_section_has_one_row_per_shininess() {
        let energy = Energy {
            thetas: vec![0.0, 88.0],
            curves: SHININESS
                .iter()
                .map(|&n| {
                    (
                        n,
                        AlbedoCurve::of("blinn", n, &[0.0, 88.0]),
                        AlbedoCurve::of("f416", n, &[0.0, 88.0]),
                    )
                })
                .collect(),
        };
        let text = energy.markdown();
        for n in SHININESS {
            assert!(text.contains(&format!("\n| {n} |")), "{text}");
        }
        assert!(!text.contains("NaN"), "{text}");
    }
}
