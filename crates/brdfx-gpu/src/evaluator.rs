//! The GPU evaluator: a compute pass that evaluates one model, with one set of parameter
//! values, over a batch of `(L, V)` pairs and reads the values back.
//!
//! Bindings of every evaluation kernel (group 0): `0` the parameter uniform (for built-in
//! models the [`crate::shaders`] block, for `.brdf` files their std140 uniform block), `1` a
//! read-only storage array of `vec4<f32>`, two per pair (`L.xyz`, `V.xyz`), `2` a storage
//! array of `vec4<f32>` receiving `f(L, V)` in `.xyz`. Workgroups of [`WORKGROUP_SIZE`]
//! invocations are dispatched on a 2-D grid (`i = gid.x + gid.y · groups.x · 64`) so that
//! batches beyond 65 535 workgroups fit.
//!
//! The pipelines have an explicit layout with these three bindings, so that a kernel whose
//! shader leaves one unused (a `.brdf` file that reads no parameter) still binds the same
//! group. Buffers are checked against the device's limits before they are made
//! ([`crate::context`]); [`EvalKernel::evaluate`] splits batches that a storage binding cannot
//! hold.

use crate::context::GpuContext;
use crate::error::{GpuError, Result};
use crate::shaders::{BlockLayout, function_name, pack_params, shader_source};
use brdfx_core::ParamValues;
use brdfx_core::glam::Vec3;
use brdfx_core::models::lookup;

/// Invocations per workgroup of the evaluation kernels.
pub const WORKGROUP_SIZE: u32 = 64;

/// Name of the evaluation entry point.
pub const EVAL_ENTRY_POINT: &str = "brdfx_evaluate";

/// The WGSL evaluation entry point for the built-in model `model_id` (appended to
/// [`shader_source`]).
pub fn wgsl_eval_entry_point(model_id: &str) -> String {
    let name = function_name(model_id);
    format!(
        "@group(0) @binding(0) var<uniform> brdfx_params: ParamBlock;\n\
         @group(0) @binding(1) var<storage, read> brdfx_directions: array<vec4<f32>>;\n\
         @group(0) @binding(2) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\
         \n\
         @compute @workgroup_size({WORKGROUP_SIZE})\n\
         fn {EVAL_ENTRY_POINT}(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {{\n\
         \x20   let i = gid.x + gid.y * groups.x * {WORKGROUP_SIZE}u;\n\
         \x20   if (i >= arrayLength(&brdfx_values)) {{\n\
         \x20       return;\n\
         \x20   }}\n\
         \x20   let value = {name}(brdfx_directions[2u * i].xyz, brdfx_directions[2u * i + 1u].xyz, brdfx_params);\n\
         \x20   brdfx_values[i] = vec4<f32>(value, 0.0);\n\
         }}\n"
    )
}

/// A compiled evaluation pipeline for one model.
#[derive(Debug)]
pub struct EvalKernel {
    pub label: String,
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
}

/// One buffer entry of an explicit bind-group layout.
pub(crate) fn buffer_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    ty: wgpu::BufferBindingType,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// The evaluation kernels' group 0: the parameter uniform, the pairs, the values.
fn eval_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    let compute = wgpu::ShaderStages::COMPUTE;
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("brdfx evaluation"),
        entries: &[
            buffer_entry(0, compute, wgpu::BufferBindingType::Uniform),
            buffer_entry(
                1,
                compute,
                wgpu::BufferBindingType::Storage { read_only: true },
            ),
            buffer_entry(
                2,
                compute,
                wgpu::BufferBindingType::Storage { read_only: false },
            ),
        ],
    })
}

/// Bytes of the direction buffer per pair (two `vec4<f32>`).
const DIRECTION_BYTES: u64 = 32;
/// Bytes of the value buffer per pair (one `vec4<f32>`).
const VALUE_BYTES: u64 = 16;

/// The buffers and bind group of one batch, ready to dispatch repeatedly.
#[derive(Debug)]
pub struct EvalBatch {
    pub count: u32,
    bind_group: wgpu::BindGroup,
    values: wgpu::Buffer,
    groups: (u32, u32),
}

