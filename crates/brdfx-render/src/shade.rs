//! Shading a visible point: the local frame from the interpolated normal and tangent, then
//! `L_o = Σ f(L, V) · E_light · max(0, N·L)` over the lights (see the crate documentation).
//!
//! Both sides of a surface are shaded: the geometric normal is turned to agree with the
//! interpolated one, and when the viewer is on its back side the whole frame is flipped.

use crate::bvh::Bvh;
use crate::camera::Projection;
use crate::environment::EnvironmentMap;
use crate::ibl::{self, Sampling, ShadingFrame};
use crate::mesh::{Mesh, orthogonal_tangent, triangle_normal};
use crate::output::LitSample;
use crate::render::RenderOptions;
use crate::scene::{Light, Scene};
use brdfx_core::Brdf;
use brdfx_core::sampling::random::uniform_pair;
use glam::Vec3;

/// Shadow rays start this far (relative to the scene's size) off the surface.
const SHADOW_OFFSET: f32 = 1e-4;

/// How far off the surface shadow rays of `mesh` start: [`SHADOW_OFFSET`] times the diagonal
/// of its bounding box. A shadow ray to a light at distance `d` ends `2 · offset` short of it.
pub fn shadow_offset(mesh: &Mesh) -> f32 {
    SHADOW_OFFSET * mesh.bounds().map_or(1.0, |b| b.size().length().max(1e-6))
}

/// `f(L, V)` for unit `l`, `v` with `l.z > 0` and `v.z > 0`, which the shading loop guarantees
/// (its frame is orthonormal and it skips directions at or below the horizon): the model's
/// `eval_local` without [`Brdf::f`]'s renormalisation, with the same guard against NaN and
/// negative values.
#[inline]
fn eval_above_horizon(brdf: &dyn Brdf, l: Vec3, v: Vec3) -> Vec3 {
    let value = brdf.eval_local(l, v);
    if value.is_finite() {
        value.max(Vec3::ZERO)
    } else {
        Vec3::ZERO
    }
}

/// What the renderer computes at a visible sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadingMode {
    /// The model, every light, shadows as the scene asks.
    Brdf,
    /// Radiance 1 wherever the object is hit: the cost of visibility alone (for benchmarks).
    Constant,
}

/// A light reduced to what the shading loop needs.
#[derive(Clone, Copy, Debug)]
enum PreparedLight {
    Point {
        position: Vec3,
        intensity: Vec3,
        shadows: bool,
    },
    Directional {
        /// Unit vector towards the light.
        towards: Vec3,
        irradiance: Vec3,
        shadows: bool,
    },
}

/// Everything the per-pixel shading reads, built once per render.
pub struct Shader<'a> {
    mesh: &'a Mesh,
    face_normals: Vec<Vec3>,
    brdf: &'a dyn Brdf,
    lights: Vec<PreparedLight>,
    /// The eye for a pinhole; `None` for an orthographic camera, with `view_direction` set.
    eye: Option<Vec3>,
    /// Unit direction towards an orthographic camera.
    view_direction: Vec3,
    bvh: Option<Bvh>,
    shadow_offset: f32,
    mode: ShadingMode,
    record_first_light: bool,
    /// Whether the frame's tangent follows the mesh: for anisotropic models only (see
    /// [`Shader::new`]).
    follow_tangents: bool,
    environment: Option<&'a EnvironmentMap>,
    environment_shadows: bool,
    sampling: Sampling,
    seed: u32,
}

/// The dimensions of [`uniform_pair`] a shading sample uses.
const DIMENSION_BRDF: u32 = 0;
const DIMENSION_LIGHT: u32 = 1;

/// The result of shading one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shaded {
    pub radiance: Vec3,
    /// The first light's cosines where it lights the point (see [`LitSample`]).
    pub first_light: Option<LitSample>,
}

