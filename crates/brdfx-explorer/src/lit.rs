//! Rendering for the lit views: the GPU renderer where it can draw the BRDF, the CPU renderer
//! otherwise (with a notice), accumulated over frames while nothing changes (environment
//! lighting converges as the user watches), shown as an egui texture.
//!
//! A frame renders the latest values only: the accumulation restarts whenever the scene, the
//! BRDF or its values change, so a slider drag never queues work. The GPU renderer's
//! resources (mesh, shadow hierarchy, environment map, a measured table) are kept between
//! frames ([`RenderCache`]) and rebuilt only when what they are made from changes. A GPU
//! render is a future run by [`platform::run`]: on the desktop it is done within the frame,
//! in a browser (WebGPU) it arrives in a later one, and a frame of values changed meanwhile
//! is dropped.

use crate::entry::{BrdfEntry, Source};
use crate::gpu::SharedGpu;
use crate::platform::{self, Job};
use brdfx_gpu::renderer::RenderMaterial;
use brdfx_gpu::{GpuContext, RenderCache, render_gpu_cached_async};
use brdfx_render::{Frame, Mesh, RenderOptions, Sampling, Scene, render_mesh};
use std::sync::Arc;

/// Frames accumulated at most (then the image is left as it is).
pub const MAX_FRAMES: u32 = 256;

/// Where a frame was rendered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Device {
    Gpu,
    Cpu,
}

/// A progressive render of one scene and BRDF, and its texture.
#[derive(Default)]
pub struct LitImage {
    key: String,
    sums: Vec<[f64; 3]>,
    width: u32,
    height: u32,
    /// Frames accumulated in `sums`.
    pub frames: u32,
    pub device: Option<Device>,
    mesh: Option<(String, Mesh)>,
    /// The GPU renderer's geometry, environment and material, kept from frame to frame
    /// (inside `in_flight` while a render runs).
    gpu_cache: RenderCache,
    /// A GPU render started in an earlier frame (only in a browser, whose read-backs finish
    /// after the frame that asked for them).
    in_flight: Option<Job<GpuFrame>>,
    /// Whether the last update waited (for the GPU to start or a render to finish): the
    /// view asks for another frame.
    pub waiting: bool,
    texture: Option<((f32, f32), egui::TextureHandle)>,
}

/// A finished GPU render: what it was of, the cache it used, the image or why not.
struct GpuFrame {
    key: String,
    seed: u32,
    cache: RenderCache,
    frame: Result<Frame, String>,
}

/// What one render call produced.
enum Rendered {
    Frame(Frame, Device, Option<String>),
    /// Nothing to add now: a GPU render on its way, the GPU starting, or a frame of values
    /// since changed.
    Pending,
}

impl LitImage {
    /// The image averaged so far, linear radiance.
    pub fn frame(&self) -> Frame {
        let mut frame = Frame::black(self.width, self.height);
        let scale = 1.0 / f64::from(self.frames.max(1));
        for (pixel, sum) in frame.pixels.iter_mut().zip(&self.sums) {
            *pixel = sum.map(|c| (c * scale) as f32);
        }
        frame
    }

    /// Renders one more frame of `scene` with `entry` (restarting when `key` differs from the
    /// last call's) unless enough frames are in; `progressive` scenes (environment lighting)
    /// accumulate, others stop after one frame. Errors go to the returned text. In a browser
    /// a GPU frame arrives in a later call ([`LitImage::waiting`] meanwhile).
    pub fn update(
        &mut self,
        key: String,
        scene: &Scene,
        entry: &mut BrdfEntry,
        gpu: &SharedGpu,
        sampling: Sampling,
        progressive: bool,
    ) -> Result<Option<String>, String> {
        if key != self.key {
            self.key = key;
            self.frames = 0;
            self.width = scene.camera.width;
            self.height = scene.camera.height;
            self.sums = vec![[0.0; 3]; (self.width * self.height) as usize];
        }
        self.waiting = false;
        let mut notice = None;
        if let Some(job) = self.in_flight.take() {
            let rendered = self.collect(job, scene, entry, gpu, sampling)?;
            if self.in_flight.is_some() {
                self.waiting = true;
                return Ok(None);
            }
            notice = self.accumulate(rendered);
        }
        let wanted = if progressive { MAX_FRAMES } else { 1 };
        if self.frames >= wanted {
            return Ok(notice);
        }
        let seed = self.frames;
        match self.render_once(scene, entry, gpu, sampling, seed)? {
            Rendered::Pending => {
                self.waiting = true;
                Ok(notice)
            }
            rendered => Ok(self.accumulate(rendered).or(notice)),
        }
    }

    /// Adds a rendered frame to the sums; its notice.
    fn accumulate(&mut self, rendered: Rendered) -> Option<String> {
        let Rendered::Frame(frame, device, notice) = rendered else {
            return None;
        };
        for (sum, pixel) in self.sums.iter_mut().zip(&frame.pixels) {
            for c in 0..3 {
                sum[c] += f64::from(if pixel[c].is_finite() { pixel[c] } else { 0.0 });
            }
        }
        self.frames += 1;
        self.device = Some(device);
        self.texture = None;
        notice
    }

    fn render_once(
        &mut self,
        scene: &Scene,
        entry: &mut BrdfEntry,
        gpu: &SharedGpu,
        sampling: Sampling,
        seed: u32,
    ) -> Result<Rendered, String> {
        let ctx = match gpu.context() {
            Ok(ctx) => ctx,
            Err(_) if gpu.starting() => return Ok(Rendered::Pending),
            Err(e) => return self.render_cpu(scene, entry, gpu, sampling, seed, e),
        };
        let job = self.start_gpu(ctx, scene, entry, sampling, seed);
        self.collect(job, scene, entry, gpu, sampling)
    }

