//! A textual translator from the small, regular subset of WGSL that brdfx's exported shader
//! functions are written in ([`crate::model_function`]) to GLSL, HLSL and MSL.
//!
//! naga's back ends translate any module, but they rename locals (`_e10`), need an entry point
//! and reorganise the code; for the handful of constructs our functions use, a line-by-line
//! translation keeps every identifier and comment, and naga stays the judge: the WGSL is
//! validated before translation and the GLSL after it (see [`crate::export`]).
//!
//! **The subset** (one statement head per line, as `cargo fmt`-like WGSL is written):
//! module-level `const NAME: T = EXPR;`, `struct NAME {` with one `name: T,` field a line and a
//! closing `}`, `fn NAME(a: T, …) -> R {` on one line, `let NAME = EXPR;` and `var NAME = EXPR;`
//! (the type taken from naga's analysis of the module, [`LocalTypes`]), `var NAME: T;`,
//! `if`/`else`/`return` statements, `//` comments; expressions of scalars and `vec2/3/4<f32>`
//! with the built-ins shared by all four languages, `select`, and `atan2`.
//!
//! **Per language.** Types: `f32`, `vecN<f32>` → `float`, `vecN` (GLSL) / `floatN` (HLSL,
//! MSL); `atan2` → `atan` (GLSL); `select(f, t, c)` → `(c ? t : f)` (GLSL, HLSL; MSL has
//! WGSL's `select`); a one-argument vector constructor `vec3<f32>(x)` → `((float3)(x))` in
//! HLSL, which has no splatting constructor; `const` → `const` (GLSL), `static const` (HLSL),
//! `constant` (MSL).

use crate::error::{GpuError, Result};
use std::collections::HashMap;

/// A language the translator writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Glsl,
    Hlsl,
    Msl,
}

/// The WGSL type of every `let` and `var` of every function, keyed by (function, local name),
/// from naga's type resolution of the validated module.
#[derive(Clone, Debug, Default)]
pub struct LocalTypes(HashMap<(String, String), String>);

impl LocalTypes {
    /// Collects the types of the named locals of every function of `module`.
    pub fn of_module(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<Self> {
        let mut types = HashMap::new();
        for (handle, function) in module.functions.iter() {
            let Some(function_name) = function.name.clone() else {
                continue;
            };
            let mut insert = |name: &str, ty: String| -> Result<()> {
                let key = (function_name.clone(), name.to_string());
                match types.insert(key, ty.clone()) {
                    Some(previous) if previous != ty => Err(GpuError::Shader {
                        what: function_name.clone(),
                        message: format!(
                            "local '{name}' has two types ({previous}, {ty}); the translator needs one"
                        ),
                    }),
                    _ => Ok(()),
                }
            };
            let function_info = &info[handle];
            for (expression, name) in function.named_expressions.iter() {
                let inner = function_info[*expression].ty.inner_with(&module.types);
                insert(name, wgsl_type_name(module, inner)?)?;
            }
            for (_, local) in function.local_variables.iter() {
                if let Some(name) = &local.name {
                    insert(name, wgsl_type_name(module, &module.types[local.ty].inner)?)?;
                }
            }
        }
        Ok(Self(types))
    }

    fn get(&self, function: &str, name: &str) -> Option<&str> {
        self.0
            .get(&(function.to_string(), name.to_string()))
            .map(String::as_str)
    }
}

fn wgsl_type_name(module: &naga::Module, inner: &naga::TypeInner) -> Result<String> {
    let scalar = |s: naga::Scalar| match (s.kind, s.width) {
        (naga::ScalarKind::Float, 4) => Ok("f32"),
        (naga::ScalarKind::Uint, 4) => Ok("u32"),
        (naga::ScalarKind::Sint, 4) => Ok("i32"),
        (naga::ScalarKind::Bool, _) => Ok("bool"),
        other => Err(GpuError::Shader {
            what: "translator".to_string(),
            message: format!("scalar type {other:?} is outside the exported subset"),
        }),
    };
    match inner {
        naga::TypeInner::Scalar(s) => Ok(scalar(*s)?.to_string()),
        naga::TypeInner::Vector { size, scalar: s } => {
            Ok(format!("vec{}<{}>", *size as u8, scalar(*s)?))
        }
        naga::TypeInner::Struct { .. } => module
            .types
            .iter()
            .find(|(_, t)| &t.inner == inner)
            .and_then(|(_, t)| t.name.clone())
            .ok_or_else(|| GpuError::Shader {
                what: "translator".to_string(),
                message: "an unnamed struct is outside the exported subset".to_string(),
            }),
        other => Err(GpuError::Shader {
            what: "translator".to_string(),
            message: format!("type {other:?} is outside the exported subset"),
        }),
    }
}

/// A WGSL type name (`f32`, `vec3<f32>`, a struct name) in `target`.
pub fn type_name(wgsl: &str, target: Target) -> String {
    translate_types(wgsl, target)
}

/// Replaces the WGSL type spellings inside `text`: `vecN<f32>` and the scalar names.
fn translate_types(text: &str, target: Target) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some((before, word, after)) = next_identifier(rest) {
        out.push_str(before);
        rest = after;
        let vector = word
            .strip_prefix("vec")
            .and_then(|n| n.parse::<u8>().ok())
            .filter(|n| (2..=4).contains(n));
        match (vector, rest.strip_prefix('<')) {
            (Some(n), Some(tail)) => {
                let Some(end) = tail.find('>') else {
                    out.push_str(word);
                    continue;
                };
                let element = scalar_name(&tail[..end], target);
                rest = &tail[end + 1..];
                out.push_str(&match (target, element) {
                    (Target::Glsl, "float") => format!("vec{n}"),
                    (Target::Glsl, "uint") => format!("uvec{n}"),
                    (Target::Glsl, "int") => format!("ivec{n}"),
                    (Target::Glsl, _) => format!("bvec{n}"),
                    (_, element) => format!("{element}{n}"),
                });
            }
            _ => out.push_str(scalar_name(word, target)),
        }
    }
    out.push_str(rest);
    out
}

