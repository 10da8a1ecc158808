//! Direction pairs and RGB values in structure-of-arrays form ([`PairColumns`], [`RgbColumns`]),
//! and the loop that evaluates a model over them ([`eval_columns`]), which
//! [`crate::Brdf::f_columns`] runs for every model.
//!
//! The per-pair path ([`crate::Brdf::f`]) normalises, checks the horizon and the result with
//! early returns, one pair at a time; here the same operations run branch-free over six
//! `f32` columns (normalise with glam's `length_recip`, evaluate the model's `eval_local`
//! on every lane, then keep the value only where both directions were valid and the value is
//! finite), so the compiler vectorises the loop wherever the model's formula allows it (no
//! calls to libm's `powf`, `expf` or `acosf`, which stay scalar: [`crate::vector_math`] has
//! forms that vectorise). The loop is compiled for the widest
//! vector unit the CPU has, chosen at run time, as the lobes' batch kernels are
//! ([`crate::batch`]). No operation is fused or reordered, so the values equal `f`'s bit for
//! bit (tested for every model), but where a model's columns run another form of its formula
//! ([`PowerFormula`]'s models, the two-piece lobes): within float rounding there. Models whose formula does not vectorise evaluate pair by pair
//! instead ([`by_pairs`]), which is never slower than `f` itself. [`eval_columns_unguarded`]
//! runs the same loop without the normalisation, guards and clamp, so that a model's own
//! arithmetic can be timed alone ([`crate::timing::BrdfTiming::arithmetic_ns`]).

use glam::Vec3;

/// `n` pairs `(L, V)` as six columns (`l[0]` the `L.x` of every pair, …), any length or
/// direction: [`eval_columns`] guards them as [`crate::Brdf::f`] does.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PairColumns {
    pub l: [Vec<f32>; 3],
    pub v: [Vec<f32>; 3],
}

impl PairColumns {
    /// The columns of `pairs`.
    pub fn from_pairs(pairs: &[(Vec3, Vec3)]) -> Self {
        pairs.iter().copied().collect()
    }

    /// The columns of pairs given as two arrays of `x, y, z` triples, one triple per pair
    /// (NumPy's `(N, 3)` layout); a trailing partial triple is left out, and so are the pairs
    /// beyond the shorter array.
    pub fn from_xyz(l: &[f32], v: &[f32]) -> Self {
        let n = (l.len() / 3).min(v.len() / 3);
        let column = |xyz: &[f32], k: usize| -> Vec<f32> {
            xyz[..3 * n].chunks_exact(3).map(|p| p[k]).collect()
        };
        Self {
            l: std::array::from_fn(|k| column(l, k)),
            v: std::array::from_fn(|k| column(v, k)),
        }
    }

    /// Every column cut or padded with zeros to `n` pairs, keeping its allocation (so that a
    /// buffer reused chunk after chunk allocates only once).
    pub fn resize(&mut self, n: usize) {
        for column in self.l.iter_mut().chain(&mut self.v) {
            column.resize(n, 0.0);
        }
    }

    /// The number of pairs (the shortest column's length).
    pub fn len(&self) -> usize {
        self.l
            .iter()
            .chain(&self.v)
            .map(Vec::len)
            .min()
            .unwrap_or(0)
    }

    /// Whether there is no pair.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl FromIterator<(Vec3, Vec3)> for PairColumns {
    fn from_iter<I: IntoIterator<Item = (Vec3, Vec3)>>(pairs: I) -> Self {
        let pairs = pairs.into_iter();
        let mut columns = Self::default();
        for column in columns.l.iter_mut().chain(&mut columns.v) {
            column.reserve(pairs.size_hint().0);
        }
        for (l, v) in pairs {
            for (column, x) in columns.l.iter_mut().zip(l.to_array()) {
                column.push(x);
            }
            for (column, x) in columns.v.iter_mut().zip(v.to_array()) {
                column.push(x);
            }
        }
        columns
    }
}

/// RGB values as three columns (sr⁻¹ for a BRDF).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RgbColumns {
    pub rgb: [Vec<f32>; 3],
}

