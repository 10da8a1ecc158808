//! The fit panel: an analytic model fitted to a measured (MERL) entry of the list, as `brdfx
//! fit` does it (`brdfx_fit`, docs/fitting.md). The user picks the data, the model, the metric,
//! the starts and the ties (`nu = nv` and the like for isotropic data, a grey colour) and
//! presses "Fit"; the fit runs in the background ([`crate::platform::background`]: a thread on
//! the desktop, one start per frame in a browser) while the panel shows the starts done, the
//! iterations and the lowest error so far, with "Cancel". The fitted model joins the list as
//! an entry of its own ("ggx fit of gold.binary"), so every view draws it over the data; the
//! panel shows its error under every metric on the report grid (1° × 1° × 2°, as `brdfx fit`
//! prints), the values that ended at a bound of their admissible range, the values as `--set`
//! arguments (copyable) and "save .bparam".

use crate::bparam;
use crate::entry::{BrdfEntry, PALETTE, Source};
use crate::panels::brdf_list::file_stem;
use crate::platform::{self, Background, Steps};
use crate::state::AppState;
use brdfx_core::measured::Measured;
use brdfx_core::{ModelInfo, ParamKind};
use brdfx_fit::fit::Run;
use brdfx_fit::report::set_arguments;
use brdfx_fit::space::{Tie, isotropic_ties};
use brdfx_fit::{
    CANCELLED, Errors, Fit, FitOptions, FitPoints, Fitter, Grid, Metric, Progress, Reference,
    SteppedErrors, fit,
};
use std::sync::Arc;
use web_time::Duration;

/// How often the panel looks at a running fit (and, in a browser, does its next step).
const POLL_INTERVAL: Duration = Duration::from_millis(50);

/// Rows of `θi` of the report grid whose errors a step computes (its 80 rows below the cut-off in
/// pieces of some tens of milliseconds natively, so that a page's frame stays short).
const ERROR_ROWS_PER_STEP: usize = 4;

/// What a fit is given.
#[derive(Clone)]
pub struct FitRequest {
    /// The measured data and the list's label of it.
    pub data: Arc<Measured>,
    pub data_label: String,
    pub model: &'static ModelInfo,
    /// Metric, ties, grey colours, starts; the progress that the panel watches.
    pub options: FitOptions,
    /// The points the fit minimises over (the table's bins, [`FitPoints::default`], in the
    /// panel, as `brdfx fit` does).
    pub points: FitPoints,
}

/// A finished fit: the result, and its error under every metric on [`Grid::REPORT`].
#[derive(Clone, Debug)]
pub struct Fitted {
    pub fit: Fit,
    pub errors: Errors,
}

/// Where a [`FitJob`] has got to.
enum Stage {
    /// The data are to be sampled on the fitting grid.
    Sample,
    /// The starts, run one per step.
    Starts {
        reference: Reference,
        fitter: Fitter,
        runs: Vec<Run>,
    },
    /// The fit, whose errors on the report grid are being computed, some rows a step.
    Errors { fit: Fit, errors: SteppedErrors },
}

/// A fit as [`Steps`]: the data sampled on the fitting points, then one start per step, then the
/// errors on the report grid, [`ERROR_ROWS_PER_STEP`] rows a step. [`Steps::run_to_end`] (a thread on the desktop) runs the starts
/// in parallel as [`brdfx_fit::fit`] does; the result is the same.
pub struct FitJob {
    request: FitRequest,
    stage: Option<Stage>,
}

impl FitJob {
    pub fn new(request: FitRequest) -> Self {
        Self {
            request,
            stage: Some(Stage::Sample),
        }
    }

    fn cancelled(&self) -> bool {
        self.request
            .options
            .progress
            .as_deref()
            .is_some_and(Progress::is_cancelled)
    }

    /// The data on the fitting points.
    fn reference(&self) -> Result<Reference, String> {
        self.request.points.reference(&self.request.data)
    }

    /// The starting values: the model's defaults (every float and colour free).
    fn defaults(&self) -> brdfx_core::ParamValues {
        self.request.model.defaults()
    }

    /// The errors of `fit` on the report grid.
    fn finish(&self, fit: Fit) -> Result<Fitted, String> {
        if self.cancelled() {
            return Err(CANCELLED.to_string());
        }
        let errors = fit.errors(&Reference::measured(&self.request.data, &Grid::REPORT)?);
        Ok(Fitted { fit, errors })
    }

