//! What the lit views share: which BRDF they draw, exposure and gamma, and drawing the
//! progressive image.

use super::ViewContext;
use crate::entry::{BrdfEntry, Source};
use crate::lit::{CPU_BUDGET, Device, LitImage, LitRenderer, MAX_FRAMES};
use crate::ranges;
use crate::zone_overlay::{HalfAngleMap, ZoneClassifier, overlay_image};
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

/// Exposure and gamma sliders of the lit views, and the zone overlay's switch.
pub fn exposure_controls(ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
    let s = &mut ctx.state.settings;
    ui.horizontal_wrapped(|ui| {
        ui.add(
            egui::Slider::new(&mut s.lit_exposure, ranges::EXPOSURE.inclusive())
                .text("exposure (stops)"),
        );
        ui.add(egui::Slider::new(&mut s.lit_gamma, ranges::GAMMA.inclusive()).text("gamma"));
        ui.checkbox(&mut s.lit_zones, "zones").on_hover_text(
            "f416 and fab: shade the epicentre, outline the merge and the cut (θH of the light)",
        );
        egui::ComboBox::from_label("render on")
            .selected_text(s.lit_renderer.name())
            .show_ui(ui, |ui| {
                for r in LitRenderer::ALL {
                    ui.selectable_value(&mut s.lit_renderer, r, r.name());
                }
            })
            .response
            .on_hover_text(
                "auto: the GPU renderer on a hardware GPU, brdfx's CPU renderer without one and, on the desktop, on a software GPU such as lavapipe (the faster there); gpu: the GPU renderer on any GPU; cpu: the CPU renderer",
            );
    });
}

/// The largest image, in pixels, a lit view draws (a side).
pub const MAX_SIDE: u32 = 1024;

/// The smallest (a side), so that a narrow view still shows something worth looking at.
pub const MIN_SIDE: u32 = 64;

/// The space, in points, for one lit image of aspect `width_over_height` in what is left
/// of `ui` (leaving two lines for the status under it), with `images` of them side by side
/// (three in compare mode: the image, the reference's and the error map).
fn space_for_image(ui: &egui::Ui, width_over_height: f32, images: usize) -> egui::Vec2 {
    let spacing = ui.spacing().item_spacing;
    let available = ui.available_size();
    let status_lines = 2.0 * ui.text_style_height(&egui::TextStyle::Body) + spacing.y;
    let columns = images.max(1) as f32;
    let width = (available.x - spacing.x * (columns - 1.0)) / columns;
    let height = available.y - status_lines;
    let width = width.min(height * width_over_height).max(1.0);
    egui::vec2(width, width / width_over_height)
}

/// The pixel size of an image `points` large at `pixels_per_point`: each side a multiple of 8
/// in `MIN_SIDE..=MAX_SIDE`, the aspect kept.
pub fn pixel_size(points: egui::Vec2, pixels_per_point: f32) -> (u32, u32) {
    let multiple_of_8 = |pixels: f32| (pixels.max(0.0) as u32 / 8 * 8).clamp(MIN_SIDE, MAX_SIDE);
    let width = multiple_of_8(points.x * pixels_per_point);
    let height = multiple_of_8(width as f32 * points.y / points.x.max(1e-3));
    (width, height)
}

/// Whether a lit image rendered at `current` pixels should be rendered again at `wanted`:
/// only when the space has changed by more than a quarter, so that a notice appearing under
/// the view, or a panel's edge moved a little, does not restart a render (the image is
/// scaled to the space meanwhile).
pub fn resize_needed(current: (u32, u32), wanted: (u32, u32)) -> bool {
    let ratio = wanted.0 as f32 / current.0.max(1) as f32;
    !(0.8..=1.25).contains(&ratio)
}

/// The number of images a lit view shows side by side: three in compare mode (the image,
/// the reference's, the error map), else one.
fn images_side_by_side(ctx: &ViewContext<'_>, index: usize) -> usize {
    let reference = ctx.state.reference;
    if reference.is_some_and(|r| r != index && r < ctx.state.entries.len()) {
        3
    } else {
        1
    }
}

