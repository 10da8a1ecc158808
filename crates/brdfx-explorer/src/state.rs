//! The explorer's state: plain data that every panel and view reads and edits.
//!
//! Nothing here knows about egui. A view draws from an [`AppState`] and writes the user's
//! changes back into it, so the views can be driven and screenshotted without a window, and a
//! workspace file ([`crate::workspace`]) is this state written out.

use crate::entry::BrdfEntry;

/// Which number of a BRDF's RGB value the plots show.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Channel {
    Red,
    Green,
    Blue,
    /// Rec. 709 luminance, `0.2126 R + 0.7152 G + 0.0722 B`.
    #[default]
    Luminance,
}

impl Channel {
    pub const ALL: [Channel; 4] = [
        Channel::Red,
        Channel::Green,
        Channel::Blue,
        Channel::Luminance,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Channel::Red => "red",
            Channel::Green => "green",
            Channel::Blue => "blue",
            Channel::Luminance => "luminance",
        }
    }

    pub fn parse(name: &str) -> Option<Channel> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// This channel of a linear RGB value.
    pub fn of(self, rgb: glam::Vec3) -> f32 {
        match self {
            Channel::Red => rgb.x,
            Channel::Green => rgb.y,
            Channel::Blue => rgb.z,
            Channel::Luminance => 0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z,
        }
    }
}

/// The controls that apply to every view (Disney's "global" controls).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalControls {
    pub channel: Channel,
    /// Plot `log10(1 + x)` instead of `x`.
    pub log_plot: bool,
    /// Multiply every plotted value by `N·L`, the cosine of the incident direction.
    pub multiply_n_dot_l: bool,
    /// Incident (light) direction: polar angle from the normal, degrees, `[0, 90]`.
    pub theta_i_deg: f32,
    /// Incident azimuth, degrees, `[0, 360]`.
    pub phi_i_deg: f32,
}

impl Default for GlobalControls {
    fn default() -> Self {
        Self {
            channel: Channel::Luminance,
            log_plot: false,
            multiply_n_dot_l: false,
            theta_i_deg: 45.0,
            phi_i_deg: 0.0,
        }
    }
}

impl GlobalControls {
    /// The incident direction `L` in the local frame.
    pub fn incident(&self) -> glam::Vec3 {
        brdfx_core::geometry::direction_from_spherical(
            crate::ranges::THETA_I_DEG
                .clamp(self.theta_i_deg)
                .to_radians(),
            self.phi_i_deg.to_radians(),
        )
    }

    /// A BRDF value as the plots show it: the channel, times `N·L` if asked, on the log scale
    /// if asked. Never NaN (a non-finite value plots as 0).
    pub fn plotted(&self, rgb: glam::Vec3, n_dot_l: f32, channel: Channel) -> f64 {
        let mut x = f64::from(channel.of(rgb));
        if self.multiply_n_dot_l {
            x *= f64::from(n_dot_l.max(0.0));
        }
        if self.log_plot {
            x = (1.0 + x.max(0.0)).log10();
        }
        if x.is_finite() { x } else { 0.0 }
    }
}

