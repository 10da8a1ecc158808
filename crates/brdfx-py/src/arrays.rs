//! NumPy arrays in and out: conversion to one float type, NumPy's broadcasting rules, and an
//! element-wise map that runs in parallel (rayon) on large inputs.
//!
//! Every vectorised function of the package goes through [`Inputs`] and [`map_elements`]: the
//! inputs are read as `(..., width)` arrays (width 0: one number per element), their leading
//! shapes broadcast as NumPy does, and the kernel sees one element's numbers at a time.

use numpy::ndarray::{ArrayViewD, CowArray, IxDyn};
use numpy::{
    Element, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Elements per parallel task, and the count below which a call runs on the calling thread
/// with the GIL held (releasing it and waking rayon costs more than the work).
pub const PARALLEL_MIN: usize = 16_384;
const CHUNK: usize = 4096;

/// A float type the package computes in (`f32` for models, `f64` for the paper's lobes).
pub trait Float: Element + Copy + Send + Sync + Default + 'static {
    fn is_finite_value(self) -> bool;
    fn to_f64(self) -> f64;
    /// The nearest `f32` (as NumPy's `astype(np.float32)`).
    fn to_f32(self) -> f32;
}

impl Float for f32 {
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    fn to_f32(self) -> f32 {
        self
    }
}

impl Float for f64 {
    fn is_finite_value(self) -> bool {
        self.is_finite()
    }
    fn to_f64(self) -> f64 {
        self
    }
    fn to_f32(self) -> f32 {
        self as f32
    }
}

/// `obj` as a NumPy array of `T`: an array of that dtype is used in place; any other real
/// array or sequence (float64, float16, ints, bools, lists, scalars) is converted by NumPy;
/// strings, objects and complex numbers raise `TypeError` naming the argument.
pub fn float_array<'py, T: Float>(
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, T>> {
    if let Ok(array) = obj.cast::<PyArrayDyn<T>>() {
        return Ok(array.readonly());
    }
    let py = obj.py();
    let numpy = numpy::get_array_module(py)?;
    let array = numpy.call_method1("asarray", (obj,)).map_err(|e| {
        PyTypeError::new_err(format!("{name} must be an array of real numbers: {e}"))
    })?;
    let array = array
        .cast_into::<numpy::PyUntypedArray>()
        .map_err(|_| PyTypeError::new_err(format!("{name} must be an array of real numbers")))?;
    let dtype = array.dtype();
    if !b"fiub".contains(&dtype.kind()) {
        return Err(PyTypeError::new_err(format!(
            "{name} must be an array of real numbers (float32 or float64), got dtype {dtype}"
        )));
    }
    let converted = numpy.call_method1("asarray", (array, numpy::dtype::<T>(py)))?;
    Ok(converted.cast_into::<PyArrayDyn<T>>()?.readonly())
}

/// The shape NumPy's broadcasting gives `shapes`, or a `ValueError` naming the arguments.
pub fn broadcast_shape(shapes: &[(&str, &[usize])]) -> PyResult<Vec<usize>> {
    let ndim = shapes.iter().map(|(_, s)| s.len()).max().unwrap_or(0);
    let mut out = vec![1usize; ndim];
    for (axis, size) in out.iter_mut().enumerate() {
        for (_, shape) in shapes {
            let Some(k) = (axis + shape.len()).checked_sub(ndim) else {
                continue;
            };
            match (*size, shape[k]) {
                (a, b) if a == b || b == 1 => {}
                (1, b) => *size = b,
                _ => {
                    let listed: Vec<String> =
                        shapes.iter().map(|(n, s)| format!("{n} {s:?}")).collect();
                    return Err(PyValueError::new_err(format!(
                        "shapes do not broadcast: {}",
                        listed.join(", ")
                    )));
                }
            }
        }
    }
    Ok(out)
}

