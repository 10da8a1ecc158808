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
use brdfx_core::sampling::Sample;
use brdfx_core::sampling::columns::{DrawColumns, SampleColumns};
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

    /// The shading geometry of `hit`: the point, the geometric normal and the local frame
    /// from the interpolated normal (and tangent, for anisotropic models), both turned
    /// towards the viewer, and the view in that frame.
    fn point(&self, hit: &Hit) -> ShadingPoint {
        let (u, v) = (hit.u, hit.v);
        let [i0, i1, i2] = self.mesh.triangles[hit.triangle as usize].map(|i| i as usize);
        let w = 1.0 - u - v;
        let m = self.mesh;
        let p = w * m.positions[i0] + u * m.positions[i1] + v * m.positions[i2];
        let mut n = (w * m.normals[i0] + u * m.normals[i1] + v * m.normals[i2]).normalize_or_zero();
        let view = match self.eye {
            Some(eye) => (eye - p).normalize_or_zero(),
            None => self.view_direction,
        };
        let mut ng = self.face_normals[hit.triangle as usize];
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
        let frame = ShadingFrame { t, b, n };
        ShadingPoint {
            triangle: hit.triangle,
            weights: (w, u, v),
            p,
            ng,
            frame,
            view,
            v_local: frame.to_local(view),
        }
    }

    /// The light of the scene's lights (not the environment's) reflected at `point`.
    fn direct(&self, point: &ShadingPoint) -> Shaded {
        let ShadingPoint {
            triangle,
            weights,
            p,
            ng,
            frame,
            view,
            v_local,
        } = *point;
        let n = frame.n;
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
                && !self.unoccluded(bvh, triangle, weights, p, ng, towards, distance)
            {
                continue;
            }
            let f = eval_above_horizon(self.brdf, frame.to_local(towards), v_local);
            radiance += f * irradiance * cos_l;
            if k == 0 && self.record_first_light {
                first_light = Some(LitSample {
                    n_dot_h: (towards + view).normalize_or_zero().dot(n),
                    n_dot_l: cos_l,
                    n_dot_v: v_local.z,
                });
            }
        }
        Shaded {
            radiance,
            first_light,
        }
    }

    /// The environment's light reflected at `point` (seen from above its horizon) by
    /// [`ibl::estimate`], with the model's sample `brdf_sample` and the light sample of `hit`'s
    /// random numbers.
    fn environment_light(
        &self,
        environment: &EnvironmentMap,
        point: &ShadingPoint,
        brdf_sample: Option<Sample>,
        hit: &Hit,
    ) -> Vec3 {
        let bvh = self.bvh.as_ref().filter(|_| self.environment_shadows);
        let visible = |d: Vec3| {
            bvh.is_none_or(|bvh| {
                self.unoccluded(
                    bvh,
                    point.triangle,
                    point.weights,
                    point.p,
                    point.ng,
                    d,
                    f32::INFINITY,
                )
            })
        };
        let evaluate = |l: Vec3, v: Vec3| eval_above_horizon(self.brdf, l, v);
        ibl::estimate(
            environment,
            self.brdf,
            &evaluate,
            self.sampling,
            &point.frame,
            point.v_local,
            brdf_sample,
            uniform_pair(self.seed, hit.pixel, hit.sample, DIMENSION_LIGHT),
            &visible,
        )
    }

    /// Shades every hit of `hits` into `out` (cleared first; one [`Shaded`] per hit, in
    /// order): the scene's lights hit by hit, and the environment's light with the model's
    /// samples of all the hits drawn at once, over columns ([`Brdf::sample_columns`], the
    /// vectorised form of [`Brdf::sample`]: its samples within float rounding), with the
    /// random numbers of each hit's pixel and sample. `scratch` keeps its allocations from
    /// call to call.
    pub fn shade_hits(&self, hits: &[Hit], scratch: &mut HitScratch, out: &mut Vec<Shaded>) {
        out.clear();
        if self.mode == ShadingMode::Constant {
            out.extend(hits.iter().map(|_| Shaded {
                radiance: Vec3::ONE,
                first_light: None,
            }));
            return;
        }
        let HitScratch {
            points,
            draws,
            samples,
        } = scratch;
        points.clear();
        points.extend(hits.iter().map(|hit| self.point(hit)));
        out.extend(points.iter().map(|point| self.direct(point)));
        let Some(environment) = self.environment else {
            return;
        };
        let sampled = self.sampling != Sampling::Light;
        if sampled {
            draws.resize(hits.len());
            samples.resize(hits.len());
            for (i, (hit, point)) in hits.iter().zip(points.iter()).enumerate() {
                let u = uniform_pair(self.seed, hit.pixel, hit.sample, DIMENSION_BRDF);
                for (column, x) in draws.v.iter_mut().zip(point.v_local.to_array()) {
                    column[i] = x;
                }
                for (column, x) in draws.u.iter_mut().zip(u) {
                    column[i] = x;
                }
            }
            self.brdf.sample_columns(draws, samples);
        }
        for (i, ((hit, point), shaded)) in hits.iter().zip(points.iter()).zip(out).enumerate() {
            if point.v_local.z > 0.0 {
                let brdf_sample = if sampled { samples.get(i) } else { None };
                shaded.radiance += self.environment_light(environment, point, brdf_sample, hit);
            }
        }
    }
}

/// A visible sample as the frame loop finds it: triangle `triangle` at barycentrics `(u, v)`
/// (weights `1 − u − v`, `u`, `v` of its corners), in pixel `pixel` (its index in the whole
/// frame, row by row), the pixel's sample `sample`; the last two select the random numbers of
/// the environment's estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub triangle: u32,
    pub u: f32,
    pub v: f32,
    pub pixel: u32,
    pub sample: u32,
}

/// The shading geometry of a [`Hit`] ([`Shader::point`]).
#[derive(Clone, Copy, Debug)]
struct ShadingPoint {
    triangle: u32,
    /// The barycentric weights `(1 − u − v, u, v)`.
    weights: (f32, f32, f32),
    p: Vec3,
    /// The geometric normal, on the viewer's side.
    ng: Vec3,
    frame: ShadingFrame,
    /// Unit direction towards the viewer (world).
    view: Vec3,
    /// `view` in `frame`.
    v_local: Vec3,
}

/// What [`Shader::shade_hits`] reuses from call to call: the hits' geometry and the columns
/// of their BRDF draws and samples.
#[derive(Default)]
pub struct HitScratch {
    points: Vec<ShadingPoint>,
    draws: DrawColumns,
    samples: SampleColumns,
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