fn scalar_name(word: &str, target: Target) -> &str {
    match word {
        "f32" => "float",
        "u32" => "uint",
        "i32" => "int",
        "bool" => "bool",
        "atan2" if target == Target::Glsl => "atan",
        other => other,
    }
}

/// Splits `text` at its next identifier: `(before, identifier, after)`. Numbers (including
/// suffixes and exponents such as `1e-7`, `0u`) are skipped as a whole.
fn next_identifier(text: &str) -> Option<(&str, &str, &str)> {
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c.is_ascii_digit() {
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'.') {
                let exponent = matches!(bytes[i], b'e' | b'E');
                i += 1;
                if exponent && i < bytes.len() && matches!(bytes[i], b'-' | b'+') {
                    i += 1;
                }
            }
        } else if c.is_ascii_alphabetic() || c == b'_' {
            let start = i;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            return Some((&text[..start], &text[start..i], &text[i..]));
        } else {
            i += 1;
        }
    }
    None
}

/// Every identifier of `text` (numbers skipped).
pub fn identifiers(text: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut rest = text;
    while let Some((_, word, after)) = next_identifier(rest) {
        found.push(word);
        rest = after;
    }
    found
}

/// `text` with whole identifiers replaced by `renames` (`(from, to)` pairs).
pub fn rename_identifiers(text: &str, renames: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some((before, word, after)) = next_identifier(rest) {
        out.push_str(before);
        let renamed = renames.iter().find(|(from, _)| *from == word);
        out.push_str(renamed.map_or(word, |(_, to)| to));
        rest = after;
    }
    out.push_str(rest);
    out
}

/// Splits the argument list that starts right after an opening parenthesis at
/// `text[open + 1..]`: the top-level comma-separated arguments and the index just past the
/// closing parenthesis.
fn call_arguments(text: &str, open: usize) -> Option<(Vec<String>, usize)> {
    let mut depth = 0usize;
    let mut arguments = Vec::new();
    let mut start = open + 1;
    for (i, c) in text.char_indices().skip(open) {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    arguments.push(text[start..i].trim().to_string());
                    return Some((arguments, i + 1));
                }
            }
            ',' if depth == 1 => {
                arguments.push(text[start..i].trim().to_string());
                start = i + 1;
            }
            _ => {}
        }
    }
    None
}

/// Rewrites every call `name(args…)` of `text` (arguments rewritten first) with `rewrite`,
/// which may decline (`None`) to keep the call as it is.
fn rewrite_calls(text: &str, name: &str, rewrite: &dyn Fn(&[String]) -> Option<String>) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some((before, word, after)) = next_identifier(rest) {
        out.push_str(before);
        if word == name
            && after.starts_with('(')
            && let Some((arguments, end)) = call_arguments(after, 0)
        {
            let arguments: Vec<String> = arguments
                .iter()
                .map(|a| rewrite_calls(a, name, rewrite))
                .collect();
            match rewrite(&arguments) {
                Some(replacement) => out.push_str(&replacement),
                None => out.push_str(&format!("{word}({})", arguments.join(", "))),
            }
            rest = &after[end..];
            continue;
        }
        out.push_str(word);
        rest = after;
    }
    out.push_str(rest);
    out
}

