//! `brdfx.Model` and `brdfx.models()`: the registry of `brdfx-core`, configured by keyword as
//! the CLI's `--set` is, or a measured MERL table ([`crate::measured`]), evaluated, sampled and
//! integrated over NumPy arrays.

use crate::arrays::{
    Inputs, Split, broadcast_shape, columns, float_array, map_elements, map_elements_split,
    to_numpy,
};
use crate::gpu::{context, direction_pairs, rgb_array};
use crate::strided::{ChunkColumns, FloatArray, Output, map_rows_or_chunks};
use brdfx_core::albedo::{AlbedoStrategy, estimate_albedo};
use brdfx_core::columns::{PairColumns, RgbColumns, write_triples};
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::measured::Measured;
use brdfx_core::models::{REGISTRY, lookup};
use brdfx_core::sampling::columns::{DrawColumns, DrawRows, SampleColumns, SampleRows};
use brdfx_core::{Brdf, ModelInfo, ParamKind, ParamSpec, ParamValue, ParamValues};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyString, PyTuple};
use std::path::Path;

/// A reflectance model with validated parameters.
///
/// ``Model(id, **params)`` builds the model ``id`` (see :func:`brdfx.models`) with every
/// parameter at its default except those given by keyword. Keywords are checked exactly as
/// ``brdfx eval --set NAME=VALUE`` checks them and a refused one raises ``ValueError`` with the
/// CLI's message. Values: floats as numbers, colours as ``(r, g, b)`` or one grey number,
/// bools as ``True``/``False``, choices by name (``join="chebyshev"``).
///
/// Conventions (all methods): local frame with the normal ``+Z``, tangent ``+X``, bitangent
/// ``+Y``; ``l`` points to the light and ``v`` to the viewer, both away from the surface; ``f`` is
/// linear RGB in sr⁻¹ **without** the cosine factor; zero at or below the horizon and for zero
/// vectors (directions need not be unit: they are normalised).
///
/// :func:`brdfx.read_merl` gives a ``Model`` of a measured table: it evaluates, samples and
/// integrates as the others do, has no parameters, and serves as the data of :func:`brdfx.fit`.
#[pyclass(frozen, module = "brdfx._native")]
pub struct Model {
    origin: Origin,
    brdf: Box<dyn Brdf>,
}

/// Where a [`Model`] comes from.
pub enum Origin {
    /// A built-in model with its parameter values.
    Registry {
        info: &'static ModelInfo,
        values: ParamValues,
    },
    /// A MERL table read from `path`.
    Measured { path: String, data: Measured },
}

/// The text `--set` would take for a Python value: bools as `true`/`false`, numbers as Python
/// prints them, sequences joined by commas, strings as they are.
fn assignment_text(name: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(b) = value.extract::<bool>() {
        return Ok(b.to_string());
    }
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(s.to_cow()?.into_owned());
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(number_text(x));
    }
    if let Ok(items) = value.extract::<Vec<f64>>() {
        return Ok(items
            .into_iter()
            .map(number_text)
            .collect::<Vec<_>>()
            .join(","));
    }
    Err(PyTypeError::new_err(format!(
        "parameter '{name}': cannot read a {} (give a number, (r, g, b), a bool or an option name)",
        value.get_type().name()?
    )))
}

/// Applies Python keywords to `values` as the CLI applies `--set NAME=VALUE` (same checks, same
/// messages, as `ValueError`).
pub fn apply_keywords(
    values: &mut ParamValues,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    let Some(params) = params else {
        return Ok(());
    };
    let mut assignments = Vec::with_capacity(params.len());
    for (name, value) in params.iter() {
        let name: String = name.extract()?;
        assignments.push(format!("{name}={}", assignment_text(&name, &value)?));
    }
    values
        .apply_assignments(&assignments)
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// `x` as text that parses back to the same `f32` as the CLI would read it.
fn number_text(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else {
        x.to_string()
    }
}

/// A parameter value as Python sees it: float, bool, `(r, g, b)` or the option's name.
fn value_to_py<'py>(
    py: Python<'py>,
    spec: &ParamSpec,
    value: ParamValue,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(match (spec.kind, value) {
        (_, ParamValue::Float(x)) => x.into_pyobject(py)?.into_any(),
        (_, ParamValue::Bool(b)) => b.into_pyobject(py)?.to_owned().into_any(),
        (_, ParamValue::Colour(c)) => PyTuple::new(py, c)?.into_any(),
        (ParamKind::Choice { options }, ParamValue::Choice(i)) => {
            options[i].into_pyobject(py)?.into_any()
        }
        (_, ParamValue::Choice(i)) => i.into_pyobject(py)?.into_any(),
    })
}

