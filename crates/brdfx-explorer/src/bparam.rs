//! Disney BRDF Explorer parameter files (`.bparam`): the values of one BRDF, by name, over the
//! file they belong to.
//!
//! Layout, as Disney's `BRDFBase::saveParamsFile` writes it:
//! ```text
//! bparam <path of the underlying BRDF: a model id here, or a .brdf / .binary file>
//!
//! ::begin parameters
//! float NAME MIN MAX CURRENT      (printed with six decimals, as %f)
//! bool NAME 0|1
//! color NAME R G B
//! ::end parameters
//! ```
//! Floats first, then bools, then colours. Our choice parameters (which Disney lacks) are
//! written as `float NAME 0 COUNT−1 INDEX`, which Disney's reader takes as a float. Reading
//! opens the underlying BRDF (a relative path is tried against the `.bparam` file's folder
//! too) and copies the values by name; ranges and defaults stay the underlying BRDF's, so
//! "reset" goes back to its defaults, as in Disney's tool.
//!
//! The underlying BRDF may itself be a `.bparam` file (its values are read first, then this
//! file's over them). Such a chain is at most [`MAX_CHAIN`] files long, and a file that names
//! itself, directly or through others (compared by canonical path), is refused with one line
//! that lists the cycle, instead of recursing until the stack overflows.

use crate::entry::BrdfEntry;
use brdfx_core::{ParamKind, ParamValue};
use std::path::{Path, PathBuf};

/// The largest `.bparam` file read.
pub const MAX_BPARAM_BYTES: u64 = 1 << 20;

/// The most `.bparam` files one chain may hold (a file naming a file naming …), the first
/// included.
pub const MAX_CHAIN: usize = 16;

/// The `.bparam` text of `entry`.
pub fn to_text(entry: &BrdfEntry) -> String {
    let mut floats = String::new();
    let mut bools = String::new();
    let mut colours = String::new();
    for (spec, value) in entry.values.specs().iter().zip(entry.values.values()) {
        let name = spec.name;
        match (spec.kind, *value) {
            (ParamKind::Float { min, max }, ParamValue::Float(x)) => {
                floats.push_str(&format!("float {name} {min:.6} {max:.6} {x:.6}\n"));
            }
            (ParamKind::Choice { options }, ParamValue::Choice(k)) => {
                let last = options.len().saturating_sub(1);
                floats.push_str(&format!("float {name} 0.000000 {last}.000000 {k}.000000\n"));
            }
            (_, ParamValue::Bool(b)) => bools.push_str(&format!("bool {name} {}\n", u8::from(b))),
            (_, ParamValue::Colour([r, g, b])) => {
                colours.push_str(&format!("color {name} {r:.6} {g:.6} {b:.6}\n"));
            }
            _ => {}
        }
    }
    format!(
        "bparam {}\n\n::begin parameters\n{floats}{bools}{colours}::end parameters\n",
        entry.source.key()
    )
}

/// Reads a `.bparam` file: the underlying BRDF with the file's values.
pub fn load(path: &str, colour: [u8; 3]) -> Result<BrdfEntry, String> {
    load_in_chain(path, colour, &[])
}

/// [`load`] for the file that `chain` (canonical paths, outermost first) leads to.
fn load_in_chain(path: &str, colour: [u8; 3], chain: &[PathBuf]) -> Result<BrdfEntry, String> {
    let canonical = crate::platform::files::identity(path)?;
    if chain.contains(&canonical) {
        let names: Vec<String> = chain
            .iter()
            .chain([&canonical])
            .map(|p| p.display().to_string())
            .collect();
        return Err(format!(
            ".bparam files name each other in a cycle: {}",
            names.join(" → ")
        ));
    }
    if chain.len() >= MAX_CHAIN {
        return Err(format!(
            "{path}: more than {MAX_CHAIN} .bparam files name one another in a chain, from {}",
            chain[0].display()
        ));
    }
    let text = crate::platform::files::read_text(path, MAX_BPARAM_BYTES, ".bparam file")?;
    let chain = [chain, &[canonical]].concat();
    parse_in_chain(path, &text, colour, &chain)
}

/// Parses a `.bparam` file's text (see [`load`]); `path` locates relative files and names
/// the file in messages (`path:line: …`).
pub fn parse(path: &str, text: &str, colour: [u8; 3]) -> Result<BrdfEntry, String> {
    let chain: Vec<PathBuf> = crate::platform::files::identity(path).into_iter().collect();
    parse_in_chain(path, text, colour, &chain)
}