impl EvalKernel {
    /// The kernel of a built-in model; its uniform is a [`pack_params`] block.
    pub fn builtin(ctx: &GpuContext, model_id: &str) -> Result<EvalKernel> {
        let source = format!(
            "{}\n{}",
            shader_source(model_id, BlockLayout::WithDerived)?,
            wgsl_eval_entry_point(model_id)
        );
        crate::shaders::parse_wgsl(model_id, &source)?;
        Self::from_source(
            ctx,
            model_id,
            EVAL_ENTRY_POINT,
            wgpu::ShaderSource::Wgsl(source.into()),
        )
    }

    /// A kernel from shader source that has the bindings described in the module
    /// documentation and the entry point `entry_point` (already checked with naga by the
    /// caller; GLSL entry points are called `main`).
    pub fn from_source(
        ctx: &GpuContext,
        label: &str,
        entry_point: &str,
        source: wgpu::ShaderSource<'_>,
    ) -> Result<EvalKernel> {
        let (pipeline, layout) = ctx.validated(label, || {
            let module = ctx
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(label),
                    source,
                });
            let layout = eval_layout(&ctx.device);
            let pipeline_layout =
                ctx.device
                    .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                        label: Some(label),
                        bind_group_layouts: &[Some(&layout)],
                        immediate_size: 0,
                    });
            let pipeline = ctx
                .device
                .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(label),
                    layout: Some(&pipeline_layout),
                    module: &module,
                    entry_point: Some(entry_point),
                    compilation_options: Default::default(),
                    cache: None,
                });
            (pipeline, layout)
        })?;
        Ok(EvalKernel {
            label: label.to_string(),
            pipeline,
            layout,
        })
    }

    /// The most pairs one batch may hold on this device (its storage buffers and dispatch
    /// grid).
    pub fn max_batch(ctx: &GpuContext) -> usize {
        let limits = &ctx.limits;
        let bytes = limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size);
        let grid = u64::from(limits.max_compute_workgroups_per_dimension).pow(2)
            * u64::from(WORKGROUP_SIZE);
        (bytes / DIRECTION_BYTES)
            .min(grid)
            .min(u64::from(u32::MAX))
            .max(1) as usize
    }

    /// Uploads the parameters (`uniform`, the bytes of binding 0) and the pairs.
    pub fn batch(
        &self,
        ctx: &GpuContext,
        uniform: &[u8],
        pairs: &[(Vec3, Vec3)],
    ) -> Result<EvalBatch> {
        let count = u32::try_from(pairs.len())
            .map_err(|_| GpuError::Device(format!("{} pairs is too many", pairs.len())))?;
        let mut directions = Vec::with_capacity(pairs.len() * 8);
        for (l, v) in pairs {
            directions.extend_from_slice(&[l.x, l.y, l.z, 0.0, v.x, v.y, v.z, 0.0]);
        }
        if directions.is_empty() {
            directions.resize(8, 0.0);
        }
        let device = &ctx.device;
        let workgroups = count.max(1).div_ceil(WORKGROUP_SIZE);
        let max_groups = ctx.limits.max_compute_workgroups_per_dimension.max(1);
        let x = workgroups.min(max_groups);
        let y = workgroups.div_ceil(x);
        crate::context::check_limit(
            "evaluation batch",
            "rows of workgroups",
            u64::from(y),
            "max_compute_workgroups_per_dimension",
            u64::from(max_groups),
        )?;
        ctx.check_buffer(
            "direction buffer",
            DIRECTION_BYTES * u64::from(count.max(1)),
            wgpu::BufferUsages::STORAGE,
        )?;
        ctx.check_buffer(
            "value buffer",
            VALUE_BYTES * u64::from(count.max(1)),
            wgpu::BufferUsages::STORAGE,
        )?;
        let params = ctx.buffer_init("parameter block", uniform, wgpu::BufferUsages::UNIFORM)?;
        let directions = ctx.buffer_init(
            "direction buffer",
            bytemuck::cast_slice(&directions),
            wgpu::BufferUsages::STORAGE,
        )?;
        let values = ctx.buffer(
            "value buffer",
            VALUE_BYTES * u64::from(count.max(1)),
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        )?;
        let bind_group = ctx.validated(&self.label, || {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("brdfx evaluation"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: params.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: directions.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: values.as_entire_binding(),
                    },
                ],
            })
        })?;
        Ok(EvalBatch {
            count,
            bind_group,
            values,
            groups: (x, y),
        })
    }

    /// Records one dispatch over the whole batch.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        batch: &EvalBatch,
        timestamp_writes: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("brdfx evaluation"),
            timestamp_writes,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &batch.bind_group, &[]);
        pass.dispatch_workgroups(batch.groups.0, batch.groups.1, 1);
    }

    /// Reads the values of a dispatched batch back (blocking; not in a browser).
    pub fn read(&self, ctx: &GpuContext, batch: &EvalBatch) -> Result<Vec<Vec3>> {
        pollster::block_on(self.read_async(ctx, batch))
    }

    /// [`EvalKernel::read`] as a future (see [`GpuContext::read_buffer_async`]).
    pub async fn read_async(&self, ctx: &GpuContext, batch: &EvalBatch) -> Result<Vec<Vec3>> {
        if batch.count == 0 {
            return Ok(Vec::new());
        }
        let bytes = ctx
            .read_buffer_async(&batch.values, VALUE_BYTES * u64::from(batch.count))
            .await?;
        let floats: &[f32] = bytemuck::cast_slice(&bytes);
        Ok(floats
            .chunks_exact(4)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect())
    }

    /// `f(L, V)` for every pair: upload, one dispatch, read back, in as many batches of at
    /// most [`EvalKernel::max_batch`] pairs as needed. Blocks until the values are read back:
    /// not in a browser (see [`EvalKernel::evaluate_async`]).
    pub fn evaluate(
        &self,
        ctx: &GpuContext,
        uniform: &[u8],
        pairs: &[(Vec3, Vec3)],
    ) -> Result<Vec<Vec3>> {
        pollster::block_on(self.evaluate_async(ctx, uniform, pairs))
    }

    /// [`EvalKernel::evaluate`] as a future, whose read-backs a browser resolves from its
    /// event loop; on the desktop it is ready when first polled.
    pub async fn evaluate_async(
        &self,
        ctx: &GpuContext,
        uniform: &[u8],
        pairs: &[(Vec3, Vec3)],
    ) -> Result<Vec<Vec3>> {
        self.evaluate_in_batches(ctx, uniform, pairs, Self::max_batch(ctx))
            .await
    }

    /// [`EvalKernel::evaluate_async`] with batches of at most `max_batch` pairs.
    pub(crate) async fn evaluate_in_batches(
        &self,
        ctx: &GpuContext,
        uniform: &[u8],
        pairs: &[(Vec3, Vec3)],
        max_batch: usize,
    ) -> Result<Vec<Vec3>> {
        ctx.check_buffer(
            "parameter block",
            uniform.len() as u64,
            wgpu::BufferUsages::UNIFORM,
        )?;
        let mut values = Vec::with_capacity(pairs.len());
        for chunk in pairs.chunks(max_batch.max(1)) {
            let batch = self.batch(ctx, uniform, chunk)?;
            let mut encoder = ctx
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
            self.encode(&mut encoder, &batch, None);
            ctx.submit("evaluation", encoder)?;
            values.extend(self.read_async(ctx, &batch).await?);
        }
        Ok(values)
    }
}

/// `f(L, V)` of the built-in model `model_id` with `values` for every pair, on the GPU. The
/// values are first checked by building the CPU model (the same refusals as the CPU path).
pub fn evaluate_builtin(
    ctx: &GpuContext,
    model_id: &str,
    values: &ParamValues,
    pairs: &[(Vec3, Vec3)],
) -> Result<Vec<Vec3>> {
    lookup(model_id)?.instantiate(values)?;
    let kernel = EvalKernel::builtin(ctx, model_id)?;
    let block = pack_params(values)?;
    kernel.evaluate(ctx, bytemuck::cast_slice(&block), pairs)
}

#[cfg(test)]
#[path = "evaluator_tests.rs"]
pub(crate) mod tests;
