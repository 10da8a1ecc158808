//! # brdfx-py
//!
//! The Python package `brdfx` (built by maturin as `brdfx._native`): every model of
//! `brdfx-core` evaluated over NumPy arrays ([`model`]), the paper's lobes and joins
//! ([`lobes`]) and the CPU renderer of `brdfx-render` ([`render`]). Nothing is re-implemented:
//! models come from `models::lookup`, parameters are validated by
//! `ParamValues::apply_assignments` exactly as the CLI's `--set`, scenes are read by
//! `Scene::from_file`/`from_toml_str`.
//!
//! Large arrays are evaluated in parallel (rayon) with the GIL released ([`arrays`]).
//!
//! Plain `cargo build`/`cargo test` link against libpython; maturin enables the
//! `extension-module` feature for the wheel (`pyproject.toml`).

pub mod arrays;
pub mod lobes;
pub mod model;
pub mod render;

use pyo3::prelude::*;

/// The native half of the `brdfx` package; import `brdfx` instead.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<model::Model>()?;
    m.add_function(wrap_pyfunction!(model::models, m)?)?;
    m.add_function(wrap_pyfunction!(render::render, m)?)?;
    m.add("PARALLEL_MIN", arrays::PARALLEL_MIN)?;
    let lobes = PyModule::new(py, "lobes")?;
    lobes.add_function(wrap_pyfunction!(lobes::f416, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::f_a, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::merge_angle, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::lim, &lobes)?)?;
    m.add_submodule(&lobes)?;
    Ok(())
}
