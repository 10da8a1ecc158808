//! The frame loop: set up the triangles, bin them into horizontal bands, and for each band (in
//! parallel) and each sample position (in order) resolve visibility, shade every covered
//! pixel once, and accumulate.
//!
//! Determinism: a pixel's value depends only on its band's work, done by one thread per pass
//! in a fixed order (triangles by index, samples by number), and on random numbers keyed by
//! the pixel's index and the sample's number, so the bytes are the same for any number of
//! threads. Sample positions are fixed: the pixel centre for one sample per
//! pixel, else the first points of the R2 low-discrepancy sequence (M. Roberts, 2018), starting
//! at the centre.

use crate::environment::{EnvironmentFileError, EnvironmentMap};
use crate::ibl::Sampling;
use crate::mesh::Mesh;
use crate::obj::ObjReport;
use crate::output::{AuxBuffers, Frame, LitSample, OutputError};
use crate::raster::{VisibilityBuffer, bin_into_bands, setup_triangles};
use crate::scene::{Scene, SceneError};
use crate::shade::{Hit, HitScratch, Shaded, Shader, ShadingMode};
use brdfx_core::Brdf;
use rayon::prelude::*;
use std::fmt;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Rows per band, the unit of parallel work.
pub const BAND_HEIGHT: u32 = 16;

/// How to render, beyond what the scene says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderOptions {
    pub shading: ShadingMode,
    /// Fill [`Frame::aux`] (coverage and the first light's cosines).
    pub aux: bool,
    /// How the environment light is sampled (ignored without one).
    pub sampling: Sampling,
    /// The seed of every random number (see [`brdfx_core::sampling::random`]).
    pub seed: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            shading: ShadingMode::Brdf,
            aux: false,
            sampling: Sampling::Mis,
            seed: 0,
        }
    }
}

/// Why a render failed.
#[derive(Debug)]
pub enum RenderError {
    Scene(SceneError),
    Environment(EnvironmentFileError),
    Output(OutputError),
    Io(String, std::io::Error),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Scene(e) => e.fmt(f),
            RenderError::Environment(e) => e.fmt(f),
            RenderError::Output(e) => e.fmt(f),
            RenderError::Io(what, e) => write!(f, "{what}: {e}"),
        }
    }
}

impl std::error::Error for RenderError {}

impl From<SceneError> for RenderError {
    fn from(e: SceneError) -> Self {
        RenderError::Scene(e)
    }
}

impl From<OutputError> for RenderError {
    fn from(e: OutputError) -> Self {
        RenderError::Output(e)
    }
}

/// The sample offset within a pixel, `[0, 1)²`, of sample `index` (0 is the centre).
pub fn sample_offset(index: u32) -> (f32, f32) {
    // R2: the plastic number's reciprocal powers.
    const A1: f64 = 0.754_877_666_246_692_8;
    const A2: f64 = 0.569_840_290_998_053_2;
    let i = f64::from(index);
    ((0.5 + A1 * i).fract() as f32, (0.5 + A2 * i).fract() as f32)
}

/// One band's slices of the coverage and first-light buffers.
type AuxBand<'a> = (&'a mut [f32], &'a mut [Option<LitSample>]);

/// A scene with its mesh built and its model instantiated, ready to render many times.
pub struct PreparedScene<'s> {
    pub scene: &'s Scene,
    pub mesh: Mesh,
    pub brdf: Box<dyn Brdf>,
    /// The scene's environment light, read or baked.
    pub environment: Option<EnvironmentMap>,
    /// What the OBJ loader repaired, when the mesh came from a file.
    pub obj_report: Option<ObjReport>,
}

impl<'s> PreparedScene<'s> {
    /// Validates the scene, builds the mesh, the model and the environment.
    pub fn new(scene: &'s Scene) -> Result<Self, RenderError> {
        scene.validate()?;
        let (mesh, obj_report) = scene.object.build_mesh()?;
        let brdf = scene.material.build()?;
        let environment = scene
            .environment
            .as_ref()
            .map(|e| e.build())
            .transpose()
            .map_err(RenderError::Environment)?;
        Ok(Self {
            scene,
            mesh,
            brdf,
            environment,
            obj_report,
        })
    }

    /// Renders one frame; `progress` receives the finished fraction, from any thread.
    pub fn render(&self, options: RenderOptions, progress: &(dyn Fn(f32) + Sync)) -> Frame {
        self.render_progressive(options, &[], &mut |_, _| {}, progress)
    }

    /// Renders one frame, handing the frame so far to `on_frame` at each sample count of
    /// `checkpoints` (see [`render_progressive`]).
    pub fn render_progressive(
        &self,
        options: RenderOptions,
        checkpoints: &[u32],
        on_frame: &mut dyn FnMut(u32, &Frame),
        progress: &(dyn Fn(f32) + Sync),
    ) -> Frame {
        render_progressive(
            self.scene,
            &self.mesh,
            self.brdf.as_ref(),
            self.environment.as_ref(),
            options,
            checkpoints,
            on_frame,
            progress,
        )
    }
}

