//! # brdfx-render
//!
//! A CPU renderer for brdfx: triangle meshes (the Utah teapot built in, spheres, planes, any
//! Wavefront OBJ) shaded per pixel with any model of [`brdfx_core::models::REGISTRY`], driven by
//! a TOML [`scene::Scene`].
//!
//! Radiometry: for a point light of radiant intensity `I` (W/sr) at distance `d`, the outgoing
//! radiance is `L_o = f(L, V) · I · max(0, N·L) / d²`; for a directional light of irradiance
//! `E` (W/m², on a surface facing it), `L_o = f(L, V) · E · max(0, N·L)`; summed over the lights,
//! linear RGB. `f` is the model's BRDF in sr⁻¹, evaluated in the local frame built from the
//! interpolated normal and tangent at every pixel (never interpolated from vertices). The
//! background is black.
//!
//! Modules: [`mesh`] (the mesh type and built-in shapes), [`teapot`], [`obj`], [`camera`],
//! [`scene`].

pub mod camera;
pub mod mesh;
pub mod obj;
pub mod scene;
pub mod teapot;

pub use camera::{Camera, Projection, Ray, RayGenerator};
pub use mesh::{Mesh, MeshError};
pub use scene::{Light, Material, MeshSource, Object, OutputSettings, Scene, SceneError};
