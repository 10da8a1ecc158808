//! Disney's global controls: channel, log plot, multiply by N·L, incident θ and φ.

use crate::ranges;
use crate::state::{Channel, GlobalControls};

/// Draws the global controls; returns whether any changed.
pub fn ui(ui: &mut egui::Ui, globals: &mut GlobalControls) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        for channel in Channel::ALL {
            changed |= ui
                .selectable_value(&mut globals.channel, channel, channel.name())
                .changed();
        }
    });
    ui.horizontal(|ui| {
        changed |= ui.checkbox(&mut globals.log_plot, "log plot").changed();
        changed |= ui
            .checkbox(&mut globals.multiply_n_dot_l, "× N·L")
            .changed();
    });
    let theta = ui.add(
        egui::Slider::new(&mut globals.theta_i_deg, ranges::THETA_I_DEG.inclusive())
            .text("incident θ")
            .suffix("°"),
    );
    // Where a browser test drags it with the mouse: the rail, the widget's first part.
    let rail = egui::Rect::from_min_size(
        theta.rect.min,
        egui::vec2(ui.spacing().slider_width, theta.rect.height()),
    );
    crate::platform::publish_rect("incident θ", rail);
    changed |= theta.changed();
    changed |= ui
        .add(
            egui::Slider::new(&mut globals.phi_i_deg, ranges::AZIMUTH_DEG.inclusive())
                .text("incident φ")
                .suffix("°"),
        )
        .changed();
    changed
}
