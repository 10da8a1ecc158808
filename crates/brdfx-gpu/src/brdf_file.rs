//! Disney BRDF Explorer `.brdf` files (the analytic format, `shared/reference/brdf-explorer.md`
//! §2): reading them and running their GLSL in the [`crate::evaluator`] like a built-in model
//! (writing built-in models as `.brdf` files is [`crate::brdf_export`]).
//!
//! **Reading** follows the Explorer's `BRDFBase::loadBRDF`: line 1 must start with the word
//! `analytic`; on every later line blank lines and lines whose first non-space character is
//! `#` are dropped, *inside the shader block too*; sections open with `::begin NAME` and close
//! with `::end NAME`, cannot nest, and `::end` must name the open section; `parameters`,
//! `shader` and `isFunc` are known, other sections are ignored with a warning; stray lines
//! outside sections are ignored. Parameter lines are `float NAME MIN MAX DEFAULT`,
//! `bool NAME 0|1` and `color NAME R G B`; extra tokens are ignored as in the Explorer, but a
//! missing or unreadable token is an error here (the Explorer does not diagnose it). The
//! `isFunc` block is kept and unused.
//!
//! **Running.** The shader block is wrapped for naga's GLSL front end ([`BrdfFile::wrapped_glsl`]):
//! `#version 450`, one std140 uniform block `BrdfxParameters` holding the parameters (floats,
//! then bools as `int` — a `#define NAME (brdfx_bool_NAME != 0)` restores the `bool` — then
//! colours, the Explorer's grouping), the evaluator's storage buffers and a generated compute
//! entry point that normalises `L` and `V`, returns zero at or below the horizon, calls
//! `BRDF(L, V, N = (0,0,1), X = (1,0,0), Y = (0,1,0))` and zeroes non-finite results (the
//! guards of `Brdf::f`). Errors name the file, the line of the `.brdf` file (naga's span mapped
//! back through the dropped lines) and naga's message.

use crate::context::GpuContext;
use crate::error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
use crate::evaluator::{EvalKernel, WORKGROUP_SIZE};
use brdfx_core::glam::Vec3;
use brdfx_core::{ParamKind, ParamSpec, ParamValue, ParamValues};

/// The writer moved to [`crate::brdf_export`]; re-exported for existing callers.
pub use crate::brdf_export::export_brdf;

/// One parameter line of a `.brdf` file.
#[derive(Clone, Debug, PartialEq)]
pub enum BrdfParam {
    Float {
        name: String,
        min: f32,
        max: f32,
        default: f32,
    },
    Bool {
        name: String,
        default: bool,
    },
    Colour {
        name: String,
        default: [f32; 3],
    },
}

impl BrdfParam {
    pub fn name(&self) -> &str {
        match self {
            BrdfParam::Float { name, .. }
            | BrdfParam::Bool { name, .. }
            | BrdfParam::Colour { name, .. } => name,
        }
    }

    /// The Explorer's uniform group: floats, then bools, then colours.
    fn group(&self) -> u8 {
        match self {
            BrdfParam::Float { .. } => 0,
            BrdfParam::Bool { .. } => 1,
            BrdfParam::Colour { .. } => 2,
        }
    }
}

/// A parsed analytic `.brdf` file.
#[derive(Clone, Debug)]
pub struct BrdfFile {
    /// The path (or label) the file was read from, for messages.
    pub path: String,
    /// The parameters in file order.
    pub params: Vec<BrdfParam>,
    /// The shader block, `#` lines dropped, lines joined with `\n`.
    pub shader: String,
    /// The 1-based file line of every line of [`Self::shader`].
    pub shader_lines: Vec<usize>,
    /// The `isFunc` block, if any (kept, unused).
    pub is_func: Option<String>,
    /// Warnings (unknown sections).
    pub warnings: Vec<String>,
    /// The parameters as core declarations (leaked once per file, so that
    /// [`ParamValues`] and `--set NAME=VALUE` work as for built-in models).
    specs: &'static [ParamSpec],
    id: &'static str,
}

/// The sections the format knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    Parameters,
    Shader,
    IsFunc,
    Unknown,
}

