//! A model's sampler over many draws at once, in structure-of-arrays form ([`DrawColumns`] in,
//! [`SampleColumns`] out): [`crate::Brdf::sample_columns`], which [`sample_plan_columns`]
//! runs for every model that states its sampler as a [`SamplingPlan`].
//!
//! The plan is executed in three loops over the columns, each compiled for the widest vector
//! unit the CPU has ([`crate::columns::run_widest`]):
//! 1. the views normalised and checked as [`crate::Brdf::sample`] checks them, and the
//!    mixture's selection probability per view ([`SamplingPlan::mixture`]);
//! 2. the direction drawn, then (a second pass) its density, by the very code of the scalar sampler
//!    ([`SamplingPlan::sample_with`], [`SamplingPlan::pdf_with`], as
//!    [`crate::model::sample_towards`] normalises), with the strategy fixed for the loop and
//!    the transcendental functions of [`Vectorised`] instead of libm's, so the loop vectorises;
//! 3. `f(L, V)` of every draw by the model's own [`crate::Brdf::f_columns`], and the weights
//!    `f cos θ_L / pdf` with [`Sample::new`]'s checks.
//!
//! The results equal the scalar sampler's within those functions' rounding (a few ulp, see
//! [`crate::vector_math`]); the tests compare them draw by draw for every model. Every strategy
//! runs in these loops; the tabulated one keeps libm's functions and its table lookups, so its
//! loop is batched but not vectorised. Models that override [`crate::Brdf::sample_local`] draw
//! one sample at a time ([`sample_by_draws`]).
//!
//! [`crate::Brdf::sample_rows`] ([`sample_plan_rows`]) runs the same loops on draws held as
//! rows ([`DrawRows`]: loop 1 reads the views' rows, loop 2 the uniform numbers copied into
//! spare columns, `uniform_columns`) and writes loop 3's results as rows ([`SampleRows`]);
//! the columns between the loops are the caller's scratch. Loops 1 and 3 are each one per-draw
//! function (`unit_view_and_mixture`, `weighed`) run by a loop for each layout, and loop 2
//! reads columns in both, so both layouts give the same numbers bit for bit.
//!
//! [`crate::Brdf::pdf_columns`] ([`pdf_plan_columns`]) evaluates the plan's density over
//! columns of pairs in two such loops (the mixture per view, then the density), as
//! [`crate::Brdf::pdf`] does pair by pair ([`pdf_by_pairs`]); [`crate::Brdf::pdf_rows`]
//! ([`pdf_plan_rows`]) runs them on pairs held as rows.

use super::half_vector::{HalfVectorDensity, reflect};
use super::mixture::LobeMixture;
use super::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use super::{Sample, clamp_unit};
use crate::Brdf;
use crate::columns::{PairColumns, RgbColumns, VectorLoop, run_widest};
use crate::geometry::unit_or_zero;
use crate::lobe::CosinePower;
use crate::vector_math::Vectorised;
use glam::Vec3;

/// `$run` called with a closure that makes the plan's strategy `$strategy` anew (its variant,
/// and a half-vector density's variant, a constant of the loop `$run` builds, so that the loop
/// has no branch on it and vectorises).
macro_rules! with_fixed_strategy {
    ($strategy:expr, |$fixed:ident| $run:expr) => {
        match $strategy {
            SpecularStrategy::Diffuse => {
                let $fixed = || SpecularStrategy::Diffuse;
                $run
            }
            SpecularStrategy::GgxVisible { alpha } => {
                let $fixed = move || SpecularStrategy::GgxVisible { alpha };
                $run
            }
            SpecularStrategy::HalfVector(HalfVectorDensity::Power { n }) => {
                let $fixed = move || SpecularStrategy::HalfVector(HalfVectorDensity::Power { n });
                $run
            }
            SpecularStrategy::HalfVector(HalfVectorDensity::CosinePower(s))
                if s.members() == F416_MEMBERS =>
            {
                let $fixed = move || {
                    SpecularStrategy::HalfVector(HalfVectorDensity::CosinePower(
                        s.with_known_members(F416_MEMBERS),
                    ))
                };
                $run
            }
            SpecularStrategy::HalfVector(HalfVectorDensity::CosinePower(s)) => {
                let $fixed =
                    move || SpecularStrategy::HalfVector(HalfVectorDensity::CosinePower(s));
                $run
            }
            SpecularStrategy::HalfVector(HalfVectorDensity::Schlick { n }) => {
                let $fixed = move || SpecularStrategy::HalfVector(HalfVectorDensity::Schlick { n });
                $run
            }
            SpecularStrategy::HalfVector(HalfVectorDensity::Rayleigh { n }) => {
                let $fixed =
                    move || SpecularStrategy::HalfVector(HalfVectorDensity::Rayleigh { n });
                $run
            }
            SpecularStrategy::Beckmann { alpha_x, alpha_y } => {
                let $fixed = move || SpecularStrategy::Beckmann { alpha_x, alpha_y };
                $run
            }
            SpecularStrategy::AshikhminShirley { nu, nv } => {
                let $fixed = move || SpecularStrategy::AshikhminShirley { nu, nv };
                $run
            }
            SpecularStrategy::MirrorLobe { n } => {
                let $fixed = move || SpecularStrategy::MirrorLobe { n };
                $run
            }
            SpecularStrategy::Tabulated(table) => {
                let $fixed = move || SpecularStrategy::Tabulated(table);
                $run
            }
        }
    };
}

