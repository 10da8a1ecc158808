//! The shader library: every built-in model of [`brdfx_core::models::REGISTRY`] written once in
//! WGSL, with the same parameter names, conventions and normalisation as the Rust model.
//!
//! Layout of a module built by [`shader_source`]:
//!
//! 1. constants generated from `brdfx_core::join` (the joins of `f_416` and `f_ab`), so the
//!    numbers exist once, in the core;
//! 2. `shaders/common.wgsl` (the parameter block, guards, Lambert), `shaders/lobes.wgsl` (the
//!    paper's lobes), `shaders/microfacet.wgsl` (D, F, G);
//! 3. `shaders/models/<id>.wgsl`, which defines `brdf_<id>_local(L, V, p)` for unit `L`, `V`
//!    strictly above the horizon (the Rust `Brdf::eval_local`) and, for a model with derived
//!    slots, `brdf_<id>_derive(p) -> ParamBlock`, which fills them from the parameters;
//! 4. the generated public function
//!    `fn brdf_<id>(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32>`, which is
//!    `Brdf::f`: directions are normalised, zero/non-finite vectors and directions at or below
//!    the horizon give zero, non-finite values give zero, negative values are clamped. With
//!    [`BlockLayout::Declared`] it first calls `brdf_<id>_derive`, if the model has one.
//!
//! **Parameter block.** `ParamBlock = array<vec4<f32>, 16>` holds
//! [`brdfx_core::ParamValues::to_floats`] in declaration order (float → 1 slot, bool → 1 slot
//! 0/1, colour → 3 slots, choice → its index), then the model's derived slots
//! ([`brdfx_core::Brdf::shader_constants`]: values found once per material, such as the join
//! `x_merge` of `f416` and `fab`), four slots per `vec4`: slot `i` is `p[i / 4][i % 4]`,
//! zero-padded to 64 slots ([`pack_params`]). Every model file states its slots in a
//! `// params: name@slot … derived name@slot …` line (the `derived` part only where the model
//! has derived slots) that a test checks against the Rust declaration and the model's
//! constants. Exported code receives only the declared parameters
//! ([`BlockLayout::Declared`]), so there the derived slots are computed on every call.

use crate::error::{GpuError, Result};
use brdfx_core::join::power_of_two_merge_pieces;
use brdfx_core::join::{JOIN_DELTA, PAPER_PIECES, f416_join_x, join_x, paper_merge_pieces};
use brdfx_core::lobe::CosinePower;
use brdfx_core::models::lookup;
use brdfx_core::{ParamSpec, ParamValues};

/// Which parameter block the public `brdf_<id>` of a module receives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockLayout {
    /// The declared parameters only ([`ParamValues::to_floats`]): the derived slots are
    /// computed by `brdf_<id>_derive` on every call. Self-contained: exported code.
    Declared,
    /// The declared parameters followed by the derived slots ([`pack_params`]): the evaluator
    /// and the renderer.
    WithDerived,
}

/// Number of `vec4` in the parameter block.
pub const PARAM_VEC4S: usize = 16;

/// Number of `f32` slots in the parameter block.
pub const PARAM_SLOTS: usize = PARAM_VEC4S * 4;

const COMMON_WGSL: &str = include_str!("../shaders/common.wgsl");
const LOBES_WGSL: &str = include_str!("../shaders/lobes.wgsl");
const MICROFACET_WGSL: &str = include_str!("../shaders/microfacet.wgsl");

