//! The lit object (Disney's "Lit Object"): the teapot (or a sphere, a plane, an OBJ file)
//! orbited and zoomed by dragging and scrolling, under the default point light, a
//! directional light, or the built-in sky with BRDF, light or MIS sampling, accumulating
//! while nothing changes (what Disney's tool left unimplemented); the image fills the view.

use super::lit_common::{self, LitTarget};
use super::{View, ViewContext};
use crate::ranges::{OBJECT_ZOOM, PITCH_DEG};
use crate::state::{Lighting, ObjectMesh, ViewSettings};
use brdfx_render::{Environment, EnvironmentSource, Light, MeshSource, Sampling, Scene, Sky};
use glam::Vec3;

/// The image's width over its height (it fills the view's width, or its height).
pub const ASPECT: f32 = 4.0 / 3.0;

#[derive(Default)]
pub struct LitObjectView {
    images: lit_common::LitImages,
    target: LitTarget,
    /// The OBJ path being typed.
    obj_path: String,
}

/// The lit object's scene for the view's settings.
pub fn object_scene(settings: &ViewSettings, width: u32, height: u32) -> Scene {
    let mut scene = Scene::default_teapot();
    scene.object.mesh = match &settings.object_mesh {
        ObjectMesh::Teapot => MeshSource::Teapot,
        // A file given to the page (or dropped) is read from its bytes, wherever it was.
        ObjectMesh::Obj(path) => crate::platform::files::supplied_file(path)
            .map_or_else(|| MeshSource::parse(path, None), MeshSource::SuppliedObj),
        other => MeshSource::parse(other.scene_name(), None),
    };
    let distance = 4.8 / OBJECT_ZOOM.clamp(settings.object_zoom);
    let (yaw, pitch) = (
        settings.object_yaw_deg.to_radians(),
        PITCH_DEG.clamp(settings.object_pitch_deg).to_radians(),
    );
    scene.camera.position = distance
        * Vec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        );
    scene.camera.look_at = Vec3::ZERO;
    scene.camera.width = width;
    scene.camera.height = height;
    match settings.object_lighting {
        Lighting::Point => {}
        Lighting::Directional => {
            let d = super::lit_sphere::light_direction(
                settings.sphere_light_theta_deg,
                settings.sphere_light_phi_deg,
            );
            scene.lights = vec![Light::Directional {
                direction: -d,
                irradiance: Vec3::splat(3.0),
                shadows: None,
            }];
        }
        Lighting::Environment => {
            scene.lights.clear();
            scene.environment = Some(Environment::new(EnvironmentSource::Sky(Sky::default())));
        }
    }
    scene
}

impl View for LitObjectView {
    fn name(&self) -> &'static str {
        "lit-object"
    }

    fn title(&self) -> &'static str {
        "Lit object"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        lit_common::exposure_controls(ui, ctx);
        let s = &mut ctx.state.settings;
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("mesh")
                .selected_text(s.object_mesh.scene_name().to_string())
                .show_ui(ui, |ui| {
                    for mesh in [ObjectMesh::Teapot, ObjectMesh::Sphere, ObjectMesh::Plane] {
                        let name = mesh.scene_name().to_string();
                        ui.selectable_value(&mut s.object_mesh, mesh, name);
                    }
                });
            let label = ui.label("OBJ");
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.obj_path)
                        .desired_width(120.0)
                        .hint_text("path.obj, Enter"),
                )
                .labelled_by(label.id);
            if field.lost_focus() && !self.obj_path.trim().is_empty() {
                s.object_mesh = ObjectMesh::Obj(self.obj_path.trim().to_string());
            }
            egui::ComboBox::from_label("light")
                .selected_text(s.object_lighting.name())
                .show_ui(ui, |ui| {
                    for l in Lighting::ALL {
                        ui.selectable_value(&mut s.object_lighting, l, l.name());
                    }
                });
            if s.object_lighting == Lighting::Environment {
                egui::ComboBox::from_label("sampling")
                    .selected_text(s.object_sampling.name())
                    .show_ui(ui, |ui| {
                        for m in Sampling::ALL {
                            ui.selectable_value(&mut s.object_sampling, m, m.name());
                        }
                    });
            }
            if ui.button("reset camera").clicked() {
                let d = ViewSettings::default();
                (s.object_yaw_deg, s.object_pitch_deg, s.object_zoom) =
                    (d.object_yaw_deg, d.object_pitch_deg, d.object_zoom);
            }
        });
        let Some(index) = self.target.choose(ui, ctx) else {
            ui.label("No BRDF to draw: add one in the list.");
            return;
        };
        let settings = ctx.state.settings.clone();
        let (width, height) = self.images.size(ui, ctx, index, ASPECT);
        let scene = object_scene(&settings, width, height);
        let progressive = settings.object_lighting == Lighting::Environment;
        let extra = [settings.object_sampling.name()];
        if let Some(response) = lit_common::draw(
            ui,
            ctx,
            &mut self.images,
            index,
            &extra,
            &scene,
            progressive,
        ) {
            let s = &mut ctx.state.settings;
            let drag = response.drag_delta();
            s.object_yaw_deg = (s.object_yaw_deg - drag.x * 0.5).rem_euclid(360.0);
            s.object_pitch_deg = PITCH_DEG.clamp(s.object_pitch_deg + drag.y * 0.5);
            if response.hovered() {
                let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                s.object_zoom = OBJECT_ZOOM.clamp(s.object_zoom * (scroll * 0.002).exp());
            }
        }
    }
}