/// [`parse`] for a file whose chain of `.bparam` files, itself included, is `chain`.
fn parse_in_chain(
    path: &str,
    text: &str,
    colour: [u8; 3],
    chain: &[PathBuf],
) -> Result<BrdfEntry, String> {
    let mut lines = text.lines().enumerate();
    let underlying = lines
        .next()
        .and_then(|(_, l)| l.trim().strip_prefix("bparam"))
        .map(str::trim)
        .filter(|u| !u.is_empty())
        .ok_or_else(|| format!("{path}:1: a .bparam file starts with 'bparam <BRDF file>'"))?;
    let mut entry = open_underlying(path, underlying, colour, chain)?;
    entry.label = Path::new(path)
        .file_name()
        .map_or(path.to_string(), |n| n.to_string_lossy().into_owned());
    let mut inside = false;
    for (index, line) in lines {
        let at = |message: String| format!("{path}:{}: {message}", index + 1);
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            [] => {}
            ["::begin", "parameters"] => inside = true,
            ["::end", "parameters"] => inside = false,
            _ if !inside => return Err(at(format!("unexpected line '{}'", line.trim()))),
            [kind, name, rest @ ..] => {
                let number = |w: &str| {
                    w.parse::<f32>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| at(format!("'{w}' is not a number")))
                };
                let Some(spec) = entry.values.specs().iter().find(|s| s.name == *name) else {
                    return Err(at(format!(
                        "{} has no parameter '{name}'",
                        entry.source.key()
                    )));
                };
                let value = match (*kind, rest, spec.kind) {
                    ("float", [_, _, x], ParamKind::Choice { .. }) => {
                        ParamValue::Choice(number(x)?.round().max(0.0) as usize)
                    }
                    ("float", [_, _, x], _) => ParamValue::Float(number(x)?),
                    ("bool", [b], _) => ParamValue::Bool(number(b)? != 0.0),
                    ("color", [r, g, b], _) => {
                        ParamValue::Colour([number(r)?, number(g)?, number(b)?])
                    }
                    _ => return Err(at(format!("cannot read '{}'", line.trim()))),
                };
                entry
                    .values
                    .set(name, value)
                    .map_err(|e| at(e.to_string()))?;
            }
            _ => return Err(at(format!("cannot read '{}'", line.trim()))),
        }
    }
    Ok(entry)
}

