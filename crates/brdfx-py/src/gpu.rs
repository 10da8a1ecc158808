//! The GPU from Python (`brdfx-gpu`): one device per process, Disney `.brdf` files
//! (`brdfx.read_brdf`, evaluated by their own GLSL through naga and wgpu, as the CLI does), and
//! the GPU evaluation of built-in models behind `Model.eval(..., gpu=True)`.

use crate::arrays::{Inputs, float_array, map_elements, to_numpy};
use crate::model::apply_keywords;
use brdfx_core::glam::Vec3;
use brdfx_core::{ParamSpec, ParamValue, ParamValues};
use brdfx_gpu::{BrdfFile as GpuBrdfFile, GpuContext};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The process's GPU device, opened on first use (a `RuntimeError` when there is no adapter).
pub fn context(py: Python<'_>, purpose: &str) -> PyResult<&'static GpuContext> {
    static CONTEXT: OnceLock<Result<GpuContext, String>> = OnceLock::new();
    let opened = py.detach(|| {
        CONTEXT.get_or_init(|| match GpuContext::new() {
            Ok(Some(ctx)) => Ok(ctx),
            Ok(None) => Err(
                "no GPU adapter was found (on Linux install Mesa's software \
                             Vulkan: apt-get install mesa-vulkan-drivers)"
                    .to_string(),
            ),
            Err(e) => Err(e.to_string()),
        })
    });
    opened
        .as_ref()
        .map_err(|e| PyRuntimeError::new_err(format!("{purpose}: {e}")))
}

/// Whether the environment demands a GPU adapter: ``BRDFX_REQUIRE_GPU`` set, non-empty and not
/// ``0``, read by ``brdfx-gpu``'s own rule (`brdfx_gpu::context::gpu_required`) so that the
/// Python tests skip and fail exactly where the Rust ones do.
#[pyfunction]
pub fn gpu_required() -> bool {
    brdfx_gpu::context::gpu_required()
}

/// Direction pairs `(l, v)` in order, and the leading shape they broadcast to.
pub type Pairs = (Vec<(Vec3, Vec3)>, Vec<usize>);

/// The `(l, v)` pairs of two broadcasting `(..., 3)` inputs (finite, else `ValueError`), and
/// the broadcast shape.
pub fn direction_pairs(
    py: Python<'_>,
    l: &Bound<'_, PyAny>,
    v: &Bound<'_, PyAny>,
) -> PyResult<Pairs> {
    let (l, v) = (float_array::<f32>(l, "l")?, float_array::<f32>(v, "v")?);
    let inputs = Inputs::new([(l.as_array(), "l", 3), (v.as_array(), "v", 3)])?;
    let flat = map_elements(py, &inputs, 6, |[l, v], out: &mut [f32]| {
        out[..3].copy_from_slice(l);
        out[3..].copy_from_slice(v);
    })?;
    let pairs = flat
        .chunks_exact(6)
        .map(|e| (Vec3::new(e[0], e[1], e[2]), Vec3::new(e[3], e[4], e[5])))
        .collect();
    Ok((pairs, inputs.shape))
}

/// The values `f` as a float32 `(..., 3)` array of `shape`.
pub fn rgb_array<'py>(
    py: Python<'py>,
    f: Vec<Vec3>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let data = f.into_iter().flat_map(|c| c.to_array()).collect();
    to_numpy(py, data, shape, 3)
}

/// An analytic BRDF in the Disney BRDF Explorer's ``.brdf`` format, read by
/// :func:`brdfx.read_brdf`: its ``::begin parameters`` with their values and its GLSL
/// ``BRDF(L, V, N, X, Y)``, evaluated on the GPU (the shader is translated by naga and run by
/// wgpu, as ``brdfx eval FILE.brdf`` does). Same conventions as :class:`Model`: ``f`` in sr⁻¹
/// without the cosine, zero at or below the horizon.
#[pyclass(frozen, module = "brdfx._native", name = "BrdfFile")]
pub struct BrdfFileModel {
    file: GpuBrdfFile,
    values: ParamValues,
}

