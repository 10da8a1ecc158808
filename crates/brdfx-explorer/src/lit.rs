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
//!
//! The CPU renderer keeps a frame's time in a budget ([`CPU_BUDGET`]): a frame is rendered a
//! few bands of rows per call ([`brdfx_render::render_rows`], bit for bit the whole frame's
//! rows), the number of rows picked from the time the last ones took, and until the first
//! frame is whole the view shows a preview at a fraction of the resolution (cheap enough for
//! the budget) with the finished rows over it. So a page without WebGPU, single-threaded,
//! stays responsive while a large view renders, and a drag shows the preview at once.

use crate::display::DisplayEncoding;
use crate::entry::{BrdfEntry, Source};
use crate::gpu::SharedGpu;
use crate::platform::{self, Job};
use brdfx_gpu::renderer::RenderMaterial;
use brdfx_gpu::{GpuContext, RenderCache, render_gpu_cached_async};
use brdfx_render::{
    EnvironmentMap, Frame, Mesh, RenderOptions, Sampling, Scene, render_mesh, render_rows,
};
use std::sync::Arc;
use web_time::{Duration, Instant};

/// Frames accumulated at most (then the image is left as it is).
pub const MAX_FRAMES: u32 = 256;

/// The CPU renderer's time per UI frame (a whole frame that takes longer is spread over
/// several): a lit view stays near 10 frames a second with its other work.
pub const CPU_BUDGET: Duration = Duration::from_millis(40);

/// The preview's side is the image's over a power of two at most this (1/8: 1/64 of the
/// pixels).
const PREVIEW_MAX_DIVISOR: u32 = 8;

/// Which renderer the lit views use: `Auto` is the GPU renderer on a hardware GPU and the CPU
/// renderer otherwise (no GPU, with a notice; or, natively, a software GPU such as Mesa's
/// lavapipe, where the CPU renderer is the faster: a 640² sphere 0.06 s against 0.53 s
/// through lavapipe, `brdfx render`, measured once on this project's 2-core VM, and keeps to
/// its budget; in a page, see [`platform::CPU_RENDERER_THREADED`]); `Gpu` the GPU renderer on any GPU (a software one too; the CPU renderer, with a
/// notice, where there is none); `Cpu` always brdfx's own CPU renderer. A `.brdf` file takes
/// the GPU whatever the choice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LitRenderer {
    #[default]
    Auto,
    Gpu,
    Cpu,
}

impl LitRenderer {
    pub const ALL: [LitRenderer; 3] = [LitRenderer::Auto, LitRenderer::Gpu, LitRenderer::Cpu];

    /// The name a workspace and the control use.
    pub fn name(self) -> &'static str {
        match self {
            LitRenderer::Auto => "auto",
            LitRenderer::Gpu => "gpu",
            LitRenderer::Cpu => "cpu",
        }
    }

    /// The renderer of a name, if it is one.
    pub fn parse(name: &str) -> Option<LitRenderer> {
        LitRenderer::ALL.into_iter().find(|r| r.name() == name)
    }
}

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
    /// A CPU frame rendered a few rows per call.
    cpu_frame: Option<CpuFrame>,
    /// The CPU renderer's time per call (the views set [`CPU_BUDGET`]); `None` renders a
    /// whole frame in one call (headless screenshots).
    pub cpu_budget: Option<Duration>,
    /// Which renderer draws the image.
    pub renderer: LitRenderer,
    /// Why the CPU renderer draws it though a GPU is there (the status line says so).
    cpu_chosen: Option<&'static str>,
    /// The CPU renderer's last measured cost, seconds per pixel (what picks the rows per
    /// call and the preview's size).
    cpu_seconds_per_pixel: Option<f64>,
    /// The CPU renderer's environment map, built once per environment.
    cpu_environment: Option<(String, Option<EnvironmentMap>)>,
    /// The display encoding of the last exposure and gamma shown.
    encoding: Option<((f32, f32), DisplayEncoding)>,
    /// The image's texture, its pixels replaced for each new image.
    texture: Option<egui::TextureHandle>,
    /// Whether `texture` shows the image as it is now, with `encoding`.
    texture_current: bool,
}

/// A frame of the CPU renderer under way: its rows from the top so far and, before the first
/// frame is whole, a preview at lower resolution.
struct CpuFrame {
    seed: u32,
    /// The finished rows' pixels, `width` per row.
    rows: Vec<[f32; 3]>,
    rows_done: u32,
    preview: Option<Frame>,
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
    /// The image averaged so far, linear radiance; before the first frame is whole, the CPU
    /// renderer's finished rows over its preview (black where neither is).
    pub fn frame(&self) -> Frame {
        if self.frames == 0 {
            let mut frame = Frame::black(self.width, self.height);
            if let Some(cpu) = &self.cpu_frame {
                cpu.show(&mut frame);
            }
            return frame;
        }
        Frame::averaged(self.width, self.height, &self.sums, self.frames)
    }

