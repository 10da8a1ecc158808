//! The core declarations ([`ParamSpec`]) of a `.brdf` file's parameters and its model id, as
//! the `'static` data that [`ParamValues`](brdfx_core::ParamValues) and `--set NAME=VALUE`
//! need for built-in models.
//!
//! **Interning.** The core's declarations borrow for `'static`, so a file's are leaked, but
//! each distinct list only once: a process-wide table maps the list (kinds, names and the
//! numbers' bit patterns) to its leaked slice, and ids likewise. Loading the same file again
//! (a reload, a Python `read_brdf` in a loop) returns the same slice and allocates nothing
//! new; the memory kept is bounded by the distinct files accepted. [`BrdfFile::parse`]
//! interns only once a file has passed every check, so a refused file adds nothing.
//!
//! [`BrdfFile::parse`]: crate::brdf_file::BrdfFile::parse

use crate::brdf_file::BrdfParam;
use brdfx_core::{ParamKind, ParamSpec, ParamValue};
use std::collections::{HashMap, HashSet};
use std::sync::{Mutex, MutexGuard, OnceLock, PoisonError};

/// One declaration's identity: its kind (0 float, 1 bool, 2 colour), its name and its numbers
/// as `f32` bit patterns (so that equal keys mean identical declarations).
#[derive(Clone, Debug, Hash, PartialEq, Eq)]
struct DeclarationKey {
    kind: u8,
    name: String,
    numbers: Vec<u32>,
}

impl DeclarationKey {
    fn of(param: &BrdfParam) -> DeclarationKey {
        let bits = |values: &[f32]| values.iter().map(|v| v.to_bits()).collect();
        let (kind, numbers) = match param {
            BrdfParam::Float {
                min, max, default, ..
            } => (0, bits(&[*min, *max, *default])),
            BrdfParam::Bool { default, .. } => (1, vec![u32::from(*default)]),
            BrdfParam::Colour { default, .. } => (2, bits(default)),
        };
        DeclarationKey {
            kind,
            name: param.name().to_string(),
            numbers,
        }
    }
}

/// The interned declaration lists and ids.
#[derive(Default)]
struct Tables {
    specs: HashMap<Vec<DeclarationKey>, &'static [ParamSpec]>,
    ids: HashSet<&'static str>,
}

fn tables() -> MutexGuard<'static, Tables> {
    static TABLES: OnceLock<Mutex<Tables>> = OnceLock::new();
    TABLES
        .get_or_init(Mutex::default)
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
}

/// The core declaration of `param`, named `name` (the parameter's own name once interned).
pub(crate) fn declaration(param: &BrdfParam, name: &'static str) -> ParamSpec {
    match param {
        BrdfParam::Float {
            min, max, default, ..
        } => ParamSpec {
            name,
            description: "float parameter of a .brdf file",
            kind: ParamKind::Float {
                min: *min,
                max: *max,
            },
            default: ParamValue::Float(*default),
            admits: None,
        },
        BrdfParam::Bool { default, .. } => {
            ParamSpec::boolean(name, "bool parameter of a .brdf file", *default)
        }
        BrdfParam::Colour { default, .. } => ParamSpec {
            name,
            description: "color parameter of a .brdf file (linear RGB)",
            kind: ParamKind::Colour { max: f32::MAX },
            default: ParamValue::Colour(*default),
            admits: None,
        },
    }
}

/// The interned core declarations of `params`: the same slice for the same list.
pub(crate) fn interned_specs(params: &[BrdfParam]) -> &'static [ParamSpec] {
    let key: Vec<DeclarationKey> = params.iter().map(DeclarationKey::of).collect();
    let mut tables = tables();
    if let Some(&known) = tables.specs.get(&key) {
        return known;
    }
    let specs: Vec<ParamSpec> = params
        .iter()
        .map(|p| declaration(p, Box::leak(p.name().to_string().into_boxed_str())))
        .collect();
    let leaked: &'static [ParamSpec] = Box::leak(specs.into_boxed_slice());
    tables.specs.insert(key, leaked);
    leaked
}

/// The interned model id `id`: the same `&'static str` for the same text.
pub(crate) fn interned_id(id: &str) -> &'static str {
    let mut tables = tables();
    if let Some(&known) = tables.ids.get(id) {
        return known;
    }
    let leaked: &'static str = Box::leak(id.to_string().into_boxed_str());
    tables.ids.insert(leaked);
    leaked
}

/// Whether a declaration named `name`, or an id `name`, has been interned.
#[cfg(test)]
pub(crate) fn is_interned(name: &str) -> bool {
    let tables = tables();
    tables.ids.contains(name)
        || tables
            .specs
            .keys()
            .any(|list| list.iter().any(|key| key.name == name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_declaration_lists_share_one_slice_and_different_ones_do_not() {
        let float = |default| BrdfParam::Float {
            name: "interning_test_roughness".to_string(),
            min: 0.0,
            max: 1.0,
            default,
        };
        let first = interned_specs(&[float(0.5)]);
        let again = interned_specs(&[float(0.5)]);
        let other = interned_specs(&[float(0.25)]);
        assert!(std::ptr::eq(first, again));
        assert!(!std::ptr::eq(first, other));
        assert_eq!(first[0].name, "interning_test_roughness");
        assert_eq!(other[0].default, ParamValue::Float(0.25));
        assert!(std::ptr::eq(
            interned_id("interning_test_id"),
            interned_id("interning_test_id")
        ));
    }
}