/// `(model id, its WGSL file)` for every built-in model.
const MODEL_SHADERS: &[(&str, &str)] = &[
    ("f416", include_str!("../shaders/models/f416.wgsl")),
    ("fab", include_str!("../shaders/models/fab.wgsl")),
    ("blinn", include_str!("../shaders/models/blinn.wgsl")),
    ("f2", include_str!("../shaders/models/f2.wgsl")),
    ("f4", include_str!("../shaders/models/f4.wgsl")),
    ("f8", include_str!("../shaders/models/f8.wgsl")),
    ("f16", include_str!("../shaders/models/f16.wgsl")),
    ("f32", include_str!("../shaders/models/f32.wgsl")),
    ("f64", include_str!("../shaders/models/f64.wgsl")),
    ("schlick", include_str!("../shaders/models/schlick.wgsl")),
    ("gauss", include_str!("../shaders/models/gauss.wgsl")),
    ("phong", include_str!("../shaders/models/phong.wgsl")),
    (
        "lafortune",
        include_str!("../shaders/models/lafortune.wgsl"),
    ),
    ("lambert", include_str!("../shaders/models/lambert.wgsl")),
    (
        "oren_nayar",
        include_str!("../shaders/models/oren_nayar.wgsl"),
    ),
    ("ward", include_str!("../shaders/models/ward.wgsl")),
    (
        "ward_aniso",
        include_str!("../shaders/models/ward_aniso.wgsl"),
    ),
    (
        "cook_torrance",
        include_str!("../shaders/models/cook_torrance.wgsl"),
    ),
    ("ggx", include_str!("../shaders/models/ggx.wgsl")),
    (
        "ashikhmin_shirley",
        include_str!("../shaders/models/ashikhmin_shirley.wgsl"),
    ),
    (
        "beard_maxwell",
        include_str!("../shaders/models/beard_maxwell.wgsl"),
    ),
];

/// The WGSL file of one model (defines `brdf_<id>_local`), if the library has it.
pub fn model_file(model_id: &str) -> Option<&'static str> {
    MODEL_SHADERS
        .iter()
        .find(|(id, _)| *id == model_id)
        .map(|(_, source)| *source)
}

/// The name of the public WGSL function of a model, `brdf_<id>`.
pub fn function_name(model_id: &str) -> String {
    format!("brdf_{model_id}")
}

/// The `// params: name@slot … derived name@slot …` line that documents a model's parameter
/// slots and, after them, its derived slots named `derived` (no `derived` part when empty).
pub fn layout_line(specs: &[ParamSpec], derived: &[&str]) -> String {
    let mut slot = 0;
    let mut entries: Vec<String> = specs
        .iter()
        .map(|spec| {
            let entry = format!("{}@{slot}", spec.name);
            slot += spec.float_count();
            entry
        })
        .collect();
    if !derived.is_empty() {
        entries.push("derived".to_string());
        entries.extend(
            derived
                .iter()
                .zip(slot..)
                .map(|(name, i)| format!("{name}@{i}")),
        );
    }
    format!("// params: {}", entries.join(" "))
}

/// The [`BlockLayout::WithDerived`] block of a built-in model: [`ParamValues::to_floats`]
/// followed by the model's [`brdfx_core::Brdf::shader_constants`], zero-padded to
/// [`PARAM_SLOTS`]. Refuses values the model refuses.
pub fn pack_params(values: &ParamValues) -> Result<[f32; PARAM_SLOTS]> {
    let model = lookup(values.model_id())?.instantiate(values)?;
    let mut slots = values.to_floats();
    slots.extend(model.shader_constants());
    pack_slots(&slots)
}

/// Zero-pads flat slots to a parameter block; refuses more than [`PARAM_SLOTS`].
pub fn pack_slots(slots: &[f32]) -> Result<[f32; PARAM_SLOTS]> {
    if slots.len() > PARAM_SLOTS {
        return Err(GpuError::Shader {
            what: "parameter block".to_string(),
            message: format!("{} slots exceed the {PARAM_SLOTS} available", slots.len()),
        });
    }
    let mut block = [0.0; PARAM_SLOTS];
    block[..slots.len()].copy_from_slice(slots);
    Ok(block)
}

/// A float literal that reads back as exactly `x`, valid in WGSL and GLSL alike (always has a
/// `.` or an exponent, so it is never taken for an integer).
pub(crate) fn float_literal(x: f32) -> String {
    let text = format!("{x:?}");
    if text.contains('.') || text.contains('e') {
        text
    } else {
        format!("{text}.0")
    }
}

fn wgsl_vec4(k: [f32; 4]) -> String {
    let parts: Vec<String> = k.iter().map(|&c| float_literal(c)).collect();
    format!("vec4<f32>({})", parts.join(", "))
}

/// Cubic coefficients (lowest first, zero-padded) of merge-angle pieces, as a WGSL array.
fn wgsl_pieces(pieces: &[brdfx_core::join::MergePiece]) -> String {
    let rows: Vec<String> = pieces
        .iter()
        .map(|piece| {
            let mut k = [0.0f32; 4];
            for (slot, c) in k.iter_mut().zip(&piece.coefficients) {
                *slot = *c as f32;
            }
            wgsl_vec4(k)
        })
        .collect();
    format!("array<vec4<f32>, 4>({})", rows.join(", "))
}