/// Renders `scene` with the default options.
pub fn render(scene: &Scene, progress: &(dyn Fn(f32) + Sync)) -> Result<Frame, RenderError> {
    render_with(scene, RenderOptions::default(), progress)
}

/// Renders `scene` with `options`.
pub fn render_with(
    scene: &Scene,
    options: RenderOptions,
    progress: &(dyn Fn(f32) + Sync),
) -> Result<Frame, RenderError> {
    Ok(PreparedScene::new(scene)?.render(options, progress))
}

/// Renders a prepared mesh and model with the scene's camera, lights and sampling (the scene
/// is assumed valid: see [`Scene::validate`]); `environment` is the scene's environment, built.
pub fn render_mesh(
    scene: &Scene,
    mesh: &Mesh,
    brdf: &dyn Brdf,
    environment: Option<&EnvironmentMap>,
    options: RenderOptions,
    progress: &(dyn Fn(f32) + Sync),
) -> Frame {
    render_progressive(
        scene,
        mesh,
        brdf,
        environment,
        options,
        &[],
        &mut |_, _| {},
        progress,
    )
}

/// The sample counts at which a render of `spp` samples stops to report or hand over a
/// frame: every checkpoint below `spp`, steps of at most `spp / 64` (for the progress bar),
/// and `spp` itself.
fn pass_ends(spp: u32, checkpoints: &[u32]) -> Vec<u32> {
    let step = spp.div_ceil(64).max(1);
    let mut ends: Vec<u32> = (1..=spp / step)
        .map(|k| k * step)
        .chain(checkpoints.iter().copied().filter(|&c| c >= 1 && c < spp))
        .chain([spp])
        .collect();
    ends.sort_unstable();
    ends.dedup();
    ends
}

/// Renders progressively: every pixel accumulates its samples in order (in `f64`), the bands
/// of rows in parallel, and at each sample count of `checkpoints` (ascending) the frame
/// averaged so far is handed to `on_frame`. A pixel's samples use the random numbers of its own index and
/// sample number, so the result does not depend on the number of threads. Returns the frame
/// of all the scene's samples. Checkpoints beyond the scene's samples per pixel are ignored.
#[allow(clippy::too_many_arguments)]
pub fn render_progressive(
    scene: &Scene,
    mesh: &Mesh,
    brdf: &dyn Brdf,
    environment: Option<&EnvironmentMap>,
    options: RenderOptions,
    checkpoints: &[u32],
    on_frame: &mut dyn FnMut(u32, &Frame),
    progress: &(dyn Fn(f32) + Sync),
) -> Frame {
    let rows = 0..scene.camera.height;
    let work = FrameWork::new(scene, mesh, brdf, environment, options, rows);
    work.render(checkpoints, on_frame, progress)
}

/// Renders the rows `rows` of the frame only (`rows.start` rounded down to a whole band of
/// [`BAND_HEIGHT`] rows, `rows.end` clamped to the image): a frame `width` wide and as high
/// as the rows rendered, whose pixels are bit for bit those rows of the whole frame (a
/// pixel's samples depend only on its own index), so a viewer can spread one frame over
/// several calls, each within a time budget. `Frame::aux` is not filled.
pub fn render_rows(
    scene: &Scene,
    mesh: &Mesh,
    brdf: &dyn Brdf,
    environment: Option<&EnvironmentMap>,
    options: RenderOptions,
    rows: std::ops::Range<u32>,
) -> Frame {
    let options = RenderOptions {
        aux: false,
        ..options
    };
    let work = FrameWork::new(scene, mesh, brdf, environment, options, rows);
    work.render(&[], &mut |_, _| {}, &|_| {})
}

/// What a render of some bands of rows needs, set up once.
struct FrameWork<'a> {
    scene: &'a Scene,
    options: RenderOptions,
    shader: Shader<'a>,
    setups: Vec<Option<crate::raster::RasterTriangle>>,
    /// Each band's triangles, every band of the image.
    lists: Vec<Vec<u32>>,
    rays: crate::camera::RayGenerator,
    background: Option<&'a EnvironmentMap>,
    /// The bands rendered, and the first and one-past-last row they cover.
    bands: std::ops::Range<usize>,
    first_row: u32,
    end_row: u32,
}

impl<'a> FrameWork<'a> {
    fn new(
        scene: &'a Scene,
        mesh: &'a Mesh,
        brdf: &'a dyn Brdf,
        environment: Option<&'a EnvironmentMap>,
        options: RenderOptions,
        rows: std::ops::Range<u32>,
    ) -> Self {
        let camera = &scene.camera;
        let setups = setup_triangles(mesh, camera);
        let lists = bin_into_bands(&setups, camera.height, BAND_HEIGHT);
        let end_row = rows.end.min(camera.height);
        let first_band = (rows.start / BAND_HEIGHT) as usize;
        let end_band = (end_row.div_ceil(BAND_HEIGHT) as usize).max(first_band);
        Self {
            scene,
            options,
            shader: Shader::new(mesh, brdf, environment, scene, options),
            setups,
            lists,
            rays: camera.ray_generator(),
            background: environment.filter(|_| options.shading == ShadingMode::Brdf),
            bands: first_band..end_band,
            first_row: (first_band as u32 * BAND_HEIGHT).min(end_row),
            end_row,
        }
    }

