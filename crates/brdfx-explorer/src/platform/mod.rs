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
//! [`Job`] is looked at again in a later frame. Long work in [`Steps`] (a fit) goes to
//! [`background`]: a thread of its own on the desktop; in a browser, one step per frame.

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
    address_fragment, background, flag, page_address, pick_files, publish, run, save,
    set_address_fragment, take_dropped_files, view_png,
};
#[cfg(target_arch = "wasm32")]
pub use web::install;

use std::sync::{Arc, Mutex, PoisonError};

/// Whether this build runs in a browser (shown where the web build differs).
pub const IN_BROWSER: bool = cfg!(target_arch = "wasm32");

/// Whether brdfx's CPU renderer runs on every core here (natively, through rayon); in a page
/// it has one thread, and a software WebGPU adapter (SwiftShader) is as fast for the lit
/// views (measured in the browser test: 78–94 ms against 73–105 ms a lit-sphere frame).
pub const CPU_RENDERER_THREADED: bool = !IN_BROWSER;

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
    /// the desktop's [`background`], and tests of code that waits on a job).
    pub(crate) fn pending() -> (Job<T>, Arc<Mutex<Option<T>>>) {
        let slot = Arc::new(Mutex::new(None));
        (Job(Arc::clone(&slot)), slot)
    }
}

/// Work done in steps, too long for one frame (a fit), handed to [`background`].
pub trait Steps: Send + 'static {
    type Output: Send + 'static;

    /// Does the next piece of the work; the result once the work is done.
    fn step(&mut self) -> Option<Self::Output>;

    /// Does all the work that is left (on a thread of its own); by default step after step.
    fn run_to_end(mut self) -> Self::Output
    where
        Self: Sized,
    {
        loop {
            if let Some(output) = self.step() {
                return output;
            }
        }
    }
}

/// Work started by [`background`]: on the desktop a thread does it and [`Background::poll`]
/// collects the result; in a browser (no threads) each [`Background::poll`] does one step, in
/// the frame that calls it.
pub struct Background<T> {
    result: Job<T>,
    stepper: Option<Box<dyn FnMut() -> Option<T>>>,
}

impl<T: 'static> Background<T> {
    /// Work that [`Background::poll`] does a step at a time (the web's [`background`]).
    #[cfg_attr(not(any(test, target_arch = "wasm32")), allow(dead_code))]
    pub(crate) fn stepped<S: Steps<Output = T>>(mut work: S) -> Background<T> {
        Background {
            result: Job(Arc::new(Mutex::new(None))),
            stepper: Some(Box::new(move || work.step())),
        }
    }

    /// The result, once, when the work is done (in a browser, after doing its next step).
    pub fn poll(&mut self) -> Option<T> {
        if let Some(step) = self.stepper.as_mut() {
            let output = step();
            if output.is_some() {
                self.stepper = None;
            }
            return output;
        }
        self.result.take()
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

    /// Counts to three, a step at a time.
    struct Count(u8);

    impl Steps for Count {
        type Output = u8;
        fn step(&mut self) -> Option<u8> {
            self.0 += 1;
            (self.0 == 3).then_some(self.0)
        }
    }

    #[test]
    fn background_work_hands_over_its_result_once() {
        let mut stepped = Background::stepped(Count(0));
        assert_eq!(
            (stepped.poll(), stepped.poll(), stepped.poll()),
            (None, None, Some(3))
        );
        assert_eq!(stepped.poll(), None);
        let mut work = background(Count(0));
        let result = loop {
            if let Some(result) = work.poll() {
                break result;
            }
            std::thread::yield_now();
        };
        assert_eq!(result, 3);
        assert_eq!(work.poll(), None);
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