/// The settings of the views that have their own (Disney's per-view controls).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ViewSettings {
    /// θV plot: the view azimuth, degrees, and whether it follows the incident φ.
    pub theta_v_phi_deg: f32,
    pub theta_v_lock_phi: bool,
    /// θH plot: the fixed difference angles, degrees.
    pub theta_h_theta_d_deg: f32,
    pub theta_h_phi_d_deg: f32,
    /// θD plot: the fixed half angle and φD, degrees.
    pub theta_d_theta_h_deg: f32,
    pub theta_d_phi_d_deg: f32,
    /// Albedo view: samples per angle and the sampling strategy.
    pub albedo_samples: u32,
    #[serde(with = "crate::workspace::named")]
    pub albedo_strategy: brdfx_core::albedo::AlbedoStrategy,
    /// Albedo view: the seed; "resample" advances it.
    pub albedo_seed: u32,
    /// Image slice: φD in degrees, θH on a squared axis, exposure (stops) and gamma.
    pub slice_phi_d_deg: f32,
    pub slice_theta_h_squared: bool,
    /// Image slice: show chroma only, each pixel's RGB over its largest channel (the colour
    /// without its intensity).
    pub slice_chroma: bool,
    pub slice_exposure: f32,
    pub slice_gamma: f32,
    /// Lit views: exposure in stops and the display gamma.
    pub lit_exposure: f32,
    pub lit_gamma: f32,
    /// Lit views: overlay the zones of a two-piece BRDF (`f416`, `fab`).
    pub lit_zones: bool,
    /// Lit views: which renderer draws them (see [`crate::lit::LitRenderer`]).
    #[serde(with = "crate::workspace::named")]
    pub lit_renderer: crate::lit::LitRenderer,
    /// Lit sphere: the direction the light comes from (θ, φ in degrees, camera frame: θ from
    /// the axis towards the camera).
    pub sphere_light_theta_deg: f32,
    pub sphere_light_phi_deg: f32,
    /// Lit sphere: a drag sets the light at twice the polar angle of the point dragged to, so
    /// the sphere's rim reaches lights from behind it (Disney's "double θ").
    pub sphere_double_theta: bool,
    /// 3D lobe: camera orbit (degrees) and zoom factor.
    pub lobe_yaw_deg: f32,
    pub lobe_pitch_deg: f32,
    pub lobe_zoom: f32,
    /// Lit object: which mesh, the lighting, the camera orbit and zoom.
    #[serde(with = "crate::workspace::named")]
    pub object_mesh: ObjectMesh,
    #[serde(with = "crate::workspace::named")]
    pub object_lighting: Lighting,
    #[serde(with = "crate::workspace::named")]
    pub object_sampling: brdfx_render::Sampling,
    pub object_yaw_deg: f32,
    pub object_pitch_deg: f32,
    pub object_zoom: f32,
}

impl Default for ViewSettings {
    fn default() -> Self {
        Self {
            theta_v_phi_deg: 180.0,
            theta_v_lock_phi: true,
            theta_h_theta_d_deg: 0.0,
            theta_h_phi_d_deg: 90.0,
            theta_d_theta_h_deg: 0.0,
            theta_d_phi_d_deg: 90.0,
            albedo_samples: 1024,
            albedo_strategy: brdfx_core::albedo::AlbedoStrategy::Mis,
            albedo_seed: 1,
            slice_phi_d_deg: 90.0,
            slice_theta_h_squared: true,
            slice_chroma: false,
            slice_exposure: 0.0,
            slice_gamma: 2.2,
            lit_exposure: 0.0,
            lit_gamma: 2.2,
            lit_zones: true,
            lit_renderer: crate::lit::LitRenderer::Auto,
            sphere_light_theta_deg: 45.0,
            sphere_light_phi_deg: 135.0,
            sphere_double_theta: false,
            lobe_yaw_deg: 30.0,
            lobe_pitch_deg: 25.0,
            lobe_zoom: 1.0,
            object_mesh: ObjectMesh::Teapot,
            object_lighting: Lighting::Point,
            object_sampling: brdfx_render::Sampling::Mis,
            object_yaw_deg: 0.0,
            object_pitch_deg: 15.0,
            object_zoom: 1.0,
        }
    }
}

/// The lit object's mesh.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum ObjectMesh {
    #[default]
    Teapot,
    Sphere,
    Plane,
    /// A Wavefront OBJ file.
    Obj(String),
}

impl ObjectMesh {
    /// The scene file's name for it (`"teapot"`, … or the path).
    pub fn scene_name(&self) -> &str {
        match self {
            ObjectMesh::Teapot => "teapot",
            ObjectMesh::Sphere => "sphere",
            ObjectMesh::Plane => "plane",
            ObjectMesh::Obj(path) => path,
        }
    }

    pub fn from_scene_name(name: &str) -> ObjectMesh {
        match name {
            "teapot" => ObjectMesh::Teapot,
            "sphere" => ObjectMesh::Sphere,
            "plane" => ObjectMesh::Plane,
            path => ObjectMesh::Obj(path.to_string()),
        }
    }
}

/// How the lit object is lit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Lighting {
    /// The default scene's point light.
    #[default]
    Point,
    /// A directional light from the lit sphere's light direction.
    Directional,
    /// The built-in analytic sky, importance-sampled, accumulating while nothing changes.
    Environment,
}

