//! The explorer application: the BRDF list and global controls on the left, the views as
//! tabs in the middle, the fit panel on the right (while the list holds measured data), the
//! error panel at the bottom; files open from the command line, the
//! file dialog or by dropping them on the window; workspaces save and load as TOML, and (in a
//! browser) live in the address bar as a link ([`crate::link`]). What differs in a browser is
//! behind [`crate::platform`].

use crate::entry::{BrdfEntry, PALETTE};
use crate::gpu::SharedGpu;
use crate::panels::{brdf_list::BrdfList, errors, fit::FitPanel, global_controls};
use crate::platform::{self, Arrival, Inbox};
use crate::state::AppState;
use crate::views::{View, ViewContext, all_views};
use crate::{link, workspace};
use std::path::Path;
use web_time::{Duration, Instant};

/// What the file dialog offers: the files [`ExplorerApp::open`] takes, and workspaces.
pub const OPENED_EXTENSIONS: [&str; 5] = ["brdf", "binary", "bparam", "toml", "obj"];

/// How often the address bar's workspace link is brought up to date (in a browser).
const LINK_INTERVAL: Duration = Duration::from_millis(500);

/// The models shown when the explorer starts with nothing to open: the paper's `f_416` and
/// the Blinn lobe it stands in for.
pub const DEFAULT_MODELS: [&str; 2] = ["f416", "blinn"];

pub struct ExplorerApp {
    pub state: AppState,
    views: Vec<Box<dyn View>>,
    list: BrdfList,
    /// The fit panel: its choices, and the fit it runs or ran.
    pub fit: FitPanel,
    gpu: SharedGpu,
    /// The workspace file the save and load buttons use.
    pub workspace_path: String,
    /// Files picked or dropped, waiting for the next frame.
    inbox: Inbox,
    /// The workspace link last put in the address bar, and when it was checked.
    link: (String, Option<Instant>),
    /// The view's area on screen (points), for the PNG of a window screenshot.
    view_rect: Option<egui::Rect>,
    /// Frames drawn (published for browser tests).
    frames: u64,
    /// When the last frame started, and the last intervals between frames (milliseconds),
    /// kept while a browser test asks for them (`window.brdfx.bench`).
    frame_times: (Option<Instant>, std::collections::VecDeque<f64>),
}

impl ExplorerApp {
    /// An explorer with `files` (model ids, `.brdf` or `.binary` paths) opened, or the
    /// default models when there are none; what cannot be opened goes to the error panel.
    pub fn new(files: &[String]) -> Self {
        let mut app = Self {
            state: AppState::default(),
            views: all_views(),
            list: BrdfList::default(),
            fit: FitPanel::default(),
            gpu: SharedGpu::default(),
            workspace_path: "workspace.toml".to_string(),
            inbox: Inbox::default(),
            link: (String::new(), None),
            view_rect: None,
            frames: 0,
            frame_times: Default::default(),
        };
        app.state.active_view = app.views[0].name().to_string();
        if files.is_empty() {
            for id in DEFAULT_MODELS {
                app.open(id);
            }
        }
        for file in files {
            app.open(file);
        }
        app
    }

    /// Opens a model id or a file into the list; a failure goes to the error panel.
    pub fn open(&mut self, what: &str) {
        let colour = PALETTE[self.state.entries.len() % PALETTE.len()];
        match BrdfEntry::open(what, colour) {
            Ok(entry) => self.state.entries.push(entry),
            Err(e) => self.state.report_error(e),
        }
    }

    /// The queue that files picked or dropped outside a frame go to (see [`platform`]).
    pub fn inbox(&self) -> Inbox {
        self.inbox.clone()
    }

    /// Saves the workspace to `path` (a download in a browser); the notice says where, the
    /// error panel why not.
    pub fn save_workspace(&mut self, path: &Path) {
        match workspace::save(&self.state, path) {
            Ok(done) => self.state.report_notice(done),
            Err(e) => self.state.report_error(e),
        }
    }

    /// Replaces the state by the workspace at `path`; on failure the state is kept and the
    /// error panel says why.
    pub fn load_workspace(&mut self, path: &Path) {
        self.replace_state(workspace::load(path));
    }

