//! # brdfx-explorer
//!
//! The interactive BRDF explorer (`brdfx explore`): every model of the library, MERL files
//! and Disney `.brdf` files in one window, with the views of Disney's BRDF Explorer (polar,
//! θV, θH, θD, albedo, 3D lobe, lit sphere, image slice, lit object) and what it lacked
//! (albedo by BRDF and MIS sampling, environment lighting that converges, workspaces, errors
//! shown instead of crashes, headless screenshots).
//!
//! Layout: [`state`] is the plain data every view reads ([`entry`] one BRDF of the list);
//! [`views`] one file per view behind the [`views::View`] trait, as egui's demo library;
//! [`panels`] the list, global controls, error panel and fit panel ([`ranges`] every numeric control's range); [`curves`] the plots' data (pure
//! functions, tested against `Brdf::f`) and [`albedo_curve`] the albedo plot's, estimated a
//! slice per frame; [`lit`] the lit views' progressive renders (GPU renderer, CPU fallback)
//! and [`zone_overlay`] the two-piece zones drawn over them; [`workspace`] TOML files and
//! [`link`] a workspace in a URL; [`screenshot`] headless PNGs ([`png`] their encoding);
//! [`platform`] what differs in a browser (files, downloads, the address bar, the GPU);
//! [`app`] puts them together for eframe.

pub mod albedo_curve;
pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
pub mod bparam;
pub mod curves;
pub mod entry;
pub mod fonts;
pub mod gpu;
pub mod gpu_values;
pub mod link;
pub mod lit;
pub mod panels;
pub mod platform;
pub mod png;
pub mod ranges;
pub mod reflectance;
#[cfg(not(target_arch = "wasm32"))]
pub mod screenshot;
pub mod state;
pub mod views;
pub mod workspace;
pub mod zone_overlay;

pub use app::ExplorerApp;

/// Opens the explorer's window (1280 × 800) with `files` opened (or a workspace loaded);
/// returns when the window closes. Renders with wgpu.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_window(files: &[String], workspace: Option<&std::path::Path>) -> Result<(), String> {
    let mut app = ExplorerApp::new(files);
    if let Some(path) = workspace {
        app.load_workspace(path);
    }
    run_app(Box::new(app), eframe::Renderer::Wgpu)
}

/// Runs `app` in the explorer's window (1280 × 800, drawn with `renderer`) until it closes.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_app(app: Box<dyn eframe::App>, renderer: eframe::Renderer) -> Result<(), String> {
    let options = eframe::NativeOptions {
        renderer,
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("brdfx explorer"),
        ..Default::default()
    };
    eframe::run_native("brdfx explorer", options, Box::new(move |_| Ok(app)))
        .map_err(|e| format!("cannot open the explorer's window: {e}"))
}
