//! The one trait every reflectance model implements, and the metadata that describes it.
//!
//! In the manner of pbrt-v4's BxDFs, a model is a small value type built from its parameters.
//! It evaluates `f(L, V)` in the local frame (normal `+Z`, tangent `+X`, bitangent `+Y`; both
//! vectors point away from the surface), returns linear RGB in sr⁻¹, and does **not** include the
//! cosine factor `N·L`.

use crate::columns::{
    EvalLocal, Guards, PairColumns, PairsAndValues, RgbColumns, eval_columns,
    eval_columns_unguarded, eval_triples,
};
use crate::geometry::unit_vector;
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::columns::{DrawColumns, DrawRows, SampleColumns, SampleRows};
use crate::sampling::half_vector::HalfVectorDensity;
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use crate::sampling::{Sample, clamp_unit};
use glam::Vec3;
use std::f32::consts::FRAC_1_PI;

/// A BRDF built from a set of parameter values.
pub trait Brdf: Send + Sync + std::fmt::Debug {
    /// `f(L, V)` for unit `l` and `v` strictly above the horizon (`z > 0`). Implementations may
    /// rely on that; callers should use [`Brdf::f`], which guarantees it. The value is finite
    /// wherever `l.z · v.z` is at least `f32::MIN_POSITIVE` (the fuzz target `brdf_eval` checks
    /// it); nearer the horizon a model that divides by the cosines (Cook-Torrance, GGX, Ward,
    /// Beard-Maxwell) may overflow to infinity or NaN, which [`Brdf::f`] and the renderer's
    /// shading map to zero.
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3;

    /// `f(L, V)` for any input: directions are normalised; a zero or non-finite vector, or one
    /// at or below the horizon, gives zero (no transmission is modelled). Never NaN, never
    /// negative.
    fn f(&self, l: Vec3, v: Vec3) -> Vec3 {
        let (Some(l), Some(v)) = (l.try_normalize(), v.try_normalize()) else {
            return Vec3::ZERO;
        };
        if l.z <= 0.0 || v.z <= 0.0 {
            return Vec3::ZERO;
        }
        let value = self.eval_local(l, v);
        if value.is_finite() {
            value.max(Vec3::ZERO)
        } else {
            Vec3::ZERO
        }
    }

    /// [`Brdf::f`] over many pairs: one dynamic call per batch instead of one per pair, so the
    /// loop is compiled for the concrete model. Panics if the lengths differ (a programming
    /// error).
    fn f_batch(&self, pairs: &[(Vec3, Vec3)], out: &mut [Vec3]) {
        assert_eq!(
            pairs.len(),
            out.len(),
            "batch input and output lengths differ"
        );
        for (o, &(l, v)) in out.iter_mut().zip(pairs) {
            *o = self.f(l, v);
        }
    }