    /// Replaces the state by the workspace a link's fragment (without `#`) carries; a
    /// fragment that is not a workspace link changes nothing, one that does not decode keeps
    /// the state and says why.
    pub fn open_link(&mut self, fragment: &str) {
        if let Some(opened) = link::parse(fragment) {
            self.replace_state(opened);
        }
    }

    fn replace_state(&mut self, opened: Result<(AppState, Vec<String>), String>) {
        match opened {
            Ok((state, problems)) => {
                self.state = state;
                for p in problems {
                    self.state.report_error(p);
                }
            }
            Err(e) => self.state.report_error(e),
        }
    }

    /// Opens what arrived since the last frame: a workspace (`.toml`) replaces the state, a
    /// file the workspace names but could not open restores its entry, anything else joins
    /// the list; a file that arrived as bytes is supplied to [`platform::files`] first and
    /// opened by its name; a picture of the window is exported; a link replaces the state.
    pub fn receive_files(&mut self, ctx: &egui::Context) {
        platform::take_dropped_files(ctx, &self.inbox);
        for arrival in self.inbox.take() {
            let name = match arrival {
                Arrival::Path(path) => path,
                Arrival::Bytes { name, bytes } => {
                    platform::files::supply(&name, bytes);
                    name
                }
                Arrival::Failed(message) => {
                    self.state.report_error(message);
                    continue;
                }
                Arrival::Link(fragment) => {
                    // The app's own updates of the address bar fire no event: this is a
                    // link the user opened.
                    self.open_link(&fragment);
                    continue;
                }
                Arrival::Picture { name, image } => {
                    match crate::png::encode(&image) {
                        Ok(bytes) => self.state.export(&name, &bytes),
                        Err(e) => self.state.report_error(e),
                    }
                    continue;
                }
            };
            if name.ends_with(".toml") {
                self.load_workspace(Path::new(&name));
            } else if name.to_ascii_lowercase().ends_with(".obj") {
                self.state.settings.object_mesh = crate::state::ObjectMesh::Obj(name.clone());
                self.state.active_view = "lit-object".to_string();
                self.state
                    .report_notice(format!("{name}: drawn in the lit object view"));
            } else if let Some(messages) = workspace::restore_missing(&mut self.state, &name) {
                // A file the workspace names: its entry is back, with the workspace's values.
                for message in messages {
                    self.state.report_notice(message);
                }
            } else {
                self.open(&name);
            }
        }
    }

    /// Keeps the address bar's link on the current workspace (checked every
    /// [`LINK_INTERVAL`]; nothing happens outside a browser), and publishes what browser
    /// tests read (the frame began at `started`).
    fn publish(&mut self, ctx: &egui::Context, started: Instant) {
        self.frames += 1;
        if !platform::IN_BROWSER {
            return;
        }
        if platform::flag("bench") {
            // Frame after frame, with the time between them (what a user waits per change).
            ctx.request_repaint();
            let now = Instant::now();
            let (last, intervals) = &mut self.frame_times;
            if let Some(previous) = last.replace(now) {
                intervals.push_back(now.duration_since(previous).as_secs_f64() * 1e3);
                if intervals.len() > 60 {
                    intervals.pop_front();
                }
            }
            let text: Vec<String> = intervals.iter().map(|t| format!("{t:.1}")).collect();
            platform::publish("frame_ms", &text.join(","));
            // The part of a frame spent in the app's own code (layout, plots, CPU renders).
            let ui_ms = started.elapsed().as_secs_f64() * 1e3;
            platform::publish("ui_ms", &format!("{ui_ms:.2}"));
        } else {
            self.frame_times = Default::default();
        }
        let due = self.link.1.is_none_or(|at| at.elapsed() >= LINK_INTERVAL);
        if due {
            self.link.1 = Some(Instant::now());
            if let Ok(text) = workspace::to_toml(&self.state) {
                let fragment = link::fragment_of_toml(&text);
                if fragment != self.link.0 {
                    platform::set_address_fragment(&fragment);
                    self.link.0 = fragment;
                    platform::publish("workspace", &text);
                }
            }
        }
        let labels: Vec<&str> = self
            .state
            .entries
            .iter()
            .map(|e| e.label.as_str())
            .collect();
        platform::publish("frames", &self.frames.to_string());
        platform::publish("entries", &labels.join("\n"));
        platform::publish("active_view", &self.state.active_view);
        platform::publish("errors", &self.state.errors.join("\n"));
        platform::publish("notices", &self.state.notices.join("\n"));
        platform::publish("views", &crate::views::view_names().join(","));
    }

