//! The θV plot (Disney's "Theta V"): `f` over the view angle θV ∈ [−90°, 90°] at the
//! view azimuth φV, which can be locked to the mirror azimuth φi + 180°.

use super::plot::{self, PlotStyle};
use super::{View, ViewContext};
use crate::curves::{theta_v, theta_v_azimuth};
use crate::ranges::AZIMUTH_DEG;

pub struct ThetaVView;

impl View for ThetaVView {
    fn name(&self) -> &'static str {
        "theta-v"
    }

    fn title(&self) -> &'static str {
        "θV"
    }

    fn csv(&mut self, ctx: &mut ViewContext<'_>) -> Option<String> {
        let phi_v = theta_v_azimuth(&ctx.state.globals, &ctx.state.settings);
        let abscissae = theta_v(&ctx.state.globals, phi_v);
        Some(plot::csv("theta_v_deg", &plot::curves(ctx, &abscissae)))
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let settings = &mut ctx.state.settings;
        ui.horizontal(|ui| {
            ui.checkbox(&mut settings.theta_v_lock_phi, "lock φV to φi + 180°");
            ui.add_enabled_ui(!settings.theta_v_lock_phi, |ui| {
                plot::degrees(ui, "φV", &mut settings.theta_v_phi_deg, AZIMUTH_DEG);
            });
        });
        let phi_v = theta_v_azimuth(&ctx.state.globals, &ctx.state.settings);
        let abscissae = theta_v(&ctx.state.globals, phi_v);
        let curves = plot::curves(ctx, &abscissae);
        let style = PlotStyle {
            id: "theta-v",
            x_label: "θV (°)",
            y_label: plot::value_label(ctx),
            equal_aspect: false,
        };
        plot::show_with_zones(ui, ctx, &style, &curves, &abscissae);
    }
}
