//! # brdfx-gpu
//!
//! The GPU path of brdfx, on wgpu 30 and naga 30:
//!
//! * [`shaders`]: one WGSL shader library for every built-in model, with the parameter block
//!   layout and its derived slots ([`shader_source`], [`BlockLayout`]);
//! * [`model_function`], [`wgsl_subset`], [`export`]: each model as one paste-ready function
//!   with a named parameter struct, derived from the library's WGSL and translated to GLSL,
//!   HLSL and MSL ([`shader_export`]); [`shader_docs`]: the generated `docs/shaders/` folder;
//! * [`context`], [`evaluator`]: a compute pass evaluating any model with any parameters over
//!   a batch of `(L, V)` pairs, tested against the CPU models ([`evaluate_builtin`]);
//! * [`brdf_file`]: Disney BRDF Explorer `.brdf` files read, compiled by naga and run like a
//!   built-in model; [`brdf_export`]: built-in models written as `.brdf` files ([`export_brdf`]);
//! * [`spirv_cost`], [`bench`](mod@bench): the lobes' instruction counts in SPIR-V and their throughput on
//!   the adapter found ([`bench::bench_lobes`]);
//! * [`measured`]: MERL tables looked up on the GPU as the core looks them up;
//! * [`renderer`]: the CPU renderer's scenes drawn with a render pipeline ([`render_gpu`]),
//!   with image-based lighting sampled by each model's own strategy ([`brdf_sampling`]: the
//!   core's `SamplingPlan` in WGSL) and by the environment map.
//!
//! Conventions are brdfx-core's: local frame with the normal `+Z`, tangent `+X`, bitangent
//! `+Y`; `L` and `V` point away from the surface; `f` is in sr⁻¹ without the cosine factor.
//!
//! GPU tests run when an adapter exists (Mesa's lavapipe is enough) and skip with a message
//! otherwise, unless [`context::REQUIRE_GPU_ENV`] is set, which turns a missing adapter into a
//! failure.

pub mod bench;
mod brdf_declarations;
pub mod brdf_export;
pub mod brdf_file;
pub mod brdf_sampling;
pub mod context;
pub mod direction_pairs;
pub mod error;
pub mod evaluator;
pub mod export;
pub mod measured;
pub mod model_function;
pub mod render_cache;
pub mod renderer;
mod renderer_environment;
pub mod sampling;
pub mod shader_docs;
pub mod shaders;
pub mod skips;
pub mod spirv_cost;
mod tile_targets;
pub mod wgsl_subset;

pub use brdf_export::export_brdf;
pub use brdf_file::BrdfFile;
pub use context::GpuContext;
pub use error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
pub use evaluator::{EvalKernel, evaluate_builtin};
pub use export::{ExportOptions, GlslVersion, Lang, Stage, model_function, shader_export};
pub use render_cache::RenderCache;
pub use renderer::{
    GpuRenderOptions, RenderMaterial, render_gpu, render_gpu_cached, render_gpu_cached_async,
    render_gpu_with, render_gpu_with_options,
};
pub use shaders::{BlockLayout, shader_source};