impl Model {
    /// A model of measured data read from `path`.
    pub fn measured(path: String, data: Measured) -> Self {
        let brdf = Box::new(data.clone());
        Self {
            origin: Origin::Measured { path, data },
            brdf,
        }
    }

    pub fn origin(&self) -> &Origin {
        &self.origin
    }

    pub fn brdf(&self) -> &dyn Brdf {
        &*self.brdf
    }

    /// An owned copy of the model (for a renderer's material).
    pub fn boxed_brdf(&self) -> Box<dyn Brdf> {
        match &self.origin {
            Origin::Registry { info, values } => info
                .instantiate(values)
                .expect("the values were validated when the model was built"),
            Origin::Measured { data, .. } => Box::new(data.clone()),
        }
    }

    /// The registry entry and values, or a `ValueError` saying that `what` needs them.
    pub fn registry(&self, what: &str) -> PyResult<(&'static ModelInfo, &ParamValues)> {
        match &self.origin {
            Origin::Registry { info, values } => Ok((info, values)),
            Origin::Measured { path, .. } => Err(PyValueError::new_err(format!(
                "{what} needs a built-in model, and {path} is measured data (it has no parameters)"
            ))),
        }
    }

    /// A built-in model with `values` (already validated).
    pub fn from_values(info: &'static ModelInfo, values: ParamValues) -> PyResult<Self> {
        Self::build(info, values, None)
    }

    fn build(
        info: &'static ModelInfo,
        mut values: ParamValues,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        apply_keywords(&mut values, params)?;
        let brdf = info
            .instantiate(&values)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(Self {
            origin: Origin::Registry { info, values },
            brdf,
        })
    }
}

/// A chunk's pairs and values for [`Model::eval`], reused chunk after chunk.
#[derive(Default)]
struct EvalColumns {
    pairs: PairColumns,
    f: RgbColumns,
}

impl ChunkColumns<3, 3> for EvalColumns {
    fn inputs(&mut self) -> (&mut [Vec<f32>; 3], &mut [Vec<f32>; 3]) {
        (&mut self.pairs.l, &mut self.pairs.v)
    }
}

/// A chunk's pairs and densities for [`Model::pdf`], reused chunk after chunk.
#[derive(Default)]
struct PdfColumns {
    pairs: PairColumns,
    pdf: Vec<f32>,
}

impl ChunkColumns<3, 3> for PdfColumns {
    fn inputs(&mut self) -> (&mut [Vec<f32>; 3], &mut [Vec<f32>; 3]) {
        (&mut self.pairs.v, &mut self.pairs.l)
    }
}

/// A chunk's draws and samples for [`Model::sample`], reused chunk after chunk.
#[derive(Default)]
struct SampleScratch {
    draws: DrawColumns,
    samples: SampleColumns,
}

impl ChunkColumns<3, 2> for SampleScratch {
    fn inputs(&mut self) -> (&mut [Vec<f32>; 3], &mut [Vec<f32>; 2]) {
        (&mut self.draws.v, &mut self.draws.u)
    }
}

/// What [`Model::sample`] returns: `(l, pdf, weight)`.
type SampleArrays<'py> = (
    Bound<'py, PyArrayDyn<f32>>,
    Bound<'py, PyArrayDyn<f32>>,
    Bound<'py, PyArrayDyn<f32>>,
);

/// What [`Model::albedo`] returns: `(albedo, stderr)`.
type AlbedoArrays<'py> = (Bound<'py, PyArrayDyn<f32>>, Bound<'py, PyArrayDyn<f32>>);