impl<'a> Shader<'a> {
    /// The shading of `mesh` with `brdf` under the scene's lights, seen by its camera. Builds
    /// the shadow hierarchy only if some light casts shadows; `options.aux` fills
    /// [`Shaded::first_light`] (it costs a normalisation). The local frame's tangent follows
    /// the mesh's interpolated tangent when the scene's model is anisotropic; an isotropic
    /// model cannot tell one tangent from another, so it gets the cheapest frame around the
    /// normal (Duff et al. 2017).
    /// An `environment` (the scene's, built) adds image-based lighting, sampled as
    /// `options.sampling` says with random numbers from `options.seed`.
    pub fn new(
        mesh: &'a Mesh,
        brdf: &'a dyn Brdf,
        environment: Option<&'a EnvironmentMap>,
        scene: &Scene,
        options: RenderOptions,
    ) -> Self {
        let camera = &scene.camera;
        let eye =
            matches!(camera.projection, Projection::Perspective { .. }).then_some(camera.position);
        let towards_camera = -camera.basis().forward;
        let (mode, record_first_light) = (options.shading, options.aux);
        let shadows_by_default = scene.output.shadows;
        let face_normals = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                triangle_normal(a, b, c).unwrap_or(Vec3::ZERO)
            })
            .collect();
        let lights: Vec<PreparedLight> = scene
            .lights
            .iter()
            .map(|l| match *l {
                Light::Point {
                    position,
                    intensity,
                    ..
                } => PreparedLight::Point {
                    position,
                    intensity,
                    shadows: l.casts_shadows(shadows_by_default),
                },
                Light::Directional {
                    direction,
                    irradiance,
                    ..
                } => PreparedLight::Directional {
                    towards: -direction.normalize_or_zero(),
                    irradiance,
                    shadows: l.casts_shadows(shadows_by_default),
                },
            })
            .collect();
        let environment_shadows = environment.is_some()
            && scene
                .environment
                .as_ref()
                .and_then(|e| e.shadows)
                .unwrap_or(shadows_by_default);
        let any_shadows = mode == ShadingMode::Brdf
            && (environment_shadows
                || lights.iter().any(|l| match *l {
                    PreparedLight::Point { shadows, .. }
                    | PreparedLight::Directional { shadows, .. } => shadows,
                }));
        Self {
            mesh,
            face_normals,
            brdf,
            lights,
            eye,
            view_direction: towards_camera.normalize_or_zero(),
            bvh: any_shadows.then(|| Bvh::build(mesh)),
            shadow_offset: shadow_offset(mesh),
            mode,
            record_first_light,
            follow_tangents: scene.material.model().anisotropic,
            environment,
            environment_shadows,
            sampling: options.sampling,
            seed: options.seed,
        }
    }

    /// Whether a shadow ray from `p` (on `triangle` at barycentric `weights`, geometric normal
    /// `ng`) along unit `towards` is unblocked for `distance` (infinite for lights at infinity).
    #[allow(clippy::too_many_arguments)]
    fn unoccluded(
        &self,
        bvh: &Bvh,
        triangle: u32,
        weights: (f32, f32, f32),
        p: Vec3,
        ng: Vec3,
        towards: Vec3,
        distance: f32,
    ) -> bool {
        let side = if ng.dot(towards) >= 0.0 { ng } else { -ng };
        let origin = self.shadow_origin(triangle, weights, p, ng) + side * self.shadow_offset;
        !bvh.occluded(origin, towards, distance - 2.0 * self.shadow_offset)
    }

    /// Where a shadow ray leaves the flat triangle: the point lifted onto the smooth surface
    /// the vertex normals describe (J. Hanika, "Hacking the shadow terminator", Ray Tracing
    /// Gems II, 2021): the barycentric blend of `p` projected onto each vertex's tangent
    /// plane, kept only where it lies on the side the geometric normal `ng` faces. Without
    /// it, coarse facets shadow themselves in steps near the terminator.
    fn shadow_origin(&self, triangle: u32, weights: (f32, f32, f32), p: Vec3, ng: Vec3) -> Vec3 {
        let m = self.mesh;
        let corners = self.mesh.triangles[triangle as usize].map(|i| i as usize);
        let lifted = [weights.0, weights.1, weights.2]
            .iter()
            .zip(corners)
            .map(|(&weight, i)| {
                let (q, n) = (m.positions[i], m.normals[i]);
                weight * (p - n * (p - q).dot(n))
            })
            .fold(Vec3::ZERO, |a, b| a + b);
        if (lifted - p).dot(ng) > 0.0 {
            lifted
        } else {
            p
        }
    }

    /// Shades triangle `triangle` at barycentrics `(u, v)` (weights `1 − u − v`, `u`, `v` of its
    /// corners); `pixel` and `sample` select the random numbers of the environment's
    /// estimator.
    #[inline]
    pub fn shade(&self, triangle: u32, u: f32, v: f32, pixel: u32, sample: u32) -> Shaded {
        if self.mode == ShadingMode::Constant {
            return Shaded {
                radiance: Vec3::ONE,
                first_light: None,
            };
        }
        let [i0, i1, i2] = self.mesh.triangles[triangle as usize].map(|i| i as usize);
        let w = 1.0 - u - v;
        let m = self.mesh;
        let p = w * m.positions[i0] + u * m.positions[i1] + v * m.positions[i2];
        let mut n = (w * m.normals[i0] + u * m.normals[i1] + v * m.normals[i2]).normalize_or_zero();
        let view = match self.eye {
            Some(eye) => (eye - p).normalize_or_zero(),
            None => self.view_direction,
        };
        let mut ng = self.face_normals[triangle as usize];
        if n == Vec3::ZERO {
            n = ng;
        }
        if ng.dot(n) < 0.0 {
            ng = -ng;
        }
        if ng.dot(view) < 0.0 {
            n = -n;
            ng = -ng;
        }
        let (t, b) = if self.follow_tangents {
            let tangent = w * m.tangents[i0] + u * m.tangents[i1] + v * m.tangents[i2];
            let t = (tangent - n * n.dot(tangent))
                .try_normalize()
                .unwrap_or_else(|| orthogonal_tangent(n, Vec3::X));
            (t, n.cross(t))
        } else {
            n.any_orthonormal_pair()
        };
        let to_local = |d: Vec3| Vec3::new(d.dot(t), d.dot(b), d.dot(n));
        let v_local = to_local(view);

        let mut radiance = Vec3::ZERO;
        let mut first_light = None;
        for (k, light) in self.lights.iter().enumerate() {
            let (towards, irradiance, shadows, distance) = match *light {
                PreparedLight::Point {
                    position,
                    intensity,
                    shadows,
                } => {
                    let d = position - p;
                    let d2 = d.length_squared();
                    if d2 <= 0.0 {
                        continue;
                    }
                    let dist = d2.sqrt();
                    let inv_dist = 1.0 / dist;
                    (
                        d * inv_dist,
                        intensity * (inv_dist * inv_dist),
                        shadows,
                        dist,
                    )
                }
                PreparedLight::Directional {
                    towards,
                    irradiance,
                    shadows,
                } => (towards, irradiance, shadows, f32::INFINITY),
            };
            let cos_l = n.dot(towards);
            if cos_l <= 0.0 || v_local.z <= 0.0 {
                continue;
            }
            if shadows
                && let Some(bvh) = &self.bvh
                && !self.unoccluded(bvh, triangle, (w, u, v), p, ng, towards, distance)
            {
                continue;
            }
            let f = eval_above_horizon(self.brdf, to_local(towards), v_local);
            radiance += f * irradiance * cos_l;
            if k == 0 && self.record_first_light {
                first_light = Some(LitSample {
                    n_dot_h: (towards + view).normalize_or_zero().dot(n),
                    n_dot_l: cos_l,
                    n_dot_v: v_local.z,
                });
            }
        }
        if let Some(environment) = self.environment
            && v_local.z > 0.0
        {
            let frame = ShadingFrame { t, b, n };
            let bvh = self.bvh.as_ref().filter(|_| self.environment_shadows);
            let visible = |d: Vec3| {
                bvh.is_none_or(|bvh| {
                    self.unoccluded(bvh, triangle, (w, u, v), p, ng, d, f32::INFINITY)
                })
            };
            let evaluate = |l: Vec3, v: Vec3| eval_above_horizon(self.brdf, l, v);
            radiance += ibl::estimate(
                environment,
                self.brdf,
                &evaluate,
                self.sampling,
                &frame,
                v_local,
                uniform_pair(self.seed, pixel, sample, DIMENSION_BRDF),
                uniform_pair(self.seed, pixel, sample, DIMENSION_LIGHT),
                &visible,
            );
        }
        Shaded {
            radiance,
            first_light,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::geometry::direction_from_spherical;
    use brdfx_core::models::REGISTRY;

    /// The shading relies on it: an isotropic model gives the same value in any frame that
    /// shares the normal (both directions turned together about `+Z`).
    #[test]
    fn isotropic_models_ignore_the_tangent() {
        for model in REGISTRY.iter().filter(|m| !m.anisotropic) {
            let brdf = model.default_model();
            for i in 0..30 {
                let l = direction_from_spherical(0.05 + 0.045 * i as f32, 0.7 * i as f32);
                let v = direction_from_spherical(1.4 - 0.04 * i as f32, -0.5 * i as f32);
                let turn = glam::Quat::from_rotation_z(0.3 + 0.9 * i as f32);
                let (a, b) = (brdf.f(l, v), brdf.f(turn * l, turn * v));
                assert!(
                    (a - b).abs().max_element() <= 1e-4 * a.max_element().max(1.0),
                    "{}: {a} vs {b}",
                    model.id
                );
            }
        }
    }

    #[test]
    fn fast_evaluation_matches_the_checked_one() {
        for model in REGISTRY {
            let brdf = model.default_model();
            for i in 0..40 {
                let l = direction_from_spherical(0.02 + 0.038 * i as f32, 0.4 * i as f32);
                let v = direction_from_spherical(1.5 - 0.037 * i as f32, -0.3 * i as f32);
                let (fast, checked) = (eval_above_horizon(brdf.as_ref(), l, v), brdf.f(l, v));
                assert!(
                    (fast - checked).abs().max_element() <= 1e-5 * checked.max_element().max(1.0),
                    "{}: {fast} vs {checked}",
                    model.id
                );
            }
        }
    }
}
