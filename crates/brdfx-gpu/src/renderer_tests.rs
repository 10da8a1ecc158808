use super::*;
use crate::context::test_context;
use brdfx_core::models::REGISTRY;

/// Mean and 99.9th percentile of the absolute 8-bit differences of two frames' sRGB images.
fn image_difference(a: &Frame, b: &Frame, exposure: f32) -> (f64, u8) {
    let all: Vec<usize> = (0..a.pixels.len()).collect();
    difference_over(a, b, exposure, &all)
}

/// Mean and 99.9th percentile of the absolute 8-bit differences of two frames' sRGB images
/// over the channels of `pixels`.
fn difference_over(a: &Frame, b: &Frame, exposure: f32, pixels: &[usize]) -> (f64, u8) {
    let (a, b) = (a.to_srgb8(exposure), b.to_srgb8(exposure));
    let (a, b) = (a.as_raw(), b.as_raw());
    let mut differences: Vec<u8> = pixels
        .iter()
        .flat_map(|&i| 3 * i..3 * i + 3)
        .map(|k| a[k].abs_diff(b[k]))
        .collect();
    assert!(!differences.is_empty(), "no pixels to compare");
    let mean = differences.iter().map(|&d| f64::from(d)).sum::<f64>() / differences.len() as f64;
    differences.sort_unstable();
    let p999 = differences[(differences.len() as f64 * 0.999) as usize];
    (mean, p999)
}

/// The CPU renderer's image of `scene` and its silhouette: the pixels the object covers
/// (any sample, from the renderer's coverage buffer).
fn cpu_render_and_silhouette(scene: &Scene) -> (Frame, Vec<usize>) {
    let options = brdfx_render::RenderOptions {
        aux: true,
        ..Default::default()
    };
    let frame = brdfx_render::render_with(scene, options, &|_| {}).unwrap();
    let coverage = &frame
        .aux
        .as_ref()
        .expect("aux buffers were asked for")
        .coverage;
    let silhouette = (0..coverage.len()).filter(|&i| coverage[i] > 0.0).collect();
    (frame, silhouette)
}

/// The figures README.md publishes for `brdfx render --gpu` against the CPU image on lavapipe,
/// over the object's silhouette (the black background would dilute a regression): the mean
/// absolute 8-bit sRGB difference, in 1/255, of the teapot at 512² for every model (measured
/// at most 0.00020), of the shadowed teapot at 256² (measured at most 0.00358), and the 99.9th
/// percentile of both (measured 0).
const TEAPOT_MEAN: f64 = 0.0003;
const SHADOWED_TEAPOT_MEAN: f64 = 0.004;
const SILHOUETTE_P999: u8 = 0;

/// The pixels that shadows darken: those whose 8-bit sRGB value in `shadowed` is more than
/// 8/255 below `unshadowed` in some channel.
fn darkened_pixels(shadowed: &Frame, unshadowed: &Frame, exposure: f32) -> Vec<usize> {
    let (a, b) = (shadowed.to_srgb8(exposure), unshadowed.to_srgb8(exposure));
    a.as_raw()
        .chunks(3)
        .zip(b.as_raw().chunks(3))
        .enumerate()
        .filter(|(_, (a, b))| {
            a.iter()
                .zip(b.iter())
                .any(|(x, y)| y.saturating_sub(*x) > 8)
        })
        .map(|(i, _)| i)
        .collect()
}

/// How many of `pixels` are within 1/255 of each other in every 8-bit channel of `a` and `b`.
fn agreeing_pixels(a: &Frame, b: &Frame, exposure: f32, pixels: &[usize]) -> usize {
    let (a, b) = (a.to_srgb8(exposure), b.to_srgb8(exposure));
    let (a, b) = (a.as_raw(), b.as_raw());
    pixels
        .iter()
        .filter(|&&i| (3 * i..3 * i + 3).all(|k| a[k].abs_diff(b[k]) <= 1))
        .count()
}

