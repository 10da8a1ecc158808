//! The one error type of the crate: what failed, and on which file.

use std::fmt;
use std::path::PathBuf;

/// An output file could not be written or a figure could not be drawn.
#[derive(Debug)]
pub enum PaperError {
    /// Creating the output directory or writing a file failed.
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// plotters failed to draw or encode a figure (e.g. no font found for the bitmap backend).
    Plot { path: PathBuf, message: String },
    /// `summary.json` could not be serialised.
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
}

impl PaperError {
    /// Wraps an I/O error with the path it concerns.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    /// Wraps a plotting error (any `Display`) with the figure's path.
    pub fn plot(path: impl Into<PathBuf>, error: impl fmt::Display) -> Self {
        Self::Plot {
            path: path.into(),
            message: error.to_string(),
        }
    }
}

/// Writes `bytes` to `path` atomically ([`brdfx_io::write_atomic`]): a failed write leaves an
/// existing file as it was.
pub fn write_file(path: &std::path::Path, bytes: &[u8]) -> Result<(), PaperError> {
    brdfx_io::write_atomic(path, bytes).map_err(|e| PaperError::io(path, e.source))
}

impl fmt::Display for PaperError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Plot { path, message } => {
                write!(f, "{}: cannot draw the figure: {message}", path.display())
            }
            Self::Json { path, source } => write!(f, "{}: {source}", path.display()),
        }
    }
}

impl std::error::Error for PaperError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            Self::Json { source, .. } => Some(source),
            Self::Plot { .. } => None,
        }
    }
}
