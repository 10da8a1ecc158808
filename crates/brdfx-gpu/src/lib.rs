//! # brdfx-gpu
//!
//! The GPU path of brdfx: one WGSL shader library for every built-in model ([`shaders`]),
//! its translation to GLSL, HLSL and MSL with naga ([`export`]), a wgpu compute evaluator
//! ([`evaluator`]) that is checked against the CPU models, Disney BRDF Explorer `.brdf` files
//! ([`brdf_file`]), instruction counts of the lobes in SPIR-V ([`spirv_cost`]) and GPU
//! throughput measurements ([`bench`]).
//!
//! Conventions are brdfx-core's: local frame with the normal `+Z`, tangent `+X`, bitangent
//! `+Y`; `L` and `V` point away from the surface; `f` is in sr⁻¹ without the cosine factor.

pub mod bench;
pub mod brdf_file;
pub mod error;
pub mod export;
pub mod renderer;
pub mod shaders;
pub mod spirv_cost;

pub use error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
pub use export::{Lang, shader_export};
pub use shaders::shader_source;
pub mod context;
pub mod direction_pairs;
pub mod evaluator;

pub use brdf_file::{BrdfFile, export_brdf};
pub use context::GpuContext;
pub use evaluator::{EvalKernel, evaluate_builtin};
pub use renderer::{RenderMaterial, render_gpu, render_gpu_with};
