//! `brdfx bench --gpu`: throughput of the paper's lobes on the adapter found, next to their
//! hardware-independent SPIR-V instruction counts ([`crate::spirv_cost`]).
//!
//! Two throughputs per lobe, each the median of repeated dispatches:
//!
//! * **lobe kernel**: every invocation evaluates the lobe [`LOBE_ITERATIONS`] times on its own
//!   `c = N·H` (compute-bound; one write per invocation), for three workloads that matter for
//!   `f_416`: every lane in the epicentre (`x ≤ x_merge`, `f_4`), every lane in the
//!   attenuation zone (`f_16`), and neighbouring lanes alternating between the two (a divergent
//!   warp executes both branches);
//! * **model evaluator**: the full BRDF (`blinn`, `f4`, `f16`, `f416`, `schlick` at their
//!   defaults) through [`crate::evaluator`] on random direction pairs (memory-bound).
//!
//! Timing uses GPU timestamp queries around the compute pass when the adapter offers them,
//! otherwise wall time around submit and the blocking poll; [`TimingMethod`] says which.

use crate::context::GpuContext;
use crate::direction_pairs::random_pairs;
use crate::error::{GpuError, Result};
use crate::evaluator::{EvalKernel, WORKGROUP_SIZE};
use crate::shaders::{library_prelude, pack_params, parse_wgsl};
use crate::spirv_cost::{BENCH_LOBES, OpcodeCounts, library_costs};
use brdfx_core::join::JoinRule;
use brdfx_core::lobe::TwoPieceLobe;
use brdfx_core::models::lookup;
use wgpu::util::DeviceExt;

/// Lobe evaluations per invocation of the lobe kernel.
pub const LOBE_ITERATIONS: u32 = 64;

/// Timed dispatches per measurement (after one warm-up).
pub const REPEATS: usize = 7;

/// The shininess the benchmark uses (the paper's Fig. 4).
pub const BENCH_SHININESS: f32 = 120.0;

/// How dispatches were timed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimingMethod {
    /// GPU timestamps written at the start and end of the compute pass.
    GpuTimestamps,
    /// Host wall time around `submit` and the blocking `poll`.
    WallClock,
}

/// Where the lanes of the lobe kernel fall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Workload {
    /// Every lane at `x ≤ x_merge` (the epicentre, `f_4` for `f_416`).
    Epicentre,
    /// Every lane between `x_merge` and the cut-off (`f_16` for `f_416`).
    Attenuation,
    /// Neighbouring lanes alternate between the two zones.
    Mixed,
}

impl Workload {
    pub const ALL: [Workload; 3] = [Workload::Epicentre, Workload::Attenuation, Workload::Mixed];

    pub fn name(self) -> &'static str {
        match self {
            Workload::Epicentre => "epicentre",
            Workload::Attenuation => "attenuation",
            Workload::Mixed => "mixed",
        }
    }

    fn index(self) -> u32 {
        self as u32
    }
}

/// One lobe's measurements.
#[derive(Clone, Debug)]
pub struct LobeGpuTiming {
    /// Display name (`powf Blinn`, `f_4`, …).
    pub lobe: &'static str,
    /// The WGSL function measured.
    pub function: &'static str,
    /// Lobe evaluations per second of the lobe kernel, per workload.
    pub lobe_evaluations_per_second: Vec<(Workload, f64)>,
    /// BRDF evaluations per second of the full-model evaluator.
    pub model_evaluations_per_second: f64,
    /// Inclusive SPIR-V instruction counts of the lobe function.
    pub spirv: OpcodeCounts,
    /// For `f_416`: the arithmetic count of the epicentre path and of the attenuation path.
    pub paths: Option<(u32, u32)>,
    pub timing: TimingMethod,
}

/// The built-in model whose lobe is `function`.
fn model_of(function: &str) -> &'static str {
    match function {
        "lobe_blinn" => "blinn",
        "lobe_f4" => "f4",
        "lobe_f16" => "f16",
        "lobe_f416" => "f416",
        _ => "schlick",
    }
}

