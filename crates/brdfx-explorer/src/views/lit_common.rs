//! What the lit views share: which BRDF they draw, exposure and gamma, and drawing the
//! progressive image.

use super::ViewContext;
use crate::entry::BrdfEntry;
use crate::lit::{Device, LitImage, MAX_FRAMES};
use brdfx_render::Scene;

/// Which of the plotted BRDFs a lit view draws (one at a time, as Disney's lit views).
#[derive(Default)]
pub struct LitTarget {
    /// The index in the entries, if the user picked one that is still plotted.
    chosen: Option<usize>,
}

impl LitTarget {
    /// A combo over the plotted entries; the chosen index, or the first plotted one.
    pub fn choose(&mut self, ui: &mut egui::Ui, ctx: &ViewContext<'_>) -> Option<usize> {
        let plotted: Vec<(usize, String)> = ctx
            .state
            .plotted_entries()
            .map(|(i, e)| (i, e.label.clone()))
            .collect();
        let first = plotted.first()?.0;
        let mut current = self
            .chosen
            .filter(|c| plotted.iter().any(|(i, _)| i == c))
            .unwrap_or(first);
        let label = plotted
            .iter()
            .find(|(i, _)| *i == current)
            .map_or(String::new(), |(_, l)| l.clone());
        egui::ComboBox::from_label("BRDF drawn")
            .selected_text(label)
            .show_ui(ui, |ui| {
                for (i, l) in &plotted {
                    ui.selectable_value(&mut current, *i, l);
                }
            });
        self.chosen = Some(current);
        Some(current)
    }
}

/// Exposure and gamma sliders of the lit views.
pub fn exposure_controls(ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
    let s = &mut ctx.state.settings;
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(&mut s.lit_exposure, -10.0..=10.0).text("exposure (stops)"));
        ui.add(egui::Slider::new(&mut s.lit_gamma, 1.0..=3.0).text("gamma"));
    });
}

/// What identifies a lit image: the scene, the BRDF's source and values, and `extra`.
pub fn scene_key(scene: &Scene, entry: &BrdfEntry, extra: &[&str]) -> String {
    format!(
        "{:?}|{:?}|{:?}|{:?}|{extra:?}",
        scene.camera, scene.lights, scene.environment, scene.object
    ) + entry.source.key()
        + &format!("{:?}", entry.values)
}

/// Renders one more frame of `entry` in `scene` into `image` and shows it at its pixel size;
/// the image's response (click and drag sense) where it was drawn.
pub fn draw(
    ui: &mut egui::Ui,
    ctx: &mut ViewContext<'_>,
    image: &mut LitImage,
    index: usize,
    key: String,
    scene: &Scene,
    progressive: bool,
) -> Option<egui::Response> {
    let sampling = ctx.state.settings.object_sampling;
    let result = image.update(
        key,
        scene,
        &mut ctx.state.entries[index],
        ctx.gpu,
        sampling,
        progressive,
    );
    match result {
        Ok(Some(notice)) => ctx.state.report_notice(notice),
        Ok(None) => {}
        Err(e) => {
            ctx.state.report_error(e);
            return None;
        }
    }
    if image.frames == 0 {
        return None;
    }
    let device = match image.device {
        Some(Device::Gpu) => "GPU",
        _ => "CPU",
    };
    ui.label(format!("{} frame(s), {device}", image.frames));
    if progressive && image.frames < MAX_FRAMES {
        ui.ctx().request_repaint();
    }
    let (exposure, gamma) = (
        ctx.state.settings.lit_exposure,
        ctx.state.settings.lit_gamma,
    );
    let texture = image.texture(ui.ctx(), exposure, gamma);
    let size = texture.size_vec2();
    Some(ui.add(egui::Image::new((texture.id(), size)).sense(egui::Sense::click_and_drag())))
}
