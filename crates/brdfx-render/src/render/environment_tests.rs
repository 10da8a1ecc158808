//! End-to-end tests of image-based lighting: furnaces, agreement of the strategies,
//! determinism, progressive checkpoints, the background.

use super::*;
use crate::camera::Projection;
use crate::environment::{Environment, EnvironmentSource, Sky};
use crate::scene::MeshSource;
use brdfx_core::albedo::directional_albedo;
use glam::Vec3;

fn quiet(_: f32) {}

fn options(sampling: Sampling) -> RenderOptions {
    RenderOptions {
        aux: true,
        sampling,
        seed: 7,
        ..Default::default()
    }
}

/// A unit sphere seen from `+Z`, `size²` pixels, `spp` samples, no point lights, model `id`.
fn sphere_scene(id: &str, size: u32, spp: u32, source: EnvironmentSource) -> Scene {
    let mut scene = Scene::default_teapot();
    scene.set_mesh("sphere");
    scene.set_model(id).unwrap();
    scene.set_size(size, size).unwrap();
    scene.camera.position = Vec3::new(0.0, 0.0, 5.0);
    scene.camera.look_at = Vec3::ZERO;
    scene.samples_per_pixel = spp;
    scene.lights.clear();
    scene.environment = Some(Environment::new(source));
    scene
}

