//! NumPy arrays read where they lie, for the kernels over columns and rows (`Brdf::f_columns`,
//! `Brdf::f_triples`, `Brdf::sample_columns`, `Brdf::sample_rows`, `Brdf::pdf_columns`,
//! `Brdf::pdf_rows`): the fast path of
//! `Model.eval`, `Model.sample` and `Model.pdf`.
//!
//! An input of shape `(..., W)` ([`Rows`]) is read straight from NumPy's memory, float32 or
//! float64, with any strides (negative ones, a transposed or sliced view, zero strides for the
//! axes that broadcasting adds): its leading axes are merged wherever their strides allow, so a
//! contiguous `(N, W)` array, a strided `a[::2]` and a broadcast single row are each read as one
//! run. [`map_chunks`] splits the elements into chunks of [`CHUNK`], gathers each chunk's rows
//! into structure-of-arrays columns that every thread reuses (allocated once per rayon task,
//! not per chunk), and hands them to the kernel together with the chunk's part of each output
//! array, which the kernel writes in place. Rows that lie one after another need no gathering
//! for a kernel over rows: [`map_rows`] hands float32 rows to it where they lie, and float64
//! rows converted chunk by chunk into one buffer per task (GGX `eval` of C-contiguous `(N, 3)`
//! float32 arrays, 10⁶ pairs on the README's 2-core VM: 3.0–3.1 ns a pair through columns,
//! 1.9–2.2 so; `sample` 6.8–6.9 through columns, 5.3–6.4 so; `pdf` 4.6 through columns, 3.0
//! so). Other dtypes (ints, bools,
//! lists) are converted to float32 once by NumPy ([`crate::arrays::float_array`]).

use crate::arrays::{Float, PARALLEL_MIN, float_array, index_text, shape_text};
use brdfx_core::columns::{VectorLoop, run_widest};
use numpy::ndarray::{ArrayViewD, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use std::marker::PhantomData;
use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Elements per chunk: the gathered columns and the kernel's own columns (16 KB each) stay in
/// the L2 cache, and each chunk is one rayon work item. 4 096 rather than 1 024: 5–20 % less
/// time a pair (GGX `eval(out=)` 2.8–3.4 ns against 3.5–3.7, `sample` 7.2–7.5 against
/// 7.7–7.8; 10⁶ pairs, three alternating runs on the 2-core VM of the README's figures); the
/// longer runs of rows keep the loads of the gathering streaming.
pub const CHUNK: usize = 4096;

/// An input array as NumPy holds it: float32 or float64 used in place, any other real array or
/// sequence converted to float32 by NumPy.
pub enum FloatArray<'py> {
    F32(PyReadonlyArrayDyn<'py, f32>),
    F64(PyReadonlyArrayDyn<'py, f64>),
}

impl<'py> FloatArray<'py> {
    /// `obj` as a float array; `TypeError` naming `name` as [`float_array`] raises it.
    pub fn extract(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        if let Ok(array) = obj.cast::<PyArrayDyn<f32>>() {
            return Ok(Self::F32(array.readonly()));
        }
        if let Ok(array) = obj.cast::<PyArrayDyn<f64>>() {
            return Ok(Self::F64(array.readonly()));
        }
        Ok(Self::F32(float_array::<f32>(obj, name)?))
    }

    /// The array's shape.
    pub fn shape(&self) -> &[usize] {
        match self {
            Self::F32(a) => a.shape(),
            Self::F64(a) => a.shape(),
        }
    }

    /// The leading shape of `(..., width)`, or a `ValueError` naming `name`.
    pub fn leading(&self, name: &str, width: usize) -> PyResult<&[usize]> {
        let shape = self.shape();
        if shape.last() != Some(&width) {
            return Err(PyValueError::new_err(format!(
                "{name} must have shape (..., {width}), got {}",
                shape_text(shape)
            )));
        }
        Ok(&shape[..shape.len() - 1])
    }

    /// Its rows of `W` numbers broadcast to `leading` (checked by the caller with
    /// [`crate::arrays::broadcast_shape`]).
    pub fn rows<const W: usize>(
        &self,
        name: &'static str,
        leading: &[usize],
    ) -> PyResult<Input<'_, W>> {
        Ok(match self {
            Self::F32(a) => Input::F32(Rows::new(a.as_array(), name, leading)?),
            Self::F64(a) => Input::F64(Rows::new(a.as_array(), name, leading)?),
        })
    }
}

/// The rows of `W` numbers of one input, broadcast to the call's leading shape, in C order of
/// that shape, read from the array's memory.
pub struct Rows<'a, T, const W: usize> {
    /// The first row's first number.
    start: *const T,
    /// The leading axes, merged where their strides allow, the innermost last; never empty.
    axes: Vec<(usize, isize)>,
    /// The stride (in elements) between a row's numbers.
    step: isize,
    name: &'static str,
    _borrow: PhantomData<&'a T>,
}

