//! Running a file's shader: the wrapper naga's GLSL front end compiles (`#version 450`, the
//! std140 parameter block of [`super::std140`] — a `#define NAME (brdfx_bool_NAME != 0)`
//! restores each `bool` — the evaluator's storage buffers and a generated compute entry point
//! that normalises `L` and `V`, returns zero at or below the horizon, calls `BRDF(L, V,
//! N = (0,0,1), X = (1,0,0), Y = (0,1,0))` and zeroes non-finite results: the guards of
//! `Brdf::f`); compilation and validation by naga on a thread with a
//! [`super::NAGA_STACK_BYTES`] stack, its errors mapped back to the `.brdf` file's lines; and
//! the translation to WGSL for the renderer.

use super::{BrdfFile, BrdfParam, NAGA_STACK_BYTES};
use crate::error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
use crate::evaluator::WORKGROUP_SIZE;

impl BrdfFile {
    /// The lines the wrapper puts before the shader block.
    fn wrapper_head(&self) -> String {
        use std::fmt::Write as _;
        let mut members = String::new();
        let mut defines = String::new();
        for p in self.block_order() {
            let _ = match p {
                BrdfParam::Float { name, .. } => writeln!(members, "    float {name};"),
                BrdfParam::Bool { name, .. } => {
                    let _ = writeln!(members, "    int brdfx_bool_{name};");
                    writeln!(defines, "#define {name} (brdfx_bool_{name} != 0)")
                }
                BrdfParam::Colour { name, .. } => writeln!(members, "    vec3 {name};"),
            };
        }
        if self.params.is_empty() {
            members.push_str("    float brdfx_unused;\n");
        }
        format!(
            "#version 450\n\
             layout(local_size_x = {WORKGROUP_SIZE}) in;\n\
             layout(std140, set = 0, binding = 0) uniform BrdfxParameters {{\n{members}}};\n\
             layout(std430, set = 0, binding = 1) readonly buffer BrdfxDirections {{ vec4 brdfx_directions[]; }};\n\
             layout(std430, set = 0, binding = 2) buffer BrdfxValues {{ vec4 brdfx_values[]; }};\n\
             {defines}"
        )
    }

    /// The GLSL naga compiles: wrapper head, the shader block, the generated entry point.
    pub fn wrapped_glsl(&self) -> String {
        format!(
            "{}{}\n{}",
            self.wrapper_head(),
            self.shader,
            GLSL_ENTRY_POINT.replace("WORKGROUP_SIZE", &WORKGROUP_SIZE.to_string())
        )
    }

    /// The `.brdf` line of a 1-based line of [`Self::wrapped_glsl`], if it is a shader line.
    fn file_line(&self, wrapped_line: usize) -> Option<usize> {
        let head = self.wrapper_head().lines().count();
        wrapped_line
            .checked_sub(head + 1)
            .and_then(|i| self.shader_lines.get(i).copied())
    }

    fn glsl_error(&self, source: &str, offset: Option<u32>, message: String) -> BrdfFileError {
        let wrapped_line = offset.map(|o| {
            source[..(o as usize).min(source.len())]
                .matches('\n')
                .count()
                + 1
        });
        let line = wrapped_line.and_then(|l| self.file_line(l));
        let message = match (line, wrapped_line) {
            (None, Some(_)) => format!(
                "GLSL does not compile (in the generated wrapper, check the BRDF signature and parameter names): {message}"
            ),
            _ => format!("GLSL does not compile: {message}"),
        };
        BrdfFileError {
            path: self.path.clone(),
            line,
            kind: BrdfErrorKind::Glsl,
            message,
        }
    }

    /// Compiles the wrapped GLSL with naga (GLSL front end, then validation), mapping errors to
    /// the file's lines.
    pub fn compile(&self) -> Result<naga::Module, BrdfFileError> {
        on_big_stack(|| self.compile_here()).unwrap_or_else(|message| {
            Err(BrdfFileError {
                path: self.path.clone(),
                line: None,
                kind: BrdfErrorKind::Glsl,
                message,
            })
        })
    }

    /// [`Self::compile`] on the calling thread.
    fn compile_here(&self) -> Result<naga::Module, BrdfFileError> {
        let source = self.wrapped_glsl();
        let module =
            crate::export::parse_glsl(naga::ShaderStage::Compute, &source).map_err(|e| {
                let first = e.errors.first();
                let message = e
                    .errors
                    .iter()
                    .map(|err| err.kind.to_string())
                    .collect::<Vec<_>>()
                    .join("; ");
                self.glsl_error(
                    &source,
                    first.map(|err| err.meta.to_range().map_or(0, |r| r.start as u32)),
                    message,
                )
            })?;
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .map_err(|e| {
            let offset = e
                .spans()
                .next()
                .and_then(|(span, _)| span.to_range())
                .map(|r| r.start as u32);
            self.glsl_error(&source, offset, e.to_string())
        })?;
        Ok(module)
    }

