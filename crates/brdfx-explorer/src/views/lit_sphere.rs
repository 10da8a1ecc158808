//! The lit sphere (Disney's "Lit Sphere"): an orthographic sphere under one directional
//! light, which the user moves by dragging on the sphere (the light comes from the point
//! dragged to); exposure and gamma. The sphere fills the view, at the screen's resolution.

use super::lit_common::{self, LitTarget};
use super::{View, ViewContext};
use crate::ranges::SPHERE_LIGHT_THETA_DEG;
use brdfx_render::{Light, MeshSource, Projection, Scene};
use glam::Vec3;

#[derive(Default)]
pub struct LitSphereView {
    images: lit_common::LitImages,
    target: LitTarget,
}

/// The direction the light comes from, camera frame (`+Z` towards the viewer, `+Y` up).
pub fn light_direction(theta_deg: f32, phi_deg: f32) -> Vec3 {
    brdfx_core::geometry::direction_from_spherical(theta_deg.to_radians(), phi_deg.to_radians())
}

/// The lit sphere's scene: unit sphere, orthographic camera on `+Z`, a directional light of
/// irradiance 3 from `(θ, φ)`.
pub fn sphere_scene(theta_deg: f32, phi_deg: f32, size: u32) -> Scene {
    let mut scene = Scene::default_teapot();
    scene.object.mesh = MeshSource::Sphere;
    scene.object.tessellation = 32;
    scene.camera.position = Vec3::new(0.0, 0.0, 4.0);
    scene.camera.look_at = Vec3::ZERO;
    scene.camera.up = Vec3::Y;
    scene.camera.projection = Projection::Orthographic { height: 2.2 };
    scene.camera.width = size;
    scene.camera.height = size;
    let towards_light = light_direction(theta_deg, phi_deg);
    scene.lights = vec![Light::Directional {
        direction: -towards_light,
        irradiance: Vec3::splat(3.0),
        shadows: None,
    }];
    scene
}

impl View for LitSphereView {
    fn name(&self) -> &'static str {
        "lit-sphere"
    }

    fn title(&self) -> &'static str {
        "Lit sphere"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>) {
        lit_common::exposure_controls(ui, ctx);
        ui.checkbox(&mut ctx.state.settings.sphere_double_theta, "double θ")
            .on_hover_text("a drag sets the light at twice the polar angle of the point");
        let Some(index) = self.target.choose(ui, ctx) else {
            ui.label("No BRDF to draw: add one in the list.");
            return;
        };
        let settings = ctx.state.settings.clone();
        let (side, _) = self.images.size(ui, ctx, index, 1.0);
        let scene = sphere_scene(
            settings.sphere_light_theta_deg,
            settings.sphere_light_phi_deg,
            side,
        );
        let response = lit_common::draw(ui, ctx, &mut self.images, index, &[], &scene, false);
        if let Some(pos) = response.and_then(|r| r.interact_pointer_pos().map(|p| (r.rect, p))) {
            let (rect, p) = pos;
            // The sphere fills 2/2.2 of the image: map the point to the unit disk.
            let x = ((p.x - rect.center().x) / (rect.width() / 2.0)) * 1.1;
            let y = -((p.y - rect.center().y) / (rect.height() / 2.0)) * 1.1;
            let r2: f32 = (x * x + y * y).min(1.0);
            let z = (1.0 - r2).sqrt();
            let d = Vec3::new(x, y, z).normalize_or(Vec3::Z);
            let s = &mut ctx.state.settings;
            let theta = d.z.clamp(-1.0, 1.0).acos().to_degrees();
            s.sphere_light_theta_deg = SPHERE_LIGHT_THETA_DEG.clamp(if s.sphere_double_theta {
                2.0 * theta
            } else {
                theta
            });
            s.sphere_light_phi_deg = d.y.atan2(d.x).to_degrees().rem_euclid(360.0);
        }
    }
}