#[pymethods]
impl Model {
    #[new]
    #[pyo3(signature = (id, **params))]
    fn new(id: &str, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let info = lookup(id).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Self::build(info, info.defaults(), params)
    }

    /// A copy with the given parameters changed (validated as in the constructor).
    #[pyo3(signature = (**params))]
    /// Raises ``ValueError`` for measured data, which has no parameters.
    fn with_(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let (info, values) = self.registry("with_")?;
        Self::build(info, values.clone(), params)
    }

    /// The model's id, e.g. ``"f416"``; ``"merl"`` for measured data.
    #[getter]
    fn id(&self) -> &'static str {
        match &self.origin {
            Origin::Registry { info, .. } => info.id,
            Origin::Measured { .. } => "merl",
        }
    }

    /// The model's display name; the file name without ``.binary`` for measured data.
    #[getter]
    fn name(&self) -> String {
        match &self.origin {
            Origin::Registry { info, .. } => info.name.to_string(),
            Origin::Measured { path, .. } => Path::new(path)
                .file_stem()
                .map_or(path.clone(), |s| s.to_string_lossy().into_owned()),
        }
    }

    /// The formula in one line and where it comes from; the file for measured data.
    #[getter]
    fn source(&self) -> String {
        match &self.origin {
            Origin::Registry { info, .. } => info.source.to_string(),
            Origin::Measured { path, data } => format!(
                "MERL table {path} ({:?} interpolation, Matusik et al. 2003)",
                data.interpolation()
            ),
        }
    }

    /// Every parameter's current value, in declaration order: ``{name: value}`` with floats,
    /// bools, ``(r, g, b)`` tuples and option names; empty for measured data.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        if let Origin::Registry { values, .. } = &self.origin {
            for (spec, value) in values.specs().iter().zip(values.values()) {
                dict.set_item(spec.name, value_to_py(py, spec, *value)?)?;
            }
        }
        Ok(dict)
    }

    /// ``f(l, v)`` for arrays of shape ``(..., 3)`` that broadcast against each other
    /// (float32 or float64, any strides, read in place; computed in float32). Returns float32 of
    /// shape ``(..., 3)``: linear RGB in sr⁻¹, no cosine factor, evaluated by the vectorised
    /// ``Brdf::f_triples`` on rows that lie one after another (C-contiguous arrays; float64
    /// converted a chunk at a time) and by ``Brdf::f_columns`` on the rows gathered otherwise
    /// (both ``f``'s values, bit for bit). With
    /// ``out=`` (a float32 array of the result's shape) the result is written into it and
    /// ``out`` is returned. Large arrays are evaluated in parallel with the GIL released.
    /// Raises ``ValueError`` for a wrong shape or a NaN/infinite component.
    /// With ``gpu=True`` the model's WGSL runs on the GPU instead (``brdfx eval --gpu``;
    /// ``RuntimeError`` without an adapter; built-in models only; no ``out=``).
    #[pyo3(signature = (l, v, *, out = None, gpu = false))]
    fn eval<'py>(
        &self,
        py: Python<'py>,
        l: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        out: Option<&Bound<'py, PyAny>>,
        gpu: bool,
    ) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
        if gpu {
            if out.is_some() {
                return Err(PyValueError::new_err("eval(gpu=True) takes no out="));
            }
            let (info, values) = self.registry("eval(gpu=True)")?;
            let (pairs, shape) = direction_pairs(py, l, v)?;
            let ctx = context(py, "eval(gpu=True)")?;
            let f = py
                .detach(|| brdfx_gpu::evaluate_builtin(ctx, info.id, values, &pairs))
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
            return rgb_array(py, f, &shape);
        }
        let (l, v) = (FloatArray::extract(l, "l")?, FloatArray::extract(v, "v")?);
        let shape = broadcast_shape(&[("l", l.leading("l", 3)?), ("v", v.leading("v", 3)?)])?;
        let (l, v) = (l.rows::<3>("l", &shape)?, v.rows::<3>("v", &shape)?);
        let output = Output::new(py, out, &shape, 3)?;
        let brdf = &*self.brdf;
        output.write(|f| {
            map_rows_or_chunks(
                py,
                (&l, &v),
                &shape,
                [(f, 3)],
                (
                    || (),
                    |(), l, v, [f]| brdf.f_triples(l, v, f.as_chunks_mut().0),
                ),
                (EvalColumns::default, |s, [f]| {
                    s.f.resize(s.pairs.len());
                    brdf.f_columns(&s.pairs, &mut s.f);
                    s.f.write_rgb(f);
                }),
            )
        })?;
        output.finish()
    }

    /// ``f`` for directions given by polar angle ``theta`` (from the normal) and azimuth
    /// ``phi`` (from the tangent ``+X``), in radians, or in degrees with ``degrees=True`` (then
    /// converted exactly as ``brdfx eval --light θ,φ --view θ,φ`` converts them). The four
    /// arrays broadcast; returns float32 of shape ``(..., 3)``.
    #[pyo3(signature = (theta_l, phi_l, theta_v, phi_v, *, degrees = false))]
    fn eval_angles<'py>(
        &self,
        py: Python<'py>,
        theta_l: &Bound<'py, PyAny>,
        phi_l: &Bound<'py, PyAny>,
        theta_v: &Bound<'py, PyAny>,
        phi_v: &Bound<'py, PyAny>,
        degrees: bool,
    ) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
        let arrays = [
            float_array::<f32>(theta_l, "theta_l")?,
            float_array::<f32>(phi_l, "phi_l")?,
            float_array::<f32>(theta_v, "theta_v")?,
            float_array::<f32>(phi_v, "phi_v")?,
        ];
        let names = ["theta_l", "phi_l", "theta_v", "phi_v"];
        let inputs = Inputs::new(std::array::from_fn(|i| (arrays[i].as_array(), names[i], 0)))?;
        let brdf = &*self.brdf;
        let radians = |x: f32| if degrees { x.to_radians() } else { x };
        let out = map_elements(py, &inputs, 3, |[tl, pl, tv, pv], out: &mut [f32]| {
            let l = direction_from_spherical(radians(tl[0]), radians(pl[0]));
            let v = direction_from_spherical(radians(tv[0]), radians(pv[0]));
            out.copy_from_slice(&brdf.f(l, v).to_array());
        })?;
        to_numpy(py, out, &inputs.shape, 3)
    }

    /// Draws directions ``l`` for ``v`` (shape ``(..., 3)``) from the model's sampling
    /// distribution, with ``u`` (shape ``(..., 2)``, in ``[0, 1]``; values outside are clamped)
    /// the random numbers; both float32 or float64, any strides, read in place, broadcasting.
    /// Returns ``(l, pdf, weight)``: ``l`` float32 ``(..., 3)``, ``pdf`` float32 ``(...)`` per
    /// unit solid angle (sr⁻¹), ``weight = f · cos θ_l / pdf`` float32 ``(..., 3)``. Where no
    /// direction is drawn (``v`` below the horizon, a draw that carries no weight) all three
    /// are zero. Each model's sampler is its best known strategy where one is implemented,
    /// cosine-weighted hemisphere sampling otherwise, run over many draws at once by the
    /// vectorised ``Brdf::sample_rows`` on rows that lie one after another (both arrays
    /// C-contiguous) and by ``Brdf::sample_columns`` on the rows gathered otherwise (the
    /// same samples bit for bit; ``Brdf::sample``'s within float rounding).
    fn sample<'py>(
        &self,
        py: Python<'py>,
        v: &Bound<'py, PyAny>,
        u: &Bound<'py, PyAny>,
    ) -> PyResult<SampleArrays<'py>> {
        let (v, u) = (FloatArray::extract(v, "v")?, FloatArray::extract(u, "u")?);
        let shape = broadcast_shape(&[("v", v.leading("v", 3)?), ("u", u.leading("u", 2)?)])?;
        let (v, u) = (v.rows::<3>("v", &shape)?, u.rows::<2>("u", &shape)?);
        let outputs = [
            Output::new(py, None, &shape, 3)?,
            Output::new(py, None, &shape, 0)?,
            Output::new(py, None, &shape, 3)?,
        ];
        let brdf = &*self.brdf;
        outputs[0].write(|l| {
            outputs[1].write(|pdf| {
                outputs[2].write(|weight| {
                    map_rows_or_chunks(
                        py,
                        (&v, &u),
                        &shape,
                        [(l, 3), (pdf, 0), (weight, 3)],
                        (SampleColumns::default, |scratch, v, u, [l, pdf, weight]| {
                            let out = SampleRows {
                                l: l.as_chunks_mut().0,
                                pdf,
                                weight: weight.as_chunks_mut().0,
                            };
                            brdf.sample_rows(DrawRows { v, u }, out, scratch);
                        }),
                        (SampleScratch::default, |s, [l, pdf, weight]| {
                            s.samples.resize(s.draws.len());
                            brdf.sample_columns(&s.draws, &mut s.samples);
                            write_triples(&s.samples.pairs.l, l);
                            pdf.copy_from_slice(&s.samples.pdf);
                            s.samples.weight.write_rgb(weight);
                        }),
                    )
                })
            })
        })?;
        let [l, pdf, weight] = outputs;
        Ok((l.finish()?, pdf.finish()?, weight.finish()?))
    }

    /// The density per unit solid angle (sr⁻¹) with which :meth:`sample` draws ``l`` for
    /// ``v``; both ``(..., 3)``, broadcasting, float32 or float64, any strides, read in place.
    /// Returns float32 ``(...)``; zero below the horizon. Evaluated over many pairs at once by
    /// the vectorised ``Brdf::pdf_rows`` on rows that lie one after another (both arrays
    /// C-contiguous) and by ``Brdf::pdf_columns`` on the rows gathered otherwise (the same
    /// densities bit for bit; ``Brdf::pdf``'s within float rounding), in parallel with the GIL
    /// released for large arrays. Raises ``ValueError`` for a wrong
    /// shape or a NaN/infinite component.
    fn pdf<'py>(
        &self,
        py: Python<'py>,
        v: &Bound<'py, PyAny>,
        l: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
        let (v, l) = (FloatArray::extract(v, "v")?, FloatArray::extract(l, "l")?);
        let shape = broadcast_shape(&[("v", v.leading("v", 3)?), ("l", l.leading("l", 3)?)])?;
        let (v, l) = (v.rows::<3>("v", &shape)?, l.rows::<3>("l", &shape)?);
        let output = Output::new(py, None, &shape, 0)?;
        let brdf = &*self.brdf;
        output.write(|pdf| {
            map_rows_or_chunks(
                py,
                (&v, &l),
                &shape,
                [(pdf, 0)],
                (|| (), |(), v, l, [pdf]| brdf.pdf_rows(l, v, pdf)),
                (PdfColumns::default, |s, [pdf]| {
                    s.pdf.resize(s.pairs.len(), 0.0);
                    brdf.pdf_columns(&s.pairs, &mut s.pdf);
                    pdf.copy_from_slice(&s.pdf);
                }),
            )
        })?;
        output.finish()
    }

    /// The directional albedo ``ρ(v) = ∫ f(l, v) cos θ_l dω_l`` (dimensionless, RGB) for the
    /// view directions given by ``theta_v`` (polar angle) and ``phi_v`` (azimuth, default 0),
    /// in radians or with ``degrees=True`` in degrees (converted as ``brdfx albedo --theta``
    /// converts them), broadcasting. A Monte Carlo estimate by ``brdfx_core``'s
    /// ``estimate_albedo`` with ``samples`` directions drawn by ``strategy`` (``"uniform"``,
    /// ``"cosine"``, ``"brdf"`` — the model's own sampler — or ``"mis"``, half cosine and half
    /// BRDF samples under the power heuristic) and random numbers from ``seed``: the same
    /// numbers as ``brdfx albedo MODEL --theta … --samples N --strategy S --seed K``. Returns
    /// ``(albedo, stderr)``, both float32 ``(..., 3)``: the estimate and its standard error
    /// (sample standard deviation / √N). Views in parallel with the GIL released.
    #[pyo3(signature = (theta_v, phi_v = None, *, samples = 65536, strategy = "mis", seed = 0, degrees = false))]
    #[allow(clippy::too_many_arguments)]
    fn albedo<'py>(
        &self,
        py: Python<'py>,
        theta_v: &Bound<'py, PyAny>,
        phi_v: Option<&Bound<'py, PyAny>>,
        samples: usize,
        strategy: &str,
        seed: u32,
        degrees: bool,
    ) -> PyResult<AlbedoArrays<'py>> {
        let strategy = AlbedoStrategy::parse(strategy).map_err(PyValueError::new_err)?;
        if !(2..=100_000_000).contains(&samples) {
            return Err(PyValueError::new_err(format!(
                "samples = {samples}: give between 2 and 100000000 (as brdfx albedo --samples)"
            )));
        }
        let zero = PyFloat::new(py, 0.0).into_any();
        let arrays = [
            float_array::<f32>(theta_v, "theta_v")?,
            float_array::<f32>(phi_v.unwrap_or(&zero), "phi_v")?,
        ];
        let inputs = Inputs::new([
            (arrays[0].as_array(), "theta_v", 0),
            (arrays[1].as_array(), "phi_v", 0),
        ])?;
        let brdf = &*self.brdf;
        let radians = |x: f32| if degrees { x.to_radians() } else { x };
        let split = Split {
            parallel_min: 2,
            chunk: 1,
        };
        let out = map_elements_split(py, &inputs, 6, split, |[t, p], out: &mut [f32]| {
            let v = direction_from_spherical(radians(t[0]), radians(p[0]));
            let e = estimate_albedo(brdf, v, samples, strategy, seed);
            out[..3].copy_from_slice(&e.mean.to_array());
            out[3..].copy_from_slice(&e.standard_error.to_array());
        })?;
        Ok((
            to_numpy(py, columns(&out, 6, 0..3), &inputs.shape, 3)?,
            to_numpy(py, columns(&out, 6, 3..6), &inputs.shape, 3)?,
        ))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let (info, values) = match &self.origin {
            Origin::Registry { info, values } => (info, values),
            Origin::Measured { path, .. } => return Ok(format!("brdfx.read_merl({path:?})")),
        };
        let mut parts = vec![format!("'{}'", info.id)];
        for (spec, value) in values.specs().iter().zip(values.values()) {
            parts.push(format!(
                "{}={}",
                spec.name,
                value_to_py(py, spec, *value)?.repr()?
            ));
        }
        Ok(format!("Model({})", parts.join(", ")))
    }
}