/// The members of the paper's `f_416` (`f_4` near the peak, `f_16` beyond): where a plan's
/// cosine-power sampler has them, [`with_fixed_strategy`] makes them constants of the loop too
/// (each member's squarings are otherwise selected one by one, [`CosinePower::eval_x_by_value`],
/// about a nanosecond of `f416`'s 10 a sample).
const F416_MEMBERS: (CosinePower, CosinePower) = (CosinePower::A4, CosinePower::A16);

/// `$run` called with a closure that makes the plan's view factor `$factor` anew (its variant
/// a constant of the loop, as [`with_fixed_strategy`]).
macro_rules! with_fixed_view_factor {
    ($factor:expr, |$fixed:ident| $run:expr) => {
        match $factor {
            ViewFactor::One => {
                let $fixed = || ViewFactor::One;
                $run
            }
            ViewFactor::Schlick { f0 } => {
                let $fixed = move || ViewFactor::Schlick { f0 };
                $run
            }
            ViewFactor::Dielectric { ior } => {
                let $fixed = move || ViewFactor::Dielectric { ior };
                $run
            }
            ViewFactor::MirrorLobe { n } => {
                let $fixed = move || ViewFactor::MirrorLobe { n };
                $run
            }
        }
    };
}

/// `n` draws: the view `V` (three columns, any length or direction: checked as
/// [`crate::Brdf::sample`] checks it) and the two uniform numbers `u` (clamped to `[0, 1]`, NaN
/// read as 0).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrawColumns {
    pub v: [Vec<f32>; 3],
    pub u: [Vec<f32>; 2],
}

impl DrawColumns {
    /// The columns of `draws`.
    pub fn from_draws(draws: &[(Vec3, [f32; 2])]) -> Self {
        let mut columns = Self::default();
        columns.resize(draws.len());
        for (i, (v, u)) in draws.iter().enumerate() {
            for (column, x) in columns.v.iter_mut().zip(v.to_array()) {
                column[i] = x;
            }
            for (column, &x) in columns.u.iter_mut().zip(u) {
                column[i] = x;
            }
        }
        columns
    }

    /// Every column cut or padded with zeros to `n` draws, keeping its allocation.
    pub fn resize(&mut self, n: usize) {
        for column in self.v.iter_mut().chain(&mut self.u) {
            column.resize(n, 0.0);
        }
    }

    /// The number of draws (the shortest column's length).
    pub fn len(&self) -> usize {
        self.v
            .iter()
            .chain(&self.u)
            .map(Vec::len)
            .min()
            .unwrap_or(0)
    }

    /// Whether there is no draw.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn view(&self, i: usize) -> Vec3 {
        Vec3::new(self.v[0][i], self.v[1][i], self.v[2][i])
    }
}

/// `n` draws held as rows, read where they lie (the layout of NumPy's `(N, 3)` and `(N, 2)`
/// arrays): `v[i]` the view and `u[i]` the two uniform numbers, as [`DrawColumns`] holds them.
#[derive(Clone, Copy, Debug)]
pub struct DrawRows<'a> {
    pub v: &'a [[f32; 3]],
    pub u: &'a [[f32; 2]],
}

impl DrawRows<'_> {
    /// The number of draws (the shorter slice's length).
    pub fn len(&self) -> usize {
        self.v.len().min(self.u.len())
    }

    /// Whether there is no draw.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The samples of `n` draws as rows, written where they lie: `l[i]`, `pdf[i]` and `weight[i]`
/// as [`SampleColumns`] holds them (zero in all three where [`crate::Brdf::sample`] gives
/// `None`).
#[derive(Debug)]
pub struct SampleRows<'a> {
    pub l: &'a mut [[f32; 3]],
    pub pdf: &'a mut [f32],
    pub weight: &'a mut [[f32; 3]],
}

