//! The θH and θD plots (Disney's "Theta H" and "Theta D"): `f` over the half angle θH at
//! fixed difference angles θD and φD, or over θD at fixed θH and φD (the Fresnel and
//! shadowing behaviour of a model). One view type, two axes.

use super::plot::{self, PlotStyle};
use super::{View, ViewContext};
use crate::curves::{theta_d, theta_h};
use crate::ranges::{FIXED_THETA_DEG, PHI_D_DEG};

/// Which half/difference angle runs along the x axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    ThetaH,
    ThetaD,
}

pub struct HalfDiffView(pub Axis);

impl HalfDiffView {
    fn abscissae(&self, ctx: &ViewContext<'_>) -> crate::curves::Abscissae {
        match self.0 {
            Axis::ThetaH => theta_h(&ctx.state.settings),
            Axis::ThetaD => theta_d(&ctx.state.settings),
        }
    }
}

impl View for HalfDiffView {
    fn name(&self) -> &'static str {
        match self.0 {
            Axis::ThetaH => "theta-h",
            Axis::ThetaD => "theta-d",
        }
    }

    fn title(&self) -> &'static str {
        match self.0 {
            Axis::ThetaH => "θH",
            Axis::ThetaD => "θD",
        }
    }

    fn csv(&mut self, ctx: &mut ViewContext<'_>) -> Option<String> {
        let abscissae = self.abscissae(ctx);
        let x = match self.0 {
            Axis::ThetaH => "theta_h_deg",
            Axis::ThetaD => "theta_d_deg",
        };
        Some(plot::csv(x, &plot::curves(ctx, &abscissae)))
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let s = &mut ctx.state.settings;
        let (fixed_label, fixed, phi_d, x_label) = match self.0 {
            Axis::ThetaH => (
                "θD",
                &mut s.theta_h_theta_d_deg,
                &mut s.theta_h_phi_d_deg,
                "θH (°)",
            ),
            Axis::ThetaD => (
                "θH",
                &mut s.theta_d_theta_h_deg,
                &mut s.theta_d_phi_d_deg,
                "θD (°)",
            ),
        };
        ui.horizontal(|ui| {
            plot::degrees(ui, fixed_label, fixed, FIXED_THETA_DEG);
            plot::degrees(ui, "φD", phi_d, PHI_D_DEG);
        });
        let abscissae = self.abscissae(ctx);
        let curves = plot::curves(ctx, &abscissae);
        let style = PlotStyle {
            id: self.name(),
            x_label,
            y_label: plot::value_label(ctx),
            equal_aspect: false,
        };
        plot::show_with_zones(ui, ctx, &style, &curves, &abscissae);
    }
}
