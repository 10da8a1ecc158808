//! The desktop's side of [`crate::platform`]: the file system, rfd's dialog, GPU work finished
//! at once, long work on a thread, no address bar.

use super::{Arrival, Inbox};
use brdfx_io::ReadError;
use std::path::Path;

/// Reads a file from disk (see [`brdfx_io::read_capped`]).
pub(super) fn read_file(
    path: &Path,
    max_bytes: u64,
    what: &'static str,
) -> Result<Vec<u8>, ReadError> {
    brdfx_io::read_capped(path, max_bytes, what)
}

/// Writes `bytes` to `path` (its folder made if missing, written atomically); says where.
pub fn save(path: &str, bytes: &[u8]) -> Result<String, String> {
    let path = Path::new(path);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    brdfx_io::write_atomic(path, bytes).map_err(|e| e.to_string())?;
    Ok(format!("wrote {}", path.display()))
}

/// Shows the file dialog (it blocks the window until closed) and queues what was picked.
pub fn pick_files(inbox: &Inbox, extensions: &[&str]) {
    let picked = rfd::FileDialog::new()
        .add_filter("BRDF and workspace files", extensions)
        .pick_files();
    for path in picked.unwrap_or_default() {
        inbox.push(Arrival::Path(path.display().to_string()));
    }
}

/// Queues the files dropped on the window this frame, by path.
pub fn take_dropped_files(ctx: &egui::Context, inbox: &Inbox) {
    let dropped: Vec<String> = ctx.input(|i| {
        i.raw
            .dropped_files
            .iter()
            .map(|f| f.path().display().to_string())
            .collect()
    });
    for path in dropped {
        inbox.push(Arrival::Path(path));
    }
}

/// Finishes `work` now (the desktop's GPU futures are ready when first polled: their
/// read-backs poll the device until done).
pub fn run<T: 'static>(work: impl Future<Output = T> + 'static) -> super::Job<T> {
    super::Job::done(pollster::block_on(work))
}

/// Does `work` on a thread of its own, all at once ([`super::Steps::run_to_end`]); the
/// result waits for [`super::Background::poll`].
pub fn background<S: super::Steps>(work: S) -> super::Background<S::Output> {
    let (job, slot) = super::Job::pending();
    std::thread::spawn(move || {
        let output = work.run_to_end();
        *slot
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(output);
    });
    super::Background {
        result: job,
        stepper: None,
    }
}

/// The desktop has no address bar: no workspace link to read.
pub fn address_fragment() -> Option<String> {
    None
}

/// The desktop has no address bar to keep the workspace link in.
pub fn set_address_fragment(_fragment: &str) {}

/// Nothing reads the explorer's state from outside a desktop window.
pub fn publish(_key: &str, _value: &str) {}

/// Nothing sets flags from outside a desktop window.
pub fn flag(_name: &str) -> bool {
    false
}

/// The desktop has no page address.
pub fn page_address() -> Option<String> {
    None
}

/// `view` drawn headless at `width × height` from `state` (see
/// [`crate::screenshot::render_view`]), as PNG.
pub fn view_png(
    state: crate::state::AppState,
    view: &str,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, String> {
    let mut app = crate::app::ExplorerApp::new(&[]);
    app.state = state;
    let image = crate::screenshot::render_view(app, view, width, height)?;
    crate::png::encode_rgba(image.width(), image.height(), image.as_raw())
}