impl SampleRows<'_> {
    /// The number of samples there is room for.
    pub fn len(&self) -> usize {
        self.l.len().min(self.pdf.len()).min(self.weight.len())
    }

    /// Whether there is room for none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn set(&mut self, i: usize, sample: Option<Sample>) {
        let (l, pdf, weight) = parts_or_zero(sample);
        (self.l[i], self.pdf[i], self.weight[i]) = (l.to_array(), pdf, weight.to_array());
    }
}

/// A sample's direction, density and weight, all three zero for `None`: how both layouts
/// store a draw that gives no sample.
fn parts_or_zero(sample: Option<Sample>) -> (Vec3, f32, Vec3) {
    sample.map_or((Vec3::ZERO, 0.0, Vec3::ZERO), |s| (s.l, s.pdf, s.weight))
}

/// Where the plan's loops read a batch's draws.
#[derive(Clone, Copy)]
enum Draws<'a> {
    Columns(&'a DrawColumns),
    Rows(DrawRows<'a>),
}

/// The samples of `n` draws: where [`crate::Brdf::sample`] gives a [`Sample`], its direction in
/// `pairs.l`, its density in `pdf` and its weight in `weight`; zero in all three where it gives
/// `None`. `pairs.v` holds the normalised views (scratch of the columns' evaluation of `f`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SampleColumns {
    pub pairs: PairColumns,
    pub pdf: Vec<f32>,
    pub weight: RgbColumns,
}

impl SampleColumns {
    /// Room for `n` samples.
    pub fn zeros(n: usize) -> Self {
        let mut out = Self::default();
        out.resize(n);
        out
    }

    /// Every column cut or padded with zeros to `n` samples, keeping its allocation.
    pub fn resize(&mut self, n: usize) {
        self.pairs.resize(n);
        self.pdf.resize(n, 0.0);
        self.weight.resize(n);
    }

    /// The number of samples there is room for.
    pub fn len(&self) -> usize {
        self.pairs.len().min(self.pdf.len()).min(self.weight.len())
    }

    /// Whether there is room for none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Sample `i`, or `None` where none was drawn.
    pub fn get(&self, i: usize) -> Option<Sample> {
        let l = self.pairs.l.each_ref().map(|c| c[i]);
        (self.pdf[i] > 0.0).then(|| Sample {
            l: Vec3::from_array(l),
            pdf: self.pdf[i],
            weight: self.weight.get(i),
        })
    }

    fn set(&mut self, i: usize, v: Vec3, sample: Option<Sample>) {
        let (l, pdf, weight) = parts_or_zero(sample);
        for k in 0..3 {
            self.pairs.l[k][i] = l[k];
            self.pairs.v[k][i] = v[k];
            self.weight.rgb[k][i] = weight[k];
        }
        self.pdf[i] = pdf;
    }
}

/// [`crate::Brdf::sample`] draw by draw into columns: the fallback for strategies without a
/// vectorising form and for models that override `sample_local`.
pub fn sample_by_draws<B: Brdf + ?Sized>(model: &B, draws: &DrawColumns, out: &mut SampleColumns) {
    for i in 0..draws.len().min(out.len()) {
        let v = draws.view(i);
        let u = [draws.u[0][i], draws.u[1][i]];
        out.set(i, unit_or_zero(v), model.sample(v, u));
    }
}

/// [`crate::Brdf::sample`] draw by draw from rows into rows: the fallback of
/// [`crate::Brdf::sample_rows`] for the models whose `sample_columns` is [`sample_by_draws`].
pub fn sample_rows_by_draws<B: Brdf + ?Sized>(
    model: &B,
    draws: DrawRows<'_>,
    mut out: SampleRows<'_>,
) {
    for i in 0..draws.len().min(out.len()) {
        let v = Vec3::from_array(draws.v[i]);
        out.set(i, model.sample(v, draws.u[i]));
    }
}

/// [`crate::Brdf::sample`] over columns for a model sampled by its [`SamplingPlan`] (the
/// default [`crate::Brdf::sample_columns`]; see the module's documentation). Draws beyond the
/// shorter of `draws` and `out` are left alone.
pub fn sample_plan_columns<B: Brdf + ?Sized>(
    model: &B,
    draws: &DrawColumns,
    out: &mut SampleColumns,
) {
    let n = draws.len().min(out.len());
    sample_plan(model, Draws::Columns(draws), out, n, None);
}

