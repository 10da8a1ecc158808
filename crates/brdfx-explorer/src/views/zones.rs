//! The zones of `f_416` and `f_ab` drawn on a plot: where the epicentre ends (`merge(n)`)
//! and where the lobe is cut (`lim(n)`), in the BRDF's colour and named in the legend, at the
//! plot's abscissae where the half angle θH crosses them — vertical lines on the θV and θH
//! plots, rays on the polar plot. None of our peers shows them.

use crate::curves::{Abscissae, LobeZones, half_angle_crossings};
use egui_plot::{Line, LineStyle, PlotPoints, PlotUi, VLine};

/// How a crossing is drawn.
#[derive(Clone, Copy, Debug)]
pub enum Marks {
    /// A vertical line at the abscissa.
    Vertical,
    /// A ray from the origin at the (signed, degrees) abscissa, of this length.
    Rays { reach: f64 },
}

/// Draws every BRDF's zone boundaries along `abscissae`.
pub fn draw(plot_ui: &mut PlotUi<'_>, zones: &[LobeZones], abscissae: &Abscissae, marks: Marks) {
    for z in zones {
        let [r, g, b] = z.colour;
        let colour = egui::Color32::from_rgb(r, g, b);
        let boundaries = [
            (
                Some(z.merge_deg),
                "epicentre ends (merge)",
                LineStyle::dotted_dense(),
            ),
            (z.lim_deg, "cut (lim)", LineStyle::dashed_dense()),
        ];
        for (angle, what, style) in boundaries {
            let Some(angle) = angle else { continue };
            let name = format!("{}: {what}", z.label);
            for x in half_angle_crossings(abscissae, angle) {
                match marks {
                    Marks::Vertical => {
                        plot_ui.vline(VLine::new(name.clone(), x).color(colour).style(style));
                    }
                    Marks::Rays { reach } => {
                        let t = x.to_radians();
                        let ray = vec![[0.0, 0.0], [reach * t.sin(), reach * t.cos()]];
                        plot_ui.line(
                            Line::new(name.clone(), PlotPoints::from(ray))
                                .color(colour)
                                .style(style),
                        );
                    }
                }
            }
        }
    }
}
