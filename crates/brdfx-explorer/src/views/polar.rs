//! The polar plot in the plane of incidence (Disney's "Polar Plot"): `f` at every view
//! angle, as a radius, with the incident direction and the normal drawn.

use super::plot::{self, PlotStyle};
use super::{View, ViewContext};
use crate::curves::{polar, polar_points};
use egui_plot::{Line, PlotPoints};

pub struct PolarView;

impl View for PolarView {
    fn name(&self) -> &'static str {
        "polar"
    }

    fn title(&self) -> &'static str {
        "Polar plot"
    }

    fn csv(&mut self, ctx: &mut ViewContext<'_>) -> Option<String> {
        let abscissae = polar(&ctx.state.globals);
        Some(plot::csv("theta_v_deg", &plot::curves(ctx, &abscissae)))
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let abscissae = polar(&ctx.state.globals);
        let curves = plot::curves(ctx, &abscissae);
        let reach = curves
            .iter()
            .flat_map(|(_, p)| p.iter().map(|[_, r]| r.abs()))
            .fold(0.0f64, f64::max)
            .max(1e-6);
        let theta = f64::from(ctx.state.globals.theta_i_deg).to_radians();
        let incident = vec![[0.0, 0.0], [-reach * theta.sin(), reach * theta.cos()]];
        let style = PlotStyle {
            id: "polar",
            x_label: "mirror side →",
            y_label: plot::value_label(ctx),
            equal_aspect: true,
        };
        let reference = ctx.state.reference;
        let zones = crate::curves::plotted_zones(ctx.state);
        plot::show(ui, &style, &curves, polar_points, reference, |plot_ui| {
            super::zones::draw(
                plot_ui,
                &zones,
                &abscissae,
                super::zones::Marks::Rays { reach },
            );
            plot_ui.line(
                Line::new("incident", PlotPoints::from(incident))
                    .color(egui::Color32::YELLOW)
                    .style(egui_plot::LineStyle::dashed_loose()),
            );
            plot_ui.line(
                Line::new("normal", PlotPoints::from(vec![[0.0, 0.0], [0.0, reach]]))
                    .color(egui::Color32::GRAY),
            );
        });
    }
}
