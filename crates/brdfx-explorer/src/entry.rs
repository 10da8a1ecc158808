//! One BRDF of the explorer's list: where it came from, its parameter values and how it is
//! drawn.

use crate::reflectance::Reflectance;
use brdfx_core::measured::merl::READ_CAP_BYTES;
use brdfx_core::measured::{Interpolation, Measured};
use brdfx_core::{ModelInfo, ParamValue, ParamValues};
use brdfx_gpu::brdf_file::{BrdfFile, MAX_FILE_BYTES};
use std::path::Path;
use std::sync::Arc;

/// Where a BRDF comes from.
#[derive(Clone, Debug)]
pub enum Source {
    /// A model of [`brdfx_core::models::REGISTRY`].
    Builtin(&'static ModelInfo),
    /// A MERL `.binary` file (measured data, trilinear lookup).
    Measured { path: String, model: Arc<Measured> },
    /// A Disney BRDF Explorer `.brdf` file (GLSL, evaluated on the GPU); its evaluation
    /// kernel is compiled once, on first use.
    File {
        path: String,
        file: Arc<BrdfFile>,
        kernel: crate::reflectance::KernelCache,
    },
}

impl Source {
    /// The file a BRDF was read from, if any.
    pub fn path(&self) -> Option<&str> {
        match self {
            Source::Builtin(_) => None,
            Source::Measured { path, .. } | Source::File { path, .. } => Some(path),
        }
    }

    /// What the workspace file and the list call it: a model id or a path.
    pub fn key(&self) -> &str {
        match self {
            Source::Builtin(info) => info.id,
            Source::Measured { path, .. } | Source::File { path, .. } => path,
        }
    }
}

/// The draw colours given to new entries in turn (sRGB).
pub const PALETTE: [[u8; 3]; 8] = [
    [230, 85, 13],
    [49, 130, 189],
    [49, 163, 84],
    [117, 107, 177],
    [222, 45, 38],
    [99, 99, 99],
    [255, 187, 0],
    [23, 190, 207],
];

/// A loaded BRDF with its values and display flags.
#[derive(Clone, Debug)]
pub struct BrdfEntry {
    pub source: Source,
    /// The list's label (the model id or the file name; editable).
    pub label: String,
    pub values: ParamValues,
    /// The curve's draw colour, sRGB.
    pub colour: [u8; 3],
    pub visible: bool,
    /// When any entry is solo, only the solo entries are drawn.
    pub solo: bool,
    /// Plot this channel of this BRDF instead of the global channel.
    pub channel_override: Option<crate::state::Channel>,
    /// The model built from `values`, rebuilt when they change.
    built: Option<(ParamValues, Result<Reflectance, String>)>,
}

impl BrdfEntry {
    fn new(source: Source, label: String, values: ParamValues, colour: [u8; 3]) -> Self {
        Self {
            source,
            label,
            values,
            colour,
            visible: true,
            solo: false,
            channel_override: None,
            built: None,
        }
    }

    /// A built-in model at its defaults.
    pub fn builtin(info: &'static ModelInfo, colour: [u8; 3]) -> Self {
        Self::new(
            Source::Builtin(info),
            info.id.to_string(),
            info.defaults(),
            colour,
        )
    }

    /// A model id, a `.binary` MERL file, a `.brdf` file or a `.bparam` parameter file (see
    /// [`crate::bparam`]), as the command line takes it; files are read through
    /// [`crate::platform::files`] (a file the user supplied by bytes, else the file system).
    pub fn open(what: &str, colour: [u8; 3]) -> Result<Self, String> {
        if what.ends_with(".bparam") {
            crate::bparam::load(what, colour)
        } else if what.ends_with(".binary") {
            Self::measured(what, colour)
        } else if what.ends_with(".brdf") {
            Self::brdf_file(what, colour)
        } else {
            let info = brdfx_core::models::lookup(what).map_err(|e| e.to_string())?;
            Ok(Self::builtin(info, colour))
        }
    }

    fn file_label(path: &str) -> String {
        Path::new(path)
            .file_name()
            .map_or(path.to_string(), |n| n.to_string_lossy().into_owned())
    }

    /// A MERL file, read and validated.
    pub fn measured(path: &str, colour: [u8; 3]) -> Result<Self, String> {
        let bytes = crate::platform::files::read(path, READ_CAP_BYTES, "MERL file")
            .map_err(|e| e.to_string())?;
        let model = Measured::from_bytes(&bytes, Interpolation::Trilinear)
            .map_err(|e| format!("{path}: {e}"))?;
        let values = ParamValues::defaults("measured", &[]);
        Ok(Self::new(
            Source::Measured {
                path: path.to_string(),
                model: Arc::new(model),
            },
            Self::file_label(path),
            values,
            colour,
        ))
    }

    /// A `.brdf` file, parsed (its shader is compiled when first drawn).
    pub fn brdf_file(path: &str, colour: [u8; 3]) -> Result<Self, String> {
        let text = crate::platform::files::read_text(path, MAX_FILE_BYTES, ".brdf file")?;
        let file = BrdfFile::parse(path, &text).map_err(|e| e.to_string())?;
        let values = file.defaults();
        Ok(Self::new(
            Source::File {
                path: path.to_string(),
                file: Arc::new(file),
                kernel: Default::default(),
            },
            Self::file_label(path),
            values,
            colour,
        ))
    }

    /// Reads the entry's file again, keeping the values of the parameters that still exist
    /// (by name) and the display settings. Built-in models have nothing to reload.
    pub fn reload(&mut self) -> Result<(), String> {
        let Some(path) = self.source.path().map(str::to_string) else {
            return Ok(());
        };
        let fresh = Self::open(&path, self.colour)?;
        let mut values = fresh.values.clone();
        for (spec, value) in self.values.specs().iter().zip(self.values.values()) {
            if values.has(spec.name) {
                // A value out of the new range is dropped: the new default stays.
                let _ = values.set(spec.name, *value);
            }
        }
        self.source = fresh.source;
        self.values = values;
        self.built = None;
        Ok(())
    }

    /// Every parameter back to its default.
    pub fn reset(&mut self) {
        for spec in self.values.specs() {
            let _ = self.values.set(spec.name, spec.default);
        }
    }

    /// Sets one parameter (validated: a value outside the declared range is refused).
    pub fn set(&mut self, name: &str, value: ParamValue) -> Result<(), String> {
        self.values.set(name, value).map_err(|e| e.to_string())
    }

    /// The model for the current values (built once per change of values); an error text
    /// when it cannot be built (e.g. a `.brdf` shader that does not compile).
    pub fn reflectance(&mut self, gpu: &crate::gpu::SharedGpu) -> Result<Reflectance, String> {
        let stale = self
            .built
            .as_ref()
            .is_none_or(|(values, _)| values != &self.values);
        if stale {
            let built = Reflectance::build(&self.source, &self.values, gpu);
            if gpu.starting() {
                // A browser's GPU is on its way: build again in a later frame.
                return built;
            }
            self.built = Some((self.values.clone(), built));
        }
        self.built
            .as_ref()
            .map(|(_, r)| r.clone())
            .expect("built above")
    }
}
