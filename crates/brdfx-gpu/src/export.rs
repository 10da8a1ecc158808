//! Shader export: a built-in model as code a user pastes into an engine, in WGSL, GLSL, HLSL
//! or MSL ([`shader_export`]).
//!
//! **Function style** (the default): the WGSL of [`crate::model_function`] — a comment header,
//! the `<Model>Params` struct, the helpers the model uses and
//! `brdf_<id>(L, V, N, X, Y, p)` — translated line by line by [`crate::wgsl_subset`]. No
//! entry point, no bindings, no version line: it compiles in vertex, fragment and compute
//! shaders alike. **Module style** adds what a whole shader of one stage needs (a version
//! line, an entry point calling `brdf_<id>` with the exported values), as the tests compile it.
//!
//! **Checked** (tests): WGSL by naga's validator in all three stages; GLSL by naga's GLSL front
//! end and validator and by glslang (`glslangValidator`) as GLSL 4.50 core (vertex, fragment,
//! compute), 4.10 core and ES 3.00 (vertex, fragment: compute shaders need GLSL 4.30 / ES 3.10).
//! naga has no HLSL or MSL front end and this project's machines have neither `dxc` nor
//! Apple's `metal` compiler, so HLSL and MSL are checked only for the translator's rules.

use crate::error::{GpuError, Result};
use crate::model_function::{model_function_wgsl, params_struct_name};
use crate::shaders::{function_name, validate};
use crate::wgsl_subset::{LocalTypes, Target, translate, translate_expression};
use brdfx_core::models::lookup;
use brdfx_core::{ParamKind, ParamValue, ParamValues};
use std::fmt;
use std::str::FromStr;

/// A shading language brdfx writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lang {
    Wgsl,
    /// GLSL: the function compiles as 4.10 core, 4.50 core and ES 3.00.
    Glsl,
    /// HLSL (shader model 5 and later).
    Hlsl,
    /// Metal Shading Language.
    Msl,
}

impl Lang {
    pub const ALL: [Lang; 4] = [Lang::Wgsl, Lang::Glsl, Lang::Hlsl, Lang::Msl];

    pub fn name(self) -> &'static str {
        match self {
            Lang::Wgsl => "wgsl",
            Lang::Glsl => "glsl",
            Lang::Hlsl => "hlsl",
            Lang::Msl => "msl",
        }
    }

    /// The usual file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Lang::Wgsl => "wgsl",
            Lang::Glsl => "glsl",
            Lang::Hlsl => "hlsl",
            Lang::Msl => "metal",
        }
    }

    fn target(self) -> Option<Target> {
        match self {
            Lang::Wgsl => None,
            Lang::Glsl => Some(Target::Glsl),
            Lang::Hlsl => Some(Target::Hlsl),
            Lang::Msl => Some(Target::Msl),
        }
    }
}

impl fmt::Display for Lang {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Lang {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Lang::ALL
            .into_iter()
            .find(|l| l.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown shading language '{s}' (known: wgsl, glsl, hlsl, msl)"))
    }
}

/// A shader stage of a module-style export.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    Vertex,
    Fragment,
    Compute,
}

impl Stage {
    pub const ALL: [Stage; 3] = [Stage::Vertex, Stage::Fragment, Stage::Compute];

    /// glslang's file extension for the stage.
    pub fn glslang_extension(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::Fragment => "frag",
            Stage::Compute => "comp",
        }
    }

    fn naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vertex => naga::ShaderStage::Vertex,
            Stage::Fragment => naga::ShaderStage::Fragment,
            Stage::Compute => naga::ShaderStage::Compute,
        }
    }
}

/// The GLSL dialect of a module-style GLSL export.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlslVersion {
    /// `#version 410 core` (OpenGL 4.1, macOS; Disney's BRDF Explorer): no compute stage.
    Core410,
    /// `#version 450 core`.
    Core450,
    /// `#version 300 es` (OpenGL ES 3.0, WebGL 2): no compute stage.
    Es300,
}

impl GlslVersion {
    pub const ALL: [GlslVersion; 3] = [
        GlslVersion::Core410,
        GlslVersion::Core450,
        GlslVersion::Es300,
    ];

    /// Whether the version has the stage (compute shaders came with GLSL 4.30 and ES 3.10).
    pub fn has(self, stage: Stage) -> bool {
        self == GlslVersion::Core450 || stage != Stage::Compute
    }

    fn head(self, stage: Stage) -> &'static str {
        match (self, stage) {
            (GlslVersion::Core410, _) => "#version 410 core\n",
            (GlslVersion::Core450, _) => "#version 450 core\n",
            (GlslVersion::Es300, _) => "#version 300 es\nprecision highp float;\n",
        }
    }
}