// SAFETY: `Rows` only reads through `start`, and the array it points into stays borrowed
// (read-only, by the `PyReadonlyArray` behind `'a`) for as long as the `Rows` lives.
unsafe impl<T: Sync, const W: usize> Send for Rows<'_, T, W> {}
// SAFETY: as for `Send`: reads only.
unsafe impl<T: Sync, const W: usize> Sync for Rows<'_, T, W> {}

impl<'a, T: Float, const W: usize> Rows<'a, T, W> {
    fn new(view: ArrayViewD<'a, T>, name: &'static str, leading: &[usize]) -> PyResult<Self> {
        let mut full = leading.to_vec();
        full.push(W);
        let broadcast = view.broadcast(IxDyn(&full)).ok_or_else(|| {
            PyValueError::new_err(format!(
                "{name} does not broadcast to {}",
                shape_text(leading)
            ))
        })?;
        let strides = broadcast.strides();
        let step = strides[leading.len()];
        // Merge each axis into the one inside it where that is one run of the inner stride.
        let mut axes: Vec<(usize, isize)> = Vec::new();
        for (&n, &s) in leading.iter().zip(strides).rev() {
            match axes.first_mut() {
                _ if n == 1 => {}
                Some((inner_n, inner_s)) if s == *inner_s * *inner_n as isize => *inner_n *= n,
                _ => axes.insert(0, (n, s)),
            }
        }
        if leading.contains(&0) || axes.is_empty() {
            axes = vec![(1, 0)];
        }
        Ok(Self {
            start: broadcast.as_ptr(),
            axes,
            step,
            name,
            _borrow: PhantomData,
        })
    }

    /// The offset of row `element` and its index along the innermost axis.
    fn offset(&self, mut element: usize) -> (isize, usize) {
        let mut offset = 0;
        let mut inner = 0;
        for (k, &(n, s)) in self.axes.iter().enumerate().rev() {
            let i = element % n;
            element /= n;
            offset += i as isize * s;
            if k == self.axes.len() - 1 {
                inner = i;
            }
        }
        (offset, inner)
    }