    /// The next stage after `stage`, or the result.
    fn advance(&self, stage: Stage) -> Next {
        if self.cancelled() {
            return Next::Done(Err(CANCELLED.to_string()));
        }
        let request = &self.request;
        match stage {
            Stage::Sample => {
                let defaults = self.defaults();
                let started = self.reference().and_then(|reference| {
                    let fitter = Fitter::new(
                        request.model,
                        &defaults,
                        &defaults,
                        &reference,
                        &request.options,
                    )?;
                    Ok(Stage::Starts {
                        reference,
                        fitter,
                        runs: Vec::new(),
                    })
                });
                started.map_or_else(|e| Next::Done(Err(e)), Next::Stage)
            }
            Stage::Starts {
                reference,
                fitter,
                mut runs,
            } if runs.len() < fitter.starts() => {
                runs.push(fitter.run_start(runs.len(), &reference));
                Next::Stage(Stage::Starts {
                    reference,
                    fitter,
                    runs,
                })
            }
            Stage::Starts { fitter, runs, .. } => {
                let errors = fitter.finish(runs).and_then(|fit| {
                    let model = fit
                        .model
                        .instantiate(&fit.values)
                        .map_err(|e| e.to_string())?;
                    let data = Arc::clone(&request.data);
                    let errors = SteppedErrors::new(data, model, Grid::REPORT, ERROR_ROWS_PER_STEP);
                    Ok(Stage::Errors { fit, errors })
                });
                errors.map_or_else(|e| Next::Done(Err(e)), Next::Stage)
            }
            Stage::Errors {
                fit,
                errors: mut stepped,
            } => match stepped.step() {
                Some(errors) => Next::Done(errors.map(|errors| Fitted { fit, errors })),
                None => Next::Stage(Stage::Errors {
                    fit,
                    errors: stepped,
                }),
            },
        }
    }
}

/// What a step of a [`FitJob`] leads to.
enum Next {
    Stage(Stage),
    Done(Result<Fitted, String>),
}

impl Steps for FitJob {
    type Output = Result<Fitted, String>;

    fn step(&mut self) -> Option<Self::Output> {
        let stage = self.stage.take()?;
        match self.advance(stage) {
            Next::Stage(next) => {
                self.stage = Some(next);
                None
            }
            Next::Done(result) => Some(result),
        }
    }

    fn run_to_end(self) -> Self::Output {
        let request = &self.request;
        let defaults = self.defaults();
        let reference = self.reference()?;
        let found = fit(
            request.model,
            &defaults,
            &defaults,
            &reference,
            &request.options,
        )?;
        self.finish(found)
    }
}

/// A fit under way.
struct Running {
    work: Background<Result<Fitted, String>>,
    progress: Arc<Progress>,
    model: &'static ModelInfo,
    metric: Metric,
    data_label: String,
}

/// The last fit's outcome as the panel shows it.
struct Outcome {
    /// The entry that joined the list (kept here for "save .bparam").
    entry: BrdfEntry,
    fitted: Fitted,
}

/// The panel's choices and the fit it runs or ran.
pub struct FitPanel {
    /// The measured entry fitted, by its source (path).
    pub data: Option<String>,
    pub model: &'static ModelInfo,
    pub metric: Metric,
    /// Starts in all (the first from the defaults, one from the data's peak, the others
    /// spread over the ranges).
    pub starts: usize,
    /// Fit the model's anisotropic pairs as one (`nu = nv`, `alpha_x = alpha_y`).
    pub isotropic: bool,
    /// Colour parameters fitted as one grey value.
    pub grey: Vec<String>,
    running: Option<Running>,
    outcome: Option<Outcome>,
    /// Why the last fit ended without a result.
    failure: Option<String>,
}

impl Default for FitPanel {
    fn default() -> Self {
        Self {
            data: None,
            model: brdfx_core::models::lookup("ggx").expect("ggx is registered"),
            metric: Metric::Ngan,
            starts: 4,
            isotropic: true,
            grey: Vec::new(),
            running: None,
            outcome: None,
            failure: None,
        }
    }
}

/// The measured entries of the list: (source key, label, data).
fn measured_entries(state: &AppState) -> Vec<(String, String, Arc<Measured>)> {
    state
        .entries
        .iter()
        .filter_map(|e| match &e.source {
            Source::Measured { path, model } => {
                Some((path.clone(), e.label.clone(), Arc::clone(model)))
            }
            _ => None,
        })
        .collect()
}

