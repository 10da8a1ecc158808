//! Fig. 9 as a picture: the four panels of [`brdfx_render::fig9`] (the teapot with `f_416`
//! and with Blinn, `|f_416 − f_B|` in false colour with a colour bar, and the branch of `f_416`
//! at each pixel with a legend) laid out 2 × 2, with all text in the figures' font.

use crate::error::PaperError;
use crate::font;
use crate::plot::{colour_map, write_png};
use brdfx_core::lobe::LobeZone;
use brdfx_render::fig9::PANEL;
use brdfx_render::{Fig9Panels, Fig9Report, PixelZone};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const PAD: i32 = 16;
/// Height of a panel's title row, pixels.
const TITLE: i32 = 36;
/// Height of the colour bar and of a legend swatch, pixels.
const BAR: i32 = 18;
/// Height of one row of the zone legend, pixels.
const LEGEND_ROW: i32 = 28;
const TITLE_SIZE: f64 = 24.0;
const LABEL_SIZE: f64 = 18.0;
const PANEL_PX: i32 = PANEL as i32;

/// Zone colours (Okabe–Ito palette, distinguishable with colour-blindness).
const EPICENTRE: RGBColor = RGBColor(230, 159, 0);
const ATTENUATION: RGBColor = RGBColor(86, 180, 233);
const CUT: RGBColor = RGBColor(204, 121, 167);
const UNLIT: RGBColor = RGBColor(70, 70, 70);

/// Pixel size of the figure.
pub const SIZE: (u32, u32) = (
    (3 * PAD + 2 * PANEL_PX) as u32,
    (3 * PAD + 2 * (TITLE + PANEL_PX) + PAD + 4 * LEGEND_ROW) as u32,
);

/// Writes Fig. 9 as a PNG (atomically).
pub fn write(path: &Path, panels: &Fig9Panels, report: &Fig9Report) -> Result<(), PaperError> {
    write_png(path, SIZE, |root| draw(root, panels, report))
}

fn zone_colour(zone: PixelZone) -> RGBColor {
    match zone {
        PixelZone::Background => BLACK,
        PixelZone::Unlit => UNLIT,
        PixelZone::Lit(LobeZone::Epicentre) => EPICENTRE,
        PixelZone::Lit(LobeZone::Attenuation) => ATTENUATION,
        PixelZone::Lit(LobeZone::Cut) => CUT,
    }
}

/// An RGB8 buffer of one colour per pixel.
fn rgb_buffer(colours: impl Iterator<Item = RGBColor>) -> Vec<u8> {
    colours.flat_map(|RGBColor(r, g, b)| [r, g, b]).collect()
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &Fig9Panels,
    report: &Fig9Report,
) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(text)?;
    let title_style = TextStyle::from((font::FAMILY, TITLE_SIZE)).color(&BLACK);
    let label_style = TextStyle::from((font::FAMILY, LABEL_SIZE)).color(&BLACK);
    let (x0, x1) = (PAD, 2 * PAD + PANEL_PX);
    let (y0, y1) = (PAD, 2 * PAD + TITLE + PANEL_PX);
    let n = report.n;

    let max = report.max_abs_diff;
    let difference = rgb_buffer(panels.difference.iter().map(|d| match d {
        Some(d) if max > 0.0 => colour_map(d / max),
        Some(_) => colour_map(0.0),
        None => BLACK,
    }));
    let zones = rgb_buffer(panels.zones.iter().map(|&z| zone_colour(z)));
    let placed: [(i32, i32, String, &[u8]); 4] = [
        (x0, y0, format!("f_416, n = {n}"), panels.f416.as_raw()),
        (
            x1,
            y0,
            format!("Blinn (N·H)^n, n = {n}"),
            panels.blinn.as_raw(),
        ),
        (x0, y1, "|f_416 − f_B|  (1/sr)".to_string(), &difference),
        (x1, y1, "zone of f_416 at each pixel".to_string(), &zones),
    ];
    for (x, y, title, pixels) in placed {
        root.draw_text(&title, &title_style, (x, y)).map_err(text)?;
        let image = BitMapElement::with_ref((x, y + TITLE), (PANEL, PANEL), pixels)
            .ok_or("a Fig. 9 panel has the wrong size")?;
        root.draw(&image).map_err(text)?;
    }

    // Colour bar under the difference panel, with ticks at 0, half and the maximum.
    let bar_y = y1 + TITLE + PANEL_PX + PAD;
    for i in 0..PANEL_PX {
        let colour = colour_map(f64::from(i) / f64::from(PANEL_PX - 1));
        root.draw(&Rectangle::new(
            [(x0 + i, bar_y), (x0 + i + 1, bar_y + BAR)],
            colour.filled(),
        ))
        .map_err(text)?;
    }
    for (fraction, value) in [(0.0, 0.0), (0.5, 0.5 * max), (1.0, max)] {
        let label = if value == 0.0 {
            "0".to_string()
        } else {
            format!("{value:.2e}")
        };
        let tick_x = x0 + (fraction * f64::from(PANEL_PX - 2)) as i32;
        root.draw(&Rectangle::new(
            [(tick_x, bar_y + BAR), (tick_x + 2, bar_y + BAR + 6)],
            BLACK.filled(),
        ))
        .map_err(text)?;
        let (w, _) = root
            .estimate_text_size(&label, &label_style)
            .map_err(text)?;
        let left = (tick_x - w as i32 / 2).clamp(x0, x0 + PANEL_PX - w as i32);
        root.draw_text(&label, &label_style, (left, bar_y + BAR + 8))
            .map_err(text)?;
    }

    // Zone legend under the zone panel: one row per zone, swatch and label.
    let pct = |share: f64| format!("{:.1} %", 100.0 * share);
    let shares = &report.zone_share;
    let entries = [
        (
            EPICENTRE,
            format!("epicentre, f_4: {}", pct(shares.epicentre)),
        ),
        (
            ATTENUATION,
            format!("attenuation, f_16: {}", pct(shares.attenuation)),
        ),
        (CUT, format!("cut to 0: {}", pct(shares.cut))),
        (UNLIT, "unlit (N·L ≤ 0 or N·V ≤ 0)".to_string()),
    ];
    for (i, (colour, label)) in entries.iter().enumerate() {
        let y = bar_y + i as i32 * LEGEND_ROW;
        root.draw(&Rectangle::new(
            [(x1, y), (x1 + BAR, y + BAR)],
            colour.filled(),
        ))
        .map_err(text)?;
        root.draw_text(label, &label_style, (x1 + BAR + 10, y))
            .map_err(text)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zone_colours_are_distinct() {
        let zones = [
            PixelZone::Background,
            PixelZone::Unlit,
            PixelZone::Lit(LobeZone::Epicentre),
            PixelZone::Lit(LobeZone::Attenuation),
            PixelZone::Lit(LobeZone::Cut),
        ];
        for (i, a) in zones.iter().enumerate() {
            for b in &zones[i + 1..] {
                assert_ne!(zone_colour(*a), zone_colour(*b));
            }
        }
    }
}