    /// Rows `start..start + len` into `columns[w][..len]` (number `w` of each row), as `f32`.
    /// The columns must hold at least `len` numbers and the rows must exist.
    #[inline(always)]
    fn read(&self, start: usize, len: usize, columns: &mut [Vec<f32>; W]) {
        let (inner_len, inner_stride) = *self.axes.last().expect("axes is never empty");
        let mut done = 0;
        while done < len {
            let (offset, inner) = self.offset(start + done);
            let run = (inner_len - inner).min(len - done);
            let mut out = columns.each_mut().map(|c| &mut c[done..done + run]);
            if inner_stride == W as isize && self.step == 1 {
                // SAFETY: rows `start + done ..` up to `run` of them lie one after another
                // along the innermost axis (`inner + run ≤ inner_len`), `W` contiguous numbers
                // each, inside the borrowed array.
                let numbers =
                    unsafe { std::slice::from_raw_parts(self.start.offset(offset), run * W) };
                let (rows, _) = numbers.as_chunks::<W>();
                // All of a row's numbers in one pass: the compiler reads the rows with wide
                // loads and shuffles (an interleaved group), where a pass per number would
                // gather.
                for column in &out {
                    assert_eq!(column.len(), rows.len());
                }
                for (k, row) in rows.iter().enumerate() {
                    for w in 0..W {
                        out[w][k] = row[w].to_f32();
                    }
                }
            } else {
                for (w, column) in out.iter_mut().enumerate() {
                    for (k, x) in column.iter_mut().enumerate() {
                        let at = offset + k as isize * inner_stride + w as isize * self.step;
                        // SAFETY: row `start + done + k` is inside the broadcast view (its index
                        // along the innermost axis is below `inner_len`), and so is its
                        // number `w < W`.
                        *x = unsafe { *self.start.offset(at) }.to_f32();
                    }
                }
            }
            done += run;
        }
    }

    /// All `count` rows, when they lie one after another in memory (`W` contiguous numbers
    /// each: a C-contiguous `(N, W)` array or a slice of one along its first axis).
    fn as_contiguous(&self, count: usize) -> Option<&[[T; W]]> {
        let [(n, stride)] = self.axes.as_slice() else {
            return None;
        };
        let contiguous = *n == count && *stride == W as isize && self.step == 1;
        // SAFETY: `count` rows of `W` numbers one after another from `start`, inside the
        // borrowed array (its broadcast view is that long along its one merged axis).
        (contiguous && count > 0)
            .then(|| unsafe { std::slice::from_raw_parts(self.start.cast::<[T; W]>(), count) })
    }

    /// Number `w` of row `element`, as `f32`.
    fn number(&self, element: usize, w: usize) -> f32 {
        let (offset, _) = self.offset(element);
        // SAFETY: the caller passes an element of the broadcast shape and `w < W`.
        unsafe { *self.start.offset(offset + w as isize * self.step) }.to_f32()
    }
}

/// [`Rows`] of either float type.
pub enum Input<'a, const W: usize> {
    F32(Rows<'a, f32, W>),
    F64(Rows<'a, f64, W>),
}

impl<const W: usize> Input<'_, W> {
    #[inline(always)]
    fn read(&self, start: usize, len: usize, columns: &mut [Vec<f32>; W]) {
        match self {
            Self::F32(r) => r.read(start, len, columns),
            Self::F64(r) => r.read(start, len, columns),
        }
    }

    /// The `count` rows in place, when they lie one after another (see
    /// `Rows::as_contiguous`): what [`map_rows`] reads.
    pub fn rows_in_place(&self, count: usize) -> Option<RowsInPlace<'_, W>> {
        match self {
            Self::F32(r) => r.as_contiguous(count).map(RowsInPlace::F32),
            Self::F64(r) => r.as_contiguous(count).map(RowsInPlace::F64),
        }
    }

    fn name(&self) -> &'static str {
        match self {
            Self::F32(r) => r.name,
            Self::F64(r) => r.name,
        }
    }

    /// The first non-finite number of row `element` (as `f32`: a float64 too large for
    /// float32 reads as infinite, as NumPy's conversion makes it).
    fn non_finite(&self, element: usize) -> Option<f32> {
        (0..W)
            .map(|w| match self {
                Self::F32(r) => r.number(element, w),
                Self::F64(r) => r.number(element, w),
            })
            .find(|x| !x.is_finite())
    }
}