/// [`sample_plan_columns`] over draws held as rows, into rows (the default
/// [`crate::Brdf::sample_rows`]): the same loops, with loops 1 and 2 reading the rows and loop
/// 3 writing its results as rows; `scratch` holds the columns between the loops (resized to
/// the batch). Draws beyond the shortest of the five slices are left alone.
pub fn sample_plan_rows<B: Brdf + ?Sized>(
    model: &B,
    draws: DrawRows<'_>,
    out: SampleRows<'_>,
    scratch: &mut SampleColumns,
) {
    let n = draws.len().min(out.len());
    scratch.resize(n);
    sample_plan(model, Draws::Rows(draws), scratch, n, Some(out));
}

/// The plan's three loops over `n` draws (see the module's documentation): the samples left in
/// `out`, or written to `rows` where given (`out` then scratch).
fn sample_plan<B: Brdf + ?Sized>(
    model: &B,
    draws: Draws<'_>,
    out: &mut SampleColumns,
    n: usize,
    rows: Option<SampleRows<'_>>,
) {
    let plan = model.sampling_plan();
    views_and_mixtures(&plan, draws, out, n);
    let u = uniform_columns(draws, &mut out.weight.rgb, n);
    if all_specular(&out.pdf[..n]) {
        directions::<true>(&plan, u, &mut out.pairs, &mut out.pdf, n);
    } else {
        directions::<false>(&plan, u, &mut out.pairs, &mut out.pdf, n);
    }
    // `f_columns`, not `eval_local_columns` on pairs that are unit already: renormalising
    // them, as `f` does, moves a value severalfold where `L` is nearly `−V` at a grazing view
    // (Cook-Torrance at roughness 0.05) or where a lobe ends (`f_4`'s support at n = 500).
    model.f_columns(&out.pairs, &mut out.weight);
    run_widest(Weights { out, n, rows });
}

/// [`crate::Brdf::pdf`] pair by pair into `out` (`out[i]` the density of drawing `pairs.l[i]`
/// for `pairs.v[i]`): the fallback for models that override `pdf_local`.
pub fn pdf_by_pairs<B: Brdf + ?Sized>(model: &B, pairs: &PairColumns, out: &mut [f32]) {
    for (i, p) in out.iter_mut().enumerate().take(pairs.len()) {
        let [l, v] = [&pairs.l, &pairs.v].map(|c| Vec3::new(c[0][i], c[1][i], c[2][i]));
        *p = model.pdf(v, l);
    }
}

/// [`crate::Brdf::pdf`] over columns for a model sampled by its [`SamplingPlan`] (the default
/// [`crate::Brdf::pdf_columns`]): `out[i]` the density (sr⁻¹) of drawing `pairs.l[i]` for
/// `pairs.v[i]` (any lengths; zero for a zero, non-finite or below-horizon vector), in two loops:
/// the mixture's probability per view, then the plan's density
/// ([`SamplingPlan::pdf_with`] with [`Vectorised`]). Pairs beyond the shorter of `pairs` and
/// `out` are left alone.
pub fn pdf_plan_columns<B: Brdf + ?Sized>(model: &B, pairs: &PairColumns, out: &mut [f32]) {
    let n = pairs.len().min(out.len());
    pdf_plan(model, Pairs::Columns(pairs), &mut out[..n]);
}

/// [`pdf_plan_columns`] over pairs held as rows (`l[i]`, `v[i]`: the default
/// [`crate::Brdf::pdf_rows`]): the same loops, reading the rows where they lie, so the same
/// densities bit for bit. Pairs beyond the shortest of the three slices are left alone.
pub fn pdf_plan_rows<B: Brdf + ?Sized>(model: &B, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [f32]) {
    let n = l.len().min(v.len()).min(out.len());
    let pairs = Pairs::Rows {
        l: &l[..n],
        v: &v[..n],
    };
    pdf_plan(model, pairs, &mut out[..n]);
}

/// [`crate::Brdf::pdf`] pair by pair from rows (the fallback of [`crate::Brdf::pdf_rows`] for
/// the models whose `pdf_columns` is [`pdf_by_pairs`]).
pub fn pdf_rows_by_pairs<B: Brdf + ?Sized>(
    model: &B,
    l: &[[f32; 3]],
    v: &[[f32; 3]],
    out: &mut [f32],
) {
    for ((p, &l), &v) in out.iter_mut().zip(l).zip(v) {
        *p = model.pdf(Vec3::from_array(v), Vec3::from_array(l));
    }
}

/// Where the density loops read a batch's pairs.
#[derive(Clone, Copy)]
enum Pairs<'a> {
    Columns(&'a PairColumns),
    Rows {
        l: &'a [[f32; 3]],
        v: &'a [[f32; 3]],
    },
}

