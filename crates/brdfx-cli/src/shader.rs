//! `brdfx shader` and `brdfx export-brdf`: a model as code for other programs.

use crate::CliResult;
use crate::args::{ExportBrdfArgs, GlslDialect, ShaderArgs, ShaderLang, ShaderStage, ShaderStyle};
use crate::evaluate::parameters;
use brdfx_core::models::lookup;
use brdfx_gpu::{
    ExportOptions, GlslVersion, Lang, Stage, export_brdf as write_brdf, shader_export,
};

/// The library's export options for the command line's.
fn export_options(args: &ShaderArgs) -> ExportOptions {
    let lang = match args.lang {
        ShaderLang::Wgsl => Lang::Wgsl,
        ShaderLang::Glsl => Lang::Glsl,
        ShaderLang::Hlsl => Lang::Hlsl,
        ShaderLang::Msl => Lang::Msl,
    };
    let module = match (args.style, args.stage) {
        (ShaderStyle::Function, ShaderStage::Any) => None,
        (ShaderStyle::Module, ShaderStage::Any) | (_, ShaderStage::Fragment) => {
            Some(Stage::Fragment)
        }
        (_, ShaderStage::Vertex) => Some(Stage::Vertex),
        (_, ShaderStage::Compute) => Some(Stage::Compute),
    };
    let glsl_version = match args.glsl_version {
        GlslDialect::Core410 => GlslVersion::Core410,
        GlslDialect::Core450 => GlslVersion::Core450,
        GlslDialect::Es300 => GlslVersion::Es300,
    };
    ExportOptions {
        lang,
        bake: args.bake,
        module,
        glsl_version,
    }
}

/// Writes `text` to `output`, or prints it.
fn emit(text: &str, output: Option<&std::path::Path>) -> CliResult {
    match output {
        Some(path) => {
            crate::output::write_file(path, text.as_bytes())?;
            say!("wrote {}", path.display());
        }
        None => say!("{}", text.trim_end()),
    }
    Ok(())
}

pub fn shader(args: &ShaderArgs) -> CliResult {
    if args.all {
        let dir = args
            .output
            .as_deref()
            .unwrap_or(std::path::Path::new("docs/shaders"));
        let count = brdfx_gpu::shader_docs::write(dir).map_err(|e| e.to_string())?;
        say!("wrote {count} files into {}", dir.display());
        return Ok(());
    }
    let model = args.model.as_deref().unwrap_or_default();
    let info = lookup(model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let code = shader_export(info.id, &values, &export_options(args)).map_err(|e| e.to_string())?;
    emit(&code, args.output.as_deref())
}

pub fn export_brdf(args: &ExportBrdfArgs) -> CliResult {
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let text = write_brdf(info.id, &values).map_err(|e| e.to_string())?;
    emit(&text, args.output.as_deref())
}
