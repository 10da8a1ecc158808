//! Built-in models written as Disney BRDF Explorer `.brdf` files (the `analytic` format; read
//! back by [`crate::brdf_file`]).
//!
//! The shader block is the model's exported GLSL function ([`crate::export::model_function`],
//! the code `brdfx shader MODEL --lang glsl` prints, with no version line and no `#` line,
//! which the Explorer would drop) and a `BRDF(L, V, N, X, Y)` that passes the Explorer's
//! uniforms to it as the model's parameter struct. Parameters follow the Explorer's syntax:
//! `float NAME MIN MAX DEFAULT` with the range of the model's `ParamSpec`, `bool NAME 0|1`,
//! `color NAME R G B`. A choice (`join` of `f416`, …) is not a parameter: it changes the
//! code, so it is fixed at export (`--set join=chebyshev`), one file per option, named in the
//! header comment with the formula and the source.

use crate::error::{GpuError, Result};
use crate::export::{Lang, model_function};
use crate::model_function::params_struct_name;
use crate::shaders::{float_literal, function_name, model_file};
use brdfx_core::models::lookup;
use brdfx_core::{ParamKind, ParamValue, ParamValues};

/// A built-in model as an analytic `.brdf` file with `values` as the defaults (and the
/// choices among `values` fixed).
pub fn export_brdf(model_id: &str, values: &ParamValues) -> Result<String> {
    let info = lookup(model_id)?;
    info.instantiate(values)?;
    let function = model_function(model_id, values, false, Lang::Glsl)?;
    let mut parameters = String::new();
    let mut arguments = Vec::new();
    let mut options = Vec::new();
    for (spec, value) in info.params.iter().zip(values.values()) {
        let name = spec.name;
        match (spec.kind, *value) {
            (ParamKind::Float { min, max }, ParamValue::Float(x)) => {
                parameters.push_str(&format!(
                    "float {name} {} {} {}\n",
                    float_literal(min),
                    float_literal(max),
                    float_literal(x)
                ));
                arguments.push(name);
            }
            (ParamKind::Bool, ParamValue::Bool(b)) => {
                parameters.push_str(&format!("bool {name} {}\n", u8::from(b)));
                arguments.push(name);
            }
            (ParamKind::Colour { .. }, ParamValue::Colour([r, g, b])) => {
                parameters.push_str(&format!(
                    "color {name} {} {} {}\n",
                    float_literal(r),
                    float_literal(g),
                    float_literal(b)
                ));
                arguments.push(name);
            }
            (ParamKind::Choice { options: names }, ParamValue::Choice(i)) => {
                options.push(format!("{name} = {}", names[i]));
            }
            _ => {
                return Err(GpuError::Shader {
                    what: model_id.to_string(),
                    message: format!("parameter '{name}' has a value of the wrong kind"),
                });
            }
        }
    }
    let formula: String = model_file(model_id)
        .unwrap_or_default()
        .lines()
        .take_while(|l| l.starts_with("//") && !l.starts_with("// params:"))
        .map(|l| format!("#{}\n", &l[2..]))
        .collect();
    let options = if options.is_empty() {
        String::new()
    } else {
        format!(
            "# Fixed at export: {} (brdfx export-brdf {model_id} --set NAME=OPTION for another).\n",
            options.join(", ")
        )
    };
    Ok(format!(
        "analytic\n\
         \n\
         # {name}: brdfx model `{model_id}`, exported by `brdfx export-brdf`.\n\
         {formula}\
         {options}\
         # BRDF() passes the parameters to brdfx's exported GLSL function (`brdfx shader {model_id}\n\
         # --lang glsl`) and returns f(L, V) in 1/sr without the cosine factor N.L.\n\
         \n\
         ::begin parameters\n\
         {parameters}\
         ::end parameters\n\
         \n\
         ::begin shader\n\
         {function}\n\
         vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)\n\
         {{\n\
         \x20   return {}(L, V, N, X, Y, {}({}));\n\
         }}\n\
         \n\
         ::end shader\n",
        function_name(model_id),
        params_struct_name(model_id),
        arguments.join(", "),
        name = crate::model_function::ascii_comment(info.name),
    ))
}

#[cfg(test)]
#[path = "brdf_export_tests.rs"]
mod tests;
