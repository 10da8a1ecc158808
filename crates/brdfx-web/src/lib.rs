//! # brdfx-web
//!
//! The explorer ([`brdfx_explorer::ExplorerApp`]) as a web page: this crate is only the
//! entry point that the page's script calls. It starts eframe's web runner on the page's
//! canvas (`#brdfx-canvas`, in `site/index.html`), connects the page's file input to the app
//! ([`brdfx_explorer::platform::install`]), opens the workspace link the address carries, and
//! shows a Rust panic or a failed start in the page (`#brdfx-error`) as well as on the
//! console. Everything that differs from the desktop lives in `brdfx_explorer::platform`.
//!
//! **Renderer.** eframe draws with glow (WebGL2) unless the address asks for wgpu
//! (`?renderer=wgpu`: WebGPU where the browser has it, else WebGL2): on SwiftShader glow drew
//! the explorer's frames several times faster (see the README, "In the browser"), and the
//! explorer's own GPU work does not go through eframe's renderer: it asks the browser for its
//! own WebGPU device (`brdfx_explorer::gpu`), whichever renderer draws the page.
//!
//! `build.sh` builds the site (`target/web/site`), `serve.sh` serves it on 127.0.0.1, and
//! `tests/browser.py` drives it in headless Chromium (see the README, "In the browser").
#![cfg(target_arch = "wasm32")]

use brdfx_explorer::{ExplorerApp, platform};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// The page's canvas.
const CANVAS_ID: &str = "brdfx-canvas";
/// The page's element for a panic or a failed start.
const ERROR_ID: &str = "brdfx-error";
/// The page's "loading" text, removed once the app runs.
const LOADING_ID: &str = "brdfx-loading";

/// The renderer the address asks for (`?renderer=wgpu` or `?renderer=glow`), glow otherwise;
/// an unknown name is reported and glow used.
fn renderer() -> eframe::Renderer {
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    let asked = search
        .trim_start_matches('?')
        .split('&')
        .find_map(|pair| pair.strip_prefix("renderer="));
    match asked {
        Some("wgpu") => eframe::Renderer::Wgpu,
        None | Some("glow") => eframe::Renderer::Glow,
        Some(other) => {
            log::warn!("unknown renderer '{other}' in the address (glow or wgpu): using glow");
            eframe::Renderer::Glow
        }
    }
}

/// Shows `message` in the page's error element (made visible).
fn show_error(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(element) = document.get_element_by_id(ERROR_ID) {
        element.set_text_content(Some(message));
        let _ = element.remove_attribute("hidden");
    }
    platform::publish("error", message);
}

fn remove_loading_text() {
    if let Some(element) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id(LOADING_ID))
    {
        element.remove();
    }
}

/// What draws the page: `glow` or `wgpu` and, for wgpu, its backend and adapter.
fn renderer_name(cc: &eframe::CreationContext<'_>) -> String {
    match &cc.wgpu_render_state {
        Some(state) => {
            let info = state.adapter.get_info();
            format!("wgpu {:?} {}", info.backend, info.name)
        }
        None => "glow".to_string(),
    }
}

/// Starts the explorer on the page; called by the generated script when the module loads.
#[wasm_bindgen(start)]
pub fn start() {
    eframe::WebLogger::init(log::LevelFilter::Warn).ok();
    // eframe's runner installs its own hook (the console) and calls this one after it.
    std::panic::set_hook(Box::new(|info| {
        show_error(&format!(
            "The explorer stopped: {info}. Reload the page to start again."
        ));
    }));
    let runner = eframe::WebRunner::new();
    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_error(&format!("this page has no <canvas id=\"{CANVAS_ID}\">"));
            return;
        };
        let options = eframe::WebOptions {
            renderer: renderer(),
            ..Default::default()
        };
        let started = runner
            .start(
                canvas,
                options,
                Box::new(|cc| {
                    platform::publish("renderer", &renderer_name(cc));
                    let mut app = ExplorerApp::new(&[]);
                    if let Err(e) = platform::install(cc.egui_ctx.clone(), app.inbox()) {
                        app.state.report_error(e);
                    }
                    if let Some(fragment) = platform::address_fragment() {
                        app.open_link(&fragment);
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        remove_loading_text();
        if let Err(e) = started {
            show_error(&format!("The explorer could not start: {e:?}"));
        }
    });
}