/// The lobe kernel: lane `i` starts at an `x` of its workload and evaluates the lobe
/// [`LOBE_ITERATIONS`] times, moving `c` by 1e-7 each time so nothing can be hoisted.
fn lobe_kernel_source(function: &str) -> String {
    let call = if function == "lobe_f416" {
        "lobe_f416(c, n, x_merge)"
    } else {
        &format!("{function}(c, n)")
    };
    format!(
        "{prelude}\n\
         struct BenchParams {{ n: f32, x_merge: f32, workload: u32, pad: u32 }}\n\
         @group(0) @binding(0) var<uniform> bench: BenchParams;\n\
         @group(0) @binding(1) var<storage, read_write> sums: array<f32>;\n\
         @compute @workgroup_size({WORKGROUP_SIZE})\n\
         fn brdfx_lobe_bench(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) groups: vec3<u32>) {{\n\
         \x20   let i = gid.x + gid.y * groups.x * {WORKGROUP_SIZE}u;\n\
         \x20   if (i >= arrayLength(&sums)) {{ return; }}\n\
         \x20   let n = bench.n;\n\
         \x20   let x_merge = bench.x_merge;\n\
         \x20   let t = fract(f32(i) * 0.618034);\n\
         \x20   var epicentre = bench.workload == 0u || (bench.workload == 2u && (i & 1u) == 0u);\n\
         \x20   var x = x_merge + (16.0 - x_merge) * (0.05 + 0.9 * t);\n\
         \x20   if (epicentre) {{ x = x_merge * (0.1 + 0.4 * t); }}\n\
         \x20   var c = 1.0 - x / n;\n\
         \x20   var sum = 0.0;\n\
         \x20   for (var k = 0u; k < {LOBE_ITERATIONS}u; k++) {{\n\
         \x20       sum += {call};\n\
         \x20       c += 1e-7;\n\
         \x20   }}\n\
         \x20   sums[i] = sum;\n\
         }}\n",
        prelude = library_prelude(),
    )
}

/// Times `encode` (one compute pass) [`REPEATS`] times after a warm-up; returns the median in
/// seconds.
fn median_dispatch_seconds(
    ctx: &GpuContext,
    mut encode: impl FnMut(&mut wgpu::CommandEncoder, Option<wgpu::ComputePassTimestampWrites<'_>>),
) -> Result<f64> {
    let queries = ctx.timestamps.then(|| {
        let set = ctx.device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("brdfx bench"),
            ty: wgpu::QueryType::Timestamp,
            count: 2,
        });
        let resolve = ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("brdfx timestamps"),
            size: 16,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        (set, resolve)
    });
    let mut samples = Vec::with_capacity(REPEATS);
    for repeat in 0..=REPEATS {
        let mut encoder = ctx
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        let writes = queries
            .as_ref()
            .map(|(set, _)| wgpu::ComputePassTimestampWrites {
                query_set: set,
                beginning_of_pass_write_index: Some(0),
                end_of_pass_write_index: Some(1),
            });
        encode(&mut encoder, writes);
        if let Some((set, resolve)) = &queries {
            encoder.resolve_query_set(set, 0..2, resolve, 0);
        }
        let start = std::time::Instant::now();
        ctx.queue.submit([encoder.finish()]);
        ctx.wait()?;
        let wall = start.elapsed().as_secs_f64();
        let seconds = match &queries {
            Some((_, resolve)) => {
                let bytes = ctx.read_buffer(resolve, 16)?;
                let ticks: &[u64] = bytemuck::cast_slice(&bytes);
                let period = f64::from(ctx.queue.get_timestamp_period());
                ticks[1].saturating_sub(ticks[0]) as f64 * period * 1e-9
            }
            None => wall,
        };
        if repeat > 0 {
            samples.push(seconds);
        }
    }
    Ok(brdfx_core::timing::median(&mut samples))
}

