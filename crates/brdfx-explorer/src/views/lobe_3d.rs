//! The 3D lobe (Disney's "3D Plot"): for the incident direction, the surface
//! `r(V) = plotted f(L, V)` over the hemisphere of views, drawn as a shaded surface in each
//! BRDF's colour (a dense grid, 1° in θV and 2.5° in φV, so a sharp lobe keeps its shape;
//! the triangles of every surface sorted back to front and lit by a light at the viewer,
//! slightly translucent so that overlaid lobes show through), or as a wireframe, with the
//! normal (grey), the incident direction (yellow) and its mirror (white); drag to orbit,
//! scroll to zoom, "reset" to go back.

use super::{View, ViewContext};
use crate::curves::{curve, lobe_grid};
use crate::ranges::{LOBE_ZOOM, PITCH_DEG};
use crate::state::ViewSettings;
use egui::{Color32, Pos2, Stroke};
use glam::{Mat3, Vec3};

/// Polar rings (θV from 0 to 90°, 1° apart) and azimuth segments (2.5° apart) of the surface.
pub const RINGS: usize = 91;
pub const SEGMENTS: usize = 144;

/// The wireframe draws every this many rings and segments of the surface's grid (5°).
const WIRE_RING_STEP: usize = 5;
const WIRE_SEGMENT_STEP: usize = 2;

/// The surface's opacity: overlaid lobes show through one another.
const SURFACE_ALPHA: f32 = 0.85;

#[derive(Default)]
pub struct Lobe3dView {
    /// Lines instead of the shaded surface.
    wireframe: bool,
}

/// The view's rotation (orbit by yaw about the normal, then pitch about the horizontal) of a
/// local-frame point (normal `+Z`): screen x right, the normal up (`z`), `y` away from the
/// viewer (depth).
fn rotation(settings: &ViewSettings) -> Mat3 {
    Mat3::from_rotation_x(-settings.lobe_pitch_deg.to_radians())
        * Mat3::from_rotation_z(-settings.lobe_yaw_deg.to_radians())
}

/// Projects a point already rotated by [`rotation`] onto the view's rect, orthographic, the
/// largest radius `reach` filling half the rect's smaller side at zoom 1 (depth dropped).
fn projector(settings: &ViewSettings, rect: egui::Rect, reach: f32) -> impl Fn(Vec3) -> Pos2 {
    let scale = 0.45 * rect.width().min(rect.height()) * settings.lobe_zoom / reach.max(1e-6);
    let centre = rect.center() + egui::vec2(0.0, 0.3 * rect.height());
    move |q: Vec3| Pos2::new(centre.x + scale * q.x, centre.y - scale * q.z)
}

/// A point of the local frame in the view's frame (see [`rotation`]).
fn to_view(rotation: Mat3, p: Vec3) -> Vec3 {
    rotation * Vec3::new(p.x, -p.y, p.z)
}

