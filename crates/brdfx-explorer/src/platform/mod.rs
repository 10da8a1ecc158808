//! Everything the explorer does differently in a browser, in one place: where files come
//! from (the file system, or bytes the user supplied), where exports go (a folder, or a
//! download), the GPU, the address bar that carries a workspace link, and what a browser
//! test reads. Views and panels call these functions and never test the target themselves;
//! `native.rs` implements them for the desktop, `web.rs` for wasm32 (a page has no file
//! system, no threads and no blocking waits), and the logic both share is tested natively.
//!
//! Files picked or dropped on the web arrive after the frame that asked for them (a
//! browser reads files asynchronously): they go to an [`Inbox`] that the app empties at the
//! start of each frame.

pub mod files;

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(not(target_arch = "wasm32"))]
use native as imp;
#[cfg(target_arch = "wasm32")]
mod web;
#[cfg(target_arch = "wasm32")]
use web as imp;

pub use imp::{
    address_fragment, flag, gpu_context, page_address, pick_files, publish, save,
    set_address_fragment, take_dropped_files, view_png,
};
#[cfg(target_arch = "wasm32")]
pub use web::install;

use std::sync::{Arc, Mutex, PoisonError};

/// Whether this build runs in a browser (shown where the web build differs).
pub const IN_BROWSER: bool = cfg!(target_arch = "wasm32");

/// A file that reached the explorer from outside the frame loop.
#[derive(Debug, Clone, PartialEq)]
pub enum Arrival {
    /// A file on disk (native picker or drop): opened by its path.
    Path(String),
    /// A file's bytes under its name (the web's picker or drop): supplied to [`files`], then
    /// opened by its name.
    Bytes { name: String, bytes: Vec<u8> },
    /// A file that could not be read, and why.
    Failed(String),
    /// A picture of (part of) the window, to export as the PNG file `name`.
    Picture {
        name: String,
        image: egui::ColorImage,
    },
    /// A link's fragment (without `#`), opened in the page already running (a link pasted
    /// into the address bar, or the browser's back button).
    Link(String),
}

/// Files waiting for the next frame; cloned into the callbacks that fill it.
#[derive(Clone, Debug, Default)]
pub struct Inbox(Arc<Mutex<Vec<Arrival>>>);

impl Inbox {
    /// Adds a file for the next frame.
    pub fn push(&self, arrival: Arrival) {
        self.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push(arrival);
    }

    /// Everything that arrived since the last call, in order.
    pub fn take(&self) -> Vec<Arrival> {
        std::mem::take(&mut *self.0.lock().unwrap_or_else(PoisonError::into_inner))
    }
}

/// Publishes where the widget `name` is on screen (points: left, top, width, height), for a
/// browser test that moves the mouse to it.
pub fn publish_rect(name: &str, rect: egui::Rect) {
    if IN_BROWSER {
        let text = format!(
            "{},{},{},{}",
            rect.left(),
            rect.top(),
            rect.width(),
            rect.height()
        );
        publish(&format!("rect.{name}"), &text);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_inbox_hands_over_arrivals_once_in_order() {
        let inbox = Inbox::default();
        let filler = inbox.clone();
        filler.push(Arrival::Path("a.brdf".into()));
        filler.push(Arrival::Failed("b: unreadable".into()));
        assert_eq!(
            inbox.take(),
            [
                Arrival::Path("a.brdf".into()),
                Arrival::Failed("b: unreadable".into())
            ]
        );
        assert!(inbox.take().is_empty());
    }
}