/// The density loops of [`pdf_plan_columns`] over the `out.len()` pairs of `pairs`.
fn pdf_plan<B: Brdf + ?Sized>(model: &B, pairs: Pairs<'_>, out: &mut [f32]) {
    let plan = model.sampling_plan();
    with_fixed_view_factor!(plan.view_factor, |factor| run_widest(Mixtures {
        plan: &plan,
        factor,
        pairs,
        q: &mut *out,
    }));
    with_fixed_strategy!(plan.strategy, |strategy| run_widest(Densities {
        plan: &plan,
        strategy,
        pairs,
        pdf: &mut *out,
    }));
}

/// Loop 1: `pairs.v` the unit views (zero where [`crate::Brdf::sample`] refuses the view) and
/// `pdf` the mixture's specular probability for each, with the view factor fixed for the loop.
fn views_and_mixtures(plan: &SamplingPlan, draws: Draws<'_>, out: &mut SampleColumns, n: usize) {
    with_fixed_view_factor!(plan.view_factor, |factor| run_widest(Views {
        plan,
        factor,
        draws,
        out: &mut *out,
        n,
    }));
}

/// `v` normalised as [`crate::Brdf::sample`] and [`crate::Brdf::pdf`] check it
/// (`try_normalize().filter(|v| v.z > 0.0)`, without a branch; zero where they refuse it), and
/// the mixture's specular probability for it under `plan`.
#[inline(always)]
fn unit_view_and_mixture(plan: &SamplingPlan, v: Vec3) -> (Vec3, f32) {
    let unit = unit_above(v);
    let specular = plan.specular_albedo * plan.view_factor.at(unit.z);
    let mixture = LobeMixture::from_albedos(plan.diffuse_albedo, specular);
    let q = if plan.strategy == SpecularStrategy::Diffuse {
        0.0
    } else {
        mixture.specular_probability
    };
    (unit, q)
}

/// A copy of `plan` with the view factor `factor()`, made before a loop: a value of the loop
/// rather than a load through `plan` (which the loop's stores might alias, for all the compiler
/// knows, so that it would not vectorise), with the factor's variant a constant of the loop.
#[inline(always)]
fn plan_with_factor<'a>(
    plan: &SamplingPlan<'a>,
    factor: impl Fn() -> ViewFactor,
) -> SamplingPlan<'a> {
    SamplingPlan {
        view_factor: factor(),
        ..*plan
    }
}

/// A copy of `plan` with the strategy `strategy()`, made before a loop (as
/// [`plan_with_factor`]).
#[inline(always)]
fn plan_with_strategy<'a>(
    plan: &SamplingPlan<'a>,
    strategy: impl Fn() -> SpecularStrategy<'a>,
) -> SamplingPlan<'a> {
    SamplingPlan {
        strategy: strategy(),
        ..*plan
    }
}

/// `unit_vector(v).filter(|v| v.z > 0.0)` ([`crate::geometry::unit_vector`]) without a
/// branch, zero where that is `None`.
#[inline(always)]
fn unit_above(v: Vec3) -> Vec3 {
    let unit = unit_or_zero(v);
    if unit.z > 0.0 { unit } else { Vec3::ZERO }
}

/// Loop 1 (see [`views_and_mixtures`]); `factor` makes the plan's view factor anew for each
/// draw, so that its variant is a constant of the loop.
struct Views<'a, F> {
    plan: &'a SamplingPlan<'a>,
    factor: F,
    draws: Draws<'a>,
    out: &'a mut SampleColumns,
    n: usize,
}

impl<F: Fn() -> ViewFactor> VectorLoop for Views<'_, F> {
    #[inline(always)]
    fn run(self) {
        let n = self.n;
        match self.draws {
            Draws::Columns(draws) => {
                let [vx, vy, vz] = draws.v.each_ref().map(|c| &c[..n]);
                self.run_reading(|i| Vec3::new(vx[i], vy[i], vz[i]));
            }
            Draws::Rows(draws) => {
                let v = &draws.v[..n];
                self.run_reading(|i| Vec3::from_array(v[i]));
            }
        }
    }
}

impl<F: Fn() -> ViewFactor> Views<'_, F> {
    /// The loop, with `view(i)` draw `i`'s view (read from a slice of `n`, so that the loop
    /// has no bounds check and vectorises).
    #[inline(always)]
    fn run_reading(self, view: impl Fn(usize) -> Vec3) {
        let n = self.n;
        let [ox, oy, oz] = self.out.pairs.v.each_mut().map(|c| &mut c[..n]);
        let q = &mut self.out.pdf[..n];
        let plan = plan_with_factor(self.plan, &self.factor);
        for i in 0..n {
            let (unit, specular_probability) = unit_view_and_mixture(&plan, view(i));
            q[i] = specular_probability;
            (ox[i], oy[i], oz[i]) = (unit.x, unit.y, unit.z);
        }
    }
}

