//! Disney BRDF Explorer `.brdf` files (the analytic format, described in the repository's
//! `docs/brdf-file-format.md`): reading them and running their GLSL in the [`crate::evaluator`] like a built-in model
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
//!
//! **Hostile input.** A file is read through [`brdfx_io::read_text_capped`] up to
//! [`MAX_FILE_BYTES`] (a directory, device or binary file refused); a leading UTF-8
//! byte-order mark is skipped. Every pass of ours is linear in the file (the
//! duplicate check is a hash set, the shader lines are mapped back by one index). Before naga
//! sees the shader, brdfx checks in the user's terms, with the file's line: the parameters
//! fit one uniform block of [`MAX_UNIFORM_BYTES`] (the size every WebGPU device binds); every
//! default lies in its declared range exactly as `--set` requires; brackets nest at most
//! [`MAX_NESTING`] deep (naga's front end recurses once per level); `BRDF` is defined with the
//! Explorer's signature `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`; and no
//! fragment-shader-only built-in (`dFdx`, `fwidth`, `texture`, …) is used, since brdfx runs
//! BRDFs in compute and render pipelines without derivatives or textures. naga itself runs on
//! a thread with a [`NAGA_STACK_BYTES`] stack.
//!
//! **Loops.** A loop in the user's shader cannot be bounded in general. Drivers cut long loops
//! short (lavapipe after 65 535 iterations) and return whatever the shader computed by then,
//! so a loop whose condition is constant (`while (true)`, `for (;;)`, `do … while (true)`) is
//! reported as a warning; results of files with such loops are not trustworthy.

use crate::brdf_declarations::{declaration, interned_id, interned_specs};
use crate::context::GpuContext;
use crate::error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
use crate::evaluator::{EvalKernel, WORKGROUP_SIZE};
use brdfx_core::glam::Vec3;
use brdfx_core::{ParamError, ParamSpec, ParamValue, ParamValues};
use std::collections::HashSet;

/// The largest `.brdf` file read (Disney's files are a few KiB; 50 000 shader lines fit).
pub const MAX_FILE_BYTES: u64 = 16 << 20;
/// The largest parameter block: `max_uniform_buffer_binding_size` of WebGPU's default limits,
/// which every device brdfx asks for provides.
pub const MAX_UNIFORM_BYTES: usize = 64 << 10;
/// The deepest nesting of `(`, `[` and `{` a shader may have.
pub const MAX_NESTING: usize = 64;
/// The most tokens one function body may have: naga's GLSL front end takes time quadratic in
/// a function's expression count (its typifier re-walks the expression arena), about 1.5 s
/// at this bound and 138 s at ten times it; longer code must be split into functions.
pub const MAX_FUNCTION_TOKENS: usize = 50_000;
/// The stack of the thread naga's GLSL front end and validator run on.
pub const NAGA_STACK_BYTES: usize = 256 << 20;

