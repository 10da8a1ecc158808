//! The GPU renderer under an environment light against the CPU renderer and the furnace.

use super::*;
use crate::context::test_context;
use brdfx_render::{RenderOptions, Sampling};

/// A sphere of `model` (with `set` lines) under `light` (TOML of one `[[light]]` table), at
/// `size`² pixels and `spp` samples.
fn sphere_scene(model_lines: &str, light: &str, size: u32, spp: u32) -> Scene {
    Scene::from_toml_str(&format!(
        "[camera]\nposition = [0.0, 0.0, 3.0]\nlook_at = [0.0, 0.0, 0.0]\nfov_y_degrees = 45.0\n\
         width = {size}\nheight = {size}\nsamples_per_pixel = {spp}\n\n\
         {light}\n\n[object]\nmesh = \"sphere\"\n\n[material]\n{model_lines}\n"
    ))
    .unwrap()
}

/// The covered pixels' mean difference `gpu − cpu` (red channel) and its standard error.
fn mean_difference(gpu: &Frame, cpu: &Frame) -> (f64, f64, usize) {
    let d: Vec<f64> = gpu
        .pixels
        .iter()
        .zip(&cpu.pixels)
        .map(|(g, c)| f64::from(g[0]) - f64::from(c[0]))
        .collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let variance = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt(), d.len())
}

#[test]
fn a_lambert_sphere_in_a_white_furnace_is_its_albedo() {
    let Some(ctx) = test_context() else {
        return;
    };
    let scene = sphere_scene(
        "specular_model = \"lambert\"\ndiffuse = [0.5, 0.25, 0.75]",
        "[[light]]\nkind = \"constant\"\nradiance = [1.0, 1.0, 1.0]",
        48,
        16,
    );
    for sampling in Sampling::ALL {
        let options = GpuRenderOptions { sampling, seed: 3 };
        let material = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
        let frame = render_gpu_with_options(ctx, &scene, &material, options).unwrap();
        // The central 10 × 10 pixels see the sphere (1600 samples: light sampling's
        // standard error is about 0.03ρ there); the corner sees the environment.
        let mut centre = [0.0f32; 3];
        for y in 19..29 {
            for x in 19..29 {
                for (sum, value) in centre.iter_mut().zip(frame.pixels[y * 48 + x]) {
                    *sum += value / 100.0;
                }
            }
        }
        assert_eq!(
            frame.pixels[0],
            [1.0, 1.0, 1.0],
            "{sampling}: the background"
        );
        for (value, rho) in centre.iter().zip([0.5, 0.25, 0.75]) {
            assert!((value - rho).abs() < 0.12 * rho, "{sampling}: {centre:?}");
        }
    }
}

#[test]
fn environment_lighting_matches_the_cpu_renderer_in_the_mean() {
    let Some(ctx) = test_context() else {
        return;
    };
    let scene = sphere_scene(
        "specular_model = \"ggx\"\ndiffuse = [0.2, 0.2, 0.2]\nparams = { alpha = 0.5 }",
        "[[light]]\nkind = \"sky\"",
        24,
        256,
    );
    for sampling in Sampling::ALL {
        let material = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
        let gpu = render_gpu_with_options(
            ctx,
            &scene,
            &material,
            GpuRenderOptions { sampling, seed: 1 },
        )
        .unwrap();
        let options = RenderOptions {
            sampling,
            seed: 1,
            ..RenderOptions::default()
        };
        let cpu = brdfx_render::render_with(&scene, options, &|_| {}).unwrap();
        let (mean, error, n) = mean_difference(&gpu, &cpu);
        assert!(
            mean.abs() < 4.0 * error + 1e-4,
            "{sampling}: mean difference {mean} over {n} pixels, standard error {error}"
        );
        if sampling == Sampling::Light {
            // The same random numbers drive the same estimator: pixel for pixel.
            assert!(error < 1e-2, "{sampling}: {error}");
        }
    }
}