    /// Starts a GPU render of `scene` with `entry`'s BRDF, the render cache moving into it.
    fn start_gpu(
        &mut self,
        ctx: Arc<GpuContext>,
        scene: &Scene,
        entry: &BrdfEntry,
        sampling: Sampling,
        seed: u32,
    ) -> Job<GpuFrame> {
        let mut cache = std::mem::take(&mut self.gpu_cache);
        let (scene, source, values) = (scene.clone(), entry.source.clone(), entry.values.clone());
        let key = self.key.clone();
        platform::run(async move {
            let material = match &source {
                Source::Builtin(info) => RenderMaterial::Builtin(info, &values),
                Source::File { file, .. } => RenderMaterial::File(file, &values),
                Source::Measured { model, .. } => RenderMaterial::Measured(model),
            };
            let options = brdfx_gpu::GpuRenderOptions { sampling, seed };
            let frame = render_gpu_cached_async(&ctx, &mut cache, &scene, &material, options)
                .await
                .map_err(|e| e.to_string());
            GpuFrame {
                key,
                seed,
                cache,
                frame,
            }
        })
    }

    /// A GPU render's frame if `job` has finished (and took back its cache): the frame if it
    /// is the one wanted now, else the CPU's frame where the GPU failed, or nothing for a
    /// frame of values since changed; `job` kept in flight (and nothing) while it runs.
    fn collect(
        &mut self,
        job: Job<GpuFrame>,
        scene: &Scene,
        entry: &mut BrdfEntry,
        gpu: &SharedGpu,
        sampling: Sampling,
    ) -> Result<Rendered, String> {
        let Some(done) = job.take() else {
            self.in_flight = Some(job);
            return Ok(Rendered::Pending);
        };
        self.gpu_cache = done.cache;
        if done.key != self.key || done.seed != self.frames {
            return Ok(Rendered::Pending);
        }
        match done.frame {
            Ok(frame) => Ok(Rendered::Frame(frame, Device::Gpu, None)),
            Err(failure) => self.render_cpu(scene, entry, gpu, sampling, done.seed, failure),
        }
    }

    /// A frame from the CPU renderer, where the GPU could not draw it (`gpu_failure` says
    /// why, in the notice); a `.brdf` file has no CPU model.
    fn render_cpu(
        &mut self,
        scene: &Scene,
        entry: &mut BrdfEntry,
        gpu: &SharedGpu,
        sampling: Sampling,
        seed: u32,
        gpu_failure: String,
    ) -> Result<Rendered, String> {
        if let Source::File { path, .. } = &entry.source {
            return Err(format!("{path}: a .brdf file needs the GPU: {gpu_failure}"));
        }
        let reflectance = entry.reflectance(gpu)?;
        let brdf = reflectance
            .cpu()
            .ok_or_else(|| "no CPU model for this BRDF".to_string())?;
        let mesh = self.mesh(scene)?;
        let environment = scene
            .environment
            .as_ref()
            .map(|e| e.build())
            .transpose()
            .map_err(|e| e.to_string())?;
        let options = RenderOptions {
            sampling,
            seed,
            ..RenderOptions::default()
        };
        let frame = render_mesh(scene, mesh, brdf, environment.as_ref(), options, &|_| {});
        Ok(Rendered::Frame(
            frame,
            Device::Cpu,
            Some(format!("rendered on the CPU: {gpu_failure}")),
        ))
    }

    /// The CPU mesh of `scene`'s object, built once per object.
    pub fn mesh(&mut self, scene: &Scene) -> Result<&Mesh, String> {
        let mesh_key = format!("{:?}", scene.object);
        if self.mesh.as_ref().is_none_or(|(k, _)| *k != mesh_key) {
            let (mesh, _) = scene.object.build_mesh().map_err(|e| e.to_string())?;
            self.mesh = Some((mesh_key, mesh));
        }
        Ok(&self.mesh.as_ref().expect("built above").1)
    }

    /// The texture of the image with `exposure` (stops) and display `gamma`, made again
    /// after each new frame or change of either.
    pub fn texture(
        &mut self,
        ctx: &egui::Context,
        exposure: f32,
        gamma: f32,
    ) -> &egui::TextureHandle {
        let key = (exposure, gamma);
        if self.texture.as_ref().is_none_or(|(k, _)| *k != key) {
            let image = to_colour_image(&self.frame(), exposure, gamma);
            let handle = ctx.load_texture("lit", image, egui::TextureOptions::LINEAR);
            self.texture = Some((key, handle));
        }
        &self.texture.as_ref().expect("made above").1
    }
}

/// Linear radiance to 8-bit: `(2^exposure · x)^(1/gamma)`, clamped (gamma 2.2 ≈ sRGB).
pub fn to_colour_image(frame: &Frame, exposure: f32, gamma: f32) -> egui::ColorImage {
    let scale = exposure.exp2();
    let inverse_gamma = 1.0 / gamma.max(0.1);
    let encode = |x: f32| {
        let x = if x.is_finite() {
            (x * scale).max(0.0)
        } else {
            0.0
        };
        (x.powf(inverse_gamma).min(1.0) * 255.0 + 0.5) as u8
    };
    let pixels = frame
        .pixels
        .iter()
        .map(|p| egui::Color32::from_rgb(encode(p[0]), encode(p[1]), encode(p[2])))
        .collect();
    egui::ColorImage::new([frame.width as usize, frame.height as usize], pixels)
}