    /// [`Brdf::f`] over pairs in structure-of-arrays form, into `out`: the same values bit for
    /// bit, from one branch-free loop over this model's `eval_local` that the compiler
    /// vectorises where the formula allows (see [`crate::columns`]); the fastest way to
    /// evaluate many pairs (fits, plots, tables). Pairs beyond the shorter of `pairs` and `out`
    /// are left alone.
    fn f_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        eval_columns(pairs, out, EvalLocal(self));
    }

    /// [`Brdf::f_columns`] over pairs held as `x, y, z` triples (the layout of NumPy's `(N, 3)`
    /// arrays), read and written where they lie: `out[i] = f(l[i], v[i])`, the same values bit
    /// for bit, from the same loop over triples ([`crate::columns::eval_triples`]). For callers
    /// whose pairs are rows, such as the Python package's `eval`: it saves the passes that
    /// gather rows into columns and scatter the values back. Pairs beyond the shortest of the
    /// three slices are left alone. A model that overrides `f_columns` overrides this with the
    /// same form.
    fn f_triples(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [[f32; 3]]) {
        eval_triples(l, v, out, EvalLocal(self));
    }

    /// [`Brdf::eval_local`] over pairs that are already unit and strictly above the horizon,
    /// in the same vectorised loop as the default [`Brdf::f_columns`] but without its
    /// normalisation, guards and clamp ([`eval_columns_unguarded`]): the cost of the model's
    /// lobe and geometry arithmetic alone, the floor [`crate::timing::BrdfTiming`] sets
    /// `f_columns` against. A trait method so that the loop is compiled for each concrete
    /// model; a model whose `f_columns` runs another form of its formula overrides it with
    /// that form ([`DiffusePlusLobe`]). Other inputs give whatever the formula gives (NaN
    /// included).
    fn eval_local_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        eval_columns_unguarded(pairs, out, EvalLocal(self));
    }

    /// This model's sampler as data ([`SamplingPlan`]): the strategy of its one-sample
    /// diffuse/specular mixture and the albedo estimates that pick between them. Each model
    /// returns its best known strategy and names the source in its doc comment; the default is
    /// cosine-weighted hemisphere sampling. [`Brdf::sample_local`] and [`Brdf::pdf_local`]
    /// execute the plan, and the GPU renderer runs the same plan in WGSL, so a model that
    /// states its sampler here is sampled alike on both.
    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan::DIFFUSE
    }

    /// Draws a direction `L` for `V` from this model's sampling distribution, for unit `v`
    /// strictly above the horizon and `u ∈ [0, 1]²`; `None` when the draw falls below the horizon
    /// or carries no weight. Implementations may rely on the preconditions; callers should use
    /// [`Brdf::sample`]. The default draws from [`Brdf::sampling_plan`].
    /// The returned pdf must equal [`Brdf::pdf_local`] at the returned `L`.
    fn sample_local(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        sample_towards(self, v, self.sampling_plan().sample(v, u))
    }

    /// The density per unit solid angle (sr⁻¹) with which [`Brdf::sample_local`] draws `l` for
    /// `v`, both unit and above the horizon. Must integrate over the hemisphere to the
    /// probability that `sample_local` returns `Some` (1 unless a model documents otherwise).
    /// The default is [`Brdf::sampling_plan`]'s density.
    fn pdf_local(&self, v: Vec3, l: Vec3) -> f32 {
        self.sampling_plan().pdf(v, l)
    }

    /// [`Brdf::sample`] over many draws in structure-of-arrays form, into `out`: the same
    /// samples within float rounding (zero direction, density and weight where `sample` gives
    /// `None`), from loops over this model's [`Brdf::sampling_plan`] that the compiler
    /// vectorises, with the weights' `f` from [`Brdf::f_columns`]
    /// ([`crate::sampling::columns`]). Draws beyond the shorter of `draws` and `out` are left
    /// alone. A model that overrides [`Brdf::sample_local`] must override this too
    /// (with [`crate::sampling::columns::sample_by_draws`] at least).
    fn sample_columns(&self, draws: &DrawColumns, out: &mut SampleColumns) {
        crate::sampling::columns::sample_plan_columns(self, draws, out);
    }

    /// [`Brdf::sample_columns`] over draws held as rows (`draws.v[i]`, `draws.u[i]`: the layout
    /// of NumPy's `(N, 3)` and `(N, 2)` arrays), read where they lie, with the samples written
    /// as rows into `out`: the same numbers bit for bit, from the same loops, which read the
    /// rows in place of the columns and write the last loop's results as rows
    /// ([`crate::sampling::columns::sample_plan_rows`]). `scratch` holds the loops' columns
    /// between them (resized to the batch, its allocation kept: reuse it across calls). For
    /// callers whose draws are rows, such as the Python package's `sample`: it saves the passes
    /// that gather rows into columns and scatter the samples back. Draws beyond the shortest
    /// of the five slices are left alone. A model that overrides `sample_columns` overrides
    /// this with the same form ([`crate::sampling::columns::sample_rows_by_draws`]).
    fn sample_rows(&self, draws: DrawRows<'_>, out: SampleRows<'_>, scratch: &mut SampleColumns) {
        crate::sampling::columns::sample_plan_rows(self, draws, out, scratch);
    }

    /// [`Brdf::pdf`] over many pairs in structure-of-arrays form: `out[i]` the density (sr⁻¹)
    /// with which [`Brdf::sample`] draws `pairs.l[i]` for `pairs.v[i]` (either of any length;
    /// zero for a zero, non-finite or below-horizon vector), within float rounding of `pdf`,
    /// from loops over this model's [`Brdf::sampling_plan`] that the compiler vectorises
    /// ([`crate::sampling::columns::pdf_plan_columns`]). Pairs beyond the shorter of `pairs` and
    /// `out` are left alone. A model that overrides [`Brdf::pdf_local`] must override this too
    /// (with [`crate::sampling::columns::pdf_by_pairs`] at least).
    fn pdf_columns(&self, pairs: &PairColumns, out: &mut [f32]) {
        crate::sampling::columns::pdf_plan_columns(self, pairs, out);
    }

    /// [`Brdf::pdf_columns`] over pairs held as rows (`l[i]`, `v[i]`: the layout of NumPy's
    /// `(N, 3)` arrays, as [`Brdf::f_triples`] takes them), read where they lie: the same
    /// densities bit for bit, from the same loops
    /// ([`crate::sampling::columns::pdf_plan_rows`]). Pairs beyond the shortest of the three
    /// slices are left alone. A model that overrides `pdf_columns` overrides this with the
    /// same form ([`crate::sampling::columns::pdf_rows_by_pairs`]).
    fn pdf_rows(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [f32]) {
        crate::sampling::columns::pdf_plan_rows(self, l, v, out);
    }

    /// A sample of `L` for any `v` and `u`: `v` is normalised ([`crate::geometry::unit_vector`]),
    /// `u` clamped to `[0, 1]`; a zero, non-finite or below-horizon `v` gives `None`, as does a
    /// draw that carries no weight. Never returns a NaN pdf or weight.
    fn sample(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        let v = unit_vector(v).filter(|v| v.z > 0.0)?;
        let u = [clamp_unit(u[0]), clamp_unit(u[1])];
        self.sample_local(v, u)
            .filter(|s| s.l.is_finite() && s.pdf.is_finite() && s.weight.is_finite())
    }

    /// The density (sr⁻¹) with which [`Brdf::sample`] draws `l` for `v` (both normalised as
    /// `sample` normalises `v`, [`crate::geometry::unit_vector`]); zero for a zero, non-finite
    /// or below-horizon vector. Never NaN or negative.
    fn pdf(&self, v: Vec3, l: Vec3) -> f32 {
        let (Some(l), Some(v)) = (unit_vector(l), unit_vector(v)) else {
            return 0.0;
        };
        if l.z <= 0.0 || v.z <= 0.0 {
            return 0.0;
        }
        let p = self.pdf_local(v, l);
        if p.is_finite() && p > 0.0 { p } else { 0.0 }
    }

    /// Values derived from the parameters once per material that a shader would otherwise
    /// recompute per evaluation (e.g. the join `x_merge` of a two-piece lobe). A GPU parameter
    /// block holds them after the parameter slots of [`ParamValues::to_floats`], in this order;
    /// code that only receives the declared parameters recomputes them instead. Empty for
    /// most models.
    fn shader_constants(&self) -> Vec<f32> {
        Vec::new()
    }
}

