//! The explorer's speed, measured (not asserted): the time to recompute every plot's data for
//! four overlaid BRDFs after a parameter change, medians of repeated runs.

use crate::curves;
use crate::reflectance::Reflectance;
use crate::state::{Channel, GlobalControls, ViewSettings};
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

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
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
                curves::curve(r, &curves::lobe_grid(&globals, 19, 36), &globals, channel).map(drop)
            }),
        ),
        (
            "image-slice",
            Box::new(|r| curves::image_slice(r, &globals, &settings).map(drop)),
        ),
        (
            "albedo",
            Box::new(|r| curves::albedo_curve(r, &globals, &settings, channel).map(drop)),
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
            median_ms: median(times),
            runs: runs.max(1),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_plot_is_timed() {
        let timings = super::plot_timings(1).unwrap();
        assert_eq!(timings.len(), 7);
        assert!(
            timings
                .iter()
                .all(|t| t.median_ms.is_finite() && t.median_ms >= 0.0)
        );
    }
}