/// The join constants, generated from `brdfx_core::join`.
pub fn generated_constants() -> String {
    let mut pairs = Vec::with_capacity(36);
    for near in CosinePower::ALL {
        for far in CosinePower::ALL {
            let x = if near < far {
                join_x(near, far, JOIN_DELTA).unwrap_or(0.0)
            } else {
                0.0
            };
            pairs.push(float_literal(x as f32));
        }
    }
    let ranges: Vec<String> = PAPER_PIECES
        .iter()
        .map(|(lo, hi, _)| {
            format!(
                "vec2<f32>({}, {})",
                float_literal(*lo as f32),
                float_literal(*hi as f32)
            )
        })
        .collect();
    format!(
        "// Generated from brdfx-core's join module (delta = 1/128).\n\
         // x* of f_416: f_16 - f_4 = delta at x = n (1 - N.H) = x*.\n\
         const JOIN_X_F416: f32 = {};\n\
         // x* of every pair (near, far) of cosine-power members, index near * 6 + far; 0 where none.\n\
         const JOIN_X_PAIRS: array<f32, 36> = array<f32, 36>({});\n\
         // The n ranges of the paper's merge(n) pieces.\n\
         const MERGE_PIECE_RANGES: array<vec2<f32>, 4> = array<vec2<f32>, 4>({});\n\
         // The paper's Chebyshev pieces of merge(n), radians, lowest coefficient first.\n\
         const MERGE_CHEBYSHEV: array<vec4<f32>, 4> = {};\n\
         // The same pieces with power-of-two coefficients on the linear ones.\n\
         const MERGE_POW2: array<vec4<f32>, 4> = {};\n",
        float_literal(f416_join_x() as f32),
        pairs.join(", "),
        ranges.join(", "),
        wgsl_pieces(&paper_merge_pieces()),
        wgsl_pieces(power_of_two_merge_pieces()),
    )
}

/// Everything every model module starts with: the generated constants and the shared files.
pub fn library_prelude() -> String {
    [
        generated_constants().as_str(),
        COMMON_WGSL,
        LOBES_WGSL,
        MICROFACET_WGSL,
    ]
    .join("\n")
}

/// A WGSL function `fn NAME(L: vec3<f32>, V: vec3<f32>EXTRA) -> vec3<f32>` with the guards of
/// `Brdf::f` around `call`, an expression of the normalised `l.xyz`, `v.xyz` strictly above
/// the horizon: zero/non-finite input and directions at or below the horizon give zero,
/// non-finite values give zero, negative values are clamped.
pub fn guarded_brdf(name: &str, extra_params: &str, call: &str) -> String {
    format!(
        "// f(L, V) for any input (brdfx-core `Brdf::f`): normalised directions, zero at or below\n\
         // the horizon and for zero or non-finite input, never NaN or negative.\n\
         fn {name}(L: vec3<f32>, V: vec3<f32>{extra_params}) -> vec3<f32> {{\n\
         \x20   let l = try_normalize(L);\n\
         \x20   let v = try_normalize(V);\n\
         \x20   if (l.w == 0.0 || v.w == 0.0 || l.z <= 0.0 || v.z <= 0.0) {{\n\
         \x20       return vec3<f32>(0.0);\n\
         \x20   }}\n\
         \x20   let value = {call};\n\
         \x20   if (!is_finite_vec3(value)) {{\n\
         \x20       return vec3<f32>(0.0);\n\
         \x20   }}\n\
         \x20   return max(value, vec3<f32>(0.0));\n\
         }}\n"
    )
}

/// The name of the WGSL function that fills a model's derived slots, `brdf_<id>_derive`.
fn derive_name(model_id: &str) -> String {
    format!("{}_derive", function_name(model_id))
}

/// Whether a model's WGSL file defines `brdf_<id>_derive` (it has derived slots).
fn has_derive(model_file: &str, model_id: &str) -> bool {
    model_file.contains(&format!("fn {}(", derive_name(model_id)))
}

