//! The explorer's own GPU device for evaluating `.brdf` files and rendering the lit views,
//! created on first use ([`crate::platform::gpu_context`]). Without an adapter (or where it
//! fails, and in the web build for now) the explorer carries on with the CPU and says so.

use brdfx_gpu::GpuContext;
use std::sync::{Arc, OnceLock};

/// A lazily created GPU context shared by every view; `None` inside when no adapter exists.
#[derive(Clone, Default, Debug)]
pub struct SharedGpu {
    cell: Arc<OnceLock<Result<Option<Arc<GpuContext>>, String>>>,
}

impl SharedGpu {
    /// The context, created on the first call; `Err` with the reason when there is none.
    pub fn context(&self) -> Result<Arc<GpuContext>, String> {
        let made = self
            .cell
            .get_or_init(|| crate::platform::gpu_context().map(|c| c.map(Arc::new)));
        match made {
            Ok(Some(ctx)) => Ok(Arc::clone(ctx)),
            Ok(None) => Err("no GPU adapter found".to_string()),
            Err(e) => Err(e.clone()),
        }
    }
}
