//! One model fitted to one reference: Levenberg–Marquardt (the `levenberg-marquardt` crate, a
//! port of MINPACK's `lmder`; J. J. Moré, "The Levenberg–Marquardt algorithm: implementation and
//! theory", 1978) on the residuals of [`crate::metric`], in the bounded coordinates of
//! [`crate::space`], from several starts run in parallel; the best start wins.
//!
//! The Jacobian is taken by forward differences from the residuals LM already has (step [`STEP`]
//! in the unbounded coordinates, `n` evaluations an iteration, as MINPACK's `lmdif` does) and
//! handed to LM as the equivalent `n + 1`-row system of [`crate::compact`]. A start whose error
//! falls below [`EXACT_FRACTION`] of the data's own is exact at `f32` resolution and stops.
//! The models evaluate in `f32`, so the tolerances are set at `f32` resolution.

use crate::compact;
use crate::grid::Reference;
use crate::metric::{CHUNK, Errors, Metric};
use crate::space::{AtBound, ParameterSpace, Tie};
use brdfx_core::{Brdf, ModelInfo, ParamValues};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::{DMatrix, DVector, Dyn, Owned};
use rayon::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use web_time::Instant;

/// Forward-difference step in the unbounded coordinates: `√ε` of the models' `f32` arithmetic
/// (`f32::EPSILON.sqrt()`), the step that balances the difference's truncation and rounding
/// errors (MINPACK's `lmdif` takes `√ε` of its own arithmetic). The coordinates are of order one.
pub const STEP: f64 = 3.452_669_8e-4;

/// A start stops as exact once its error `E` is at most this fraction of the data's own (the
/// `E` of a BRDF that is zero everywhere): about ten `f32` roundings, far below any noise in
/// measured data. Without it a start on data the model matches exactly (a tabulated Lambert
/// table fitted by a model with a lobe) runs to the iteration limit: the lobe's scale decays
/// geometrically and every step still lowers the error by a constant fraction.
pub const EXACT_FRACTION: f64 = 1e-6;

/// The default [`FitOptions::max_iterations`]. Every model but one converges in 6–17 iterations
/// on the benchmark's materials; Beard–Maxwell (15 free parameters, 30 evaluations an iteration)
/// took about 37, and 82 on one material in an earlier form of the fit: the limit bounds such
/// starts.
pub const MAX_ITERATIONS: usize = 40;

/// How a fit is run.
#[derive(Clone, Debug)]
pub struct FitOptions {
    /// The metric minimised.
    pub metric: Metric,
    /// Parameters kept at their value in the base set (`--set NAME=…` on the command line).
    pub fixed: Vec<String>,
    /// Float parameters fitted as one (`--tie nu=nv`).
    pub ties: Vec<Tie>,
    /// Colour parameters fitted as one grey value (`--grey specular`).
    pub grey: Vec<String>,
    /// Fractions of each float parameter's range for the starts after the first (which is the
    /// model's defaults with any `--init` applied). Where there is at least one and the data
    /// have a peak, the last is replaced by the start from the data's peak
    /// ([`crate::starts::Peak`]), run second.
    pub start_fractions: Vec<f64>,
    /// LM's limit on evaluations is `patience · (free parameters + 1)`.
    pub patience: usize,
    /// The most iterations (Jacobians) a start may take; a start that reaches it keeps the best
    /// values it accepted ("stopped at the iteration limit").
    pub max_iterations: usize,
    /// Where the fit counts what it has done and looks for a cancel (before each start and
    /// each iteration), for another thread that watches it; `None`: nobody watches.
    pub progress: Option<Arc<Progress>>,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            metric: Metric::Ngan,
            fixed: Vec::new(),
            ties: Vec::new(),
            grey: Vec::new(),
            start_fractions: vec![0.2, 0.5, 0.8],
            patience: 40,
            max_iterations: MAX_ITERATIONS,
            progress: None,
        }
    }
}

impl FitOptions {
    /// The start fractions for `starts` starts in all (the first is the initial values): the
    /// others spread evenly over each float parameter's range, `i / starts` for `i` in
    /// `1..starts`.
    pub fn start_fractions_for(starts: usize) -> Vec<f64> {
        (1..starts).map(|i| i as f64 / starts as f64).collect()
    }
}

/// What [`fit`] returns when its [`Progress`] was cancelled.
pub const CANCELLED: &str = "the fit was cancelled";

