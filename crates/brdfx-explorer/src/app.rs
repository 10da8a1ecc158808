//! The explorer application: the BRDF list and global controls on the left, the views as
//! tabs in the middle, the error panel at the bottom; files open from the command line, the
//! file dialog or by dropping them on the window; workspaces save and load as TOML.

use crate::entry::{BrdfEntry, PALETTE};
use crate::gpu::SharedGpu;
use crate::panels::{brdf_list::BrdfList, errors, global_controls};
use crate::state::AppState;
use crate::views::{View, ViewContext, all_views};
use crate::workspace;
use std::path::Path;

/// The models shown when the explorer starts with nothing to open: the paper's `f_416` and
/// the Blinn lobe it stands in for.
pub const DEFAULT_MODELS: [&str; 2] = ["f416", "blinn"];

pub struct ExplorerApp {
    pub state: AppState,
    views: Vec<Box<dyn View>>,
    list: BrdfList,
    gpu: SharedGpu,
    /// The workspace file the save and load buttons use.
    pub workspace_path: String,
}

impl ExplorerApp {
    /// An explorer with `files` (model ids, `.brdf` or `.binary` paths) opened, or the
    /// default models when there are none; what cannot be opened goes to the error panel.
    pub fn new(files: &[String]) -> Self {
        let mut app = Self {
            state: AppState::default(),
            views: all_views(),
            list: BrdfList::default(),
            gpu: SharedGpu::default(),
            workspace_path: "workspace.toml".to_string(),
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

    /// Saves the workspace to `path`; a failure goes to the error panel.
    pub fn save_workspace(&mut self, path: &Path) {
        if let Err(e) = workspace::save(&self.state, path) {
            self.state.report_error(e);
        }
    }

    /// Replaces the state by the workspace at `path`; on failure the state is kept and the
    /// error panel says why.
    pub fn load_workspace(&mut self, path: &Path) {
        match workspace::load(path) {
            Ok((state, problems)) => {
                self.state = state;
                for p in problems {
                    self.state.report_error(p);
                }
            }
            Err(e) => self.state.report_error(e),
        }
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

    /// Draws the whole application into `ui`.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        crate::fonts::install(ui.ctx());
        self.open_dropped_files(ui);
        egui::Panel::top("menu").show(ui, |ui| self.top_bar(ui));
        if !self.state.errors.is_empty() || !self.state.notices.is_empty() {
            egui::Panel::bottom("errors")
                .resizable(true)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| errors::ui(ui, &mut self.state));
                });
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
        egui::CentralPanel::default().show(ui, |ui| {
            self.view_tabs(ui);
            ui.separator();
            self.show_views(ui);
        });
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
            let label = ui.label("workspace");
            ui.add(egui::TextEdit::singleline(&mut self.workspace_path).desired_width(220.0))
                .labelled_by(label.id);
            if ui.button("save workspace").clicked() {
                let path = self.workspace_path.clone();
                self.save_workspace(Path::new(&path));
            }
            if ui.button("load workspace").clicked() {
                let path = self.workspace_path.clone();
                self.load_workspace(Path::new(&path));
            }
            ui.separator();
            let label = ui.label("export to");
            ui.add(egui::TextEdit::singleline(&mut self.state.export_dir).desired_width(140.0))
                .labelled_by(label.id);
            if ui.button("view as PNG").clicked() {
                self.export_view_png();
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
    /// `<export folder>/<view>.png`.
    #[cfg(target_arch = "wasm32")]
    pub fn export_view_png(&mut self) {
        self.state
            .report_notice("PNG export needs the desktop build (it draws the view headless)");
    }

    /// Writes the active view, drawn headless at 1000 × 700 from a copy of the state, to
    /// `<export folder>/<view>.png`.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn export_view_png(&mut self) {
        let name = self.state.active_view.clone();
        let copy = workspace::to_toml(&self.state).and_then(|text| workspace::from_toml(&text));
        let result = copy.and_then(|(state, _)| {
            let mut app = ExplorerApp::new(&[]);
            app.state = state;
            let path = Path::new(&self.state.export_dir).join(format!("{name}.png"));
            crate::screenshot::save_view(app, &name, 1000, 700, &path).map(|()| path)
        });
        match result {
            Ok(path) => self
                .state
                .report_notice(format!("wrote {}", path.display())),
            Err(e) => self.state.report_error(e),
        }
    }

    fn open_dropped_files(&mut self, ui: &egui::Ui) {
        let dropped: Vec<String> = ui.ctx().input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().display().to_string())
                .collect()
        });
        for path in dropped {
            self.open(&path);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn open_with_dialog(&mut self) {
        let picked = rfd::FileDialog::new()
            .add_filter("BRDF files", &["brdf", "binary", "bparam"])
            .pick_files();
        for path in picked.unwrap_or_default() {
            self.open(&path.display().to_string());
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn open_with_dialog(&mut self) {
        self.state
            .report_notice("the web build opens files by dropping them on the page");
    }
}

impl eframe::App for ExplorerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.show(ui);
    }
}
