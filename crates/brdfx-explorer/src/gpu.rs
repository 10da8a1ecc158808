//! The explorer's own GPU device for evaluating `.brdf` files and rendering the lit views,
//! created on first use through [`crate::platform::run`]: at once on the desktop, and in a
//! browser by the page's event loop (WebGPU's adapter and device are promises), meanwhile
//! [`SharedGpu::starting`] says so. Without an adapter (or where it fails; a page without
//! WebGPU) the explorer carries on with the CPU and says so.

use brdfx_gpu::GpuContext;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// What [`SharedGpu::context`] says while the device is being made.
pub const STARTING: &str = "the GPU is starting";

/// Whether an error only says that the GPU is on its way ([`STARTING`], or a read-back of
/// [`crate::gpu_values::ON_THEIR_WAY`]): a browser's first frames, not kept as an error.
pub fn is_transient(message: &str) -> bool {
    message.ends_with(STARTING) || message.ends_with(crate::gpu_values::ON_THEIR_WAY)
}

/// A lazily created GPU context shared by every view; `None` inside when no adapter exists.
#[derive(Clone, Default, Debug)]
pub struct SharedGpu {
    cell: Arc<OnceLock<Result<Option<Arc<GpuContext>>, String>>>,
    started: Arc<AtomicBool>,
}

impl SharedGpu {
    /// The context, its creation started by the first call; `Err` with the reason when
    /// there is none, or [`STARTING`] while it is being made.
    pub fn context(&self) -> Result<Arc<GpuContext>, String> {
        if !self.started.swap(true, Ordering::AcqRel) {
            let cell = Arc::clone(&self.cell);
            // The job's result is the cell itself, read below and in later frames.
            drop(crate::platform::run(async move {
                let made = GpuContext::new_async().await;
                let _ = cell.set(made.map(|c| c.map(Arc::new)).map_err(|e| e.to_string()));
            }));
        }
        match self.cell.get() {
            None => Err(STARTING.to_string()),
            Some(Ok(Some(ctx))) => Ok(Arc::clone(ctx)),
            Some(Ok(None)) if crate::platform::IN_BROWSER => {
                Err("this browser offers no WebGPU adapter".to_string())
            }
            Some(Ok(None)) => Err("no GPU adapter found".to_string()),
            Some(Err(e)) => Err(e.clone()),
        }
    }

    /// A GPU that is never there, for `reason`: everything runs on the CPU (a test of the
    /// CPU paths on a machine with an adapter).
    pub fn refusing(reason: &str) -> SharedGpu {
        let gpu = SharedGpu::default();
        gpu.started.store(true, Ordering::Release);
        let _ = gpu.cell.set(Err(reason.to_string()));
        gpu
    }

    /// Whether the device is still being made (only ever in a browser, for a few frames).
    pub fn starting(&self) -> bool {
        self.started.load(Ordering::Acquire) && self.cell.get().is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_gpu_on_its_way_is_transient() {
        assert!(is_transient(&format!("a.brdf: needs the GPU: {STARTING}")));
        assert!(is_transient(crate::gpu_values::ON_THEIR_WAY));
        assert!(!is_transient("a.brdf: needs the GPU: no GPU adapter found"));
    }

    #[test]
    fn the_context_is_made_once_and_shared_by_clones() {
        let gpu = SharedGpu::default();
        assert!(!gpu.starting());
        let first = gpu.context();
        // On the desktop the device is made within the first call.
        assert!(!gpu.starting());
        let again = gpu.clone().context();
        match (first, again) {
            (Ok(a), Ok(b)) => assert!(Arc::ptr_eq(&a, &b)),
            (Err(a), Err(b)) => assert_eq!(a, b),
            other => panic!("a clone saw another context: {other:?}"),
        }
    }
}