/// What a running fit has done so far, and its cancel switch: shared ([`FitOptions::progress`])
/// with a thread that shows it while the fit runs on another. The counts are over every start
/// (and both fits of [`fit_isotropic`]); the fit only adds to them.
#[derive(Debug)]
pub struct Progress {
    cancelled: AtomicBool,
    starts: AtomicUsize,
    starts_done: AtomicUsize,
    iterations: AtomicUsize,
    /// The lowest `E` of the minimised metric evaluated so far (the bits of an `f64`).
    lowest_error: AtomicU64,
}

impl Default for Progress {
    fn default() -> Self {
        Self {
            cancelled: AtomicBool::new(false),
            starts: AtomicUsize::new(0),
            starts_done: AtomicUsize::new(0),
            iterations: AtomicUsize::new(0),
            lowest_error: AtomicU64::new(f64::INFINITY.to_bits()),
        }
    }
}

impl Progress {
    /// Asks the fit to stop: a start not begun is not run, one running stops at its next
    /// iteration, and the fit returns [`CANCELLED`].
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// The starts the fit will run (known once it has made them).
    pub fn starts(&self) -> usize {
        self.starts.load(Ordering::Relaxed)
    }

    /// The starts that have finished.
    pub fn starts_done(&self) -> usize {
        self.starts_done.load(Ordering::Relaxed)
    }

    /// LM iterations (Jacobians) taken, over all starts.
    pub fn iterations(&self) -> usize {
        self.iterations.load(Ordering::Relaxed)
    }

    /// The lowest error of the minimised metric evaluated so far (on the fitting grid), if any.
    pub fn lowest_error(&self) -> Option<f64> {
        Some(f64::from_bits(self.lowest_error.load(Ordering::Relaxed))).filter(|e| e.is_finite())
    }

    fn record_error(&self, error: f64) {
        if error.is_finite() {
            let _ = self
                .lowest_error
                .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |bits| {
                    (error < f64::from_bits(bits)).then_some(error.to_bits())
                });
        }
    }
}

/// What a fit found.
#[derive(Clone, Debug)]
pub struct Fit {
    pub model: &'static ModelInfo,
    pub metric: Metric,
    /// The best values found.
    pub values: ParamValues,
    /// The minimised metric's `E` at [`Self::values`], on the fitting grid.
    pub error: f64,
    /// Residual evaluations over all starts (each Jacobian counts as the free parameters).
    pub evaluations: usize,
    /// LM iterations (Jacobians) of the winning start.
    pub iterations: usize,
    /// Starts run, and the index of the one that won.
    pub starts: usize,
    pub best_start: usize,
    /// Why LM stopped on the winning start.
    pub termination: String,
    /// Wall-clock seconds of the whole fit.
    pub seconds: f64,
    /// The free coordinates whose fitted value lies at a bound of its admissible range.
    pub at_bounds: Vec<AtBound>,
    /// From [`fit_isotropic`]: the error and values of the untied fit started at this (tied)
    /// optimum.
    pub untied: Option<(f64, ParamValues)>,
    /// Starts that ended in a different minimum: `(start, error)` for each start whose error is
    /// more than [`DISTINCT_MINIMUM`] above the best and above every such start before it in
    /// the list (one per distinct level, lowest first), and above it by more than the exact
    /// level ([`EXACT_FRACTION`] of the data's error: starts that differ by less are all exact
    /// at `f32` resolution).
    pub other_minima: Vec<(usize, f64)>,
}

/// A start whose final error is this much (relatively) above another's ended in a different
/// minimum: 1 %, well above the spread of starts that converge to the same one (`10⁻⁵`).
pub const DISTINCT_MINIMUM: f64 = 1e-2;

/// The distinct minima among `errors` other than the lowest, `best`, where errors closer than
/// `exact_below` are one (see [`Fit::other_minima`]).
fn other_minima(errors: &[f64], best: f64, exact_below: f64) -> Vec<(usize, f64)> {
    let mut order: Vec<(usize, f64)> = errors.iter().copied().enumerate().collect();
    order.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut level = best;
    let mut minima = Vec::new();
    for (start, error) in order {
        if error > (1.0 + DISTINCT_MINIMUM) * level && error - level > exact_below {
            minima.push((start, error));
            level = error;
        }
    }
    minima
}

impl Fit {
    /// The error under every metric, on `reference` (e.g. a finer grid than the fit's).
    pub fn errors(&self, reference: &Reference) -> Errors {
        let model = self
            .model
            .instantiate(&self.values)
            .expect("fitted values are validated");
        reference.errors(model.as_ref())
    }
}

