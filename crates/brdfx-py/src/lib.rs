//! # brdfx-py
//!
//! The Python package `brdfx` (built by maturin as `brdfx._native`): every model of
//! `brdfx-core` evaluated, sampled and integrated over NumPy arrays ([`model`]), the paper's
//! lobes and joins ([`lobes`]), the CPU renderer of `brdfx-render` and the GPU one of
//! `brdfx-gpu` ([`render`]), Disney `.brdf` files and GPU evaluation ([`gpu`]), and MERL data
//! with `brdfx-fit`'s fitting ([`measured`]). Nothing is re-implemented:
//! models come from `models::lookup`, parameters are validated by
//! `ParamValues::apply_assignments` exactly as the CLI's `--set`, scenes are read by
//! `Scene::from_file`/`from_toml_str`.
//!
//! Large arrays are evaluated in parallel (rayon) with the GIL released ([`arrays`]).
//!
//! Plain `cargo build`/`cargo test` link against libpython; maturin enables the
//! `extension-module` feature for the wheel (`pyproject.toml`).

pub mod arrays;
pub mod gpu;
pub mod lobes;
pub mod measured;
pub mod model;
pub mod render;
pub mod strided;

use pyo3::prelude::*;

/// The native half of the `brdfx` package; import `brdfx` instead.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<model::Model>()?;
    m.add_function(wrap_pyfunction!(model::models, m)?)?;
    m.add_class::<gpu::BrdfFileModel>()?;
    m.add_function(wrap_pyfunction!(render::render, m)?)?;
    m.add_function(wrap_pyfunction!(gpu::read_brdf, m)?)?;
    m.add_function(wrap_pyfunction!(gpu::gpu_required, m)?)?;
    m.add_function(wrap_pyfunction!(measured::read_merl, m)?)?;
    m.add_function(wrap_pyfunction!(measured::tabulate, m)?)?;
    m.add_function(wrap_pyfunction!(measured::fit, m)?)?;
    m.add("PARALLEL_MIN", arrays::PARALLEL_MIN)?;
    let lobes = PyModule::new(py, "lobes")?;
    lobes.add_function(wrap_pyfunction!(lobes::f416, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::f_a, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::merge_angle, &lobes)?)?;
    lobes.add_function(wrap_pyfunction!(lobes::lim, &lobes)?)?;
    m.add_submodule(&lobes)?;
    Ok(())
}