impl Lighting {
    pub const ALL: [Lighting; 3] = [
        Lighting::Point,
        Lighting::Directional,
        Lighting::Environment,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Lighting::Point => "point",
            Lighting::Directional => "directional",
            Lighting::Environment => "environment",
        }
    }

    pub fn parse(name: &str) -> Option<Lighting> {
        Self::ALL.into_iter().find(|l| l.name() == name)
    }
}

/// Everything the explorer shows: the loaded BRDFs, the global controls, the views' settings,
/// which view is in front, and the messages of the error panel.
#[derive(Debug)]
pub struct AppState {
    pub entries: Vec<BrdfEntry>,
    pub globals: GlobalControls,
    pub settings: ViewSettings,
    /// The name of the view in front (see [`crate::views::view_names`]).
    pub active_view: String,
    /// A second view shown beside the active one (side-by-side split), if any.
    pub second_view: Option<String>,
    /// Compare mode: the entry (index) the plots measure the others against.
    pub reference: Option<usize>,
    /// Where exports (CSV, PNG, shaders, `.brdf` files) are written.
    pub export_dir: String,
    /// Problems to show (a malformed file, a shader that does not compile, a failed render),
    /// newest last; the user dismisses them.
    pub errors: Vec<String>,
    /// Notices that are not errors (e.g. "rendered on the CPU: no GPU adapter").
    pub notices: Vec<String>,
    /// The time a frame may spend on progressive work (the albedo view's estimates) before
    /// it shows what it has; `None` finishes the work in one frame (headless screenshots).
    pub frame_budget: Option<std::time::Duration>,
    /// Entries of the loaded workspace whose files could not be read, kept until supplied
    /// (see [`crate::workspace::MissingEntry`]).
    pub missing: Vec<crate::workspace::MissingEntry>,
}

/// The default [`AppState::frame_budget`]: the plots' aim for the work of one change.
pub const FRAME_BUDGET: std::time::Duration = std::time::Duration::from_millis(2);

impl Default for AppState {
    fn default() -> Self {
        Self {
            entries: Vec::new(),
            globals: GlobalControls::default(),
            settings: ViewSettings::default(),
            active_view: String::new(),
            second_view: None,
            reference: None,
            export_dir: "brdfx-export".to_string(),
            errors: Vec::new(),
            notices: Vec::new(),
            frame_budget: Some(FRAME_BUDGET),
            missing: Vec::new(),
        }
    }
}

impl AppState {
    /// Removes entry `index`, keeping the compare reference on the same BRDF (or clearing it
    /// when that BRDF is removed).
    pub fn remove_entry(&mut self, index: usize) {
        if index >= self.entries.len() {
            return;
        }
        self.entries.remove(index);
        self.reference = match self.reference {
            Some(r) if r == index => None,
            Some(r) if r > index => Some(r - 1),
            other => other,
        };
    }

    /// Writes `bytes` to `name` in the export folder (made if missing, written atomically; in
    /// a browser, a download: see [`crate::platform::save`]); a notice or an error says what
    /// happened.
    pub fn export(&mut self, name: &str, bytes: &[u8]) {
        let path = std::path::Path::new(&self.export_dir).join(name);
        match crate::platform::save(&path.display().to_string(), bytes) {
            Ok(done) => self.report_notice(done),
            Err(e) => self.report_error(e),
        }
    }

    /// The entries the plots draw: the solo ones if any is solo, else the visible ones.
    pub fn plotted_entries(&self) -> impl Iterator<Item = (usize, &BrdfEntry)> {
        let any_solo = self.entries.iter().any(|e| e.solo);
        self.entries
            .iter()
            .enumerate()
            .filter(move |(_, e)| if any_solo { e.solo } else { e.visible })
    }

    /// Records an error for the error panel (once: a repeated message is not added again; one
    /// that only says a browser's GPU is on its way, [`crate::gpu::is_transient`], is not kept).
    pub fn report_error(&mut self, message: impl Into<String>) {
        let message = message.into();
        if crate::gpu::is_transient(&message) {
            return;
        }
        if !self.errors.contains(&message) {
            self.errors.push(message);
        }
    }

    /// Records a notice (once).
    pub fn report_notice(&mut self, message: impl Into<String>) {
        let message = message.into();
        if !self.notices.contains(&message) {
            self.notices.push(message);
        }
    }
}