/// An expression (or the expression part of a line) in `target`.
pub fn translate_expression(text: &str, target: Target) -> String {
    let mut text = text.to_string();
    if target != Target::Msl {
        text = rewrite_calls(&text, "select", &|a| match a {
            [f, t, c] => Some(format!("({c} ? {t} : {f})")),
            _ => None,
        });
    }
    if target == Target::Hlsl {
        for n in 2..=4 {
            let constructor = format!("vec{n}");
            text = rewrite_splats(&text, &constructor, n);
        }
    }
    translate_types(&text, target)
}

/// HLSL: `vecN<f32>(x)` with one argument becomes the cast `((floatN)(x))`.
fn rewrite_splats(text: &str, constructor: &str, n: u8) -> String {
    let generic = format!("{constructor}<f32>");
    let mut out = String::new();
    let mut rest = text;
    while let Some(at) = rest.find(&generic) {
        let (before, tail) = rest.split_at(at);
        out.push_str(before);
        let after = &tail[generic.len()..];
        match after
            .starts_with('(')
            .then(|| call_arguments(after, 0))
            .flatten()
        {
            Some((arguments, end)) if arguments.len() == 1 => {
                let inner = rewrite_splats(&arguments[0], constructor, n);
                out.push_str(&format!("((float{n})({inner}))"));
                rest = &after[end..];
            }
            _ => {
                out.push_str(&generic);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `name: T` → `T name` (a parameter or a field).
fn typed_name(declaration: &str, target: Target) -> Result<String> {
    let (name, ty) = declaration
        .split_once(':')
        .ok_or_else(|| subset_error(declaration, "expected 'name: type'"))?;
    Ok(format!("{} {}", type_name(ty.trim(), target), name.trim()))
}

fn subset_error(line: &str, message: &str) -> GpuError {
    GpuError::Shader {
        what: "WGSL subset translator".to_string(),
        message: format!("{message}: '{}'", line.trim()),
    }
}

/// Translates a module of the subset to `target`, line by line.
pub fn translate(wgsl: &str, types: &LocalTypes, target: Target) -> Result<String> {
    let mut out = Vec::new();
    let mut function = String::new();
    let mut in_struct = false;
    for line in wgsl.lines() {
        let (code, comment) = match line.find("//") {
            Some(at) => line.split_at(at),
            None => (line, ""),
        };
        let indent = &code[..code.len() - code.trim_start().len()];
        let statement = code.trim();
        let translated = if statement.is_empty() {
            String::new()
        } else if in_struct {
            if statement == "}" {
                in_struct = false;
                "};".to_string()
            } else {
                let field = statement.trim_end_matches(',');
                format!("{indent}{};", typed_name(field, target)?)
            }
        } else if let Some(name) = statement
            .strip_prefix("struct ")
            .and_then(|s| s.strip_suffix('{'))
        {
            in_struct = true;
            format!("struct {} {{", name.trim())
        } else if let Some(rest) = statement.strip_prefix("fn ") {
            let (name, tail) = rest
                .split_once('(')
                .ok_or_else(|| subset_error(line, "a function head"))?;
            function = name.trim().to_string();
            let close = tail
                .rfind(')')
                .ok_or_else(|| subset_error(line, "a one-line function head"))?;
            let parameters: Vec<String> = if tail[..close].trim().is_empty() {
                Vec::new()
            } else {
                tail[..close]
                    .split(',')
                    .map(|p| typed_name(p, target))
                    .collect::<Result<_>>()?
            };
            let result = tail[close + 1..]
                .trim()
                .strip_suffix('{')
                .ok_or_else(|| subset_error(line, "the body's '{' on the head's line"))?
                .trim()
                .strip_prefix("->")
                .map_or("void".to_string(), |r| type_name(r.trim(), target));
            format!("{result} {function}({}) {{", parameters.join(", "))
        } else if let Some(rest) = statement.strip_prefix("const ") {
            let (declaration, value) = rest
                .split_once('=')
                .ok_or_else(|| subset_error(line, "a constant with a value"))?;
            let qualifier = match target {
                Target::Glsl => "const",
                Target::Hlsl => "static const",
                Target::Msl => "constant",
            };
            format!(
                "{qualifier} {} ={}",
                typed_name(declaration, target)?,
                translate_expression(value, target)
            )
        } else if let Some(rest) = statement
            .strip_prefix("let ")
            .or_else(|| statement.strip_prefix("var "))
        {
            let (declaration, value) = match rest.split_once('=') {
                Some((d, v)) => (d.trim(), Some(v)),
                None => (rest.trim_end_matches(';').trim(), None),
            };
            let declared = match declaration.split_once(':') {
                Some((name, ty)) => format!("{} {}", type_name(ty.trim(), target), name.trim()),
                None => {
                    let ty = types
                        .get(&function, declaration)
                        .ok_or_else(|| subset_error(line, "a local naga did not type"))?;
                    format!("{} {declaration}", type_name(ty, target))
                }
            };
            match value {
                Some(value) => format!(
                    "{indent}{declared} ={}",
                    translate_expression(value, target)
                ),
                None => format!("{indent}{declared};"),
            }
        } else {
            format!("{indent}{}", translate_expression(statement, target))
        };
        let joined = match (translated.is_empty(), comment.is_empty()) {
            (_, true) => translated,
            (true, false) => format!("{indent}{comment}"),
            (false, false) => format!("{translated} {comment}"),
        };
        out.push(joined);
    }
    Ok(out.join("\n") + "\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn types_of(wgsl: &str) -> LocalTypes {
        let (module, info) = crate::shaders::parse_wgsl("test", wgsl).unwrap();
        LocalTypes::of_module(&module, &info).unwrap()
    }

    const SAMPLE: &str = "\
// A sample.
const K: f32 = 0.5;

struct SampleParams {
    n: f32, // shininess
    colour: vec3<f32>,
}

fn sample(a: vec3<f32>, p: SampleParams) -> vec3<f32> {
    let t = atan2(a.y, a.x) * K;
    var s = select(0.0, 1.0, t > 0.5);
    var u: f32;
    if (s > 0.0) {
        u = max(t, 1e-7);
    } else {
        u = p.n;
    }
    return p.colour * vec3<f32>(u + s) + vec3<f32>(1.0, 2.0, 3.0);
}
";

    #[test]
    fn glsl_keeps_names_and_comments() {
        let glsl = translate(SAMPLE, &types_of(SAMPLE), Target::Glsl).unwrap();
        let want = "\
// A sample.
const float K = 0.5;

struct SampleParams {
    float n; // shininess
    vec3 colour;
};

vec3 sample(vec3 a, SampleParams p) {
    float t = atan(a.y, a.x) * K;
    float s = (t > 0.5 ? 1.0 : 0.0);
    float u;
    if (s > 0.0) {
        u = max(t, 1e-7);
    } else {
        u = p.n;
    }
    return p.colour * vec3(u + s) + vec3(1.0, 2.0, 3.0);
}
";
        assert_eq!(glsl, want);
    }

    #[test]
    fn hlsl_and_msl_spell_types_their_way() {
        let hlsl = translate(SAMPLE, &types_of(SAMPLE), Target::Hlsl).unwrap();
        assert!(hlsl.contains("static const float K = 0.5;"), "{hlsl}");
        assert!(hlsl.contains("float3 sample(float3 a, SampleParams p) {"));
        assert!(hlsl.contains("return p.colour * ((float3)(u + s)) + float3(1.0, 2.0, 3.0);"));
        assert!(hlsl.contains("float t = atan2(a.y, a.x) * K;"));
        let msl = translate(SAMPLE, &types_of(SAMPLE), Target::Msl).unwrap();
        assert!(msl.contains("constant float K = 0.5;"), "{msl}");
        assert!(msl.contains("float s = select(0.0, 1.0, t > 0.5);"));
        assert!(msl.contains("return p.colour * float3(u + s) + float3(1.0, 2.0, 3.0);"));
    }

    #[test]
    fn nested_calls_and_numbers() {
        assert_eq!(
            translate_expression("select(1e-7, select(0u, 1u, b), a) + f32(2)", Target::Glsl),
            "(a ? (b ? 1u : 0u) : 1e-7) + float(2)"
        );
        assert_eq!(
            translate_expression("vec3<f32>(vec3<f32>(x).y)", Target::Hlsl),
            "((float3)(((float3)(x)).y))"
        );
        assert_eq!(identifiers("a1 + 2e-3 * b_c(0u)"), ["a1", "b_c"]);
    }

    #[test]
    fn constructs_outside_the_subset_are_refused() {
        let types = LocalTypes::default();
        assert!(translate("fn f(\n", &types, Target::Glsl).is_err());
        assert!(translate("fn f() {\n    let x = 1.0;\n}\n", &types, Target::Glsl).is_err());
    }
}