impl FitPanel {
    /// Whether the panel has anything to show: a measured entry to fit, a fit running or one
    /// to report.
    pub fn wanted(&self, state: &AppState) -> bool {
        self.running.is_some()
            || self.outcome.is_some()
            || state
                .entries
                .iter()
                .any(|e| matches!(e.source, Source::Measured { .. }))
    }

    /// Whether a fit is running.
    pub fn is_running(&self) -> bool {
        self.running.is_some()
    }

    /// The options of a fit as the panel's choices set them, watched by `progress`.
    fn options(&self, progress: &Arc<Progress>) -> FitOptions {
        let ties: Vec<Tie> = if self.isotropic {
            isotropic_ties(self.model)
        } else {
            Vec::new()
        };
        let grey = self
            .grey
            .iter()
            .filter(|name| colour_names(self.model).contains(&name.as_str()))
            .cloned()
            .collect();
        FitOptions {
            metric: self.metric,
            ties,
            grey,
            start_fractions: FitOptions::start_fractions_for(self.starts),
            progress: Some(Arc::clone(progress)),
            ..FitOptions::default()
        }
    }

    /// Starts fitting the panel's model to `data`.
    fn start(&mut self, data_label: String, data: Arc<Measured>) {
        let progress = Arc::new(Progress::default());
        let request = FitRequest {
            data,
            data_label: data_label.clone(),
            model: self.model,
            options: self.options(&progress),
            points: FitPoints::default(),
        };
        self.failure = None;
        self.running = Some(Running {
            work: platform::background(FitJob::new(request)),
            progress,
            model: self.model,
            metric: self.metric,
            data_label,
        });
    }

    /// Collects a finished fit: its model joins the list.
    fn collect(&mut self, state: &mut AppState) {
        let Some(running) = self.running.as_mut() else {
            return;
        };
        let Some(result) = running.work.poll() else {
            return;
        };
        let running = self.running.take().expect("looked at above");
        match result {
            Ok(fitted) => {
                let colour = PALETTE[state.entries.len() % PALETTE.len()];
                let mut entry = BrdfEntry::builtin(running.model, colour);
                entry.label = format!("{} fit of {}", running.model.id, running.data_label);
                entry.values = fitted.fit.values.clone();
                state.report_notice(format!("{}: added to the list", entry.label));
                state.entries.push(entry.clone());
                self.outcome = Some(Outcome { entry, fitted });
            }
            Err(e) if e == CANCELLED => self.failure = Some(e),
            Err(e) => {
                let message = format!("{} fit of {}: {e}", running.model.id, running.data_label);
                state.report_error(message.clone());
                self.failure = Some(message);
            }
        }
    }

    /// Draws the panel into `ui`; a finished fit's model joins `state`'s list.
    pub fn ui(&mut self, ui: &mut egui::Ui, state: &mut AppState) {
        self.collect(state);
        ui.heading("Fit a model");
        let measured = measured_entries(state);
        if measured.is_empty() {
            ui.label("open a MERL .binary file (\"open file…\") to fit a model to it");
        } else {
            self.choices(ui, &measured);
        }
        if let Some(running) = &self.running {
            ui.ctx().request_repaint_after(POLL_INTERVAL);
            progress_ui(ui, running);
        } else if let Some(failure) = &self.failure {
            ui.colored_label(ui.visuals().warn_fg_color, failure);
        }
        if let Some(outcome) = &self.outcome {
            ui.separator();
            if let Some((name, text)) = outcome_ui(ui, outcome) {
                state.export(&name, text.as_bytes());
            }
        }
    }

