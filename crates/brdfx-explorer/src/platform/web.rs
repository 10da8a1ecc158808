//! The browser's side of [`crate::platform`]: files picked in the page's `<input type=file>`
//! or dropped on it arrive as bytes through the [`Inbox`]; exports become downloads; the
//! address bar's fragment carries the workspace link; `window.brdfx` holds what a browser
//! test reads. GPU work runs on the page's event loop ([`run`]): WebGPU's device, its
//! mappings and error scopes resolve there, never in a blocking wait.

use super::{Arrival, Inbox};
use brdfx_io::{ReadError, ReadProblem};
use std::cell::RefCell;
use std::path::Path;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// The id of the page's file input (`index.html` has one; [`install`] makes it if not).
pub const FILE_INPUT_ID: &str = "brdfx-open";

thread_local! {
    /// The app's context and inbox, for the callbacks that deliver files.
    static RECEIVER: RefCell<Option<(egui::Context, Inbox)>> = const { RefCell::new(None) };
}

fn window() -> Result<web_sys::Window, String> {
    web_sys::window().ok_or_else(|| "this page has no window".to_string())
}

fn document() -> Result<web_sys::Document, String> {
    window()?
        .document()
        .ok_or_else(|| "this page has no document".to_string())
}

/// A JavaScript exception as one line.
fn js_error(value: JsValue) -> String {
    value
        .as_string()
        .or_else(|| {
            value
                .dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{value:?}"))
}

/// Delivers `arrival` to the app and wakes it (it sleeps while nothing happens).
fn deliver(arrival: Arrival) {
    RECEIVER.with(|r| {
        if let Some((ctx, inbox)) = r.borrow().as_ref() {
            inbox.push(arrival);
            ctx.request_repaint();
        }
    });
}

/// Reads a browser `File` and delivers its bytes.
fn read_later(file: web_sys::File) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.name();
        let arrival = match wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await {
            Ok(buffer) => Arrival::Bytes {
                bytes: js_sys::Uint8Array::new(&buffer).to_vec(),
                name,
            },
            Err(e) => Arrival::Failed(format!("cannot read {name}: {}", js_error(e))),
        };
        deliver(arrival);
    });
}

/// Connects the page to the app: files chosen in the page's file input and links opened in
/// the running page (`hashchange`) reach `inbox`, and `ctx` is woken when they do. Call
/// once, when the app is made.
pub fn install(ctx: egui::Context, inbox: Inbox) -> Result<(), String> {
    RECEIVER.with(|r| *r.borrow_mut() = Some((ctx, inbox)));
    let input = file_input()?;
    let on_change = Closure::<dyn FnMut(web_sys::Event)>::new(|event: web_sys::Event| {
        let Some(input) = event
            .target()
            .and_then(|t| t.dyn_into::<web_sys::HtmlInputElement>().ok())
        else {
            return;
        };
        if let Some(list) = input.files() {
            for k in 0..list.length() {
                if let Some(file) = list.get(k) {
                    read_later(file);
                }
            }
        }
        // So that choosing the same file again is a change too.
        input.set_value("");
    });
    input
        .add_event_listener_with_callback("change", on_change.as_ref().unchecked_ref())
        .map_err(js_error)?;
    // The listeners live as long as the page.
    on_change.forget();
    let on_hash_change = Closure::<dyn FnMut()>::new(|| {
        if let Some(fragment) = address_fragment() {
            deliver(Arrival::Link(fragment));
        }
    });
    window()?
        .add_event_listener_with_callback("hashchange", on_hash_change.as_ref().unchecked_ref())
        .map_err(js_error)?;
    on_hash_change.forget();
    Ok(())
}

/// The page's file input, made (hidden) if the page has none.
fn file_input() -> Result<web_sys::HtmlInputElement, String> {
    let document = document()?;
    if let Some(element) = document.get_element_by_id(FILE_INPUT_ID) {
        return element
            .dyn_into::<web_sys::HtmlInputElement>()
            .map_err(|_| format!("#{FILE_INPUT_ID} is not an <input>"));
    }
    let input = document
        .create_element("input")
        .map_err(js_error)?
        .dyn_into::<web_sys::HtmlInputElement>()
        .map_err(|_| "cannot make a file input".to_string())?;
    input.set_type("file");
    input.set_id(FILE_INPUT_ID);
    input.set_multiple(true);
    input.set_hidden(true);
    document
        .body()
        .ok_or_else(|| "this page has no body".to_string())?
        .append_child(&input)
        .map_err(js_error)?;
    Ok(input)
}

/// A page cannot read a path: only files supplied to it (see [`super::files`]).
pub(super) fn read_file(
    path: &Path,
    _max_bytes: u64,
    what: &'static str,
) -> Result<Vec<u8>, ReadError> {
    Err(ReadError {
        path: path.to_path_buf(),
        what,
        problem: ReadProblem::Io(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            "not supplied (a web page reads only the files given to it: open it with \
             'open files…' or drop it on the page)",
        )),
    })
}

