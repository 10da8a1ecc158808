//! `brdf_sampling.wgsl` on the GPU against the core's samplers: for every model and parameter
//! set of the core's sampling tests, the same random numbers give the same direction and the
//! same density.

use super::*;
use crate::context::test_context;
use crate::evaluator::EvalKernel;
use crate::evaluator::tests::pairs_then_table;
use crate::sampling::SAMPLING_WGSL;
use crate::shaders::library_prelude;
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::glam::Vec3;
use brdfx_core::models::sampling_cases::sampling_case_models;
use brdfx_core::sampling::random::uniform_pair;

/// What the GPU drew for one `(v, u)`: the direction (zero when lost) and its density.
#[derive(Clone, Copy, Debug)]
struct Drawn {
    l: Vec3,
    pdf: f32,
}

/// Runs `brdf_sample` and `brdf_pdf` of `block` on the GPU for each `(v, u)`; the tables go
/// into the direction buffer behind the probes.
fn draw_on_gpu(block: &SamplingBlock, probes: &[(Vec3, [f32; 2])]) -> Option<Vec<Drawn>> {
    let ctx = test_context()?;
    // Each probe is two pairs (output 2i: the direction, 2i + 1: its density); the tables
    // follow, three floats to a direction slot.
    let table_start = 4 * probes.len();
    let source = format!(
        "{prelude}\n\
         @group(0) @binding(0) var<uniform> brdfx_params: array<vec4<f32>, 16>;\n\
         @group(0) @binding(1) var<storage, read> brdfx_directions: array<vec4<f32>>;\n\
         @group(0) @binding(2) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\
         fn distribution_value(i: u32) -> f32 {{\n\
             return brdfx_directions[{table_start}u + i / 3u][i % 3u];\n\
         }}\n\
         {SAMPLING_WGSL}\n\
         var<private> brdf_sampling: BrdfSampling;\n\
         {BRDF_SAMPLING_WGSL}\n\
         @compute @workgroup_size(64)\n\
         fn probe(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
             let i = gid.x;\n\
             if (i >= {outputs}u) {{ return; }}\n\
             let p = brdfx_params;\n\
             brdf_sampling = BrdfSampling(bitcast<vec4<u32>>(p[0]), p[1], p[2], p[3], p[4], \
                 p[5], p[6], bitcast<vec4<u32>>(p[7]));\n\
             let k = i / 2u;\n\
             let v = brdfx_directions[4u * k].xyz;\n\
             let u = brdfx_directions[4u * k + 2u].xy;\n\
             let s = brdf_sample(v, u);\n\
             var out = vec4<f32>(s.xyz, 0.0);\n\
             if (i % 2u == 1u) {{\n\
                 out = vec4<f32>(select(0.0, brdf_pdf(v, s.xyz), s.w != 0.0), 0.0, 0.0, 0.0);\n\
             }}\n\
             brdfx_values[i] = out;\n\
         }}\n",
        prelude = library_prelude(),
        outputs = 2 * probes.len(),
    );
    let kernel = EvalKernel::from_source(
        ctx,
        "brdf sampling probe",
        "probe",
        wgpu::ShaderSource::Wgsl(source.into()),
    )
    .unwrap();
    let mut pairs: Vec<(Vec3, Vec3)> = Vec::with_capacity(2 * probes.len() + block.tables.len());
    for &(v, u) in probes {
        let u = Vec3::new(u[0], u[1], 0.0);
        pairs.extend([(v, Vec3::ZERO), (u, Vec3::ZERO)]);
    }
    let pairs = pairs_then_table(&pairs, &block.tables);
    let mut uniform = [0u8; 256];
    uniform[..BLOCK_BYTES].copy_from_slice(block.bytes());
    let out = kernel.evaluate(ctx, &uniform, &pairs).unwrap();
    Some(
        (0..probes.len())
            .map(|k| Drawn {
                l: out[2 * k],
                pdf: out[2 * k + 1].x,
            })
            .collect(),
    )
}

/// Views (normal to grazing) and random numbers, with the unit square's corners.
fn probes() -> Vec<(Vec3, [f32; 2])> {
    let mut probes = Vec::new();
    for (j, theta) in [0.0f32, 30.0, 60.0, 85.0].into_iter().enumerate() {
        let v = direction_from_spherical(theta.to_radians(), 0.4);
        let us = (0..300).map(|k| uniform_pair(7, j as u32, k, 0)).chain([
            [0.0, 0.0],
            [1.0, 1.0],
            [0.5, 0.999],
            [0.999, 0.5],
        ]);
        probes.extend(us.map(|u| (v, u)));
    }
    probes
}

/// The table floats sit behind the probes in the direction buffer: keep them readable.
#[test]
fn blocks_have_the_layout_the_shader_reads() {
    let plan = brdfx_core::sampling::plan::SamplingPlan::DIFFUSE;
    let block = SamplingBlock::new(&plan, 0);
    assert_eq!(block.bytes().len(), BLOCK_BYTES);
    assert!(block.tables.is_empty());
    assert_eq!(f32::from_bits(block.words[4]), 1.0, "A_d");
}

#[test]
fn every_models_sampler_draws_on_the_gpu_what_it_draws_on_the_cpu() {
    let probes = probes();
    let mut report = Vec::new();
    let mut checked = 0;
    for (label, model) in sampling_case_models() {
        let block = SamplingBlock::new(&model.sampling_plan(), 0);
        let Some(gpu) = draw_on_gpu(&block, &probes) else {
            return;
        };
        // A draw may differ where a float-rounding difference crosses a discrete choice (the
        // mixture's strategy, a cosine-power piece, a table cell); such draws must be rare.
        let mut differing = 0;
        for (&(v, u), g) in probes.iter().zip(&gpu) {
            let cpu = model.sample(v, u);
            checked += 1;
            // Whatever it drew, the GPU's density is the core's density there.
            let p = model.pdf(v, g.l);
            let density_agrees = g.pdf == 0.0 || (g.pdf - p).abs() <= 2e-3 * p + 1e-6;
            let same = density_agrees
                && match cpu {
                    None => g.l == Vec3::ZERO || g.pdf == 0.0 || model.f(g.l, v) == Vec3::ZERO,
                    Some(s) => {
                        let angle = s.l.dot(g.l).clamp(-1.0, 1.0).acos();
                        let pdf_close = (g.pdf - s.pdf).abs() <= 2e-3 * s.pdf + 1e-6;
                        angle < 1e-3 && pdf_close
                    }
                };
            if !same {
                differing += 1;
                if differing <= 3 {
                    report.push(format!(
                        "{label} v={v} u={u:?}: cpu {cpu:?}, gpu {g:?}, cpu pdf at gpu l {p}"
                    ));
                }
            }
        }
        assert!(
            differing * 100 <= probes.len(),
            "{label}: {differing} of {} draws differ:\n{}",
            probes.len(),
            report.join("\n")
        );
    }
    assert!(checked > 20_000, "{checked}");
}
