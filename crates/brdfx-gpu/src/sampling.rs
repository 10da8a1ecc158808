//! The shader side of importance sampling: `shaders/sampling.wgsl` (the counter-based random
//! numbers, hemisphere warps, power heuristic and piecewise-constant 2D sampling of
//! `brdfx_core::sampling`, in WGSL) and the flattening of a [`Distribution2D`] into the table
//! it reads. Tests run both on the GPU against the core.

use brdfx_core::sampling::Distribution2D;

/// `shaders/sampling.wgsl`. A module that includes it must define the table it samples as
/// `fn distribution_value(i: u32) -> f32` (float `i` of the layout [`distribution_table`] writes).
pub const SAMPLING_WGSL: &str = include_str!("../shaders/sampling.wgsl");

/// `distribution` as `sampling.wgsl` reads it: the marginal CDF (`height + 1` floats), then each
/// row's CDF (`width + 1` floats each), in `f32`.
pub fn distribution_table(distribution: &Distribution2D) -> Vec<f32> {
    let (width, height) = distribution.size();
    let mut table = Vec::with_capacity(height + 1 + height * (width + 1));
    table.extend(distribution.marginal().cdf().iter().map(|&c| c as f32));
    for row in distribution.rows() {
        table.extend(row.cdf().iter().map(|&c| c as f32));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::test_context;
    use crate::evaluator::EvalKernel;
    use brdfx_core::glam::{Vec2, Vec3};
    use brdfx_core::sampling::{cosine_hemisphere, random::uniform_pair};

    /// Runs `sampling.wgsl` on the GPU for probes `(a, b)` with `table` in the distribution
    /// table; `a.z` picks the function (see the shader below).
    fn probe(table: &[f32], probes: &[(Vec3, Vec3)]) -> Option<Vec<Vec3>> {
        let ctx = test_context()?;
        let source = format!(
            "@group(0) @binding(0) var<uniform> brdfx_params: array<vec4<f32>, 16>;\n\
             @group(0) @binding(1) var<storage, read> brdfx_directions: array<vec4<f32>>;\n\
             @group(0) @binding(2) var<storage, read_write> brdfx_values: array<vec4<f32>>;\n\
             var<private> distribution_table: array<f32, 64>;\n\
             fn distribution_value(i: u32) -> f32 {{ return distribution_table[i]; }}\n\
             {SAMPLING_WGSL}\n\
             @compute @workgroup_size(64)\n\
             fn probe(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
                 let i = gid.x;\n\
                 if (i >= arrayLength(&brdfx_values)) {{ return; }}\n\
                 for (var k = 0u; k < 64u; k++) {{ distribution_table[k] = brdfx_params[k / 4u][k % 4u]; }}\n\
                 let a = brdfx_directions[2u * i].xyz;\n\
                 let b = brdfx_directions[2u * i + 1u].xyz;\n\
                 var out = vec3<f32>(0.0);\n\
                 if (a.z == 0.0) {{\n\
                     out = vec3<f32>(uniform_pair(u32(a.x), u32(a.y), u32(b.x), u32(b.y)), 0.0);\n\
                 }} else if (a.z == 1.0) {{\n\
                     out = cosine_hemisphere(b.xy);\n\
                 }} else if (a.z == 2.0) {{\n\
                     out = distribution_sample(0u, u32(a.x), u32(a.y), b.xy);\n\
                 }} else {{\n\
                     out = vec3<f32>(distribution_pdf(0u, u32(a.x), u32(a.y), b.xy), 0.0, 0.0);\n\
                 }}\n\
                 brdfx_values[i] = vec4<f32>(out, 0.0);\n\
             }}\n"
        );
        let kernel = EvalKernel::from_source(
            ctx,
            "sampling probe",
            "probe",
            wgpu::ShaderSource::Wgsl(source.into()),
        )
        .unwrap();
        let mut block = [0.0f32; 64];
        block[..table.len()].copy_from_slice(table);
        Some(
            kernel
                .evaluate(ctx, bytemuck::cast_slice(&block), probes)
                .unwrap(),
        )
    }

    #[test]
    fn random_pairs_are_the_cores_bit_for_bit() {
        let keys: Vec<[u32; 4]> = (0..4096u32)
            .map(|k| [k % 7, k * 31 % 1000, k, k % 5])
            .chain([
                [16_777_215, 16_777_215, 16_777_215, 16_777_215],
                [0, 0, 0, 0],
            ])
            .collect();
        let probes: Vec<(Vec3, Vec3)> = keys
            .iter()
            .map(|k| {
                (
                    Vec3::new(k[0] as f32, k[1] as f32, 0.0),
                    Vec3::new(k[2] as f32, k[3] as f32, 0.0),
                )
            })
            .collect();
        let Some(gpu) = probe(&[], &probes) else {
            return;
        };
        for (k, g) in keys.iter().zip(gpu) {
            let cpu = uniform_pair(k[0], k[1], k[2], k[3]);
            assert_eq!([g.x, g.y], cpu, "{k:?}");
        }
    }

    #[test]
    fn the_cosine_warp_matches_the_core() {
        let us: Vec<[f32; 2]> = (0..1000)
            .map(|k| uniform_pair(1, 2, k, 0))
            .chain([[0.0, 0.0], [1.0, 1.0], [0.5, 0.5], [0.0, 1.0]])
            .collect();
        let probes: Vec<(Vec3, Vec3)> = us
            .iter()
            .map(|u| (Vec3::new(0.0, 0.0, 1.0), Vec3::new(u[0], u[1], 0.0)))
            .collect();
        let Some(gpu) = probe(&[], &probes) else {
            return;
        };
        for (u, g) in us.iter().zip(gpu) {
            // z = √(1 − |d|²) magnifies rounding at the disc's rim, so compare z².
            let cpu = cosine_hemisphere(*u);
            let close = (g.truncate() - cpu.truncate()).abs().max_element() < 2e-6
                && (g.z * g.z - cpu.z * cpu.z).abs() < 4e-6;
            assert!(close, "{u:?}: {g} vs {cpu}");
        }
    }

    #[test]
    fn distribution_sampling_and_density_match_the_core() {
        // A 5 × 4 grid with empty cells and an empty row.
        let (w, h) = (5usize, 4usize);
        let values: Vec<f32> = (0..w * h)
            .map(|i| {
                if i / w == 2 {
                    0.0
                } else {
                    ((i * 7) % 6) as f32
                }
            })
            .collect();
        let d = Distribution2D::new(&values, w, h);
        let table = distribution_table(&d);
        assert_eq!(table.len(), h + 1 + h * (w + 1));
        let us: Vec<[f32; 2]> = (0..2000)
            .map(|k| uniform_pair(9, 0, k, 0))
            .chain([[0.0, 0.0], [1.0, 1.0]])
            .collect();
        let size = Vec3::new(w as f32, h as f32, 0.0);
        let samples: Vec<(Vec3, Vec3)> = us
            .iter()
            .map(|u| (size.with_z(2.0), Vec3::new(u[0], u[1], 0.0)))
            .collect();
        let Some(gpu) = probe(&table, &samples) else {
            return;
        };
        let points: Vec<(Vec3, Vec3)> = gpu
            .iter()
            .map(|g| (size.with_z(3.0), Vec3::new(g.x, g.y, 0.0)))
            .collect();
        let densities = probe(&table, &points).expect("the GPU answered once");
        for ((u, g), pdf) in us.iter().zip(&gpu).zip(&densities) {
            let (p, cpu_pdf) = d.sample(*u);
            assert!(
                (Vec2::new(g.x, g.y) - p).abs().max_element() < 1e-5,
                "{u:?}: {g} vs {p}"
            );
            assert!(
                (g.z - cpu_pdf).abs() < 1e-4 * cpu_pdf,
                "{u:?}: {g} vs {cpu_pdf}"
            );
            assert_eq!(g.z, pdf.x, "sample and pdf agree on the GPU");
        }
    }
}
