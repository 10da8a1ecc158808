//! The GPU renderer's environment light: what `shaders/environment.wgsl` reads (the map's
//! texels, its sampling distribution and a small uniform block), and the background the camera
//! sees where no triangle covers a pixel.
//!
//! The map is the CPU renderer's own [`EnvironmentMap`] (same texels, rotation and
//! distribution), and the shader draws its random numbers with the core's PCG pairs
//! ([`crate::sampling`]) under the same `(seed, pixel, sample, dimension)` keys as
//! `brdfx_render::shade`, so light sampling follows the CPU's sequence; the BRDF strategy runs
//! the model's own sampling plan ([`crate::brdf_sampling`], binding 9, its tables behind the
//! map's in the distribution table), so BRDF sampling follows it too (a `.brdf` file, which
//! has no plan, is sampled cosine-weighted on both). The background is looked up on the host,
//! exactly as the CPU renderer does it, after the pass is read back.

use crate::brdf_sampling::SamplingBlock;
use crate::context::GpuContext;
use crate::error::Result;
use crate::sampling::distribution_table;
use brdfx_core::glam::Vec3;
use brdfx_core::sampling::plan::SamplingPlan;
use brdfx_render::{EnvironmentMap, RayGenerator, Sampling};

/// Shading options the GPU renderer takes beside the scene (the CPU's `RenderOptions` subset).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GpuRenderOptions {
    /// How the environment light is sampled (ignored without one).
    pub sampling: Sampling,
    /// The seed of every random number.
    pub seed: u32,
}

impl Default for GpuRenderOptions {
    fn default() -> Self {
        Self {
            sampling: Sampling::Mis,
            seed: 0,
        }
    }
}

/// The buffers of the environment bindings (texels at 6, distribution at 7, uniform at 8, the
/// material's sampling plan at 9) and what the per-pass uniform needs.
pub(crate) struct EnvironmentBuffers {
    pub texels: wgpu::Buffer,
    pub distribution: wgpu::Buffer,
    pub uniform: wgpu::Buffer,
    pub brdf_sampling: wgpu::Buffer,
    size: (u32, u32),
    /// Whether there is a map (without one, the environment is off in every pass).
    present: bool,
    shadows: bool,
    turn: (f32, f32),
}

/// Bytes of the `Environment` uniform block.
const UNIFORM_BYTES: u64 = 64;

impl EnvironmentBuffers {
    /// Uploads `map` (or one black placeholder texel when the scene has none) and the
    /// material's sampling `plan`.
    pub fn new(
        ctx: &GpuContext,
        map: Option<&EnvironmentMap>,
        plan: &SamplingPlan<'_>,
        shadows: bool,
    ) -> Result<Self> {
        let storage = wgpu::BufferUsages::STORAGE;
        let (texels, mut table, size) = match map {
            Some(map) => {
                let (w, h) = map.size();
                let texels: Vec<f32> = map
                    .texels()
                    .iter()
                    .flat_map(|c| [c.x, c.y, c.z, 0.0])
                    .collect();
                let table = distribution_table(map.distribution());
                (texels, table, (w as u32, h as u32))
            }
            None => (vec![0.0; 4], vec![0.0, 1.0], (0, 0)),
        };
        let sampling = SamplingBlock::new(plan, table.len() as u32);
        table.extend_from_slice(&sampling.tables);
        let texel_bytes: &[u8] = bytemuck::cast_slice(&texels);
        let table_bytes: &[u8] = bytemuck::cast_slice(&table);
        ctx.check_buffer("environment map", texel_bytes.len() as u64, storage)?;
        ctx.check_buffer(
            "environment distribution",
            table_bytes.len() as u64,
            storage,
        )?;
        let turn = map.map_or((0.0, 1.0), |m| m.rotation().sin_cos());
        Ok(Self {
            texels: ctx.buffer_init("environment map", texel_bytes, storage)?,
            distribution: ctx.buffer_init("environment distribution", table_bytes, storage)?,
            uniform: ctx.buffer(
                "environment uniform",
                UNIFORM_BYTES,
                wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            )?,
            brdf_sampling: ctx.buffer_init(
                "brdf sampling plan",
                sampling.bytes(),
                wgpu::BufferUsages::UNIFORM,
            )?,
            size,
            present: map.is_some(),
            shadows,
            turn,
        })
    }

    /// The uniform of one pass: sample `sample` of the tile at `(x0, y0)` of an image `width`
    /// pixels wide, sampled and seeded as `options` say; `active` false turns the environment
    /// off (every light pass after the first, so that it is added once).
    pub fn write_pass(
        &self,
        ctx: &GpuContext,
        options: GpuRenderOptions,
        active: bool,
        sample: u32,
        tile: (u32, u32),
        width: u32,
    ) {
        let strategy = match options.sampling {
            _ if !(active && self.present) => 0,
            Sampling::Brdf => 1,
            Sampling::Light => 2,
            Sampling::Mis => 3,
        };
        let mut bytes = Vec::with_capacity(UNIFORM_BYTES as usize);
        for word in [self.size.0, self.size.1, strategy, u32::from(self.shadows)] {
            bytes.extend_from_slice(&word.to_le_bytes());
        }
        for x in [self.turn.0, self.turn.1, 0.0, 0.0] {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
        for word in [sample, tile.0, tile.1, width, options.seed, 0, 0, 0] {
            bytes.extend_from_slice(&word.to_le_bytes());
        }
        ctx.queue.write_buffer(&self.uniform, 0, &bytes);
    }
}

/// The radiance the camera sees at image position `(x, y)` (pixels, sample offset included)
/// where no triangle covers it: the environment along the camera ray, as the CPU renders it.
pub(crate) fn background(map: &EnvironmentMap, rays: &RayGenerator, x: f32, y: f32) -> Vec3 {
    map.radiance(rays.ray(x, y).direction)
}
