//! The paper's Fig. 9 and the honest cost of `f_416`: the default teapot rendered with `f_416`
//! beside the same teapot with Blinn, the per-pixel difference `|f_416 − f_B|` in false colour
//! with a colour bar, and a zone map of the branch `f_416` took at each pixel; with the share of
//! lit pixels in each zone and, optionally, measured frame times of Blinn, `f_16` and `f_416` in
//! the same run.
//!
//! The difference is the BRDF's, in sr⁻¹: `specular · |f_416(c) − c^n|` at the pixel's
//! `c = N·H` for the light (the diffuse terms cancel; `specular` is the mean of the specular
//! colour's channels). Zones are [`brdfx_core::lobe::TwoPieceLobe::zone`] of the same `c`;
//! "unlit" is the teapot where `N·L ≤ 0` or `N·V ≤ 0`.

use crate::bench::{FrameTiming, bench_frames, timing_table};
use crate::bitmap_font::{HEIGHT as GLYPH_HEIGHT, draw_text, text_width};
use crate::output::Frame;
use crate::render::{RenderError, RenderOptions, render_with};
use crate::scene::Scene;
use brdfx_core::join::JoinRule;
use brdfx_core::lobe::{LobeZone, TwoPieceLobe, blinn};
use image::{Rgb, RgbImage};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Side of each of the four panels, pixels.
pub const PANEL: u32 = 512;
/// Size of the frames timed when timing is asked for.
pub const TIMING_SIZE: u32 = 1024;
/// Frames per model in the timing.
pub const TIMING_REPEATS: usize = 9;

const PAD: u32 = 16;
const TEXT_SCALE: u32 = 2;
const TITLE: u32 = GLYPH_HEIGHT * TEXT_SCALE + 12;
const LEGEND: u32 = 4 * 26;
const CANVAS: Rgb<u8> = Rgb([255, 255, 255]);
const INK: Rgb<u8> = Rgb([0, 0, 0]);

/// Zone colours (Okabe–Ito palette, distinguishable with colour-blindness).
const EPICENTRE_COLOUR: Rgb<u8> = Rgb([230, 159, 0]);
const ATTENUATION_COLOUR: Rgb<u8> = Rgb([86, 180, 233]);
const CUT_COLOUR: Rgb<u8> = Rgb([204, 121, 167]);
const UNLIT_COLOUR: Rgb<u8> = Rgb([70, 70, 70]);

/// Fractions of the lit pixels in each zone of `f_416` (they sum to 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ZoneShares {
    /// `γ ≤ merge(n)`: `f_4`.
    pub epicentre: f64,
    /// `merge(n) < γ < lim(n)`: `f_16`.
    pub attenuation: f64,
    /// `γ ≥ lim(n)`: zero.
    pub cut: f64,
}

/// What [`fig9`] measured.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fig9Report {
    pub image: PathBuf,
    pub panel_size: u32,
    pub n: f32,
    pub join: String,
    /// Pixels the teapot covers, and those the light reaches.
    pub covered_pixels: usize,
    pub lit_pixels: usize,
    pub zone_share: ZoneShares,
    /// Over lit pixels, sr⁻¹.
    pub max_abs_diff: f64,
    pub mean_abs_diff: f64,
    /// Largest per-pixel radiance difference between the two renders, any channel,
    /// W·m⁻²·sr⁻¹.
    pub max_radiance_diff: f64,
    /// Frame times of Blinn, `f_16`, `f_416` at [`TIMING_SIZE`]², when asked for.
    pub timing: Option<Vec<FrameTiming>>,
}

