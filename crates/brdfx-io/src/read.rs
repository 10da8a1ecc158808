//! Size-capped reads, and the checks that make a text file's failure one clear line.
//!
//! Every reader of the project takes its input through [`read_capped`] or
//! [`read_text_capped`], with its own cap:
//!
//! * a path that is not a regular file or a pipe (a directory, `/dev/zero`, a socket) is refused
//!   before anything is read; a pipe (`<(command)`) is read up to the cap;
//! * a file larger than the cap is refused, by its size where the system knows it (nothing is
//!   read), else after `max_bytes + 1` bytes;
//! * [`read_text_capped`] refuses a binary file (a NUL byte, or bytes that are not UTF-8), naming
//!   the line and, for common formats (PNG, JPEG, EXR, …), what the file looks like; it drops a
//!   leading UTF-8 byte-order mark, which editors on Windows write and text parsers reject.

use std::fmt;
use std::fs::File;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Why a file could not be read, with the file and what it was meant to be.
#[derive(Debug)]
pub struct ReadError {
    pub path: PathBuf,
    /// What the caller wanted the file as (`"scene"`, `"OBJ"`, `".brdf file"`).
    pub what: &'static str,
    pub problem: ReadProblem,
}

/// What was wrong with the file.
#[derive(Debug)]
pub enum ReadProblem {
    /// The system refused (missing file, no permission, a read error).
    Io(std::io::Error),
    /// The path is a directory, a device or a socket, not a file.
    NotAFile(&'static str),
    /// The file is larger than the reader accepts.
    TooLarge { max_bytes: u64 },
    /// The file holds binary data; `looks_like` names a recognised format.
    Binary {
        line: usize,
        looks_like: Option<&'static str>,
    },
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot read {} '{}': ", self.what, self.path.display())?;
        match &self.problem {
            ReadProblem::Io(e) => write!(f, "{e}"),
            ReadProblem::NotAFile(kind) => write!(f, "it is {kind}, not a file"),
            ReadProblem::TooLarge { max_bytes } => {
                write!(f, "it is larger than {}", human_bytes(*max_bytes))
            }
            ReadProblem::Binary { line, looks_like } => {
                write!(f, "line {line} is not UTF-8 text")?;
                match looks_like {
                    Some(format) => write!(f, " (the file looks like {format})"),
                    None => write!(f, " (a binary file?)"),
                }
            }
        }
    }
}

impl std::error::Error for ReadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match &self.problem {
            ReadProblem::Io(e) => Some(e),
            _ => None,
        }
    }
}

/// `1048576` as `1 MiB`: the cap in an error message.
fn human_bytes(bytes: u64) -> String {
    const UNITS: [&str; 4] = ["bytes", "KiB", "MiB", "GiB"];
    let mut value = bytes;
    let mut unit = 0;
    while unit + 1 < UNITS.len() && value >= 1024 && value.is_multiple_of(1024) {
        value /= 1024;
        unit += 1;
    }
    format!("{value} {}", UNITS[unit])
}

/// What kind of non-file `metadata` describes, or `None` for a regular file or a pipe.
fn non_file_kind(metadata: &std::fs::Metadata) -> Option<&'static str> {
    let kind = metadata.file_type();
    if kind.is_file() {
        return None;
    }
    if kind.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return None;
        }
        if kind.is_char_device() || kind.is_block_device() {
            return Some("a device");
        }
        if kind.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

/// The whole file at `path`, refused if it is larger than `max_bytes` or not a file (see the
/// module documentation). `what` names the file's role in the error.
pub fn read_capped(path: &Path, max_bytes: u64, what: &'static str) -> Result<Vec<u8>, ReadError> {
    let fail = |problem| ReadError {
        path: path.to_path_buf(),
        what,
        problem,
    };
    let file = File::open(path).map_err(|e| fail(ReadProblem::Io(e)))?;
    let metadata = file.metadata().map_err(|e| fail(ReadProblem::Io(e)))?;
    if let Some(kind) = non_file_kind(&metadata) {
        return Err(fail(ReadProblem::NotAFile(kind)));
    }
    if metadata.is_file() && metadata.len() > max_bytes {
        return Err(fail(ReadProblem::TooLarge { max_bytes }));
    }
    let mut bytes = Vec::new();
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| fail(ReadProblem::Io(e)))?;
    if bytes.len() as u64 > max_bytes {
        return Err(fail(ReadProblem::TooLarge { max_bytes }));
    }
    Ok(bytes)
}

/// The UTF-8 byte-order mark.
const BOM: &str = "\u{feff}";

/// Binary formats a user may pass by mistake, by their first bytes.
const SIGNATURES: [(&[u8], &str); 9] = [
    (b"\x89PNG", "a PNG image"),
    (b"\xff\xd8\xff", "a JPEG image"),
    (b"v/1\x01", "an OpenEXR image"),
    (b"GIF8", "a GIF image"),
    (b"%PDF", "a PDF document"),
    (b"\x1f\x8b", "a gzip archive"),
    (b"PK\x03\x04", "a zip archive"),
    (b"\x7fELF", "an executable"),
    (b"\x03\x02\x23\x07", "a SPIR-V module"),
];