    /// The data, model, metric, starts and ties, and the "Fit" button.
    fn choices(&mut self, ui: &mut egui::Ui, measured: &[(String, String, Arc<Measured>)]) {
        let picked = self
            .data
            .as_ref()
            .and_then(|key| measured.iter().find(|(k, _, _)| k == key))
            .unwrap_or(&measured[0]);
        self.data = Some(picked.0.clone());
        egui::Grid::new("fit choices")
            .num_columns(2)
            .show(ui, |ui| {
                let label = ui.label("fit data");
                egui::ComboBox::from_id_salt("fit data")
                    .selected_text(picked.1.clone())
                    .show_ui(ui, |ui| {
                        for (key, label, _) in measured {
                            ui.selectable_value(&mut self.data, Some(key.clone()), label);
                        }
                    })
                    .response
                    .labelled_by(label.id);
                ui.end_row();
                let label = ui.label("fit model");
                egui::ComboBox::from_id_salt("fit model")
                    .selected_text(self.model.id)
                    .show_ui(ui, |ui| {
                        for &info in brdfx_core::models::REGISTRY {
                            let picked = ui
                                .selectable_label(self.model.id == info.id, info.id)
                                .on_hover_text(info.name);
                            if picked.clicked() {
                                self.model = info;
                            }
                        }
                    })
                    .response
                    .labelled_by(label.id);
                ui.end_row();
                let label = ui.label("metric");
                egui::ComboBox::from_id_salt("fit metric")
                    .selected_text(self.metric.name())
                    .show_ui(ui, |ui| {
                        for metric in Metric::ALL {
                            ui.selectable_value(&mut self.metric, metric, metric.name());
                        }
                    })
                    .response
                    .labelled_by(label.id)
                    .on_hover_text("the error minimised (docs/fitting.md)");
                ui.end_row();
                let label = ui.label("starts");
                ui.add(egui::DragValue::new(&mut self.starts).range(1..=16))
                    .labelled_by(label.id)
                    .on_hover_text(
                        "the model's defaults, the data's peak, then values spread over the \
                         admissible ranges; the lowest error wins",
                    );
                ui.end_row();
            });
        let ties = isotropic_ties(self.model);
        if !ties.is_empty() {
            let names: Vec<String> = ties.iter().map(|t| format!("{} = {}", t.0, t.1)).collect();
            ui.checkbox(&mut self.isotropic, format!("tie {}", names.join(", ")))
                .on_hover_text("isotropic data (every MERL table): the pair fitted as one value");
        }
        let colours = colour_names(self.model);
        if !colours.is_empty() {
            ui.horizontal_wrapped(|ui| {
                ui.label("grey");
                for name in colours {
                    let mut grey = self.grey.iter().any(|g| g == name);
                    if ui
                        .checkbox(&mut grey, name)
                        .on_hover_text(format!("{name}'s three channels fitted as one"))
                        .changed()
                    {
                        self.grey.retain(|g| g != name);
                        if grey {
                            self.grey.push(name.to_string());
                        }
                    }
                }
            });
        }
        if platform::IN_BROWSER {
            ui.weak(
                "in a browser the fit runs one start per frame: the page pauses while a start \
                 runs (seconds)",
            );
        }
        let idle = self.running.is_none();
        let fit = ui.add_enabled(idle, egui::Button::new("Fit"));
        platform::publish_rect("fit", fit.rect);
        if fit.clicked() {
            self.start(picked.1.clone(), Arc::clone(&picked.2));
        }
    }
}

/// The names of `info`'s colour parameters.
fn colour_names(info: &ModelInfo) -> Vec<&'static str> {
    info.params
        .iter()
        .filter(|p| matches!(p.kind, ParamKind::Colour { .. }))
        .map(|p| p.name)
        .collect()
}

/// A running fit's progress, and "Cancel".
fn progress_ui(ui: &mut egui::Ui, running: &Running) {
    let progress = &running.progress;
    ui.horizontal(|ui| {
        ui.spinner();
        ui.label(format!(
            "fitting {} to {}",
            running.model.id, running.data_label
        ));
    });
    let error = progress.lowest_error().map_or("—".to_string(), |e| {
        format!("{} {e:.4e}", running.metric.name())
    });
    ui.label(format!(
        "{} of {} starts done, {} iterations, lowest error {error}",
        progress.starts_done(),
        progress.starts(),
        progress.iterations()
    ));
    let cancel = ui.add_enabled(!progress.is_cancelled(), egui::Button::new("Cancel"));
    if cancel.clicked() {
        progress.cancel();
    }
}