/// Throughput of the lobe kernel of `function` for one workload, lobe evaluations per second.
fn lobe_throughput(
    ctx: &GpuContext,
    pipeline: &wgpu::ComputePipeline,
    count: u32,
    x_merge: f32,
    workload: Workload,
) -> Result<f64> {
    let params: [u32; 4] = [
        BENCH_SHININESS.to_bits(),
        x_merge.to_bits(),
        workload.index(),
        0,
    ];
    let uniform = ctx
        .device
        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("brdfx bench params"),
            contents: bytemuck::cast_slice(&params),
            usage: wgpu::BufferUsages::UNIFORM,
        });
    let sums = ctx.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("brdfx bench sums"),
        size: 4 * u64::from(count),
        usage: wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    let bind_group = ctx.validated("lobe bench", || {
        ctx.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("brdfx bench"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: sums.as_entire_binding(),
                },
            ],
        })
    })?;
    let workgroups = count.div_ceil(WORKGROUP_SIZE);
    let x = workgroups.min(65_535);
    let seconds = median_dispatch_seconds(ctx, |encoder, writes| {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("brdfx lobe bench"),
            timestamp_writes: writes,
        });
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(x, workgroups.div_ceil(x), 1);
    })?;
    Ok(f64::from(count) * f64::from(LOBE_ITERATIONS) / seconds.max(1e-12))
}

/// Measures every lobe of [`BENCH_LOBES`] with `count` invocations (lobe kernel) and `count`
/// direction pairs (model evaluator).
pub fn bench_lobes(ctx: &GpuContext, count: u32) -> Result<Vec<LobeGpuTiming>> {
    let count = count.max(WORKGROUP_SIZE);
    let costs = library_costs()?;
    let x_merge = TwoPieceLobe::f416(BENCH_SHININESS, JoinRule::Exact).x_merge;
    let pairs = random_pairs(count as usize, 0xbe7c4);
    let timing = if ctx.timestamps {
        TimingMethod::GpuTimestamps
    } else {
        TimingMethod::WallClock
    };
    let mut results = Vec::new();
    for (lobe, function) in BENCH_LOBES {
        let source = lobe_kernel_source(function);
        parse_wgsl(function, &source)?;
        let pipeline = ctx.validated(function, || {
            let module = ctx
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(function),
                    source: wgpu::ShaderSource::Wgsl(source.into()),
                });
            ctx.device
                .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(function),
                    layout: None,
                    module: &module,
                    entry_point: Some("brdfx_lobe_bench"),
                    compilation_options: Default::default(),
                    cache: None,
                })
        })?;
        let mut lobe_rates = Vec::new();
        for workload in Workload::ALL {
            lobe_rates.push((
                workload,
                lobe_throughput(ctx, &pipeline, count, x_merge, workload)?,
            ));
        }
        let model = lookup(model_of(function))?;
        let kernel = EvalKernel::builtin(ctx, model.id)?;
        let block = pack_params(&model.defaults())?;
        let batch = kernel.batch(ctx, bytemuck::cast_slice(&block), &pairs)?;
        let seconds = median_dispatch_seconds(ctx, |encoder, writes| {
            kernel.encode(encoder, &batch, writes);
        })?;
        let cost = costs.function(function).ok_or_else(|| GpuError::Shader {
            what: function.to_string(),
            message: "not found in the SPIR-V".to_string(),
        })?;
        let paths = (function == "lobe_f416").then(|| {
            (
                cost.path_cost(&costs, "cosine_power_16_of_x"),
                cost.path_cost(&costs, "cosine_power_4_of_x"),
            )
        });
        results.push(LobeGpuTiming {
            lobe,
            function,
            lobe_evaluations_per_second: lobe_rates,
            model_evaluations_per_second: f64::from(count) / seconds.max(1e-12),
            spirv: cost.inclusive.clone(),
            paths,
            timing,
        });
    }
    Ok(results)
}