/// What identifies a lit image: the scene, the BRDF's source and values, and `extra`.
pub fn scene_key(scene: &Scene, entry: &BrdfEntry, extra: &[&str]) -> String {
    format!("{}|{extra:?}", geometry_key(scene))
        + entry.source.key()
        + &format!("{:?}", entry.values)
}

/// What identifies `scene` itself (camera, lights, environment, object), whatever is drawn
/// in it.
fn geometry_key(scene: &Scene) -> String {
    format!(
        "{:?}|{:?}|{:?}|{:?}",
        scene.camera, scene.lights, scene.environment, scene.object
    )
}

/// A lit view's images: the drawn BRDF's and, in compare mode, the reference's.
#[derive(Default)]
pub struct LitImages {
    pub main: LitImage,
    pub reference: LitImage,
    /// The pixel size the images are rendered at, and the space (points) each is shown in.
    size: Option<(u32, u32)>,
    space: egui::Vec2,
    heat_map: Option<(String, egui::TextureHandle, f32)>,
    /// The zone overlay of the main image and what it was made for.
    zones: Option<(String, Result<egui::TextureHandle, String>)>,
    /// What the zone overlay is made from, and the scene it was rendered for (kept while only
    /// the BRDF's values change).
    half_angles: Option<(String, Result<HalfAngleMap, String>)>,
}

impl LitImages {
    /// The pixel size to render entry `index`'s image at, of aspect `width_over_height`, so
    /// that it fills the view at the screen's resolution (kept while the space changes by
    /// less than a quarter: see [`resize_needed`]).
    pub fn size(
        &mut self,
        ui: &egui::Ui,
        ctx: &ViewContext<'_>,
        index: usize,
        width_over_height: f32,
    ) -> (u32, u32) {
        self.space = space_for_image(ui, width_over_height, images_side_by_side(ctx, index));
        let wanted = pixel_size(self.space, ui.ctx().pixels_per_point());
        match self.size {
            Some(current) if !resize_needed(current, wanted) => current,
            _ => *self.size.insert(wanted),
        }
    }

    /// The zone overlay of entry `index` in `scene` (see [`crate::zone_overlay`]), made again
    /// when either changes; `None` where the overlay is off or the BRDF has no zones, an error
    /// text where the scene has no light to draw them for.
    fn zone_overlay(
        &mut self,
        ui: &egui::Ui,
        ctx: &ViewContext<'_>,
        index: usize,
        scene: &Scene,
    ) -> Option<Result<egui::TextureHandle, String>> {
        let entry = &ctx.state.entries[index];
        if !ctx.state.settings.lit_zones || !matches!(entry.source, Source::Builtin(_)) {
            return None;
        }
        let (merge_deg, lim_deg) = crate::curves::lobe_zones(&entry.values)?;
        let key = scene_key(scene, entry, &["zones"]);
        if self.zones.as_ref().is_none_or(|(k, _)| *k != key) {
            let classifier = ZoneClassifier::new(merge_deg, lim_deg);
            let scene_only = geometry_key(scene);
            if self
                .half_angles
                .as_ref()
                .is_none_or(|(k, _)| *k != scene_only)
            {
                let map = self
                    .main
                    .mesh(scene)
                    .and_then(|mesh| HalfAngleMap::new(scene, mesh));
                self.half_angles = Some((scene_only, map));
            }
            let map = &self.half_angles.as_ref().expect("made above").1;
            let overlay = map.as_ref().map_err(Clone::clone).map(|map| {
                let zones = map.zones(&classifier);
                let (w, h) = (scene.camera.width as usize, scene.camera.height as usize);
                let image = overlay_image(&zones, w, h, entry.colour);
                ui.ctx()
                    .load_texture("zones", image, egui::TextureOptions::NEAREST)
            });
            self.zones = Some((key, overlay));
        }
        self.zones.as_ref().map(|(_, overlay)| overlay.clone())
    }
}

