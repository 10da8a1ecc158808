//! The wgpu device every GPU operation of this crate runs on, and the one place where its
//! limits are checked.
//!
//! **Limits.** The adapter's limits are read once, when the device is created (the device asks
//! for all of them), and every buffer, texture and binding of this crate is made through
//! [`GpuContext::buffer`], [`GpuContext::buffer_init`] or checked with
//! [`GpuContext::check_buffer`] / [`GpuContext::check_texture`] first: a request beyond a limit
//! is refused with one line that names the limit, the value asked for and the adapter's
//! maximum, before anything is created, instead of reaching wgpu.
//!
//! **Errors.** wgpu's default handler of errors raised outside an error scope panics. This
//! context installs its own ([`GpuContext::new`]): such errors are kept, and the next
//! [`GpuContext::wait`] (every read-back goes through it) reports them as a
//! [`GpuError::Device`]; work that creates objects runs in [`GpuContext::validated`], which
//! captures validation, out-of-memory and internal errors. Every wgpu message is folded onto
//! one line.
//!
//! **Headless machines.** Mesa's Vulkan device-selection layer connects to a Wayland
//! compositor whenever an instance enables `VK_KHR_wayland_surface`, and libwayland prints
//! `error: XDG_RUNTIME_DIR is invalid or not set` where there is none. brdfx never presents
//! to a window, so where no Wayland connection is possible a program may skip the layer with
//! [`quiet_headless_window_probe`], which changes the process environment and so must run
//! before any other thread exists: the CLI's `main` calls it first thing. Library code never
//! calls it (a Python interpreter, the explorer or a test harness has other threads reading
//! the environment); there set `NODEVICE_SELECT=1` in the environment that starts the process.

use crate::error::{GpuError, Result};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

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
    /// The device's limits (the adapter's: the device requests all of them).
    pub limits: wgpu::Limits,
    /// Serialises [`GpuContext::validated`]: wgpu's error scopes must be popped in the reverse
    /// order they were pushed.
    error_scope: Mutex<()>,
    /// The first error wgpu raised outside an error scope since the last [`GpuContext::wait`].
    uncaptured: Arc<Mutex<Option<String>>>,
    /// Render pipelines already built, by their WGSL source (see [`GpuContext::pipeline`]).
    pipelines: Mutex<HashMap<String, CachedPipeline>>,
}

/// A render pipeline and its bind-group layout.
pub type CachedPipeline = (wgpu::RenderPipeline, wgpu::BindGroupLayout);

/// The most pipelines kept; past it the cache starts again (a session rarely has more
/// materials than this).
pub const MAX_CACHED_PIPELINES: usize = 64;

/// A wgpu error on one line: its description and every source, joined with `: `.
pub fn one_line(error: &(dyn std::error::Error + 'static)) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut next: Option<&(dyn std::error::Error + 'static)> = Some(error);
    while let Some(e) = next {
        let text = e
            .to_string()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        if !text.is_empty() && !parts.iter().any(|p| p.contains(&text)) {
            parts.push(text);
        }
        next = e.source();
    }
    parts.join(": ")
}

/// Whether a Wayland connection is impossible in this process's environment: no
/// `WAYLAND_SOCKET`, and `WAYLAND_DISPLAY` is not an absolute path while `XDG_RUNTIME_DIR` is
/// unset or not a directory (libwayland then fails, after printing an `error:` line).
#[cfg(not(target_arch = "wasm32"))]
fn wayland_unreachable() -> bool {
    let set = |name: &str| std::env::var_os(name).is_some_and(|v| !v.is_empty());
    if set("WAYLAND_SOCKET") {
        return false;
    }
    if std::env::var_os("WAYLAND_DISPLAY").is_some_and(|d| std::path::Path::new(&d).is_absolute()) {
        return false;
    }
    !std::env::var_os("XDG_RUNTIME_DIR")
        .is_some_and(|d| !d.is_empty() && std::path::Path::new(&d).is_dir())
}