/// One parameter's declaration as a dict: name, description, kind (``float``, ``bool``,
/// ``colour``, ``choice``) with ``min``/``max`` or ``max`` or ``options``, and ``default``.
fn spec_dict<'py>(py: Python<'py>, spec: &ParamSpec) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", spec.name)?;
    d.set_item("description", spec.description)?;
    match spec.kind {
        ParamKind::Float { min, max } => {
            d.set_item("kind", "float")?;
            d.set_item("min", min)?;
            d.set_item("max", max)?;
        }
        ParamKind::Bool => d.set_item("kind", "bool")?,
        ParamKind::Colour { max } => {
            d.set_item("kind", "colour")?;
            d.set_item("max", max)?;
        }
        ParamKind::Choice { options } => {
            d.set_item("kind", "choice")?;
            d.set_item("options", PyList::new(py, options)?)?;
        }
    }
    d.set_item("default", value_to_py(py, spec, spec.default)?)?;
    Ok(d)
}

/// Every built-in model, in listing order, as dicts: ``id``, ``name``, ``source``,
/// ``reciprocal``, ``energy_normalised``, ``anisotropic`` and ``params`` (a list of parameter
/// dicts: ``name``, ``description``, ``kind``, range, ``default``), as ``brdfx models --json``.
#[pyfunction]
pub fn models(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for info in REGISTRY {
        let d = PyDict::new(py);
        d.set_item("id", info.id)?;
        d.set_item("name", info.name)?;
        d.set_item("source", info.source)?;
        d.set_item("reciprocal", info.reciprocal)?;
        d.set_item("energy_normalised", info.energy_normalised)?;
        d.set_item("anisotropic", info.anisotropic)?;
        let params = PyList::empty(py);
        for spec in info.params {
            params.append(spec_dict(py, spec)?)?;
        }
        d.set_item("params", params)?;
        list.append(d)?;
    }
    Ok(list)
}