/// A parameter value of a file as Python sees it: float, bool or `(r, g, b)`.
fn file_value<'py>(py: Python<'py>, value: ParamValue) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        ParamValue::Float(x) => x.into_pyobject(py)?.into_any(),
        ParamValue::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        ParamValue::Colour(c) => PyTuple::new(py, c)?.into_any(),
        ParamValue::Choice(i) => i.into_pyobject(py)?.into_any(),
    })
}

impl BrdfFileModel {
    fn with_values(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut values = self.values.clone();
        apply_keywords(&mut values, params)?;
        Ok(Self {
            file: self.file.clone(),
            values,
        })
    }

    fn specs(&self) -> &'static [ParamSpec] {
        self.file.param_specs()
    }

    pub fn file(&self) -> &GpuBrdfFile {
        &self.file
    }

    pub fn values(&self) -> &ParamValues {
        &self.values
    }
}

#[pymethods]
impl BrdfFileModel {
    /// A copy with the given parameters changed, checked as ``brdfx eval FILE --set`` checks
    /// them against the file's declared ranges.
    #[pyo3(signature = (**params))]
    fn with_(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        self.with_values(params)
    }

    /// The path the file was read from.
    #[getter]
    fn path(&self) -> &str {
        &self.file.path
    }

    /// The GLSL of the file's ``::begin shader`` block.
    #[getter]
    fn shader(&self) -> &str {
        &self.file.shader
    }

    /// Warnings from reading the file (unknown sections), one string each.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.file.warnings.clone()
    }

    /// Every parameter's current value in file order: floats, bools and ``(r, g, b)``.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (spec, value) in self.specs().iter().zip(self.values.values()) {
            dict.set_item(spec.name, file_value(py, *value)?)?;
        }
        Ok(dict)
    }

    /// ``f(l, v)`` on the GPU for arrays of shape ``(..., 3)`` that broadcast (float32 or
    /// float64 in, float32 ``(..., 3)`` out). The shader is compiled on every call; the device is
    /// opened once per process. Raises ``RuntimeError`` when there is no GPU adapter or the
    /// shader fails, ``ValueError`` for a wrong shape or a non-finite input.
    fn eval<'py>(
        &self,
        py: Python<'py>,
        l: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
        let (pairs, shape) = direction_pairs(py, l, v)?;
        let ctx = context(py, "evaluating a .brdf file")?;
        let f = py
            .detach(|| self.file.evaluate(ctx, &self.values, &pairs))
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        rgb_array(py, f, &shape)
    }

    fn __repr__(&self) -> String {
        format!("brdfx.read_brdf({:?})", self.file.path)
    }
}

/// Reads a Disney BRDF Explorer ``.brdf`` file (an analytic one: parameters and a GLSL
/// shader) as a :class:`BrdfFile`, checking it as ``brdfx eval FILE.brdf`` does. Raises
/// ``OSError`` when it cannot be read and ``ValueError`` (with the file's line) when it is not a
/// valid ``.brdf`` file. Needs no GPU until :meth:`BrdfFile.eval`.
#[pyfunction]
pub fn read_brdf(path: &Bound<'_, PyAny>) -> PyResult<BrdfFileModel> {
    let path: PathBuf = match path.cast::<PyString>() {
        Ok(s) => PathBuf::from(s.to_cow()?.as_ref()),
        Err(_) => path.extract()?,
    };
    let file = GpuBrdfFile::load(&path).map_err(|e| match e {
        brdfx_gpu::GpuError::Io { .. } => PyOSError::new_err(e.to_string()),
        e => PyValueError::new_err(e.to_string()),
    })?;
    let values = file.defaults();
    Ok(BrdfFileModel { file, values })
}
