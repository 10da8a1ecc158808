//! Everything the explorer does differently in a browser, in one place: where files come
//! from (the file system, or bytes the user supplied), where exports go (a folder, or a
//! download), the GPU, the address bar that carries a workspace link, and what a browser
//! test reads. Views and panels call these functions and never test the target themselves;
//! `native.rs` implements them for the desktop, `web.rs` for wasm32 (a page has no file
//! system, no threads and no blocking waits), and the logic both share is tested natively.
//!
//! Files picked or dropped on the web arrive after the frame that asked for them (a
//! browser reads files asynchronously): they go to an [`Inbox`] that the app empties at the
//! start of each frame. GPU work (a device, a read-back) is a future: [`run`] finishes it at
//! once on the desktop and lets the page's event loop finish it in a browser, and its
//! [`Job`] is looked at again in a later frame.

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
    address_fragment, flag, page_address, pick_files, publish, run, save, set_address_fragment,
    take_dropped_files, view_png,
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

/// The result of work started by [`run`]: there at once on the desktop; in a browser, in a
/// frame after the one that started it.
#[derive(Debug)]
pub struct Job<T>(Arc<Mutex<Option<T>>>);

impl<T> Job<T> {
    /// A job whose result is already there.
    pub fn done(value: T) -> Job<T> {
        Job(Arc::new(Mutex::new(Some(value))))
    }

    /// The result, once, when the work has finished; `None` while it runs (or once taken).
    pub fn take(&self) -> Option<T> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner).take()
    }

    /// A job without its result yet, and the slot the work puts it in (the web's [`run`],
    /// and tests of code that waits on a job).
    #[cfg_attr(not(any(test, target_arch = "wasm32")), allow(dead_code))]
    pub(crate) fn pending() -> (Job<T>, Arc<Mutex<Option<T>>>) {
        let slot = Arc::new(Mutex::new(None));
        (Job(Arc::clone(&slot)), slot)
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
    fn a_job_hands_over_its_result_once() {
        let job = run(async { 6 * 7 });
        assert_eq!(job.take(), Some(42));
        assert_eq!(job.take(), None);
        let (waiting, slot) = Job::<u8>::pending();
        assert_eq!(waiting.take(), None);
        *slot.lock().unwrap() = Some(1);
        assert_eq!(waiting.take(), Some(1));
    }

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