/// An input's rows where they lie, one after another ([`Input::rows_in_place`]): float32 read
/// as they are, float64 converted to float32 a chunk at a time (as NumPy's `astype` rounds).
#[derive(Clone, Copy)]
pub enum RowsInPlace<'a, const W: usize> {
    F32(&'a [[f32; W]]),
    F64(&'a [[f64; W]]),
}

impl<const W: usize> RowsInPlace<'_, W> {
    /// Rows `rows` as float32: the rows themselves, or their conversion into `buffer`.
    #[inline(always)]
    fn float32<'b>(&'b self, rows: Range<usize>, buffer: &'b mut Vec<[f32; W]>) -> &'b [[f32; W]] {
        match self {
            Self::F32(r) => &r[rows],
            Self::F64(r) => {
                let r = &r[rows];
                buffer.resize(r.len(), [0.0; W]);
                run_widest(Narrow {
                    from: r.as_flattened(),
                    to: buffer.as_flattened_mut(),
                });
                buffer
            }
        }
    }
}

/// Float64 numbers rounded to float32 (as NumPy's `astype` rounds them), compiled for the
/// widest vector unit.
struct Narrow<'a> {
    from: &'a [f64],
    to: &'a mut [f32],
}

impl VectorLoop for Narrow<'_> {
    #[inline(always)]
    fn run(self) {
        for (to, &from) in self.to.iter_mut().zip(self.from) {
            *to = from as f32;
        }
    }
}

/// What holds a chunk's gathered input columns: `W_A` columns of the first input and `W_B` of
/// the second (a kernel's own input type, e.g. `PairColumns`, so that nothing is copied twice).
pub trait ChunkColumns<const W_A: usize, const W_B: usize>: Send {
    fn inputs(&mut self) -> (&mut [Vec<f32>; W_A], &mut [Vec<f32>; W_B]);
}

/// The largest magnitude's bits over `numbers`: at least the exponent's all-ones
/// (`0x7f80_0000`) when one is an infinity or a NaN (a reduction that vectorises, unlike a
/// search that stops early).
#[inline(always)]
fn largest_magnitude_bits<'a>(numbers: impl IntoIterator<Item = &'a [f32]>) -> u32 {
    numbers.into_iter().fold(0, |m, c| {
        c.iter()
            .fold(m, |m: u32, x| m.max(x.to_bits() & 0x7fff_ffff))
    })
}

/// The index of the first element of the chunk's `len` gathered elements that holds a
/// non-finite number.
#[inline(always)]
fn first_non_finite<const W: usize>(columns: &[Vec<f32>; W], len: usize) -> Option<usize> {
    if largest_magnitude_bits(columns.iter().map(|c| &c[..len])) < 0x7f80_0000 {
        return None;
    }
    columns
        .iter()
        .filter_map(|c| c[..len].iter().position(|x| !x.is_finite()))
        .min()
}

/// A chunk's rows of two inputs read into their columns and checked, as one loop compiled for
/// the widest vector unit ([`run_widest`]); `bad` the chunk's first element holding a
/// non-finite number.
struct Gather<'a, 'b, const W_A: usize, const W_B: usize> {
    a: &'a Input<'b, W_A>,
    b: &'a Input<'b, W_B>,
    start: usize,
    len: usize,
    columns: (&'a mut [Vec<f32>; W_A], &'a mut [Vec<f32>; W_B]),
    bad: &'a mut Option<usize>,
}

impl<const W_A: usize, const W_B: usize> VectorLoop for Gather<'_, '_, W_A, W_B> {
    #[inline(always)]
    fn run(self) {
        let (ca, cb) = self.columns;
        self.a.read(self.start, self.len, ca);
        self.b.read(self.start, self.len, cb);
        *self.bad = [
            first_non_finite(ca, self.len),
            first_non_finite(cb, self.len),
        ]
        .into_iter()
        .flatten()
        .min();
    }
}

/// A kernel with the scratch it runs in: the function that makes the scratch once per rayon
/// task, and the kernel itself.
pub type Kernel<F, K> = (F, K);

