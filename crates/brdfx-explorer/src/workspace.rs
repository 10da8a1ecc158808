//! Workspaces: the explorer's state (BRDFs with their values, colours and flags, the global
//! controls, the views' settings, the view in front) as a TOML file.
//!
//! ```toml
//! [globals]
//! channel = "luminance"        # red | green | blue | luminance
//! log_plot = false
//! multiply_n_dot_l = false
//! theta_i_deg = 45.0
//! phi_i_deg = 0.0
//!
//! [view]
//! active = "polar"             # a view name (brdfx explore --screenshot takes the same)
//! compare = 0                  # optional: compare mode against the first BRDF
//! beside = "lit-object"        # optional: a second view shown beside the active one
//! [view.settings]              # every key optional; see ViewSettings
//! albedo_strategy = "mis"
//!
//! [[brdf]]
//! source = "ggx"               # a model id, or a .brdf / .binary path
//! label = "ggx"
//! colour = [230, 85, 13]       # sRGB draw colour
//! visible = true
//! solo = false
//! channel = "red"              # optional: this BRDF's own channel
//! params = { alpha = "0.3", diffuse = "0.5,0.5,0.5" }   # as --set takes them
//! ```
//! Written atomically; a file that does not parse is refused whole, with its reason. Every
//! number of `[globals]` and `[view.settings]` is checked against the range of its control
//! ([`crate::ranges`]): a value outside it (NaN, infinities and `albedo_samples = 4e9`
//! included) refuses the file with one line naming the key and the range. Refusing rather
//! than clamping keeps a file from silently showing something other than what it says.

use crate::entry::BrdfEntry;
use crate::ranges::{self, Range};
use crate::state::{AppState, Channel, GlobalControls, ViewSettings};
use brdfx_core::{ParamKind, ParamSpec, ParamValue};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The largest workspace file read.
pub const MAX_WORKSPACE_BYTES: u64 = 1 << 20;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct WorkspaceFile {
    #[serde(default)]
    globals: GlobalsFile,
    #[serde(default)]
    view: ViewFile,
    #[serde(default)]
    brdf: Vec<EntryFile>,
}

#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct GlobalsFile {
    channel: String,
    log_plot: bool,
    multiply_n_dot_l: bool,
    theta_i_deg: f32,
    phi_i_deg: f32,
}

impl Default for GlobalsFile {
    fn default() -> Self {
        Self::from(&GlobalControls::default())
    }
}

impl From<&GlobalControls> for GlobalsFile {
    fn from(g: &GlobalControls) -> Self {
        Self {
            channel: g.channel.name().to_string(),
            log_plot: g.log_plot,
            multiply_n_dot_l: g.multiply_n_dot_l,
            theta_i_deg: g.theta_i_deg,
            phi_i_deg: g.phi_i_deg,
        }
    }
}

#[derive(Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
struct ViewFile {
    active: String,
    /// Compare mode: the index (from 0) of the reference BRDF.
    compare: Option<usize>,
    /// The view shown beside the active one.
    beside: Option<String>,
    settings: ViewSettings,
}

#[derive(Serialize, Deserialize, Clone, Debug)]
#[serde(deny_unknown_fields)]
struct EntryFile {
    source: String,
    label: Option<String>,
    colour: Option<[u8; 3]>,
    #[serde(default = "yes")]
    visible: bool,
    #[serde(default)]
    solo: bool,
    channel: Option<String>,
    #[serde(default)]
    params: BTreeMap<String, String>,
}

fn yes() -> bool {
    true
}

/// An entry of a workspace whose file could not be read (a file not given to the web page
/// yet, or missing on disk). It is kept, so that the workspace written back (and the link)
/// still names it, and it is restored with its values when the file is supplied
/// ([`restore_missing`]).
#[derive(Clone, Debug)]
pub struct MissingEntry {
    /// The file the entry names.
    pub source: String,
    /// Its place in the workspace's list.
    pub index: usize,
    entry: EntryFile,
}

/// Whether a workspace entry's source names a file (not a model id).
fn names_a_file(source: &str) -> bool {
    [".brdf", ".binary", ".bparam"]
        .iter()
        .any(|extension| source.ends_with(extension))
}