/// The least-squares problem LM sees: coordinates in, the residuals' compact system
/// ([`crate::compact`]) out.
struct Problem<'a> {
    space: &'a ParameterSpace,
    reference: &'a Reference,
    metric: Metric,
    x: DVector<f64>,
    /// All residuals at `x`, or `None` where `x` gives no valid model.
    residuals: Option<Vec<f64>>,
    evaluations: usize,
    jacobians: AtomicUsize,
    max_iterations: usize,
    /// The error at or below which the start is exact ([`EXACT_FRACTION`]), and whether it was.
    exact_below: f64,
    exact: AtomicBool,
    progress: Option<&'a Progress>,
}

/// The outcome of one start ([`Fitter::run_start`]).
pub struct Run {
    x: Vec<f64>,
    error: f64,
    evaluations: usize,
    iterations: usize,
    termination: String,
}

/// Why a start stopped whose error fell below [`EXACT_FRACTION`] of the data's.
pub const EXACT: &str = "exact at f32 resolution";

/// Why LM stopped, in words.
fn termination_text(reason: &TerminationReason) -> String {
    match reason {
        TerminationReason::Converged { .. } => "converged".to_string(),
        TerminationReason::Orthogonal => "converged (gradient)".to_string(),
        TerminationReason::ResidualsZero => "exact".to_string(),
        TerminationReason::LostPatience => "stopped at the evaluation limit".to_string(),
        TerminationReason::User("jacobian") => "stopped at the iteration limit".to_string(),
        TerminationReason::NoImprovementPossible(_) => {
            "no further improvement at f32 resolution".to_string()
        }
        other => format!("{other:?}"),
    }
}

impl Problem<'_> {
    fn model_at(&self, x: &[f64]) -> Option<Box<dyn Brdf>> {
        let values = self.space.values(x).ok()?;
        self.space.info().instantiate(&values).ok()
    }

    fn residuals_at(&self, x: &[f64]) -> Option<Vec<f64>> {
        let model = self.model_at(x)?;
        let mut out = vec![0.0; 3 * self.reference.len()];
        self.reference
            .residuals(model.as_ref(), self.metric, &mut out);
        Some(out)
    }

    /// `JᵀJ` and `Jᵀr` at `x` (whose residuals are `r`) by forward differences, chunk by chunk
    /// over the grid, in parallel.
    fn normal_equations(&self, r: &[f64]) -> Option<(DMatrix<f64>, DVector<f64>)> {
        let n = self.x.len();
        let models: Vec<Box<dyn Brdf>> = (0..n)
            .map(|j| {
                let mut x = self.x.as_slice().to_vec();
                x[j] += STEP;
                self.model_at(&x)
            })
            .collect::<Option<_>>()?;
        let zero = || (DMatrix::zeros(n, n), DVector::zeros(n));
        // Each chunk's sums in parallel, then added in the grid's order, so that a fit gives the
        // same numbers on every run (a parallel reduction's order depends on the scheduling).
        let chunks: Vec<(DMatrix<f64>, DVector<f64>)> = self
            .reference
            .columns()
            .par_iter()
            .zip(r.par_chunks(3 * CHUNK))
            .map(|(columns, r)| {
                let m = r.len();
                let mut rows = vec![0.0; n * m];
                for (column, model) in rows.chunks_exact_mut(m).zip(&models) {
                    columns.residuals(model.as_ref(), self.metric, column);
                    for (c, at_x) in column.iter_mut().zip(r) {
                        *c = (*c - at_x) / STEP;
                    }
                }
                let (mut jtj, mut jtr) = zero();
                compact::accumulate(&rows, r, &mut jtj, &mut jtr);
                (jtj, jtr)
            })
            .collect();
        Some(
            chunks
                .into_iter()
                .fold(zero(), |a, b| (a.0 + b.0, a.1 + b.1)),
        )
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x.copy_from(x);
        self.residuals = self.residuals_at(x.as_slice());
        self.evaluations += 1;
        if let (Some(progress), Some(r)) = (self.progress, &self.residuals) {
            progress.record_error(norm(r));
        }
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let r = self.residuals.as_ref()?;
        Some(compact::residuals(norm(r), self.x.len()))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        // LM asks for a Jacobian after each accepted step, so refusing one ends the start at
        // the values it accepted last.
        if self.jacobians.load(Ordering::Relaxed) >= self.max_iterations
            || self.progress.is_some_and(Progress::is_cancelled)
        {
            return None;
        }
        let r = self.residuals.as_ref()?;
        let error = norm(r);
        if error <= self.exact_below {
            self.exact.store(true, Ordering::Relaxed);
            return None;
        }
        self.jacobians.fetch_add(1, Ordering::Relaxed);
        if let Some(progress) = self.progress {
            progress.iterations.fetch_add(1, Ordering::Relaxed);
        }
        let (jtj, jtr) = self.normal_equations(r)?;
        Some(compact::jacobian(&jtj, &jtr, error))
    }
}