/// Runs the kernel over rows (`rows`, [`map_rows`]) where both inputs' rows lie one after
/// another, else the kernel over gathered columns (`columns`, [`map_chunks`]): how `eval`,
/// `sample` and `pdf` pick their path. The two kernels must compute the same values.
pub fn map_rows_or_chunks<R, S, const W_A: usize, const W_B: usize, const K: usize>(
    py: Python<'_>,
    (a, b): (&Input<'_, W_A>, &Input<'_, W_B>),
    shape: &[usize],
    outputs: [(&mut [f32], usize); K],
    rows: Kernel<
        impl Fn() -> R + Sync + Send,
        impl Fn(&mut R, &[[f32; W_A]], &[[f32; W_B]], [&mut [f32]; K]) + Sync + Send,
    >,
    columns: Kernel<impl Fn() -> S + Sync + Send, impl Fn(&mut S, [&mut [f32]; K]) + Sync + Send>,
) -> PyResult<()>
where
    R: Send,
    S: ChunkColumns<W_A, W_B>,
{
    let count = shape.iter().product();
    match (a.rows_in_place(count), b.rows_in_place(count)) {
        (Some(ra), Some(rb)) => map_rows(py, (a, ra), (b, rb), shape, outputs, rows.0, rows.1),
        _ => map_chunks(py, (a, b), shape, outputs, columns.0, columns.1),
    }
}

/// Runs `kernel` over `count` elements of the inputs `a` and `b`, [`CHUNK`] at a time, in
/// parallel (rayon, GIL released) from [`PARALLEL_MIN`] elements. `outputs` are the call's
/// output arrays as C-order slices with their numbers per element (width); for each chunk the
/// kernel gets the scratch `S` (made by `scratch` once per rayon task) with the chunk's input
/// columns filled (each resized to the chunk's length) and the chunk's part of every output.
/// A chunk holding a non-finite input is not passed to the kernel; the call then raises
/// `ValueError` naming the input and the index of the first such element.
pub fn map_chunks<S, const W_A: usize, const W_B: usize, const K: usize>(
    py: Python<'_>,
    (a, b): (&Input<'_, W_A>, &Input<'_, W_B>),
    shape: &[usize],
    outputs: [(&mut [f32], usize); K],
    scratch: impl Fn() -> S + Sync + Send,
    kernel: impl Fn(&mut S, [&mut [f32]; K]) + Sync + Send,
) -> PyResult<()>
where
    S: ChunkColumns<W_A, W_B>,
{
    let count: usize = shape.iter().product();
    let first_bad = AtomicUsize::new(usize::MAX);
    let chunks = output_chunks(outputs, count, CHUNK);
    let run = |s: &mut S, (c, out): (usize, [&mut [f32]; K])| {
        let start = c * CHUNK;
        let len = CHUNK.min(count - start);
        let (ca, cb) = s.inputs();
        ca.iter_mut()
            .chain(cb.iter_mut())
            .for_each(|c| c.resize(len, 0.0));
        let mut bad = None;
        run_widest(Gather {
            a,
            b,
            start,
            len,
            columns: (ca, cb),
            bad: &mut bad,
        });
        match bad {
            Some(k) => {
                first_bad.fetch_min(start + k, Ordering::Relaxed);
            }
            None => kernel(s, out),
        }
    };
    for_each_chunk(py, count, chunks, scratch, run);
    non_finite_error((a, b), shape, first_bad.into_inner())
}

/// `Ok` when `first_bad` is `usize::MAX` (no chunk held a non-finite input), the call's
/// `ValueError` naming the input and the index of element `first_bad` otherwise.
fn non_finite_error<const W_A: usize, const W_B: usize>(
    (a, b): (&Input<'_, W_A>, &Input<'_, W_B>),
    shape: &[usize],
    first_bad: usize,
) -> PyResult<()> {
    if first_bad == usize::MAX {
        return Ok(());
    }
    let (name, value) = a
        .non_finite(first_bad)
        .map(|x| (a.name(), x))
        .or_else(|| b.non_finite(first_bad).map(|x| (b.name(), x)))
        .unwrap_or(("an input", f32::NAN));
    Err(PyValueError::new_err(format!(
        "{name} holds {} at index {}: inputs must be finite",
        f64::from(value),
        index_text(shape, first_bad)
    )))
}