/// Several arrays read as `(..., width)`, broadcast to one leading shape and laid out
/// contiguously, one element after another.
pub struct Inputs<'a, T: Float, const N: usize> {
    /// The broadcast leading shape (the shape of the result without its trailing width).
    pub shape: Vec<usize>,
    /// Each input flattened in C order over `shape`, `widths[i]` numbers per element.
    data: [CowArray<'a, T, IxDyn>; N],
    widths: [usize; N],
    names: [&'a str; N],
}

impl<'a, T: Float, const N: usize> Inputs<'a, T, N> {
    /// Checks each view's trailing axis against its width (0: no trailing axis) and
    /// broadcasts the leading shapes.
    pub fn new(views: [(ArrayViewD<'a, T>, &'a str, usize); N]) -> PyResult<Self> {
        let mut leading: Vec<(&str, &[usize])> = Vec::with_capacity(N);
        for (view, name, width) in &views {
            let shape = view.shape();
            if *width == 0 {
                leading.push((name, shape));
            } else if shape.last() != Some(width) {
                return Err(PyValueError::new_err(format!(
                    "{name} must have shape (..., {width}), got {}",
                    shape_text(shape)
                )));
            } else {
                leading.push((name, &shape[..shape.len() - 1]));
            }
        }
        let shape = broadcast_shape(&leading)?;
        let widths = views.each_ref().map(|(_, _, w)| *w);
        let names = views.each_ref().map(|(_, n, _)| *n);
        let mut failed = None;
        let data = views.map(|(view, name, width)| {
            let mut full = shape.clone();
            if width > 0 {
                full.push(width);
            }
            if view.shape() == full.as_slice() && view.is_standard_layout() {
                return CowArray::from(view);
            }
            match view.broadcast(IxDyn(&full)) {
                Some(b) => CowArray::from(b.as_standard_layout().into_owned()),
                None => {
                    failed = Some(name);
                    CowArray::from(view)
                }
            }
        });
        if let Some(name) = failed {
            return Err(PyValueError::new_err(format!(
                "{name} does not broadcast to {}",
                shape_text(&shape)
            )));
        }
        Ok(Self {
            shape,
            data,
            widths,
            names,
        })
    }

    /// Number of elements (the product of the leading shape).
    pub fn count(&self) -> usize {
        self.shape.iter().product()
    }

    fn slices(&self) -> [&[T]; N] {
        self.data
            .each_ref()
            .map(|a| a.as_slice().expect("inputs are laid out in C order"))
    }

    /// A `ValueError` naming the first input that holds a non-finite number at `element`.
    fn non_finite_error(&self, element: usize) -> PyErr {
        let inputs = self.slices().into_iter().zip(self.widths).zip(self.names);
        for ((slice, width), name) in inputs {
            let w = width.max(1);
            let values = &slice[element * w..(element + 1) * w];
            if let Some(bad) = values.iter().find(|x| !x.is_finite_value()) {
                return PyValueError::new_err(format!(
                    "{name} holds {} at index {}: inputs must be finite",
                    bad.to_f64(),
                    index_text(&self.shape, element)
                ));
            }
        }
        PyValueError::new_err("an input is not finite")
    }
}

/// How a vectorised call splits its elements into parallel tasks.
#[derive(Clone, Copy, Debug)]
pub struct Split {
    /// The element count from which the call runs in parallel with the GIL released.
    pub parallel_min: usize,
    /// Elements per parallel task.
    pub chunk: usize,
}

impl Split {
    /// For kernels of a few hundred nanoseconds (one `f`, one sample).
    pub const CHEAP: Split = Split {
        parallel_min: PARALLEL_MIN,
        chunk: CHUNK,
    };
}

/// Runs `kernel` on every element of `inputs`, writing `out_width` numbers per element, in
/// parallel (GIL released) when there are at least [`PARALLEL_MIN`] elements. A non-finite
/// input raises `ValueError` naming the argument and the index; the kernel is not called for
/// such elements.
pub fn map_elements<T: Float, U: Float, const N: usize>(
    py: Python<'_>,
    inputs: &Inputs<'_, T, N>,
    out_width: usize,
    kernel: impl Fn([&[T]; N], &mut [U]) + Sync,
) -> PyResult<Vec<U>> {
    map_elements_split(py, inputs, out_width, Split::CHEAP, kernel)
}

/// [`map_elements`] with the work split as `split` says (for costly kernels: an albedo
/// estimate per element).
pub fn map_elements_split<T: Float, U: Float, const N: usize>(
    py: Python<'_>,
    inputs: &Inputs<'_, T, N>,
    out_width: usize,
    split: Split,
    kernel: impl Fn([&[T]; N], &mut [U]) + Sync,
) -> PyResult<Vec<U>> {
    let widths = inputs.widths.map(|w| w.max(1));
    map_element_chunks(py, inputs, out_width, split, |chunk, out| {
        for (i, o) in out.chunks_exact_mut(out_width).enumerate() {
            kernel(
                std::array::from_fn(|j| &chunk[j][i * widths[j]..(i + 1) * widths[j]]),
                o,
            );
        }
    })
}

/// [`map_elements_split`] for kernels that take a chunk of elements at once (the vectorised
/// `Brdf::f_columns`): `kernel` gets, for up to `split.chunk` consecutive elements, each
/// input's numbers as one flat slice (input `j`: its width in numbers per element, one element
/// after another), and the elements' output rows. A chunk holding a non-finite input is not
/// passed to the kernel (the call raises `ValueError` for the first such element).
pub fn map_element_chunks<T: Float, U: Float, const N: usize>(
    py: Python<'_>,
    inputs: &Inputs<'_, T, N>,
    out_width: usize,
    split: Split,
    kernel: impl Fn([&[T]; N], &mut [U]) + Sync,
) -> PyResult<Vec<U>> {
    let count = inputs.count();
    let slices = inputs.slices();
    let widths = inputs.widths.map(|w| w.max(1));
    let first_bad = AtomicUsize::new(usize::MAX);
    let run_chunk = |start: usize, out: &mut [U]| {
        let end = start + out.len() / out_width;
        let chunk: [&[T]; N] =
            std::array::from_fn(|j| &slices[j][start * widths[j]..end * widths[j]]);
        let bad = chunk
            .iter()
            .zip(widths)
            .filter_map(|(numbers, w)| {
                let k = numbers.iter().position(|x| !x.is_finite_value())?;
                Some(k / w)
            })
            .min();
        match bad {
            Some(k) => {
                first_bad.fetch_min(start + k, Ordering::Relaxed);
            }
            None => kernel(chunk, out),
        }
    };
    let mut out = vec![U::default(); count * out_width];
    let chunk = split.chunk.max(1);
    if count >= split.parallel_min {
        py.detach(|| {
            out.par_chunks_mut(chunk * out_width)
                .enumerate()
                .for_each(|(c, part)| run_chunk(c * chunk, part));
        });
    } else {
        out.chunks_mut(chunk * out_width)
            .enumerate()
            .for_each(|(c, part)| run_chunk(c * chunk, part));
    }
    match first_bad.into_inner() {
        usize::MAX => Ok(out),
        bad => Err(inputs.non_finite_error(bad)),
    }
}

/// The numbers `range` of every element of `out` (elements of `width` numbers), in order:
/// one output array of a kernel that writes several.
pub fn columns<U: Float>(out: &[U], width: usize, range: std::ops::Range<usize>) -> Vec<U> {
    out.chunks_exact(width)
        .flat_map(|e| e[range.clone()].iter().copied())
        .collect()
}

/// `out` as a NumPy array of `shape` followed by `width` (no trailing axis for width 0).
pub fn to_numpy<'py, U: Float>(
    py: Python<'py>,
    out: Vec<U>,
    shape: &[usize],
    width: usize,
) -> PyResult<Bound<'py, PyArrayDyn<U>>> {
    let mut full = shape.to_vec();
    if width > 0 {
        full.push(width);
    }
    let array = numpy::ndarray::ArrayD::from_shape_vec(IxDyn(&full), out)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(numpy::PyArray::from_owned_array(py, array))
}

pub(crate) fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The multi-index of flat element `i` over `shape`, as NumPy prints it.
pub(crate) fn index_text(shape: &[usize], mut i: usize) -> String {
    let mut index = vec![0; shape.len()];
    for (k, &n) in shape.iter().enumerate().rev() {
        index[k] = i % n.max(1);
        i /= n.max(1);
    }
    shape_text(&index)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn broadcasts_as_numpy_does() {
        let s = |a: &[usize], b: &[usize]| broadcast_shape(&[("a", a), ("b", b)]);
        assert_eq!(s(&[4, 1], &[5]).unwrap(), vec![4, 5]);
        assert_eq!(s(&[], &[2, 3]).unwrap(), vec![2, 3]);
        assert_eq!(s(&[1], &[1]).unwrap(), vec![1]);
        assert_eq!(s(&[0], &[1]).unwrap(), vec![0]);
        assert!(s(&[4], &[5]).is_err());
    }

    #[test]
    fn prints_indices_as_numpy_does() {
        assert_eq!(index_text(&[2, 3], 4), "(1, 1)");
        assert_eq!(index_text(&[7], 5), "(5,)");
        assert_eq!(index_text(&[], 0), "()");
    }
}
