//! The 3D lobe (Disney's "3D Plot"): for the incident direction, the surface
//! `r(V) = plotted f(L, V)` over the hemisphere of views, drawn as a wireframe in each BRDF's
//! colour with the normal (grey), the incident direction (yellow) and its mirror (white);
//! drag to orbit, scroll to zoom, "reset" to go back.

use super::{View, ViewContext};
use crate::curves::{curve, lobe_grid};
use crate::ranges::{LOBE_ZOOM, PITCH_DEG};
use crate::state::ViewSettings;
use egui::{Color32, Pos2, Stroke};
use glam::{Mat3, Vec3};

/// Polar rings and azimuth segments of the wireframe.
const RINGS: usize = 19;
const SEGMENTS: usize = 36;

pub struct Lobe3dView;

/// Projects a local-frame point (normal `+Z`) onto the view's rect: orbit by yaw about the
/// normal and pitch about the horizontal, orthographic, the largest radius `reach` filling
/// half the rect's smaller side at zoom 1.
fn projector(settings: &ViewSettings, rect: egui::Rect, reach: f32) -> impl Fn(Vec3) -> Pos2 {
    let rotation = Mat3::from_rotation_x(-settings.lobe_pitch_deg.to_radians())
        * Mat3::from_rotation_z(-settings.lobe_yaw_deg.to_radians());
    let scale = 0.45 * rect.width().min(rect.height()) * settings.lobe_zoom / reach.max(1e-6);
    let centre = rect.center() + egui::vec2(0.0, 0.3 * rect.height());
    move |p: Vec3| {
        // Screen: x right, the normal up; depth is dropped.
        let q = rotation * Vec3::new(p.x, -p.y, p.z);
        Pos2::new(centre.x + scale * q.x, centre.y - scale * q.z)
    }
}

impl View for Lobe3dView {
    fn name(&self) -> &'static str {
        "lobe-3d"
    }

    fn title(&self) -> &'static str {
        "3D lobe"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        let s = &mut ctx.state.settings;
        ui.horizontal(|ui| {
            ui.add(
                egui::Slider::new(&mut s.lobe_zoom, LOBE_ZOOM.inclusive())
                    .logarithmic(true)
                    .text("zoom"),
            );
            if ui.button("reset").clicked() {
                let d = ViewSettings::default();
                (s.lobe_yaw_deg, s.lobe_pitch_deg, s.lobe_zoom) =
                    (d.lobe_yaw_deg, d.lobe_pitch_deg, d.lobe_zoom);
            }
        });
        let globals = ctx.state.globals;
        let grid = lobe_grid(&globals, RINGS, SEGMENTS);
        let mut surfaces = Vec::new();
        for plotted in ctx.plotted() {
            match curve(&plotted.reflectance, &grid, &globals, plotted.channel) {
                Ok(values) => {
                    let points: Vec<Vec3> = grid
                        .pairs
                        .iter()
                        .zip(&values)
                        .map(|((_, v), [_, r])| *v * (*r as f32).max(0.0))
                        .collect();
                    surfaces.push((plotted.colour, points));
                }
                Err(e) => ctx.state.report_error(format!("{}: {e}", plotted.label)),
            }
        }
        let reach = surfaces
            .iter()
            .flat_map(|(_, p)| p.iter().map(|q| q.length()))
            .fold(0.0f32, f32::max)
            .max(1e-6);
        let (response, painter) = ui.allocate_painter(
            ui.available_size().max(egui::vec2(200.0, 200.0)),
            egui::Sense::click_and_drag(),
        );
        let s = &mut ctx.state.settings;
        let drag = response.drag_delta();
        s.lobe_yaw_deg = (s.lobe_yaw_deg + drag.x * 0.5).rem_euclid(360.0);
        s.lobe_pitch_deg = PITCH_DEG.clamp(s.lobe_pitch_deg + drag.y * 0.5);
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            s.lobe_zoom = LOBE_ZOOM.clamp(s.lobe_zoom * (scroll * 0.002).exp());
        }
        let project = projector(s, response.rect, reach);
        painter.rect_filled(response.rect, 0.0, ui.visuals().extreme_bg_color);
        let l = globals.incident();
        let axes = [
            (Vec3::Z, Color32::GRAY),
            (l, Color32::YELLOW),
            (brdfx_core::geometry::mirror(l), Color32::WHITE),
        ];
        for (d, colour) in axes {
            painter.line_segment(
                [project(Vec3::ZERO), project(d * reach)],
                Stroke::new(1.5, colour),
            );
        }
        for (colour, points) in &surfaces {
            let stroke = Stroke::new(1.0, *colour);
            for ring in 0..RINGS {
                let row: Vec<Pos2> = (0..=SEGMENTS)
                    .map(|k| project(points[ring * SEGMENTS + k % SEGMENTS]))
                    .collect();
                painter.add(egui::Shape::line(row, stroke));
            }
            for segment in 0..SEGMENTS {
                let column: Vec<Pos2> = (0..RINGS)
                    .map(|ring| project(points[ring * SEGMENTS + segment]))
                    .collect();
                painter.add(egui::Shape::line(column, stroke));
            }
        }
    }
}