/// The [`Sample`] of a model's strategy that drew direction `l` (any length) for `v`: `l` is
/// normalised ([`crate::geometry::unit_vector`], which keeps a vector it normalised as it is),
/// its density is [`Brdf::pdf_local`] at that `l`, the very direction [`Brdf::pdf`] will see
/// (so `sample` and `pdf` agree bit for bit), and its weight comes from [`Brdf::f`]; `None` for
/// a zero or below-horizon `l`.
pub fn sample_towards<B: Brdf + ?Sized>(model: &B, v: Vec3, l: Option<Vec3>) -> Option<Sample> {
    let l = unit_vector(l?).filter(|l| l.z > 0.0)?;
    Sample::new(l, model.pdf_local(v, l), model.f(l, v))
}

/// What a model is, for listings, UIs and tests.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// Stable identifier used on the command line and in files (`f416`, `ward_aniso`, …).
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// The formula in one line and where it comes from.
    pub source: &'static str,
    /// `f(L, V) = f(V, L)` for every pair (checked by the tests).
    pub reciprocal: bool,
    /// Directional albedo `∫ f cos θ dω ≤ 1` for every direction and every admissible parameter
    /// value, given `diffuse + specular ≤ 1` where the model has both (checked by the tests).
    pub energy_normalised: bool,
    /// Whether the model uses the tangent frame (anisotropic).
    pub anisotropic: bool,
    pub params: &'static [ParamSpec],
    /// Builds the model; may refuse combinations that no single range can express.
    pub build: fn(&ParamValues) -> Result<Box<dyn Brdf>, ParamError>,
}

impl ModelInfo {
    /// Every parameter at its default.
    pub fn defaults(&self) -> ParamValues {
        ParamValues::defaults(self.id, self.params)
    }

