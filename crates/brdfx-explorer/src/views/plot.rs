//! The line plot that the 2D views share: every plotted BRDF's curve in its colour.

use super::{Plotted, ViewContext};
use crate::curves::{Abscissae, curve};
use crate::ranges::Range;
use brdfx_io::csv::record;
use egui_plot::{Legend, Line, Plot, PlotPoints};

/// Axis labels and shape of a line plot.
pub struct PlotStyle {
    pub id: &'static str,
    pub x_label: &'static str,
    pub y_label: &'static str,
    /// Equal scales on both axes (the polar plot).
    pub equal_aspect: bool,
}

/// The curve of every plotted BRDF at `abscissae` (`[x, plotted value]`), each with its
/// label and colour.
pub fn curves(ctx: &mut ViewContext<'_>, abscissae: &Abscissae) -> Vec<(Plotted, Vec<[f64; 2]>)> {
    let globals = ctx.state.globals;
    let mut out = Vec::new();
    for plotted in ctx.plotted() {
        match curve(&plotted.reflectance, abscissae, &globals, plotted.channel) {
            Ok(c) => out.push((plotted, c)),
            Err(e) => ctx.state.report_error(format!("{}: {e}", plotted.label)),
        }
    }
    out
}

/// Draws `curves` (each shown through `display`, the identity for ordinary plots) and
/// `extra` items in a plot with `style`. With a `reference` entry among the curves (compare
/// mode), a second plot below shows every other curve's absolute error `y − y_ref` and its
/// relative error `(y − y_ref)/y_ref` in percent (where `y_ref` exceeds 10⁻³ of its maximum),
/// over the same x.
pub fn show(
    ui: &mut egui::Ui,
    style: &PlotStyle,
    curves: &[(Plotted, Vec<[f64; 2]>)],
    display: impl Fn(&[[f64; 2]]) -> Vec<[f64; 2]>,
    reference: Option<usize>,
    extra: impl FnOnce(&mut egui_plot::PlotUi<'_>),
) {
    let reference = reference.and_then(|r| curves.iter().find(|(p, _)| p.index == r));
    let mut plot = Plot::new(style.id)
        .legend(Legend::default())
        .x_axis_label(style.x_label)
        .y_axis_label(style.y_label);
    if style.equal_aspect {
        plot = plot.data_aspect(1.0);
    }
    if reference.is_some() {
        plot = plot.height(ui.available_height() * 0.6);
    }
    plot.show(ui, |plot_ui| {
        for (plotted, points) in curves {
            plot_ui.line(
                Line::new(plotted.label.clone(), PlotPoints::from(display(points)))
                    .color(plotted.colour)
                    .width(2.0),
            );
        }
        extra(plot_ui);
    });
    if let Some((reference, reference_points)) = reference {
        error_plot(ui, style, curves, reference, reference_points);
    }
}

/// [`show`] for a plot in Cartesian form (θV, θH, θD) with the compare reference and the
/// `f_416`/`f_ab` zone boundaries where the plot's half angle crosses them.
pub fn show_with_zones(
    ui: &mut egui::Ui,
    ctx: &ViewContext<'_>,
    style: &PlotStyle,
    curves: &[(Plotted, Vec<[f64; 2]>)],
    abscissae: &Abscissae,
) {
    let zones = crate::curves::plotted_zones(ctx.state);
    show(
        ui,
        style,
        curves,
        <[_]>::to_vec,
        ctx.state.reference,
        |plot_ui| {
            super::zones::draw(plot_ui, &zones, abscissae, super::zones::Marks::Vertical);
        },
    );
}

/// The absolute and relative error of each curve against the reference's.
pub fn errors(points: &[[f64; 2]], reference: &[[f64; 2]]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let peak = reference.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let absolute = points
        .iter()
        .zip(reference)
        .map(|(p, r)| [p[0], p[1] - r[1]])
        .collect();
    let relative = points
        .iter()
        .zip(reference)
        .filter(|(_, r)| r[1].abs() > 1e-3 * peak)
        .map(|(p, r)| [p[0], 100.0 * (p[1] - r[1]) / r[1]])
        .collect();
    (absolute, relative)
}

fn error_plot(
    ui: &mut egui::Ui,
    style: &PlotStyle,
    curves: &[(Plotted, Vec<[f64; 2]>)],
    reference: &Plotted,
    reference_points: &[[f64; 2]],
) {
    ui.label(format!("error against {}", reference.label));
    let others: Vec<_> = curves
        .iter()
        .filter(|(p, _)| p.index != reference.index)
        .map(|(p, points)| (p, errors(points, reference_points)))
        .collect();
    ui.columns(2, |columns| {
        for (k, (ui, y_label)) in columns
            .iter_mut()
            .zip(["absolute error", "relative error (%)"])
            .enumerate()
        {
            Plot::new((style.id, y_label))
                .legend(Legend::default())
                .x_axis_label(style.x_label)
                .y_axis_label(y_label)
                .show(ui, |plot_ui| {
                    for (plotted, (absolute, relative)) in &others {
                        let points = if k == 0 { absolute } else { relative };
                        plot_ui.line(
                            Line::new(
                                format!("{} vs {}", plotted.label, reference.label),
                                PlotPoints::from(points.clone()),
                            )
                            .color(plotted.colour),
                        );
                    }
                });
        }
    });
}

/// The curves as CSV: `x_label` and one column per curve, rows by x (every curve of a plot
/// has the same abscissae).
pub fn csv(x_label: &str, curves: &[(Plotted, Vec<[f64; 2]>)]) -> String {
    let mut text =
        record(std::iter::once(x_label).chain(curves.iter().map(|(p, _)| p.label.as_str())));
    let rows = curves.first().map_or(0, |(_, p)| p.len());
    for row in 0..rows {
        let x = curves[0].1[row][0];
        let ys = curves
            .iter()
            .map(|(_, points)| points.get(row).map_or(f64::NAN, |p| p[1]));
        text.push_str(&record(std::iter::once(x).chain(ys).map(|v| v.to_string())));
    }
    text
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

/// A slider over degrees, over `range`, with a typed entry.
pub fn degrees(ui: &mut egui::Ui, label: &str, value: &mut f32, range: Range<f32>) -> bool {
    ui.add(
        egui::Slider::new(value, range.inclusive())
            .text(label)
            .suffix("°"),
    )
    .changed()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_are_absolute_and_relative_against_the_reference() {
        let reference = [[0.0, 2.0], [1.0, 4.0], [2.0, 0.0]];
        let points = [[0.0, 3.0], [1.0, 2.0], [2.0, 1.0]];
        let (absolute, relative) = errors(&points, &reference);
        assert_eq!(absolute, vec![[0.0, 1.0], [1.0, -2.0], [2.0, 1.0]]);
        // Where the reference is 0 the relative error is left out.
        assert_eq!(relative, vec![[0.0, 50.0], [1.0, -50.0]]);
    }

    #[test]
    fn csv_quotes_labels_and_writes_one_row_per_abscissa() {
        let plotted = |label: &str| Plotted {
            index: 0,
            label: label.to_string(),
            colour: egui::Color32::WHITE,
            channel: crate::state::Channel::Red,
            reflectance: crate::reflectance::Reflectance::Cpu(std::sync::Arc::new(
                brdfx_core::models::lambert::Lambert {
                    diffuse: glam::Vec3::ONE,
                },
            )),
        };
        let curves = vec![
            (plotted("f416"), vec![[0.0, 1.0], [1.0, 0.5]]),
            (plotted("ggx, \"rough\""), vec![[0.0, 2.0]]),
        ];
        assert_eq!(
            csv("θ (deg)", &curves),
            "θ (deg),f416,\"ggx, \"\"rough\"\"\"\n0,1,2\n1,0.5,NaN\n"
        );
    }
}