/// Offers `bytes` as a download named as `path`'s last component (the folder is the
/// browser's).
pub fn save(path: &str, bytes: &[u8]) -> Result<String, String> {
    let name = super::files::file_name(path);
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/octet-stream");
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(js_error)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js_error)?;
    let link = document()?
        .create_element("a")
        .map_err(js_error)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "cannot make a link".to_string())?;
    link.set_href(&url);
    link.set_download(name);
    link.click();
    // The object URL is released once the download has surely started.
    let release = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    let _ = window()?
        .set_timeout_with_callback_and_timeout_and_arguments_0(release.unchecked_ref(), 60_000);
    publish("last_download", name);
    Ok(format!("downloaded {name}"))
}

/// Opens the browser's file chooser (the page's file input); the files arrive later.
pub fn pick_files(_inbox: &Inbox, extensions: &[&str]) {
    let accept: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
    match file_input() {
        Ok(input) => {
            input.set_accept(&accept.join(","));
            input.click();
        }
        Err(e) => deliver(Arrival::Failed(e)),
    }
}

/// Reads the files dropped on the page this frame; their bytes arrive later.
pub fn take_dropped_files(ctx: &egui::Context, _inbox: &Inbox) {
    let dropped = ctx.input(|i| i.raw.dropped_files.clone());
    for file in dropped {
        wasm_bindgen_futures::spawn_local(async move {
            let name = file.path().display().to_string();
            let arrival = match file.bytes_async().await {
                Ok(bytes) => Arrival::Bytes { name, bytes },
                Err(e) => Arrival::Failed(format!("cannot read {name}: {e}")),
            };
            deliver(arrival);
        });
    }
}

/// Starts `work` on the page's event loop, which finishes it (a GPU device, a read-back)
/// after this frame; the app is asked to repaint when it has.
pub fn run<T: 'static>(work: impl Future<Output = T> + 'static) -> super::Job<T> {
    let (job, slot) = super::Job::pending();
    wasm_bindgen_futures::spawn_local(async move {
        let value = work.await;
        *slot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(value);
        RECEIVER.with(|r| {
            if let Some((ctx, _)) = r.borrow().as_ref() {
                ctx.request_repaint();
            }
        });
    });
    job
}

/// A page has no threads: `work` is done a step per [`super::Background::poll`], in the
/// frames that call it (a step holds its frame up while it runs).
pub fn background<S: super::Steps>(work: S) -> super::Background<S::Output> {
    super::Background::stepped(work)
}

/// The address bar's fragment, without its `#`; `None` when there is none.
pub fn address_fragment() -> Option<String> {
    let hash = window().ok()?.location().hash().ok()?;
    let fragment = hash.strip_prefix('#').unwrap_or(&hash);
    (!fragment.is_empty()).then(|| fragment.to_string())
}

/// Puts `fragment` in the address bar without a new history entry or a reload.
pub fn set_address_fragment(fragment: &str) {
    if let Ok(history) = window().and_then(|w| w.history().map_err(js_error)) {
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&format!("#{fragment}")));
    }
}

/// `window.brdfx`, made if missing: what a browser test reads of the app and the flags it
/// sets.
fn holder() -> Option<JsValue> {
    let window = window().ok()?;
    let existing = js_sys::Reflect::get(&window, &"brdfx".into())
        .ok()
        .filter(JsValue::is_object);
    existing.or_else(|| {
        let object: JsValue = js_sys::Object::new().into();
        js_sys::Reflect::set(&window, &"brdfx".into(), &object).ok()?;
        Some(object)
    })
}

/// Sets `window.brdfx[key] = value`.
pub fn publish(key: &str, value: &str) {
    if let Some(holder) = holder() {
        let _ = js_sys::Reflect::set(&holder, &key.into(), &value.into());
    }
}

/// Whether `window.brdfx[name]` is set and true (a browser test's switch, e.g. `bench`).
pub fn flag(name: &str) -> bool {
    holder()
        .and_then(|h| js_sys::Reflect::get(&h, &name.into()).ok())
        .is_some_and(|v| v.is_truthy())
}

/// The page's address (with the fragment that carries the workspace).
pub fn page_address() -> Option<String> {
    window().ok()?.location().href().ok()
}

/// A page draws no view headless: the app exports a picture of the window instead
/// ([`crate::app::ExplorerApp::request_screenshot`]).
pub fn view_png(
    _state: crate::state::AppState,
    view: &str,
    _width: u32,
    _height: u32,
) -> Result<Vec<u8>, String> {
    Err(format!(
        "{view}: a page draws no view headless; export the window's picture instead"
    ))
}
