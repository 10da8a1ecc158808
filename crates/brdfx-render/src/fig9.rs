//! The data of the paper's Fig. 9 and the honest cost of `f_416`: the default teapot rendered
//! with `f_416` beside the same teapot with Blinn, the per-pixel difference `|f_416 − f_B|`, and
//! the branch `f_416` took at each pixel; with the share of lit pixels in each zone and,
//! optionally, measured frame times of Blinn, `f_16` and `f_416` in the same run. The figure
//! itself (layout, text, colour bar) is drawn by `brdfx-paper`.
//!
//! The difference is the BRDF's, in sr⁻¹: `specular · |f_416(c) − c^n|` at the pixel's
//! `c = N·H` for the light (the diffuse terms cancel; `specular` is the mean of the specular
//! colour's channels). Zones are [`brdfx_core::lobe::TwoPieceLobe::zone`] of the same `c`;
//! "unlit" is the teapot where `N·L ≤ 0` or `N·V ≤ 0`.

use crate::bench::{FrameTiming, bench_frames, timing_table};
use crate::output::Frame;
use crate::render::{RenderError, RenderOptions, render_with};
use crate::scene::Scene;
use brdfx_core::join::JoinRule;
use brdfx_core::lobe::{LobeZone, TwoPieceLobe, blinn};
use image::RgbImage;
use serde::Serialize;

/// Side of each of the four panels, pixels.
pub const PANEL: u32 = 512;
/// Size of the frames timed when timing is asked for.
pub const TIMING_SIZE: u32 = 1024;
/// Frames per model in the timing.
pub const TIMING_REPEATS: usize = 9;

/// What the teapot shows at one pixel of the zone map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelZone {
    /// The teapot does not cover the pixel.
    Background,
    /// The teapot is there but `N·L ≤ 0` or `N·V ≤ 0`.
    Unlit,
    /// The branch of `f_416` taken at the pixel's `N·H`.
    Lit(LobeZone),
}

/// The four panels of Fig. 9, each [`PANEL`]² and row-major.
#[derive(Clone, Debug)]
pub struct Fig9Panels {
    /// The teapot with `f_416` and with Blinn, 8-bit sRGB at the scene's exposure.
    pub f416: RgbImage,
    pub blinn: RgbImage,
    /// `specular · |f_416(c) − c^n|` in sr⁻¹ at lit pixels, `None` elsewhere.
    pub difference: Vec<Option<f64>>,
    pub zones: Vec<PixelZone>,
}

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

/// Renders the panels and measures them; with `timing`, also times Blinn, `f_16` and `f_416`
/// on the 1024² teapot (a few seconds).
pub fn fig9(timing: bool) -> Result<(Fig9Panels, Fig9Report), RenderError> {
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
    let mut zones = vec![PixelZone::Background; aux.first_light.len()];
    let mut difference = vec![None; aux.first_light.len()];
    for (k, lit) in aux.first_light.iter().enumerate() {
        match lit {
            Some(lit) => {
                let c = lit.n_dot_h;
                zones[k] = PixelZone::Lit(lobe.zone(c));
                difference[k] = Some(f64::from(specular * (lobe.eval(c) - blinn(c, n)).abs()));
            }
            None if aux.coverage[k] > 0.0 => zones[k] = PixelZone::Unlit,
            None => {}
        }
    }
    let count = |zone: PixelZone| zones.iter().filter(|&&z| z == zone).count();
    let covered = zones.len() - count(PixelZone::Background);
    let [epicentre, attenuation, cut] = [LobeZone::Epicentre, LobeZone::Attenuation, LobeZone::Cut]
        .map(|zone| count(PixelZone::Lit(zone)));
    let lit = epicentre + attenuation + cut;
    let lit_diffs: Vec<f64> = difference.iter().flatten().copied().collect();
    let max_abs_diff = lit_diffs.iter().copied().fold(0.0, f64::max);
    let mean_abs_diff = lit_diffs.iter().sum::<f64>() / lit_diffs.len().max(1) as f64;
    let max_radiance_diff = max_radiance_difference(&f416_frame, &blinn_frame);
    let share = |count: usize| count as f64 / lit.max(1) as f64;
    let zone_share = ZoneShares {
        epicentre: share(epicentre),
        attenuation: share(attenuation),
        cut: share(cut),
    };

    let panels = Fig9Panels {
        f416: f416_frame.to_srgb8(scene.output.exposure),
        blinn: blinn_frame.to_srgb8(scene.output.exposure),
        difference,
        zones,
    };
    let timing = if timing {
        Some(bench_frames(
            TIMING_SIZE,
            &["blinn", "f16", "f416"],
            TIMING_REPEATS,
        )?)
    } else {
        None
    };
    let report = Fig9Report {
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
    };
    Ok((panels, report))
}

fn max_radiance_difference(a: &Frame, b: &Frame) -> f64 {
    a.pixels
        .iter()
        .zip(&b.pixels)
        .flat_map(|(p, q)| (0..3).map(move |c| f64::from((p[c] - q[c]).abs())))
        .fold(0.0, f64::max)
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
    fn panels_and_report() {
        let (panels, report) = fig9(false).unwrap();
        let pixels = (PANEL * PANEL) as usize;
        assert_eq!(panels.f416.dimensions(), (PANEL, PANEL));
        assert_eq!(
            (panels.difference.len(), panels.zones.len()),
            (pixels, pixels)
        );
        let lit = panels
            .zones
            .iter()
            .filter(|z| matches!(z, PixelZone::Lit(_)))
            .count();
        assert_eq!(lit, report.lit_pixels);
        assert_eq!(panels.difference.iter().flatten().count(), lit);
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
}
