//! Measured data from Python: `brdfx.read_merl` (a MERL `.binary` file as a [`Model`]),
//! `brdfx.tabulate` (a model into a MERL file) and `brdfx.fit` (a built-in model fitted to
//! measured data by `brdfx-fit`), with the CLI's file checks, defaults and messages.

use crate::model::{Model, Origin};
use brdfx_core::measured::merl::READ_CAP_BYTES;
use brdfx_core::measured::{Interpolation, Measured, tabulate as tabulate_table};
use brdfx_core::models::lookup;
use brdfx_fit::report::set_arguments;
use brdfx_fit::space::Tie;
use brdfx_fit::{FitOptions, Grid, Metric, Reference, fit as fit_model};
use pyo3::exceptions::{PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use std::path::PathBuf;

/// A path given as `str` or `os.PathLike`.
fn path_text(path: &Bound<'_, PyAny>, what: &str) -> PyResult<String> {
    if let Ok(s) = path.cast::<PyString>() {
        return Ok(s.to_cow()?.into_owned());
    }
    path.extract::<PathBuf>()
        .map(|p| p.display().to_string())
        .map_err(|_| PyTypeError::new_err(format!("{what} must be a path (str or os.PathLike)")))
}

/// Reads a MERL ``.binary`` file (Matusik et al. 2003: 90 × 90 × 180 bins of
/// ``(θ_h, θ_d, φ_d)``, float64, per-channel scale) as a :class:`Model` whose ``f`` is the
/// table looked up with ``interpolation`` ``"trilinear"`` (default) or ``"nearest"``, exactly as
/// the CLI reads a ``.binary`` model argument. Unmeasured bins read as zero. Raises ``OSError``
/// when the file cannot be read and ``ValueError`` when it is not a MERL table.
#[pyfunction]
#[pyo3(signature = (path, *, interpolation = "trilinear"))]
pub fn read_merl(path: &Bound<'_, PyAny>, interpolation: &str) -> PyResult<Model> {
    let interpolation = match interpolation {
        "trilinear" => Interpolation::Trilinear,
        "nearest" => Interpolation::Nearest,
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown interpolation '{other}' (expected trilinear or nearest)"
            )));
        }
    };
    let path = path_text(path, "path")?;
    let bytes = brdfx_io::read_capped(path.as_ref(), READ_CAP_BYTES, "MERL file")
        .map_err(|e| PyOSError::new_err(e.to_string()))?;
    let data = Measured::from_bytes(&bytes, interpolation)
        .map_err(|e| PyValueError::new_err(format!("{path}: {e}")))?;
    Ok(Model::measured(path, data))
}

/// Writes ``model`` (a built-in :class:`Model`) into the MERL grid as a ``.binary`` file of
/// 34 992 012 bytes, atomically (a failure leaves any earlier file in place), as
/// ``brdfx tabulate``. Bins whose directions fall below the horizon are written as unmeasured
/// (``-1``). Returns the number of such bins. The GIL is released while tabulating.
#[pyfunction]
pub fn tabulate(py: Python<'_>, model: &Model, path: &Bound<'_, PyAny>) -> PyResult<usize> {
    model.registry("tabulate")?;
    let path = path_text(path, "path")?;
    if !path.ends_with(".binary") {
        return Err(PyValueError::new_err(format!(
            "{path}: a MERL file must end in .binary"
        )));
    }
    let table = py.detach(|| tabulate_table(model.brdf()));
    brdfx_io::write_atomic(path.as_ref(), &table.to_bytes())
        .map_err(|e| PyOSError::new_err(e.to_string()))?;
    Ok(table.unmeasured_bins())
}

/// The reference values of `data` on `grid`: a measured model's measured bins, any other
/// model everywhere.
fn reference(data: &Model, grid: &Grid) -> PyResult<Reference> {
    let reference = match data.origin() {
        Origin::Measured { data, .. } => Reference::measured(data, grid),
        Origin::Registry { .. } => Ok(Reference::sample(data.brdf(), &|_, _| true, grid)),
    };
    reference.map_err(PyValueError::new_err)
}