#[test]
fn teapot_matches_the_cpu_renderer_for_every_model() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut failures = Vec::new();
    for info in REGISTRY {
        let mut scene = Scene::default_teapot();
        scene.set_model(info.id).unwrap();
        assert_eq!((scene.camera.width, scene.camera.height), (512, 512));
        let (cpu, silhouette) = cpu_render_and_silhouette(&scene);
        let gpu = render_gpu(ctx, &scene).unwrap_or_else(|e| panic!("{}: {e}", info.id));
        let (mean, p999) = difference_over(&cpu, &gpu, scene.output.exposure, &silhouette);
        let image = gpu.to_srgb8(scene.output.exposure);
        let lit = image
            .as_raw()
            .chunks(3)
            .filter(|p| p.iter().any(|&c| c > 8))
            .count();
        assert!(lit > 2_000, "{}: only {lit} lit pixels", info.id);
        eprintln!(
            "{}: {lit} lit pixels; over the {} silhouette pixels mean {mean:.5}/255, 99.9th percentile {p999}/255",
            info.id,
            silhouette.len()
        );
        if mean > TEAPOT_MEAN || p999 > SILHOUETTE_P999 {
            failures.push(format!("{}: mean {mean:.4}, p99.9 {p999}", info.id));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn shadowed_teapot_matches_the_cpu_renderer() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut failures = Vec::new();
    for id in ["lambert", "f416", "ggx", "ward_aniso"] {
        let mut scene = Scene::default_teapot();
        scene.set_model(id).unwrap();
        scene.set_size(256, 256).unwrap();
        let unshadowed = brdfx_render::render(&scene, &|_| {}).unwrap();
        scene.output.shadows = true;
        let (cpu, silhouette) = cpu_render_and_silhouette(&scene);
        let gpu = render_gpu(ctx, &scene).unwrap_or_else(|e| panic!("{id}: {e}"));
        let exposure = scene.output.exposure;
        let (mean, p999) = difference_over(&cpu, &gpu, exposure, &silhouette);
        // The silhouette's statistics would hide a wrong shadow this small: check its pixels.
        let darkened = darkened_pixels(&cpu, &unshadowed, exposure);
        let agreeing = agreeing_pixels(&cpu, &gpu, exposure, &darkened);
        eprintln!(
            "{id} with shadows: over the {} silhouette pixels mean {mean:.5}/255, 99.9th \
             percentile {p999}/255; {agreeing} of {} shadowed pixels agree",
            silhouette.len(),
            darkened.len()
        );
        if mean > SHADOWED_TEAPOT_MEAN
            || p999 > SILHOUETTE_P999
            || darkened.len() < 100
            || agreeing * 100 < darkened.len() * 99
        {
            failures.push(format!(
                "{id}: mean {mean:.4}, p99.9 {p999}, {agreeing} of {} shadowed pixels agree",
                darkened.len()
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// Shadows of a point and a directional light, four samples a pixel.
#[test]
fn shadows_and_several_samples() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut scene = Scene::default_teapot();
    scene.camera.width = 96;
    scene.camera.height = 64;
    scene.output.shadows = true;
    scene.lights.push(Light::Directional {
        direction: Vec3::new(-1.0, -0.6, -0.4),
        irradiance: Vec3::splat(1.5),
        shadows: None,
    });
    scene.samples_per_pixel = 4;
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu(ctx, &scene).unwrap();
    let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
    assert!(mean < 0.5 && p999 < 2, "mean {mean}, p99.9 {p999}");
}

/// An OBJ file of a unit sphere standing on a plane of half side 3 (the scene's one object).
fn sphere_on_a_plane_obj() -> String {
    let mut sphere = Mesh::sphere(1.0, 32, 16);
    for p in &mut sphere.positions {
        p.y += 1.5;
    }
    let plane = Mesh::plane(3.0, 4);
    let mut text = String::new();
    let mut first = 1;
    for mesh in [&sphere, &plane] {
        for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
            text += &format!("v {} {} {}\nvn {} {} {}\n", p.x, p.y, p.z, n.x, n.y, n.z);
        }
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| i as usize + first);
            text += &format!("f {a}//{a} {b}//{b} {c}//{c}\n");
        }
        first += mesh.positions.len();
    }
    text
}

#[test]
fn a_sphere_shadows_the_plane_under_it() {
    let Some(ctx) = test_context() else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("brdfx-gpu-shadow-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let obj = dir.join("sphere_on_a_plane.obj");
    std::fs::write(&obj, sphere_on_a_plane_obj()).unwrap();
    let mut scene = Scene::default_teapot();
    scene.set_model("lambert").unwrap();
    scene.set_size(128, 128).unwrap();
    scene.set_mesh(obj.to_str().unwrap());
    scene.camera.position = Vec3::new(0.0, 6.0, 5.0);
    scene.camera.look_at = Vec3::new(0.0, 0.5, 0.0);
    let light = |shadows| Light::Point {
        position: Vec3::new(2.0, 6.0, -1.0),
        intensity: Vec3::splat(40.0),
        shadows: Some(shadows),
    };
    scene.lights = vec![light(true)];
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu(ctx, &scene).unwrap();
    let exposure = scene.output.exposure;
    let (mean, p999) = image_difference(&cpu, &gpu, exposure);
    eprintln!("sphere on a plane: mean {mean:.4}/255, 99.9th percentile {p999}/255");
    assert!(mean < 0.5 && p999 < 2, "mean {mean}, p99.9 {p999}");
    // The one light is hidden there, so the pixels the shadow darkens are black on both.
    scene.lights = vec![light(false)];
    let unshadowed = brdfx_render::render(&scene, &|_| {}).unwrap();
    let darkened = darkened_pixels(&cpu, &unshadowed, exposure);
    let black = |frame: &Frame| {
        darkened
            .iter()
            .filter(|&&i| frame.pixels[i] == [0.0; 3])
            .count()
    };
    let (black_cpu, black_gpu) = (black(&cpu), black(&gpu));
    eprintln!(
        "sphere on a plane: {} shadowed pixels, black: {black_cpu} on the CPU, {black_gpu} on the GPU",
        darkened.len()
    );
    assert!(
        darkened.len() > 1000,
        "only {} shadowed pixels",
        darkened.len()
    );
    assert_eq!(black_cpu, darkened.len());
    assert!(
        black_gpu * 100 >= darkened.len() * 99,
        "{black_gpu} of {} shadowed pixels black on the GPU",
        darkened.len()
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn brdf_files_render_like_built_in_models() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut scene = Scene::default_teapot();
    scene.camera.width = 256;
    scene.camera.height = 256;
    // blinn_phong.brdf with its normalisation off is `blinn` with the file's colours.
    let file = BrdfFile::load(format!(
        "{}/testdata/blinn_phong.brdf",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    scene.set_model("blinn").unwrap();
    scene.material.set_param("diffuse", "0.1,0.2,0.3").unwrap();
    scene.material.set_param("specular", "1").unwrap();
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu_with(ctx, &scene, &RenderMaterial::File(&file, &file.defaults())).unwrap();
    let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
    assert!(
        mean < 0.5 && p999 < 2,
        "blinn_phong.brdf: mean {mean}, p99.9 {p999}"
    );
    // An exported model renders as the model itself.
    scene.set_model("ward_aniso").unwrap();
    let text = crate::brdf_file::export_brdf("ward_aniso", scene.material.values()).unwrap();
    let exported = BrdfFile::parse("ward_aniso.brdf", &text).unwrap();
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu_with(
        ctx,
        &scene,
        &RenderMaterial::File(&exported, &exported.defaults()),
    )
    .unwrap();
    let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
    assert!(
        mean < 0.5 && p999 < 2,
        "ward_aniso.brdf: mean {mean}, p99.9 {p999}"
    );
}

/// The largest absolute difference of two frames, relative to the largest value of `a`.
fn relative_difference(a: &Frame, b: &Frame) -> f32 {
    let peak = a
        .pixels
        .iter()
        .flatten()
        .fold(0.0f32, |m, &x| m.max(x.abs()));
    let worst = a
        .pixels
        .iter()
        .flatten()
        .zip(b.pixels.iter().flatten())
        .fold(0.0f32, |m, (x, y)| m.max((x - y).abs()));
    worst / peak.max(f32::MIN_POSITIVE)
}

/// Tiles, mesh chunks and light passes change nothing: the shadowed teapot with three lights
/// and two samples, drawn whole and in pieces of 37 pixels, 2 lights and 500 triangles.
#[test]
fn tiles_mesh_chunks_and_light_passes_give_the_same_image() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut scene = Scene::default_teapot();
    scene.set_size(100, 70).unwrap();
    scene.output.shadows = true;
    scene.samples_per_pixel = 2;
    for k in 0..2 {
        scene.lights.push(Light::Point {
            position: Vec3::new(-3.0 + 6.0 * k as f32, 4.0, 3.0),
            intensity: Vec3::splat(8.0),
            shadows: None,
        });
    }
    let material = RenderMaterial::Builtin(scene.material.model(), scene.material.values());
    let whole = render_gpu_with(ctx, &scene, &material).unwrap();
    let pieces = Chunking {
        tile: 37,
        lights: 2,
        triangles: 500,
    };
    let split = render_chunked(ctx, &scene, &material, pieces).unwrap();
    let difference = relative_difference(&whole, &split);
    let (mean, p999) = image_difference(&whole, &split, scene.output.exposure);
    eprintln!("split render: {difference:e} relative, mean {mean:.4}/255, p99.9 {p999}/255");
    assert!(mean < 0.05 && p999 <= 1, "mean {mean}, p99.9 {p999}");
    assert!(Chunking::for_device(ctx).tile <= MAX_TILE);
}

/// 30 000 lights (beyond lavapipe's loop cap of 21 845 in one pass) are as bright as on the
/// CPU.
#[test]
fn thirty_thousand_lights_match_the_cpu() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut scene = Scene::default_teapot();
    scene.set_model("lambert").unwrap();
    scene.set_size(24, 24).unwrap();
    let light = scene.lights[0];
    scene.lights = vec![light; 30_000];
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu(ctx, &scene).unwrap();
    let sum = |f: &Frame| {
        f.pixels
            .iter()
            .flatten()
            .map(|&x| f64::from(x))
            .sum::<f64>()
    };
    let ratio = sum(&gpu) / sum(&cpu);
    eprintln!("30 000 lights: GPU/CPU brightness {ratio}");
    assert!((ratio - 1.0).abs() < 1e-3, "GPU/CPU brightness {ratio}");
}

/// A narrow field of view: the CPU and the GPU agree down to 1e-3 degrees.
#[test]
fn narrow_fields_of_view_agree_with_the_cpu() {
    let Some(ctx) = test_context() else {
        return;
    };
    for fov in [1.0f32, 1e-2, 1e-3] {
        let mut scene = Scene::default_teapot();
        scene.set_size(48, 48).unwrap();
        scene.camera.projection =
            brdfx_render::camera::Projection::Perspective { fov_y_degrees: fov };
        let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
        let gpu = render_gpu(ctx, &scene).unwrap();
        let lit = |f: &Frame| f.pixels.iter().filter(|p| p[0] > 0.0).count();
        let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
        eprintln!(
            "fov {fov}°: {} lit on the CPU, {} on the GPU; mean {mean:.4}/255, p99.9 {p999}/255",
            lit(&cpu),
            lit(&gpu)
        );
        assert!(lit(&gpu) * 100 >= lit(&cpu) * 99, "fov {fov}");
        assert!(mean < 1.0, "fov {fov}: mean {mean}");
    }
    // Narrower than the rasteriser resolves (a quarter of the image lit at 1e-30°): refused.
    let mut scene = Scene::default_teapot();
    scene.camera.projection = brdfx_render::camera::Projection::Perspective {
        fov_y_degrees: 1e-30,
    };
    let err = render_gpu(ctx, &scene).unwrap_err().to_string();
    assert!(
        err.contains("fov_y_degrees") && !err.contains('\n'),
        "{err}"
    );
}

/// Requests beyond a device limit are refused with one line naming the limit.
#[test]
fn limits_are_checked_before_anything_is_made() {
    let Some(ctx) = test_context() else {
        return;
    };
    let side = ctx.limits.max_texture_dimension_2d + 1;
    let err = ctx.check_texture("colour target", side, 1).unwrap_err();
    let message = err.to_string();
    assert!(message.contains("max_texture_dimension_2d") && message.contains(&side.to_string()));
    let bytes = ctx.limits.max_storage_buffer_binding_size + 4;
    let err = ctx
        .buffer("mesh chunk", bytes, wgpu::BufferUsages::STORAGE)
        .unwrap_err();
    assert!(matches!(err, GpuError::Limit(_)), "{err}");
    assert!(
        err.to_string().contains("max_storage_buffer_binding_size"),
        "{err}"
    );
    assert!(!err.to_string().contains('\n'));
    // A copy past a buffer's end is refused, as is an invalid command, never a panic.
    let small = ctx
        .buffer("small", 16, wgpu::BufferUsages::COPY_SRC)
        .unwrap();
    let err = ctx.read_buffer(&small, 64).unwrap_err();
    assert!(!err.to_string().contains('\n'), "{err}");
    let target = ctx
        .buffer("target", 16, wgpu::BufferUsages::COPY_DST)
        .unwrap();
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    encoder.copy_buffer_to_buffer(&small, 0, &target, 0, 64);
    let err = ctx.submit("an invalid copy", encoder).unwrap_err();
    eprintln!("{err}");
    assert!(err.to_string().contains("an invalid copy") && !err.to_string().contains('\n'));
    // The context still works afterwards.
    assert!(ctx.read_buffer(&small, 16).is_ok());
}
