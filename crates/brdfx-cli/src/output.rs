//! The commands' output: standard output, where a closed pipe ends the program quietly instead
//! of panicking, and files, whose missing folders are made first.

use std::io::Write;
use std::path::Path;

/// Writes one line to standard output; exits with success if the reader has gone away
/// (`brdfx … | head -1`: EPIPE, as Rust ignores SIGPIPE, ends the program with status 0).
pub fn line(text: std::fmt::Arguments<'_>) {
    let mut stdout = std::io::stdout().lock();
    if let Err(e) = writeln!(stdout, "{text}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("brdfx: error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// Makes the folders that `path` is to be written into, if missing (every `-o FILE` of the
/// command line goes through here, so each accepts a path in a new folder).
pub fn create_parent(path: &Path) -> Result<(), String> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display())),
        None => Ok(()),
    }
}

/// Writes `bytes` to `path` atomically ([`brdfx_io::write_atomic`]), its folder made first.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), String> {
    create_parent(path)?;
    brdfx_io::write_atomic(path, bytes).map_err(|e| e.to_string())
}
