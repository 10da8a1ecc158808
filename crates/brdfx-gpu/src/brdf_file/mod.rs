//! Disney BRDF Explorer `.brdf` files (the analytic format, described in the repository's
//! `docs/brdf-file-format.md`): reading them and running their GLSL in the [`crate::evaluator`]
//! like a built-in model (writing built-in models as `.brdf` files is [`crate::brdf_export`]).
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
//!
//! The concepts, one module each: the parameter lines ([`parameters`]); the std140 uniform
//! block they fill ([`std140`]); the GLSL wrapper and naga ([`glsl`]); the checks made in the
//! user's terms before naga sees the shader ([`shader_checks`], with the comment-stripping
//! lexer [`lexing`] and the loop detection [`loops`]).
//!
//! **Hostile input.** A file is read through [`brdfx_io::read_text_capped`] up to
//! [`MAX_FILE_BYTES`] (a directory, device or binary file refused); a leading UTF-8
//! byte-order mark is skipped. Every pass of ours is linear in the file (the
//! duplicate check is a hash set, the shader lines are mapped back by one index). Before naga
//! sees the shader, brdfx checks the file in the user's terms ([`shader_checks`]); naga itself
//! runs on a thread with a [`NAGA_STACK_BYTES`] stack.

mod glsl;
mod lexing;
mod loops;
mod parameters;
mod shader_checks;
mod std140;

pub use parameters::BrdfParam;

use crate::brdf_declarations::{declaration, interned_id, interned_specs};
use crate::context::GpuContext;
use crate::error::{BrdfErrorKind, BrdfFileError, GpuError, Result};
use crate::evaluator::EvalKernel;
use brdfx_core::glam::Vec3;
use brdfx_core::{ParamSpec, ParamValues};
use glsl::on_big_stack;
use parameters::{named, parse_parameter};
use shader_checks::check_shader;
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

/// The writer moved to [`crate::brdf_export`]; re-exported for existing callers.
pub use crate::brdf_export::export_brdf;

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

#[cfg(test)]
mod tests;