/// Keeps Mesa's device-selection layer (`VK_LAYER_MESA_device_select`) from probing for a
/// Wayland display where none can be reached, by setting its documented off switch
/// `NODEVICE_SELECT=1` — unless the user set it, or asked that layer for a device
/// (`MESA_VK_DEVICE_SELECT`, `DRI_PRIME`). The layer only reorders adapters, which brdfx picks
/// by power preference anyway; the Vulkan loader reads the switch when an instance is created.
/// Runs once per process. Not on wasm32, which has no process environment to set.
///
/// # Safety
///
/// Call it before any other thread of the process exists (first thing in `main`): it calls
/// [`std::env::set_var`], which is undefined behaviour while another thread may read or write
/// the environment.
#[cfg(not(target_arch = "wasm32"))]
pub unsafe fn quiet_headless_window_probe() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let wanted = ["NODEVICE_SELECT", "MESA_VK_DEVICE_SELECT", "DRI_PRIME"]
            .iter()
            .any(|name| std::env::var_os(name).is_some());
        if !wanted && wayland_unreachable() {
            // SAFETY: the caller guarantees that no other thread exists yet.
            unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
        }
    });
}

/// The adapter [`GpuContext::new_async`] takes: the first that wgpu offers (high-performance
/// preference) on the backends it documents, or `None` when there is none.
async fn default_adapter() -> Option<wgpu::Adapter> {
    let mut instance_descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    instance_descriptor.backends = if cfg!(target_arch = "wasm32") {
        wgpu::Backends::BROWSER_WEBGPU
    } else {
        wgpu::Backends::PRIMARY
    };
    let instance = wgpu::Instance::new(instance_descriptor);
    let options = wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        force_fallback_adapter: false,
        compatible_surface: None,
        ..Default::default()
    };
    instance.request_adapter(&options).await.ok()
}

/// Whether the adapter that [`GpuContext::new`] would take is a hardware GPU (`Some(true)`),
/// a software rasteriser such as Mesa's lavapipe (`Some(false)`), or absent (`None`), found
/// without creating a device.
#[cfg(not(target_arch = "wasm32"))]
pub fn default_adapter_is_hardware() -> Option<bool> {
    let adapter = pollster::block_on(default_adapter())?;
    Some(adapter.get_info().device_type != wgpu::DeviceType::Cpu)
}

impl GpuContext {
    /// The first adapter wgpu offers (high-performance preference), or `None` when there is
    /// none. Timestamp queries are enabled when the adapter has them. Blocks until the device
    /// exists: not in a browser, whose page cannot wait (there use [`GpuContext::new_async`]).
    pub fn new() -> Result<Option<GpuContext>> {
        pollster::block_on(Self::new_async())
    }