/// Mean and standard error of `values`.
fn mean_and_error(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// The pixels the object covers entirely.
fn covered(frame: &Frame) -> Vec<usize> {
    let cov = &frame.aux.as_ref().unwrap().coverage;
    (0..cov.len()).filter(|&k| cov[k] > 0.999).collect()
}

/// White furnace: a Lambert sphere of albedo ρ under radiance 1 renders ρ in every covered
/// pixel, for every strategy, with and without shadows (the sphere is convex).
#[test]
fn lambert_furnace_renders_the_albedo() {
    let rho = Vec3::new(0.2, 0.5, 0.8);
    for shadows in [false, true] {
        for sampling in Sampling::ALL {
            let mut scene =
                sphere_scene("lambert", 20, 256, EnvironmentSource::Constant(Vec3::ONE));
            scene.object.tessellation = 32;
            scene.output.shadows = shadows;
            scene
                .material
                .set_colour_if_present("diffuse", rho.to_array())
                .unwrap();
            let frame = render_with(&scene, options(sampling), &quiet).unwrap();
            let pixels = covered(&frame);
            assert!(pixels.len() > 150, "{}", pixels.len());
            for c in 0..3 {
                let values: Vec<f64> = pixels.iter().map(|&k| frame.pixels[k][c] as f64).collect();
                let (mean, error) = mean_and_error(&values);
                let expected = rho[c] as f64;
                // Light sampling of a constant map: per-sample standard deviation ≈ 1.3 ρ.
                let per_pixel = 1.3 * expected / 16.0;
                let context = format!("{sampling}, shadows {shadows}, channel {c}");
                if sampling == Sampling::Brdf {
                    // Cosine sampling of a Lambert BRDF has zero variance; with shadows, the
                    // facets hide a sliver of directions the smooth normal sees (< 1 %).
                    let tolerance = if shadows { 1e-2 } else { 1e-4 };
                    for v in &values {
                        assert!(
                            (v - expected).abs() < tolerance * expected,
                            "{context}: {v}"
                        );
                    }
                } else {
                    for v in &values {
                        assert!((v - expected).abs() < 5.0 * per_pixel, "{context}: {v}");
                    }
                }
                let bias = if shadows { 1e-2 } else { 2e-3 };
                assert!(
                    (mean - expected).abs() < 5.0 * error + bias * expected,
                    "{context}: mean {mean} ± {error}, expected {expected}"
                );
            }
        }
    }
}

/// GGX (α = 0.5, no diffuse term) on a plane under radiance 1 renders its directional albedo
/// (with its Schlick Fresnel), integrated here independently by `brdfx_core::albedo`.
#[test]
fn ggx_furnace_renders_its_directional_albedo() {
    for theta_degrees in [0.0f32, 45.0, 70.0] {
        let theta = theta_degrees.to_radians();
        let mut scene = sphere_scene("ggx", 16, 128, EnvironmentSource::Constant(Vec3::ONE));
        scene.set_mesh("plane");
        scene.object.scale = 2.0;
        scene.set_param("alpha", "0.5").unwrap();
        scene
            .material
            .set_colour_if_present("diffuse", [0.0; 3])
            .unwrap();
        scene.camera.position = 5.0 * Vec3::new(0.0, theta.cos(), theta.sin());
        scene.camera.up = if theta_degrees == 0.0 {
            Vec3::NEG_Z
        } else {
            Vec3::Y
        };
        scene.camera.projection = Projection::Orthographic { height: 0.5 };
        let brdf = scene.material.build().unwrap();
        let v = Vec3::new(theta.sin(), 0.0, theta.cos());
        let expected = directional_albedo(brdf.as_ref(), v, 1 << 18).x as f64;
        for sampling in Sampling::ALL {
            let frame = render_with(&scene, options(sampling), &quiet).unwrap();
            let values: Vec<f64> = frame.pixels.iter().map(|p| p[0] as f64).collect();
            assert_eq!(
                covered(&frame).len(),
                values.len(),
                "the plane fills the frame"
            );
            let (mean, error) = mean_and_error(&values);
            assert!(
                (mean - expected).abs() < 5.0 * error + 2e-3 * expected,
                "θ = {theta_degrees}°, {sampling}: {mean} ± {error}, albedo {expected}"
            );
        }
    }
}

/// Under a sky with a sun, brdf, light and mis estimate the same image: the per-pixel
/// differences of any two strategies average to zero within five standard errors.
#[test]
fn strategies_agree_under_a_sky() {
    let sky = Sky {
        sun_radiance: Vec3::splat(60.0),
        sun_radius_degrees: 6.0,
        ..Sky::default()
    };
    for (id, alpha) in [("ggx", "0.3"), ("lambert", "")] {
        let mut scene = sphere_scene(id, 20, 64, EnvironmentSource::Sky(sky));
        if !alpha.is_empty() {
            scene.set_param("alpha", alpha).unwrap();
        }
        let frames: Vec<Frame> = Sampling::ALL
            .iter()
            .map(|&s| render_with(&scene, options(s), &quiet).unwrap())
            .collect();
        let pixels = covered(&frames[0]);
        for i in 0..3 {
            for j in 0..i {
                let d: Vec<f64> = pixels
                    .iter()
                    .map(|&k| (frames[i].pixels[k][1] - frames[j].pixels[k][1]) as f64)
                    .collect();
                let (mean, error) = mean_and_error(&d);
                assert!(
                    mean.abs() < 5.0 * error,
                    "{id}: {} vs {}: {mean} ± {error}",
                    Sampling::ALL[i],
                    Sampling::ALL[j]
                );
            }
        }
    }
}

#[test]
fn identical_bytes_with_one_and_many_threads_under_an_environment() {
    let mut scene = sphere_scene("f416", 40, 5, EnvironmentSource::Sky(Sky::default()));
    scene.output.shadows = true;
    scene.set_mesh("teapot");
    scene.object.tessellation = 4;
    let run = |threads: usize, seed: u32| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                render_with(
                    &scene,
                    RenderOptions {
                        seed,
                        ..options(Sampling::Mis)
                    },
                    &quiet,
                )
                .unwrap()
            })
    };
    let bits = |f: &Frame| -> Vec<u32> { f.pixels.iter().flatten().map(|c| c.to_bits()).collect() };
    let one = run(1, 3);
    for threads in [2, 5] {
        assert_eq!(bits(&one), bits(&run(threads, 3)), "{threads} threads");
    }
    assert_ne!(bits(&one), bits(&run(2, 4)), "the seed changes the noise");
}

