//! One model of the shader library as the WGSL a graphics programmer pastes: a comment header
//! (formula, source, conventions), a parameter struct named after the model
//! (`F416Params { n, diffuse, specular }`), only the helpers and constants the model uses, and
//! `fn brdf_<id>(L, V, N, X, Y, p) -> vec3<f32>`. No entry point, no bindings, nothing
//! stage-specific, so it compiles in vertex, fragment and compute shaders alike.
//!
//! It is derived from the library's own files ([`crate::shaders`]), not written again:
//!
//! 1. the model's `brdf_<id>_local(L, V, p: ParamBlock)` is taken from
//!    `shaders/models/<id>.wgsl`, its `param(p, i)` / `param_rgb(p, i)` reads become the
//!    struct's fields (or, baked, the values as literals);
//! 2. a choice (`join` of `f416`, `distribution` and `fresnel` of `cook_torrance`, `a` and `b`
//!    of `fab`) is fixed at export: `if (param_choice(p, i) == k) { … } else { … }` keeps the
//!    chosen branch only, and the two-piece lobes get the chosen members and join rule;
//! 3. a derived slot (`x_merge`) becomes a local computed from the parameters at the top of
//!    the function: `min(x*, 2n)` for the exact join, the published Chebyshev (or power-of-two)
//!    pieces of `merge(n)` as a small function otherwise;
//! 4. the helpers spelled out in glam's order (`dot3`, `length3`, `unit`, `cross3`) become the
//!    built-ins they stand for, and the remaining helpers are pulled from the library prelude
//!    transitively, each before its first use (as GLSL, HLSL and MSL require), with their
//!    comment where it is one line (longer ones describe the library, not the formula);
//! 5. `brdf_<id>` moves `L` and `V` into the local frame of `N`, `X`, `Y` (`l`, `v`), returns
//!    zero at or below the horizon, and runs the body of `brdf_<id>_local` on `l`, `v`.
//!
//! The caller passes unit vectors; like Disney's `BRDF()` (and unlike `Brdf::f`) the function
//! does not normalise them or zero non-finite results.
//!
//! The result is WGSL of the subset [`crate::wgsl_subset`] translates.

use crate::error::{GpuError, Result};
use crate::shaders::{float_literal, function_name, library_prelude, model_file};
use crate::wgsl_subset::{identifiers, rename_identifiers};
use brdfx_core::join::{
    JOIN_DELTA, JoinRule, MergePiece, PAPER_PIECES, join_x, paper_merge_pieces,
    power_of_two_merge_pieces,
};
use brdfx_core::lobe::CosinePower;
use brdfx_core::models::lookup;
use brdfx_core::{ModelInfo, ParamKind, ParamValue, ParamValues};

/// The library helpers that spell out a built-in in glam's order of operations, and the
/// built-in exported code calls instead. `unit` (`v * (1/|v|)`) stays: lavapipe's `normalize`
/// rounds differently, which a lobe with `n = 9000` near the mirror direction turns into 8e-4.
const BUILTIN_TWINS: [(&str, &str); 3] =
    [("dot3", "dot"), ("length3", "length"), ("cross3", "cross")];

/// One top-level item of a WGSL file (`const`, `fn`, `struct`, `alias`) with the comment lines
/// right above it.
#[derive(Clone, Debug)]
struct Item {
    name: String,
    text: String,
}

/// The items of a library file in source order (our files keep a `fn` or `struct` body
/// between its head line and a `}` in column 0).
fn items(source: &str) -> Vec<Item> {
    let mut found = Vec::new();
    let mut comment: Vec<&str> = Vec::new();
    let mut lines = source.lines();
    while let Some(line) = lines.next() {
        if line.starts_with("//") {
            comment.push(line);
            continue;
        }
        if line.trim().is_empty() {
            comment.clear();
            continue;
        }
        let name = ["fn ", "const ", "struct ", "alias "]
            .iter()
            .find_map(|k| line.strip_prefix(k))
            .and_then(|rest| identifiers(rest).first().map(|s| s.to_string()))
            .unwrap_or_default();
        let mut text: Vec<&str> = std::mem::take(&mut comment);
        text.push(line);
        if line.ends_with('{') {
            for body in lines.by_ref() {
                text.push(body);
                if body == "}" {
                    break;
                }
            }
        }
        found.push(Item {
            name,
            text: text.join("\n"),
        });
    }
    found
}