    /// Draws one view alone (for headless screenshots); `false` if there is no such view.
    pub fn show_view(&mut self, ui: &mut egui::Ui, name: &str) -> bool {
        crate::fonts::install(ui.ctx());
        let Some(view) = self.views.iter_mut().find(|v| v.name() == name) else {
            return false;
        };
        let mut ctx = ViewContext {
            state: &mut self.state,
            gpu: &self.gpu,
        };
        egui::CentralPanel::default().show(ui, |ui| {
            ui.heading(view.title());
            view.ui(ui, &mut ctx);
        });
        true
    }

    /// Draws the fit panel alone (for headless screenshots).
    pub fn show_fit_panel(&mut self, ui: &mut egui::Ui) {
        crate::fonts::install(ui.ctx());
        egui::CentralPanel::default().show(ui, |ui| self.fit.ui(ui, &mut self.state));
    }

    /// Draws the whole application into `ui`.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let started = Instant::now();
        crate::fonts::install(ui.ctx());
        self.receive_files(ui.ctx());
        egui::Panel::top("menu").show(ui, |ui| self.top_bar(ui));
        let has_messages = !self.state.errors.is_empty()
            || !self.state.notices.is_empty()
            || !self.state.missing.is_empty();
        if has_messages {
            let supply = egui::Panel::bottom("errors")
                .resizable(true)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .show(ui, |ui| errors::ui(ui, &mut self.state))
                        .inner
                })
                .inner;
            if supply {
                self.open_with_dialog();
            }
        }
        egui::Panel::left("brdfs")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading("Global controls");
                    global_controls::ui(ui, &mut self.state.globals);
                    ui.separator();
                    ui.heading("BRDFs");
                    let actions = self.list.ui(ui, &mut self.state);
                    if let Some(what) = actions.open {
                        self.open(&what);
                    }
                    if actions.open_dialog {
                        self.open_with_dialog();
                    }
                });
            });
        if self.fit.wanted(&self.state) {
            egui::Panel::right("fit")
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.fit.ui(ui, &mut self.state));
                });
        }
        egui::CentralPanel::default().show(ui, |ui| {
            self.view_tabs(ui);
            ui.separator();
            self.view_rect = Some(ui.available_rect_before_wrap());
            self.show_views(ui);
        });
        self.publish(ui.ctx(), started);
    }

    /// The tabs that pick the view in front, and the view shown beside it.
    fn view_tabs(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            for view in &self.views {
                let active = self.state.active_view == view.name();
                if ui.selectable_label(active, view.title()).clicked() {
                    self.state.active_view = view.name().to_string();
                }
            }
            ui.separator();
            let beside = self.state.second_view.clone();
            let title = |name: &Option<String>| {
                name.as_ref()
                    .and_then(|n| self.views.iter().find(|v| v.name() == n))
                    .map_or("nothing", |v| v.title())
            };
            egui::ComboBox::from_label("beside")
                .selected_text(title(&beside))
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut self.state.second_view, None, "nothing");
                    for view in &self.views {
                        ui.selectable_value(
                            &mut self.state.second_view,
                            Some(view.name().to_string()),
                            view.title(),
                        );
                    }
                });
        });
    }

    /// The active view, and the second one beside it when one is chosen (and differs).
    fn show_views(&mut self, ui: &mut egui::Ui) {
        let position = |name: &str| self.views.iter().position(|v| v.name() == name);
        let first = position(&self.state.active_view).unwrap_or(0);
        self.state.active_view = self.views[first].name().to_string();
        let second = self
            .state
            .second_view
            .as_deref()
            .and_then(position)
            .filter(|&s| s != first);
        let mut ctx = ViewContext {
            state: &mut self.state,
            gpu: &self.gpu,
        };
        // Each view under its own id, so that two views' widgets of the same label never clash.
        let show = |view: &mut Box<dyn View>, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>| {
            ui.push_id(view.name(), |ui| view.ui(ui, ctx));
        };
        match second {
            None => show(&mut self.views[first], ui, &mut ctx),
            Some(second) => {
                let (low, high) = self.views.split_at_mut(first.max(second));
                let (a, b) = (&mut low[first.min(second)], &mut high[0]);
                let (left, right) = if first < second { (a, b) } else { (b, a) };
                ui.columns(2, |columns| {
                    show(left, &mut columns[0], &mut ctx);
                    show(right, &mut columns[1], &mut ctx);
                });
            }
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.strong("brdfx explorer");
            ui.separator();
            // A browser saves by download and loads by file picker: no paths to type.
            if !platform::IN_BROWSER {
                let label = ui.label("workspace");
                ui.add(egui::TextEdit::singleline(&mut self.workspace_path).desired_width(220.0))
                    .labelled_by(label.id);
            }
            let save = ui.button("save workspace");
            platform::publish_rect("save workspace", save.rect);
            if save.clicked() {
                let path = self.workspace_path.clone();
                self.save_workspace(Path::new(&path));
            }
            if ui.button("load workspace").clicked() {
                if platform::IN_BROWSER {
                    platform::pick_files(&self.inbox, &["toml"]);
                } else {
                    let path = self.workspace_path.clone();
                    self.load_workspace(Path::new(&path));
                }
            }
            if platform::IN_BROWSER
                && ui
                    .button("copy link")
                    .on_hover_text("the address of this page reopens this workspace")
                    .clicked()
            {
                match link::fragment(&self.state) {
                    Ok(fragment) => {
                        platform::set_address_fragment(&fragment);
                        let address = platform::page_address().unwrap_or_default();
                        ui.ctx().copy_text(address);
                        self.state.report_notice("copied the workspace's link");
                    }
                    Err(e) => self.state.report_error(e),
                }
            }
            ui.separator();
            if !platform::IN_BROWSER {
                let label = ui.label("export to");
                ui.add(egui::TextEdit::singleline(&mut self.state.export_dir).desired_width(140.0))
                    .labelled_by(label.id);
            }
            if ui.button("view as PNG").clicked() {
                if platform::IN_BROWSER {
                    self.request_screenshot(ui.ctx());
                } else {
                    self.export_view_png();
                }
            }
            if ui.button("plot data as CSV").clicked() {
                self.export_view_csv();
            }
        });
    }

    /// Writes the active view's plotted data to `<export folder>/<view>.csv`.
    pub fn export_view_csv(&mut self) {
        let name = self.state.active_view.clone();
        let Some(view) = self.views.iter_mut().find(|v| v.name() == name) else {
            return;
        };
        let mut ctx = ViewContext {
            state: &mut self.state,
            gpu: &self.gpu,
        };
        match view.csv(&mut ctx) {
            Some(text) => self.state.export(&format!("{name}.csv"), text.as_bytes()),
            None => self
                .state
                .report_notice(format!("the {name} view plots no curves to export as CSV")),
        }
    }

    /// Writes the active view, drawn headless at 1000 × 700 from a copy of the state, to
    /// `<export folder>/<view>.png` (see [`platform::view_png`]; a browser takes a picture of
    /// the window instead, [`Self::request_screenshot`]).
    pub fn export_view_png(&mut self) {
        let name = self.state.active_view.clone();
        let copy = workspace::to_toml(&self.state).and_then(|text| workspace::from_toml(&text));
        match copy.and_then(|(state, _)| platform::view_png(state, &name, 1000, 700)) {
            Ok(bytes) => self.state.export(&format!("{name}.png"), &bytes),
            Err(e) => self.state.report_error(e),
        }
    }

    /// Asks the window for a picture of itself; the active view's part of it arrives in the
    /// inbox and is exported as `<view>.png` ([`Self::receive_files`]).
    pub fn request_screenshot(&mut self, ctx: &egui::Context) {
        let name = format!("{}.png", self.state.active_view);
        let area = self.view_rect.unwrap_or(egui::Rect::EVERYTHING);
        let pixels_per_point = ctx.pixels_per_point();
        let (inbox, waker) = (self.inbox.clone(), ctx.clone());
        ctx.request_screenshot(move |image| {
            let whole = egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(image.width() as f32, image.height() as f32) / pixels_per_point,
            );
            let image = image.region(&area.intersect(whole), Some(pixels_per_point));
            inbox.push(Arrival::Picture { name, image });
            waker.request_repaint();
        });
    }

    fn open_with_dialog(&mut self) {
        platform::pick_files(&self.inbox, &OPENED_EXTENSIONS);
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }
}
