//! Drawing: line charts (alone or stacked in panels) and a heat map with a colour bar, each
//! rendered twice, to SVG and to PNG, from one description. Text uses the embedded DejaVu Sans
//! ([`crate::font`]).

use crate::error::{PaperError, write_file};
use crate::font;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Pixel size of a one-panel figure.
pub const FIGURE_SIZE: (u32, u32) = (960, 640);
const FONT: &str = font::FAMILY;

/// One curve of a line chart.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub colour: RGBColor,
    /// Drawn dashed, so that a curve on top of another stays visible.
    pub dashed: bool,
}

/// A line chart: axes with titles (units included by the caller), curves and a legend.
#[derive(Clone, Debug)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_range: Range<f64>,
    pub y_range: Range<f64>,
    pub series: Vec<Series>,
    pub legend_position: SeriesLabelPosition,
    /// Plot x on a base-10 logarithmic scale (the points keep their linear x; the range must be
    /// positive).
    pub log_x: bool,
}

/// Line charts drawn one above the other, sharing the figure's width (e.g. curves and their
/// differences); a panel of weight `w` is `w × 160` pixels tall.
#[derive(Clone, Debug)]
pub struct StackedCharts {
    pub panels: Vec<(LineChart, u32)>,
}

/// How a heat map's values map to colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ColourScale {
    /// `0 … max` linearly.
    Linear,
    /// `log10(v)` from `log10(floor)` to `log10(max)`; values below `floor` (zero included) take
    /// the bottom colour, which the colour bar's label must state.
    Log10 { floor: f64 },
}

/// A heat map on a regular grid, with a colour bar.
#[derive(Clone, Debug)]
pub struct HeatMap {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub colour_label: String,
    /// Cell centres along x and y; `values[i][j]` is at `(x[i], y[j])`.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    pub scale: ColourScale,
}

/// The palette of the line charts, in series order.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
];

/// Something that draws itself on any plotters backend.
pub trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;

    /// Pixel size of the figure.
    fn size(&self) -> (u32, u32) {
        FIGURE_SIZE
    }

    /// Writes the figure as `<stem>.svg` and `<stem>.png` and returns both paths.
    fn render(&self, stem: &Path) -> Result<Vec<PathBuf>, PaperError> {
        let svg = stem.with_extension("svg");
        font::ensure_registered().map_err(|e| PaperError::plot(&svg, e))?;
        let size = self.size();
        let mut svg_text = String::new();
        {
            let root = SVGBackend::with_string(&mut svg_text, size).into_drawing_area();
            self.draw(&root).map_err(|e| PaperError::plot(&svg, e))?;
            root.present().map_err(|e| PaperError::plot(&svg, e))?;
        }
        write_file(&svg, svg_text.as_bytes())?;
        let png = stem.with_extension("png");
        write_png(&png, size, |root| self.draw(root))?;
        Ok(vec![svg, png])
    }
}

/// Draws a `size` picture in memory with `draw` and writes it to `png` atomically.
pub fn write_png(
    png: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<BitMapBackend, Shift>) -> Result<(), String>,
) -> Result<(), PaperError> {
    font::ensure_registered().map_err(|e| PaperError::plot(png, e))?;
    let (width, height) = size;
    let mut pixels = vec![0u8; 3 * width as usize * height as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        draw(&root).map_err(|e| PaperError::plot(png, e))?;
        root.present().map_err(|e| PaperError::plot(png, e))?;
    }
    let image = image::RgbImage::from_raw(width, height, pixels)
        .expect("the buffer holds width × height RGB pixels");
    brdfx_render::output::save_png(&image, png).map_err(|e| PaperError::plot(png, e))
}

/// One curve of [`log_log_chart`]: label, positive points, dashed or not.
pub type LogLogCurve = (String, Vec<(f64, f64)>, bool);

/// A log–log line chart of positive data, written as `<stem>.svg` and `<stem>.png`: x on a
/// base-10 logarithmic axis, y as `log₁₀ y` (the label says so), colours in [`PALETTE`] order
/// from the second (black is kept for references). Points that are not positive are dropped.
pub fn log_log_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[LogLogCurve],
    stem: &Path,
) -> Result<Vec<PathBuf>, PaperError> {
    let positive = |&&(x, y): &&(f64, f64)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite();
    let points = || curves.iter().flat_map(|c| c.1.iter().filter(positive));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in points() {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y.log10());
        y1 = y1.max(y.log10());
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (1.0, 10.0, 0.0, 1.0);
    }
    let pad = 0.05 * (y1 - y0).max(0.1);
    let chart = LineChart {
        title: title.to_string(),
        x_label: x_label.to_string(),
        y_label: format!("log₁₀ {y_label}"),
        x_range: x0 / 1.2..x1 * 1.2,
        y_range: y0 - pad..y1 + pad,
        series: curves
            .iter()
            .enumerate()
            .map(|(i, (label, points, dashed))| Series {
                label: label.clone(),
                points: points
                    .iter()
                    .filter(positive)
                    .map(|&(x, y)| (x, y.log10()))
                    .collect(),
                colour: PALETTE[1 + i % (PALETTE.len() - 1)],
                dashed: *dashed,
            })
            .collect(),
        legend_position: SeriesLabelPosition::UpperRight,
        log_x: true,
    };
    chart.render(stem)
}

