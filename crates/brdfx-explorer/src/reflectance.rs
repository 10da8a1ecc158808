//! A BRDF ready to evaluate: a CPU model, or a `.brdf` file's kernel on the GPU.

use crate::entry::Source;
use crate::gpu::SharedGpu;
use crate::gpu_values::{GpuValues, ON_THEIR_WAY, Values};
use brdfx_core::albedo::{AlbedoEstimate, AlbedoStrategy, estimate_albedo};
use brdfx_core::columns::{PairColumns, RgbColumns};
use brdfx_core::measured::Measured;
use brdfx_core::{Brdf, ParamValues};
use brdfx_gpu::{EvalKernel, GpuContext};
use glam::Vec3;
use std::sync::{Arc, OnceLock};

/// A `.brdf` file's GPU side, shared by its entry's clones.
pub type KernelCache = Arc<FileKernel>;

/// A `.brdf` file's compiled kernel (or why it did not compile), made once per file, and
/// its values read back for the views' sets of pairs.
#[derive(Debug, Default)]
pub struct FileKernel {
    compiled: OnceLock<Result<Arc<EvalKernel>, String>>,
    values: GpuValues,
}

/// Pairs per call of [`Brdf::f_columns`]: small columns stay in the cache and in the
/// allocator's free lists (columns of a whole 8 100-pair image slice cost more to allocate
/// and fill than to evaluate, measured on this project's VM).
const COLUMN_CHUNK: usize = 512;

/// What a view evaluates: `f(L, V)` in sr⁻¹, local frame, no cosine factor (as `Brdf::f`).
#[derive(Clone, Debug)]
pub enum Reflectance {
    Cpu(Arc<dyn Brdf>),
    Gpu {
        gpu: Arc<GpuContext>,
        file: KernelCache,
        kernel: Arc<EvalKernel>,
        uniform: Arc<Vec<u8>>,
    },
}

impl Reflectance {
    /// The model of `source` with `values`; an error text when the values are refused, the
    /// shader does not compile or a `.brdf` file finds no GPU.
    pub fn build(source: &Source, values: &ParamValues, gpu: &SharedGpu) -> Result<Self, String> {
        match source {
            Source::Builtin(info) => info
                .instantiate(values)
                .map(|b| Reflectance::Cpu(Arc::from(b)))
                .map_err(|e| e.to_string()),
            Source::Measured { model, .. } => {
                Ok(Reflectance::Cpu(Arc::new(Measured::clone(model))))
            }
            Source::File { file, kernel, .. } => {
                let ctx = gpu
                    .context()
                    .map_err(|e| format!("{}: needs the GPU: {e}", file.path))?;
                let compiled = kernel
                    .compiled
                    .get_or_init(|| file.kernel(&ctx).map(Arc::new).map_err(|e| e.to_string()))
                    .clone()?;
                let uniform = file.uniform_bytes(values).map_err(|e| e.to_string())?;
                Ok(Reflectance::Gpu {
                    gpu: ctx,
                    file: Arc::clone(kernel),
                    kernel: compiled,
                    uniform: Arc::new(uniform),
                })
            }
        }
    }

    /// The CPU model, where there is one.
    pub fn cpu(&self) -> Option<&dyn Brdf> {
        match self {
            Reflectance::Cpu(b) => Some(b.as_ref()),
            Reflectance::Gpu { .. } => None,
        }
    }

    /// `f(L, V)` for every pair (a CPU model through its vectorised [`Brdf::f_columns`]; a
    /// `.brdf` file's values from the GPU, which in a browser may be those of the previous
    /// parameters for a frame or two, see [`GpuValues`]).
    pub fn eval_pairs(&self, pairs: &[(Vec3, Vec3)]) -> Result<Vec<Vec3>, String> {
        self.values(pairs).map(Values::into_inner)
    }

    /// [`Reflectance::eval_pairs`] where older values will not do: [`ON_THEIR_WAY`] while a
    /// browser's read-back of the current ones runs.
    fn eval_current(&self, pairs: &[(Vec3, Vec3)]) -> Result<Vec<Vec3>, String> {
        match self.values(pairs)? {
            Values::Current(values) => Ok(values),
            Values::Latest(_) => Err(ON_THEIR_WAY.to_string()),
        }
    }

    /// `f(L, V)` for every pair, saying whether they are the current parameters' values (a
    /// CPU model's always are).
    fn values(&self, pairs: &[(Vec3, Vec3)]) -> Result<Values, String> {
        match self {
            Reflectance::Cpu(brdf) => {
                let mut values = Vec::with_capacity(pairs.len());
                for chunk in pairs.chunks(COLUMN_CHUNK) {
                    let columns = PairColumns::from_pairs(chunk);
                    let mut out = RgbColumns::zeros(chunk.len());
                    brdf.f_columns(&columns, &mut out);
                    values.extend((0..chunk.len()).map(|i| out.get(i)));
                }
                Ok(Values::Current(values))
            }
            Reflectance::Gpu {
                gpu,
                file,
                kernel,
                uniform,
            } => file.values.evaluate(gpu, kernel, uniform, pairs),
        }
    }

    /// The directional albedo at `v` (see [`estimate_albedo`]). A `.brdf` file has no
    /// sampler: its estimate is cosine-weighted whatever `strategy` says (the view says so).
    pub fn albedo(
        &self,
        v: Vec3,
        samples: usize,
        strategy: AlbedoStrategy,
        seed: u32,
    ) -> Result<AlbedoEstimate, String> {
        match self {
            Reflectance::Cpu(brdf) => {
                Ok(estimate_albedo(brdf.as_ref(), v, samples, strategy, seed))
            }
            Reflectance::Gpu { .. } => self.cosine_albedo_on_gpu(v, samples.max(2), seed),
        }
    }

    /// `∫ f cos θ_L dω_L` with cosine-weighted directions, `f` evaluated in one GPU batch:
    /// the estimate is `π · mean(f)`.
    fn cosine_albedo_on_gpu(
        &self,
        v: Vec3,
        count: usize,
        seed: u32,
    ) -> Result<AlbedoEstimate, String> {
        let pairs: Vec<(Vec3, Vec3)> = (0..count)
            .map(|k| {
                let u = brdfx_core::sampling::random::uniform_pair(seed, 0, k as u32, 0);
                (brdfx_core::sampling::cosine_hemisphere(u), v)
            })
            .collect();
        let values = self.eval_current(&pairs)?;
        let (mut sum, mut sum_sq) = (glam::DVec3::ZERO, glam::DVec3::ZERO);
        for f in &values {
            let x = f.as_dvec3() * std::f64::consts::PI;
            sum += x;
            sum_sq += x * x;
        }
        let n = count as f64;
        let mean = sum / n;
        let variance = ((sum_sq - sum * mean) / (n - 1.0)).max(glam::DVec3::ZERO);
        Ok(AlbedoEstimate {
            mean: mean.as_vec3(),
            standard_error: (variance / n).map(f64::sqrt).as_vec3(),
            count,
        })
    }
}
