//! The convergence study of the environment's sampling strategies: a sphere under the
//! built-in sky (a sun 10⁴ times brighter than the zenith, see [`crate::environment::sky`]),
//! rendered with [`Sampling::Brdf`], [`Sampling::Light`] and [`Sampling::Mis`] at
//! 1, 2, 4, … samples per pixel, each frame's RMSE measured against a reference of many
//! samples (MIS, another seed). Progressive rendering gives every count from one render, with
//! the elapsed time at each, so the same data answer "equal samples" and "equal time".
//!
//! RMSE is over the pixels the sphere covers entirely in the reference (edges and background
//! do not depend on the strategy) and over the three channels, in W·m⁻²·sr⁻¹.

use crate::environment::{Environment, EnvironmentSource, Sky};
use crate::ibl::Sampling;
use crate::output::Frame;
use crate::render::{PreparedScene, RenderError, RenderOptions};
use crate::scene::Scene;
use glam::Vec3;
use std::time::Instant;

/// A material of the study: a model id and its parameters as `NAME=VALUE`.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyMaterial {
    pub label: &'static str,
    pub model: &'static str,
    pub params: &'static [&'static str],
}

/// The study's two materials: rough GGX (α = 0.5) and shiny `f_416` (n = 1000), specular
/// only (no diffuse term).
pub const STUDY_MATERIALS: [StudyMaterial; 2] = [
    StudyMaterial {
        label: "rough GGX α=0.5",
        model: "ggx",
        params: &["alpha=0.5", "diffuse=0"],
    },
    StudyMaterial {
        label: "shiny f416 n=1000",
        model: "f416",
        params: &["n=1000", "diffuse=0"],
    },
];

/// What to render.
#[derive(Clone, Debug, PartialEq)]
pub struct StudySettings {
    /// Image side, pixels.
    pub size: u32,
    /// Samples per pixel of the reference.
    pub reference_spp: u32,
    /// The largest count of the strategies' sweep (counts are the powers of two up to it).
    pub max_spp: u32,
    pub seed: u32,
}

impl Default for StudySettings {
    fn default() -> Self {
        Self {
            size: 64,
            reference_spp: 16384,
            max_spp: 1024,
            seed: 1,
        }
    }
}

/// One frame of the sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StudyPoint {
    pub spp: u32,
    /// Seconds from the start of the render to this frame.
    pub seconds: f64,
    pub rmse: f64,
}

/// One material's results.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialResult {
    pub material: StudyMaterial,
    pub reference_seconds: f64,
    /// Pixels in the RMSE.
    pub pixels: usize,
    /// RMS of the reference's covered pixels (the scale the RMSE is to be read against).
    pub reference_rms: f64,
    /// Per strategy, in [`Sampling::ALL`] order, the sweep.
    pub sweeps: Vec<(Sampling, Vec<StudyPoint>)>,
}

impl MaterialResult {
    /// The RMSE a strategy reaches in `seconds`, by log–log interpolation between the sweep's
    /// frames, or extrapolation with slope −½ (Monte Carlo's rate) beyond them; `None` before
    /// its first frame.
    pub fn rmse_at_time(&self, sampling: Sampling, seconds: f64) -> Option<f64> {
        let points = &self.sweeps.iter().find(|(s, _)| *s == sampling)?.1;
        let first = points.first()?;
        if seconds < first.seconds {
            return None;
        }
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            if seconds <= b.seconds && b.seconds > a.seconds {
                let t = (seconds.ln() - a.seconds.ln()) / (b.seconds.ln() - a.seconds.ln());
                return Some((a.rmse.ln() + t * (b.rmse.ln() - a.rmse.ln())).exp());
            }
        }
        let last = points.last()?;
        Some(last.rmse * (last.seconds / seconds).sqrt())
    }
}

/// The scene of the study: the unit sphere seen from `+Z` under the default sky, no other
/// light, no shadows (the sphere is convex).
pub fn study_scene(material: &StudyMaterial, size: u32, spp: u32) -> Result<Scene, RenderError> {
    let mut scene = Scene::default_teapot();
    scene.set_mesh("sphere");
    scene.set_model(material.model)?;
    for assignment in material.params {
        scene.set_param_assignment(assignment)?;
    }
    scene.set_size(size, size)?;
    scene.camera.position = Vec3::new(0.0, 0.0, 5.0);
    scene.camera.look_at = Vec3::ZERO;
    scene.lights.clear();
    scene.environment = Some(Environment::new(EnvironmentSource::Sky(Sky::default())));
    scene.samples_per_pixel = spp;
    scene.validate()?;
    Ok(scene)
}

/// RMSE of `frame` against `reference` over `pixels`.
pub fn rmse(frame: &Frame, reference: &Frame, pixels: &[usize]) -> f64 {
    let sum: f64 = pixels
        .iter()
        .map(|&k| {
            (0..3)
                .map(|c| (frame.pixels[k][c] as f64 - reference.pixels[k][c] as f64).powi(2))
                .sum::<f64>()
        })
        .sum();
    (sum / (3 * pixels.len().max(1)) as f64).sqrt()
}

