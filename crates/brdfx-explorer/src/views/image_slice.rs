//! The image slice (Disney's "Image Slice"): the BRDF over θH (across) × θD (down) at a
//! fixed φD, as MERL data are laid out; θH on a squared axis if asked; exposure and gamma.

use super::{View, ViewContext};
use crate::curves::{SLICE_SIDE, image_slice, slice_pairs};
use crate::ranges;

/// Pixels per bin on screen.
const ZOOM: f32 = 3.0;

/// The colour of `rgb` without its intensity: `rgb / max(r, g, b)` (black stays black).
pub fn chroma(rgb: glam::Vec3) -> glam::Vec3 {
    let peak = rgb.max_element();
    if peak > 0.0 && peak.is_finite() {
        rgb / peak
    } else {
        glam::Vec3::ZERO
    }
}

#[derive(Default)]
pub struct ImageSliceView {
    target: super::lit_common::LitTarget,
    texture: Option<(String, egui::TextureHandle)>,
}

impl View for ImageSliceView {
    fn name(&self) -> &'static str {
        "image-slice"
    }

    fn title(&self) -> &'static str {
        "Image slice"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let s = &mut ctx.state.settings;
        ui.horizontal(|ui| {
            super::plot::degrees(ui, "φD", &mut s.slice_phi_d_deg, ranges::PHI_D_DEG);
            ui.checkbox(&mut s.slice_theta_h_squared, "θH squared");
            ui.checkbox(&mut s.slice_chroma, "chroma");
            ui.add(
                egui::Slider::new(&mut s.slice_exposure, ranges::EXPOSURE.inclusive())
                    .text("exposure"),
            );
            ui.add(egui::Slider::new(&mut s.slice_gamma, ranges::GAMMA.inclusive()).text("gamma"));
        });
        let Some(index) = self.target.choose(ui, ctx) else {
            ui.label("No BRDF to draw: add one in the list.");
            return;
        };
        let entry = &ctx.state.entries[index];
        let key = format!(
            "{}|{:?}|{:?}|{:?}",
            entry.source.key(),
            entry.values,
            ctx.state.settings,
            ctx.state.globals
        );
        if self.texture.as_ref().is_none_or(|(k, _)| *k != key) {
            let (globals, settings) = (ctx.state.globals, ctx.state.settings.clone());
            let reflectance = match ctx.state.entries[index].reflectance(ctx.gpu) {
                Ok(r) => r,
                Err(e) => return ctx.state.report_error(e),
            };
            let values = match image_slice(&reflectance, &slice_pairs(&settings), &globals) {
                Ok(v) => v,
                Err(e) => return ctx.state.report_error(e),
            };
            let frame = brdfx_render::Frame {
                width: SLICE_SIDE as u32,
                height: SLICE_SIDE as u32,
                pixels: values
                    .iter()
                    .map(|v| {
                        if settings.slice_chroma {
                            chroma(*v)
                        } else {
                            *v
                        }
                        .to_array()
                    })
                    .collect(),
                aux: None,
            };
            let image =
                crate::display::DisplayEncoding::new(settings.slice_exposure, settings.slice_gamma)
                    .image(&frame);
            let handle = ui
                .ctx()
                .load_texture("image-slice", image, egui::TextureOptions::NEAREST);
            self.texture = Some((key, handle));
        }
        let texture = &self.texture.as_ref().expect("made above").1;
        ui.label("θH → (0° … 90°), θD ↓ (0° … 90°)");
        ui.image((texture.id(), texture.size_vec2() * ZOOM));
    }
}

#[cfg(test)]
mod tests {
    use super::chroma;
    use glam::Vec3;

    #[test]
    fn chroma_keeps_the_colour_and_drops_the_intensity() {
        assert_eq!(chroma(Vec3::new(2.0, 1.0, 0.5)), Vec3::new(1.0, 0.5, 0.25));
        assert_eq!(
            chroma(Vec3::new(0.02, 0.01, 0.005)),
            Vec3::new(1.0, 0.5, 0.25)
        );
        assert_eq!(chroma(Vec3::ZERO), Vec3::ZERO);
    }
}