/// Rows per chunk of [`map_rows`]: both inputs' rows (24 KB for two of three numbers) stay
/// in the 48 KB L1 cache of the README's machine between the check that reads them first and
/// the kernel.
pub const ROW_CHUNK: usize = 1024;

/// Runs `kernel` over two inputs' rows read in place (`ra`, `rb`: the rows of `a` and `b` as
/// [`Input::rows_in_place`] gives them; float64 rows converted to float32 into a buffer of each
/// rayon task, chunk by chunk), [`ROW_CHUNK`] rows at a time, in parallel (rayon, GIL
/// released) from [`PARALLEL_MIN`] elements. `outputs` are the call's C-order output arrays
/// with their numbers per element (width); for each chunk the kernel gets the scratch `S`
/// (made by `scratch` once per rayon task), the chunk's float32 rows of each input and its
/// part of every output, which it writes in place. No gathering into columns: for kernels
/// over rows ([`brdfx_core::Brdf::f_triples`], [`brdfx_core::Brdf::sample_rows`],
/// [`brdfx_core::Brdf::pdf_rows`]). Errors
/// as [`map_chunks`]'.
pub fn map_rows<S, const W_A: usize, const W_B: usize, const K: usize>(
    py: Python<'_>,
    (a, ra): (&Input<'_, W_A>, RowsInPlace<'_, W_A>),
    (b, rb): (&Input<'_, W_B>, RowsInPlace<'_, W_B>),
    shape: &[usize],
    outputs: [(&mut [f32], usize); K],
    scratch: impl Fn() -> S + Sync + Send,
    kernel: impl Fn(&mut S, &[[f32; W_A]], &[[f32; W_B]], [&mut [f32]; K]) + Sync + Send,
) -> PyResult<()>
where
    S: Send,
{
    let count: usize = shape.iter().product();
    let first_bad = AtomicUsize::new(usize::MAX);
    let chunks = output_chunks(outputs, count, ROW_CHUNK);
    let task_scratch = || (scratch(), Vec::new(), Vec::new());
    let run = |(s, buffer_a, buffer_b): &mut (S, _, _), (c, out): (usize, [&mut [f32]; K])| {
        let start = c * ROW_CHUNK;
        let rows = start..(start + ROW_CHUNK).min(count);
        let (la, lb) = (
            ra.float32(rows.clone(), buffer_a),
            rb.float32(rows, buffer_b),
        );
        let mut largest = 0;
        run_widest(LargestBits {
            rows: [la.as_flattened(), lb.as_flattened()],
            largest: &mut largest,
        });
        if largest < 0x7f80_0000 {
            kernel(s, la, lb, out);
        } else {
            let bad = la
                .iter()
                .zip(lb)
                .position(|(x, y)| x.iter().chain(y).any(|t| !t.is_finite()));
            first_bad.fetch_min(start + bad.unwrap_or(0), Ordering::Relaxed);
        }
    };
    for_each_chunk(py, count, chunks, task_scratch, run);
    non_finite_error((a, b), shape, first_bad.into_inner())
}

/// The outputs cut into the parts of chunks of `chunk` elements of `count` (each output's
/// part with its width's numbers per element).
fn output_chunks<const K: usize>(
    outputs: [(&mut [f32], usize); K],
    count: usize,
    chunk: usize,
) -> Vec<[&mut [f32]; K]> {
    let mut parts = outputs.map(|(out, width)| out.chunks_mut(chunk * width.max(1)));
    (0..count.div_ceil(chunk))
        .map(|_| {
            parts
                .each_mut()
                .map(|p| p.next().expect("outputs hold count elements"))
        })
        .collect()
}