impl RgbColumns {
    /// `n` zeros in each column.
    pub fn zeros(n: usize) -> Self {
        Self {
            rgb: [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        }
    }

    /// The values as `r, g, b` triples into `out` (NumPy's `(N, 3)` layout), as many as both
    /// hold.
    pub fn write_rgb(&self, out: &mut [f32]) {
        write_triples(&self.rgb, out);
    }

    /// Every column cut or padded with zeros to `n` values, keeping its allocation.
    pub fn resize(&mut self, n: usize) {
        for column in &mut self.rgb {
            column.resize(n, 0.0);
        }
    }

    /// The value of pair `i`.
    pub fn get(&self, i: usize) -> Vec3 {
        Vec3::new(self.rgb[0][i], self.rgb[1][i], self.rgb[2][i])
    }

    /// The number of values (the shortest column's length).
    pub fn len(&self) -> usize {
        self.rgb.iter().map(Vec::len).min().unwrap_or(0)
    }

    /// Whether there is no value.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Three columns as `x, y, z` triples into `out` (NumPy's `(N, 3)` layout), as many as all
/// hold; compiled for the widest vector unit ([`run_widest`]).
pub fn write_triples(columns: &[Vec<f32>; 3], out: &mut [f32]) {
    run_widest(WriteTriples { columns, out });
}

/// [`write_triples`]' loop.
struct WriteTriples<'a> {
    columns: &'a [Vec<f32>; 3],
    out: &'a mut [f32],
}

impl VectorLoop for WriteTriples<'_> {
    #[inline(always)]
    fn run(self) {
        let [x, y, z] = self.columns;
        let (triples, _) = self.out.as_chunks_mut::<3>();
        for (((o, &x), &y), &z) in triples.iter_mut().zip(x).zip(y).zip(z) {
            *o = [x, y, z];
        }
    }
}

/// A formula over unit pairs above the horizon, as the loops here call it: any
/// `Fn(Vec3, Vec3) -> Vec3`, or a model's own `eval_local` through [`EvalLocal`].
pub trait PairFormula {
    fn eval(&self, l: Vec3, v: Vec3) -> Vec3;
}

impl<F: Fn(Vec3, Vec3) -> Vec3> PairFormula for F {
    #[inline(always)]
    fn eval(&self, l: Vec3, v: Vec3) -> Vec3 {
        self(l, v)
    }
}

/// A model's [`crate::Brdf::eval_local`] as a [`PairFormula`], with no closure in between: a
/// model that marks its `eval_local` `#[inline(always)]` is then inlined into the loop, and
/// vectorised, however long its formula (a closure's body is inlined only when LLVM finds it
/// short).
pub struct EvalLocal<'a, B: ?Sized>(pub &'a B);

impl<B: crate::Brdf + ?Sized> PairFormula for EvalLocal<'_, B> {
    #[inline(always)]
    fn eval(&self, l: Vec3, v: Vec3) -> Vec3 {
        self.0.eval_local(l, v)
    }
}

/// A power function `x^y` (`x ≥ 0`) for a [`PowerFormula`]: [`LibmPow`] or [`VectorPow`]. A
/// type rather than a function value, so that the loops here inline it (a function passed as
/// an `Fn` value reached them through a call, and the loop stayed scalar).
pub trait Power {
    fn pow(x: f32, y: f32) -> f32;
}

/// libm's `powf`: correctly rounded and fast one value at a time; calls do not vectorise.
pub struct LibmPow;

impl Power for LibmPow {
    #[inline(always)]
    fn pow(x: f32, y: f32) -> f32 {
        x.powf(y)
    }
}

/// [`crate::vector_math::pow`]: within `(2 + |y ln x|)` ulp, and vectorises.
pub struct VectorPow;

impl Power for VectorPow {
    #[inline(always)]
    fn pow(x: f32, y: f32) -> f32 {
        crate::vector_math::pow(x, y)
    }
}