/// The frame handed over at a checkpoint is the frame of that many samples, bit for bit.
#[test]
fn checkpoints_are_the_renders_of_fewer_samples() {
    let scene = sphere_scene("ggx", 16, 12, EnvironmentSource::Sky(Sky::default()));
    let prepared = PreparedScene::new(&scene).unwrap();
    let mut seen = Vec::new();
    let full = prepared.render_progressive(
        options(Sampling::Mis),
        &[1, 4, 12, 50],
        &mut |count, frame| seen.push((count, frame.pixels.clone())),
        &quiet,
    );
    assert_eq!(seen.iter().map(|s| s.0).collect::<Vec<_>>(), vec![1, 4, 12]);
    assert_eq!(seen[2].1, full.pixels);
    let mut four = scene.clone();
    four.samples_per_pixel = 4;
    let direct = render_with(&four, options(Sampling::Mis), &quiet).unwrap();
    assert_eq!(seen[1].1, direct.pixels);
}

/// Where the object is not, the camera sees the environment.
#[test]
fn the_background_is_the_environment() {
    let scene = sphere_scene("lambert", 16, 1, EnvironmentSource::Sky(Sky::default()));
    let prepared = PreparedScene::new(&scene).unwrap();
    let frame = prepared.render(options(Sampling::Mis), &quiet);
    let map = prepared.environment.as_ref().unwrap();
    let ray = scene.camera.pixel_centre_ray(0, 0);
    assert_eq!(frame.pixel(0, 0), map.radiance(ray.direction).to_array());
    assert_ne!(frame.pixel(0, 0), [0.0; 3]);
}

#[test]
fn point_lights_still_add_up_beside_an_environment() {
    let mut scene = sphere_scene("lambert", 16, 1, EnvironmentSource::Constant(Vec3::ZERO));
    let dark = render_with(&scene, options(Sampling::Mis), &quiet).unwrap();
    scene.lights.push(crate::scene::Light::Point {
        position: Vec3::new(0.0, 0.0, 4.0),
        intensity: Vec3::splat(9.0),
        shadows: None,
    });
    let lit = render_with(&scene, options(Sampling::Mis), &quiet).unwrap();
    assert_eq!(dark.pixel(8, 8), [0.0; 3]);
    assert!(lit.pixel(8, 8)[0] > 0.1);
    assert_eq!(scene.object.mesh, MeshSource::Sphere);
}

/// A scene file names an environment image relative to itself; a malformed image is one
/// line naming it.
#[test]
fn environment_files_load_relative_to_the_scene() {
    let dir = tempfile::tempdir().unwrap();
    let mut env = Frame::black(8, 4);
    env.pixels.iter_mut().for_each(|p| *p = [0.5, 0.5, 0.5]);
    env.save(&dir.path().join("sky.pfm"), 0.0).unwrap();
    let text = "[camera]\nwidth = 8\nheight = 8\n[object]\nmesh = \"sphere\"\n\
                [material]\nspecular_model = \"lambert\"\n\
                [[light]]\nkind = \"environment\"\nfile = \"sky.pfm\"\nscale = 2.0\n";
    let path = dir.path().join("scene.toml");
    std::fs::write(&path, text).unwrap();
    let scene = Scene::from_file(&path).unwrap();
    let prepared = PreparedScene::new(&scene).unwrap();
    let map = prepared.environment.as_ref().unwrap();
    assert_eq!(map.size(), (8, 4));
    assert_eq!(map.radiance(Vec3::X), Vec3::ONE);
    std::fs::write(dir.path().join("sky.pfm"), b"PF\n8 4\n-1.0\n").unwrap();
    let scene = Scene::from_file(&path).unwrap();
    let err = PreparedScene::new(&scene).err().unwrap().to_string();
    assert!(
        err.contains("sky.pfm") && err.contains("needs 384 bytes"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1);
}