/// Renders one more frame of entry `index` in `scene` (identified by the scene, the BRDF
/// and `extra`) and shows it at its pixel size; in compare mode (a reference other than
/// `index`), the reference's image and an error heat map beside it. Returns the main image's
/// response (click and drag sense).
pub fn draw(
    ui: &mut egui::Ui,
    ctx: &mut ViewContext<'_>,
    images: &mut LitImages,
    index: usize,
    extra: &[&str],
    scene: &Scene,
    progressive: bool,
) -> Option<egui::Response> {
    let reference = ctx
        .state
        .reference
        .filter(|&r| r != index && r < ctx.state.entries.len());
    let main_shown = render(ctx, &mut images.main, index, extra, scene, progressive);
    let reference_shown =
        reference.is_none_or(|r| render(ctx, &mut images.reference, r, extra, scene, progressive));
    if images.main.waiting || images.reference.waiting {
        // A browser's GPU render (or the GPU itself) arrives in a later frame.
        ui.ctx().request_repaint();
    }
    if !(main_shown && reference_shown) {
        if images.main.waiting {
            ui.label("rendering on the GPU…");
        }
        return None;
    }
    ui.label(images.main.status());
    if images.main.frames > 0 {
        let device = match images.main.device {
            Some(Device::Gpu) => "GPU",
            _ => "CPU",
        };
        crate::platform::publish("lit_device", device);
    }
    if progressive && images.main.frames < MAX_FRAMES {
        ui.ctx().request_repaint();
    }
    let (exposure, gamma) = (
        ctx.state.settings.lit_exposure,
        ctx.state.settings.lit_gamma,
    );
    let zones = images.zone_overlay(ui, ctx, index, scene);
    if let Some(Err(why)) = &zones {
        ui.label(format!("zones: {why}"));
    }
    let mut response = None;
    ui.horizontal(|ui| {
        let space = images.space;
        let texture = images.main.texture(ui.ctx(), exposure, gamma);
        // The image's pixels at the screen's (a point is `pixels_per_point` pixels), scaled
        // down to the space where it was made for a larger one.
        let natural = texture.size_vec2() / ui.ctx().pixels_per_point();
        let scale = (space.x / natural.x).min(space.y / natural.y).min(1.0);
        let size = if scale > 0.0 {
            natural * scale
        } else {
            natural
        };
        let image =
            ui.add(egui::Image::new((texture.id(), size)).sense(egui::Sense::click_and_drag()));
        if let Some(Ok(overlay)) = &zones {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter()
                .image(overlay.id(), image.rect, uv, egui::Color32::WHITE);
        }
        response = Some(image);
        if let Some(r) = reference {
            let texture = images.reference.texture(ui.ctx(), exposure, gamma);
            ui.add(egui::Image::new((texture.id(), size)))
                .on_hover_text(format!("reference: {}", ctx.state.entries[r].label));
            let key = format!(
                "{}|{}|{}",
                images.main.status(),
                images.reference.status(),
                ctx.state.entries[r].label
            );
            if images.heat_map.as_ref().is_none_or(|(k, _, _)| *k != key) {
                let (image, max) = heat_map(&images.main.frame(), &images.reference.frame());
                let handle =
                    ui.ctx()
                        .load_texture("error heat map", image, egui::TextureOptions::NEAREST);
                images.heat_map = Some((key, handle, max));
            }
            let (_, handle, max) = images.heat_map.as_ref().expect("made above");
            ui.vertical(|ui| {
                ui.add(egui::Image::new((handle.id(), size)));
                colour_bar(ui, *max);
            });
        }
    });
    response
}

/// Renders one more frame of entry `index`; `false` (with the error reported) on failure.
fn render(
    ctx: &mut ViewContext<'_>,
    image: &mut LitImage,
    index: usize,
    extra: &[&str],
    scene: &Scene,
    progressive: bool,
) -> bool {
    let renderer = ctx.state.settings.lit_renderer;
    let key = scene_key(scene, &ctx.state.entries[index], extra) + renderer.name();
    let sampling = ctx.state.settings.object_sampling;
    image.renderer = renderer;
    image.cpu_budget = ctx.state.frame_budget.map(|_| CPU_BUDGET);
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
            return false;
        }
    }
    image.has_image()
}