/// `run` on every chunk with its index, in parallel (rayon, GIL released, one scratch `S` per
/// rayon task) from [`PARALLEL_MIN`] elements of `count`, serially on one scratch otherwise.
fn for_each_chunk<S, C: Send>(
    py: Python<'_>,
    count: usize,
    chunks: Vec<C>,
    scratch: impl Fn() -> S + Sync + Send,
    run: impl Fn(&mut S, (usize, C)) + Sync + Send,
) {
    if count >= PARALLEL_MIN {
        py.detach(|| {
            chunks
                .into_par_iter()
                .enumerate()
                .for_each_init(&scratch, run)
        });
    } else {
        let mut s = scratch();
        chunks
            .into_iter()
            .enumerate()
            .for_each(|chunk| run(&mut s, chunk));
    }
}

/// [`largest_magnitude_bits`] of two chunks' numbers, compiled for the widest vector unit.
struct LargestBits<'a> {
    rows: [&'a [f32]; 2],
    largest: &'a mut u32,
}

impl VectorLoop for LargestBits<'_> {
    #[inline(always)]
    fn run(self) {
        *self.largest = largest_magnitude_bits(self.rows);
    }
}

/// An output array that a kernel writes in place: a new C-order float32 array, or the
/// caller's `out=` array (float32, the result's shape, writeable). A C-contiguous `out` is
/// written directly; any other is filled from a C-order array once the kernel has run.
/// A new array is not zeroed (as `np.empty`, not `np.zeros`: a pass over the whole output,
/// on one thread, before the kernels run): its numbers must all be written by [`Output::write`]
/// before [`Output::finish`] hands it out, as [`map_chunks`]' kernels write every element of
/// their chunks (and a call that fails drops the array unseen).
pub struct Output<'py> {
    array: Bound<'py, PyArrayDyn<f32>>,
    target: Option<Bound<'py, PyArrayDyn<f32>>>,
}

impl<'py> Output<'py> {
    /// The output of `shape` followed by `width` numbers (no trailing axis for width 0).
    pub fn new(
        py: Python<'py>,
        out: Option<&Bound<'py, PyAny>>,
        shape: &[usize],
        width: usize,
    ) -> PyResult<Self> {
        let mut full = shape.to_vec();
        if width > 0 {
            full.push(width);
        }
        // SAFETY: float32 has no invalid values, and the numbers are written before they are
        // read (the type's documentation: `write` fills the array, `finish` hands it out).
        let fresh = || unsafe { PyArrayDyn::<f32>::new(py, IxDyn(&full), false) };
        let Some(out) = out else {
            return Ok(Self {
                array: fresh(),
                target: None,
            });
        };
        let out = out.cast::<PyArrayDyn<f32>>().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err("out must be a float32 NumPy array")
        })?;
        if out.shape() != full.as_slice() {
            return Err(PyValueError::new_err(format!(
                "out must have shape {}, got {}",
                shape_text(&full),
                shape_text(out.shape())
            )));
        }
        if !out.is_c_contiguous() {
            return Ok(Self {
                array: fresh(),
                target: Some(out.clone()),
            });
        }
        Ok(Self {
            array: out.clone(),
            target: None,
        })
    }

    /// Runs `write` on the output's numbers in C order (a new array's are not initialised:
    /// `write` must set every one before returning `Ok`); `ValueError` if `out` is read-only or
    /// shares memory with an array being read.
    pub fn write<R>(&self, write: impl FnOnce(&mut [f32]) -> PyResult<R>) -> PyResult<R> {
        let refused = |_| {
            PyValueError::new_err("out must be writeable and must not share memory with an input")
        };
        if let Some(target) = &self.target {
            drop(target.try_readwrite().map_err(refused)?);
        }
        let mut array = self.array.try_readwrite().map_err(refused)?;
        write(array.as_slice_mut().expect("the output is C-contiguous"))
    }

    /// The result: `out` when one was given, the new array otherwise.
    pub fn finish(self) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
        let Some(target) = self.target else {
            return Ok(self.array);
        };
        target
            .try_readwrite()
            .map_err(|_| PyValueError::new_err("out must be writeable"))?
            .as_array_mut()
            .assign(&self.array.readonly().as_array());
        Ok(target)
    }
}