/// A model formula written once over its power function, for the models whose lobe is a
/// cosine raised to a parameter (Phong, Lafortune, Ashikhmin-Shirley): their pair-by-pair
/// `eval_local` uses [`LibmPow`], and their columns [`VectorPow`] through [`WithVectorPow`].
/// The two agree within `pow`'s error, `(2 + |y ln x|)` ulp (tested for every such model), not
/// bit for bit: with the vector form, Phong's `f` took 1.5 to 1.7 times as long per pair.
pub trait PowerFormula {
    fn eval_with_pow<P: Power>(&self, l: Vec3, v: Vec3) -> Vec3;
}

/// A [`PowerFormula`] with [`VectorPow`], as a [`PairFormula`] for the loops here (inlined as
/// [`EvalLocal`] is).
pub struct WithVectorPow<'a, B: ?Sized>(pub &'a B);

impl<B: PowerFormula + ?Sized> PairFormula for WithVectorPow<'_, B> {
    #[inline(always)]
    fn eval(&self, l: Vec3, v: Vec3) -> Vec3 {
        self.0.eval_with_pow::<VectorPow>(l, v)
    }
}

/// The evaluation methods of a `Brdf` whose formula is a [`PowerFormula`], written inside its
/// `impl Brdf` block: `eval_local` with [`LibmPow`]; `f_columns`, `f_triples` and
/// `eval_local_columns` with [`VectorPow`] (through [`WithVectorPow`]).
macro_rules! power_formula_evaluation {
    () => {
        /// With libm's `powf` ([`crate::columns::LibmPow`]).
        #[inline]
        fn eval_local(&self, l: glam::Vec3, v: glam::Vec3) -> glam::Vec3 {
            crate::columns::PowerFormula::eval_with_pow::<crate::columns::LibmPow>(self, l, v)
        }

        /// With [`crate::vector_math::pow`], which vectorises ([`crate::columns::VectorPow`]).
        fn f_columns(
            &self,
            pairs: &crate::columns::PairColumns,
            out: &mut crate::columns::RgbColumns,
        ) {
            crate::columns::eval_columns(pairs, out, crate::columns::WithVectorPow(self));
        }

        /// With [`crate::vector_math::pow`], as `f_columns`.
        fn f_triples(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [[f32; 3]]) {
            crate::columns::eval_triples(l, v, out, crate::columns::WithVectorPow(self));
        }

        fn eval_local_columns(
            &self,
            pairs: &crate::columns::PairColumns,
            out: &mut crate::columns::RgbColumns,
        ) {
            crate::columns::eval_columns_unguarded(pairs, out, crate::columns::WithVectorPow(self));
        }
    };
}
pub(crate) use power_formula_evaluation;

/// The loop for any vector width: `out[i] = eval(L_i, V_i)` over the pairs both hold, with
/// [`crate::Brdf::f`]'s guards around `eval` when `GUARDED` (see [`eval_columns`]), `eval`
/// alone on the pairs as given otherwise (see [`eval_columns_unguarded`]).
#[inline(always)]
fn eval_portable<const GUARDED: bool>(
    pairs: &PairColumns,
    out: &mut RgbColumns,
    eval: &impl PairFormula,
) {
    let n = pairs.len().min(out.len());
    let [lx, ly, lz] = &pairs.l;
    let [vx, vy, vz] = &pairs.v;
    let (lx, ly, lz, vx, vy, vz) = (&lx[..n], &ly[..n], &lz[..n], &vx[..n], &vy[..n], &vz[..n]);
    let [r, g, b] = &mut out.rgb;
    let (r, g, b) = (&mut r[..n], &mut g[..n], &mut b[..n]);
    for i in 0..n {
        let l = Vec3::new(lx[i], ly[i], lz[i]);
        let v = Vec3::new(vx[i], vy[i], vz[i]);
        let value = pair_value::<GUARDED>(l, v, eval);
        r[i] = value.x;
        g[i] = value.y;
        b[i] = value.z;
    }
}

/// One pair's value in the loops over pairs, columns or triples alike (so that both compute
/// the same numbers): [`guarded`] when `GUARDED`, `eval` on the pair as given otherwise.
#[inline(always)]
fn pair_value<const GUARDED: bool>(l: Vec3, v: Vec3, eval: &impl PairFormula) -> Vec3 {
    if GUARDED {
        guarded(l, v, eval)
    } else {
        eval.eval(l, v)
    }
}

