//! The error panel: every problem the explorer met (a malformed file with its line, a
//! shader that does not compile, a failed render), kept until dismissed; the notices; and the
//! files a workspace names that could not be opened, with a button to supply them.

use crate::state::AppState;

/// Draws the messages, if any ("dismiss" clears them), and the files the workspace names but
/// the explorer could not read; returns whether the user asked to supply them.
pub fn ui(ui: &mut egui::Ui, state: &mut AppState) -> bool {
    let mut supply = false;
    if !state.missing.is_empty() {
        ui.horizontal(|ui| {
            let names: Vec<&str> = state.missing.iter().map(|m| m.source.as_str()).collect();
            ui.colored_label(
                ui.visuals().warn_fg_color,
                format!("the workspace names files not opened: {}", names.join(", ")),
            );
            supply = ui
                .button("open the missing files…")
                .on_hover_text("their BRDFs join the list with the workspace's values")
                .clicked();
        });
    }
    if !state.errors.is_empty() {
        ui.horizontal(|ui| {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!("{} error(s)", state.errors.len()),
            );
            if ui.button("dismiss errors").clicked() {
                state.errors.clear();
            }
        });
        for message in &state.errors {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
    }
    if !state.notices.is_empty() {
        ui.horizontal(|ui| {
            ui.label(format!("{} notice(s)", state.notices.len()));
            if ui.button("dismiss notices").clicked() {
                state.notices.clear();
            }
        });
        for message in &state.notices {
            ui.weak(message);
        }
    }
    supply
}
