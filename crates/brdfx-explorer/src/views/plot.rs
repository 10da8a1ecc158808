//! The line plot that the 2D views share: every plotted BRDF's curve in its colour.

use super::{Plotted, ViewContext};
use crate::curves::{Abscissae, curve};
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// Axis labels and shape of a line plot.
pub struct PlotStyle {
    pub id: &'static str,
    pub x_label: &'static str,
    pub y_label: &'static str,
    /// Equal scales on both axes (the polar plot).
    pub equal_aspect: bool,
}

/// The curve of every plotted BRDF at `abscissae`, transformed by `points` (identity for
/// ordinary plots), each with its label and colour.
pub fn curves(
    ctx: &mut ViewContext<'_>,
    abscissae: &Abscissae,
    points: impl Fn(Vec<[f64; 2]>) -> Vec<[f64; 2]>,
) -> Vec<(Plotted, Vec<[f64; 2]>)> {
    let globals = ctx.state.globals;
    let mut out = Vec::new();
    for plotted in ctx.plotted() {
        match curve(&plotted.reflectance, abscissae, &globals, plotted.channel) {
            Ok(c) => out.push((plotted, points(c))),
            Err(e) => ctx.state.report_error(format!("{}: {e}", plotted.label)),
        }
    }
    out
}

/// Draws `curves` (and `extra` items) in a plot with `style`.
pub fn show(
    ui: &mut egui::Ui,
    style: &PlotStyle,
    curves: &[(Plotted, Vec<[f64; 2]>)],
    extra: impl FnOnce(&mut egui_plot::PlotUi<'_>),
) {
    let mut plot = Plot::new(style.id)
        .legend(Legend::default())
        .x_axis_label(style.x_label)
        .y_axis_label(style.y_label);
    if style.equal_aspect {
        plot = plot.data_aspect(1.0);
    }
    plot.show(ui, |plot_ui| {
        for (plotted, points) in curves {
            plot_ui.line(
                Line::new(plotted.label.clone(), PlotPoints::from(points.clone()))
                    .color(plotted.colour)
                    .width(2.0),
            );
        }
        extra(plot_ui);
    });
}

/// The y axis label for the global controls.
pub fn value_label(ctx: &ViewContext<'_>) -> &'static str {
    match (
        ctx.state.globals.log_plot,
        ctx.state.globals.multiply_n_dot_l,
    ) {
        (false, false) => "f (sr⁻¹)",
        (false, true) => "f · N·L (sr⁻¹)",
        (true, false) => "log10(1 + f)",
        (true, true) => "log10(1 + f · N·L)",
    }
}

/// A slider over degrees, `[min, max]`, with a typed entry.
pub fn degrees(ui: &mut egui::Ui, label: &str, value: &mut f32, min: f32, max: f32) -> bool {
    ui.add(egui::Slider::new(value, min..=max).text(label).suffix("°"))
        .changed()
}
