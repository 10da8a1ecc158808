//! Access to the GPU for the commands that need one.

use brdfx_gpu::GpuContext;

/// The GPU context, or an error that says why none is available.
pub fn context(purpose: &str) -> Result<GpuContext, String> {
    match GpuContext::new() {
        Ok(Some(ctx)) => Ok(ctx),
        Ok(None) => Err(format!(
            "{purpose} needs a GPU adapter and none was found (on Linux install Mesa's software \
             Vulkan: apt-get install mesa-vulkan-drivers)"
        )),
        Err(e) => Err(format!("{purpose}: {e}")),
    }
}