/// How `brdfx shader` writes a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExportOptions {
    pub lang: Lang,
    /// Inline the parameter values as literals (no struct).
    pub bake: bool,
    /// `None`: the function alone (any stage); `Some(stage)`: a whole shader of that stage.
    pub module: Option<Stage>,
    /// The dialect of a GLSL module.
    pub glsl_version: GlslVersion,
}

impl ExportOptions {
    /// The function alone, not baked.
    pub fn function(lang: Lang) -> Self {
        Self {
            lang,
            bake: false,
            module: None,
            glsl_version: GlslVersion::Core450,
        }
    }
}

/// The exported function of a model in `lang` (choices fixed by `values`; with `bake`, the
/// other parameters inlined too).
pub fn model_function(
    model_id: &str,
    values: &ParamValues,
    bake: bool,
    lang: Lang,
) -> Result<String> {
    let wgsl = model_function_wgsl(model_id, values, bake)?;
    let Some(target) = lang.target() else {
        return Ok(wgsl);
    };
    let (module, info) = crate::shaders::parse_wgsl(model_id, &wgsl)?;
    translate(&wgsl, &LocalTypes::of_module(&module, &info)?, target)
}

/// The call of `brdf_<id>` that a module's entry point makes, and the statement declaring the
/// material `p` it passes (empty when baked), in `lang`.
fn entry_call(
    model_id: &str,
    values: &ParamValues,
    bake: bool,
    lang: Lang,
) -> Result<(String, String)> {
    let info = lookup(model_id)?;
    let target = lang.target();
    let spell = |wgsl: &str| match target {
        Some(t) => translate_expression(wgsl, t),
        None => wgsl.to_string(),
    };
    let vector = |x: f32, y: f32, z: f32| {
        spell(&format!(
            "vec3<f32>({}, {}, {})",
            crate::shaders::float_literal(x),
            crate::shaders::float_literal(y),
            crate::shaders::float_literal(z)
        ))
    };
    let frame = format!(
        "{}, {}, {}, {}, {}",
        vector(0.6, 0.0, 0.8),
        vector(-0.6, 0.0, 0.8),
        vector(0.0, 0.0, 1.0),
        vector(1.0, 0.0, 0.0),
        vector(0.0, 1.0, 0.0)
    );
    let name = function_name(model_id);
    if bake {
        return Ok((String::new(), format!("{name}({frame})")));
    }
    let fields: Vec<String> = info
        .params
        .iter()
        .zip(values.values())
        .filter(|(spec, _)| !matches!(spec.kind, ParamKind::Choice { .. }))
        .map(|(_, value)| match *value {
            ParamValue::Colour([r, g, b]) => vector(r, g, b),
            ParamValue::Float(x) => crate::shaders::float_literal(x),
            ParamValue::Bool(b) => b.to_string(),
            ParamValue::Choice(i) => i.to_string(),
        })
        .collect();
    let ty = params_struct_name(model_id);
    let fields = fields.join(", ");
    let declaration = match lang {
        Lang::Wgsl => format!("let p = {ty}({fields});"),
        Lang::Glsl => format!("{ty} p = {ty}({fields});"),
        Lang::Hlsl | Lang::Msl => format!("{ty} p = {{ {fields} }};"),
    };
    Ok((declaration, format!("{name}({frame}, p)")))
}