    /// The model with these values.
    pub fn instantiate(&self, values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
        (self.build)(values)
    }

    /// The model at its defaults.
    pub fn default_model(&self) -> Box<dyn Brdf> {
        self.instantiate(&self.defaults())
            .expect("every model builds from its defaults")
    }
}

/// The parameter every model with a diffuse term declares: the Lambert albedo.
pub const DIFFUSE: ParamSpec = ParamSpec::colour(
    "diffuse",
    "Lambert albedo of the diffuse term (linear RGB)",
    [0.0, 0.0, 0.0],
);

/// The parameter every specular model declares: the colour the lobe is scaled by.
pub const SPECULAR: ParamSpec = ParamSpec::colour(
    "specular",
    "colour the specular lobe is multiplied by (linear RGB)",
    [1.0, 1.0, 1.0],
);

/// The scale of an unnormalised lobe (peak 1): the peak of `specular · lobe` in sr⁻¹, so any
/// positive size is admissible (measured peaks reach 10–10⁴ sr⁻¹; 10⁶ bounds a fit), while
/// the slider shows `[0, 1]` as [`SPECULAR`] does.
pub const LOBE_SCALE: ParamSpec = ParamSpec {
    description: "peak of the specular lobe, sr⁻¹ (linear RGB; the lobe's peak is 1)",
    ..SPECULAR
}
.admitting(0.0, 1e6);

/// The shininess `n` of the cosine-power lobes: sliders show `[1, 10⁴]`; admissible up to
/// 10⁶, where `n (1 − c)` in `f32` still resolves the lobe (`1 − c` in steps of 6·10⁻⁸ near
/// `c = 1`, lobe width `≈ 1/n`).
pub const SHININESS: ParamSpec = ParamSpec::float(
    "n",
    "shininess exponent (dimensionless)",
    1.0,
    10000.0,
    120.0,
)
.admitting(1.0, 1e6);

/// The Lambert term `diffuse/π`.
#[inline]
pub fn lambert_term(diffuse: Vec3) -> Vec3 {
    diffuse * FRAC_1_PI
}

/// A lobe of the half-vector cosine `c = N·H`, peak 1, without normalisation.
pub trait HalfVectorLobe: Send + Sync + std::fmt::Debug {
    fn eval(&self, c: f32) -> f32;

    /// `diffuse/π + specular · lobe(N·H)` over `data`'s pairs: [`Brdf::f_columns`] or
    /// [`Brdf::f_triples`] (with [`Guards::Brdf`]), or [`Brdf::eval_local_columns`] (with
    /// [`Guards::None`]). The default runs the lobe's `eval` in the one vectorised loop (with
    /// `Guards::Brdf` bit for bit `f`'s values); a lobe whose `eval` does not vectorise
    /// overrides it.
    fn diffuse_plus(
        &self,
        diffuse: Vec3,
        specular: Vec3,
        data: PairsAndValues<'_>,
        guards: Guards,
    ) {
        guards.run(data, |l: Vec3, v: Vec3| {
            lambert_term(diffuse) + specular * self.eval((l + v).normalize().z)
        });
    }

    /// The density of `c` its sampler draws from (see [`HalfVectorDensity`]).
    fn density(&self) -> HalfVectorDensity;

    /// The lobe's share of [`Brdf::shader_constants`]: values derived once per material.
    fn shader_constants(&self) -> Vec<f32> {
        Vec::new()
    }
}

/// `f = diffuse/π + specular · lobe(N·H)`: how the paper's lobes (Blinn, the cosine-power
/// family, `f_416`, Schlick, Gauss) combine with a diffuse and a specular colour.
///
/// Sampling ([`SamplingPlan`]): a one-sample mixture of cosine-weighted directions and the lobe's
/// half-vector density ([`HalfVectorLobe::density`]), `L = reflect(V, H)`. The albedo estimates
/// are `A_d = mean(diffuse)` and `A_s = mean(specular) · min(8π ∫₀¹ lobe(c) dc, π)`: at normal
/// incidence `∫ lobe cos θ_L dω_L = 8π ∫ lobe(c) c (2c² − 1) dc ≈ 8π ∫ lobe dc` for a narrow
/// lobe, and no lobe of peak 1 exceeds `π`. The density integrates to the probability that a
/// specular draw stays above the horizon (below 1 at grazing `V`).
#[derive(Clone, Copy, Debug)]
pub struct DiffusePlusLobe<L> {
    pub diffuse: Vec3,
    pub specular: Vec3,
    pub lobe: L,
    density: HalfVectorDensity,
    diffuse_albedo: f32,
    specular_albedo: f32,
}

