//! The checks made in the user's terms, with the file's line, before naga sees a shader: the
//! parameters fit one uniform block of [`super::MAX_UNIFORM_BYTES`] (checked while parsing);
//! brackets nest at most [`super::MAX_NESTING`] deep (naga's front end recurses once per
//! level) and no function body exceeds [`super::MAX_FUNCTION_TOKENS`]; `BRDF` is defined with
//! the Explorer's signature `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`; no
//! fragment-shader-only built-in (`dFdx`, `fwidth`, `texture`, …) is used, since brdfx runs
//! BRDFs in compute and render pipelines without derivatives or textures; and loops that
//! cannot end ([`super::loops`]) are reported as warnings.

use super::lexing::{identifiers, strip_comments};
use super::loops::unbounded_loops;
use super::{MAX_FUNCTION_TOKENS, MAX_NESTING};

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

/// The checks made in the user's terms before naga sees the shader (see the module
/// documentation): nesting depth, unsupported built-ins, the `BRDF` signature; unbounded loops
/// are pushed to `warnings`. Errors carry the `.brdf` line.
pub(super) fn check_shader(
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
