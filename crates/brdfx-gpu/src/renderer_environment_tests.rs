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

/// The mean difference `gpu − cpu` over every pixel and channel, and its standard error.
fn mean_difference(gpu: &Frame, cpu: &Frame) -> (f64, f64, usize) {
    let d: Vec<f64> = gpu
        .pixels
        .iter()
        .zip(&cpu.pixels)
        .flat_map(|(g, c)| (0..3).map(move |k| f64::from(g[k]) - f64::from(c[k])))
        .collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let variance = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (variance / n).sqrt(), d.len())
}

/// A pixel agrees when each of its three channels is within 0.5 % of the CPU's (or 5e-5
/// absolute, for a channel darker than 0.01).
const PIXEL_TOLERANCE: f32 = 5e-3;

/// At most one pixel in this many inside the rim may differ by more than [`PIXEL_TOLERANCE`]
/// (the README's figure; measured on lavapipe: at most 1 of the 216 pixels, for each model
/// and strategy).
const DIFFERING_PIXELS_ONE_IN: usize = 100;

/// The pixels of a `size`² image within `radius` pixels of its centre, and how many of them
/// differ in any channel by more than [`PIXEL_TOLERANCE`].
fn interior_agreement(gpu: &Frame, cpu: &Frame, size: usize, radius: f32) -> (usize, usize) {
    let centre = size as f32 / 2.0;
    let mut inside = 0;
    let mut differing = 0;
    for (i, (g, c)) in gpu.pixels.iter().zip(&cpu.pixels).enumerate() {
        let (x, y) = ((i % size) as f32 + 0.5, (i / size) as f32 + 0.5);
        if (x - centre).hypot(y - centre) < radius {
            inside += 1;
            let differs =
                (0..3).any(|k| (g[k] - c[k]).abs() > PIXEL_TOLERANCE * c[k].abs().max(0.01));
            differing += usize::from(differs);
        }
    }
    (inside, differing)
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

/// Both renderers draw the same random numbers, the light strategy from the same map and the
/// BRDF strategy from the same sampling plan, so every strategy agrees pixel for pixel (to
/// the rasteriser's and the ray tracer's slightly different shading points), not only in the
/// mean: for a microfacet model, the exact cosine-power sampler of `f416` and a tabulated
/// sampler.
#[test]
fn environment_lighting_matches_the_cpu_renderer_pixel_for_pixel() {
    let Some(ctx) = test_context() else {
        return;
    };
    for material in [
        "specular_model = \"ggx\"\ndiffuse = [0.2, 0.2, 0.2]\nparams = { alpha = 0.5 }",
        "specular_model = \"f416\"\ndiffuse = [0.1, 0.1, 0.1]\nparams = { n = 300 }",
        "specular_model = \"beard_maxwell\"",
    ] {
        let scene = sphere_scene(material, "[[light]]\nkind = \"sky\"", 24, 256);
        for sampling in Sampling::ALL {
            let model = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
            let gpu = render_gpu_with_options(
                ctx,
                &scene,
                &model,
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
            let label = scene.material.model().id;
            assert!(
                mean.abs() < 4.0 * error + 1e-4,
                "{label} {sampling}: mean difference {mean} over {n} pixels, standard error {error}"
            );
            // The same random numbers drive the same estimator: pixel for pixel inside the
            // sphere's rim (on the rim the rasteriser's and the ray tracer's shading points
            // differ, whatever the strategy), but for a rare pixel where a rounding difference
            // turns one of 256 draws into the sun or out of it (in any of the three channels).
            let (inside, differing) = interior_agreement(&gpu, &cpu, 24, 8.5);
            assert!(
                differing * DIFFERING_PIXELS_ONE_IN <= inside,
                "{label} {sampling}: {differing} of {inside} pixels inside the rim differ by more than 0.5 % in a channel"
            );
        }
    }
}

/// Measured data on the GPU (the MERL table in a storage buffer, the tabulated sampler's
/// tables in the distribution table) render as the CPU renders them: a sphere of GGX data
/// under the sky, pixel for pixel inside the rim.
#[test]
fn measured_data_render_on_the_gpu_as_on_the_cpu() {
    let Some(ctx) = test_context() else {
        return;
    };
    let info = brdfx_core::models::lookup("ggx").unwrap();
    let mut values = info.defaults();
    values.set_text("alpha", "0.3").unwrap();
    values.set_text("diffuse", "0.2").unwrap();
    let table = brdfx_core::measured::tabulate(info.instantiate(&values).unwrap().as_ref());
    let measured = brdfx_core::measured::Measured::new(
        std::sync::Arc::new(table),
        brdfx_core::measured::Interpolation::Trilinear,
    );
    let scene = sphere_scene(
        "specular_model = \"ggx\"",
        "[[light]]\nkind = \"sky\"",
        24,
        64,
    );
    let (mesh, _) = scene.object.build_mesh().unwrap();
    let environment = scene.environment.as_ref().unwrap().build().unwrap();
    for sampling in [Sampling::Brdf, Sampling::Mis] {
        let gpu = render_gpu_with_options(
            ctx,
            &scene,
            &RenderMaterial::Measured(&measured),
            GpuRenderOptions { sampling, seed: 2 },
        )
        .unwrap();
        let options = RenderOptions {
            sampling,
            seed: 2,
            ..RenderOptions::default()
        };
        let cpu = brdfx_render::render_mesh(
            &scene,
            &mesh,
            &measured,
            Some(&environment),
            options,
            &|_| {},
        );
        let (inside, differing) = interior_agreement(&gpu, &cpu, 24, 8.5);
        assert!(
            differing * DIFFERING_PIXELS_ONE_IN <= inside,
            "{sampling}: {differing} of {inside} pixels inside the rim differ by more than 0.5 % in a channel"
        );
    }
}

#[test]
fn a_cached_render_is_the_uncached_render_whatever_changed_between_renders() {
    let Some(ctx) = test_context() else {
        return;
    };
    let sky = "[[light]]\nkind = \"sky\"";
    let point =
        "[[light]]\nkind = \"point\"\nposition = [2.0, 2.0, 3.0]\nintensity = [9.0, 9.0, 9.0]";
    let ggx = "specular_model = \"ggx\"\nparams = { alpha = 0.3 }";
    // Each step changes one thing the cache keys on: the seed, a value, the model, the light,
    // the strategy, and back to the first scene.
    let steps = [
        (ggx, sky, Sampling::Mis, 1),
        (ggx, sky, Sampling::Mis, 2),
        (
            "specular_model = \"ggx\"\nparams = { alpha = 0.6 }",
            sky,
            Sampling::Mis,
            2,
        ),
        ("specular_model = \"beard_maxwell\"", sky, Sampling::Brdf, 2),
        (ggx, point, Sampling::Mis, 2),
        (ggx, sky, Sampling::Light, 2),
        (ggx, sky, Sampling::Mis, 1),
    ];
    let mut cache = RenderCache::default();
    for (k, (material_lines, light, sampling, seed)) in steps.into_iter().enumerate() {
        let scene = sphere_scene(material_lines, light, 16, 2);
        let material = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
        let options = GpuRenderOptions { sampling, seed };
        let cached = render_gpu_cached(ctx, &mut cache, &scene, &material, options).unwrap();
        let fresh = render_gpu_with_options(ctx, &scene, &material, options).unwrap();
        assert_eq!(cached.pixels, fresh.pixels, "step {k}");
        assert!(cached.pixels.iter().flatten().any(|&x| x > 0.0), "step {k}");
    }
}