/// The public `brdf_<id>` of a model: its `brdf_<id>_local` behind [`guarded_brdf`], given a
/// block of `layout` (a [`BlockLayout::Declared`] block goes through `brdf_<id>_derive`
/// first, where the model has one).
fn public_wrapper(model_id: &str, model_file: &str, layout: BlockLayout) -> String {
    let name = function_name(model_id);
    let block = if layout == BlockLayout::Declared && has_derive(model_file, model_id) {
        format!("{}(p)", derive_name(model_id))
    } else {
        "p".to_string()
    };
    guarded_brdf(
        &name,
        ", p: ParamBlock",
        &format!("{name}_local(l.xyz, v.xyz, {block})"),
    )
}

/// A self-contained WGSL module (no entry point, no bindings) defining
/// `fn brdf_<id>(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32>` and its helpers, for
/// a parameter block of `layout`.
pub fn shader_source(model_id: &str, layout: BlockLayout) -> Result<String> {
    lookup(model_id)?;
    let model = model_file(model_id).ok_or_else(|| GpuError::Shader {
        what: model_id.to_string(),
        message: "the shader library has no WGSL for this model".to_string(),
    })?;
    Ok(format!(
        "{}\n{model}\n{}",
        library_prelude(),
        public_wrapper(model_id, model, layout)
    ))
}

/// Parses and validates a WGSL module with naga.
pub fn parse_wgsl(what: &str, source: &str) -> Result<(naga::Module, naga::valid::ModuleInfo)> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| GpuError::Shader {
        what: what.to_string(),
        message: e.emit_to_string(source),
    })?;
    let info = validate(what, &module, source)?;
    Ok((module, info))
}

