//! The render benchmark: the default teapot at `size × size`, one sample per pixel, one point
//! light, for a list of models, timed in the same run (medians of repeated frames), with the
//! cost split into visibility (the frame with shading replaced by a constant) and shading.
//!
//! Used by `brdfx bench` and by the criterion bench `benches/render.rs` (through
//! [`bench_scene`]).

use crate::raster::{bin_into_bands, setup_triangles};
use crate::render::{BAND_HEIGHT, PreparedScene, RenderError, RenderOptions};
use crate::scene::Scene;
use crate::shade::ShadingMode;
use brdfx_core::timing::median;
use serde::Serialize;
use std::time::Instant;

/// The benchmark scene: the default teapot with `model` at its defaults (`n = 120` for the
/// paper's lobes), `size × size`, one sample per pixel.
pub fn bench_scene(size: u32, model: &str) -> Result<Scene, RenderError> {
    let mut scene = Scene::default_teapot();
    scene.set_size(size, size)?;
    scene.set_model(model)?;
    scene.samples_per_pixel = 1;
    Ok(scene)
}

/// One model's frame time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameTiming {
    pub model: String,
    pub width: u32,
    pub height: u32,
    /// Median wall time of a whole frame (setup, visibility, shading, frame buffer), ms.
    pub median_ms: f64,
    /// The fastest frame, ms.
    pub min_ms: f64,
    /// `median_ms` over the first model's.
    pub ratio_to_first: f64,
    /// Median frame time of the same model with shading replaced by a constant: the cost of
    /// setup, visibility and the frame buffer, ms.
    pub visibility_ms: f64,
    /// Median time of the triangle setup and binning alone (part of `visibility_ms`), ms.
    pub setup_ms: f64,
    /// `median_ms − visibility_ms`: what the shading costs, ms.
    pub shading_ms: f64,
    /// Pixels shaded (covered by the teapot).
    pub shaded_pixels: usize,
    /// Shading cost per shaded pixel, wall-clock ns (all threads together).
    pub shading_ns_per_pixel: f64,
    /// Threads rayon used.
    pub threads: usize,
}

/// Times `models` on the `size × size` teapot, all in this run: after one warm-up frame of
/// each, `repeats` rounds in which every model renders once with its shading and once with the
/// shading replaced by a constant, so slow spells of a busy machine hit all of them alike.
pub fn bench_frames(
    size: u32,
    models: &[&str],
    repeats: usize,
) -> Result<Vec<FrameTiming>, RenderError> {
    if models.is_empty() {
        return Ok(Vec::new());
    }
    let repeats = repeats.max(1);
    let quiet = |_: f32| {};
    let constant = RenderOptions {
        shading: ShadingMode::Constant,
        aux: false,
        ..Default::default()
    };
    let scenes = models
        .iter()
        .map(|m| bench_scene(size, m))
        .collect::<Result<Vec<_>, _>>()?;
    let prepared = scenes
        .iter()
        .map(PreparedScene::new)
        .collect::<Result<Vec<_>, _>>()?;
    let time = |p: &PreparedScene, options: RenderOptions| {
        let start = Instant::now();
        std::hint::black_box(p.render(options, &quiet));
        1e3 * start.elapsed().as_secs_f64()
    };
    for p in &prepared {
        time(p, RenderOptions::default());
        time(p, constant);
    }
    let mut setup = Vec::with_capacity(repeats);
    let mut full = vec![Vec::with_capacity(repeats); models.len()];
    let mut visibility = vec![Vec::with_capacity(repeats); models.len()];
    let camera = &scenes[0].camera;
    for _ in 0..repeats {
        let start = Instant::now();
        let setups = setup_triangles(&prepared[0].mesh, camera);
        std::hint::black_box(bin_into_bands(&setups, camera.height, BAND_HEIGHT));
        setup.push(1e3 * start.elapsed().as_secs_f64());
        for (i, p) in prepared.iter().enumerate() {
            visibility[i].push(time(p, constant));
            full[i].push(time(p, RenderOptions::default()));
        }
    }
    let coverage = prepared[0].render(
        RenderOptions {
            shading: ShadingMode::Constant,
            aux: true,
            ..Default::default()
        },
        &quiet,
    );
    let shaded_pixels = coverage
        .aux
        .as_ref()
        .map_or(0, |a| a.coverage.iter().filter(|&&c| c > 0.0).count());
    let setup_ms = median(&mut setup);
    let mut timings: Vec<FrameTiming> = Vec::new();
    for (i, model) in models.iter().enumerate() {
        let min_ms = full[i].iter().copied().fold(f64::INFINITY, f64::min);
        let median_ms = median(&mut full[i]);
        let visibility_ms = median(&mut visibility[i]);
        let shading_ms = median_ms - visibility_ms;
        let first = timings.first().map_or(median_ms, |t| t.median_ms);
        timings.push(FrameTiming {
            model: model.to_string(),
            width: size,
            height: size,
            median_ms,
            min_ms,
            ratio_to_first: median_ms / first,
            visibility_ms,
            setup_ms,
            shading_ms,
            shaded_pixels,
            shading_ns_per_pixel: 1e6 * shading_ms / shaded_pixels.max(1) as f64,
            threads: rayon::current_num_threads(),
        });
    }
    Ok(timings)
}

/// A plain-text table of the timings (for `brdfx bench`).
pub fn timing_table(timings: &[FrameTiming]) -> String {
    let mut out = String::from(
        "model        median ms   min ms   ratio   visibility ms   (setup ms)   shading ms   shading ns/px\n",
    );
    for t in timings {
        out.push_str(&format!(
            "{:<12} {:>9.2} {:>8.2} {:>7.3} {:>15.2} {:>12.2} {:>12.2} {:>15.1}\n",
            t.model,
            t.median_ms,
            t.min_ms,
            t.ratio_to_first,
            t.visibility_ms,
            t.setup_ms,
            t.shading_ms,
            t.shading_ns_per_pixel
        ));
    }
    if let Some(t) = timings.first() {
        out.push_str(&format!(
            "{}x{} teapot, 1 sample/pixel, 1 point light, {} shaded pixels, {} threads\n",
            t.width, t.height, t.shaded_pixels, t.threads
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bench_runs_on_a_small_frame() {
        let t = bench_frames(32, &["blinn", "f416"], 2).unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!(t[0].ratio_to_first, 1.0);
        assert!(t.iter().all(|t| t.median_ms > 0.0 && t.shaded_pixels > 0));
        assert!(timing_table(&t).contains("f416"));
        assert!(bench_frames(32, &["nope"], 1).is_err());
        assert!(bench_frames(32, &[], 1).unwrap().is_empty());
    }
}
