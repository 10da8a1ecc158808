//! Headless screenshots: one view drawn by egui's own renderer (egui_kittest on wgpu, no
//! window, no display) into a PNG, for documentation, tests and scripts.

use crate::app::ExplorerApp;
use crate::views::view_names;
use egui_kittest::Harness;
use std::path::Path;

/// Frames run before the picture is taken: enough for layout, textures and, for the lit
/// object under environment light, some accumulation.
pub const FRAMES: usize = 8;

/// The largest screenshot side, pixels.
pub const MAX_SIDE: u32 = 8192;

/// Draws `view` of `app` at `width × height` points and returns the RGBA pixels.
pub fn render_view(
    app: ExplorerApp,
    view: &str,
    width: u32,
    height: u32,
) -> Result<image::RgbaImage, String> {
    if !view_names().contains(&view) {
        return Err(format!(
            "unknown view '{view}' (expected one of: {})",
            view_names().join(", ")
        ));
    }
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(format!(
            "a screenshot of {width}×{height} is outside 1…{MAX_SIDE} pixels a side"
        ));
    }
    let name = view.to_string();
    let mut app = app;
    app.state.frame_budget = None;
    let mut harness = Harness::builder()
        .with_size(egui::vec2(width as f32, height as f32))
        .wgpu()
        .build_ui_state(
            move |ui, app: &mut ExplorerApp| {
                app.show_view(ui, &name);
            },
            app,
        );
    harness.run_steps(FRAMES);
    harness.render()
}

/// [`render_view`] written to `output` as PNG (atomically, its folder made if missing).
pub fn save_view(
    app: ExplorerApp,
    view: &str,
    width: u32,
    height: u32,
    output: &Path,
) -> Result<(), String> {
    let image = render_view(app, view, width, height)?;
    let bytes = crate::png::encode_rgba(image.width(), image.height(), image.as_raw())?;
    crate::platform::save(&output.display().to_string(), &bytes).map(|_| ())
}