/// Plotters' errors as text (their types differ per backend).
fn text(error: impl std::fmt::Display) -> String {
    error.to_string()
}

/// A tick label: integers for wide ranges, otherwise the value rounded to six decimals (so
/// that `0.30000000000000004` reads `0.3`).
fn tick_label(value: f64, span: f64) -> String {
    if span >= 100.0 {
        format!("{value:.0}")
    } else {
        format!("{}", (value * 1e6).round() / 1e6)
    }
}

/// A tick label of a log10-transformed axis: the original value, whole from 10 on, else to
/// one decimal.
fn log_tick_label(exponent: f64) -> String {
    let value = 10f64.powf(exponent);
    if value >= 10.0 {
        format!("{value:.0}")
    } else {
        format!("{}", (value * 10.0).round() / 10.0)
    }
}

impl Figure for LineChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(text)?;
        let to_x = |x: f64| if self.log_x { x.log10() } else { x };
        let x_range = to_x(self.x_range.start)..to_x(self.x_range.end);
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FONT, 26))
            .margin(18)
            .margin_right(36)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(x_range.clone(), self.y_range.clone())
            .map_err(text)?;
        let x_span = self.x_range.end - self.x_range.start;
        let y_span = self.y_range.end - self.y_range.start;
        let x_format = |v: &f64| {
            if self.log_x {
                log_tick_label(*v)
            } else {
                tick_label(*v, x_span)
            }
        };
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_format)
            .y_label_formatter(&|v| tick_label(*v, y_span))
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 20))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(text)?;
        for series in &self.series {
            let style = ShapeStyle::from(series.colour).stroke_width(2);
            let points = series.points.iter().map(|&(x, y)| (to_x(x), y));
            let drawn = if series.dashed {
                chart.draw_series(DashedLineSeries::new(points, DASH, GAP, style))
            } else {
                chart.draw_series(LineSeries::new(points, style))
            };
            let dashed = series.dashed;
            drawn
                .map_err(text)?
                .label(&series.label)
                .legend(move |(x, y)| legend_swatch(x, y, dashed, style));
        }
        chart
            .configure_series_labels()
            .position(self.legend_position.clone())
            .label_font((FONT, 18))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(text)
    }
}

/// Dash and gap lengths of dashed curves, pixels.
const DASH: i32 = 10;
const GAP: i32 = 6;
/// Length of a legend swatch, pixels.
const SWATCH: i32 = 26;

/// The legend's sample of a curve: the curve's dash pattern, or a solid line (one dash as long
/// as the swatch).
fn legend_swatch(
    x: i32,
    y: i32,
    dashed: bool,
    style: ShapeStyle,
) -> DashedPathElement<std::array::IntoIter<(i32, i32), 2>, i32> {
    let (dash, gap) = if dashed { (DASH, GAP) } else { (SWATCH, 0) };
    DashedPathElement::new([(x, y), (x + SWATCH, y)], dash, gap, style)
}

/// Height in pixels of one unit of a [`StackedCharts`] panel's weight.
const PANEL_UNIT: u32 = 160;

impl Figure for StackedCharts {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(text)?;
        let mut rest = root.clone();
        for (i, (chart, weight)) in self.panels.iter().enumerate() {
            let panel = if i + 1 == self.panels.len() {
                rest.clone()
            } else {
                let (top, bottom) = rest.split_vertically(weight * PANEL_UNIT);
                rest = bottom;
                top
            };
            chart.draw(&panel)?;
        }
        Ok(())
    }

    fn size(&self) -> (u32, u32) {
        let total: u32 = self.panels.iter().map(|(_, w)| w).sum();
        (FIGURE_SIZE.0, PANEL_UNIT * total)
    }
}

/// Width in pixels of the colour bar's panel.
const COLOUR_BAR_PANEL: u32 = 150;

impl HeatMap {
    /// The largest value, the top of the colour scale (at least a tiny positive number).
    fn max_value(&self) -> f64 {
        self.values
            .iter()
            .flatten()
            .copied()
            .fold(f64::MIN_POSITIVE, f64::max)
    }