/// [`crate::Brdf::f`] of a model whose `eval_local` is `eval`, without a branch.
#[inline(always)]
fn guarded(l: Vec3, v: Vec3, eval: &impl PairFormula) -> Vec3 {
    // glam's `try_normalize`, without its branch.
    let (rl, rv) = (l.length_recip(), v.length_recip());
    let (l, v) = (l * rl, v * rv);
    let valid = rl.is_finite() & (rl > 0.0) & rv.is_finite() & (rv > 0.0);
    let above = (l.z > 0.0) & (v.z > 0.0);
    let value = eval.eval(l, v);
    let keep = valid & above & value.is_finite();
    if keep {
        value.max(Vec3::ZERO)
    } else {
        Vec3::ZERO
    }
}

/// A loop to be compiled for the widest vector unit the CPU has ([`run_widest`]): its `run`,
/// marked `#[inline(always)]`, is inlined into a function compiled for that unit.
pub trait VectorLoop {
    fn run(self);
}

/// `work.run()` compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_avx2(work: impl VectorLoop) {
    work.run();
}

/// `work.run()` compiled for AVX-512.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn run_avx512(work: impl VectorLoop) {
    work.run();
}

/// `work.run()` compiled for the widest vector unit this CPU has, chosen at run time: the
/// columns' loops ([`eval_columns`], [`crate::sampling::columns`]).
#[inline(always)]
pub fn run_widest(work: impl VectorLoop) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the CPU supports AVX-512F, checked just above.
        unsafe { run_avx512(work) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2, checked just above.
        unsafe { run_avx2(work) };
        return;
    }
    work.run();
}

/// [`eval_portable`] as a [`VectorLoop`].
struct EvalLoop<'a, E, const GUARDED: bool> {
    pairs: &'a PairColumns,
    out: &'a mut RgbColumns,
    eval: E,
}

impl<E: PairFormula, const GUARDED: bool> VectorLoop for EvalLoop<'_, E, GUARDED> {
    #[inline(always)]
    fn run(self) {
        eval_portable::<GUARDED>(self.pairs, self.out, &self.eval);
    }
}

/// [`eval_triples_portable`] as a [`VectorLoop`].
struct EvalTriplesLoop<'a, E, const GUARDED: bool> {
    l: &'a [[f32; 3]],
    v: &'a [[f32; 3]],
    out: &'a mut [[f32; 3]],
    eval: E,
}

impl<E: PairFormula, const GUARDED: bool> VectorLoop for EvalTriplesLoop<'_, E, GUARDED> {
    #[inline(always)]
    fn run(self) {
        eval_triples_portable::<GUARDED>(self.l, self.v, self.out, &self.eval);
    }
}

/// [`eval_portable`]'s loop over pairs held as triples: `out[i] = eval(l[i], v[i])`, the
/// same arithmetic on each pair, so the same values bit for bit; the rows are read and written
/// where they lie (the compiler loads and stores them as interleaved groups).
#[inline(always)]
fn eval_triples_portable<const GUARDED: bool>(
    l: &[[f32; 3]],
    v: &[[f32; 3]],
    out: &mut [[f32; 3]],
    eval: &impl PairFormula,
) {
    for ((o, l), v) in out.iter_mut().zip(l).zip(v) {
        let value = pair_value::<GUARDED>(Vec3::from_array(*l), Vec3::from_array(*v), eval);
        *o = value.to_array();
    }
}

/// The loop over `data` compiled for the widest vector unit this CPU has.
#[inline(always)]
fn eval_dispatch<const GUARDED: bool>(data: PairsAndValues<'_>, eval: impl PairFormula) {
    match data {
        PairsAndValues::Columns(pairs, out) => {
            run_widest(EvalLoop::<_, GUARDED> { pairs, out, eval });
        }
        PairsAndValues::Triples(l, v, out) => {
            run_widest(EvalTriplesLoop::<_, GUARDED> { l, v, out, eval });
        }
    }
}