/// Fragment-shader-only and texture built-ins of GLSL, which a BRDF run in a compute or
/// vertex-independent context cannot use, with what they are.
const UNSUPPORTED_BUILTINS: &[(&str, &str)] = &[
    ("dFdx", "a screen-space derivative"),
    ("dFdy", "a screen-space derivative"),
    ("dFdxFine", "a screen-space derivative"),
    ("dFdyFine", "a screen-space derivative"),
    ("dFdxCoarse", "a screen-space derivative"),
    ("dFdyCoarse", "a screen-space derivative"),
    ("fwidth", "a screen-space derivative"),
    ("fwidthFine", "a screen-space derivative"),
    ("fwidthCoarse", "a screen-space derivative"),
    ("texture", "a texture lookup"),
    ("texture2D", "a texture lookup"),
    ("textureLod", "a texture lookup"),
    ("texelFetch", "a texture lookup"),
    ("gl_FragCoord", "a fragment-shader input"),
    ("gl_FrontFacing", "a fragment-shader input"),
    ("discard", "a fragment-shader statement"),
];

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
    /// The parameters as core declarations (interned, [`crate::brdf_declarations`], so that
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
    /// Reads and parses a file of at most [`MAX_FILE_BYTES`], through
    /// [`brdfx_io::read_text_capped`]: a directory or device is refused before anything is read,
    /// binary data and a larger file with one line.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<BrdfFile> {
        let path = path.as_ref();
        let text = brdfx_io::read_text_capped(path, MAX_FILE_BYTES, ".brdf file")?;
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
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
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
        let mut param_lines = Vec::new();
        let mut block_bytes = 0usize;
        let mut names = HashSet::new();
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
                Some(Section::Parameters) => {
                    let param = parse_parameter(trimmed)
                        .map_err(|m| error(number, BrdfErrorKind::Parameter, m))?;
                    if !names.insert(param.name().to_string()) {
                        let first = params
                            .iter()
                            .position(|p: &BrdfParam| p.name() == param.name())
                            .map_or(0, |i| param_lines[i]);
                        return Err(error(
                            number,
                            BrdfErrorKind::Parameter,
                            format!(
                                "parameter '{}' is declared twice (first at line {first})",
                                param.name()
                            ),
                        ));
                    }
                    // A colour takes a 16-byte slot of the std140 block, a float or bool 4.
                    block_bytes += if matches!(param, BrdfParam::Colour { .. }) {
                        16
                    } else {
                        4
                    };
                    if block_bytes > MAX_UNIFORM_BYTES {
                        return Err(error(
                            number,
                            BrdfErrorKind::Parameter,
                            format!(
                                "too many parameters: they no longer fit the {} KiB uniform block a GPU binds (max_uniform_buffer_binding_size)",
                                MAX_UNIFORM_BYTES >> 10
                            ),
                        ));
                    }
                    params.push(param);
                    param_lines.push(number);
                }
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
        for (param, &line) in params.iter().zip(&param_lines) {
            let spec = declaration(param, "");
            spec.validate(spec.default).map_err(|e| {
                error(
                    line,
                    BrdfErrorKind::Parameter,
                    format!(
                        "the default is refused, as --set would refuse it: {}",
                        named(e, param.name())
                    ),
                )
            })?;
        }
        let Some((shader_text, shader_lines)) = shader else {
            return Err(BrdfFileError {
                path: path.to_string(),
                line: None,
                kind: BrdfErrorKind::Glsl,
                message: "the file has no '::begin shader' block".to_string(),
            });
        };
        let shader_text = shader_text.join("\n");
        check_shader(path, &shader_text, &shader_lines, &mut warnings)
            .map_err(|(line, message)| error(line, BrdfErrorKind::Glsl, message))?;
        let stem = std::path::Path::new(path)
            .file_stem()
            .map_or("brdf".to_string(), |s| s.to_string_lossy().into_owned());
        Ok(BrdfFile {
            path: path.to_string(),
            specs: interned_specs(&params),
            id: interned_id(&stem),
            params,
            shader: shader_text,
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
        self.block_indices()
            .into_iter()
            .map(|i| &self.params[i])
            .collect()
    }

    /// The indices into [`Self::params`] in uniform-block order.
    fn block_indices(&self) -> Vec<usize> {
        let mut ordered: Vec<usize> = (0..self.params.len()).collect();
        ordered.sort_by_key(|&i| self.params[i].group());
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
        // Values are in file order when they are this file's (linear); otherwise by name.
        let own = std::ptr::eq(values.specs(), self.specs);
        for (i, offset) in self.block_indices().into_iter().zip(offsets) {
            let p = &self.params[i];
            let value = if own {
                values.values().get(i).copied()
            } else {
                values.get(p.name())
            };
            let value = value.ok_or_else(|| BrdfFileError {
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

    /// The evaluation kernel of this file.
    /// (wgpu compiles the GLSL again: that too runs on a thread with a large stack.)
    pub fn kernel(&self, ctx: &GpuContext) -> Result<EvalKernel> {
        self.compile()?;
        let source = self.wrapped_glsl();
        on_big_stack(|| {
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
        })
        .unwrap_or_else(|message| Err(GpuError::Device(format!("{}: {message}", self.path))))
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

/// Runs `work` on a scoped thread with a [`NAGA_STACK_BYTES`] stack (naga's GLSL front end
/// recurses per nesting level); `Err` if the thread could not start or panicked.
fn on_big_stack<T: Send>(work: impl FnOnce() -> T + Send) -> std::result::Result<T, String> {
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

/// The shader text with comments replaced by spaces (newlines kept), for the checks below.
fn strip_comments(shader: &str) -> String {
    let bytes = shader.as_bytes();
    let mut out = String::with_capacity(shader.len());
    let mut i = 0;
    let mut start = 0;
    while i < bytes.len() {
        if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'/') {
            out.push_str(&shader[start..i]);
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            start = i;
        } else if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
            out.push_str(&shader[start..i]);
            i += 2;
            while i < bytes.len() && !(bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/')) {
                out.push(if bytes[i] == b'\n' { '\n' } else { ' ' });
                i += 1;
            }
            i = (i + 2).min(bytes.len());
            out.push_str("  ");
            start = i;
        } else {
            i += 1;
        }
    }
    out.push_str(&shader[start.min(shader.len())..]);
    out
}

/// The identifiers of `code` with their byte offsets.
fn identifiers(code: &str) -> impl Iterator<Item = (usize, &str)> {
    let bytes = code.as_bytes();
    let mut i = 0;
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let c = bytes[i];
            if c.is_ascii_alphabetic() || c == b'_' {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                return Some((start, &code[start..i]));
            }
            if c.is_ascii_digit() {
                // Skip a number with its suffix (1.0f, 0x7fu) so that no identifier starts in it.
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                    i += 1;
                }
                continue;
            }
            i += 1;
        }
        None
    })
}

/// The checks made in the user's terms before naga sees the shader (see the module
/// documentation): nesting depth, unsupported built-ins, the `BRDF` signature; unbounded loops
/// are pushed to `warnings`. Errors carry the `.brdf` line.
fn check_shader(
    path: &str,
    shader: &str,
    shader_lines: &[usize],
    warnings: &mut Vec<String>,
) -> std::result::Result<(), (usize, String)> {
    let code = strip_comments(shader);
    // Line starts of the shader text, to map a byte offset to a `.brdf` line in O(log n).
    let mut starts = vec![0usize];
    starts.extend(code.match_indices('\n').map(|(i, _)| i + 1));
    let line_of = |offset: usize| {
        let index = starts.partition_point(|&s| s <= offset).saturating_sub(1);
        shader_lines.get(index).copied().unwrap_or(0)
    };
    let mut depth = 0usize;
    // Braces only: the body of the function being read, its first line and its tokens.
    let mut braces = 0usize;
    let (mut body_start, mut tokens) = (0usize, 0usize);
    let bytes = code.as_bytes();
    for (offset, &c) in bytes.iter().enumerate() {
        let word = c.is_ascii_alphanumeric() || c == b'_' || c == b'.';
        let starts_token = if word {
            offset == 0
                || !(bytes[offset - 1].is_ascii_alphanumeric()
                    || bytes[offset - 1] == b'_'
                    || bytes[offset - 1] == b'.')
        } else {
            c.is_ascii_punctuation()
        };
        if braces > 0 && starts_token {
            tokens += 1;
            if tokens > MAX_FUNCTION_TOKENS {
                return Err((
                    line_of(body_start),
                    format!(
                        "this function has more than {MAX_FUNCTION_TOKENS} tokens; naga's GLSL compiler slows down quadratically with a function's length, so split it into smaller functions"
                    ),
                ));
            }
        }
        if c == b'{' {
            if braces == 0 {
                body_start = offset;
                tokens = 0;
            }
            braces += 1;
        } else if c == b'}' {
            braces = braces.saturating_sub(1);
        }
        match c {
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err((
                        line_of(offset),
                        format!(
                            "brackets nest more than {MAX_NESTING} deep; simplify the expression"
                        ),
                    ));
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    let words: Vec<(usize, &str)> = identifiers(&code).collect();
    for &(offset, word) in &words {
        let called = code[offset + word.len()..].trim_start().starts_with('(');
        let used = |name: &str| name.starts_with("gl_") || name == "discard" || called;
        if let Some((_, what)) = UNSUPPORTED_BUILTINS
            .iter()
            .find(|(name, _)| *name == word && used(name))
        {
            return Err((
                line_of(offset),
                format!(
                    "'{word}' ({what}) is not available: brdfx evaluates BRDF(L, V, N, X, Y) in compute and render pipelines without derivatives, textures or fragment inputs"
                ),
            ));
        }
    }
    let signature = "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)";
    let rest_of = |offset: usize| code[offset..].trim_start();
    let mut defined = false;
    for (k, &(offset, word)) in words.iter().enumerate() {
        if word != "BRDF" || k == 0 {
            continue;
        }
        let after = rest_of(offset + word.len());
        let (_, before) = words[k - 1];
        let declares = after.starts_with('(')
            && code[..offset].trim_end().ends_with(before)
            && !matches!(before, "return" | "else");
        if !declares {
            continue;
        }
        let close = after.find(')').unwrap_or(after.len());
        let arguments: Vec<Vec<&str>> = after[1..close]
            .split(',')
            .map(|a| a.split_whitespace().collect())
            .filter(|a: &Vec<&str>| !a.is_empty())
            .collect();
        let body = after[close.min(after.len())..]
            .trim_start_matches(')')
            .trim_start();
        let all_vec3 = arguments.len() == 5
            && arguments.iter().all(|a| {
                let qualifiers = ["in", "const", "highp", "mediump", "lowp"];
                let a: Vec<&str> = a
                    .iter()
                    .copied()
                    .filter(|t| !qualifiers.contains(t))
                    .collect();
                a.first() == Some(&"vec3")
            });
        if before != "vec3" {
            return Err((
                line_of(offset),
                format!(
                    "BRDF returns '{before}'; it must return vec3 (the Explorer's {signature})"
                ),
            ));
        }
        if !all_vec3 {
            return Err((
                line_of(offset),
                format!("BRDF must take five vec3 arguments, as in the Explorer's {signature}"),
            ));
        }
        defined |= body.starts_with('{');
    }
    if !defined {
        return Err((
            shader_lines.first().copied().unwrap_or(0),
            format!("the shader block defines no {signature}"),
        ));
    }
    for offset in unbounded_loops(&code, &words) {
        warnings.push(format!(
            "{path}:{}: this loop has a constant condition and no break or return; GPUs stop long loops early (lavapipe after 65 535 iterations) and return what was computed by then, so the values may be wrong",
            line_of(offset)
        ));
    }
    Ok(())
}

/// The text from `text`'s first character up to the bracket that closes it (`open`/`close`),
/// without either; `None` if `text` does not start with `open` or never closes.
fn bracketed(text: &str, open: char, close: char) -> Option<&str> {
    let inner = text.strip_prefix(open)?;
    let mut depth = 1usize;
    for (i, c) in inner.char_indices() {
        if c == open {
            depth += 1;
        } else if c == close {
            depth -= 1;
            if depth == 0 {
                return Some(&inner[..i]);
            }
        }
    }
    None
}

/// The offsets of the loops of `code` (comment-free; `words` its identifiers) that cannot end
/// by themselves: a constant condition (`true`, a non-zero number, an empty `for` condition)
/// and no `break` or `return` in the body. naga's own output (`while(true)` with a `break`)
/// is not reported.
fn unbounded_loops(code: &str, words: &[(usize, &str)]) -> Vec<usize> {
    let constant = |condition: &str| {
        let c = condition.trim();
        c.is_empty() || c == "true" || c.parse::<f64>().is_ok_and(|x| x != 0.0)
    };
    let after = |offset: usize, word: &str| code[offset + word.len()..].trim_start();
    // A statement's text: a `{ … }` block, else up to its `;`.
    let statement = |text: &str| -> String {
        bracketed(text, '{', '}')
            .map(str::to_string)
            .unwrap_or_else(|| text.split(';').next().unwrap_or("").to_string())
    };
    let exits = |body: &str| identifiers(body).any(|(_, w)| w == "break" || w == "return");
    let mut found = Vec::new();
    let mut do_tails = HashSet::new();
    for (k, &(offset, word)) in words.iter().enumerate() {
        let rest = after(offset, word);
        let unbounded = match word {
            "do" => {
                let body = statement(rest);
                // The `while` that ends this `do`: the first one after the body.
                let tail = words[k + 1..]
                    .iter()
                    .find(|(o, w)| *w == "while" && *o >= offset + word.len() + body.len())
                    .copied();
                tail.is_some_and(|(o, w)| {
                    do_tails.insert(o);
                    bracketed(after(o, w), '(', ')').is_some_and(constant) && !exits(&body)
                })
            }
            "while" if !do_tails.contains(&offset) => {
                bracketed(rest, '(', ')').is_some_and(|condition| {
                    let body = statement(rest[condition.len() + 2..].trim_start());
                    constant(condition) && !exits(&body)
                })
            }
            "for" => bracketed(rest, '(', ')').is_some_and(|header| {
                let parts: Vec<&str> = header.split(';').collect();
                let body = statement(rest[header.len() + 2..].trim_start());
                parts.len() == 3 && constant(parts[1]) && !exits(&body)
            }),
            _ => false,
        };
        if unbounded {
            found.push(offset);
        }
    }
    found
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

/// `error` about the parameter `name` (a declaration checked before it is interned has an
/// empty name).
fn named(error: ParamError, name: &str) -> ParamError {
    match error {
        ParamError::OutOfRange { reason, .. } => ParamError::OutOfRange {
            name: name.to_string(),
            reason,
        },
        ParamError::WrongKind { expected, .. } => ParamError::WrongKind {
            name: name.to_string(),
            expected,
        },
        other => other,
    }
}

#[cfg(test)]
#[path = "brdf_file_tests.rs"]
mod tests;