    /// The colour-scale position `t ∈ [0, 1]` of a value whose scale tops out at `vmax`.
    fn scale_position(&self, v: f64, vmax: f64) -> f64 {
        match self.scale {
            ColourScale::Linear => v / vmax,
            ColourScale::Log10 { floor } => {
                let (lo, hi) = (floor.log10(), vmax.max(floor * 10.0).log10());
                (v.max(floor).log10() - lo) / (hi - lo)
            }
        }
    }

    /// The colour bar's axis range, in the units its ticks are written from: the values for a
    /// linear scale, their log10 for a logarithmic one.
    fn bar_range(&self, vmax: f64) -> Range<f64> {
        match self.scale {
            ColourScale::Linear => 0.0..vmax,
            ColourScale::Log10 { floor } => floor.log10()..vmax.max(floor * 10.0).log10(),
        }
    }

    /// A tick label of the colour bar at axis position `v` (see [`Self::bar_range`]).
    fn bar_label(&self, v: f64) -> String {
        match self.scale {
            ColourScale::Linear => format!("{v:.3}"),
            ColourScale::Log10 { .. } => format!("{:.0e}", 10f64.powf(v)),
        }
    }

    /// Half-widths of the cells around the centres `c` (uniform grids assumed).
    fn half_step(c: &[f64]) -> f64 {
        if c.len() < 2 {
            0.5
        } else {
            0.5 * (c[c.len() - 1] - c[0]) / (c.len() - 1) as f64
        }
    }
}

impl Figure for HeatMap {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(text)?;
        let root = root.titled(&self.title, (FONT, 26)).map_err(text)?;
        let (width, _) = root.dim_in_pixel();
        let (map_area, bar_area) = root.split_horizontally(width - COLOUR_BAR_PANEL);
        let vmax = self.max_value();
        let (hx, hy) = (Self::half_step(&self.x), Self::half_step(&self.y));
        let x_range = self.x[0] - hx..self.x[self.x.len() - 1] + hx;
        let y_range = self.y[0] - hy..self.y[self.y.len() - 1] + hy;
        let mut chart = ChartBuilder::on(&map_area)
            .margin(18)
            .x_label_area_size(56)
            .y_label_area_size(80)
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(text)?;
        chart
            .plotting_area()
            .draw(&Rectangle::new(
                [(x_range.start, y_range.start), (x_range.end, y_range.end)],
                colour_map(0.0).filled(),
            ))
            .map_err(text)?;
        let cells = self.x.iter().zip(&self.values).flat_map(|(&x, column)| {
            self.y
                .iter()
                .zip(column)
                .filter(|(_, v)| **v > 0.0)
                .map(move |(&y, &v)| {
                    Rectangle::new(
                        [(x - hx, y - hy), (x + hx, y + hy)],
                        colour_map(self.scale_position(v, vmax)).filled(),
                    )
                })
        });
        chart.draw_series(cells).map_err(text)?;
        let x_span = x_range.end - x_range.start;
        let y_span = y_range.end - y_range.start;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&|v| tick_label(*v, x_span))
            .y_label_formatter(&|v| tick_label(*v, y_span))
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style((FONT, 16))
            .axis_desc_style((FONT, 20))
            .draw()
            .map_err(text)?;
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(18)
            .margin_bottom(74)
            .margin_right(10)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..1.0, self.bar_range(vmax))
            .map_err(text)?;
        const STEPS: usize = 256;
        let range = self.bar_range(vmax);
        let at = |t: f64| range.start + t * (range.end - range.start);
        bar.draw_series((0..STEPS).map(|i| {
            let (lo, hi) = (i as f64 / STEPS as f64, (i + 1) as f64 / STEPS as f64);
            Rectangle::new(
                [(0.0, at(lo)), (1.0, at(hi))],
                colour_map(0.5 * (lo + hi)).filled(),
            )
        }))
        .map_err(text)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&self.colour_label)
            .y_label_formatter(&|v| self.bar_label(*v))
            .label_style((FONT, 14))
            .axis_desc_style((FONT, 18))
            .draw()
            .map_err(text)
    }
}

/// A perceptually ordered colour map (viridis, linearly interpolated between five of its
/// colours) for `t ∈ [0, 1]`, clamped.
pub fn colour_map(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let scaled = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (scaled.floor() as usize).min(STOPS.len() - 2);
    let f = scaled - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels() {
        assert_eq!(tick_label(100.0, 1000.0), "100");
        assert_eq!(tick_label(0.30000000000000004, 0.8), "0.3");
        assert_eq!(log_tick_label(0.0), "1");
        assert_eq!(log_tick_label(0.5), "3.2");
        assert_eq!(log_tick_label(3.0), "1000");
    }

    #[test]
    fn colour_map_ends() {
        assert_eq!(colour_map(0.0), RGBColor(68, 1, 84));
        assert_eq!(colour_map(1.0), RGBColor(253, 231, 37));
        assert_eq!(colour_map(2.0), colour_map(1.0));
    }
}
