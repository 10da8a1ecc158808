//! The BRDF list: add a built-in model or open a file; one group per BRDF with a control for
//! every parameter (slider with typed entry per float, double-click to reset; checkbox per
//! bool; colour picker per colour; combo per choice), visible, solo, channel, draw colour,
//! reload, duplicate, remove.

use crate::entry::{BrdfEntry, PALETTE, Source};
use crate::state::{AppState, Channel};
use brdfx_core::{ParamKind, ParamSpec, ParamValue};
use brdfx_gpu::{ExportOptions, Lang};

/// What the list asks the app to do after drawing.
#[derive(Default)]
pub struct ListActions {
    /// Open this model id or file.
    pub open: Option<String>,
    /// Show the file dialog.
    pub open_dialog: bool,
}

/// The model picker's state.
pub struct BrdfList {
    /// The model id picked in the "add" combo.
    pub picked: String,
    /// The language of shader exports.
    pub lang: Lang,
}

impl Default for BrdfList {
    fn default() -> Self {
        Self {
            picked: "f416".to_string(),
            lang: Lang::Glsl,
        }
    }
}

/// A file to write into the export folder (name, text), or why it could not be made.
type Export = Result<(String, String), String>;

impl BrdfList {
    /// Shader export of a built-in model: the language, "copy shader" (to the clipboard),
    /// "save shader" and "save .brdf" (into the export folder).
    fn export_controls(&mut self, ui: &mut egui::Ui, entry: &BrdfEntry) -> Vec<Export> {
        let mut out = Vec::new();
        if ui.button("save .bparam").clicked() {
            let name = format!("{}.bparam", file_stem(&entry.label));
            out.push(Ok((name, crate::bparam::to_text(entry))));
        }
        let Source::Builtin(info) = entry.source else {
            return out;
        };
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("shader")
                .selected_text(self.lang.name())
                .width(60.0)
                .show_ui(ui, |ui| {
                    for lang in Lang::ALL {
                        ui.selectable_value(&mut self.lang, lang, lang.name());
                    }
                });
            let shader = || {
                brdfx_gpu::shader_export(
                    info.id,
                    &entry.values,
                    &ExportOptions::function(self.lang),
                )
                .map_err(|e| e.to_string())
            };
            let copy = ui.button("copy shader");
            crate::platform::publish_rect(&format!("copy shader {}", entry.label), copy.rect);
            if copy.clicked() {
                match shader() {
                    Ok(text) => ui.ctx().copy_text(text),
                    Err(e) => out.push(Err(e)),
                }
            }
            if ui.button("save shader").clicked() {
                out.push(shader().map(|t| {
                    (
                        format!("{}.{}", file_stem(&entry.label), self.lang.extension()),
                        t,
                    )
                }));
            }
            if ui.button("save .brdf").clicked() {
                out.push(
                    brdfx_gpu::export_brdf(info.id, &entry.values)
                        .map(|t| (format!("{}.brdf", file_stem(&entry.label)), t))
                        .map_err(|e| e.to_string()),
                );
            }
        });
        out
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, state: &mut AppState) -> ListActions {
        let mut actions = ListActions::default();
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("model")
                .selected_text(self.picked.clone())
                .show_ui(ui, |ui| {
                    for info in brdfx_core::models::REGISTRY {
                        ui.selectable_value(&mut self.picked, info.id.to_string(), info.id)
                            .on_hover_text(info.name);
                    }
                });
            if ui.button("add model").clicked() {
                actions.open = Some(self.picked.clone());
            }
            if ui.button("open file…").clicked() {
                actions.open_dialog = true;
            }
        });
        ui.separator();
        let mut remove = None;
        let mut duplicate = None;
        let mut problems = Vec::new();
        let mut exports = Vec::new();
        let mut reference = state.reference;
        for (index, entry) in state.entries.iter_mut().enumerate() {
            egui::CollapsingHeader::new(entry.label.clone())
                .id_salt(("brdf entry", index))
                .default_open(true)
                .show(ui, |ui| {
                    ui.push_id(("brdf entry", index), |ui| {
                        let is_reference = reference == Some(index);
                        if ui
                            .selectable_label(is_reference, "compare against this")
                            .on_hover_text("compare mode: the plots show every other BRDF's error against this one")
                            .clicked()
                        {
                            reference = if is_reference { None } else { Some(index) };
                        }
                        exports.extend(self.export_controls(ui, entry));
                        match entry_controls(ui, entry) {
                            EntryAction::Remove => remove = Some(index),
                            EntryAction::Duplicate => duplicate = Some(index),
                            EntryAction::Reload => {
                                if let Err(e) = entry.reload() {
                                    problems.push(e);
                                }
                            }
                            EntryAction::None => {}
                        }
                        for problem in parameter_controls(ui, entry) {
                            problems.push(format!("{}: {problem}", entry.label));
                        }
                    });
                });
        }
        state.reference = reference;
        for problem in problems {
            state.report_error(problem);
        }
        for export in exports {
            match export {
                Ok((name, text)) => state.export(&name, text.as_bytes()),
                Err(e) => state.report_error(e),
            }
        }
        if let Some(index) = duplicate {
            let mut copy = state.entries[index].clone();
            copy.label = format!("{} (copy)", copy.label);
            copy.colour = PALETTE[state.entries.len() % PALETTE.len()];
            state.entries.insert(index + 1, copy);
        }
        if let Some(index) = remove {
            state.remove_entry(index);
        }
        actions
    }
}

