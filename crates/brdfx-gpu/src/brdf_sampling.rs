//! A model's importance sampler on the GPU: the core's [`SamplingPlan`] packed into the
//! uniform block `shaders/brdf_sampling.wgsl` reads ([`SamplingBlock`]), with the tables of a
//! tabulated strategy flattened for `sampling.wgsl`'s distribution table. The shader executes
//! the plan as `SamplingPlan::sample` and `::pdf` do, so for the same random numbers the GPU
//! renderer draws the directions the CPU renderer draws (to float rounding; tested below for
//! every model).

use crate::sampling::distribution_table;
use brdfx_core::sampling::half_vector::HalfVectorDensity;
use brdfx_core::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use std::f32::consts::PI;

/// `shaders/brdf_sampling.wgsl`: `brdf_sample(v, u)` and `brdf_pdf(v, l)`. Needs the library
/// prelude, `sampling.wgsl` and a module-scope `brdf_sampling: BrdfSampling`.
pub const BRDF_SAMPLING_WGSL: &str = include_str!("../shaders/brdf_sampling.wgsl");

/// Bytes of the `BrdfSampling` uniform block (eight `vec4`s).
pub const BLOCK_BYTES: usize = 128;

/// The GPU form of a sampling plan: the uniform block and the floats of its tables.
#[derive(Clone, Debug, PartialEq)]
pub struct SamplingBlock {
    /// The `BrdfSampling` block, 32 words (`u32` fields as their bits).
    pub words: [u32; 32],
    /// The tables of a tabulated strategy in `sampling.wgsl`'s layout, one after another
    /// (empty for the other strategies); the block expects them at the offset given to
    /// [`SamplingBlock::new`].
    pub tables: Vec<f32>,
}

impl SamplingBlock {
    /// Packs `plan`, its tables to live at float offset `table_offset` of the distribution table.
    pub fn new(plan: &SamplingPlan<'_>, table_offset: u32) -> Self {
        let mut kind = [0u32; 4];
        let mut albedo = [plan.diffuse_albedo, plan.specular_albedo, 0.0, 0.0];
        let mut shape = [0.0f32; 4];
        let mut power = [0.0f32; 4];
        let mut pieces = [[0.0f32; 4]; 2];
        let mut join = [0.0f32; 4];
        let mut table = [0u32; 4];
        let mut tables = Vec::new();
        (kind[2], albedo[2]) = match plan.view_factor {
            ViewFactor::One => (0, 0.0),
            ViewFactor::Schlick { f0 } => (1, f0),
            ViewFactor::Dielectric { ior } => (2, ior),
            ViewFactor::MirrorLobe { n } => (3, n),
        };
        kind[0] = match plan.strategy {
            SpecularStrategy::Diffuse => 0,
            SpecularStrategy::HalfVector(density) => {
                let n;
                (kind[1], n) = match density {
                    HalfVectorDensity::Power { n } => (0, n),
                    HalfVectorDensity::CosinePower(s) => {
                        let member = |a: u32| (a.trailing_zeros() - 1) as f32;
                        let [near, far] = s.pieces();
                        power = [
                            member(near.member().exponent()),
                            member(far.member().exponent()),
                            s.near_probability(),
                            s.integral_x(),
                        ];
                        for (slot, piece) in pieces.iter_mut().zip([near, far]) {
                            let ((x0, x1), (t0, q)) = (piece.bounds(), piece.inversion());
                            *slot = [x0, x1, t0, q];
                        }
                        join[0] = s.x_merge();
                        (1, s.n())
                    }
                    HalfVectorDensity::Schlick { n } => (2, n),
                    HalfVectorDensity::Rayleigh { n } => {
                        shape[2] = -(-n * PI * PI / 8.0).exp_m1();
                        (3, n)
                    }
                };
                shape[0] = n;
                1
            }
            SpecularStrategy::GgxVisible { alpha } => {
                shape[0] = alpha;
                2
            }
            SpecularStrategy::Beckmann { alpha_x, alpha_y } => {
                shape[..2].copy_from_slice(&[alpha_x, alpha_y]);
                3
            }
            SpecularStrategy::AshikhminShirley { nu, nv } => {
                shape[..2].copy_from_slice(&[nu, nv]);
                4
            }
            SpecularStrategy::MirrorLobe { n } => {
                shape[0] = n;
                5
            }
            SpecularStrategy::Tabulated(sampler) => {
                let r = sampler.resolution();
                table = [
                    table_offset,
                    r.view_bins as u32,
                    r.theta_cells as u32,
                    r.phi_cells as u32,
                ];
                for t in sampler.tables() {
                    tables.extend(distribution_table(t));
                }
                6
            }
        };
        let floats = |v: [f32; 4]| v.map(f32::to_bits);
        let rows = [
            kind,
            floats(albedo),
            floats(shape),
            floats(power),
            floats(pieces[0]),
            floats(pieces[1]),
            floats(join),
            table,
        ];
        let mut words = [0u32; 32];
        for (chunk, row) in words.chunks_mut(4).zip(rows) {
            chunk.copy_from_slice(&row);
        }
        Self { words, tables }
    }

    /// The uniform block's bytes.
    pub fn bytes(&self) -> &[u8] {
        bytemuck::cast_slice(&self.words)
    }
}

#[cfg(test)]
#[path = "brdf_sampling_tests.rs"]
mod tests;