/// The five-stop viridis map (matplotlib's, sampled at 0, ¼, ½, ¾, 1) at `t ∈ [0, 1]`.
fn viridis(t: f32) -> Rgb<u8> {
    const STOPS: [[f32; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    Rgb([0, 1, 2].map(|k| (a[k] + f * (b[k] - a[k]) + 0.5) as u8))
}

fn fill_rect(image: &mut RgbImage, x: u32, y: u32, w: u32, h: u32, colour: Rgb<u8>) {
    for yy in y..(y + h).min(image.height()) {
        for xx in x..(x + w).min(image.width()) {
            image.put_pixel(xx, yy, colour);
        }
    }
}

fn blit(canvas: &mut RgbImage, panel: &RgbImage, x: u32, y: u32) {
    for (px, py, p) in panel.enumerate_pixels() {
        canvas.put_pixel(x + px, y + py, *p);
    }
}

/// Renders the figure into `out_dir/fig9.png` and measures it; with `timing`, also times
/// Blinn, `f_16` and `f_416` on the 1024² teapot (a few seconds).
pub fn fig9(out_dir: &Path, timing: bool) -> Result<Fig9Report, RenderError> {
    let mut scene = Scene::default_teapot();
    scene.set_size(PANEL, PANEL)?;
    scene.set_model("f416")?;
    scene.set_param("n", "120")?;
    let values = scene.material.values().clone();
    let n = values.float("n");
    let join = JoinRule::from_index(values.choice("join"));
    let specular = values.colour("specular").to_array().iter().sum::<f32>() / 3.0;
    let lobe = TwoPieceLobe::f416(n, join);

    let options = RenderOptions {
        aux: true,
        ..Default::default()
    };
    let quiet = |_: f32| {};
    let f416_frame = render_with(&scene, options, &quiet)?;
    let mut blinn_scene = scene.clone();
    blinn_scene.set_model("blinn")?;
    let blinn_frame = render_with(&blinn_scene, options, &quiet)?;

    let aux = f416_frame.aux.as_ref().expect("aux requested");
    let mut diff_panel = RgbImage::new(PANEL, PANEL);
    let mut zone_panel = RgbImage::new(PANEL, PANEL);
    let mut diffs = vec![None; aux.first_light.len()];
    let (mut covered, mut epicentre, mut attenuation, mut cut) = (0usize, 0usize, 0usize, 0usize);
    for (k, lit) in aux.first_light.iter().enumerate() {
        let (x, y) = (k as u32 % PANEL, k as u32 / PANEL);
        if aux.coverage[k] > 0.0 {
            covered += 1;
        }
        let Some(lit) = lit else {
            if aux.coverage[k] > 0.0 {
                zone_panel.put_pixel(x, y, UNLIT_COLOUR);
            }
            continue;
        };
        let c = lit.n_dot_h;
        let colour = match lobe.zone(c) {
            LobeZone::Epicentre => {
                epicentre += 1;
                EPICENTRE_COLOUR
            }
            LobeZone::Attenuation => {
                attenuation += 1;
                ATTENUATION_COLOUR
            }
            LobeZone::Cut => {
                cut += 1;
                CUT_COLOUR
            }
        };
        zone_panel.put_pixel(x, y, colour);
        diffs[k] = Some(f64::from(specular * (lobe.eval(c) - blinn(c, n)).abs()));
    }
    let lit = epicentre + attenuation + cut;
    let lit_diffs: Vec<f64> = diffs.iter().flatten().copied().collect();
    let max_abs_diff = lit_diffs.iter().copied().fold(0.0, f64::max);
    let mean_abs_diff = lit_diffs.iter().sum::<f64>() / lit_diffs.len().max(1) as f64;
    for (k, d) in diffs.iter().enumerate() {
        if let Some(d) = d {
            let t = if max_abs_diff > 0.0 {
                d / max_abs_diff
            } else {
                0.0
            };
            diff_panel.put_pixel(k as u32 % PANEL, k as u32 / PANEL, viridis(t as f32));
        }
    }
    let max_radiance_diff = max_radiance_difference(&f416_frame, &blinn_frame);
    let share = |count: usize| count as f64 / lit.max(1) as f64;
    let zone_share = ZoneShares {
        epicentre: share(epicentre),
        attenuation: share(attenuation),
        cut: share(cut),
    };

    let canvas = compose(
        &f416_frame.to_srgb8(scene.output.exposure),
        &blinn_frame.to_srgb8(scene.output.exposure),
        &diff_panel,
        &zone_panel,
        n,
        max_abs_diff,
        &zone_share,
    );
    std::fs::create_dir_all(out_dir)
        .map_err(|e| RenderError::Io(format!("cannot create {}", out_dir.display()), e))?;
    let image = out_dir.join("fig9.png");
    crate::output::save_png(&canvas, &image).map_err(RenderError::Output)?;

    let timing = if timing {
        Some(bench_frames(
            TIMING_SIZE,
            &["blinn", "f16", "f416"],
            TIMING_REPEATS,
        )?)
    } else {
        None
    };
    Ok(Fig9Report {
        image,
        panel_size: PANEL,
        n,
        join: JoinRule::NAMES[values.choice("join")].to_string(),
        covered_pixels: covered,
        lit_pixels: lit,
        zone_share,
        max_abs_diff,
        mean_abs_diff,
        max_radiance_diff,
        timing,
    })
}

fn max_radiance_difference(a: &Frame, b: &Frame) -> f64 {
    a.pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| (0..3).map(move |c| f64::from((p[c] - q[c]).abs())))
        .fold(0.0, f64::max)
}

/// The 2 × 2 figure with titles, the colour bar and the zone legend.
fn compose(
    f416: &RgbImage,
    blinn: &RgbImage,
    diff: &RgbImage,
    zones: &RgbImage,
    n: f32,
    max_abs_diff: f64,
    shares: &ZoneShares,
) -> RgbImage {
    let width = 3 * PAD + 2 * PANEL;
    let height = 2 * PAD + 2 * (TITLE + PANEL) + PAD + LEGEND;
    let mut canvas = RgbImage::from_pixel(width, height, CANVAS);
    let (x0, x1) = (PAD, 2 * PAD + PANEL);
    let (y0, y1) = (PAD, PAD + TITLE + PANEL + PAD);
    let title = |canvas: &mut RgbImage, x: u32, y: u32, text: &str| {
        draw_text(canvas, i64::from(x), i64::from(y), text, TEXT_SCALE, INK);
    };
    title(&mut canvas, x0, y0, &format!("F416, N = {n}"));
    title(&mut canvas, x1, y0, &format!("BLINN (N.H)^N, N = {n}"));
    title(&mut canvas, x0, y1, "|F416 - FB|  (1/SR)");
    title(&mut canvas, x1, y1, "ZONE OF F416 AT EACH PIXEL");
    blit(&mut canvas, f416, x0, y0 + TITLE);
    blit(&mut canvas, blinn, x1, y0 + TITLE);
    blit(&mut canvas, diff, x0, y1 + TITLE);
    blit(&mut canvas, zones, x1, y1 + TITLE);

    // Colour bar under the difference panel, with ticks at 0, half and the maximum.
    let bar_y = y1 + TITLE + PANEL + PAD;
    for i in 0..PANEL {
        let colour = viridis(i as f32 / (PANEL - 1) as f32);
        fill_rect(&mut canvas, x0 + i, bar_y, 1, 18, colour);
    }
    for (fraction, value) in [(0.0, 0.0), (0.5, 0.5 * max_abs_diff), (1.0, max_abs_diff)] {
        let label = if value == 0.0 {
            "0".to_string()
        } else {
            format!("{value:.2e}")
        };
        let tick_x = x0 + (fraction * f64::from(PANEL - 1)) as u32;
        fill_rect(
            &mut canvas,
            tick_x.min(x0 + PANEL - 2),
            bar_y + 18,
            2,
            6,
            INK,
        );
        let w = text_width(&label, TEXT_SCALE);
        let left =
            (i64::from(tick_x) - i64::from(w) / 2).clamp(i64::from(x0), i64::from(x0 + PANEL - w));
        draw_text(
            &mut canvas,
            left,
            i64::from(bar_y + 28),
            &label,
            TEXT_SCALE,
            INK,
        );
    }

    // Zone legend under the zone panel: one row per zone, swatch and label.
    let entries = [
        (
            EPICENTRE_COLOUR,
            format!("EPICENTRE F4 {:.1}%", 100.0 * shares.epicentre),
        ),
        (
            ATTENUATION_COLOUR,
            format!("ATTENUATION F16 {:.1}%", 100.0 * shares.attenuation),
        ),
        (CUT_COLOUR, format!("CUT TO 0 {:.1}%", 100.0 * shares.cut)),
        (UNLIT_COLOUR, "UNLIT".to_string()),
    ];
    for (i, (colour, label)) in entries.iter().enumerate() {
        let (x, y) = (x1, bar_y + i as u32 * 26);
        fill_rect(&mut canvas, x, y, 18, 18, *colour);
        draw_text(
            &mut canvas,
            i64::from(x + 26),
            i64::from(y + 2),
            label,
            TEXT_SCALE,
            INK,
        );
    }
    canvas
}

impl Fig9Report {
    /// A section for the paper's report.md.
    pub fn markdown(&self) -> String {
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let mut out = format!(
            "### Fig. 9: the teapot with `f_416` and with Blinn\n\n\
             ![Fig. 9](fig9.png)\n\n\
             The default scene (Newell's teapot, one point light, `n = {n}`, join `{join}`) at \
             {s}×{s}: `f_416` (top left), Blinn `c^n` (top right), `|f_416 − f_B|` in sr⁻¹ \
             (bottom left) and the branch `f_416` took at each pixel (bottom right).\n\n\
             | quantity | value |\n|---|---|\n\
             | pixels covered / lit | {covered} / {lit} |\n\
             | lit pixels in the epicentre (`f_4`) | {e} |\n\
             | lit pixels in the attenuation zone (`f_16`) | {a} |\n\
             | lit pixels cut to zero | {c} |\n\
             | max \\|f_416 − f_B\\| over lit pixels | {max:.3e} sr⁻¹ |\n\
             | mean \\|f_416 − f_B\\| over lit pixels | {mean:.3e} sr⁻¹ |\n\
             | max radiance difference, any channel | {rad:.3e} W·m⁻²·sr⁻¹ |\n",
            n = self.n,
            join = self.join,
            s = self.panel_size,
            covered = self.covered_pixels,
            lit = self.lit_pixels,
            e = pct(self.zone_share.epicentre),
            a = pct(self.zone_share.attenuation),
            c = pct(self.zone_share.cut),
            max = self.max_abs_diff,
            mean = self.mean_abs_diff,
            rad = self.max_radiance_diff,
        );
        if let Some(timing) = &self.timing {
            out.push_str(&format!(
                "\nFrame times in the same run ({} frames each, median; visibility is the frame \
                 with shading replaced by a constant):\n\n\
                 | model | median ms | ratio to Blinn | shading ms | shading ns/pixel |\n\
                 |---|---|---|---|---|\n",
                TIMING_REPEATS
            ));
            for t in timing {
                out.push_str(&format!(
                    "| {} | {:.2} | {:.3} | {:.2} | {:.1} |\n",
                    t.model, t.median_ms, t.ratio_to_first, t.shading_ms, t.shading_ns_per_pixel
                ));
            }
            if let Some(first) = timing.first() {
                out.push_str(&format!(
                    "\n{}×{} teapot, 1 sample per pixel, {} shaded pixels, {} threads; \
                     visibility alone {:.2} ms. The lobe is a small part of a frame: \
                     the whole-image gain of `f_416` over Blinn is the ratio above, not the \
                     per-evaluation ratio of the paper's Fig. 5.\n",
                    first.width,
                    first.height,
                    first.shaded_pixels,
                    first.threads,
                    first.visibility_ms
                ));
            }
        }
        out
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the report serialises")
    }

    /// The timing table as plain text, if timed.
    pub fn timing_text(&self) -> Option<String> {
        self.timing.as_deref().map(timing_table)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_and_report() {
        let dir = std::env::temp_dir().join(format!("brdfx-render-fig9-{}", std::process::id()));
        let report = fig9(&dir, false).unwrap();
        assert!(report.image.exists());
        let sum =
            report.zone_share.epicentre + report.zone_share.attenuation + report.zone_share.cut;
        assert!((sum - 1.0).abs() < 1e-9);
        assert!(report.lit_pixels > 1000 && report.lit_pixels <= report.covered_pixels);
        assert!(report.zone_share.epicentre > 0.0 && report.zone_share.attenuation > 0.0);
        assert!(report.max_abs_diff > 0.0 && report.max_abs_diff < 0.05);
        assert!(report.mean_abs_diff <= report.max_abs_diff);
        assert!(report.markdown().contains("epicentre"));
        let json: serde_json::Value = serde_json::from_str(&report.to_json()).unwrap();
        assert_eq!(json["n"], 120.0);
    }

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), Rgb([68, 1, 84]));
        assert_eq!(viridis(1.0), Rgb([253, 231, 37]));
        assert_eq!(viridis(f32::NAN), Rgb([68, 1, 84]));
    }
}