/// A finished fit: its entry, errors, bounds, `--set` arguments and "save .bparam"; the
/// `.bparam` file to export when asked.
fn outcome_ui(ui: &mut egui::Ui, outcome: &Outcome) -> Option<(String, String)> {
    let fit = &outcome.fitted.fit;
    ui.strong(&outcome.entry.label);
    ui.label(format!("minimised: {}", fit.metric.name()))
        .on_hover_text(format!(
            "{} iterations of the best start ({} of {}), {} evaluations, {}, {:.2} s",
            fit.iterations,
            fit.best_start + 1,
            fit.starts,
            fit.evaluations,
            fit.termination,
            fit.seconds
        ));
    ui.label("error on the report grid (1° × 1° × 2°):");
    egui::Grid::new("fit errors").num_columns(2).show(ui, |ui| {
        for metric in Metric::ALL {
            ui.label(metric.name());
            ui.label(format!("{:.6e}", outcome.fitted.errors.get(metric)));
            ui.end_row();
        }
    });
    if fit.at_bounds.is_empty() {
        ui.label("no value at a bound of its admissible range");
    } else {
        for bound in &fit.at_bounds {
            ui.colored_label(ui.visuals().warn_fg_color, format!("at a bound: {bound}"));
        }
    }
    for (start, error) in &fit.other_minima {
        ui.weak(format!(
            "start {} ended in another minimum: {error:.4e}, {:.1} % above",
            start + 1,
            100.0 * (error / fit.error - 1.0)
        ));
    }
    let arguments = set_arguments(&fit.values);
    let ngan = outcome.fitted.errors.get(Metric::Ngan);
    platform::publish("fit_result", &format!("{arguments}\nngan {ngan:.6e}"));
    ui.add(egui::Label::new(egui::RichText::new(&arguments).monospace()).selectable(true));
    let mut export = None;
    ui.horizontal(|ui| {
        if ui
            .button("copy --set")
            .on_hover_text("the values as brdfx eval / render take them")
            .clicked()
        {
            ui.ctx().copy_text(arguments.clone());
        }
        if ui.button("save fit .bparam").clicked() {
            export = Some((
                format!("{}.bparam", file_stem(&outcome.entry.label)),
                bparam::to_text(&outcome.entry),
            ));
        }
    });
    export
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::measured::{Interpolation, tabulate};

    /// GGX (α 0.2, diffuse 0.1, specular 0.7) tabulated into the MERL grid, without noise.
    fn tabulated_ggx() -> Arc<Measured> {
        let info = brdfx_core::models::lookup("ggx").unwrap();
        let mut truth = info.defaults();
        truth
            .apply_assignments(&["alpha=0.2", "diffuse=0.1", "specular=0.7"])
            .unwrap();
        let model = info.instantiate(&truth).unwrap();
        Arc::new(Measured::new(
            Arc::new(tabulate(model.as_ref())),
            Interpolation::Trilinear,
        ))
    }

    fn request(progress: &Arc<Progress>) -> FitRequest {
        let panel = FitPanel {
            starts: 2,
            ..FitPanel::default()
        };
        FitRequest {
            data: tabulated_ggx(),
            data_label: "ggx.binary".to_string(),
            model: panel.model,
            options: panel.options(progress),
            // Coarse, to keep the test short.
            points: FitPoints::Grid(Grid::new(12, 24, Grid::DEFAULT_CUTOFF_DEGREES).unwrap()),
        }
    }

    /// Step by step (a browser's way) and all at once (the desktop's) give the same fit.
    #[test]
    fn a_fit_in_steps_is_the_fit_run_at_once() {
        let progress = Arc::new(Progress::default());
        let mut job = FitJob::new(request(&progress));
        let mut steps = 1;
        let stepped = loop {
            if let Some(result) = job.step() {
                break result.unwrap();
            }
            steps += 1;
        };
        // Sample, two starts, finish; then the report grid's errors in three stages (the data,
        // the metrics' columns, the sums) of its rows over ERROR_ROWS_PER_STEP pieces each.
        let pieces = Grid::REPORT.rows().div_ceil(ERROR_ROWS_PER_STEP);
        assert_eq!(steps, 4 + 3 * pieces);
        assert_eq!(progress.starts_done(), 2);
        let whole = FitJob::new(request(&Arc::new(Progress::default())))
            .run_to_end()
            .unwrap();
        assert_eq!(stepped.fit.values, whole.fit.values);
        assert_eq!(stepped.errors, whole.errors);
    }

    /// "Cancel" ends a fit at its next step, without a result.
    #[test]
    fn a_cancelled_fit_ends_without_a_result() {
        let progress = Arc::new(Progress::default());
        let mut job = FitJob::new(request(&progress));
        assert!(job.step().is_none(), "sampled");
        assert!(job.step().is_none(), "the first start");
        progress.cancel();
        assert!(matches!(job.step(), Some(Err(e)) if e == CANCELLED));
        assert_eq!(progress.starts_done(), 1);
        assert!(job.step().is_none(), "nothing after the end");
        // On a thread, cancelled before it starts.
        let progress = Arc::new(Progress::default());
        progress.cancel();
        assert_eq!(
            FitJob::new(request(&progress)).run_to_end().unwrap_err(),
            CANCELLED
        );
    }
}