    fn render(
        &self,
        checkpoints: &[u32],
        on_frame: &mut dyn FnMut(u32, &Frame),
        progress: &(dyn Fn(f32) + Sync),
    ) -> Frame {
        let (options, setups, rays) = (self.options, &self.setups, &self.rays);
        let (shader, background) = (&self.shader, self.background);
        let width = self.scene.camera.width;
        let height = self.end_row - self.first_row;
        let spp = self.scene.samples_per_pixel.max(1);
        let lists = &self.lists[self.bands.clone()];
        let first_band = self.bands.start;

        let n = width as usize * height as usize;
        let band_len = width as usize * BAND_HEIGHT as usize;
        let mut sums = vec![[0.0f64; 3]; n];
        let mut coverage = if options.aux {
            vec![0.0; n]
        } else {
            Vec::new()
        };
        let mut first_light: Vec<Option<LitSample>> = if options.aux {
            vec![None; n]
        } else {
            Vec::new()
        };
        let offsets: Vec<(f32, f32)> = (0..spp).map(sample_offset).collect();
        let weight = 1.0 / spp as f32;
        let mut start = 0u32;
        for end in pass_ends(spp, checkpoints) {
            let done = AtomicUsize::new(0);
            let aux_bands: Vec<Option<AuxBand>> = if options.aux {
                coverage
                    .chunks_mut(band_len)
                    .zip(first_light.chunks_mut(band_len))
                    .map(Some)
                    .collect()
            } else {
                (0..lists.len()).map(|_| None).collect()
            };
            sums.par_chunks_mut(band_len)
                .zip(aux_bands.into_par_iter())
                .zip(lists.par_iter())
                .enumerate()
                .for_each_init(
                    || (VisibilityBuffer::new(), RowShading::default()),
                    |(vis, shading), (band, ((pixels, mut aux), list))| {
                        let y0 = (first_band + band) as u32 * BAND_HEIGHT;
                        let w = width as usize;
                        let rows = (pixels.len() / w) as u32;
                        let RowShading {
                            hits,
                            scratch,
                            shaded,
                        } = shading;
                        for s in start..end {
                            let offset = offsets[s as usize];
                            vis.reset(width, rows);
                            vis.rasterise(setups, list, y0, offset);
                            for (row, ids) in vis.triangle.chunks_exact(w).enumerate() {
                                let y = (y0 + row as u32) as f32 + offset.1;
                                hits.clear();
                                for (col, &triangle) in ids.iter().enumerate() {
                                    let k = row * w + col;
                                    let x = col as f32 + offset.0;
                                    let setup = (triangle != VisibilityBuffer::NONE)
                                        .then(|| setups[triangle as usize].as_ref())
                                        .flatten();
                                    let Some(setup) = setup else {
                                        if let Some(env) = background {
                                            let seen = env.radiance(rays.ray(x, y).direction);
                                            for (sum, c) in
                                                pixels[k].iter_mut().zip(seen.to_array())
                                            {
                                                *sum += f64::from(c);
                                            }
                                        }
                                        continue;
                                    };
                                    let (u, v) = setup.barycentrics(x, y);
                                    let pixel = (y0 as usize * w + k) as u32;
                                    hits.push(Hit {
                                        triangle,
                                        u,
                                        v,
                                        pixel,
                                        sample: s,
                                    });
                                }
                                // The row's hits shaded together: their BRDF samples drawn
                                // over columns.
                                shader.shade_hits(hits, scratch, shaded);
                                for (hit, shaded) in hits.iter().zip(shaded.iter()) {
                                    let k = hit.pixel as usize - y0 as usize * w;
                                    for (sum, c) in
                                        pixels[k].iter_mut().zip(shaded.radiance.to_array())
                                    {
                                        *sum += f64::from(c);
                                    }
                                    if let Some((coverage, first)) = aux.as_mut() {
                                        coverage[k] += weight;
                                        if s == 0 {
                                            first[k] = shaded.first_light;
                                        }
                                    }
                                }
                            }
                        }
                        let finished = done.fetch_add(1, Ordering::Relaxed) + 1;
                        let fraction = finished as f32 / lists.len().max(1) as f32;
                        progress((start as f32 + fraction * (end - start) as f32) / spp as f32);
                    },
                );
            if end < spp && checkpoints.contains(&end) {
                on_frame(end, &Frame::averaged(width, height, &sums, end));
            }
            start = end;
        }
        let mut frame = Frame::averaged(width, height, &sums, spp);
        if checkpoints.contains(&spp) {
            on_frame(spp, &frame);
        }
        if options.aux {
            frame.aux = Some(AuxBuffers {
                coverage,
                first_light,
            });
        }
        frame
    }
}

/// What a rayon task of the frame loop reuses from row to row: a row's hits, the scratch of
/// their shading and its results.
#[derive(Default)]
struct RowShading {
    hits: Vec<Hit>,
    scratch: HitScratch,
    shaded: Vec<Shaded>,
}

#[cfg(test)]
mod tests;

#[cfg(test)]
mod environment_tests;