/// The BRDF a `.bparam` file names: as written, else relative to the file's folder. Another
/// `.bparam` file is read within `chain` (its errors already name it and are not prefixed).
fn open_underlying(
    path: &str,
    underlying: &str,
    colour: [u8; 3],
    chain: &[PathBuf],
) -> Result<BrdfEntry, String> {
    let is_bparam = underlying.ends_with(".bparam");
    let is_file = is_bparam || underlying.ends_with(".brdf") || underlying.ends_with(".binary");
    let beside = Path::new(path).parent().map(|d| d.join(underlying));
    let resolved = match beside {
        Some(b) if is_file && !Path::new(underlying).exists() && b.exists() => {
            b.display().to_string()
        }
        _ => underlying.to_string(),
    };
    if is_bparam {
        load_in_chain(&resolved, colour, chain)
    } else {
        BrdfEntry::open(&resolved, colour).map_err(|e| format!("{path}: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_through_a_bparam_file() {
        let mut entry = BrdfEntry::open("f416", [1, 2, 3]).unwrap();
        entry.values.set_text("n", "250.5").unwrap();
        entry.values.set_text("join", "chebyshev").unwrap();
        entry.values.set_text("diffuse", "0.25,0.5,0.75").unwrap();
        let text = to_text(&entry);
        assert!(
            text.starts_with("bparam f416\n\n::begin parameters\nfloat n "),
            "{text}"
        );
        let back = parse("x.bparam", &text, [0; 3]).unwrap();
        assert_eq!(back.values, entry.values);
        assert_eq!(back.label, "x.bparam");
    }

    #[test]
    fn a_disney_style_file_reads() {
        let text = "bparam ggx\n\n::begin parameters\nfloat alpha 0.001000 1.000000 0.400000\ncolor diffuse 0.100000 0.200000 0.300000\n::end parameters\n";
        let entry = parse("g.bparam", text, [0; 3]).unwrap();
        assert_eq!(entry.values.float("alpha"), 0.4);
        assert_eq!(
            entry.values.colour("diffuse"),
            glam::Vec3::new(0.1, 0.2, 0.3)
        );
    }

    #[test]
    fn bad_files_are_refused_with_their_line() {
        let e = parse("b.bparam", "analytic\n", [0; 3]).unwrap_err();
        assert!(e.starts_with("b.bparam:1:"), "{e}");
        let e = parse(
            "b.bparam",
            "bparam ggx\n::begin parameters\nfloat alpha 0 1 oops\n",
            [0; 3],
        )
        .unwrap_err();
        assert!(e.starts_with("b.bparam:3:") && e.contains("oops"), "{e}");
        let e = parse(
            "b.bparam",
            "bparam ggx\n::begin parameters\nfloat nope 0 1 0.5\n",
            [0; 3],
        )
        .unwrap_err();
        assert!(e.contains("no parameter 'nope'"), "{e}");
        let e = parse(
            "b.bparam",
            "bparam ggx\n::begin parameters\nfloat alpha 0 1 50\n",
            [0; 3],
        )
        .unwrap_err();
        assert!(e.starts_with("b.bparam:3:"), "{e}");
        assert!(parse("b.bparam", "bparam no-such-model\n", [0; 3]).is_err());
    }

    /// Writes `name` in `dir`: a `.bparam` file over `underlying` that sets `alpha`.
    fn write_bparam(dir: &Path, name: &str, underlying: &str, alpha: f32) -> String {
        let path = dir.join(name);
        let text = format!(
            "bparam {underlying}\n\n::begin parameters\nfloat alpha 0 1 {alpha}\n::end parameters\n"
        );
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    }

    /// The error panel's messages after opening `path` in the explorer.
    fn panel_errors(path: &str) -> Vec<String> {
        crate::ExplorerApp::new(&[path.to_string()]).state.errors
    }

    #[test]
    fn a_file_that_names_itself_is_one_error_in_the_panel() {
        let dir = tempfile::tempdir().unwrap();
        let path = write_bparam(dir.path(), "self.bparam", "self.bparam", 0.5);
        let errors = panel_errors(&path);
        assert_eq!(errors.len(), 1, "{errors:?}");
        let e = &errors[0];
        assert!(e.contains("cycle") && e.contains("self.bparam"), "{e}");
        assert!(!e.contains('\n'), "{e}");
    }

    #[test]
    fn two_files_that_name_each_other_are_one_error_in_the_panel() {
        let dir = tempfile::tempdir().unwrap();
        let a = write_bparam(dir.path(), "a.bparam", "b.bparam", 0.5);
        write_bparam(dir.path(), "b.bparam", "a.bparam", 0.25);
        let errors = panel_errors(&a);
        assert_eq!(errors.len(), 1, "{errors:?}");
        let e = &errors[0];
        assert!(e.contains("cycle"), "{e}");
        assert!(
            e.matches("a.bparam").count() == 2 && e.contains("b.bparam"),
            "{e}"
        );
        assert!(!e.contains('\n'), "{e}");
    }

    /// A chain of `files` `.bparam` files, each naming the next, the last naming `ggx`; the
    /// first's path. File `k` sets `alpha = (k + 1) / 100`.
    fn chain(dir: &Path, files: usize) -> String {
        let name = |k: usize| format!("c{k}.bparam");
        for k in 0..files {
            let next = if k + 1 == files {
                "ggx".to_string()
            } else {
                name(k + 1)
            };
            write_bparam(dir, &name(k), &next, (k + 1) as f32 / 100.0);
        }
        dir.join(name(0)).display().to_string()
    }

    #[test]
    fn a_chain_at_the_limit_reads_and_the_outermost_values_win() {
        let dir = tempfile::tempdir().unwrap();
        let first = chain(dir.path(), MAX_CHAIN);
        let entry = load(&first, [0; 3]).unwrap();
        assert_eq!(entry.source.key(), "ggx");
        assert_eq!(entry.values.float("alpha"), 0.01);
        assert_eq!(entry.label, "c0.bparam");
        assert!(panel_errors(&first).is_empty());
    }

    #[test]
    fn a_chain_beyond_the_limit_is_one_error() {
        let dir = tempfile::tempdir().unwrap();
        let first = chain(dir.path(), MAX_CHAIN + 1);
        let e = load(&first, [0; 3]).unwrap_err();
        assert!(
            e.contains(&format!("more than {MAX_CHAIN}")) && e.contains("c0.bparam"),
            "{e}"
        );
        assert!(!e.contains('\n'), "{e}");
    }
}
