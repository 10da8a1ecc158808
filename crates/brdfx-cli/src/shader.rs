//! `brdfx shader` and `brdfx export-brdf`: a model as code for other programs.

use crate::CliResult;
use crate::args::{ExportBrdfArgs, ShaderArgs, ShaderLang};
use crate::evaluate::parameters;
use brdfx_core::models::lookup;
use brdfx_gpu::{Lang, export_brdf as write_brdf, shader_export};

pub fn shader(args: &ShaderArgs) -> CliResult {
    lookup(&args.model).map_err(|e| e.to_string())?;
    let lang = match args.lang {
        ShaderLang::Wgsl => Lang::Wgsl,
        ShaderLang::Glsl => Lang::Glsl,
        ShaderLang::Hlsl => Lang::Hlsl,
        ShaderLang::Msl => Lang::Msl,
    };
    let code = shader_export(&args.model, lang).map_err(|e| e.to_string())?;
    say!("{}", code.trim_end());
    Ok(())
}

pub fn export_brdf(args: &ExportBrdfArgs) -> CliResult {
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let text = write_brdf(info.id, &values).map_err(|e| e.to_string())?;
    match &args.output {
        Some(path) => {
            brdfx_io::write_atomic(path, text.as_bytes()).map_err(|e| e.to_string())?;
            say!("wrote {}", path.display());
        }
        None => say!("{}", text.trim_end()),
    }
    Ok(())
}