fn is_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl BrdfFile {
    /// Reads and parses a file.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<BrdfFile> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| GpuError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Ok(Self::parse(&path.display().to_string(), &text)?)
    }

    /// Parses the text of a file; `path` is used in messages and for the model's id.
    pub fn parse(path: &str, text: &str) -> Result<BrdfFile, BrdfFileError> {
        let error = |line: usize, kind: BrdfErrorKind, message: String| BrdfFileError {
            path: path.to_string(),
            line: Some(line),
            kind,
            message,
        };
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
        let header = lines.next().map(|(_, l)| l.trim()).unwrap_or("");
        if header.split_whitespace().next() != Some("analytic") {
            return Err(error(
                1,
                BrdfErrorKind::Header,
                format!("the first line must be 'analytic', found '{header}'"),
            ));
        }
        let mut params = Vec::new();
        let mut shader: Option<(Vec<String>, Vec<usize>)> = None;
        let mut is_func: Option<Vec<String>> = None;
        let mut warnings = Vec::new();
        let mut open: Option<(Section, String, usize)> = None;
        for (number, raw) in lines {
            let trimmed = raw.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            if let Some(rest) = trimmed.strip_prefix("::begin") {
                let name = rest.trim().to_string();
                if let Some((_, open_name, open_line)) = &open {
                    return Err(error(
                        number,
                        BrdfErrorKind::Section,
                        format!(
                            "'::begin {name}' inside section '{open_name}' (opened at line {open_line}); sections cannot nest"
                        ),
                    ));
                }
                let section = match name.as_str() {
                    "parameters" => Section::Parameters,
                    "shader" => {
                        shader.get_or_insert_with(Default::default);
                        Section::Shader
                    }
                    "isFunc" => {
                        is_func.get_or_insert_with(Vec::new);
                        Section::IsFunc
                    }
                    _ => {
                        warnings.push(format!("{path}:{number}: unknown section '{name}' ignored"));
                        Section::Unknown
                    }
                };
                open = Some((section, name, number));
                continue;
            }
            if let Some(rest) = trimmed.strip_prefix("::end") {
                let name = rest.trim();
                match &open {
                    Some((_, open_name, _)) if open_name == name => open = None,
                    Some((_, open_name, open_line)) => {
                        return Err(error(
                            number,
                            BrdfErrorKind::Section,
                            format!(
                                "'::end {name}' does not close the open section '{open_name}' (opened at line {open_line})"
                            ),
                        ));
                    }
                    None => {
                        return Err(error(
                            number,
                            BrdfErrorKind::Section,
                            format!("'::end {name}' without a matching '::begin'"),
                        ));
                    }
                }
                continue;
            }
            match open.as_ref().map(|(s, _, _)| *s) {
                Some(Section::Parameters) => params.push(
                    parse_parameter(trimmed)
                        .map_err(|m| error(number, BrdfErrorKind::Parameter, m))?,
                ),
                Some(Section::Shader) => {
                    if let Some((text, numbers)) = shader.as_mut() {
                        text.push(raw.to_string());
                        numbers.push(number);
                    }
                }
                Some(Section::IsFunc) => {
                    if let Some(text) = is_func.as_mut() {
                        text.push(raw.to_string());
                    }
                }
                Some(Section::Unknown) | None => {}
            }
        }
        if let Some((_, name, line)) = open {
            return Err(error(
                line,
                BrdfErrorKind::Section,
                format!("section '{name}' is never closed with '::end {name}'"),
            ));
        }
        for (i, p) in params.iter().enumerate() {
            if params[..i].iter().any(|q| q.name() == p.name()) {
                return Err(BrdfFileError {
                    path: path.to_string(),
                    line: None,
                    kind: BrdfErrorKind::Parameter,
                    message: format!("parameter '{}' is declared twice", p.name()),
                });
            }
        }
        let Some((shader_text, shader_lines)) = shader else {
            return Err(BrdfFileError {
                path: path.to_string(),
                line: None,
                kind: BrdfErrorKind::Glsl,
                message: "the file has no '::begin shader' block".to_string(),
            });
        };
        let stem = std::path::Path::new(path)
            .file_stem()
            .map_or("brdf".to_string(), |s| s.to_string_lossy().into_owned());
        Ok(BrdfFile {
            path: path.to_string(),
            specs: leak_specs(&params),
            id: Box::leak(stem.into_boxed_str()),
            params,
            shader: shader_text.join("\n"),
            shader_lines,
            is_func: is_func.map(|l| l.join("\n")),
            warnings,
        })
    }

    /// The model id (the file stem).
    pub fn id(&self) -> &'static str {
        self.id
    }

    /// The parameters as core declarations.
    pub fn param_specs(&self) -> &'static [ParamSpec] {
        self.specs
    }

    /// Every parameter at the file's default.
    pub fn defaults(&self) -> ParamValues {
        ParamValues::defaults(self.id, self.specs)
    }

    /// The parameters in uniform-block order (floats, bools, colours; file order within).
    fn block_order(&self) -> Vec<&BrdfParam> {
        let mut ordered: Vec<&BrdfParam> = self.params.iter().collect();
        ordered.sort_by_key(|p| p.group());
        ordered
    }

    /// The std140 byte offset of every parameter in [`Self::block_order`], and the block size.
    fn block_layout(&self) -> (Vec<usize>, usize) {
        let mut offset = 0usize;
        let mut offsets = Vec::new();
        for p in self.block_order() {
            if let BrdfParam::Colour { .. } = p {
                offset = offset.next_multiple_of(16);
                offsets.push(offset);
                offset += 12;
            } else {
                offsets.push(offset);
                offset += 4;
            }
        }
        (offsets, offset.next_multiple_of(16).max(16))
    }

    /// The bytes of the uniform block for `values` (which must be this file's parameters).
    pub fn uniform_bytes(&self, values: &ParamValues) -> Result<Vec<u8>> {
        let (offsets, size) = self.block_layout();
        let mut bytes = vec![0u8; size];
        for (p, offset) in self.block_order().into_iter().zip(offsets) {
            let value = values.get(p.name()).ok_or_else(|| BrdfFileError {
                path: self.path.clone(),
                line: None,
                kind: BrdfErrorKind::Value,
                message: format!("no value for parameter '{}'", p.name()),
            })?;
            let words: Vec<u8> = match value {
                ParamValue::Bool(b) => i32::from(b).to_le_bytes().to_vec(),
                other => bytemuck::cast_slice(&other.to_floats()).to_vec(),
            };
            bytes[offset..offset + words.len()].copy_from_slice(&words);
        }
        Ok(bytes)
    }

    /// The lines the wrapper puts before the shader block.
    fn wrapper_head(&self) -> String {
        let mut members = String::new();
        let mut defines = String::new();
        for p in self.block_order() {
            match p {
                BrdfParam::Float { name, .. } => members.push_str(&format!("    float {name};\n")),
                BrdfParam::Bool { name, .. } => {
                    members.push_str(&format!("    int brdfx_bool_{name};\n"));
                    defines.push_str(&format!("#define {name} (brdfx_bool_{name} != 0)\n"));
                }
                BrdfParam::Colour { name, .. } => members.push_str(&format!("    vec3 {name};\n")),
            }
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

    /// The evaluation kernel of this file.
    pub fn kernel(&self, ctx: &GpuContext) -> Result<EvalKernel> {
        self.compile()?;
        let source = self.wrapped_glsl();
        EvalKernel::from_source(
            ctx,
            self.id,
            "main",
            wgpu::ShaderSource::Glsl {
                shader: source.into(),
                stage: naga::ShaderStage::Compute,
                defines: &[],
            },
        )
    }

    /// `f(L, V)` of this file's BRDF with `values` for every pair.
    pub fn evaluate(
        &self,
        ctx: &GpuContext,
        values: &ParamValues,
        pairs: &[(Vec3, Vec3)],
    ) -> Result<Vec<Vec3>> {
        let bytes = self.uniform_bytes(values)?;
        self.kernel(ctx)?.evaluate(ctx, &bytes, pairs)
    }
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

/// Parses one line of the `parameters` block.
fn parse_parameter(line: &str) -> std::result::Result<BrdfParam, String> {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let kind = tokens[0];
    let name = tokens
        .get(1)
        .ok_or_else(|| format!("'{kind}' parameter without a name"))?
        .to_string();
    if !is_identifier(&name) {
        return Err(format!("parameter name '{name}' is not a GLSL identifier"));
    }
    let number = |i: usize, what: &str| -> std::result::Result<f32, String> {
        let token = tokens
            .get(i)
            .ok_or_else(|| format!("{kind} parameter '{name}' lacks its {what}"))?;
        token
            .parse::<f32>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("{kind} parameter '{name}': {what} '{token}' is not a number"))
    };
    match kind {
        "float" => {
            let (min, max, default) = (
                number(2, "minimum")?,
                number(3, "maximum")?,
                number(4, "default")?,
            );
            if min > max {
                return Err(format!(
                    "float parameter '{name}': minimum {min} exceeds maximum {max}"
                ));
            }
            Ok(BrdfParam::Float {
                name,
                min,
                max,
                default,
            })
        }
        "bool" => match tokens.get(2) {
            Some(&"0") => Ok(BrdfParam::Bool {
                name,
                default: false,
            }),
            Some(&"1") => Ok(BrdfParam::Bool {
                name,
                default: true,
            }),
            Some(other) => Err(format!(
                "bool parameter '{name}': default must be 0 or 1, found '{other}'"
            )),
            None => Err(format!(
                "bool parameter '{name}' lacks its default (0 or 1)"
            )),
        },
        "color" => Ok(BrdfParam::Colour {
            default: [number(2, "red")?, number(3, "green")?, number(4, "blue")?],
            name,
        }),
        other => Err(format!(
            "unknown parameter type '{other}' (expected float, bool or color)"
        )),
    }
}

/// Core declarations for a file's parameters, leaked (a handful of bytes per loaded file).
fn leak_specs(params: &[BrdfParam]) -> &'static [ParamSpec] {
    let leak = |s: &str| -> &'static str { Box::leak(s.to_string().into_boxed_str()) };
    let specs: Vec<ParamSpec> = params
        .iter()
        .map(|p| match p {
            BrdfParam::Float {
                name,
                min,
                max,
                default,
            } => ParamSpec {
                name: leak(name),
                description: "float parameter of a .brdf file",
                kind: ParamKind::Float {
                    min: *min,
                    max: *max,
                },
                default: ParamValue::Float(*default),
            },
            BrdfParam::Bool { name, default } => {
                ParamSpec::boolean(leak(name), "bool parameter of a .brdf file", *default)
            }
            BrdfParam::Colour { name, default } => ParamSpec {
                name: leak(name),
                description: "color parameter of a .brdf file (linear RGB)",
                kind: ParamKind::Colour { max: f32::MAX },
                default: ParamValue::Colour(*default),
            },
        })
        .collect();
    Box::leak(specs.into_boxed_slice())
}

#[cfg(test)]
#[path = "brdf_file_tests.rs"]
mod tests;