impl<L: HalfVectorLobe> DiffusePlusLobe<L> {
    /// Reads `diffuse` and `specular` from `values` and wraps `lobe`.
    pub fn from_values(values: &ParamValues, lobe: L) -> Self {
        let diffuse = values.colour(DIFFUSE.name);
        let specular = values.colour(SPECULAR.name);
        let density = lobe.density();
        let specular_albedo = mean(specular)
            * (8.0 * std::f32::consts::PI * density.lobe_integral()).min(std::f32::consts::PI);
        Self {
            diffuse,
            specular,
            lobe,
            density,
            diffuse_albedo: mean(diffuse),
            specular_albedo,
        }
    }
}

impl<L: HalfVectorLobe> Brdf for DiffusePlusLobe<L> {
    #[inline]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let c = (l + v).normalize().z;
        lambert_term(self.diffuse) + self.specular * self.lobe.eval(c)
    }

    /// [`HalfVectorLobe::diffuse_plus`] with [`Guards::Brdf`].
    fn f_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        let data = PairsAndValues::Columns(pairs, out);
        self.lobe
            .diffuse_plus(self.diffuse, self.specular, data, Guards::Brdf);
    }

    /// [`HalfVectorLobe::diffuse_plus`] with [`Guards::Brdf`], as `f_columns`.
    fn f_triples(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [[f32; 3]]) {
        let data = PairsAndValues::Triples(l, v, out);
        self.lobe
            .diffuse_plus(self.diffuse, self.specular, data, Guards::Brdf);
    }

    /// [`HalfVectorLobe::diffuse_plus`] with [`Guards::None`]: the same form of the lobe as
    /// `f_columns`.
    fn eval_local_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        let data = PairsAndValues::Columns(pairs, out);
        self.lobe
            .diffuse_plus(self.diffuse, self.specular, data, Guards::None);
    }

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        SamplingPlan {
            diffuse_albedo: self.diffuse_albedo,
            specular_albedo: self.specular_albedo,
            view_factor: ViewFactor::One,
            strategy: SpecularStrategy::HalfVector(self.density),
        }
    }

    fn shader_constants(&self) -> Vec<f32> {
        self.lobe.shader_constants()
    }
}

/// A lobe given by a scalar function of `(c, n)`, e.g. [`crate::lobe::blinn`]. Generic over the
/// function so that a function item (a zero-sized type) is inlined into the evaluation.
#[derive(Clone, Copy)]
pub struct ShininessLobe<F> {
    pub n: f32,
    pub function: F,
    /// The half-vector density its sampler uses.
    pub density: HalfVectorDensity,
}

impl<F> std::fmt::Debug for ShininessLobe<F> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ShininessLobe")
            .field("n", &self.n)
            .field("function", &std::any::type_name::<F>())
            .finish()
    }
}

impl<F: Fn(f32, f32) -> f32 + Send + Sync> HalfVectorLobe for ShininessLobe<F> {
    #[inline]
    fn eval(&self, c: f32) -> f32 {
        (self.function)(c, self.n)
    }

    fn density(&self) -> HalfVectorDensity {
        self.density
    }
}

/// The parameters of a model built by [`build_shininess_lobe`].
pub const SHININESS_LOBE_PARAMS: &[ParamSpec] = &[SHININESS, DIFFUSE, LOBE_SCALE];

/// `diffuse/π + specular · function(N·H, n)` from `values` (see [`SHININESS_LOBE_PARAMS`]),
/// sampled through the half-vector density `density(n)`.
pub fn build_shininess_lobe<F>(
    values: &ParamValues,
    function: F,
    density: fn(f32) -> HalfVectorDensity,
) -> Result<Box<dyn Brdf>, ParamError>
where
    F: Fn(f32, f32) -> f32 + Send + Sync + 'static,
{
    let n = values.float(SHININESS.name);
    let lobe = ShininessLobe {
        n,
        function,
        density: density(n),
    };
    Ok(Box::new(DiffusePlusLobe::from_values(values, lobe)))
}
