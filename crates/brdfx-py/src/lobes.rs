//! `brdfx.lobes`: the paper's specular lobes and joins as vectorised float64 functions of
//! `c = N·H` and the shininess `n` (brdfx-core's `lobe` and `join`; `docs/paper.md`).

use crate::arrays::{Inputs, float_array, map_elements, to_numpy};
use brdfx_core::join::{JoinRule, lim_angle};
use brdfx_core::lobe::{CosinePower, TwoPieceLobe};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::cell::Cell;

fn join_rule(join: &str) -> PyResult<JoinRule> {
    JoinRule::NAMES
        .iter()
        .position(|name| name.eq_ignore_ascii_case(join))
        .map(JoinRule::from_index)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "join '{join}' is not one of {}",
                JoinRule::NAMES.join("|")
            ))
        })
}

/// `n` must be positive (the lobes' precondition); `ValueError` naming the value otherwise.
fn check_shininess(n: f64) -> PyResult<()> {
    if n > 0.0 {
        Ok(())
    } else {
        Err(PyValueError::new_err(format!(
            "n = {n}: the shininess must be positive"
        )))
    }
}

/// Evaluates `lobe(c, n)` over broadcast `c` and `n`, refusing a non-positive `n`.
fn c_and_n<'py>(
    py: Python<'py>,
    c: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
    lobe: impl Fn(f64, f64) -> f64 + Sync,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let (c, n) = (float_array::<f64>(c, "c")?, float_array::<f64>(n, "n")?);
    if let Some(&bad) = n.as_array().iter().find(|&&n| n <= 0.0) {
        check_shininess(bad)?;
    }
    let inputs = Inputs::new([(c.as_array(), "c", 0), (n.as_array(), "n", 0)])?;
    let out = map_elements(py, &inputs, 1, |[c, n], out: &mut [f64]| {
        out[0] = lobe(c[0], n[0]);
    })?;
    to_numpy(py, out, &inputs.shape, 0)
}

/// The paper's combined lobe ``f_416(c, n)``: ``f_4`` in the highlight's epicentre, ``f_16``
/// beyond ``merge(n)``, zero past ``lim(n)``; unnormalised (peak 1 at ``c = 1``), no cosine.
/// ``c = N·H`` (clamped to ``[-1, 1]``) and ``n > 0`` broadcast; ``join`` picks how
/// ``merge(n)`` is found: ``"exact"`` (``acos((n − x*)/n)``, ``x* ≈ 0.3301``), ``"chebyshev"``
/// (the paper's published approximation) or ``"pow2"``. The join is computed in float32 as the
/// models hold it, the lobe in float64. Returns float64 with the broadcast shape.
#[pyfunction]
#[pyo3(signature = (c, n, join = "exact"))]
pub fn f416<'py>(
    py: Python<'py>,
    c: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
    join: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let rule = join_rule(join)?;
    thread_local! {
        static LAST: Cell<Option<(f64, JoinRule, TwoPieceLobe)>> = const { Cell::new(None) };
    }
    c_and_n(py, c, n, |c, n| {
        // The join is solved once per distinct n (per thread), not once per element.
        let lobe = LAST.with(|last| match last.get() {
            Some((m, r, lobe)) if m == n && r == rule => lobe,
            _ => {
                let lobe = TwoPieceLobe::f416(n as f32, rule);
                last.set(Some((n, rule, lobe)));
                lobe
            }
        });
        lobe.eval_f64(c)
    })
}

/// The cosine-power lobe ``f_a(c, n) = max(0, 1 − (n/a)(1 − c))^a`` (R. F. Lyon, 1993; the
/// paper's reference 8) for ``a`` in 2, 4, 8, 16, 32, 64, by repeated squaring;
/// unnormalised, peak 1. ``c`` and ``n > 0`` broadcast; returns float64.
#[pyfunction]
pub fn f_a<'py>(
    py: Python<'py>,
    c: &Bound<'py, PyAny>,
    n: &Bound<'py, PyAny>,
    a: u32,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let member = CosinePower::from_exponent(a).ok_or_else(|| {
        PyValueError::new_err(format!("a = {a} is not one of 2, 4, 8, 16, 32, 64"))
    })?;
    c_and_n(py, c, n, |c, n| member.eval(c, n))
}

/// Evaluates `angle(n)` over `n`, refusing a non-positive one.
fn of_n<'py>(
    py: Python<'py>,
    n: &Bound<'py, PyAny>,
    angle: impl Fn(f64) -> f64 + Sync,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let n = float_array::<f64>(n, "n")?;
    if let Some(&bad) = n.as_array().iter().find(|&&n| n <= 0.0) {
        check_shininess(bad)?;
    }
    let inputs = Inputs::new([(n.as_array(), "n", 0)])?;
    let out = map_elements(py, &inputs, 1, |[n], out: &mut [f64]| {
        out[0] = angle(n[0]);
    })?;
    to_numpy(py, out, &inputs.shape, 0)
}

/// The join angle ``merge(n)`` of ``f_416`` in radians (between the normal and the half
/// vector), by the rule ``join`` (see :func:`f416`); in float64, ``n > 0``.
#[pyfunction]
#[pyo3(signature = (n, join = "exact"))]
pub fn merge_angle<'py>(
    py: Python<'py>,
    n: &Bound<'py, PyAny>,
    join: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let rule = join_rule(join)?;
    of_n(py, n, |n| {
        rule.merge_angle(CosinePower::A4, CosinePower::A16, n)
    })
}

/// ``lim(n) = acos((n − 16)/n)`` in radians, where ``f_16`` (and so ``f_416``) reaches zero;
/// NaN for ``n ≤ 8``, where the lobe never reaches zero. float64, ``n > 0``.
#[pyfunction]
pub fn lim<'py>(py: Python<'py>, n: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    of_n(py, n, |n| {
        lim_angle(CosinePower::A16, n).unwrap_or(f64::NAN)
    })
}
