//! The wgpu device every GPU operation of this crate runs on.

use crate::error::{GpuError, Result};

/// Environment variable that turns a missing adapter into a test failure (set by CI, which
/// installs Mesa's lavapipe).
pub const REQUIRE_GPU_ENV: &str = "BRDFX_REQUIRE_GPU";

/// An adapter, its device and queue.
#[derive(Debug)]
pub struct GpuContext {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter_info: wgpu::AdapterInfo,
    /// Whether the device was created with [`wgpu::Features::TIMESTAMP_QUERY`].
    pub timestamps: bool,
    /// Serialises [`GpuContext::validated`]: wgpu's error scopes must be popped in the reverse
    /// order they were pushed, across threads.
    error_scope: std::sync::Mutex<()>,
}

impl GpuContext {
    /// The first adapter wgpu offers (high-performance preference), or `None` when there is
    /// none. Timestamp queries are enabled when the adapter has them.
    pub fn new() -> Result<Option<GpuContext>> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
        let options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        };
        let Ok(adapter) = pollster::block_on(instance.request_adapter(&options)) else {
            return Ok(None);
        };
        let timestamps = adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY);
        let required_features = if timestamps {
            wgpu::Features::TIMESTAMP_QUERY
        } else {
            wgpu::Features::empty()
        };
        let descriptor = wgpu::DeviceDescriptor {
            label: Some("brdfx"),
            required_features,
            required_limits: adapter.limits(),
            ..Default::default()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&descriptor))
            .map_err(|e| GpuError::Device(format!("cannot create a device: {e}")))?;
        Ok(Some(GpuContext {
            device,
            queue,
            adapter_info: adapter.get_info(),
            timestamps,
            error_scope: std::sync::Mutex::new(()),
        }))
    }

    /// `"name (backend, driver)"`, for reports.
    pub fn adapter_description(&self) -> String {
        let info = &self.adapter_info;
        format!(
            "{} ({:?}, {} {})",
            info.name, info.backend, info.driver, info.driver_info
        )
    }

    /// Waits until the queue has finished all submitted work.
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| GpuError::Device(format!("poll failed: {e}")))
    }

    /// Runs `create` inside a validation error scope and reports what wgpu refused.
    pub fn validated<T>(&self, what: &str, create: impl FnOnce() -> T) -> Result<T> {
        let _serial = self
            .error_scope
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = create();
        match pollster::block_on(scope.pop()) {
            None => Ok(value),
            Some(e) => Err(GpuError::Device(format!("{what}: {e}"))),
        }
    }

    /// Copies a GPU buffer into host memory (through a staging buffer).
    pub fn read_buffer(&self, buffer: &wgpu::Buffer, size: u64) -> Result<Vec<u8>> {
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("brdfx readback"),
            size,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
        self.queue.submit([encoder.finish()]);
        let (sender, receiver) = std::sync::mpsc::channel();
        staging.map_async(wgpu::MapMode::Read, .., move |result| {
            let _ = sender.send(result);
        });
        self.wait()?;
        receiver
            .recv()
            .map_err(|e| GpuError::Device(format!("buffer mapping was dropped: {e}")))?
            .map_err(|e| GpuError::Device(format!("cannot map the buffer: {e}")))?;
        let bytes = staging
            .get_mapped_range(..)
            .map_err(|e| GpuError::Device(format!("cannot read the mapped buffer: {e}")))?
            .to_vec();
        staging.unmap();
        Ok(bytes)
    }
}

/// Whether the environment demands an adapter ([`REQUIRE_GPU_ENV`] set and not `0`).
pub fn gpu_required() -> bool {
    std::env::var(REQUIRE_GPU_ENV).is_ok_and(|v| !v.is_empty() && v != "0")
}

/// The context shared by this crate's GPU tests: `None` (with a message) only when no adapter
/// exists and [`REQUIRE_GPU_ENV`] is unset; a missing adapter under that variable panics.
#[cfg(test)]
pub(crate) fn test_context() -> Option<&'static GpuContext> {
    use std::sync::OnceLock;
    static CONTEXT: OnceLock<Option<GpuContext>> = OnceLock::new();
    let context = CONTEXT
        .get_or_init(|| GpuContext::new().unwrap_or_else(|e| panic!("GPU context: {e}")))
        .as_ref();
    if context.is_none() {
        assert!(
            !gpu_required(),
            "{REQUIRE_GPU_ENV} is set but no GPU adapter was found"
        );
        crate::skips::record_skipped_gpu_test();
    }
    context
}