/// Loop 1 of [`pdf_plan_columns`]: `q` the mixture's specular probability for each view of
/// `pairs` (as [`Views`], without keeping the unit views).
struct Mixtures<'a, F> {
    plan: &'a SamplingPlan<'a>,
    factor: F,
    pairs: Pairs<'a>,
    q: &'a mut [f32],
}

impl<F: Fn() -> ViewFactor> VectorLoop for Mixtures<'_, F> {
    #[inline(always)]
    fn run(self) {
        let n = self.q.len();
        match self.pairs {
            Pairs::Columns(pairs) => {
                let [vx, vy, vz] = pairs.v.each_ref().map(|c| &c[..n]);
                self.run_reading(|i| Vec3::new(vx[i], vy[i], vz[i]));
            }
            Pairs::Rows { v, .. } => {
                let v = &v[..n];
                self.run_reading(|i| Vec3::from_array(v[i]));
            }
        }
    }
}

impl<F: Fn() -> ViewFactor> Mixtures<'_, F> {
    /// The loop, with `view(i)` pair `i`'s view (read from a slice of `n`, as
    /// [`Views::run_reading`]).
    #[inline(always)]
    fn run_reading(self, view: impl Fn(usize) -> Vec3) {
        let plan = plan_with_factor(self.plan, &self.factor);
        for (i, q) in self.q.iter_mut().enumerate() {
            *q = unit_view_and_mixture(&plan, view(i)).1;
        }
    }
}

/// Loop 2 of [`pdf_plan_columns`]: the density of each pair under the plan with the mixture's
/// probability loop 1 left in `pdf`, zero where [`crate::Brdf::pdf`] gives zero.
struct Densities<'a, S> {
    plan: &'a SamplingPlan<'a>,
    strategy: S,
    pairs: Pairs<'a>,
    pdf: &'a mut [f32],
}

impl<'a, S: Fn() -> SpecularStrategy<'a>> VectorLoop for Densities<'a, S> {
    #[inline(always)]
    fn run(self) {
        let n = self.pdf.len();
        match self.pairs {
            Pairs::Columns(pairs) => {
                let [lx, ly, lz] = pairs.l.each_ref().map(|c| &c[..n]);
                let [vx, vy, vz] = pairs.v.each_ref().map(|c| &c[..n]);
                self.run_reading(|i| {
                    (
                        Vec3::new(lx[i], ly[i], lz[i]),
                        Vec3::new(vx[i], vy[i], vz[i]),
                    )
                });
            }
            Pairs::Rows { l, v } => {
                let (l, v) = (&l[..n], &v[..n]);
                self.run_reading(|i| (Vec3::from_array(l[i]), Vec3::from_array(v[i])));
            }
        }
    }
}

impl<'a, S: Fn() -> SpecularStrategy<'a>> Densities<'a, S> {
    /// The loop, with `pair(i)` pair `i`'s `(l, v)` (read from slices of `n`, as
    /// [`Views::run_reading`]).
    #[inline(always)]
    fn run_reading(self, pair: impl Fn(usize) -> (Vec3, Vec3)) {
        let plan = plan_with_strategy(self.plan, &self.strategy);
        for (i, pdf) in self.pdf.iter_mut().enumerate() {
            let (l, v) = pair(i);
            let (v, l) = (unit_above(v), unit_above(l));
            let mixture = LobeMixture {
                specular_probability: *pdf,
            };
            let p = plan.pdf_with::<Vectorised>(mixture, v, l);
            let valid = v.z > 0.0 && l.z > 0.0 && p.is_finite() && p > 0.0;
            *pdf = if valid { p } else { 0.0 };
        }
    }
}

/// Loop 2 ([`Directions`]) with the plan's strategy fixed, and with `q = 1` a constant of the
/// loop where `ALL_SPECULAR` ([`all_specular`]).
fn directions<const ALL_SPECULAR: bool>(
    plan: &SamplingPlan,
    u: [&[f32]; 2],
    pairs: &mut PairColumns,
    pdf: &mut [f32],
    n: usize,
) {
    with_fixed_strategy!(plan.strategy, |strategy| run_widest(Directions::<
        _,
        ALL_SPECULAR,
    > {
        plan,
        strategy,
        u,
        pairs: &mut *pairs,
        pdf: &mut *pdf,
        n,
    }));
}