/// Runs the study; `note` receives a line before each render.
pub fn convergence_study(
    settings: &StudySettings,
    note: &dyn Fn(&str),
) -> Result<Vec<MaterialResult>, RenderError> {
    let quiet = |_: f32| {};
    let counts: Vec<u32> = (0..=settings.max_spp.max(1).ilog2())
        .map(|k| 1 << k)
        .collect();
    let max_spp = *counts.last().expect("at least one count");
    STUDY_MATERIALS
        .iter()
        .map(|material| {
            note(&format!(
                "{}: reference, {} spp at {}²",
                material.label, settings.reference_spp, settings.size
            ));
            let scene = study_scene(material, settings.size, settings.reference_spp)?;
            let prepared = PreparedScene::new(&scene)?;
            let start = Instant::now();
            let reference = prepared.render(
                RenderOptions {
                    aux: true,
                    sampling: Sampling::Mis,
                    seed: settings.seed.wrapping_add(0x9e37_79b9),
                    ..Default::default()
                },
                &quiet,
            );
            let reference_seconds = start.elapsed().as_secs_f64();
            let coverage = &reference.aux.as_ref().expect("aux was asked for").coverage;
            let pixels: Vec<usize> = (0..coverage.len())
                .filter(|&k| coverage[k] > 0.999_999)
                .collect();
            let reference_rms = rmse(
                &Frame::black(reference.width, reference.height),
                &reference,
                &pixels,
            );
            let scene = study_scene(material, settings.size, max_spp)?;
            let prepared = PreparedScene::new(&scene)?;
            let sweeps = Sampling::ALL
                .iter()
                .map(|&sampling| {
                    note(&format!(
                        "{}: {sampling}, 1 … {max_spp} spp",
                        material.label
                    ));
                    let mut points = Vec::new();
                    let start = Instant::now();
                    prepared.render_progressive(
                        RenderOptions {
                            sampling,
                            seed: settings.seed,
                            ..Default::default()
                        },
                        &counts,
                        &mut |spp, frame| {
                            let seconds = start.elapsed().as_secs_f64();
                            points.push(StudyPoint {
                                spp,
                                seconds,
                                rmse: rmse(frame, &reference, &pixels),
                            });
                        },
                        &quiet,
                    );
                    (sampling, points)
                })
                .collect();
            Ok(MaterialResult {
                material: material.clone(),
                reference_seconds,
                pixels: pixels.len(),
                reference_rms,
                sweeps,
            })
        })
        .collect()
}

/// The renderer's rate under image-based lighting: `spp` samples per pixel of the rough
/// study scene at `size²`, per strategy; `(strategy, seconds, shaded samples per second)`,
/// counting one shaded sample per covered pixel and sample (MIS's holds two directions).
pub fn ibl_throughput(
    size: u32,
    spp: u32,
    seed: u32,
) -> Result<Vec<(Sampling, f64, f64)>, RenderError> {
    let scene = study_scene(&STUDY_MATERIALS[0], size, spp)?;
    let prepared = PreparedScene::new(&scene)?;
    let quiet = |_: f32| {};
    Sampling::ALL
        .iter()
        .map(|&sampling| {
            let options = RenderOptions {
                aux: true,
                sampling,
                seed,
                ..Default::default()
            };
            let start = Instant::now();
            let frame = prepared.render(options, &quiet);
            let seconds = start.elapsed().as_secs_f64();
            let covered: f64 = frame
                .aux
                .as_ref()
                .expect("aux")
                .coverage
                .iter()
                .map(|&c| c as f64)
                .sum();
            Ok((sampling, seconds, covered * spp as f64 / seconds))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tiny_study_runs_and_errors_fall() {
        let settings = StudySettings {
            size: 12,
            reference_spp: 256,
            max_spp: 16,
            seed: 3,
        };
        let results = convergence_study(&settings, &|_| {}).unwrap();
        assert_eq!(results.len(), 2);
        for r in &results {
            assert!(r.pixels > 20, "{}", r.pixels);
            for (sampling, points) in &r.sweeps {
                assert_eq!(
                    points.iter().map(|p| p.spp).collect::<Vec<_>>(),
                    vec![1, 2, 4, 8, 16]
                );
                assert!(points.iter().all(|p| p.rmse.is_finite() && p.seconds > 0.0));
                assert!(points[4].rmse < points[0].rmse, "{sampling}: {points:?}");
            }
            let t = r.sweeps[2].1[2].seconds;
            let at = r.rmse_at_time(Sampling::Mis, t).unwrap();
            assert!((at / r.sweeps[2].1[2].rmse - 1.0).abs() < 1e-9);
        }
    }
}