/// A parameter value as text that [`ParamSpec::parse`] reads back to the same value.
pub fn value_text(spec: &ParamSpec, value: ParamValue) -> String {
    match (spec.kind, value) {
        (_, ParamValue::Float(x)) => format!("{x}"),
        (_, ParamValue::Bool(b)) => b.to_string(),
        (_, ParamValue::Colour([r, g, b])) => format!("{r},{g},{b}"),
        (ParamKind::Choice { options }, ParamValue::Choice(k)) => {
            options.get(k).map_or(k.to_string(), |o| (*o).to_string())
        }
        (_, ParamValue::Choice(k)) => k.to_string(),
    }
}

/// The workspace text of `state`.
pub fn to_toml(state: &AppState) -> Result<String, String> {
    let file = WorkspaceFile {
        globals: GlobalsFile::from(&state.globals),
        view: ViewFile {
            active: state.active_view.clone(),
            compare: state.reference,
            beside: state.second_view.clone(),
            settings: state.settings.clone(),
        },
        brdf: with_missing(
            state,
            state
                .entries
                .iter()
                .map(|e| EntryFile {
                    source: e.source.key().to_string(),
                    label: Some(e.label.clone()),
                    colour: Some(e.colour),
                    visible: e.visible,
                    solo: e.solo,
                    channel: e.channel_override.map(|c| c.name().to_string()),
                    params: e
                        .values
                        .specs()
                        .iter()
                        .zip(e.values.values())
                        .map(|(s, v)| (s.name.to_string(), value_text(s, *v)))
                        .collect(),
                })
                .collect(),
        ),
    };
    toml::to_string_pretty(&file).map_err(|e| format!("cannot write the workspace: {e}"))
}

/// `entries` with the state's missing entries put back at their places.
fn with_missing(state: &AppState, mut entries: Vec<EntryFile>) -> Vec<EntryFile> {
    for missing in &state.missing {
        let at = missing.index.min(entries.len());
        entries.insert(at, missing.entry.clone());
    }
    entries
}

/// Writes `state` to `path` (see [`crate::platform::save`]: atomically, or as a download in
/// a browser); says where.
pub fn save(state: &AppState, path: &Path) -> Result<String, String> {
    let text = to_toml(state)?;
    crate::platform::save(&path.display().to_string(), text.as_bytes())
}