/// Whether every draw's selection probability `q` (loop 1's) is 1: a model without a diffuse
/// term, such as GGX or `f416` at their defaults. Loop 2 then runs with `q = 1` a constant of
/// the loop, computing the same numbers (the mixture's rescaling of `u₀` divides by 1 and its
/// density adds `0 · cos θ/π`) without the cosine-weighted direction that a loop over a
/// mixture computes for every draw and discards where the specular strategy was chosen.
fn all_specular(q: &[f32]) -> bool {
    q.iter().fold(true, |all, &q| all & (q == 1.0))
}

/// Loop 2: the direction of each draw into `pairs.l` and its density into `pdf` (over the
/// selection probability loop 1 left there), zero where no direction is drawn; `strategy`
/// makes the plan's strategy anew for each draw, so that its variant is a constant of the loop.
/// With `ALL_SPECULAR` every draw's probability is 1 ([`all_specular`]).
///
/// Two passes over the draws, the directions ([`direction`]) and then their densities
/// ([`density`]): one loop doing both had a body of about 300 instructions for `f416` (its
/// `ln_1p`, `exp_m1`, `sin_cos`, then the half vector of `L + V` and the lobe again), too long
/// for the core to overlap one draw's chain of dependent operations with the next draw's,
/// and split in two it took 15 % less time (A/B binaries alternating, 2026-12-25; GGX, whose
/// density is shorter, the same). Where every draw takes a half-vector strategy, the
/// directions are two passes themselves (the polar inversion, then the half vector and the
/// reflection): 5 % less again for `f416`.
struct Directions<'a, S, const ALL_SPECULAR: bool> {
    plan: &'a SamplingPlan<'a>,
    strategy: S,
    u: [&'a [f32]; 2],
    pairs: &'a mut PairColumns,
    pdf: &'a mut [f32],
    n: usize,
}

impl<'a, S: Fn() -> SpecularStrategy<'a>, const ALL_SPECULAR: bool> VectorLoop
    for Directions<'a, S, ALL_SPECULAR>
{
    #[inline(always)]
    fn run(self) {
        let n = self.n;
        let [u0, u1] = self.u.map(|c| &c[..n]);
        let [vx, vy, vz] = self.pairs.v.each_ref().map(|c| &c[..n]);
        let [lx, ly, lz] = self.pairs.l.each_mut().map(|c| &mut c[..n]);
        let pdf = &mut self.pdf[..n];
        let plan = plan_with_strategy(self.plan, &self.strategy);
        match (ALL_SPECULAR, plan.strategy) {
            (true, SpecularStrategy::HalfVector(ref half_vectors)) => {
                // What `direction` computes where the specular strategy is always chosen (its
                // `u₀` rescaled by 1), in two passes: the polar coordinates, held in `lx`, then
                // the half vectors and the reflections.
                for (polar, &u0) in lx.iter_mut().zip(u0) {
                    *polar = half_vectors.polar_with::<Vectorised>(clamp_unit(u0));
                }
                for i in 0..n {
                    let v = Vec3::new(vx[i], vy[i], vz[i]);
                    let h = half_vectors.from_polar_with::<Vectorised>(lx[i], clamp_unit(u1[i]));
                    let l = kept_direction(v, Some(reflect(v, h)));
                    (lx[i], ly[i], lz[i]) = (l.x, l.y, l.z);
                }
            }
            _ => {
                for i in 0..n {
                    let v = Vec3::new(vx[i], vy[i], vz[i]);
                    let q = if ALL_SPECULAR { 1.0 } else { pdf[i] };
                    let l = direction(&plan, q, v, [u0[i], u1[i]]);
                    (lx[i], ly[i], lz[i]) = (l.x, l.y, l.z);
                }
            }
        }
        for i in 0..n {
            let v = Vec3::new(vx[i], vy[i], vz[i]);
            let l = Vec3::new(lx[i], ly[i], lz[i]);
            let q = if ALL_SPECULAR { 1.0 } else { pdf[i] };
            pdf[i] = density(&plan, q, v, l);
        }
    }
}

/// The draws' uniform numbers as two columns of `n`: the draws' own columns, or for rows
/// their numbers copied into `spare` (columns that loop 2 leaves alone: the weights' first
/// two, which `f_columns` fills after it). Loop 2 reads columns either way: reading the rows
/// in it, the compiler vectorised its body half as wide (GGX 11 ns a draw against 6.7).
fn uniform_columns<'a>(draws: Draws<'a>, spare: &'a mut [Vec<f32>; 3], n: usize) -> [&'a [f32]; 2] {
    match draws {
        Draws::Columns(draws) => draws.u.each_ref().map(|c| &c[..n]),
        Draws::Rows(draws) => {
            let [c0, c1, _] = spare;
            let (c0, c1) = (&mut c0[..n], &mut c1[..n]);
            for ((a, b), &[u0, u1]) in c0.iter_mut().zip(c1.iter_mut()).zip(&draws.u[..n]) {
                (*a, *b) = (u0, u1);
            }
            [c0, c1]
        }
    }
}