    /// Whether there is an image to show: a whole frame, or the CPU renderer's first under
    /// way.
    pub fn has_image(&self) -> bool {
        self.frames > 0 || self.cpu_frame.is_some()
    }

    /// What the view says under the image: the frames and where they were rendered, or how
    /// far the CPU's first frame is.
    pub fn status(&self) -> String {
        match (&self.cpu_frame, self.frames) {
            (Some(cpu), 0) => format!(
                "CPU: first frame {} % (a preview meanwhile)",
                100 * cpu.rows_done / self.height.max(1)
            ),
            (_, frames) => {
                let device = match (self.device, self.cpu_chosen) {
                    (Some(Device::Gpu), _) => "GPU".to_string(),
                    (_, Some(why)) => format!("CPU ({why})"),
                    (_, None) => "CPU".to_string(),
                };
                format!("{frames} frame(s), {device}")
            }
        }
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
            self.cpu_frame = None;
            self.texture_current = false;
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
        self.texture_current = false;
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
        let needs_gpu = matches!(entry.source, Source::File { .. });
        self.cpu_chosen = None;
        if self.renderer == LitRenderer::Cpu && !needs_gpu {
            self.cpu_chosen = Some("chosen");
            return self.render_cpu(scene, entry, gpu, sampling, seed, None);
        }
        let ctx = match gpu.context() {
            Ok(ctx) => ctx,
            Err(_) if gpu.starting() => return Ok(Rendered::Pending),
            Err(e) => return self.render_cpu(scene, entry, gpu, sampling, seed, Some(e)),
        };
        let cpu_faster = ctx.is_software() && platform::CPU_RENDERER_THREADED;
        if self.renderer == LitRenderer::Auto && cpu_faster && !needs_gpu {
            self.cpu_chosen = Some("faster than this software GPU");
            return self.render_cpu(scene, entry, gpu, sampling, seed, None);
        }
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
            Err(failure) => self.render_cpu(scene, entry, gpu, sampling, done.seed, Some(failure)),
        }
    }

    /// A frame from the CPU renderer, chosen (`gpu_failure` `None`) or where the GPU could
    /// not draw it (`gpu_failure` says why, in the notice), or nothing yet: a call renders the rows [`CPU_BUDGET`] allows
    /// (and first a preview), and the frame is there once its last row is. A `.brdf` file has
    /// no CPU model.
    fn render_cpu(
        &mut self,
        scene: &Scene,
        entry: &mut BrdfEntry,
        gpu: &SharedGpu,
        sampling: Sampling,
        seed: u32,
        gpu_failure: Option<String>,
    ) -> Result<Rendered, String> {
        if let Source::File { path, .. } = &entry.source {
            let why = gpu_failure.unwrap_or_default();
            return Err(format!("{path}: a .brdf file needs the GPU: {why}"));
        }
        let reflectance = entry.reflectance(gpu)?;
        let brdf = reflectance
            .cpu()
            .ok_or_else(|| "no CPU model for this BRDF".to_string())?;
        let environment_key = format!("{:?}", scene.environment);
        if self
            .cpu_environment
            .as_ref()
            .is_none_or(|(k, _)| *k != environment_key)
        {
            let built = scene
                .environment
                .as_ref()
                .map(|e| e.build())
                .transpose()
                .map_err(|e| e.to_string())?;
            self.cpu_environment = Some((environment_key, built));
        }
        self.mesh(scene)?;
        let environment = &self.cpu_environment.as_ref().expect("built above").1;
        let mesh = &self.mesh.as_ref().expect("built above").1;
        let options = RenderOptions {
            sampling,
            seed,
            ..RenderOptions::default()
        };
        let first_frame = self.frames == 0 && self.cpu_budget.is_some();
        let cost = self.cpu_seconds_per_pixel;
        let started = Instant::now();
        let mut pixels_rendered = 0u64;
        if self.cpu_frame.as_ref().is_none_or(|cpu| cpu.seed != seed) {
            let preview = first_frame
                .then(|| preview_scene(scene, cost))
                .flatten()
                .map(|small| {
                    pixels_rendered += u64::from(small.camera.width * small.camera.height);
                    render_mesh(&small, mesh, brdf, environment.as_ref(), options, &|_| {})
                });
            self.cpu_frame = Some(CpuFrame {
                seed,
                rows: Vec::new(),
                rows_done: 0,
                preview,
            });
        }
        let cpu = self.cpu_frame.as_mut().expect("made above");
        let spent = started.elapsed().as_secs_f64();
        let rows = match self.cpu_budget {
            Some(budget) => {
                let left = (budget.as_secs_f64() - spent).max(0.0);
                rows_within(left, cost, scene.camera.width)
            }
            None => scene.camera.height,
        };
        let first_row = cpu.rows_done;
        let part = render_rows(
            scene,
            mesh,
            brdf,
            environment.as_ref(),
            options,
            first_row..first_row + rows,
        );
        pixels_rendered += part.pixels.len() as u64;
        cpu.rows_done += part.height;
        cpu.rows.extend(part.pixels);
        let seconds = started.elapsed().as_secs_f64();
        if pixels_rendered > 0 {
            self.cpu_seconds_per_pixel = Some(seconds / pixels_rendered as f64);
        }
        self.texture_current = false;
        if cpu.rows_done < scene.camera.height {
            return Ok(Rendered::Pending);
        }
        let cpu = self.cpu_frame.take().expect("finished above");
        let frame = Frame {
            width: scene.camera.width,
            height: scene.camera.height,
            pixels: cpu.rows,
            aux: None,
        };
        Ok(Rendered::Frame(
            frame,
            Device::Cpu,
            gpu_failure.map(|why| format!("rendered on the CPU: {why}")),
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

    /// The texture of the image with `exposure` (stops) and display `gamma`, its pixels made
    /// again after each new frame or change of either (the encoding's tables only after a
    /// change of either).
    pub fn texture(
        &mut self,
        ctx: &egui::Context,
        exposure: f32,
        gamma: f32,
    ) -> &egui::TextureHandle {
        let key = (exposure, gamma);
        if self.encoding.as_ref().is_none_or(|(k, _)| *k != key) {
            self.encoding = Some((key, DisplayEncoding::new(exposure, gamma)));
            self.texture_current = false;
        }
        if !self.texture_current || self.texture.is_none() {
            let encoding = &self.encoding.as_ref().expect("made above").1;
            let image = encoding.image(&self.frame());
            let options = egui::TextureOptions::LINEAR;
            match &mut self.texture {
                Some(handle) => handle.set(image, options),
                None => self.texture = Some(ctx.load_texture("lit", image, options)),
            }
            self.texture_current = true;
        }
        self.texture.as_ref().expect("made above")
    }
}

impl CpuFrame {
    /// Draws the finished rows into `frame` (the image's size) and the preview, scaled to
    /// it by nearest pixel, under the rest.
    fn show(&self, frame: &mut Frame) {
        let (width, height) = (frame.width as usize, frame.height as usize);
        let done = self.rows.len().min(frame.pixels.len());
        frame.pixels[..done].copy_from_slice(&self.rows[..done]);
        let Some(preview) = &self.preview else {
            return;
        };
        let (pw, ph) = (preview.width as usize, preview.height as usize);
        for (k, pixel) in frame.pixels.iter_mut().enumerate().skip(done) {
            let (x, y) = (k % width, k / width);
            *pixel = preview.pixels[(y * ph / height) * pw + x * pw / width];
        }
    }
}

/// The scene at a preview's resolution: the image's over the smallest power of two (up to
/// [`PREVIEW_MAX_DIVISOR`]) whose pixels the CPU renders in half the budget at `cost`
/// seconds a pixel (1/4 of the side before any cost is known); `None` where the whole image
/// fits in the budget or is too small to need one (under 64 pixels a side).
fn preview_scene(scene: &Scene, cost: Option<f64>) -> Option<Scene> {
    let (width, height) = (scene.camera.width, scene.camera.height);
    if width.min(height) < 64 {
        return None;
    }
    let pixels = f64::from(width) * f64::from(height);
    let budget = CPU_BUDGET.as_secs_f64();
    if cost.is_some_and(|c| c * pixels <= budget) {
        return None;
    }
    let affordable = cost.map_or(pixels / 16.0, |c| 0.5 * budget / c);
    let mut divisor = 2;
    while divisor < PREVIEW_MAX_DIVISOR && pixels / f64::from(divisor * divisor) > affordable {
        divisor *= 2;
    }
    let mut small = scene.clone();
    small.camera.width = width.div_ceil(divisor);
    small.camera.height = height.div_ceil(divisor);
    Some(small)
}

/// The rows of an image `width` wide that the CPU renders in `seconds` at `cost` seconds a
/// pixel: whole bands of [`brdfx_render::render::BAND_HEIGHT`] rows, at least one (one
/// before any cost is known).
fn rows_within(seconds: f64, cost: Option<f64>, width: u32) -> u32 {
    let band = brdfx_render::render::BAND_HEIGHT;
    let Some(cost) = cost.filter(|c| *c > 0.0 && c.is_finite()) else {
        return band;
    };
    let rows = seconds / (cost * f64::from(width.max(1)));
    let bands = (rows / f64::from(band)).floor().clamp(1.0, 1e6) as u32;
    bands * band
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With no time to spare, the CPU renders one band of rows per call: a preview first,
    /// the rows over it, and at the last band the whole frame, bit for bit the frame the CPU
    /// renderer draws in one go.
    #[test]
    fn a_cpu_frame_spread_over_calls_is_the_whole_frame() {
        let gpu = SharedGpu::refusing("no GPU in this test");
        let mut entry = BrdfEntry::open("ggx", [0, 0, 0]).unwrap();
        let scene = crate::views::lit_sphere::sphere_scene(0.0, 0.0, 96);
        let mut image = LitImage {
            cpu_budget: Some(Duration::ZERO),
            renderer: LitRenderer::Cpu,
            ..LitImage::default()
        };
        let band = brdfx_render::render::BAND_HEIGHT;
        let calls = 96 / band;
        for call in 1..=calls {
            image
                .update("k".into(), &scene, &mut entry, &gpu, Sampling::Mis, false)
                .unwrap();
            assert!(image.has_image());
            if call < calls {
                assert_eq!(image.frames, 0, "call {call}");
                assert!(image.waiting);
                let percent = 100 * call * band / 96;
                assert_eq!(
                    image.status(),
                    format!("CPU: first frame {percent} % (a preview meanwhile)")
                );
                // The preview (1/2 or 1/4 of the side) is under the rows not yet rendered.
                let shown = image.frame();
                let below = &shown.pixels[(call * band * 96) as usize..];
                assert!(below.iter().any(|p| p[0] > 0.0), "call {call}: no preview");
            }
        }
        assert_eq!(image.frames, 1);
        assert_eq!(image.device, Some(Device::Cpu));
        assert_eq!(image.status(), "1 frame(s), CPU (chosen)");
        let reflectance = entry.reflectance(&gpu).unwrap();
        let (mesh, _) = scene.object.build_mesh().unwrap();
        let whole = render_mesh(
            &scene,
            &mesh,
            reflectance.cpu().unwrap(),
            None,
            RenderOptions::default(),
            &|_| {},
        );
        let bits =
            |f: &Frame| -> Vec<u32> { f.pixels.iter().flatten().map(|c| c.to_bits()).collect() };
        assert_eq!(bits(&image.frame()), bits(&whole));
        // Without a budget (a headless screenshot) the frame is whole in one call.
        let mut at_once = LitImage::default();
        at_once
            .update("k".into(), &scene, &mut entry, &gpu, Sampling::Mis, false)
            .unwrap();
        assert_eq!(at_once.frames, 1);
        assert_eq!(bits(&at_once.frame()), bits(&image.frame()));
    }

    #[test]
    fn rows_and_previews_follow_the_measured_cost() {
        let band = brdfx_render::render::BAND_HEIGHT;
        assert_eq!(rows_within(0.04, None, 512), band);
        // 1 µs a pixel, 512 wide: 78 rows in 40 ms, four whole bands.
        assert_eq!(rows_within(0.04, Some(1e-6), 512), 4 * band);
        assert_eq!(rows_within(0.0, Some(1e-6), 512), band);
        assert_eq!(rows_within(0.04, Some(f64::NAN), 512), band);
        let scene = crate::views::lit_sphere::sphere_scene(0.0, 0.0, 512);
        let side = |cost| preview_scene(&scene, cost).map(|s| s.camera.width);
        assert_eq!(side(None), Some(128));
        // 20 ms buy 20 000 pixels at 1 µs: 1/4 of the side (16 384) is the first that fits.
        assert_eq!(side(Some(1e-6)), Some(128));
        // 0.3 µs: the whole image takes 79 ms, half the side 20 ms.
        assert_eq!(side(Some(3e-7)), Some(256));
        assert_eq!(side(Some(1e-7)), None, "the whole image in 26 ms");
        assert_eq!(side(Some(1.0)), Some(64), "at most 1/8 of the side");
        let small = crate::views::lit_sphere::sphere_scene(0.0, 0.0, 48);
        assert!(preview_scene(&small, None).is_none());
    }
}