/// The shaded surfaces as one mesh: each grid cell two triangles in its surface's colour,
/// smooth-shaded by a light at the viewer (`|N·toward viewer|` at each grid point, both
/// sides, over an ambient third; `N` from the grid's neighbours), every surface's triangles
/// sorted back to front so that the translucent ones blend in order. `surfaces` are points
/// already in the view's frame (see [`to_view`]), `RINGS × SEGMENTS` each.
pub fn shaded_mesh(
    surfaces: &[(Color32, Vec<Vec3>)],
    project: &impl Fn(Vec3) -> Pos2,
) -> egui::Mesh {
    let mut mesh = egui::Mesh::default();
    // (depth, corners); `y` grows away from the viewer.
    let mut triangles: Vec<(f32, [u32; 3])> = Vec::new();
    for (colour, points) in surfaces {
        let first = mesh.vertices.len() as u32;
        let at = |ring: usize, segment: usize| points[ring * SEGMENTS + segment % SEGMENTS];
        for ring in 0..RINGS {
            for segment in 0..SEGMENTS {
                let p = at(ring, segment);
                let along_phi = at(ring, segment + 1) - at(ring, segment + SEGMENTS - 1);
                let along_theta =
                    at((ring + 1).min(RINGS - 1), segment) - at(ring.saturating_sub(1), segment);
                let normal = along_phi.cross(along_theta).try_normalize();
                // Where the grid degenerates (the pole, a lobe shrunk to a point), the radial
                // direction stands in for the normal.
                let normal = normal.or_else(|| p.try_normalize()).unwrap_or(Vec3::NEG_Y);
                let shade = SURFACE_ALPHA * (0.35 + 0.65 * normal.y.abs());
                let lit = |c: u8| (f32::from(c) * shade) as u8;
                let fill = Color32::from_rgba_premultiplied(
                    lit(colour.r()),
                    lit(colour.g()),
                    lit(colour.b()),
                    (255.0 * SURFACE_ALPHA) as u8,
                );
                mesh.colored_vertex(project(p), fill);
            }
        }
        for ring in 0..RINGS - 1 {
            for segment in 0..SEGMENTS {
                let index = |r: usize, k: usize| first + (r * SEGMENTS + k % SEGMENTS) as u32;
                let (a, b) = (index(ring, segment), index(ring, segment + 1));
                let (c, d) = (index(ring + 1, segment + 1), index(ring + 1, segment));
                for corners in [[a, b, c], [a, c, d]] {
                    let depth = corners
                        .iter()
                        .map(|&k| points[(k - first) as usize].y)
                        .sum::<f32>();
                    triangles.push((depth, corners));
                }
            }
        }
    }
    triangles.sort_by(|x, y| y.0.total_cmp(&x.0));
    mesh.indices = triangles.into_iter().flat_map(|(_, c)| c).collect();
    mesh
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
            ui.checkbox(&mut self.wireframe, "wireframe");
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
        let rotation = rotation(s);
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
                [project(Vec3::ZERO), project(to_view(rotation, d * reach))],
                Stroke::new(1.5, colour),
            );
        }
        let surfaces: Vec<(Color32, Vec<Vec3>)> = surfaces
            .into_iter()
            .map(|(colour, points)| {
                let points = points.into_iter().map(|p| to_view(rotation, p)).collect();
                (colour, points)
            })
            .collect();
        if !self.wireframe {
            painter.add(egui::Shape::mesh(shaded_mesh(&surfaces, &project)));
            return;
        }
        for (colour, points) in &surfaces {
            let stroke = Stroke::new(1.0, *colour);
            for ring in (0..RINGS).step_by(WIRE_RING_STEP) {
                let row: Vec<Pos2> = (0..=SEGMENTS)
                    .step_by(WIRE_SEGMENT_STEP)
                    .map(|k| project(points[ring * SEGMENTS + k % SEGMENTS]))
                    .collect();
                painter.add(egui::Shape::line(row, stroke));
            }
            for segment in (0..SEGMENTS).step_by(WIRE_SEGMENT_STEP) {
                let column: Vec<Pos2> = (0..RINGS)
                    .map(|ring| project(points[ring * SEGMENTS + segment]))
                    .collect();
                painter.add(egui::Shape::line(column, stroke));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::geometry::direction_from_spherical;

    /// A unit hemisphere (a constant lobe), in the grid's order.
    fn hemisphere() -> Vec<Vec3> {
        (0..RINGS)
            .flat_map(|ring| {
                (0..SEGMENTS).map(move |segment| {
                    let theta = (90.0 * ring as f32 / (RINGS - 1) as f32).to_radians();
                    let phi = (360.0 * segment as f32 / SEGMENTS as f32).to_radians();
                    direction_from_spherical(theta, phi)
                })
            })
            .collect()
    }

    #[test]
    fn the_surface_is_sorted_back_to_front_and_lit_from_the_viewer() {
        let points = hemisphere();
        let project = |q: Vec3| Pos2::new(q.x, q.z);
        let mesh = shaded_mesh(&[(Color32::WHITE, points.clone())], &project);
        assert_eq!(mesh.vertices.len(), RINGS * SEGMENTS);
        assert_eq!(mesh.indices.len(), 6 * (RINGS - 1) * SEGMENTS);
        let depth = |t: &[u32]| t.iter().map(|&k| points[k as usize].y).sum::<f32>();
        let depths: Vec<f32> = mesh.indices.chunks_exact(3).map(depth).collect();
        assert!(depths.windows(2).all(|w| w[0] >= w[1]), "not back to front");
        // The hemisphere's normal is its radius: brightest where it faces the viewer (−y),
        // ambient where it is seen edge-on (±x).
        let brightness = |direction: Vec3| {
            let k = (0..points.len())
                .min_by(|&a, &b| {
                    let distance = |i: usize| points[i].distance(direction);
                    distance(a).total_cmp(&distance(b))
                })
                .unwrap();
            mesh.vertices[k].color.r()
        };
        let alpha = SURFACE_ALPHA * 255.0;
        assert!(f32::from(brightness(Vec3::NEG_Y)) > 0.98 * alpha);
        assert!(f32::from(brightness(Vec3::X)) < 0.40 * alpha);
        assert!(mesh.vertices.iter().all(|v| v.color.a() == alpha as u8));
    }

    #[test]
    fn a_lobe_shrunk_to_a_point_is_drawn_without_nan() {
        let mesh = shaded_mesh(
            &[(Color32::RED, vec![Vec3::ZERO; RINGS * SEGMENTS])],
            &|q| Pos2::new(q.x, q.z),
        );
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.pos.x == 0.0 && v.color.r() > 0)
        );
    }
}
