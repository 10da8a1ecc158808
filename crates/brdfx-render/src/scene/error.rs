//! Why a scene was refused.

use crate::mesh::MeshError;
use crate::obj::ObjError;
use brdfx_core::ParamError;
use std::fmt;
use std::path::PathBuf;

/// Where in a scene's text something is: the file (when there is one) and a 1-based line
/// and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextPosition {
    pub file: Option<PathBuf>,
    pub line: usize,
    pub column: usize,
}

impl fmt::Display for TextPosition {
    /// `scene.toml:3:12`, or `scene, line 3, column 12` for text without a file.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(path) => write!(f, "{}:{}:{}", path.display(), self.line, self.column),
            None => write!(f, "scene, line {}, column {}", self.line, self.column),
        }
    }
}

/// Why a scene was refused.
#[derive(Debug)]
pub enum SceneError {
    /// The file could not be read (missing, too large, not a file, not text).
    Read(brdfx_io::ReadError),
    /// The text is not valid TOML or has unknown keys or wrong types; `at` is where, when
    /// the TOML reader knows.
    Toml {
        at: Option<TextPosition>,
        message: String,
    },
    /// Another error, found in the scene file `path`.
    InFile {
        path: PathBuf,
        error: Box<SceneError>,
    },
    /// A value is out of range; `field` is its TOML path.
    Invalid {
        field: String,
        reason: String,
    },
    /// The model id is not in the registry.
    UnknownModel(brdfx_core::models::UnknownModel),
    /// A parameter was refused by the model.
    Param(String, ParamError),
    Obj(ObjError),
    Mesh(MeshError),
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Read(e) => write!(f, "{e}"),
            SceneError::Toml {
                at: Some(at),
                message,
            } => write!(f, "{at}: {message}"),
            SceneError::Toml { at: None, message } => write!(f, "scene file: {message}"),
            SceneError::InFile { path, error } => {
                // The inner message starts with `scene: `; the file takes its place.
                let inner = error.to_string();
                let inner = inner.strip_prefix("scene: ").unwrap_or(&inner);
                write!(f, "scene '{}': {inner}", path.display())
            }
            SceneError::Invalid { field, reason } => write!(f, "scene: {field}: {reason}"),
            SceneError::UnknownModel(e) => write!(f, "scene: {e}"),
            SceneError::Param(model, e) => write!(f, "scene: model '{model}': {e}"),
            SceneError::Obj(e) => write!(f, "scene: {e}"),
            SceneError::Mesh(e) => write!(f, "scene: mesh: {e}"),
        }
    }
}

impl std::error::Error for SceneError {}

pub(super) fn invalid(field: &str, reason: impl Into<String>) -> SceneError {
    SceneError::Invalid {
        field: field.to_string(),
        reason: reason.into(),
    }
}
