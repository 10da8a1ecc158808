//! The files the explorer reads: first those the user supplied as bytes (a browser's file
//! picker or a file dropped on the page, which have a name but no path), then, on the
//! desktop, the file system.
//!
//! A supplied file is found by the exact name it was supplied under, or by its file name
//! alone, so that a `.bparam` or a workspace naming `/home/me/brdfs/base.brdf` finds the
//! `base.brdf` a browser supplied. Reads obey the same caps and text checks as
//! [`brdfx_io::read_capped`] and [`brdfx_io::read_text_capped`], and fail the same way.
//! The store lives for the process (a page's lifetime on the web): files are kept once
//! supplied, a second file of the same name replaces the first.

use brdfx_io::{ReadError, ReadProblem};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};

/// The supplied files, by name.
static SUPPLIED: Mutex<BTreeMap<String, Arc<[u8]>>> = Mutex::new(BTreeMap::new());

/// Keeps `bytes` as the file `name` (replacing a file supplied under the same name).
pub fn supply(name: &str, bytes: Vec<u8>) {
    let mut files = SUPPLIED.lock().unwrap_or_else(PoisonError::into_inner);
    files.insert(name.to_string(), Arc::from(bytes));
}

/// The names of the files supplied so far, sorted.
pub fn supplied_names() -> Vec<String> {
    let files = SUPPLIED.lock().unwrap_or_else(PoisonError::into_inner);
    files.keys().cloned().collect()
}

/// The last component of a path written with `/` or `\` (a workspace made on Windows names
/// its files with backslashes).
pub fn file_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

/// The supplied file that `path` names, and the name it was supplied under.
fn supplied(path: &str) -> Option<(String, Arc<[u8]>)> {
    let files = SUPPLIED.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(bytes) = files.get(path) {
        return Some((path.to_string(), Arc::clone(bytes)));
    }
    let wanted = file_name(path);
    files
        .iter()
        .find(|(name, _)| file_name(name) == wanted)
        .map(|(name, bytes)| (name.clone(), Arc::clone(bytes)))
}

/// The supplied file that `path` names, its bytes shared (an OBJ mesh the renderers read).
pub fn supplied_file(path: &str) -> Option<brdfx_render::SuppliedFile> {
    supplied(path).map(|(name, bytes)| brdfx_render::SuppliedFile { name, bytes })
}

/// Whether `path` names a supplied file.
pub fn is_supplied(path: &str) -> bool {
    supplied(path).is_some()
}

/// The whole file `path`, at most `max_bytes`; `what` names its role in errors.
pub fn read(path: &str, max_bytes: u64, what: &'static str) -> Result<Vec<u8>, ReadError> {
    match supplied(path) {
        Some((_, bytes)) if bytes.len() as u64 > max_bytes => Err(ReadError {
            path: PathBuf::from(path),
            what,
            problem: ReadProblem::TooLarge { max_bytes },
        }),
        Some((_, bytes)) => Ok(bytes.to_vec()),
        None => super::imp::read_file(Path::new(path), max_bytes, what),
    }
}

/// The file `path` as text (see [`read`] and [`brdfx_io::read::text_from_bytes`]).
pub fn read_text(path: &str, max_bytes: u64, what: &'static str) -> Result<String, String> {
    let bytes = read(path, max_bytes, what).map_err(|e| e.to_string())?;
    brdfx_io::read::text_from_bytes(bytes).map_err(|problem| {
        ReadError {
            path: PathBuf::from(path),
            what,
            problem,
        }
        .to_string()
    })
}

/// What identifies the file `path` when files name one another (a `.bparam` chain): the
/// name it was supplied under, or its canonical path.
pub fn identity(path: &str) -> Result<PathBuf, String> {
    match supplied(path) {
        Some((name, _)) => Ok(PathBuf::from(format!("supplied:{name}"))),
        None => std::fs::canonicalize(path).map_err(|e| format!("{path}: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_supplied_file_is_found_by_its_name_or_its_file_name() {
        supply("files-test/base.brdf", b"analytic\n".to_vec());
        assert_eq!(
            read("files-test/base.brdf", 100, "test").unwrap(),
            b"analytic\n"
        );
        assert_eq!(
            read("/elsewhere/base.brdf", 100, "test").unwrap(),
            b"analytic\n"
        );
        assert_eq!(
            read("C:\\brdfs\\base.brdf", 100, "test").unwrap(),
            b"analytic\n"
        );
        assert!(is_supplied("base.brdf"));
        assert!(supplied_names().contains(&"files-test/base.brdf".to_string()));
        assert_eq!(
            identity("x/base.brdf").unwrap(),
            PathBuf::from("supplied:files-test/base.brdf")
        );
    }

    #[test]
    fn a_supplied_file_obeys_the_caps_and_text_checks() {
        supply("files-test-large.bin", vec![7; 101]);
        let error = read("files-test-large.bin", 100, "MERL file").unwrap_err();
        assert_eq!(
            error.to_string(),
            "cannot read MERL file 'files-test-large.bin': it is larger than 100 bytes"
        );
        supply("files-test-binary.bparam", b"bparam x\n\0\0".to_vec());
        let error = read_text("files-test-binary.bparam", 100, ".bparam file").unwrap_err();
        assert!(error.contains("line 2 is not UTF-8 text"), "{error}");
        supply(
            "files-test-text.toml",
            "\u{feff}a = 1\n".as_bytes().to_vec(),
        );
        assert_eq!(
            read_text("files-test-text.toml", 100, "workspace").unwrap(),
            "a = 1\n"
        );
    }

    #[test]
    fn a_later_file_of_the_same_name_replaces_the_first() {
        supply("files-test-twice.txt", b"first".to_vec());
        supply("files-test-twice.txt", b"second".to_vec());
        assert_eq!(
            read("files-test-twice.txt", 100, "test").unwrap(),
            b"second"
        );
    }

    #[test]
    fn a_missing_file_is_an_error_that_names_it() {
        let error = read("files-test/never-supplied.binary", 100, "MERL file").unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("cannot read MERL file 'files-test/never-supplied.binary': "),
            "{error}"
        );
        assert!(identity("files-test/never-supplied.binary").is_err());
    }
}