/// The pairs a loop over pairs reads and where it writes their values: structure-of-arrays
/// columns ([`crate::Brdf::f_columns`]), or `x, y, z` triples in the layout of NumPy's `(N, 3)`
/// arrays ([`crate::Brdf::f_triples`]: `l`, `v`, then `out`). A model's formula written over
/// this is written once for both ([`Guards::run`]). Pairs beyond the shortest of the slices
/// are left alone.
pub enum PairsAndValues<'a> {
    Columns(&'a PairColumns, &'a mut RgbColumns),
    Triples(&'a [[f32; 3]], &'a [[f32; 3]], &'a mut [[f32; 3]]),
}

/// `out[i] = f(L_i, V_i)` for a model whose `eval_local` is `eval` (unit directions strictly
/// above the horizon in, sr⁻¹ out): `L` and `V` normalised, zero where either is zero, not
/// finite or at or below the horizon, zero where the value is not finite, negative values
/// clamped, exactly as [`crate::Brdf::f`]. Pairs beyond the shorter of the two lengths are
/// left alone.
#[inline(always)]
pub fn eval_columns(pairs: &PairColumns, out: &mut RgbColumns, eval: impl PairFormula) {
    run_widest(EvalLoop::<_, true> { pairs, out, eval });
}

/// [`eval_columns`] over pairs held as triples ([`crate::Brdf::f_triples`]): `out[i] =
/// f(l[i], v[i])`, the same guards and arithmetic, so the same values bit for bit, as many as
/// all three slices hold.
#[inline(always)]
pub fn eval_triples(l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [[f32; 3]], eval: impl PairFormula) {
    run_widest(EvalTriplesLoop::<_, true> { l, v, out, eval });
}

/// `out[i] = eval(L_i, V_i)` in [`eval_columns`]' loop, compiled alike, but with the pairs
/// passed as they are: no normalisation, no horizon or finiteness guard, no clamp. For pairs
/// already unit and strictly above the horizon (anything else gives `eval`'s value there,
/// NaN included); [`crate::Brdf::eval_local_columns`] runs it to time a model's arithmetic
/// alone. Pairs beyond the shorter of the two lengths are left alone.
#[inline(always)]
pub fn eval_columns_unguarded(pairs: &PairColumns, out: &mut RgbColumns, eval: impl PairFormula) {
    run_widest(EvalLoop::<_, false> { pairs, out, eval });
}

/// Which loop over pairs runs a model's formula: the one with [`crate::Brdf::f`]'s guards
/// ([`eval_columns`], [`eval_triples`]), or the one that passes the pairs as they are
/// ([`eval_columns_unguarded`], the arithmetic floor); for code that builds the same formula
/// for both ([`crate::model::HalfVectorLobe::diffuse_plus`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Guards {
    /// [`eval_columns`]: normalisation, horizon and finiteness guards, clamp.
    Brdf,
    /// [`eval_columns_unguarded`]: none of them, for unit pairs above the horizon.
    None,
}

impl Guards {
    /// `eval` over `data`'s pairs into its values in this loop.
    #[inline(always)]
    pub fn run(self, data: PairsAndValues<'_>, eval: impl PairFormula) {
        match self {
            Guards::Brdf => eval_dispatch::<true>(data, eval),
            Guards::None => eval_dispatch::<false>(data, eval),
        }
    }
}

/// [`crate::Brdf::f`] pair by pair into columns: for models whose formula calls `powf`, `exp`,
/// `acos` or `atan2`, or branches on values known only at run time, where the vectorised loop
/// would be slower than this one (their `f_columns` says so).
pub fn by_pairs<B: crate::Brdf + ?Sized>(model: &B, pairs: &PairColumns, out: &mut RgbColumns) {
    let n = pairs.len().min(out.len());
    for i in 0..n {
        let l = Vec3::new(pairs.l[0][i], pairs.l[1][i], pairs.l[2][i]);
        let v = Vec3::new(pairs.v[0][i], pairs.v[1][i], pairs.v[2][i]);
        let value = model.f(l, v);
        out.rgb[0][i] = value.x;
        out.rgb[1][i] = value.y;
        out.rgb[2][i] = value.z;
    }
}