/// A label as a file name: letters, digits, `-` and `_` kept, anything else `_`.
pub fn file_stem(label: &str) -> String {
    let stem: String = label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if stem.is_empty() {
        "brdf".to_string()
    } else {
        stem
    }
}

enum EntryAction {
    None,
    Remove,
    Duplicate,
    Reload,
}

fn entry_controls(ui: &mut egui::Ui, entry: &mut BrdfEntry) -> EntryAction {
    let mut action = EntryAction::None;
    ui.horizontal(|ui| {
        ui.color_edit_button_srgb(&mut entry.colour)
            .on_hover_text("draw colour");
        ui.checkbox(&mut entry.visible, "visible");
        ui.checkbox(&mut entry.solo, "solo");
        let channel_text = entry.channel_override.map_or("global", Channel::name);
        egui::ComboBox::from_id_salt("channel")
            .selected_text(channel_text)
            .width(70.0)
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut entry.channel_override, None, "global");
                for c in Channel::ALL {
                    ui.selectable_value(&mut entry.channel_override, Some(c), c.name());
                }
            })
            .response
            .on_hover_text("solo a colour channel of this BRDF");
    });
    ui.horizontal(|ui| {
        let name = ui.label("name");
        ui.add(egui::TextEdit::singleline(&mut entry.label).desired_width(120.0))
            .labelled_by(name.id);
        if entry.source.path().is_some() && ui.button("reload").clicked() {
            action = EntryAction::Reload;
        }
        if ui.button("reset").clicked() {
            entry.reset();
        }
        if ui.button("duplicate").clicked() {
            action = EntryAction::Duplicate;
        }
        if ui.button("remove").clicked() {
            action = EntryAction::Remove;
        }
    });
    action
}

/// One control per parameter; the refusals of values outside a parameter's range.
fn parameter_controls(ui: &mut egui::Ui, entry: &mut BrdfEntry) -> Vec<String> {
    let mut problems = Vec::new();
    let specs: &'static [ParamSpec] = entry.values.specs();
    for spec in specs {
        let current = entry.values.get(spec.name).unwrap_or(spec.default);
        if let Some(value) = parameter_control(ui, spec, current)
            && let Err(e) = entry.set(spec.name, value)
        {
            problems.push(e);
        }
    }
    problems
}

/// The control of one parameter; the new value when the user changed it.
fn parameter_control(
    ui: &mut egui::Ui,
    spec: &ParamSpec,
    current: ParamValue,
) -> Option<ParamValue> {
    match (spec.kind, current) {
        (ParamKind::Float { min, max }, ParamValue::Float(mut x)) => {
            let logarithmic = min > 0.0 && max / min >= 100.0;
            // The slider's range, widened to hold a value beyond it that is admissible (a
            // fitted α = 0.004, n = 20000), so that showing the value does not clamp it.
            let (min, max) = (min.min(x), max.max(x));
            let response = ui
                .add(
                    egui::Slider::new(&mut x, min..=max)
                        .text(spec.name)
                        .logarithmic(logarithmic)
                        .clamping(egui::SliderClamping::Always),
                )
                .on_hover_text(format!("{} (double-click to reset)", spec.description));
            if response.double_clicked() {
                return Some(spec.default);
            }
            response.changed().then_some(ParamValue::Float(x))
        }
        (ParamKind::Bool, ParamValue::Bool(mut b)) => ui
            .checkbox(&mut b, spec.name)
            .on_hover_text(spec.description)
            .changed()
            .then_some(ParamValue::Bool(b)),
        (ParamKind::Colour { max }, ParamValue::Colour(mut rgb)) => {
            // The picker shows the slider range; the numbers take any admissible value (an
            // unnormalised lobe's peak of 500 sr⁻¹).
            let admissible_max = spec.admissible().map_or(max, |(_, top)| top);
            let mut changed = false;
            ui.horizontal(|ui| {
                let mut unit = rgb.map(|c| (c / max.max(1e-6)).clamp(0.0, 1.0));
                if ui.color_edit_button_rgb(&mut unit).changed() {
                    rgb = unit.map(|c| c * max);
                    changed = true;
                }
                let name = ui.label(spec.name).on_hover_text(spec.description);
                for (c, channel) in rgb.iter_mut().zip(["red", "green", "blue"]) {
                    changed |= ui
                        .add(
                            egui::DragValue::new(c)
                                .range(0.0..=admissible_max)
                                .speed(0.01)
                                .max_decimals(3),
                        )
                        .labelled_by(name.id)
                        .on_hover_text(format!("{} {channel}", spec.name))
                        .changed();
                }
            });
            changed.then_some(ParamValue::Colour(rgb))
        }
        (ParamKind::Choice { options }, ParamValue::Choice(mut k)) => {
            let before = k;
            egui::ComboBox::from_label(spec.name)
                .selected_text(options.get(k).copied().unwrap_or("?"))
                .show_ui(ui, |ui| {
                    for (i, option) in options.iter().enumerate() {
                        ui.selectable_value(&mut k, i, *option);
                    }
                });
            (k != before).then_some(ParamValue::Choice(k))
        }
        _ => None,
    }
}