/// `‖r‖`.
fn norm(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// One fit taken apart into its starts, for a caller that runs them one at a time (the
/// explorer in a browser, which has no threads, runs one start per frame):
/// [`Fitter::new`], then [`Fitter::run_start`] for each of [`Fitter::starts`] in any order, then
/// [`Fitter::finish`]. [`fit`] is these three with the starts run in parallel; the result does
/// not depend on the order.
pub struct Fitter {
    info: &'static ModelInfo,
    space: ParameterSpace,
    solver: LevenbergMarquardt<f64>,
    starts: Vec<Vec<f64>>,
    metric: Metric,
    max_iterations: usize,
    /// [`EXACT_FRACTION`] of the data's own error.
    exact_below: f64,
    progress: Option<Arc<Progress>>,
    started: Instant,
}

/// The data's own `E` under `metric`: the error of a BRDF that is zero everywhere.
fn data_error(reference: &Reference, metric: Metric) -> f64 {
    let zero = brdfx_core::models::lambert::Lambert {
        diffuse: brdfx_core::glam::Vec3::ZERO,
    };
    let mut r = vec![0.0; 3 * reference.len()];
    reference.residuals(&zero, metric, &mut r);
    norm(&r)
}

impl Fitter {
    /// The fit of `info` to `reference` as [`fit`] describes it, its starts made and none run.
    pub fn new(
        info: &'static ModelInfo,
        base: &ParamValues,
        init: &ParamValues,
        reference: &Reference,
        options: &FitOptions,
    ) -> Result<Fitter, String> {
        if reference.is_empty() {
            return Err("no measured grid point to fit".to_string());
        }
        let started = Instant::now();
        let space = ParameterSpace::new(
            info,
            base.clone(),
            &options.fixed,
            &options.ties,
            &options.grey,
        )?;
        if space.is_empty() {
            return Err(format!("model '{}' has no free parameter to fit", info.id));
        }
        let solver = LevenbergMarquardt::new()
            .with_ftol(1e-7)
            .with_xtol(1e-7)
            .with_gtol(1e-9)
            .with_patience(options.patience);
        let mut starts = space.starts(init, &options.start_fractions);
        if starts.len() > 1
            && let Some(peak) = crate::starts::Peak::of(reference)
        {
            starts.pop();
            starts.insert(1, peak.start(&space, &starts[0]));
        }
        if let Some(progress) = &options.progress {
            progress.starts.fetch_add(starts.len(), Ordering::Relaxed);
        }
        Ok(Fitter {
            info,
            space,
            solver,
            starts,
            metric: options.metric,
            max_iterations: options.max_iterations,
            exact_below: EXACT_FRACTION * data_error(reference, options.metric),
            progress: options.progress.clone(),
            started,
        })
    }

    /// How many starts there are.
    pub fn starts(&self) -> usize {
        self.starts.len()
    }

    /// Runs start `index` on `reference` (the one given to [`Fitter::new`]); after a cancel, a
    /// start not yet begun is not run.
    pub fn run_start(&self, index: usize, reference: &Reference) -> Run {
        let start = self.starts[index].clone();
        let n = start.len();
        if self.progress.as_deref().is_some_and(Progress::is_cancelled) {
            return Run {
                x: start,
                error: f64::INFINITY,
                evaluations: 0,
                iterations: 0,
                termination: "cancelled".to_string(),
            };
        }
        let mut problem = Problem {
            space: &self.space,
            reference,
            metric: self.metric,
            x: DVector::from_vec(start.clone()),
            residuals: None,
            evaluations: 0,
            jacobians: AtomicUsize::new(0),
            max_iterations: self.max_iterations,
            exact_below: self.exact_below,
            exact: AtomicBool::new(false),
            progress: self.progress.as_deref(),
        };
        problem.set_params(&DVector::from_vec(start));
        let (problem, report) = self.solver.minimize(problem);
        // The error at the returned coordinates, whatever LM tried last.
        let error = problem
            .residuals_at(problem.x.as_slice())
            .map_or(f64::INFINITY, |r| norm(&r));
        let jacobians = problem.jacobians.load(Ordering::Relaxed);
        if let Some(progress) = &self.progress {
            progress.starts_done.fetch_add(1, Ordering::Relaxed);
        }
        Run {
            x: problem.x.as_slice().to_vec(),
            error: if error.is_finite() {
                error
            } else {
                f64::INFINITY
            },
            evaluations: problem.evaluations + 1 + n * jacobians,
            iterations: jacobians,
            termination: if problem.exact.load(Ordering::Relaxed) {
                EXACT.to_string()
            } else {
                termination_text(&report.termination)
            },
        }
    }

    /// The fit from the runs of every start (in the order of their indices); [`CANCELLED`]
    /// when the fit was cancelled.
    pub fn finish(self, runs: Vec<Run>) -> Result<Fit, String> {
        if self.progress.as_deref().is_some_and(Progress::is_cancelled) {
            return Err(CANCELLED.to_string());
        }
        let starts = runs.len();
        let evaluations = runs.iter().map(|r| r.evaluations).sum();
        let errors: Vec<f64> = runs.iter().map(|r| r.error).collect();
        let (best_start, best) = runs
            .into_iter()
            .enumerate()
            .min_by(|a, b| a.1.error.total_cmp(&b.1.error))
            .ok_or_else(|| "no start was run".to_string())?;
        let Run {
            x,
            error,
            iterations,
            termination,
            ..
        } = best;
        let values = self.space.values(&x).map_err(|e| e.to_string())?;
        let at_bounds = self.space.at_bounds(&x);
        Ok(Fit {
            model: self.info,
            metric: self.metric,
            values,
            error,
            evaluations,
            iterations,
            starts,
            best_start,
            termination,
            seconds: self.started.elapsed().as_secs_f64(),
            at_bounds,
            untied: None,
            other_minima: other_minima(&errors, error, self.exact_below),
        })
    }
}

/// Fits `info` to `reference`: free parameters are all but `options.fixed`, which keep their
/// value in `base`; the first start is `init`. Errors when the reference is empty or no parameter
/// is free, and with [`CANCELLED`] when `options.progress` was cancelled.
pub fn fit(
    info: &'static ModelInfo,
    base: &ParamValues,
    init: &ParamValues,
    reference: &Reference,
    options: &FitOptions,
) -> Result<Fit, String> {
    let fitter = Fitter::new(info, base, init, reference, options)?;
    let runs: Vec<Run> = (0..fitter.starts())
        .into_par_iter()
        .map(|index| fitter.run_start(index, reference))
        .collect();
    fitter.finish(runs)
}

/// `info` fitted to isotropic data (every MERL table): a model with an anisotropic pair
/// (`nu`, `nv`; `alpha_x`, `alpha_y`: [`crate::space::isotropic_ties`]) is fitted with the
/// pair tied, then untied from the tied optimum; the tied fit is the result and the untied
/// one's error and values are kept in [`Fit::untied`]. The untied fit is lower (on GGX data,
/// Ashikhmin–Shirley by 2–18 % with `nv` up to 4× `nu`) only because the grid sees the data at
/// `φi = 0` alone: a lobe stretched along the tangent matches that one azimuth better and every
/// other one worse, which isotropic data rule out. Other models are fitted as [`fit`] does.
/// The counts (evaluations, starts, seconds) are both fits'.
pub fn fit_isotropic(
    info: &'static ModelInfo,
    base: &ParamValues,
    init: &ParamValues,
    reference: &Reference,
    options: &FitOptions,
) -> Result<Fit, String> {
    let ties = crate::space::isotropic_ties(info)
        .into_iter()
        .filter(|t| !options.fixed.contains(&t.0) && !options.fixed.contains(&t.1))
        .collect::<Vec<_>>();
    if ties.is_empty() {
        return fit(info, base, init, reference, options);
    }
    let tied_options = FitOptions {
        ties: [options.ties.clone(), ties].concat(),
        ..options.clone()
    };
    let tied = fit(info, base, init, reference, &tied_options)?;
    let untied_options = FitOptions {
        start_fractions: Vec::new(),
        ..options.clone()
    };
    let untied = fit(info, base, &tied.values, reference, &untied_options)?;
    Ok(Fit {
        evaluations: tied.evaluations + untied.evaluations,
        starts: tied.starts + untied.starts,
        seconds: tied.seconds + untied.seconds,
        untied: Some((untied.error, untied.values)),
        ..tied
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_within_one_percent_share_a_minimum() {
        let errors = [0.5, 0.100_01, 0.1, 0.2, 0.201, 0.35];
        assert_eq!(
            other_minima(&errors, 0.1, 0.0),
            [(3, 0.2), (5, 0.35), (0, 0.5)]
        );
        assert!(other_minima(&[0.1, 0.1005], 0.1, 0.0).is_empty());
        // Errors at the exact level differ by more than 1 % and are still one minimum.
        let exact = [8.2e-8, 8.4e-8, 1.08e-7, 0.2];
        assert_eq!(other_minima(&exact, 8.2e-8, 1e-7), [(3, 0.2)]);
    }

    /// GGX (α 0.3, diffuse 0.2) on a coarse grid (12 × 12 × 24 cells), and GGX's info.
    fn ggx_reference() -> (&'static ModelInfo, Reference) {
        let info = brdfx_core::models::lookup("ggx").unwrap();
        let mut truth = info.defaults();
        truth.set_text("alpha", "0.3").unwrap();
        truth.set_text("diffuse", "0.2").unwrap();
        let model = info.instantiate(&truth).unwrap();
        let grid = crate::Grid::new(12, 24, 80.0).unwrap();
        (info, Reference::sample(model.as_ref(), &|_, _| true, &grid))
    }

    fn watched(progress: &Arc<Progress>) -> FitOptions {
        FitOptions {
            progress: Some(Arc::clone(progress)),
            ..FitOptions::default()
        }
    }

    #[test]
    fn the_progress_counts_what_the_fit_did() {
        let (info, reference) = ggx_reference();
        let progress = Arc::new(Progress::default());
        let defaults = info.defaults();
        let found = fit(info, &defaults, &defaults, &reference, &watched(&progress)).unwrap();
        assert_eq!(progress.starts(), found.starts);
        assert_eq!(progress.starts_done(), found.starts);
        assert!(progress.iterations() >= found.iterations && found.iterations > 0);
        // The lowest error evaluated is the winner's, or a trial step's at most as low.
        let lowest = progress.lowest_error().unwrap();
        assert!(
            lowest <= found.error * (1.0 + 1e-12),
            "{lowest} {}",
            found.error
        );
        assert!(!progress.is_cancelled());
    }

    #[test]
    fn a_cancel_between_starts_runs_no_further_start() {
        let (info, reference) = ggx_reference();
        let progress = Arc::new(Progress::default());
        let defaults = info.defaults();
        let fitter =
            Fitter::new(info, &defaults, &defaults, &reference, &watched(&progress)).unwrap();
        assert_eq!(progress.starts(), fitter.starts());
        let first = fitter.run_start(0, &reference);
        assert!(first.error.is_finite() && first.iterations > 0);
        let after_one = progress.iterations();
        progress.cancel();
        let second = fitter.run_start(1, &reference);
        assert_eq!((second.evaluations, second.iterations), (0, 0));
        assert_eq!(second.termination, "cancelled");
        assert_eq!(progress.iterations(), after_one);
        assert_eq!(progress.starts_done(), 1);
        assert_eq!(fitter.finish(vec![first, second]).unwrap_err(), CANCELLED);
    }

    /// A cancel from another thread while the starts run: the fit returns [`CANCELLED`], the
    /// running starts stop at their next iteration and the others do not run.
    #[test]
    fn a_cancel_from_another_thread_stops_a_running_fit() {
        let (info, reference) = ggx_reference();
        let defaults = info.defaults();
        let whole = Arc::new(Progress::default());
        fit(info, &defaults, &defaults, &reference, &watched(&whole)).unwrap();
        let progress = Arc::new(Progress::default());
        let options = watched(&progress);
        let (result, at_cancel) = std::thread::scope(|scope| {
            let running = scope.spawn(|| fit(info, &defaults, &defaults, &reference, &options));
            while progress.iterations() == 0 {
                std::thread::yield_now();
            }
            let at_cancel = progress.iterations();
            progress.cancel();
            (running.join().unwrap(), at_cancel)
        });
        assert_eq!(result.unwrap_err(), CANCELLED);
        // At most one more iteration per start that was running (one per thread).
        let threads = rayon::current_num_threads();
        assert!(
            progress.iterations() <= at_cancel + threads,
            "{} iterations after the cancel at {at_cancel}",
            progress.iterations()
        );
        assert!(progress.iterations() < whole.iterations());
    }
}
