//! `merl.wgsl` on the GPU against `brdfx_core::measured::Measured`: the same table, the same
//! pairs, the same values (nearest and trilinear), and a measured sphere rendered on the GPU
//! as the CPU renders it.

use super::*;
use crate::context::test_context;
use crate::evaluator::EvalKernel;
use crate::evaluator::tests::pairs_then_table;
use crate::shaders::library_prelude;
use brdfx_core::Brdf;
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::glam::Vec3;
use brdfx_core::measured::{Bin, tabulate};
use brdfx_core::models::lookup;
use brdfx_core::sampling::random::uniform_pair;
use std::f32::consts::TAU;
use std::sync::Arc;

/// GGX (α = 0.2, diffuse 0.1) in the MERL grid, with every 97th bin unmeasured in one channel.
fn measured_ggx() -> MerlTable {
    let info = lookup("ggx").unwrap();
    let mut values = info.defaults();
    values.set_text("alpha", "0.2").unwrap();
    values.set_text("diffuse", "0.1").unwrap();
    let mut table = tabulate(info.instantiate(&values).unwrap().as_ref());
    for index in (0..brdfx_core::measured::grid::BIN_COUNT).step_by(97) {
        let bin = Bin::from_index(index);
        let mut rgb = table.get(bin);
        rgb[index % 3] = -1.0;
        table.set(bin, rgb);
    }
    table
}

/// `merl_brdf` on the GPU for each pair; the table rides in the direction buffer behind the
/// pairs, three floats to a direction slot.
fn lookup_on_gpu(table: &[f32], trilinear: bool, pairs: &[(Vec3, Vec3)]) -> Option<Vec<Vec3>> {
    let ctx = test_context()?;
    let table_start = 2 * pairs.len();
    let source = format!(
        "{prelude}\n\
         @group(0) @binding(0) var<uniform> brdfx_params: array<vec4<f32>, 16>;\n\
         @group(0) @binding(1) var<storage, read> brdfx_directions: array<vec4<f32>>;\n\
         @group(0) @binding(2) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\
         fn merl_value(i: u32) -> f32 {{\n\
             return brdfx_directions[{table_start}u + i / 3u][i % 3u];\n\
         }}\n\
         {MERL_WGSL}\n\
         @compute @workgroup_size(64)\n\
         fn probe(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
             let i = gid.x;\n\
             if (i >= {count}u) {{ return; }}\n\
             let l = brdfx_directions[2u * i].xyz;\n\
             let v = brdfx_directions[2u * i + 1u].xyz;\n\
             brdfx_values[i] = vec4<f32>(merl_brdf(l, v, brdfx_params[0].x != 0.0), 0.0);\n\
         }}\n",
        prelude = library_prelude(),
        count = pairs.len(),
    );
    let kernel = EvalKernel::from_source(
        ctx,
        "merl probe",
        "probe",
        wgpu::ShaderSource::Wgsl(source.into()),
    )
    .unwrap();
    let all = pairs_then_table(pairs, table);
    assert!(
        all.len() <= EvalKernel::max_batch(ctx),
        "one batch holds the table"
    );
    let mut uniform = [0u8; 256];
    uniform[..4].copy_from_slice(&f32::from(u8::from(trilinear)).to_le_bytes());
    let out = kernel.evaluate(ctx, &uniform, &all).unwrap();
    Some(out[..pairs.len()].to_vec())
}

/// Pairs over the whole hemisphere, pairs near the mirror direction (the finest `θh` bins),
/// and edge cases (grazing, below the horizon, `L = V`).
fn pairs() -> Vec<(Vec3, Vec3)> {
    let mut pairs: Vec<(Vec3, Vec3)> = (0..3000)
        .map(|k| {
            let a = uniform_pair(3, 0, k, 0);
            let b = uniform_pair(3, 0, k, 1);
            let l = direction_from_spherical(a[0] * 1.55, a[1] * TAU);
            let v = direction_from_spherical(b[0] * 1.55, b[1] * TAU);
            (l, v)
        })
        .collect();
    for k in 0..1000 {
        let a = uniform_pair(4, 0, k, 0);
        let v = direction_from_spherical(a[0] * 1.4, a[1] * TAU);
        let jitter = uniform_pair(4, 0, k, 1);
        let l = Vec3::new(
            -v.x + 0.05 * (jitter[0] - 0.5),
            -v.y + 0.05 * (jitter[1] - 0.5),
            v.z,
        );
        pairs.push((l.normalize(), v));
    }
    let z = Vec3::Z;
    pairs.extend([
        (z, z),
        (Vec3::new(1.0, 0.0, 1e-3).normalize(), z),
        (Vec3::new(0.0, 1.0, -0.1), z),
        (Vec3::ZERO, z),
    ]);
    pairs
}

#[test]
fn lookups_on_the_gpu_equal_the_cores() {
    let table = Arc::new(measured_ggx());
    let floats = table_floats(&table);
    assert_eq!(floats.len(), 3 * brdfx_core::measured::grid::BIN_COUNT);
    let pairs = pairs();
    for interpolation in [Interpolation::Nearest, Interpolation::Trilinear] {
        let cpu = Measured::new(Arc::clone(&table), interpolation);
        let Some(gpu) = lookup_on_gpu(&floats, is_trilinear(&cpu), &pairs) else {
            return;
        };
        // A pair within float rounding of a bin boundary may fall in the neighbouring bin
        // (nearest) or differ a little more (trilinear, where an unmeasured neighbour's weight
        // drops out); such pairs must be rare.
        let mut differing = Vec::new();
        for (&(l, v), g) in pairs.iter().zip(&gpu) {
            let c = cpu.f(l, v);
            if (*g - c).abs().max_element() > 1e-3 * c.max_element() + 1e-6 {
                differing.push(format!("l={l} v={v}: gpu {g} cpu {c}"));
            }
        }
        assert!(
            differing.len() * 200 <= pairs.len(),
            "{interpolation:?}: {} of {} differ:\n{}",
            differing.len(),
            pairs.len(),
            differing[..differing.len().min(5)].join("\n")
        );
    }
}
