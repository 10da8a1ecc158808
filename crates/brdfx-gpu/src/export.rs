//! Shader export: a built-in model's WGSL translated by naga's back ends into the shading
//! language a user pastes into an engine.
//!
//! The module exported is [`crate::shaders::shader_source`] for a
//! [`crate::shaders::BlockLayout::Declared`] block (the declared parameters only; derived slots
//! are computed per call, so the code is self-contained) plus a trivial compute entry point
//! `brdfx_entry` (naga's GLSL back end writes a shader for one entry point; the other back
//! ends keep the same module so that every language shows the same code). Paste the
//! functions; drop the entry point. The parameter block is documented in [`crate::shaders`].
//!
//! Round trips ([`reparse`]): WGSL output is parsed again by naga's WGSL front end and GLSL
//! output by naga's GLSL front end, each then validated. naga has no HLSL or MSL front end, so
//! for those only the back end's success and a non-empty result are checked.

use crate::error::{GpuError, Result};
use crate::shaders::{BlockLayout, function_name, shader_source, validate};
use std::fmt;
use std::str::FromStr;

/// A shading language naga can write.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lang {
    Wgsl,
    /// GLSL 4.50 core (desktop).
    Glsl,
    /// HLSL shader model 5.1.
    Hlsl,
    /// Metal Shading Language 1.0 (naga's default).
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

/// Name of the trivial entry point added for the back ends.
pub const EXPORT_ENTRY_POINT: &str = "brdfx_entry";

/// [`shader_source`] plus the trivial entry point that calls `brdf_<id>`.
pub fn export_module_source(model_id: &str) -> Result<String> {
    let source = shader_source(model_id, BlockLayout::Declared)?;
    let name = function_name(model_id);
    Ok(format!(
        "{source}\n\
         // A trivial entry point: naga's back ends translate a module for an entry point.\n\
         @compute @workgroup_size(1)\n\
         fn {EXPORT_ENTRY_POINT}() {{\n\
         \x20   var p: ParamBlock;\n\
         \x20   let value = {name}(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 0.0, 1.0), p);\n\
         }}\n"
    ))
}

fn back_end_error(model_id: &str, lang: Lang, e: impl fmt::Display) -> GpuError {
    GpuError::Shader {
        what: format!("{model_id} ({lang} back end)"),
        message: e.to_string(),
    }
}

/// The model's shader code in `lang`, translated from the WGSL library by naga.
pub fn shader_export(model_id: &str, lang: Lang) -> Result<String> {
    let source = export_module_source(model_id)?;
    let (module, info) = crate::shaders::parse_wgsl(model_id, &source)?;
    let fail = |e: &dyn fmt::Display| back_end_error(model_id, lang, e);
    match lang {
        Lang::Wgsl => naga::back::wgsl::write_string(
            &module,
            &info,
            naga::back::wgsl::WriterFlags::EXPLICIT_TYPES,
        )
        .map_err(|e| fail(&e)),
        Lang::Glsl => {
            let mut out = String::new();
            let options = naga::back::glsl::Options {
                version: naga::back::glsl::Version::Desktop(450),
                writer_flags: naga::back::glsl::WriterFlags::INCLUDE_UNUSED_ITEMS,
                binding_map: Default::default(),
                zero_initialize_workgroup_memory: false,
            };
            let pipeline = naga::back::glsl::PipelineOptions {
                shader_stage: naga::ShaderStage::Compute,
                entry_point: EXPORT_ENTRY_POINT.to_string(),
                multiview: None,
            };
            let mut writer = naga::back::glsl::Writer::new(
                &mut out,
                &module,
                &info,
                &options,
                &pipeline,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .map_err(|e| fail(&e))?;
            writer.write().map_err(|e| fail(&e))?;
            Ok(out)
        }
        Lang::Hlsl => {
            let mut out = String::new();
            let options = naga::back::hlsl::Options::default();
            let pipeline = naga::back::hlsl::PipelineOptions::default();
            naga::back::hlsl::Writer::new(&mut out, &options, &pipeline)
                .write(&module, &info, None)
                .map_err(|e| fail(&e))?;
            Ok(out)
        }
        Lang::Msl => naga::back::msl::write_string(
            &module,
            &info,
            &naga::back::msl::Options::default(),
            &naga::back::msl::PipelineOptions::default(),
        )
        .map(|(text, _)| text)
        .map_err(|e| fail(&e)),
    }
}

/// Parses GLSL with naga's GLSL front end (not yet validated).
pub fn parse_glsl(
    stage: naga::ShaderStage,
    source: &str,
) -> Result<naga::Module, naga::front::glsl::ParseErrors> {
    naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(stage), source)
}

/// Whether exported code reads back: WGSL and GLSL through naga's front ends and validator;
/// HLSL and MSL (no naga front end) only non-empty and naming the model's function.
pub fn reparse(model_id: &str, lang: Lang, code: &str) -> Result<()> {
    let what = format!("{model_id} exported as {lang}");
    match lang {
        Lang::Wgsl => crate::shaders::parse_wgsl(&what, code).map(|_| ()),
        Lang::Glsl => {
            let module =
                parse_glsl(naga::ShaderStage::Compute, code).map_err(|e| GpuError::Shader {
                    what: what.clone(),
                    message: e.emit_to_string(code),
                })?;
            validate(&what, &module, code).map(|_| ())
        }
        Lang::Hlsl | Lang::Msl => {
            if code.contains(&function_name(model_id)) {
                Ok(())
            } else {
                Err(GpuError::Shader {
                    what,
                    message: "the output does not define the model's function".to_string(),
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::REGISTRY;

    #[test]
    fn every_model_exports_to_every_language_and_reads_back() {
        for info in REGISTRY {
            for lang in Lang::ALL {
                let code = shader_export(info.id, lang).unwrap_or_else(|e| panic!("{e}"));
                assert!(!code.trim().is_empty());
                reparse(info.id, lang, &code).unwrap_or_else(|e| panic!("{e}\n{code}"));
            }
        }
    }

    #[test]
    fn languages_parse_by_name() {
        assert_eq!("GLSL".parse::<Lang>(), Ok(Lang::Glsl));
        assert!("cuda".parse::<Lang>().is_err());
        assert!(shader_export("nope", Lang::Wgsl).is_err());
    }
}