/// One draw of loop 2's first pass: the direction drawn for the unit view `v` (zero where
/// loop 1 refused it) with the uniform numbers `u` (clamped) and the mixture's specular
/// probability `q`; zero where no direction is drawn. `L` is normalised as `sample_towards`
/// does (by `unit_vector`, so that `pdf`, normalising it again, sees this very `L`: where `L`
/// is nearly `−V`, at a grazing view, the half vector is the rounding of `L + V`, and one ulp
/// of `L` moves the density severalfold).
#[inline(always)]
fn direction(plan: &SamplingPlan, q: f32, v: Vec3, u: [f32; 2]) -> Vec3 {
    let u = u.map(clamp_unit);
    let mixture = LobeMixture {
        specular_probability: q,
    };
    kept_direction(v, plan.sample_with::<Vectorised>(mixture, v, u))
}

/// The direction `drawn` for the view `v` normalised as [`direction`] says, or zero where no
/// direction is drawn (none, below the horizon, or a view loop 1 refused).
#[inline(always)]
fn kept_direction(v: Vec3, drawn: Option<Vec3>) -> Vec3 {
    let l = unit_above(drawn.unwrap_or(Vec3::ZERO));
    if v.z > 0.0 && l.z > 0.0 {
        l
    } else {
        Vec3::ZERO
    }
}

/// One draw of loop 2's second pass: the density with which the plan draws `l` (the first
/// pass's direction) for the unit view `v` under the specular probability `q`; zero where no
/// direction was drawn (`l` zero: [`kept_direction`] keeps none for a refused view).
#[inline(always)]
fn density(plan: &SamplingPlan, q: f32, v: Vec3, l: Vec3) -> f32 {
    let mixture = LobeMixture {
        specular_probability: q,
    };
    let density = plan.pdf_with::<Vectorised>(mixture, v, l);
    if l.z > 0.0 { density } else { 0.0 }
}

/// Loop 3: `weight = f cos θ_L / pdf` from the values `f` that `f_columns` left in `weight`,
/// and all of a draw zero where [`Sample::new`] or [`crate::Brdf::sample`] would refuse it;
/// written back into `out`'s columns, or as rows into `rows` where given.
struct Weights<'a, 'r> {
    out: &'a mut SampleColumns,
    n: usize,
    rows: Option<SampleRows<'r>>,
}

impl VectorLoop for Weights<'_, '_> {
    #[inline(always)]
    fn run(self) {
        let n = self.n;
        let [lx, ly, lz] = self.out.pairs.l.each_mut().map(|c| &mut c[..n]);
        let [r, g, b] = self.out.weight.rgb.each_mut().map(|c| &mut c[..n]);
        let pdf = &mut self.out.pdf[..n];
        match self.rows {
            None => {
                for i in 0..n {
                    let l = Vec3::new(lx[i], ly[i], lz[i]);
                    let (l, p, weight) = weighed(l, pdf[i], Vec3::new(r[i], g[i], b[i]));
                    (lx[i], ly[i], lz[i]) = (l.x, l.y, l.z);
                    pdf[i] = p;
                    (r[i], g[i], b[i]) = (weight.x, weight.y, weight.z);
                }
            }
            Some(rows) => {
                let (ol, op, ow) = (&mut rows.l[..n], &mut rows.pdf[..n], &mut rows.weight[..n]);
                for i in 0..n {
                    let l = Vec3::new(lx[i], ly[i], lz[i]);
                    let (l, p, weight) = weighed(l, pdf[i], Vec3::new(r[i], g[i], b[i]));
                    (ol[i], op[i], ow[i]) = (l.to_array(), p, weight.to_array());
                }
            }
        }
    }
}

/// One draw of loop 3: the direction `l`, density `p` and weight `f cos θ_L / p` of a draw
/// whose value is `f`, or all three zero where [`Sample::new`] would refuse it.
#[inline(always)]
fn weighed(l: Vec3, p: f32, f: Vec3) -> (Vec3, f32, Vec3) {
    let weight = f * (l.z / p);
    let valid =
        l.z > 0.0 && p > 0.0 && p.is_finite() && weight.is_finite() && weight.min_element() >= 0.0;
    if valid {
        (l, p, weight)
    } else {
        (Vec3::ZERO, 0.0, Vec3::ZERO)
    }
}
