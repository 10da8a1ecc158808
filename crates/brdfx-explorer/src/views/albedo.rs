//! Directional albedo over θ (Disney's "Albedo" view, with the strategies Disney left
//! unimplemented): `ρ(θ) = ∫ f cos θ_L dω_L` at the incident azimuth φi, by uniform, cosine,
//! BRDF or MIS sampling, with ±2 standard errors shaded; "resample" draws new samples.
//! Estimated again only when a BRDF, the channel or the view's settings change, a slice of
//! estimates per frame within [`crate::state::AppState::frame_budget`], so a slider drag
//! costs one slice and the curve sharpens while the user watches.

use super::{View, ViewContext};
use crate::albedo_curve::ProgressiveAlbedo;
use crate::ranges::ALBEDO_SAMPLES;
use crate::reflectance::Reflectance;
use crate::state::Channel;
use brdfx_core::albedo::AlbedoStrategy;
use egui_plot::{FilledArea, Legend, Line, Plot, PlotPoints};

/// Estimates added per angle and BRDF in one slice (a slice of 16 MIS estimates for four
/// BRDFs at 31 angles is about 4 000 samples).
pub const SLICE: usize = 16;

/// One BRDF's albedo curve as it is estimated.
struct AlbedoCurve {
    label: String,
    colour: egui::Color32,
    channel: Channel,
    reflectance: Reflectance,
    curve: ProgressiveAlbedo,
}

#[derive(Default)]
pub struct AlbedoView {
    /// The curves and what they were computed for.
    cache: Option<(String, Vec<AlbedoCurve>)>,
}

impl View for AlbedoView {
    fn name(&self) -> &'static str {
        "albedo"
    }

    fn title(&self) -> &'static str {
        "Albedo"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let s = &mut ctx.state.settings;
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("strategy")
                .selected_text(s.albedo_strategy.name())
                .show_ui(ui, |ui| {
                    for strategy in AlbedoStrategy::ALL {
                        ui.selectable_value(&mut s.albedo_strategy, strategy, strategy.name());
                    }
                });
            let label = ui.label("samples");
            ui.add(egui::DragValue::new(&mut s.albedo_samples).range(ALBEDO_SAMPLES.inclusive()))
                .labelled_by(label.id);
            if ui.button("resample").clicked() {
                s.albedo_seed = s.albedo_seed.wrapping_add(1);
            }
            if ui.button("×10 samples").clicked() {
                s.albedo_samples = (s.albedo_samples.saturating_mul(10)).min(ALBEDO_SAMPLES.max);
            }
        });
        let key = format!(
            "{:?}|{:?}|{:?}",
            ctx.state.settings,
            ctx.state.globals,
            ctx.state
                .plotted_entries()
                .map(|(_, e)| (
                    e.source.key().to_string(),
                    e.values.clone(),
                    e.channel_override,
                    e.colour,
                    e.label.clone()
                ))
                .collect::<Vec<_>>()
        );
        if self.cache.as_ref().is_none_or(|(k, _)| *k != key) {
            let (globals, settings) = (ctx.state.globals, ctx.state.settings.clone());
            let curves = ctx
                .plotted()
                .into_iter()
                .map(|p| AlbedoCurve {
                    label: p.label,
                    colour: p.colour,
                    channel: p.channel,
                    reflectance: p.reflectance,
                    curve: ProgressiveAlbedo::new(&globals, &settings),
                })
                .collect();
            self.cache = Some((key, curves));
        }
        let curves = &mut self.cache.as_mut().expect("made above").1;
        let start = web_time::Instant::now();
        loop {
            // A curve that fails (a `.brdf` file's GPU batch) is reported and dropped.
            curves.retain_mut(|c| match c.curve.advance(&c.reflectance, SLICE) {
                Ok(()) => true,
                Err(e) => {
                    ctx.state.report_error(format!("{}: {e}", c.label));
                    false
                }
            });
            let finished = curves.iter().all(|c| c.curve.is_finished());
            let out_of_time = ctx
                .state
                .frame_budget
                .is_some_and(|budget| start.elapsed() >= budget);
            if finished || out_of_time {
                break;
            }
        }
        if let Some((done, target)) = curves
            .iter()
            .filter(|c| !c.curve.is_finished())
            .map(|c| c.curve.progress())
            .min()
        {
            ui.label(format!(
                "estimating: {done} of {target} estimates per angle"
            ));
            ui.ctx().request_repaint();
        }
        Plot::new("albedo")
            .legend(Legend::default())
            .x_axis_label("θ (°)")
            .y_axis_label("albedo ρ")
            .include_y(0.0)
            .include_y(1.0)
            .show(ui, |plot_ui| {
                for c in curves.iter() {
                    let (label, colour) = (&c.label, &c.colour);
                    let points = c.curve.points(c.channel);
                    let xs: Vec<f64> = points.iter().map(|p| p.theta_deg).collect();
                    let low: Vec<f64> = points
                        .iter()
                        .map(|p| p.albedo - 2.0 * p.standard_error)
                        .collect();
                    let high: Vec<f64> = points
                        .iter()
                        .map(|p| p.albedo + 2.0 * p.standard_error)
                        .collect();
                    plot_ui.add(
                        FilledArea::new(format!("{label} ±2σ"), &xs, &low, &high)
                            .fill_color(colour.gamma_multiply(0.25)),
                    );
                    let line: Vec<[f64; 2]> =
                        points.iter().map(|p| [p.theta_deg, p.albedo]).collect();
                    plot_ui.line(
                        Line::new(label.clone(), PlotPoints::from(line))
                            .color(*colour)
                            .width(2.0),
                    );
                }
            });
    }
}