/// The recognised binary format `bytes` starts with, if any.
fn signature(bytes: &[u8]) -> Option<&'static str> {
    SIGNATURES
        .iter()
        .find(|(magic, _)| bytes.starts_with(magic))
        .map(|&(_, name)| name)
}

/// `bytes` as text: refused at the first NUL byte or invalid UTF-8 sequence (reporting its
/// 1-based line); a leading byte-order mark is dropped.
pub fn text_from_bytes(bytes: Vec<u8>) -> Result<String, ReadProblem> {
    let valid_up_to = match std::str::from_utf8(&bytes) {
        Ok(_) => bytes.len(),
        Err(e) => e.valid_up_to(),
    };
    let first_bad = bytes[..valid_up_to]
        .iter()
        .position(|&b| b == 0)
        .unwrap_or(valid_up_to);
    if first_bad < bytes.len() {
        return Err(ReadProblem::Binary {
            line: 1 + bytes[..first_bad].iter().filter(|&&b| b == b'\n').count(),
            looks_like: signature(&bytes),
        });
    }
    let text = String::from_utf8(bytes).expect("checked to be UTF-8 above");
    Ok(match text.strip_prefix(BOM) {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// The file at `path` as UTF-8 text, capped as [`read_capped`] caps it (see the module
/// documentation for the text checks).
pub fn read_text_capped(
    path: &Path,
    max_bytes: u64,
    what: &'static str,
) -> Result<String, ReadError> {
    let bytes = read_capped(path, max_bytes, what)?;
    text_from_bytes(bytes).map_err(|problem| ReadError {
        path: path.to_path_buf(),
        what,
        problem,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_file(name: &str, bytes: &[u8]) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(name), bytes).unwrap();
        dir
    }

    #[test]
    fn reads_within_the_cap() {
        let dir = temp_file("a.txt", b"hello\n");
        let path = dir.path().join("a.txt");
        assert_eq!(read_capped(&path, 6, "test").unwrap(), b"hello\n");
        assert_eq!(read_text_capped(&path, 100, "test").unwrap(), "hello\n");
    }

    #[test]
    fn refuses_a_file_over_the_cap() {
        let dir = temp_file("a.txt", b"hello\n");
        let err = read_capped(&dir.path().join("a.txt"), 5, "scene").unwrap_err();
        let message = err.to_string();
        assert!(matches!(
            err.problem,
            ReadProblem::TooLarge { max_bytes: 5 }
        ));
        assert!(
            message.contains("scene") && message.contains("a.txt"),
            "{message}"
        );
        assert!(message.contains("5 bytes"), "{message}");
    }

    #[cfg(unix)]
    #[test]
    fn refuses_devices_and_directories_without_reading_them() {
        let err = read_capped(Path::new("/dev/zero"), 1 << 20, "OBJ").unwrap_err();
        assert_eq!(
            err.to_string(),
            "cannot read OBJ '/dev/zero': it is a device, not a file"
        );
        let dir = tempfile::tempdir().unwrap();
        let err = read_capped(dir.path(), 1 << 20, "scene").unwrap_err();
        assert!(err.to_string().contains("a directory"), "{err}");
    }

    #[test]
    fn missing_files_name_the_path() {
        let err = read_capped(Path::new("/nonexistent/x.toml"), 10, "scene").unwrap_err();
        assert!(
            err.to_string()
                .starts_with("cannot read scene '/nonexistent/x.toml': ")
        );
    }

    #[test]
    fn binary_files_are_named() {
        let dir = temp_file("img.obj", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR");
        let err = read_text_capped(&dir.path().join("img.obj"), 1000, "OBJ").unwrap_err();
        assert!(
            err.to_string()
                .contains("line 1 is not UTF-8 text (the file looks like a PNG image)"),
            "{err}"
        );
        let dir = temp_file("x.obj", b"v 0 0 0\nv 1 \xff 0\n");
        let err = read_text_capped(&dir.path().join("x.obj"), 1000, "OBJ").unwrap_err();
        assert!(
            err.to_string()
                .ends_with("line 2 is not UTF-8 text (a binary file?)"),
            "{err}"
        );
    }

    #[test]
    fn a_byte_order_mark_is_dropped() {
        let dir = temp_file("s.toml", "\u{feff}[camera]\n".as_bytes());
        let text = read_text_capped(&dir.path().join("s.toml"), 1000, "scene").unwrap();
        assert_eq!(text, "[camera]\n");
    }

    #[test]
    fn caps_are_written_in_binary_units() {
        assert_eq!(human_bytes(64 << 20), "64 MiB");
        assert_eq!(human_bytes(1 << 30), "1 GiB");
        assert_eq!(human_bytes(1000), "1000 bytes");
    }
}