    /// This file's BRDF as WGSL for other pipelines (the renderer): naga's translation of the
    /// compiled GLSL without its entry point, every function, constant and global renamed
    /// `user_*` (so they cannot clash with the shader library), the parameter uniform moved to
    /// `@group(group) @binding(binding)` (the evaluator's storage buffers to group 3, unused),
    /// and a guarded `fn NAME(L: vec3<f32>, V: vec3<f32>) -> vec3<f32>` calling `BRDF(L, V, N,
    /// X, Y)` in the local frame (see [`crate::shaders::guarded_brdf`]). Needs the library
    /// prelude in the same module.
    pub fn wgsl_function(&self, name: &str, group: u32, binding: u32) -> Result<String> {
        let mut module = self.compile()?;
        module.entry_points.clear();
        let rename = |old: &mut Option<String>, fallback: &str| {
            *old = Some(format!("user_{}", old.as_deref().unwrap_or(fallback)));
        };
        for (_, function) in module.functions.iter_mut() {
            rename(&mut function.name, "function");
        }
        for (_, constant) in module.constants.iter_mut() {
            rename(&mut constant.name, "constant");
        }
        for (_, global) in module.global_variables.iter_mut() {
            rename(&mut global.name, "global");
            if let Some(resource) = global.binding.as_mut() {
                *resource = if resource.binding == 0 {
                    naga::ResourceBinding { group, binding }
                } else {
                    naga::ResourceBinding {
                        group: 3,
                        binding: resource.binding,
                    }
                };
            }
        }
        let source = self.wrapped_glsl();
        let info = crate::shaders::validate(self.id, &module, &source)?;
        let wgsl =
            naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())
                .map_err(|e| GpuError::Shader {
                    what: format!("{} (WGSL back end)", self.path),
                    message: e.to_string(),
                })?;
        let call = "user_BRDF(l.xyz, v.xyz, vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0))";
        Ok(format!(
            "// From {} (GLSL translated by naga).\n{wgsl}\n{}",
            self.path,
            crate::shaders::guarded_brdf(name, "", call)
        ))
    }
}

/// Runs `work` on a scoped thread with a [`NAGA_STACK_BYTES`] stack (naga's GLSL front end
/// recurses per nesting level); `Err` if the thread could not start or panicked. A browser
/// page has no threads: there `work` runs on the page's own stack, which the web build links
/// 32 MiB deep for this (`crates/brdfx-web/build.rs`).
pub(super) fn on_big_stack<T: Send>(
    work: impl FnOnce() -> T + Send,
) -> std::result::Result<T, String> {
    if cfg!(target_arch = "wasm32") {
        return Ok(work());
    }
    std::thread::scope(|scope| {
        let handle = std::thread::Builder::new()
            .name("brdfx-naga".to_string())
            .stack_size(NAGA_STACK_BYTES)
            .spawn_scoped(scope, work)
            .map_err(|e| format!("cannot start the shader compiler's thread: {e}"))?;
        handle.join().map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| panic.downcast_ref::<&str>().copied())
                .unwrap_or("no message");
            format!("the shader compiler failed: {what}")
        })
    })
}

/// The generated entry point of a wrapped `.brdf` shader (same bindings and indexing as the
/// built-in kernels; glam's normalisation order).
const GLSL_ENTRY_POINT: &str = "
bool brdfx_finite(float x) { return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u; }
vec4 brdfx_try_normalize(vec3 d) {
    float rcp = 1.0 / sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (brdfx_finite(rcp) && rcp > 0.0) { return vec4(d * rcp, 1.0); }
    return vec4(0.0);
}
void main() {
    uint brdfx_i = gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * WORKGROUP_SIZEu;
    if (brdfx_i >= uint(brdfx_values.length())) { return; }
    vec4 brdfx_l = brdfx_try_normalize(brdfx_directions[2u * brdfx_i].xyz);
    vec4 brdfx_v = brdfx_try_normalize(brdfx_directions[2u * brdfx_i + 1u].xyz);
    vec3 brdfx_value = vec3(0.0);
    if (brdfx_l.w != 0.0 && brdfx_v.w != 0.0 && brdfx_l.z > 0.0 && brdfx_v.z > 0.0) {
        brdfx_value = BRDF(brdfx_l.xyz, brdfx_v.xyz, vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0));
        if (!(brdfx_finite(brdfx_value.x) && brdfx_finite(brdfx_value.y) && brdfx_finite(brdfx_value.z))) {
            brdfx_value = vec3(0.0);
        }
        brdfx_value = max(brdfx_value, vec3(0.0));
    }
    brdfx_values[brdfx_i] = vec4(brdfx_value, 0.0);
}
";