/// The error heat map of two images of the same size: each pixel's absolute luminance
/// difference `|Y − Y_ref|` (linear radiance) over the largest one, through the colour map of
/// [`heat_colour`]; and that largest difference.
pub fn heat_map(
    image: &brdfx_render::Frame,
    reference: &brdfx_render::Frame,
) -> (egui::ColorImage, f32) {
    let luminance = |p: &[f32; 3]| 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    let differences: Vec<f32> = image
        .pixels
        .iter()
        .zip(&reference.pixels)
        .map(|(a, b)| {
            let d = (luminance(a) - luminance(b)).abs();
            if d.is_finite() { d } else { 0.0 }
        })
        .collect();
    let max = differences.iter().copied().fold(0.0f32, f32::max);
    let pixels = differences
        .iter()
        .map(|d| heat_colour(if max > 0.0 { d / max } else { 0.0 }))
        .collect();
    (
        egui::ColorImage::new([image.width as usize, image.height as usize], pixels),
        max,
    )
}

/// A colour map from black (0) through blue and red to yellow (1).
pub fn heat_colour(t: f32) -> egui::Color32 {
    let t = t.clamp(0.0, 1.0);
    let channel = |x: f32| (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    egui::Color32::from_rgb(
        channel(3.0 * t - 1.0),
        channel(3.0 * t - 2.0),
        channel(if t < 0.5 { 2.0 * t } else { 2.0 - 2.0 * t }),
    )
}

/// The heat map's colour bar, from 0 to `max` (radiance).
fn colour_bar(ui: &mut egui::Ui, max: f32) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(160.0, 12.0), egui::Sense::hover());
    let steps = 32;
    for k in 0..steps {
        let t = k as f32 / (steps - 1) as f32;
        let x0 = rect.left() + rect.width() * k as f32 / steps as f32;
        let x1 = rect.left() + rect.width() * (k + 1) as f32 / steps as f32;
        let cell =
            egui::Rect::from_min_max(egui::pos2(x0, rect.top()), egui::pos2(x1, rect.bottom()));
        ui.painter().rect_filled(cell, 0.0, heat_colour(t));
    }
    ui.label(format!("|ΔY| from 0 to {max:.3e} (W·m⁻²·sr⁻¹)"));
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_render::Frame;

    #[test]
    fn a_lit_image_fills_its_space_at_the_screens_resolution() {
        assert_eq!(pixel_size(egui::vec2(576.0, 576.0), 1.0), (576, 576));
        assert_eq!(pixel_size(egui::vec2(500.0, 375.0), 2.0), (1000, 744));
        assert_eq!(pixel_size(egui::vec2(3000.0, 3000.0), 1.0), (1024, 1024));
        assert_eq!(pixel_size(egui::vec2(10.0, 10.0), 1.0), (64, 64));
        assert_eq!(pixel_size(egui::vec2(0.0, 0.0), 1.0), (64, 64));
        // A notice under the view (a line less) keeps the render; half the space does not.
        assert!(!resize_needed((576, 576), (544, 544)));
        assert!(!resize_needed((576, 576), (704, 704)));
        assert!(resize_needed((576, 576), (288, 288)));
        assert!(resize_needed((576, 576), (1024, 1024)));
    }

    #[test]
    fn the_heat_map_is_the_luminance_difference_over_its_maximum() {
        let mut a = Frame::black(2, 1);
        let b = Frame::black(2, 1);
        assert_eq!(heat_map(&a, &b).1, 0.0);
        a.pixels[1] = [1.0, 1.0, 1.0];
        a.pixels[0] = [f32::NAN, 0.0, 0.0];
        let (image, max) = heat_map(&a, &b);
        assert!((max - 1.0).abs() < 1e-6);
        assert_eq!(image.pixels[0], heat_colour(0.0));
        assert_eq!(image.pixels[1], heat_colour(1.0));
        assert_eq!(heat_colour(0.0), egui::Color32::BLACK);
    }
}
