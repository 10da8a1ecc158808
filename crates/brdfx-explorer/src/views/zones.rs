//! The zones of `f_416` and `f_ab` drawn on a θH plot: a line where the epicentre ends
//! (`merge(n)`) and where the lobe is cut (`lim(n)`), in the BRDF's colour, named in the legend.
//! None of our peers shows them.

use crate::curves::LobeZones;
use egui_plot::{LineStyle, PlotUi, VLine};

/// Draws every BRDF's zone boundaries.
pub fn draw(plot_ui: &mut PlotUi<'_>, zones: &[LobeZones]) {
    for z in zones {
        let [r, g, b] = z.colour;
        let colour = egui::Color32::from_rgb(r, g, b);
        plot_ui.vline(
            VLine::new(format!("{}: epicentre ends (merge)", z.label), z.merge_deg)
                .color(colour)
                .style(LineStyle::dotted_dense()),
        );
        if let Some(lim) = z.lim_deg {
            plot_ui.vline(
                VLine::new(format!("{}: cut (lim)", z.label), lim)
                    .color(colour)
                    .style(LineStyle::dashed_dense()),
            );
        }
    }
}
