//! The error panel: every problem the explorer met (a malformed file with its line, a
//! shader that does not compile, a failed render), kept until dismissed; and the notices.

use crate::state::AppState;

/// Draws the messages, if any; "dismiss" clears them.
pub fn ui(ui: &mut egui::Ui, state: &mut AppState) {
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
}
