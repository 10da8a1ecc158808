//! The explorer's speed, measured (not asserted): the time to recompute every plot's data for
//! four overlaid BRDFs after a parameter change, medians of repeated runs (the albedo view is
//! timed twice: the slice a change costs in its first frame, and the finished curve); whole
//! frames drawn headless through egui's wgpu renderer and read back ([`frame_timings`]); and
//! frames of the real window, presented by eframe as a user sees them ([`window_timings`]).

use crate::albedo_curve::{ProgressiveAlbedo, albedo_curve};
use crate::curves;
use crate::reflectance::Reflectance;
use crate::state::{Channel, GlobalControls, ViewSettings};
use brdfx_core::timing::median;
use std::time::Instant;

/// The four BRDFs of the benchmark: the paper's pair and two microfacet models.
pub const MODELS: [&str; 4] = ["f416", "blinn", "ggx", "cook_torrance"];

/// One plot's recompute time for the four BRDFs.
#[derive(Clone, Debug)]
pub struct PlotTiming {
    pub plot: &'static str,
    pub median_ms: f64,
    pub runs: usize,
}

/// Times each plot's data for [`MODELS`] with default settings, `runs` times each.
pub fn plot_timings(runs: usize) -> Result<Vec<PlotTiming>, String> {
    let models: Vec<Reflectance> = MODELS
        .iter()
        .map(|id| {
            brdfx_core::models::lookup(id)
                .map(|info| Reflectance::Cpu(std::sync::Arc::from(info.default_model())))
                .map_err(|e| e.to_string())
        })
        .collect::<Result<_, _>>()?;
    let globals = GlobalControls::default();
    let settings = ViewSettings::default();
    let channel = Channel::Luminance;
    type Work<'a> = Box<dyn Fn(&Reflectance) -> Result<(), String> + 'a>;
    let plots: Vec<(&'static str, Work)> = vec![
        (
            "polar",
            Box::new(|r| curves::curve(r, &curves::polar(&globals), &globals, channel).map(drop)),
        ),
        (
            "theta-v",
            Box::new(|r| {
                curves::curve(r, &curves::theta_v(&globals, 180.0), &globals, channel).map(drop)
            }),
        ),
        (
            "theta-h",
            Box::new(|r| {
                curves::curve(r, &curves::theta_h(&settings), &globals, channel).map(drop)
            }),
        ),
        (
            "theta-d",
            Box::new(|r| {
                curves::curve(r, &curves::theta_d(&settings), &globals, channel).map(drop)
            }),
        ),
        (
            "lobe-3d",
            Box::new(|r| {
                use crate::views::lobe_3d::{RINGS, SEGMENTS};
                let grid = curves::lobe_grid(&globals, RINGS, SEGMENTS);
                curves::curve(r, &grid, &globals, channel).map(drop)
            }),
        ),
        (
            "image-slice",
            Box::new(|r| {
                let pairs = curves::slice_pairs(&settings);
                curves::image_slice(r, &pairs, &globals).map(drop)
            }),
        ),
        (
            "albedo-slice",
            Box::new(|r| {
                let mut curve = ProgressiveAlbedo::new(&globals, &settings);
                curve.advance(r, crate::views::albedo::SLICE)
            }),
        ),
        (
            "albedo-finished",
            Box::new(|r| albedo_curve(r, &globals, &settings, channel).map(drop)),
        ),
    ];
    let mut out = Vec::new();
    for (plot, work) in plots {
        let mut times = Vec::with_capacity(runs);
        for _ in 0..runs.max(1) {
            let start = Instant::now();
            for m in &models {
                work(m)?;
            }
            times.push(start.elapsed().as_secs_f64() * 1e3);
        }
        out.push(PlotTiming {
            plot,
            median_ms: median(&mut times),
            runs: runs.max(1),
        });
    }
    Ok(out)
}

/// Frame times of the whole window, milliseconds.
#[derive(Clone, Copy, Debug)]
pub struct FrameTiming {
    pub median_ms: f64,
    pub p99_ms: f64,
    pub frames: usize,
}

/// The 99th percentile of `xs` (nearest rank; sorts them); NaN for none, as
/// [`brdfx_core::timing::median`].
fn percentile_99(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    let rank = ((xs.len() as f64) * 0.99).ceil() as usize;
    rank.checked_sub(1)
        .and_then(|k| xs.get(k))
        .copied()
        .unwrap_or(f64::NAN)
}