/// Validates a naga module with every capability.
pub fn validate(
    what: &str,
    module: &naga::Module,
    source: &str,
) -> Result<naga::valid::ModuleInfo> {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(module)
    .map_err(|e| GpuError::Shader {
        what: what.to_string(),
        message: e.emit_to_string(source),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::REGISTRY;

    /// The decimal floating-point literals of WGSL `source` (comments skipped), as written.
    fn float_literals(source: &str) -> Vec<String> {
        let mut found = Vec::new();
        for line in source.lines() {
            let code = line.split("//").next().unwrap_or("");
            let chars: Vec<char> = code.chars().collect();
            let mut i = 0;
            while i < chars.len() {
                let starts = chars[i].is_ascii_digit()
                    && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_'));
                if !starts {
                    i += 1;
                    continue;
                }
                let begin = i;
                while i < chars.len()
                    && (chars[i].is_ascii_alphanumeric()
                        || chars[i] == '.'
                        || (matches!(chars[i], '+' | '-') && matches!(chars[i - 1], 'e' | 'E')))
                {
                    i += 1;
                }
                let token: String = chars[begin..i].iter().collect();
                if !token.starts_with("0x") && (token.contains('.') || token.contains(['e', 'E'])) {
                    found.push(token);
                }
            }
        }
        found
    }

    /// Browsers' WGSL compilers (Chrome's Tint) refuse a float literal beyond the largest
    /// `f32` where naga rounds it: a shader that validates here must also compile there.
    #[test]
    fn every_float_literal_of_the_shader_library_is_an_f32() {
        assert_eq!(
            float_literals("let a = 1.5e3; let b = x2.0; // 9e99\nlet c = 3.0f;"),
            ["1.5e3", "3.0f"]
        );
        let mut files = vec![std::path::PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/shaders"
        ))];
        let mut checked = 0;
        while let Some(path) = files.pop() {
            if path.is_dir() {
                files.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
                continue;
            }
            if path.extension().is_none_or(|e| e != "wgsl") {
                continue;
            }
            let source = std::fs::read_to_string(&path).unwrap();
            for literal in float_literals(&source) {
                let value: f64 = literal.trim_end_matches(['f', 'h']).parse().unwrap();
                assert!(
                    value.abs() <= f64::from(f32::MAX),
                    "{}: {literal} is beyond the largest f32",
                    path.display()
                );
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} literals found");
    }

    #[test]
    fn every_model_has_a_shader_that_validates() {
        for info in REGISTRY {
            for layout in [BlockLayout::Declared, BlockLayout::WithDerived] {
                let source = shader_source(info.id, layout).unwrap();
                let (module, _) = parse_wgsl(info.id, &source).unwrap_or_else(|e| panic!("{e}"));
                let name = function_name(info.id);
                assert!(
                    module
                        .functions
                        .iter()
                        .any(|(_, f)| f.name.as_deref() == Some(&name)),
                    "{name} missing"
                );
                let derives = format!("{name}_local(l.xyz, v.xyz, {name}_derive(p))");
                let file = model_file(info.id).unwrap();
                let want = layout == BlockLayout::Declared && has_derive(file, info.id);
                assert_eq!(source.contains(&derives), want, "{} {layout:?}", info.id);
            }
        }
        assert_eq!(MODEL_SHADERS.len(), REGISTRY.len());
    }

    #[test]
    fn every_model_file_documents_its_parameter_slots() {
        for info in REGISTRY {
            let file = model_file(info.id).unwrap();
            let written = file
                .lines()
                .find(|l| l.starts_with("// params: "))
                .unwrap_or_else(|| panic!("{}: no '// params:' line", info.id));
            let derived: Vec<&str> = written
                .split_once(" derived ")
                .map(|(_, tail)| {
                    tail.split(' ')
                        .map(|entry| entry.split('@').next().unwrap_or_default())
                        .collect()
                })
                .unwrap_or_default();
            let constants = info.default_model().shader_constants();
            assert_eq!(derived.len(), constants.len(), "{}: derived slots", info.id);
            let line = layout_line(info.params, &derived);
            assert_eq!(written, line, "{}", info.id);
            assert!(file.contains(&format!("fn brdf_{}_local(", info.id)));
            assert_eq!(
                has_derive(file, info.id),
                !constants.is_empty(),
                "{}",
                info.id
            );
        }
    }

    #[test]
    fn derived_slot_is_the_cores_x_merge() {
        use brdfx_core::ParamValue;
        use brdfx_core::join::JoinRule;
        use brdfx_core::lobe::TwoPieceLobe;
        let f416 = lookup("f416").unwrap();
        for (i, rule) in JoinRule::ALL.into_iter().enumerate() {
            for n in [1.0f32, 16.0, 120.0, 700.0, 10000.0] {
                let mut values = f416.defaults();
                values.set("n", ParamValue::Float(n)).unwrap();
                values.set("join", ParamValue::Choice(i)).unwrap();
                let block = pack_params(&values).unwrap();
                let slot = values.to_floats().len();
                assert_eq!(slot, 8, "x_merge@8 in f416.wgsl");
                assert_eq!(
                    block[slot],
                    TwoPieceLobe::f416(n, rule).x_merge,
                    "{rule:?} n {n}"
                );
                assert!(block[slot + 1..].iter().all(|&x| x == 0.0));
            }
        }
        let fab = lookup("fab").unwrap();
        for a in 0..CosinePower::ALL.len() {
            for b in a + 1..CosinePower::ALL.len() {
                let mut values = fab.defaults();
                values.set("n", ParamValue::Float(250.0)).unwrap();
                values.set("a", ParamValue::Choice(a)).unwrap();
                values.set("b", ParamValue::Choice(b)).unwrap();
                let block = pack_params(&values).unwrap();
                let lobe = TwoPieceLobe::new(
                    CosinePower::ALL[a],
                    CosinePower::ALL[b],
                    250.0,
                    JoinRule::Exact,
                );
                let slot = values.to_floats().len();
                assert_eq!(slot, 9, "x_merge@9 in fab.wgsl");
                assert_eq!(block[slot], lobe.x_merge, "a {a} b {b}");
            }
        }
    }

    #[test]
    fn unknown_model_is_an_error() {
        let err = shader_source("nope", BlockLayout::Declared)
            .unwrap_err()
            .to_string();
        assert!(err.contains("unknown model 'nope'"), "{err}");
    }

    #[test]
    fn parameter_block_is_to_floats_padded() {
        let info = brdfx_core::models::lookup("ggx").unwrap();
        let values = info.defaults();
        let block = pack_params(&values).unwrap();
        let floats = values.to_floats();
        assert_eq!(&block[..floats.len()], floats.as_slice());
        assert!(block[floats.len()..].iter().all(|&x| x == 0.0));
        assert!(pack_slots(&[0.0; PARAM_SLOTS + 1]).is_err());
    }
}