/// A whole shader of one stage around the exported function.
fn module_source(
    function: &str,
    declaration: &str,
    call: &str,
    lang: Lang,
    stage: Stage,
    version: GlslVersion,
) -> String {
    let body = |assign: &str| {
        if declaration.is_empty() {
            format!("    {assign};\n")
        } else {
            format!("    {declaration}\n    {assign};\n")
        }
    };
    let main = match (lang, stage) {
        (Lang::Wgsl, Stage::Vertex) => format!(
            "@vertex\nfn brdfx_main() -> @builtin(position) vec4<f32> {{\n{}}}\n",
            body(&format!("return vec4<f32>({call}, 1.0)"))
        ),
        (Lang::Wgsl, Stage::Fragment) => format!(
            "@fragment\nfn brdfx_main() -> @location(0) vec4<f32> {{\n{}}}\n",
            body(&format!("return vec4<f32>({call}, 1.0)"))
        ),
        (Lang::Wgsl, Stage::Compute) => format!(
            "@group(0) @binding(0) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\n\
             @compute @workgroup_size(1)\nfn brdfx_main() {{\n{}}}\n",
            body(&format!("brdfx_values[0] = vec4<f32>({call}, 1.0)"))
        ),
        (Lang::Glsl, Stage::Vertex) => format!(
            "void main() {{\n{}}}\n",
            body(&format!("gl_Position = vec4({call}, 1.0)"))
        ),
        (Lang::Glsl, Stage::Fragment) => format!(
            "layout(location = 0) out vec4 brdfx_colour;\n\nvoid main() {{\n{}}}\n",
            body(&format!("brdfx_colour = vec4({call}, 1.0)"))
        ),
        (Lang::Glsl, Stage::Compute) => format!(
            "layout(local_size_x = 1) in;\nshared vec4 brdfx_value;\n\nvoid main() {{\n{}}}\n",
            body(&format!("brdfx_value = vec4({call}, 1.0)"))
        ),
        (Lang::Hlsl, Stage::Vertex) => format!(
            "float4 brdfx_main() : SV_Position {{\n{}}}\n",
            body(&format!("return float4({call}, 1.0)"))
        ),
        (Lang::Hlsl, Stage::Fragment) => format!(
            "float4 brdfx_main() : SV_Target {{\n{}}}\n",
            body(&format!("return float4({call}, 1.0)"))
        ),
        (Lang::Hlsl, Stage::Compute) => format!(
            "RWStructuredBuffer<float4> brdfx_values : register(u0);\n\n\
             [numthreads(1, 1, 1)]\nvoid brdfx_main() {{\n{}}}\n",
            body(&format!("brdfx_values[0] = float4({call}, 1.0)"))
        ),
        (Lang::Msl, Stage::Vertex) => format!(
            "struct BrdfxVertex {{\n    float4 position [[position]];\n}};\n\n\
             vertex BrdfxVertex brdfx_main() {{\n{}}}\n",
            body(&format!("return BrdfxVertex {{ float4({call}, 1.0) }}"))
        ),
        (Lang::Msl, Stage::Fragment) => format!(
            "fragment float4 brdfx_main() {{\n{}}}\n",
            body(&format!("return float4({call}, 1.0)"))
        ),
        (Lang::Msl, Stage::Compute) => format!(
            "kernel void brdfx_main(device float4 *brdfx_values [[buffer(0)]]) {{\n{}}}\n",
            body(&format!("brdfx_values[0] = float4({call}, 1.0)"))
        ),
    };
    let head = match lang {
        Lang::Glsl => version.head(stage),
        Lang::Msl => "#include <metal_stdlib>\nusing namespace metal;\n",
        Lang::Wgsl | Lang::Hlsl => "",
    };
    let separator = if head.is_empty() { "" } else { "\n" };
    format!("{head}{separator}{function}\n{main}")
}

/// A built-in model as shader code: the function (or, with [`ExportOptions::module`], a whole
/// shader of that stage) in the chosen language.
pub fn shader_export(
    model_id: &str,
    values: &ParamValues,
    options: &ExportOptions,
) -> Result<String> {
    let function = model_function(model_id, values, options.bake, options.lang)?;
    let Some(stage) = options.module else {
        return Ok(function);
    };
    if options.lang == Lang::Glsl && !options.glsl_version.has(stage) {
        return Err(GpuError::Shader {
            what: model_id.to_string(),
            message: "GLSL 4.10 and ES 3.00 have no compute stage (use --glsl-version 450)"
                .to_string(),
        });
    }
    let (declaration, call) = entry_call(model_id, values, options.bake, options.lang)?;
    Ok(module_source(
        &function,
        &declaration,
        &call,
        options.lang,
        stage,
        options.glsl_version,
    ))
}

/// Parses GLSL with naga's GLSL front end (not yet validated).
pub fn parse_glsl(
    stage: naga::ShaderStage,
    source: &str,
) -> Result<naga::Module, naga::front::glsl::ParseErrors> {
    naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(stage), source)
}

/// Whether a WGSL or GLSL module of `stage` compiles with naga (front end and validator).
pub fn naga_check(what: &str, lang: Lang, stage: Stage, code: &str) -> Result<()> {
    match lang {
        Lang::Wgsl => crate::shaders::parse_wgsl(what, code).map(|_| ()),
        Lang::Glsl => {
            let module = parse_glsl(stage.naga(), code).map_err(|e| GpuError::Shader {
                what: what.to_string(),
                message: e.emit_to_string(code),
            })?;
            validate(what, &module, code).map(|_| ())
        }
        Lang::Hlsl | Lang::Msl => Err(GpuError::Shader {
            what: what.to_string(),
            message: format!("naga has no {lang} front end"),
        }),
    }
}

#[cfg(test)]
#[path = "export_tests.rs"]
pub(crate) mod tests;