/// A model file without its leading comment lines (the header, the `// params:` line and the
/// library's notes).
fn without_header(file: &str) -> String {
    file.lines()
        .skip_while(|l| l.starts_with("//"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The struct of a model's parameters, `F416Params` for `f416`, `OrenNayarParams` for
/// `oren_nayar`.
pub fn params_struct_name(model_id: &str) -> String {
    let mut name: String = model_id
        .split('_')
        .map(|word| {
            let mut chars = word.chars();
            chars.next().map_or(String::new(), |c| {
                c.to_ascii_uppercase().to_string() + chars.as_str()
            })
        })
        .collect();
    name.push_str("Params");
    name
}

/// Text in ASCII for comments in every language: the Greek letters and signs of brdfx's
/// descriptions spelled out, anything else unknown as `?`.
pub fn ascii_comment(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        let spelled = match c {
            c if c.is_ascii() => {
                out.push(c);
                continue;
            }
            '·' => ".",
            'π' => "pi",
            'α' => "alpha",
            'β' => "beta",
            'γ' => "gamma",
            'δ' => "delta",
            'Δ' => "Delta",
            'η' => "eta",
            'θ' => "theta",
            'ρ' => "rho",
            'σ' => "sigma",
            'τ' => "tau",
            'φ' => "phi",
            'Ω' => "Omega",
            '²' => "^2",
            '⁻' => "^-",
            '¹' => "1",
            '−' => "-",
            '≤' => "<=",
            '≥' => ">=",
            '√' => "sqrt",
            _ => "?",
        };
        out.push_str(spelled);
    }
    out
}

/// A value as a WGSL literal.
fn literal(value: ParamValue) -> String {
    match value {
        ParamValue::Float(x) => float_literal(x),
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Colour([r, g, b]) => format!(
            "vec3<f32>({}, {}, {})",
            float_literal(r),
            float_literal(g),
            float_literal(b)
        ),
        ParamValue::Choice(i) => format!("{i}u"),
    }
}

/// What a parameter slot of the library's block reads as in the exported code.
#[derive(Clone, Debug)]
enum Slot {
    /// A declared parameter: its expression (`p.n`, or the baked literal).
    Value(String),
    /// A choice: the index fixed at export.
    Choice(usize),
    /// A derived slot: the local holding it.
    Derived(String),
    /// The second or third channel of a colour (never read on its own).
    Channel,
}

/// The slots of a model's library block, declared parameters then derived slots.
fn slots(info: &ModelInfo, values: &ParamValues, bake: bool, derived: &[String]) -> Vec<Slot> {
    let mut slots = Vec::new();
    for (spec, value) in info.params.iter().zip(values.values()) {
        slots.push(match (spec.kind, bake) {
            (ParamKind::Choice { .. }, _) => match value {
                ParamValue::Choice(i) => Slot::Choice(*i),
                _ => Slot::Choice(0),
            },
            (_, true) => Slot::Value(literal(*value)),
            (_, false) => Slot::Value(format!("p.{}", spec.name)),
        });
        slots.extend((1..spec.float_count()).map(|_| Slot::Channel));
    }
    slots.extend(derived.iter().map(|d| Slot::Derived(d.clone())));
    slots
}

/// The derived slots a model file names after `derived` in its `// params:` line.
fn derived_names(file: &str) -> Vec<String> {
    file.lines()
        .find_map(|l| l.strip_prefix("// params: "))
        .and_then(|l| l.split_once("derived "))
        .map(|(_, tail)| {
            tail.split_whitespace()
                .filter_map(|e| e.split('@').next().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// Replaces `param(p, Ku)`, `param_rgb(p, Ku)` and `param_choice(p, Ku)` by what slot `K`
/// reads as.
fn substitute_params(text: &str, slots: &[Slot], model_id: &str) -> Result<String> {
    let mut out = String::new();
    let mut rest = text;
    let accessors = ["param_choice(p, ", "param_rgb(p, ", "param(p, "];
    loop {
        let next = accessors
            .iter()
            .filter_map(|a| rest.find(a).map(|at| (at, *a)))
            .filter(|(at, _)| {
                *at == 0 || {
                    let before = rest.as_bytes()[at - 1];
                    !(before.is_ascii_alphanumeric() || before == b'_')
                }
            })
            .min();
        let Some((at, accessor)) = next else {
            out.push_str(rest);
            return Ok(out);
        };
        out.push_str(&rest[..at]);
        let after = &rest[at + accessor.len()..];
        let end = after
            .find("u)")
            .ok_or_else(|| unsupported(model_id, accessor))?;
        let slot: usize = after[..end]
            .parse()
            .map_err(|_| unsupported(model_id, accessor))?;
        out.push_str(&match slots.get(slot) {
            Some(Slot::Value(v)) => v.clone(),
            Some(Slot::Derived(name)) => name.clone(),
            Some(Slot::Choice(i)) => format!("{i}u"),
            Some(Slot::Channel) | None => return Err(unsupported(model_id, accessor)),
        });
        rest = &after[end + 2..];
    }
}

fn unsupported(model_id: &str, what: &str) -> GpuError {
    GpuError::Shader {
        what: format!("{model_id} (shader function export)"),
        message: format!("cannot export '{what}…' from the library file"),
    }
}

/// Keeps the chosen branch of every `if (param_choice(p, Ku) == Vu) { … } else { … }` and
/// turns `var NAME: T;` followed by `NAME = EXPR;` into `let NAME = EXPR;`.
fn specialise_choices(body: &str, slots: &[Slot], model_id: &str) -> Result<String> {
    let lines: Vec<&str> = body.lines().collect();
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let indent = &line[..line.len() - line.trim_start().len()];
        let condition = line
            .trim()
            .strip_prefix("if (param_choice(p, ")
            .and_then(|r| r.strip_suffix("u) {"))
            .and_then(|r| r.split_once("u) == "));
        let Some((slot, option)) = condition else {
            out.push(line.to_string());
            i += 1;
            continue;
        };
        let (Ok(slot), Ok(option)) = (slot.parse::<usize>(), option.parse::<usize>()) else {
            return Err(unsupported(model_id, line.trim()));
        };
        let Some(Slot::Choice(chosen)) = slots.get(slot) else {
            return Err(unsupported(model_id, line.trim()));
        };
        let mut then_branch = Vec::new();
        let mut else_branch = Vec::new();
        let mut in_else = false;
        i += 1;
        while i < lines.len() {
            let inner = lines[i];
            i += 1;
            if inner == format!("{indent}}} else {{") {
                in_else = true;
            } else if inner == format!("{indent}}}") {
                break;
            } else {
                let dedented = inner.strip_prefix("    ").unwrap_or(inner).to_string();
                if in_else {
                    else_branch.push(dedented);
                } else {
                    then_branch.push(dedented);
                }
            }
        }
        out.extend(if *chosen == option {
            then_branch
        } else {
            else_branch
        });
    }
    let mut merged: Vec<String> = Vec::new();
    for line in out {
        let assignment = merged.last().and_then(|previous| {
            let name = previous.trim().strip_prefix("var ")?.split_once(':')?.0;
            let value = line.trim().strip_prefix(&format!("{name} = "))?;
            let indent = &previous[..previous.len() - previous.trim_start().len()];
            Some(format!("{indent}let {name} = {value}"))
        });
        match (assignment, merged.last_mut()) {
            (Some(declaration), Some(last)) => *last = declaration,
            _ => merged.push(line),
        }
    }
    Ok(merged.join("\n"))
}

/// Cubic (or linear) coefficients, lowest first, as a Horner expression in `n`.
fn horner(coefficients: &[f64]) -> String {
    let mut terms = coefficients.iter().rev().map(|&k| k as f32);
    let mut expression = float_literal(terms.next().unwrap_or(0.0));
    for k in terms {
        let sign = if k < 0.0 { '-' } else { '+' };
        expression = format!("{expression} * n {sign} {}", float_literal(k.abs()));
        expression = format!("({expression})");
    }
    expression
        .strip_prefix('(')
        .and_then(|e| e.strip_suffix(')'))
        .map_or(expression.clone(), str::to_string)
}

/// `fn NAME(n: f32) -> f32`, `x_merge` of `f416` for published pieces of `merge(n)`: the pieces on their
/// span, the exact join elsewhere (brdfx-core `JoinRule::merge_angle`).
fn pieces_x_merge(name: &str, label: &str, pieces: &[MergePiece]) -> String {
    let (low, high) = (PAPER_PIECES[0].0, PAPER_PIECES[PAPER_PIECES.len() - 1].1);
    let mut chain = String::new();
    for (i, piece) in pieces[..pieces.len() - 1].iter().enumerate() {
        let keyword = if i == 0 { "if" } else { "} else if" };
        chain.push_str(&format!(
            "    {keyword} (n <= {}) {{\n        merge = {};\n",
            float_literal(piece.n_max as f32),
            horner(&piece.coefficients)
        ));
    }
    format!(
        "// x_merge = n (1 - cos merge(n)), merge(n) in radians from {label}\n\
         // for n in [{low}, {high}], the exact join x* elsewhere.\n\
         fn {name}(n: f32) -> f32 {{\n\
         \x20   if (n < {} || n > {}) {{\n\
         \x20       return min(JOIN_X_F416, 2.0 * n);\n\
         \x20   }}\n\
         \x20   var merge = {};\n\
         {chain}\
         \x20   }}\n\
         \x20   return x_of_angle(clamp(merge, 0.0, PI), n);\n\
         }}",
        float_literal(low as f32),
        float_literal(high as f32),
        horner(&pieces[pieces.len() - 1].coefficients),
    )
}

/// What replaces the library's derived slots and two-piece lobes for the chosen options:
/// extra items, the body of `brdf_<id>_local` (when the library's cannot be specialised
/// line by line) and the expression of each derived local, in library terms (`param(p, 0u)`).
struct Specialisation {
    items: Vec<Item>,
    local_body: Option<String>,
    derived: Vec<String>,
}

fn specialisation(model_id: &str, values: &ParamValues) -> Result<Specialisation> {
    let exponent = |name: &str| CosinePower::ALL[values.choice(name).min(5)];
    Ok(match model_id {
        "f416" => {
            let (derived, items) = match JoinRule::from_index(values.choice("join")) {
                JoinRule::Exact => (
                    "min(JOIN_X_F416, 2.0 * param(p, 0u))".to_string(),
                    Vec::new(),
                ),
                rule => {
                    let name = format!("f416_x_merge_{}", rule.name());
                    let text = if rule == JoinRule::PaperChebyshev {
                        pieces_x_merge(&name, "the paper's Chebyshev pieces", &paper_merge_pieces())
                    } else {
                        pieces_x_merge(
                            &name,
                            "the paper's pieces with power-of-two linear coefficients",
                            power_of_two_merge_pieces(),
                        )
                    };
                    let call = format!("{name}(param(p, 0u))");
                    (call, vec![Item { name, text }])
                }
            };
            Specialisation {
                items,
                local_body: None,
                derived: vec![derived],
            }
        }
        "fab" => {
            let (near, far) = (exponent("a"), exponent("b"));
            let (a, b) = (near.exponent(), far.exponent());
            let x = join_x(near, far, JOIN_DELTA).ok_or_else(|| GpuError::Shader {
                what: model_id.to_string(),
                message: format!("f_{a} and f_{b} have no join"),
            })?;
            let constant = Item {
                name: "JOIN_X_FAB".to_string(),
                text: format!(
                    "// x* of f_{a},{b}: f_{b} - f_{a} = 1/128 at x = n (1 - N.H) = x*.\n\
                     const JOIN_X_FAB: f32 = {};",
                    float_literal(x as f32)
                ),
            };
            let body = format!(
                "fn brdf_fab_local(L: vec3<f32>, V: vec3<f32>, p: ParamBlock) -> vec3<f32> {{\n\
                 \x20   let x = lobe_x(half_cosine(L, V), param(p, 0u));\n\
                 \x20   var lobe = cosine_power_{b}_of_x(x);\n\
                 \x20   if (x <= param(p, 9u)) {{\n\
                 \x20       lobe = cosine_power_{a}_of_x(x);\n\
                 \x20   }}\n\
                 \x20   return lambert_term(param_rgb(p, 3u)) + param_rgb(p, 6u) * lobe;\n\
                 }}"
            );
            Specialisation {
                items: vec![constant],
                local_body: Some(body),
                derived: vec!["min(JOIN_X_FAB, 2.0 * param(p, 0u))".to_string()],
            }
        }
        _ => Specialisation {
            items: Vec::new(),
            local_body: None,
            derived: Vec::new(),
        },
    })
}

/// The model's options fixed at export, `join = exact`, or `None` without choices.
fn options_line(info: &ModelInfo, values: &ParamValues) -> Option<String> {
    let chosen: Vec<String> = info
        .params
        .iter()
        .zip(values.values())
        .filter_map(|(spec, value)| match (spec.kind, value) {
            (ParamKind::Choice { options }, ParamValue::Choice(i)) => {
                Some(format!("{} = {}", spec.name, options[*i]))
            }
            _ => None,
        })
        .collect();
    (!chosen.is_empty()).then(|| chosen.join(", "))
}

/// The `--set` text of a value (`120`, `0.5,0.5,0.5`).
fn value_text(value: ParamValue) -> String {
    match value {
        ParamValue::Float(x) => x.to_string(),
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Colour([r, g, b]) => format!("{r},{g},{b}"),
        ParamValue::Choice(i) => i.to_string(),
    }
}

/// The comment header: what the model is, its formula and source (the library file's first
/// comment lines), the options and baked values, and the conventions.
fn header(info: &ModelInfo, values: &ParamValues, bake: bool, file: &str) -> String {
    let mut lines: Vec<String> = file
        .lines()
        .take_while(|l| l.starts_with("//") && !l.starts_with("// params:"))
        .map(str::to_string)
        .collect();
    let id = info.id;
    let line = format!(
        "// brdfx model `{id}` (`brdfx shader {id}`). f(L, V) in 1/sr, linear RGB, no N.L."
    );
    match options_line(info, values) {
        Some(options) if line.len() + options.len() < 100 => {
            lines.push(line.replacen("`). ", &format!("`; {options}). "), 1));
        }
        Some(options) => {
            lines.push(line);
            lines.push(format!("// Options fixed at export: {options}."));
        }
        None => lines.push(line),
    }
    if bake {
        let baked: Vec<String> = info
            .params
            .iter()
            .zip(values.values())
            .filter(|(spec, _)| !matches!(spec.kind, ParamKind::Choice { .. }))
            .map(|(spec, value)| format!("{}={}", spec.name, value_text(*value)))
            .collect();
        lines.push(format!("// Parameters baked in: {}.", baked.join(" ")));
    }
    lines.join("\n")
}

/// The parameter struct (WGSL), one field a line with its description.
fn params_struct(info: &ModelInfo) -> String {
    let mut text = format!("struct {} {{\n", params_struct_name(info.id));
    for spec in info.params {
        let ty = match spec.kind {
            ParamKind::Float { .. } => "f32",
            ParamKind::Bool => "bool",
            ParamKind::Colour { .. } => "vec3<f32>",
            ParamKind::Choice { .. } => continue,
        };
        let range = match spec.kind {
            ParamKind::Float { min, max } => format!(" [{min}, {max}]"),
            ParamKind::Colour { max } => format!(" [0, {max}]"),
            _ => String::new(),
        };
        text.push_str(&format!(
            "    {}: {ty}, // {}{range}\n",
            spec.name,
            ascii_comment(spec.description)
        ));
    }
    text.push('}');
    text
}

/// `brdf_<id>(L, V, N, X, Y[, p])`: the frame change, the horizon, then the body of the
/// library's `brdf_<id>_local` (a function text) with its local-frame `L`, `V` as `l`, `v`.
fn world_function(model_id: &str, params: Option<&str>, local: &str) -> String {
    let name = function_name(model_id);
    let parameter = params.map_or(String::new(), |ty| format!(", p: {ty}"));
    let lines: Vec<&str> = local.lines().collect();
    let body = lines[1..lines.len().saturating_sub(1)].join("\n");
    let body = rename_identifiers(&body, &[("L", "l"), ("V", "v")]);
    format!(
        "// L to the light, V to the viewer; N normal, X tangent, Y bitangent (unit); 0 below the horizon.\n\
         fn {name}(L: vec3<f32>, V: vec3<f32>, N: vec3<f32>, X: vec3<f32>, Y: vec3<f32>{parameter}) -> vec3<f32> {{\n\
         \x20   let l = vec3<f32>(dot(L, X), dot(L, Y), dot(L, N));\n\
         \x20   let v = vec3<f32>(dot(V, X), dot(V, Y), dot(V, N));\n\
         \x20   if (l.z <= 0.0 || v.z <= 0.0) {{ return vec3<f32>(0.0); }}\n\
         {body}\n\
         }}"
    )
}

/// A library item's comment as exported: none where the library wrote more than one line
/// (notes on the library itself), the line where it wrote one.
fn exported_comment(item: &Item) -> String {
    let comments = item
        .text
        .lines()
        .take_while(|l| l.starts_with("//"))
        .count();
    if comments <= 1 {
        return item.text.clone();
    }
    item.text
        .lines()
        .skip(comments)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Appends `item` after everything it uses (depth first), once.
fn emit(item: &Item, pool: &[Item], emitted: &mut Vec<String>, out: &mut Vec<String>) {
    if emitted.contains(&item.name) {
        return;
    }
    emitted.push(item.name.clone());
    let body = item
        .text
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"));
    let used: Vec<String> = body
        .flat_map(|l| identifiers(l).into_iter().map(str::to_string))
        .collect();
    for name in used {
        if let Some(dependency) = pool.iter().find(|i| i.name == name && name != item.name) {
            emit(dependency, pool, emitted, out);
        }
    }
    out.push(item.text.clone());
}

/// The exported WGSL function of a built-in model for `values` (choices always fixed; with
/// `bake`, every other parameter inlined too, and no struct).
pub fn model_function_wgsl(model_id: &str, values: &ParamValues, bake: bool) -> Result<String> {
    let info = lookup(model_id)?;
    info.instantiate(values)?;
    let file = model_file(model_id).ok_or_else(|| GpuError::Shader {
        what: model_id.to_string(),
        message: "the shader library has no WGSL for this model".to_string(),
    })?;
    let name = function_name(model_id);
    let local_name = format!("{name}_local");
    let special = specialisation(model_id, values)?;
    let derived = derived_names(file);
    let slots = slots(info, values, bake, &derived);
    let file_items = items(&without_header(file));
    let local = match special.local_body {
        Some(body) => body,
        None => file_items
            .iter()
            .find(|i| i.name == local_name)
            .map(|i| {
                i.text
                    .lines()
                    .filter(|l| !l.starts_with("//"))
                    .collect::<Vec<_>>()
                    .join("\n")
            })
            .ok_or_else(|| unsupported(model_id, &local_name))?,
    };
    let mut local = specialise_choices(&local, &slots, model_id)?;
    if !derived.is_empty() {
        let (head, body) = local.split_once('\n').unwrap_or((&local, ""));
        let locals: String = derived
            .iter()
            .zip(&special.derived)
            .map(|(d, expression)| format!("    let {d} = {expression};\n"))
            .collect();
        local = format!("{head}\n{locals}{body}");
    }
    let struct_name = params_struct_name(model_id);
    let signature = if bake {
        ", p: ParamBlock".to_string()
    } else {
        "ParamBlock".to_string()
    };
    local = local.replacen(&signature, if bake { "" } else { struct_name.as_str() }, 1);
    let local = substitute_params(&local, &slots, model_id)?;
    let library = items(&library_prelude())
        .into_iter()
        .chain(file_items.into_iter().filter(|i| i.name != local_name))
        .map(|item| Item {
            text: exported_comment(&item),
            ..item
        });
    let mut pool: Vec<Item> = library
        .chain(special.items)
        .filter(|i| !BUILTIN_TWINS.iter().any(|(twin, _)| *twin == i.name))
        .collect();
    for item in pool.iter_mut() {
        item.text = rename_identifiers(&item.text, &BUILTIN_TWINS);
    }
    let local = rename_identifiers(&local, &BUILTIN_TWINS);
    let root = Item {
        name: local_name,
        text: local.clone(),
    };
    let mut emitted = Vec::new();
    let mut code = Vec::new();
    emit(&root, &pool, &mut emitted, &mut code);
    code.pop();
    let mut parts = vec![header(info, values, bake, file)];
    if !bake {
        parts.push(params_struct(info));
    }
    parts.extend(code);
    parts.push(world_function(
        model_id,
        (!bake).then_some(struct_name.as_str()),
        &local,
    ));
    let wgsl = parts.join("\n\n") + "\n";
    let block_reads = [
        "param(p, ",
        "param_rgb(p, ",
        "param_choice(p, ",
        "ParamBlock",
    ];
    if block_reads.iter().any(|read| wgsl.contains(read)) {
        return Err(unsupported(model_id, "a parameter-block read"));
    }
    Ok(wgsl)
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::REGISTRY;

    #[test]
    fn every_model_exports_a_valid_function_without_the_block() {
        for info in REGISTRY {
            for bake in [false, true] {
                let wgsl = model_function_wgsl(info.id, &info.defaults(), bake)
                    .unwrap_or_else(|e| panic!("{e}"));
                crate::shaders::parse_wgsl(info.id, &wgsl)
                    .unwrap_or_else(|e| panic!("{e}\n{wgsl}"));
                assert!(wgsl.is_ascii(), "{}", info.id);
                assert!(
                    !wgsl.contains("param(") && !wgsl.contains("dot3("),
                    "{wgsl}"
                );
                assert_eq!(wgsl.contains("Params"), !bake, "{}", info.id);
            }
        }
    }

    #[test]
    fn choices_keep_only_the_chosen_code() {
        let ct = lookup("cook_torrance").unwrap();
        let mut values = ct.defaults();
        let beckmann = model_function_wgsl("cook_torrance", &values, false).unwrap();
        assert!(beckmann.contains("let d = beckmann(h, roughness, roughness);"));
        assert!(!beckmann.contains("gaussian_angle") && !beckmann.contains("fresnel_dielectric"));
        values.set_text("distribution", "gaussian").unwrap();
        values.set_text("fresnel", "dielectric").unwrap();
        let gaussian = model_function_wgsl("cook_torrance", &values, false).unwrap();
        assert!(gaussian.contains("let d = gaussian_angle(h, roughness);"));
        assert!(gaussian.contains("let f = fresnel_dielectric(cos_d, ior);"));
        assert!(!gaussian.contains("beckmann("));

        let f416 = lookup("f416").unwrap();
        let mut values = f416.defaults();
        let exact = model_function_wgsl("f416", &values, false).unwrap();
        assert!(exact.contains("let x_merge = min(JOIN_X_F416, 2.0 * p.n);"));
        assert!(!exact.contains("MERGE_") && !exact.contains("JOIN_X_PAIRS"));
        assert!(
            exact.contains("struct F416Params {\n    n: f32,"),
            "{exact}"
        );
        values.set_text("join", "chebyshev").unwrap();
        values.set_text("n", "50").unwrap();
        let chebyshev = model_function_wgsl("f416", &values, true).unwrap();
        assert!(
            chebyshev.contains("let x_merge = f416_x_merge_chebyshev(50.0);"),
            "{chebyshev}"
        );
        assert!(
            chebyshev.contains("merge = -0.005526 * n + 0.305;"),
            "{chebyshev}"
        );
        assert!(
            chebyshev.contains("merge = ((-0.0039 * n + 0.0663) * n - 0.3934) * n + 1.16;"),
            "{chebyshev}"
        );

        let fab = lookup("fab").unwrap();
        let mut values = fab.defaults();
        values.set_text("a", "8").unwrap();
        values.set_text("b", "32").unwrap();
        let wgsl = model_function_wgsl("fab", &values, false).unwrap();
        assert!(
            wgsl.contains("cosine_power_8_of_x(x)") && wgsl.contains("cosine_power_32_of_x(x)")
        );
        assert!(!wgsl.contains("cosine_power_16_of_x"));
    }

    #[test]
    fn names_and_comments() {
        assert_eq!(params_struct_name("f416"), "F416Params");
        assert_eq!(params_struct_name("oren_nayar"), "OrenNayarParams");
        assert_eq!(ascii_comment("N·H ≤ π, sr⁻¹ ✓"), "N.H <= pi, sr^-1 ?");
        assert_eq!(horner(&[1.0, -2.0]), "-2.0 * n + 1.0");
    }
}