/// Times `frames` frames of the whole explorer at 1280 × 800 showing `view` (and `beside`
/// it), four BRDFs loaded, each frame after a change of `f416`'s `n` (so every view computes
/// again), laid out, painted and read back by egui's wgpu renderer without a window.
/// Read-back is included, so a window's real frame is at most this.
pub fn frame_timings(
    view: &str,
    beside: Option<&str>,
    frames: usize,
) -> Result<FrameTiming, String> {
    let files: Vec<String> = MODELS.iter().map(|m| m.to_string()).collect();
    let mut app = crate::ExplorerApp::new(&files);
    app.state.active_view = view.to_string();
    app.state.second_view = beside.map(str::to_string);
    let mut harness = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .wgpu()
        .build_ui_state(|ui, app: &mut crate::ExplorerApp| app.show(ui), app);
    harness.run_steps(2);
    harness.render()?;
    let mut times = Vec::with_capacity(frames);
    for k in 0..frames.max(1) {
        let n = if k % 2 == 0 { 200.0 } else { 120.0 };
        harness.state_mut().state.entries[0].set("n", brdfx_core::ParamValue::Float(n))?;
        let start = Instant::now();
        harness.step();
        harness.render()?;
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    Ok(FrameTiming {
        median_ms: median(&mut times),
        p99_ms: percentile_99(&mut times),
        frames: frames.max(1),
    })
}

/// What [`window_timings`] shows, in order: a view (and the one beside it) for some frames.
pub const WINDOW_PLAN: [(&str, Option<&str>, usize); 4] = [
    ("polar", None, 60),
    ("lit-sphere", None, 30),
    ("lit-object", None, 30),
    ("lobe-3d", None, 30),
];

/// Frames of each step of [`WINDOW_PLAN`] not timed (the view's first renders).
const WARM_UP_FRAMES: usize = 5;

/// The explorer in its window, timed: each frame changes `f416`'s `n` (so every view
/// computes again) and asks for the next; the time between frames is what a user waits
/// for each change (layout, drawing, presentation).
struct WindowBench {
    app: crate::ExplorerApp,
    step: usize,
    frame: usize,
    last: Option<Instant>,
    times: Vec<f64>,
    results: std::sync::Arc<std::sync::Mutex<Vec<(String, FrameTiming)>>>,
}

impl eframe::App for WindowBench {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let now = Instant::now();
        let Some(&(view, beside, frames)) = WINDOW_PLAN.get(self.step) else {
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
            return;
        };
        if let Some(last) = self.last.replace(now)
            && self.frame > WARM_UP_FRAMES
        {
            self.times
                .push(now.duration_since(last).as_secs_f64() * 1e3);
        }
        if self.frame == 0 {
            self.app.state.active_view = view.to_string();
            self.app.state.second_view = beside.map(str::to_string);
        }
        let n = if self.frame.is_multiple_of(2) {
            200.0
        } else {
            120.0
        };
        if let Some(entry) = self.app.state.entries.first_mut() {
            let _ = entry.set("n", brdfx_core::ParamValue::Float(n));
        }
        self.app.show(ui);
        self.frame += 1;
        if self.frame > WARM_UP_FRAMES + frames {
            let name = beside.map_or(view.to_string(), |b| format!("{view}+{b}"));
            let timing = FrameTiming {
                median_ms: median(&mut self.times.clone()),
                p99_ms: percentile_99(&mut self.times),
                frames: self.times.len(),
            };
            self.results
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .push((name, timing));
            (self.step, self.frame, self.times) = (self.step + 1, 0, Vec::new());
            self.last = None;
        }
        ui.ctx().request_repaint();
    }
}

/// Opens the explorer's real window (1280 × 800, drawn by eframe's `renderer`), shows each
/// view of [`WINDOW_PLAN`] with four BRDFs for its frames, each frame after a change of
/// `f416`'s `n`, closes it, and returns the time between frames per view. Needs a display
/// (on a headless machine: Xvfb).
pub fn window_timings(renderer: eframe::Renderer) -> Result<Vec<(String, FrameTiming)>, String> {
    let files: Vec<String> = MODELS.iter().map(|m| m.to_string()).collect();
    let results = std::sync::Arc::default();
    let bench = WindowBench {
        app: crate::ExplorerApp::new(&files),
        step: 0,
        frame: 0,
        last: None,
        times: Vec::new(),
        results: std::sync::Arc::clone(&results),
    };
    crate::run_app(Box::new(bench), renderer)?;
    let timings = std::mem::take(
        &mut *results
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner),
    );
    if timings.len() < WINDOW_PLAN.len() {
        return Err("the explorer's window closed before every view was timed".to_string());
    }
    Ok(timings)
}

#[cfg(test)]
mod tests {
    #[test]
    fn an_empty_list_of_times_is_nan_not_a_panic() {
        assert!(super::percentile_99(&mut []).is_nan());
        assert!(brdfx_core::timing::median(&mut []).is_nan());
        // Nearest rank: the 99th of 1..=100 is 99, of one time that time.
        let mut hundred: Vec<f64> = (1..=100).rev().map(f64::from).collect();
        assert_eq!(super::percentile_99(&mut hundred), 99.0);
        assert_eq!(super::percentile_99(&mut [7.0]), 7.0);
    }

    #[test]
    fn the_window_bench_shows_views_the_explorer_has() {
        let views = crate::views::all_views();
        let names: Vec<&str> = views.iter().map(|v| v.name()).collect();
        for (view, beside, frames) in super::WINDOW_PLAN {
            assert!(names.contains(&view), "{view}");
            assert!(beside.is_none_or(|b| names.contains(&b)));
            assert!(frames > 0);
        }
    }

    #[test]
    fn every_plot_is_timed() {
        let timings = super::plot_timings(1).unwrap();
        assert_eq!(timings.len(), 8);
        assert!(
            timings
                .iter()
                .all(|t| t.median_ms.is_finite() && t.median_ms >= 0.0)
        );
    }
}
