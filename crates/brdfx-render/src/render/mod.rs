//! The frame loop: set up the triangles, bin them into horizontal bands, and for each band (in
//! parallel) and each sample position (in order) resolve visibility, shade every covered
//! pixel once, and accumulate.
//!
//! Determinism: a pixel's value depends only on its band's work, done start to finish by one
//! thread in a fixed order (triangles by index, samples by number), so the bytes are the same
//! for any number of threads. Sample positions are fixed: the pixel centre for one sample per
//! pixel, else the first points of the R2 low-discrepancy sequence (M. Roberts, 2018), starting
//! at the centre.

use crate::mesh::Mesh;
use crate::obj::ObjReport;
use crate::output::{AuxBuffers, Frame, LitSample, OutputError};
use crate::raster::{VisibilityBuffer, bin_into_bands, setup_triangles};
use crate::scene::{Scene, SceneError};
use crate::shade::{Shader, ShadingMode};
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
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            shading: ShadingMode::Brdf,
            aux: false,
        }
    }
}

/// Why a render failed.
#[derive(Debug)]
pub enum RenderError {
    Scene(SceneError),
    Output(OutputError),
    Io(String, std::io::Error),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Scene(e) => e.fmt(f),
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
    /// What the OBJ loader repaired, when the mesh came from a file.
    pub obj_report: Option<ObjReport>,
}

impl<'s> PreparedScene<'s> {
    /// Validates the scene, builds the mesh and the model.
    pub fn new(scene: &'s Scene) -> Result<Self, RenderError> {
        scene.validate()?;
        let (mesh, obj_report) = scene.object.build_mesh()?;
        let brdf = scene.material.build()?;
        Ok(Self {
            scene,
            mesh,
            brdf,
            obj_report,
        })
    }

    /// Renders one frame; `progress` receives the finished fraction, from any thread.
    pub fn render(&self, options: RenderOptions, progress: &(dyn Fn(f32) + Sync)) -> Frame {
        render_mesh(
            self.scene,
            &self.mesh,
            self.brdf.as_ref(),
            options,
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
/// is assumed valid: see [`Scene::validate`]).
pub fn render_mesh(
    scene: &Scene,
    mesh: &Mesh,
    brdf: &dyn Brdf,
    options: RenderOptions,
    progress: &(dyn Fn(f32) + Sync),
) -> Frame {
    let camera = &scene.camera;
    let (width, height) = (camera.width, camera.height);
    let spp = scene.samples_per_pixel.max(1);
    let shader = Shader::new(mesh, brdf, scene, options);
    let setups = setup_triangles(mesh, camera);
    let lists = bin_into_bands(&setups, height, BAND_HEIGHT);

    let n = width as usize * height as usize;
    let band_len = width as usize * BAND_HEIGHT as usize;
    let mut frame = Frame::black(width, height);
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
    let aux_bands: Vec<Option<AuxBand>> = if options.aux {
        coverage
            .chunks_mut(band_len)
            .zip(first_light.chunks_mut(band_len))
            .map(Some)
            .collect()
    } else {
        (0..lists.len()).map(|_| None).collect()
    };
    let done = AtomicUsize::new(0);
    let offsets: Vec<(f32, f32)> = (0..spp).map(sample_offset).collect();
    let weight = 1.0 / spp as f32;

    frame
        .pixels
        .par_chunks_mut(band_len)
        .zip(aux_bands.into_par_iter())
        .zip(lists.par_iter())
        .enumerate()
        .for_each_init(
            VisibilityBuffer::new,
            |vis, (band, ((pixels, mut aux), list))| {
                let y0 = band as u32 * BAND_HEIGHT;
                let rows = (pixels.len() / width as usize) as u32;
                for (s, &offset) in offsets.iter().enumerate() {
                    vis.reset(width, rows);
                    vis.rasterise(&setups, list, y0, offset);
                    let w = width as usize;
                    for (row, ids) in vis.triangle.chunks_exact(w).enumerate() {
                        let y = (y0 + row as u32) as f32 + offset.1;
                        for (col, &triangle) in ids.iter().enumerate() {
                            if triangle == VisibilityBuffer::NONE {
                                continue;
                            }
                            let x = col as f32 + offset.0;
                            let Some(setup) = &setups[triangle as usize] else {
                                continue;
                            };
                            let (u, v) = setup.barycentrics(x, y);
                            let shaded = shader.shade(triangle, u, v);
                            let k = row * w + col;
                            for (sum, value) in pixels[k].iter_mut().zip(shaded.radiance.to_array())
                            {
                                *sum += value;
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
                if spp > 1 {
                    for p in pixels.iter_mut() {
                        for c in p.iter_mut() {
                            *c *= weight;
                        }
                    }
                }
                let finished = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(finished as f32 / lists.len().max(1) as f32);
            },
        );
    if options.aux {
        frame.aux = Some(AuxBuffers {
            coverage,
            first_light,
        });
    }
    frame
}

#[cfg(test)]
mod tests;