/// Reads a workspace: the state, and the problems of entries that could not be restored
/// (a missing file, a parameter the model lacks), which are left out. A file that cannot be
/// read or parsed is an error.
pub fn load(path: &Path) -> Result<(AppState, Vec<String>), String> {
    let text = crate::platform::files::read_text(
        &path.display().to_string(),
        MAX_WORKSPACE_BYTES,
        "workspace",
    )?;
    from_toml(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Parses a workspace's text (see [`load`]).
pub fn from_toml(text: &str) -> Result<(AppState, Vec<String>), String> {
    let file: WorkspaceFile = toml::from_str(text).map_err(|e| e.to_string())?;
    let mut problems = Vec::new();
    let g = &file.globals;
    let globals = GlobalControls {
        channel: channel(&g.channel)?,
        log_plot: g.log_plot,
        multiply_n_dot_l: g.multiply_n_dot_l,
        theta_i_deg: ranges::THETA_I_DEG.check("theta_i_deg", g.theta_i_deg)?,
        phi_i_deg: ranges::AZIMUTH_DEG.check("phi_i_deg", g.phi_i_deg)?,
    };
    check_settings(&file.view.settings)?;
    let mut state = AppState {
        globals,
        settings: file.view.settings,
        active_view: file.view.active.clone(),
        ..AppState::default()
    };
    for (k, e) in file.brdf.iter().enumerate() {
        match restore_entry(k, e, &mut problems)? {
            Some(entry) => state.entries.push(entry),
            None if names_a_file(&e.source) => state.missing.push(MissingEntry {
                source: e.source.clone(),
                index: k,
                entry: e.clone(),
            }),
            None => {}
        }
    }
    state.reference = file.view.compare.filter(|&r| r < state.entries.len());
    state.second_view = file
        .view
        .beside
        .filter(|b| crate::views::view_names().contains(&b.as_str()));
    if !crate::views::view_names().contains(&state.active_view.as_str()) {
        state.active_view = crate::views::view_names()[0].to_string();
    }
    Ok((state, problems))
}

/// The entry `e` (the `k`-th of its file), or `None` when its source cannot be opened; the
/// problems (that, or a parameter the model lacks) go to `problems`. An unknown channel
/// name refuses the file.
fn restore_entry(
    k: usize,
    e: &EntryFile,
    problems: &mut Vec<String>,
) -> Result<Option<BrdfEntry>, String> {
    let colour = e
        .colour
        .unwrap_or(crate::entry::PALETTE[k % crate::entry::PALETTE.len()]);
    let mut entry = match BrdfEntry::open(&e.source, colour) {
        Ok(entry) => entry,
        Err(message) => {
            problems.push(message);
            return Ok(None);
        }
    };
    for (name, value) in &e.params {
        if let Err(message) = entry.values.set_text(name, value) {
            problems.push(format!("{}: {message}", e.source));
        }
    }
    if let Some(label) = &e.label {
        entry.label = label.clone();
    }
    entry.visible = e.visible;
    entry.solo = e.solo;
    entry.channel_override = e.channel.as_deref().map(channel).transpose()?;
    Ok(Some(entry))
}

/// The channel named `name`.
fn channel(name: &str) -> Result<Channel, String> {
    Channel::parse(name)
        .ok_or_else(|| format!("unknown channel '{name}' (red, green, blue or luminance)"))
}

/// Restores the missing entries that name a file called as `opened` is (a file the user
/// just gave: a path, or a name supplied to [`crate::platform::files`]), with their values,
/// at their places; from now on they name `opened`. `None` when no missing entry names such
/// a file; otherwise what happened, a line per entry (restored, or why not).
pub fn restore_missing(state: &mut AppState, opened: &str) -> Option<Vec<String>> {
    use crate::platform::files::file_name;
    let (matching, others): (Vec<MissingEntry>, Vec<MissingEntry>) =
        std::mem::take(&mut state.missing)
            .into_iter()
            .partition(|m| file_name(&m.source) == file_name(opened));
    state.missing = others;
    if matching.is_empty() {
        return None;
    }
    let mut messages = Vec::new();
    for mut missing in matching {
        missing.entry.source = opened.to_string();
        let mut problems = Vec::new();
        match restore_entry(missing.index, &missing.entry, &mut problems) {
            Ok(Some(entry)) => {
                let at = missing.index.min(state.entries.len());
                state.entries.insert(at, entry);
                messages.push(format!(
                    "restored {} with the workspace's values",
                    missing.source
                ));
            }
            Ok(None) => state.missing.push(missing),
            Err(e) => problems.push(e),
        }
        messages.extend(problems);
    }
    Some(messages)
}

/// Every number of the view settings with its workspace key and its control's range
/// (`albedo_samples`, the one integer with a range, is checked by [`check_settings`]).
fn ranged_settings(s: &ViewSettings) -> [(&'static str, f32, Range<f32>); 18] {
    use ranges::*;
    [
        ("theta_v_phi_deg", s.theta_v_phi_deg, AZIMUTH_DEG),
        (
            "theta_h_theta_d_deg",
            s.theta_h_theta_d_deg,
            FIXED_THETA_DEG,
        ),
        ("theta_h_phi_d_deg", s.theta_h_phi_d_deg, PHI_D_DEG),
        (
            "theta_d_theta_h_deg",
            s.theta_d_theta_h_deg,
            FIXED_THETA_DEG,
        ),
        ("theta_d_phi_d_deg", s.theta_d_phi_d_deg, PHI_D_DEG),
        ("slice_phi_d_deg", s.slice_phi_d_deg, PHI_D_DEG),
        ("slice_exposure", s.slice_exposure, EXPOSURE),
        ("slice_gamma", s.slice_gamma, GAMMA),
        ("lit_exposure", s.lit_exposure, EXPOSURE),
        ("lit_gamma", s.lit_gamma, GAMMA),
        (
            "sphere_light_theta_deg",
            s.sphere_light_theta_deg,
            SPHERE_LIGHT_THETA_DEG,
        ),
        ("sphere_light_phi_deg", s.sphere_light_phi_deg, AZIMUTH_DEG),
        ("lobe_yaw_deg", s.lobe_yaw_deg, AZIMUTH_DEG),
        ("lobe_pitch_deg", s.lobe_pitch_deg, PITCH_DEG),
        ("lobe_zoom", s.lobe_zoom, LOBE_ZOOM),
        ("object_yaw_deg", s.object_yaw_deg, AZIMUTH_DEG),
        ("object_pitch_deg", s.object_pitch_deg, PITCH_DEG),
        ("object_zoom", s.object_zoom, OBJECT_ZOOM),
    ]
}

/// The view settings' numbers inside their controls' ranges, or the first that is not.
fn check_settings(s: &ViewSettings) -> Result<(), String> {
    ranges::ALBEDO_SAMPLES.check("albedo_samples", s.albedo_samples)?;
    for (key, value, range) in ranged_settings(s) {
        range.check(key, value)?;
    }
    Ok(())
}

/// Serde for the enums of the settings, by their names.
pub(crate) mod named {
    use serde::{Deserialize, Deserializer, Serializer};

    /// A value written as its name.
    pub trait Named: Sized {
        fn to_name(&self) -> String;
        fn from_name(name: &str) -> Option<Self>;
    }

    pub fn serialize<T: Named, S: Serializer>(value: &T, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&value.to_name())
    }

    pub fn deserialize<'de, T: Named, D: Deserializer<'de>>(d: D) -> Result<T, D::Error> {
        let name = String::deserialize(d)?;
        T::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown value '{name}'")))
    }
}

impl named::Named for brdfx_core::albedo::AlbedoStrategy {
    fn to_name(&self) -> String {
        self.name().to_string()
    }
    fn from_name(name: &str) -> Option<Self> {
        Self::parse(name).ok()
    }
}

impl named::Named for crate::lit::LitRenderer {
    fn to_name(&self) -> String {
        self.name().to_string()
    }
    fn from_name(name: &str) -> Option<Self> {
        Self::parse(name)
    }
}

impl named::Named for brdfx_render::Sampling {
    fn to_name(&self) -> String {
        self.name().to_string()
    }
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }
}

impl named::Named for crate::state::Lighting {
    fn to_name(&self) -> String {
        self.name().to_string()
    }
    fn from_name(name: &str) -> Option<Self> {
        Self::parse(name)
    }
}

impl named::Named for crate::state::ObjectMesh {
    fn to_name(&self) -> String {
        self.scene_name().to_string()
    }
    fn from_name(name: &str) -> Option<Self> {
        Some(Self::from_scene_name(name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_workspace_round_trips() {
        let mut state = AppState::default();
        let mut ggx = BrdfEntry::open("ggx", [1, 2, 3]).unwrap();
        ggx.values.set_text("alpha", "0.3").unwrap();
        ggx.values.set_text("diffuse", "0.25,0.5,0.125").unwrap();
        ggx.solo = true;
        ggx.channel_override = Some(Channel::Blue);
        ggx.label = "rough".to_string();
        state.entries.push(ggx);
        state
            .entries
            .push(BrdfEntry::open("f416", [4, 5, 6]).unwrap());
        state.globals.theta_i_deg = 30.5;
        state.globals.log_plot = true;
        state.settings.albedo_strategy = brdfx_core::albedo::AlbedoStrategy::Uniform;
        state.settings.object_lighting = crate::state::Lighting::Environment;
        state.active_view = "albedo".to_string();
        state.second_view = Some("lit-object".to_string());
        state.reference = Some(1);
        let text = to_toml(&state).unwrap();
        let (back, problems) = from_toml(&text).unwrap();
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(back.globals, state.globals);
        assert_eq!(back.settings, state.settings);
        assert_eq!(back.active_view, "albedo");
        assert_eq!(back.second_view.as_deref(), Some("lit-object"));
        assert_eq!(back.reference, Some(1));
        assert_eq!(back.entries.len(), 2);
        for (a, b) in back.entries.iter().zip(&state.entries) {
            assert_eq!(a.values, b.values);
            assert_eq!(
                (a.colour, a.solo, a.visible, a.channel_override),
                (b.colour, b.solo, b.visible, b.channel_override)
            );
            assert_eq!(a.label, b.label);
        }
    }

    /// Every numeric setting (key, the slider's or drag's range, as the controls declare it in
    /// the views) is refused below, above and at NaN, and taken at both ends.
    #[test]
    fn every_numeric_setting_is_checked_against_its_control() {
        let cases: [(&str, f64, f64); 20] = [
            ("globals.theta_i_deg", 0.0, 90.0),
            ("globals.phi_i_deg", 0.0, 360.0),
            ("theta_v_phi_deg", 0.0, 360.0),
            ("theta_h_theta_d_deg", 0.0, 90.0),
            ("theta_h_phi_d_deg", 0.0, 180.0),
            ("theta_d_theta_h_deg", 0.0, 90.0),
            ("theta_d_phi_d_deg", 0.0, 180.0),
            ("slice_phi_d_deg", 0.0, 180.0),
            ("slice_exposure", -10.0, 10.0),
            ("slice_gamma", 1.0, 3.0),
            ("lit_exposure", -10.0, 10.0),
            ("lit_gamma", 1.0, 3.0),
            ("sphere_light_theta_deg", 0.0, 180.0),
            ("sphere_light_phi_deg", 0.0, 360.0),
            ("lobe_yaw_deg", 0.0, 360.0),
            ("lobe_pitch_deg", -89.0, 89.0),
            ("lobe_zoom", 0.1, 10.0),
            ("object_yaw_deg", 0.0, 360.0),
            ("object_pitch_deg", -89.0, 89.0),
            ("object_zoom", 0.2, 5.0),
        ];
        let text = |key: &str, value: &str| match key.strip_prefix("globals.") {
            Some(g) => format!("[globals]\n{g} = {value}\n"),
            None => format!("[view.settings]\n{key} = {value}\n"),
        };
        for (key, min, max) in cases {
            let name = key.trim_start_matches("globals.");
            for ok in [min, max] {
                let result = from_toml(&text(key, &format!("{ok:?}")));
                assert!(result.is_ok(), "{key} = {ok}: {:?}", result.err());
            }
            let below = min - 0.01 * (max - min);
            let above = max + 0.01 * (max - min);
            for bad in [
                format!("{below:?}"),
                format!("{above:?}"),
                "nan".into(),
                "inf".into(),
            ] {
                let e = from_toml(&text(key, &bad)).unwrap_err();
                assert!(
                    e.contains(name) && e.contains("outside"),
                    "{key} = {bad}: {e}"
                );
                assert!(!e.contains('\n'), "{e}");
            }
        }
        for ok in ["2", "1000000"] {
            assert!(from_toml(&text("albedo_samples", ok)).is_ok(), "{ok}");
        }
        for bad in ["0", "1", "1000001", "4000000000"] {
            let e = from_toml(&text("albedo_samples", bad)).unwrap_err();
            assert!(
                e.contains("albedo_samples = ") && e.contains("outside"),
                "{bad}: {e}"
            );
        }
        for refused_by_its_type in ["-1", "5000000000", "nan"] {
            assert!(from_toml(&text("albedo_samples", refused_by_its_type)).is_err());
        }
        // The seed has no range: any u32.
        assert!(from_toml(&text("albedo_seed", "4294967295")).is_ok());
    }

    #[test]
    fn bad_workspaces_are_refused_or_reported() {
        assert!(
            from_toml("[globals]\ntheta_i_deg = 400.0\n")
                .unwrap_err()
                .contains("theta_i_deg")
        );
        assert!(
            from_toml("[globals]\nchannel = \"purple\"\n")
                .unwrap_err()
                .contains("purple")
        );
        assert!(from_toml("nonsense = 1\n").is_err());
        let (state, problems) =
            from_toml("[[brdf]]\nsource = \"no-such-model\"\n[[brdf]]\nsource = \"ggx\"\nparams = { alpha = \"7\" }\n").unwrap();
        assert_eq!(state.entries.len(), 1);
        assert_eq!(problems.len(), 2, "{problems:?}");
    }
}
