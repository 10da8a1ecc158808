use super::*;
use crate::context::test_context;
use brdfx_core::models::REGISTRY;

/// Mean and 99.9th percentile of the absolute 8-bit differences of two frames' sRGB images.
fn image_difference(a: &Frame, b: &Frame, exposure: f32) -> (f64, u8) {
    let (a, b) = (a.to_srgb8(exposure), b.to_srgb8(exposure));
    let mut differences: Vec<u8> = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .collect();
    let mean = differences.iter().map(|&d| f64::from(d)).sum::<f64>() / differences.len() as f64;
    differences.sort_unstable();
    let p999 = differences[(differences.len() as f64 * 0.999) as usize];
    (mean, p999)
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
        let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
        let gpu = render_gpu(ctx, &scene).unwrap_or_else(|e| panic!("{}: {e}", info.id));
        let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
        let image = gpu.to_srgb8(scene.output.exposure);
        let lit = image
            .as_raw()
            .chunks(3)
            .filter(|p| p.iter().any(|&c| c > 8))
            .count();
        assert!(lit > 2_000, "{}: only {lit} lit pixels", info.id);
        eprintln!("{}: {lit} lit pixels; ", info.id);
        eprintln!(
            "{}: mean {mean:.4}/255, 99.9th percentile {p999}/255",
            info.id
        );
        if mean >= 0.5 || p999 >= 2 {
            failures.push(format!("{}: mean {mean:.4}, p99.9 {p999}", info.id));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn shadows_and_several_samples() {
    let Some(ctx) = test_context() else {
        return;
    };
    let mut scene = Scene::default_teapot();
    scene.camera.width = 96;
    scene.camera.height = 64;
    scene.output.shadows = true;
    let err = render_gpu(ctx, &scene).unwrap_err().to_string();
    assert!(err.contains("shadows"), "{err}");
    scene.output.shadows = false;
    scene.samples_per_pixel = 4;
    let cpu = brdfx_render::render(&scene, &|_| {}).unwrap();
    let gpu = render_gpu(ctx, &scene).unwrap();
    let (mean, p999) = image_difference(&cpu, &gpu, scene.output.exposure);
    assert!(mean < 0.5 && p999 < 2, "mean {mean}, p99.9 {p999}");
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