    /// [`GpuContext::new`] as a future, which a browser resolves from its event loop. In a
    /// browser only WebGPU is asked for (`navigator.gpu`): WebGL2 has neither the storage
    /// buffers nor the compute passes this crate needs, so without WebGPU there is no adapter.
    /// Elsewhere only Vulkan, Metal and DX12 are asked for (`Backends::PRIMARY`): wgpu's OpenGL
    /// backend lacks them too, and opening its EGL display beside a window that eframe draws
    /// with glow panics inside wgpu-hal (`BadAccess`).
    pub async fn new_async() -> Result<Option<GpuContext>> {
        let Some(adapter) = default_adapter().await else {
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
        let (device, queue) = adapter
            .request_device(&descriptor)
            .await
            .map_err(|e| GpuError::Device(format!("cannot create a device: {e}")))?;
        let uncaptured: Arc<Mutex<Option<String>>> = Arc::default();
        let sink = Arc::clone(&uncaptured);
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            let mut first = sink
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            first.get_or_insert_with(|| one_line(&error));
        }));
        Ok(Some(GpuContext {
            limits: device.limits(),
            device,
            queue,
            adapter_info: adapter.get_info(),
            timestamps,
            error_scope: Mutex::new(()),
            pipelines: Mutex::default(),
            uncaptured,
        }))
    }

    /// The error wgpu raised outside a scope since the last call, as a [`GpuError`].
    fn take_uncaptured(&self) -> Result<()> {
        let taken = self
            .uncaptured
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .take();
        match taken {
            None => Ok(()),
            Some(message) => Err(GpuError::Device(message)),
        }
    }

    /// The render pipeline for `source`, built by `build` the first time and kept: building a
    /// pipeline (compiling its shaders) is most of a small frame's cost, and an interactive
    /// view renders the same material many times. A failed build is not kept.
    pub fn pipeline(
        &self,
        source: &str,
        build: impl FnOnce() -> Result<CachedPipeline>,
    ) -> Result<CachedPipeline> {
        let lock = || {
            self.pipelines
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
        };
        if let Some(cached) = lock().get(source) {
            return Ok(cached.clone());
        }
        let built = build()?;
        let mut cache = lock();
        if cache.len() >= MAX_CACHED_PIPELINES {
            cache.clear();
        }
        cache.insert(source.to_string(), built.clone());
        Ok(built)
    }

    /// Refuses a buffer of `size` bytes for `what` that this device cannot hold or bind with
    /// `usage` (`max_buffer_size`, `max_storage_buffer_binding_size`,
    /// `max_uniform_buffer_binding_size`), with one line naming the limit.
    pub fn check_buffer(&self, what: &str, size: u64, usage: wgpu::BufferUsages) -> Result<()> {
        let limits = &self.limits;
        let mut checks = vec![("max_buffer_size", limits.max_buffer_size)];
        if usage.contains(wgpu::BufferUsages::STORAGE) {
            checks.push((
                "max_storage_buffer_binding_size",
                limits.max_storage_buffer_binding_size,
            ));
        }
        if usage.contains(wgpu::BufferUsages::UNIFORM) {
            checks.push((
                "max_uniform_buffer_binding_size",
                limits.max_uniform_buffer_binding_size,
            ));
        }
        for (name, limit) in checks {
            check_limit(what, "bytes", size, name, limit)?;
        }
        Ok(())
    }

    /// Refuses a 2-D texture of `width` × `height` beyond `max_texture_dimension_2d`.
    pub fn check_texture(&self, what: &str, width: u32, height: u32) -> Result<()> {
        let limit = u64::from(self.limits.max_texture_dimension_2d);
        check_limit(
            what,
            "texels wide",
            u64::from(width),
            "max_texture_dimension_2d",
            limit,
        )?;
        check_limit(
            what,
            "texels high",
            u64::from(height),
            "max_texture_dimension_2d",
            limit,
        )
    }

    /// A buffer of `size` bytes, checked against the limits first.
    pub fn buffer(&self, what: &str, size: u64, usage: wgpu::BufferUsages) -> Result<wgpu::Buffer> {
        self.check_buffer(what, size, usage)?;
        self.validated(what, || {
            self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(what),
                size,
                usage,
                mapped_at_creation: false,
            })
        })
    }

    /// A buffer holding `contents`, checked against the limits first.
    pub fn buffer_init(
        &self,
        what: &str,
        contents: &[u8],
        usage: wgpu::BufferUsages,
    ) -> Result<wgpu::Buffer> {
        use wgpu::util::DeviceExt;
        self.check_buffer(what, contents.len() as u64, usage)?;
        self.validated(what, || {
            self.device
                .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(what),
                    contents,
                    usage,
                })
        })
    }

    /// Whether the adapter is a software rasteriser on the CPU (Mesa's lavapipe, SwiftShader,
    /// WARP), as the driver reports it.
    pub fn is_software(&self) -> bool {
        self.adapter_info.device_type == wgpu::DeviceType::Cpu
    }

    /// `"name (backend, driver)"`, for reports.
    pub fn adapter_description(&self) -> String {
        let info = &self.adapter_info;
        format!(
            "{} ({:?}, {} {})",
            info.name, info.backend, info.driver, info.driver_info
        )
    }

    /// Waits until the queue has finished all submitted work, and reports any error wgpu
    /// raised outside an error scope meanwhile.
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| GpuError::Device(format!("poll failed: {}", one_line(&e))))?;
        self.take_uncaptured()
    }

    /// Runs `create` inside validation, out-of-memory and internal error scopes and reports
    /// what wgpu refused, on one line.
    ///
    /// In a browser an error scope resolves only from the page's event loop, which cannot be
    /// waited on: there `create` runs without scopes, and what wgpu refuses reaches the
    /// device's uncaptured-error handler, reported by the next read-back
    /// ([`GpuContext::read_buffer_async`]) instead.
    pub fn validated<T>(&self, what: &str, create: impl FnOnce() -> T) -> Result<T> {
        if cfg!(target_arch = "wasm32") {
            return Ok(create());
        }
        let _serial = self
            .error_scope
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let internal = self.device.push_error_scope(wgpu::ErrorFilter::Internal);
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = create();
        let errors = [validation, memory, internal].map(|scope| pollster::block_on(scope.pop()));
        match errors.into_iter().flatten().next() {
            None => Ok(value),
            Some(wgpu::Error::OutOfMemory { .. }) => Err(GpuError::Device(format!(
                "{what}: the GPU is out of memory"
            ))),
            Some(e) => Err(GpuError::Device(format!("{what}: {}", one_line(&e)))),
        }
    }

    /// Finishes and submits `encoder` inside an error scope, so that what wgpu refuses in it
    /// is reported for this work, as a [`GpuError`].
    pub fn submit(&self, what: &str, encoder: wgpu::CommandEncoder) -> Result<()> {
        self.validated(what, || {
            self.queue.submit([encoder.finish()]);
        })
    }

    /// Copies a GPU buffer into host memory (through a staging buffer), blocking until it
    /// is there: not in a browser (see [`GpuContext::read_buffer_async`]).
    pub fn read_buffer(&self, buffer: &wgpu::Buffer, size: u64) -> Result<Vec<u8>> {
        pollster::block_on(self.read_buffer_async(buffer, size))
    }

    /// [`GpuContext::read_buffer`] as a future. On the desktop the device is polled until
    /// the copy is done, so the future is ready when first polled; in a browser the mapping
    /// resolves from the page's event loop, after the frame that asked for it.
    pub async fn read_buffer_async(&self, buffer: &wgpu::Buffer, size: u64) -> Result<Vec<u8>> {
        if size > buffer.size() {
            return Err(GpuError::Device(format!(
                "cannot read {size} bytes from a buffer of {} bytes",
                buffer.size()
            )));
        }
        let staging = self.buffer(
            "read-back buffer",
            size,
            wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        )?;
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, size);
        self.submit("read-back copy", encoder)?;
        let (sender, receiver) = futures_channel::oneshot::channel();
        staging.map_async(wgpu::MapMode::Read, .., move |result| {
            let _ = sender.send(result);
        });
        self.wait()?;
        receiver
            .await
            .map_err(|e| GpuError::Device(format!("buffer mapping was dropped: {e}")))?
            .map_err(|e| GpuError::Device(format!("cannot map the buffer: {}", one_line(&e))))?;
        self.take_uncaptured()?;
        let bytes = staging
            .get_mapped_range(..)
            .map_err(|e| GpuError::Device(format!("cannot read the mapped buffer: {e}")))?
            .to_vec();
        staging.unmap();
        Ok(bytes)
    }
}

/// Refuses `value` (`unit`, e.g. bytes) for `what` above the device limit `name` = `limit`.
pub fn check_limit(what: &str, unit: &str, value: u64, name: &str, limit: u64) -> Result<()> {
    if value <= limit {
        return Ok(());
    }
    Err(GpuError::Limit(format!(
        "the {what} needs {value} {unit}, more than this GPU's {name} of {limit}"
    )))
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
