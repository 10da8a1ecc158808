//! The explorer's text font: egui's default fonts lack glyphs the views use (θ, φ, →, ⁻¹, ±,
//! ρ, σ), so DejaVu Sans, which has them, is added as a fallback of every family. It is the
//! same file the paper's figures embed (`crates/brdfx-paper/fonts`, DejaVu fonts licence).

use egui::epaint::text::{FontInsert, FontPriority, InsertFontFamily};

const DEJAVU_SANS: &[u8] = include_bytes!("../../brdfx-paper/fonts/DejaVuSans.ttf");

/// Adds the fallback font to `ctx` (once: later calls find it by name and do nothing). Safe
/// to call at the start of every frame; the first frame already lays out with it.
pub fn install(ctx: &egui::Context) {
    ctx.add_font(FontInsert {
        name: "DejaVu Sans".to_string(),
        data: egui::FontData::from_static(DEJAVU_SANS),
        families: [egui::FontFamily::Proportional, egui::FontFamily::Monospace]
            .into_iter()
            .map(|family| InsertFontFamily {
                family,
                priority: FontPriority::Lowest,
            })
            .collect(),
    });
}
