//! The crate's one error type.

use brdfx_core::ParamError;
use brdfx_core::models::UnknownModel;
use std::fmt;

/// Everything that can go wrong on the GPU path. Bad input (an unknown model, a bad
/// parameter, a broken `.brdf` file) is reported here, never by a panic.
#[derive(Debug)]
pub enum GpuError {
    /// The id names no built-in model.
    UnknownModel(UnknownModel),
    /// A parameter value was refused by the model.
    Param(ParamError),
    /// A shader of this crate failed in naga (front end, validation or a back end). This is a
    /// bug in brdfx, not in the input.
    Shader { what: String, message: String },
    /// A `.brdf` file could not be read, parsed or compiled.
    BrdfFile(BrdfFileError),
    /// wgpu refused a request (device creation, buffer mapping, polling, an error raised
    /// outside an error scope), on one line.
    Device(String),
    /// The work needs more than a limit of the device allows (see [`crate::context`]): one
    /// line naming the limit, the value asked for and the device's maximum.
    Limit(String),
    /// Reading or writing a file failed: `message` is one line that names the file (through
    /// [`brdfx_io`]'s errors, converted by `From`).
    Io { path: String, message: String },
    /// The scene cannot be rendered (invalid, or asks for what the GPU renderer lacks).
    Render(String),
}

/// A `.brdf` problem with its file and, where known, its 1-based line in that file.
#[derive(Clone, Debug, PartialEq)]
pub struct BrdfFileError {
    pub path: String,
    pub line: Option<usize>,
    pub kind: BrdfErrorKind,
    pub message: String,
}

/// What kind of `.brdf` problem it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BrdfErrorKind {
    /// The first line is not `analytic`.
    Header,
    /// A `::begin`/`::end` line is nested, unmatched or unclosed.
    Section,
    /// A line of the `parameters` block is malformed.
    Parameter,
    /// The shader block is missing or the GLSL does not compile (naga's message).
    Glsl,
    /// A parameter value set by the caller does not fit the file's declaration.
    Value,
}

impl fmt::Display for BrdfFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{}: {}", self.path, line, self.message),
            None => write!(f, "{}: {}", self.path, self.message),
        }
    }
}

impl fmt::Display for GpuError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GpuError::UnknownModel(e) => e.fmt(f),
            GpuError::Param(e) => e.fmt(f),
            GpuError::Shader { what, message } => write!(f, "shader {what}: {message}"),
            GpuError::BrdfFile(e) => e.fmt(f),
            GpuError::Device(message) | GpuError::Limit(message) => write!(f, "GPU: {message}"),
            GpuError::Io { message, .. } => write!(f, "{message}"),
            GpuError::Render(message) => write!(f, "GPU render: {message}"),
        }
    }
}

impl std::error::Error for GpuError {}

impl From<brdfx_io::ReadError> for GpuError {
    fn from(e: brdfx_io::ReadError) -> Self {
        GpuError::Io {
            path: e.path.display().to_string(),
            message: e.to_string(),
        }
    }
}

impl From<brdfx_io::WriteError> for GpuError {
    fn from(e: brdfx_io::WriteError) -> Self {
        GpuError::Io {
            path: e.path.display().to_string(),
            message: e.to_string(),
        }
    }
}

impl From<UnknownModel> for GpuError {
    fn from(e: UnknownModel) -> Self {
        GpuError::UnknownModel(e)
    }
}

impl From<ParamError> for GpuError {
    fn from(e: ParamError) -> Self {
        GpuError::Param(e)
    }
}

impl From<BrdfFileError> for GpuError {
    fn from(e: BrdfFileError) -> Self {
        GpuError::BrdfFile(e)
    }
}

/// The crate's result type.
pub type Result<T, E = GpuError> = std::result::Result<T, E>;