/// A plain-text report of [`bench_lobes`], with what the numbers say about the paper's claim
/// (27 % faster than `f_16`, which is the Fig. 5 curve-length share, not a timing).
pub fn report(ctx: &GpuContext, timings: &[LobeGpuTiming]) -> String {
    let mut out = format!(
        "adapter: {}\ntiming: {}\nshininess n = {BENCH_SHININESS}; lobe kernel: {LOBE_ITERATIONS} evaluations per invocation\n\n",
        ctx.adapter_description(),
        match timings.first().map(|t| t.timing) {
            Some(TimingMethod::GpuTimestamps) =>
                "GPU timestamp queries around the compute pass (median)",
            _ => "wall time around submit + poll (median; includes submission overhead)",
        }
    );
    out.push_str(&format!(
        "{:<11} {:>9} {:>12} {:>12} {:>12} {:>12}\n",
        "lobe", "SPIR-V op", "epicentre/s", "attenuat./s", "mixed/s", "model eval/s"
    ));
    for t in timings {
        let rate = |w: Workload| {
            t.lobe_evaluations_per_second
                .iter()
                .find(|(x, _)| *x == w)
                .map_or(0.0, |(_, r)| *r)
        };
        out.push_str(&format!(
            "{:<11} {:>9} {:>12.3e} {:>12.3e} {:>12.3e} {:>12.3e}\n",
            t.lobe,
            t.spirv.arithmetic(),
            rate(Workload::Epicentre),
            rate(Workload::Attenuation),
            rate(Workload::Mixed),
            t.model_evaluations_per_second
        ));
    }
    out.push_str(
        "\nSPIR-V instructions (inclusive of callees; naga keeps x/4 as OpFDiv, drivers fold it into a \
         multiply; OpExtInst Pow counts once but is a transcendental, exp2 of log2, on most GPUs):\n",
    );
    for t in timings {
        out.push_str(&format!("  {:<11} {}\n", t.lobe, t.spirv.listing()));
    }
    let find = |name: &str| timings.iter().find(|t| t.lobe == name);
    if let (Some(f16), Some(f416)) = (find("f_16"), find("f_416")) {
        let f16_ops = f16.spirv.arithmetic();
        if let Some((epicentre, attenuation)) = f416.paths {
            out.push_str(&format!(
                "\nf_416 against f_16 (the paper claims 27 %; that is its Fig. 5 curve-length share):\n\
                 \x20 instructions: epicentre path {epicentre}, attenuation path {attenuation}, both (divergent warp or select) {}, f_16 {f16_ops}\n\
                 \x20 the saving exists only where a whole warp lies in the epicentre: {:+.0} % there, {:+.0} % in the attenuation zone, {:+.0} % when a warp straddles the join\n",
                f416.spirv.arithmetic(),
                100.0 * (f64::from(f16_ops) - f64::from(epicentre)) / f64::from(f16_ops),
                100.0 * (f64::from(f16_ops) - f64::from(attenuation)) / f64::from(f16_ops),
                100.0 * (f64::from(f16_ops) - f64::from(f416.spirv.arithmetic())) / f64::from(f16_ops),
            ));
        }
        let rate = |t: &LobeGpuTiming, w: Workload| {
            t.lobe_evaluations_per_second
                .iter()
                .find(|(x, _)| *x == w)
                .map_or(0.0, |(_, r)| *r)
        };
        for w in Workload::ALL {
            out.push_str(&format!(
                "  measured, {} lanes: f_416 runs at {:.2}× the rate of f_16\n",
                w.name(),
                rate(f416, w) / rate(f16, w).max(1e-30)
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::test_context;

    #[test]
    fn bench_measures_every_lobe() {
        let Some(ctx) = test_context() else {
            return;
        };
        let timings = bench_lobes(ctx, 4096).unwrap();
        assert_eq!(timings.len(), BENCH_LOBES.len());
        for t in &timings {
            assert!(t.model_evaluations_per_second > 0.0, "{t:?}");
            assert!(t.lobe_evaluations_per_second.iter().all(|(_, r)| *r > 0.0));
            assert!(t.spirv.arithmetic() > 0);
        }
        let text = report(ctx, &timings);
        assert!(text.contains("f_416 against f_16"), "{text}");
    }
}
