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
pub mod display;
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

/// The window's renderers by name: `wgpu` (eframe's, on Vulkan, Metal or DX12) and `glow`
/// (OpenGL); `auto` (the default) takes wgpu on a hardware GPU and glow on a software one or
/// none, where it draws the window's frames 3–5× faster (Mesa's llvmpipe against lavapipe,
/// README, "Explorer"). The lit views' GPU renderer and `.brdf` shaders take brdfx's own wgpu
/// device either way.
#[cfg(not(target_arch = "wasm32"))]
pub const WINDOW_RENDERERS: [&str; 3] = ["auto", "wgpu", "glow"];

/// The window renderer called `name` (one of [`WINDOW_RENDERERS`]), `auto` resolved with
/// `hardware_gpu` (which is only asked then), or a one-line error naming them.
#[cfg(not(target_arch = "wasm32"))]
pub fn window_renderer(
    name: &str,
    hardware_gpu: impl FnOnce() -> bool,
) -> Result<eframe::Renderer, String> {
    match name {
        "wgpu" => Ok(eframe::Renderer::Wgpu),
        "glow" => Ok(eframe::Renderer::Glow),
        "auto" if hardware_gpu() => Ok(eframe::Renderer::Wgpu),
        "auto" => Ok(eframe::Renderer::Glow),
        other => Err(format!(
            "unknown window renderer '{other}' ({})",
            WINDOW_RENDERERS.join(", ")
        )),
    }
}

/// The name of a window renderer, as [`WINDOW_RENDERERS`] spells it (`wgpu` or `glow`).
#[cfg(not(target_arch = "wasm32"))]
pub fn renderer_name(renderer: eframe::Renderer) -> &'static str {
    match renderer {
        eframe::Renderer::Glow => "glow",
        _ => "wgpu",
    }
}

/// Opens the explorer's window (1280 × 800, drawn by `renderer`) with `files` opened (or a
/// workspace loaded); returns when the window closes.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_window(
    files: &[String],
    workspace: Option<&std::path::Path>,
    renderer: eframe::Renderer,
) -> Result<(), String> {
    let mut app = ExplorerApp::new(files);
    if let Some(path) = workspace {
        app.load_workspace(path);
    }
    run_app(Box::new(app), renderer)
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

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn window_renderers_resolve_by_name_and_auto_by_the_gpu() {
        let never = || panic!("only 'auto' asks for the GPU");
        assert_eq!(window_renderer("wgpu", never), Ok(eframe::Renderer::Wgpu));
        assert_eq!(window_renderer("glow", never), Ok(eframe::Renderer::Glow));
        assert_eq!(window_renderer("auto", || true), Ok(eframe::Renderer::Wgpu));
        assert_eq!(
            window_renderer("auto", || false),
            Ok(eframe::Renderer::Glow)
        );
        for name in ["wgpu", "glow"] {
            assert_eq!(renderer_name(window_renderer(name, never).unwrap()), name);
        }
        assert_eq!(
            window_renderer("vulkan", never),
            Err("unknown window renderer 'vulkan' (auto, wgpu, glow)".to_string())
        );
    }
}