/// [`crate::Brdf::f`] pair by pair over triples: [`by_pairs`] for [`crate::Brdf::f_triples`].
pub fn by_triples<B: crate::Brdf + ?Sized>(
    model: &B,
    l: &[[f32; 3]],
    v: &[[f32; 3]],
    out: &mut [[f32; 3]],
) {
    for ((o, l), v) in out.iter_mut().zip(l).zip(v) {
        *o = model
            .f(Vec3::from_array(*l), Vec3::from_array(*v))
            .to_array();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::REGISTRY;
    use crate::models::parameter_sweep::sweep;
    use crate::sampling::random::uniform_pair;

    /// Pairs over the sphere (half of them below the horizon), plus zero, huge, tiny and
    /// non-finite vectors.
    fn pairs() -> Vec<(Vec3, Vec3)> {
        let direction = |k: u32, d: u32| {
            let u = uniform_pair(5, d, k, 0);
            crate::sampling::uniform_sphere(u) * (0.5 + 2.0 * uniform_pair(5, d, k, 1)[0])
        };
        let mut pairs: Vec<(Vec3, Vec3)> = (0..2000)
            .map(|k| {
                (
                    direction(k, 0),
                    direction(k, 1).with_z(direction(k, 1).z.abs()),
                )
            })
            .collect();
        let z = Vec3::Z;
        pairs.extend([
            (Vec3::ZERO, z),
            (z, Vec3::ZERO),
            (Vec3::splat(f32::NAN), z),
            (Vec3::new(f32::INFINITY, 0.0, 1.0), z),
            (Vec3::new(1e30, 0.0, 1e30), z),
            (Vec3::new(1e-30, 0.0, 1e-30), z),
            (Vec3::new(1.0, 0.0, 0.0), z),
            (z, z),
        ]);
        pairs
    }

    /// Bit for bit, but for the two-piece lobes (`f416`, `fab`), whose columns run `batch`'s
    /// branch-free form, and the [`PowerFormula`] models, whose columns run
    /// [`crate::vector_math::pow`]: within float rounding there. `pow`'s error is at most
    /// `(2 + |y ln x|)` ulp, and `|y ln x| ≤ 87.3` where `x^y` is a normal float: 90 ulp, or
    /// `1.1 · 10⁻⁵` of the value.
    fn agrees(id: &str, columns: Vec3, f: Vec3) -> bool {
        if matches!(id, "f416" | "fab") {
            (columns - f).abs().max_element() <= 1e-6 * f.max_element() + 1e-7
        } else if matches!(id, "phong" | "lafortune" | "ashikhmin_shirley") {
            (columns - f).abs().max_element() <= 1.1e-5 * f.max_element() + 1e-30
        } else {
            columns.to_array().map(f32::to_bits) == f.to_array().map(f32::to_bits)
        }
    }

    /// Columns agree with `f` ([`agrees`]) for every parameter set of the models' sweep
    /// (`models::parameter_sweep`: every choice jointly, each float over its range).
    #[test]
    fn every_models_columns_equal_f() {
        let pairs = pairs();
        let columns = PairColumns::from_pairs(&pairs);
        assert_eq!(columns.len(), pairs.len());
        for info in REGISTRY {
            for (params, model) in sweep(info).models {
                let mut out = RgbColumns::zeros(pairs.len());
                model.f_columns(&columns, &mut out);
                for (i, &(l, v)) in pairs.iter().enumerate() {
                    let (f, c) = (model.f(l, v), out.get(i));
                    assert!(
                        agrees(info.id, c, f),
                        "{} {params:?} at l={l} v={v}: columns {c} vs f {f}",
                        info.id
                    );
                }
            }
        }
    }

    /// Triples give every model's columns bit for bit (the same loop body on each pair), for
    /// every parameter set of the sweep; values past the shortest slice are left alone.
    #[test]
    fn every_models_triples_equal_its_columns() {
        let pairs = pairs();
        let columns = PairColumns::from_pairs(&pairs);
        let (l, v): (Vec<[f32; 3]>, Vec<[f32; 3]>) = pairs
            .iter()
            .map(|(l, v)| (l.to_array(), v.to_array()))
            .unzip();
        for info in REGISTRY {
            for (params, model) in sweep(info).models {
                let mut want = RgbColumns::zeros(pairs.len());
                model.f_columns(&columns, &mut want);
                let mut got = vec![[-1.0; 3]; pairs.len() + 1];
                model.f_triples(&l, &v, &mut got);
                for (i, got) in got[..pairs.len()].iter().enumerate() {
                    let want = want.get(i).to_array();
                    assert_eq!(
                        got.map(f32::to_bits),
                        want.map(f32::to_bits),
                        "{} {params:?} at {:?}: triples {got:?} vs columns {want:?}",
                        info.id,
                        pairs[i]
                    );
                }
                assert_eq!(got[pairs.len()], [-1.0; 3], "{}", info.id);
            }
        }
    }

    /// The unguarded loop passes the pairs as they are: a model's own `eval_local` on unit
    /// pairs above the horizon ([`agrees`]), over the same sweep.
    #[test]
    fn every_models_local_columns_equal_eval_local() {
        let pairs: Vec<(Vec3, Vec3)> = pairs()
            .into_iter()
            .filter_map(|(l, v)| {
                let above = |d: Vec3| d.try_normalize().filter(|d| d.z > 0.0);
                Some((above(l)?, above(v)?))
            })
            .collect();
        let columns = PairColumns::from_pairs(&pairs);
        for info in REGISTRY {
            for (params, model) in sweep(info).models {
                let mut out = RgbColumns::zeros(pairs.len());
                model.eval_local_columns(&columns, &mut out);
                for (i, &(l, v)) in pairs.iter().enumerate() {
                    let (want, got) = (model.eval_local(l, v), out.get(i));
                    assert!(
                        agrees(info.id, got, want),
                        "{} {params:?} at l={l} v={v}: {got} vs {want}",
                        info.id
                    );
                }
            }
        }
    }

    #[test]
    fn xyz_triples_go_in_and_rgb_triples_come_out() {
        let pairs = [
            (Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)),
            (Vec3::new(7.0, 8.0, 9.0), Vec3::new(10.0, 11.0, 12.0)),
        ];
        let flat = |d: &dyn Fn(&(Vec3, Vec3)) -> Vec3| -> Vec<f32> {
            pairs.iter().flat_map(|p| d(p).to_array()).collect()
        };
        let (l, v) = (flat(&|p| p.0), flat(&|p| p.1));
        assert_eq!(
            PairColumns::from_xyz(&l, &v),
            PairColumns::from_pairs(&pairs)
        );
        // A partial triple and a longer array are cut to the common whole pairs.
        assert_eq!(PairColumns::from_xyz(&l[..5], &v).len(), 1);
        let mut values = RgbColumns::zeros(2);
        values.rgb = [vec![1.0, 4.0], vec![2.0, 5.0], vec![3.0, 6.0]];
        let mut out = [0.0; 7];
        values.write_rgb(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.0]);
    }

    #[test]
    fn mismatched_lengths_touch_only_the_common_pairs() {
        let mut columns = PairColumns::from_pairs(&[(Vec3::Z, Vec3::Z); 4]);
        columns.v[2].truncate(3);
        let mut out = RgbColumns::zeros(5);
        out.rgb[0][4] = 7.0;
        eval_columns(&columns, &mut out, |_: Vec3, _: Vec3| Vec3::ONE);
        assert_eq!(out.get(2), Vec3::ONE);
        assert_eq!(out.get(3), Vec3::ZERO);
        assert_eq!(out.rgb[0][4], 7.0);
        eval_columns_unguarded(&columns, &mut out, |l: Vec3, v: Vec3| l + v);
        assert_eq!(out.get(2), Vec3::new(0.0, 0.0, 2.0));
        assert_eq!(out.get(3), Vec3::ZERO);
        assert_eq!(out.rgb[0][4], 7.0);
        assert!(PairColumns::default().is_empty() && RgbColumns::default().is_empty());
    }
}