/// Fits the built-in ``model`` to ``data`` by Levenberg–Marquardt from ``starts`` starts, as
/// ``brdfx fit`` does: ``model`` is an id (``"ggx"``) or a :class:`Model` whose parameters give
/// the first start; ``fixed`` names parameters kept at that model's values (as ``--set`` does
/// on the command line); ``data`` is a :class:`Model` — measured (:func:`read_merl`) or any
/// other. ``metric``: ``"ngan"`` (Ngan, Durand & Matusik 2005: the cosine-weighted L2 of
/// ``f − g`` over both hemispheres, in sr⁻¹), ``"low-l2"``, ``"low-log"`` (Löw et al. 2012) or
/// ``"relative"`` (the RMS of ``(f − g)/g``); ``grid=(θ cells, φ cells)`` over which it is
/// minimised (default
/// ``(30, 60)``) with directions beyond ``cutoff`` degrees left out (default 80). ``tie``:
/// pairs ``"A=B"`` of float parameters fitted as one (``["nu=nv"]``, as ``--tie``); ``grey``:
/// colour parameters fitted as one grey value (``["specular"]``, as ``--grey``).
///
/// Returns a dict: ``model`` (the fitted :class:`Model`), ``metric``, ``error`` (the minimised
/// metric on the fitting grid), ``set`` (the ``--set`` arguments that rebuild the fit on the
/// command line), ``iterations``, ``evaluations``, ``starts``, ``best_start``, ``termination``,
/// ``seconds``, ``at_bounds`` (a list of dicts ``name``, ``value``, ``side`` — ``"lower"`` or
/// ``"upper"`` — and ``bound``: the fitted coordinates at a bound of their admissible range),
/// and with ``report=True`` ``errors``: every metric on the 90 × 90 × 180 report
/// grid, as ``brdfx fit`` prints them. The GIL is released while fitting.
#[pyfunction]
#[pyo3(signature = (model, data, *, metric = "ngan", fixed = Vec::new(), tie = Vec::new(), grey = Vec::new(), starts = 4, grid = (30, 60), cutoff = 80.0, report = false))]
#[allow(clippy::too_many_arguments)]
pub fn fit<'py>(
    py: Python<'py>,
    model: &Bound<'py, PyAny>,
    data: &Model,
    metric: &str,
    fixed: Vec<String>,
    tie: Vec<String>,
    grey: Vec<String>,
    starts: usize,
    grid: (usize, usize),
    cutoff: f32,
    report: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let metric = Metric::parse(metric).map_err(PyValueError::new_err)?;
    let (info, init) = if let Ok(id) = model.extract::<String>() {
        let info = lookup(&id).map_err(|e| PyValueError::new_err(e.to_string()))?;
        (info, info.defaults())
    } else if let Ok(m) = model.cast::<Model>() {
        let (info, values) = m.get().registry("fit")?;
        (info, values.clone())
    } else {
        return Err(PyTypeError::new_err(
            "model must be a model id or a brdfx.Model",
        ));
    };
    for name in &fixed {
        if !info.params.iter().any(|p| p.name == name) {
            return Err(PyValueError::new_err(format!(
                "fixed: model '{}' has no parameter '{name}'",
                info.id
            )));
        }
    }
    let fit_grid = Grid::new(grid.0, grid.1, cutoff).map_err(PyValueError::new_err)?;
    if !(1..=64).contains(&starts) {
        return Err(PyValueError::new_err(format!(
            "starts = {starts}: give between 1 and 64"
        )));
    }
    let report_grid = Grid {
        cutoff_degrees: cutoff,
        ..Grid::REPORT
    };
    let ties = tie
        .iter()
        .map(|t| Tie::parse(t))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| PyValueError::new_err(e.replace("--tie", "tie")))?;
    let options = FitOptions {
        metric,
        fixed,
        ties,
        grey,
        start_fractions: FitOptions::start_fractions_for(starts),
        ..FitOptions::default()
    };
    let found = py.detach(|| {
        let reference = reference(data, &fit_grid)?;
        fit_model(info, &init, &init, &reference, &options).map_err(PyValueError::new_err)
    })?;
    let errors = if report {
        Some(py.detach(|| reference(data, &report_grid).map(|r| found.errors(&r)))?)
    } else {
        None
    };
    let out = PyDict::new(py);
    out.set_item("model", Model::from_values(info, found.values.clone())?)?;
    out.set_item("metric", metric.name())?;
    out.set_item("error", found.error)?;
    out.set_item("set", set_arguments(&found.values))?;
    out.set_item("iterations", found.iterations)?;
    out.set_item("evaluations", found.evaluations)?;
    out.set_item("starts", found.starts)?;
    out.set_item("best_start", found.best_start)?;
    out.set_item("termination", &found.termination)?;
    out.set_item("seconds", found.seconds)?;
    let at_bounds = PyList::empty(py);
    for bound in &found.at_bounds {
        let d = PyDict::new(py);
        d.set_item("name", &bound.name)?;
        d.set_item("value", bound.value)?;
        d.set_item("side", bound.side.name())?;
        d.set_item("bound", bound.bound)?;
        at_bounds.append(d)?;
    }
    out.set_item("at_bounds", at_bounds)?;
    if let Some(errors) = errors {
        let d = PyDict::new(py);
        for m in Metric::ALL {
            d.set_item(m.name(), errors.get(m))?;
        }
        out.set_item("errors", d)?;
    }
    Ok(out)
}
