//! Every view drawn headless through egui's wgpu renderer (lavapipe in CI), and the lit
//! sphere's pixels against the CPU renderer's image of the same sphere.

use brdfx_explorer::ExplorerApp;
use brdfx_explorer::entry::BrdfEntry;
use brdfx_explorer::gpu::SharedGpu;
use brdfx_explorer::lit::{Device, LitImage};
use brdfx_explorer::screenshot::render_view;
use brdfx_explorer::views::lit_sphere::sphere_scene;
use brdfx_explorer::views::view_names;

fn gpu_or_skip() -> bool {
    let available = brdfx_gpu::skips::adapter_available();
    if !available {
        brdfx_gpu::skips::record_skipped_gpu_test();
    }
    available
}

/// The standard deviation of the pixels' grey levels: 0 for a blank image.
fn spread(image: &image::RgbaImage) -> f64 {
    let grey: Vec<f64> = image
        .pixels()
        .map(|p| f64::from(p[0]) + f64::from(p[1]) + f64::from(p[2]))
        .collect();
    standard_deviation(&grey)
}

/// The golden screenshots, one per view: `f416` and `ggx` at 640 × 420, made on Mesa's
/// lavapipe (software Vulkan), which CI runs.
const SNAPSHOTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/snapshots");

/// A pixel differs from its golden one when a channel is off by more than this (of 255).
const PIXEL_TOLERANCE: u8 = 24;

/// The share of pixels that may differ (anti-aliased text edges and rounding).
const DIFFERING_SHARE: f64 = 0.002;

/// How many pixels of `image` differ from `golden`.
fn differing_pixels(image: &image::RgbaImage, golden: &image::RgbaImage) -> usize {
    image
        .pixels()
        .zip(golden.pixels())
        .filter(|(a, b)| {
            a.0.iter()
                .zip(b.0.iter())
                .any(|(x, y)| x.abs_diff(*y) > PIXEL_TOLERANCE)
        })
        .count()
}

/// Whether `adapter` (its description) is Mesa's lavapipe, where the goldens were drawn.
fn is_lavapipe(adapter: &str) -> bool {
    adapter.contains("llvmpipe")
}

/// Says on standard error, past the test harness's capture (as `brdfx_gpu::skips` does), that
/// `count` golden comparisons were skipped on `adapter`.
fn report_skipped_comparisons(count: usize, adapter: &str) {
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "brdfx: {count} golden screenshot comparison(s) SKIPPED: the adapter is '{adapter}', \
         not lavapipe (llvmpipe), on which the goldens were drawn; each view was still \
         checked to be a picture"
    );
}

/// Every view, drawn headless, is a picture (not blank) and, on lavapipe, the picture of its
/// golden screenshot: a change that moves a control, a curve or the lit image fails here.
/// On lavapipe (what CI has) the comparison cannot be skipped; on any other adapter the
/// pictures differ in rasterisation and text rendering, so the comparisons are skipped,
/// counted and reported on standard error, and the test passes, `BRDFX_REQUIRE_GPU=1`
/// included (a GPU was found). `BRDFX_UPDATE_SNAPSHOTS=1` writes the goldens again (look at
/// them before committing).
#[test]
fn every_view_renders_its_golden_picture_headless() {
    if !gpu_or_skip() {
        return;
    }
    let adapter = SharedGpu::default()
        .context()
        .map(|c| c.adapter_description())
        .unwrap_or_default();
    let on_lavapipe = is_lavapipe(&adapter);
    let update = std::env::var_os("BRDFX_UPDATE_SNAPSHOTS").is_some();
    let dir = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    let mut skipped = 0;
    for view in view_names() {
        let app = ExplorerApp::new(&["f416".to_string(), "ggx".to_string()]);
        let image = render_view(app, view, 640, 420).unwrap_or_else(|e| panic!("{view}: {e}"));
        assert_eq!(image.dimensions(), (640, 420), "{view}");
        let s = spread(&image);
        assert!(s > 5.0, "{view}: the picture is blank (spread {s})");
        let golden_path = std::path::Path::new(SNAPSHOTS).join(format!("{view}.png"));
        if update {
            std::fs::create_dir_all(SNAPSHOTS).unwrap();
            image.save(&golden_path).unwrap();
            continue;
        }
        if !on_lavapipe {
            skipped += 1;
            continue;
        }
        let golden = image::open(&golden_path)
            .unwrap_or_else(|e| panic!("{}: {e}", golden_path.display()))
            .to_rgba8();
        assert_eq!(golden.dimensions(), image.dimensions(), "{view}");
        let differing = differing_pixels(&image, &golden);
        let allowed = (DIFFERING_SHARE * f64::from(640 * 420)) as usize;
        if differing > allowed {
            let actual = dir.path().join(format!("{view}.png"));
            image.save(&actual).unwrap();
            failures.push(format!(
                "{view}: {differing} pixels differ from {} (at most {allowed})",
                golden_path.display()
            ));
        }
    }
    if skipped > 0 {
        report_skipped_comparisons(skipped, &adapter);
    }
    if !failures.is_empty() {
        let kept = dir.keep();
        panic!(
            "{}\nthe pictures drawn are in {}; BRDFX_UPDATE_SNAPSHOTS=1 accepts them",
            failures.join("\n"),
            kept.display()
        );
    }
}

#[test]
fn a_changed_picture_fails_its_golden_comparison() {
    let golden = image::RgbaImage::from_pixel(100, 100, image::Rgba([10, 20, 30, 255]));
    let mut changed = golden.clone();
    assert_eq!(differing_pixels(&changed, &golden), 0);
    for x in 0..100 {
        changed.put_pixel(x, 50, image::Rgba([10, 20, 30 + PIXEL_TOLERANCE + 1, 255]));
        changed.put_pixel(x, 51, image::Rgba([10, 20, 30 + PIXEL_TOLERANCE, 255]));
    }
    assert_eq!(differing_pixels(&changed, &golden), 100);
}

#[test]
fn an_unknown_view_or_size_is_refused() {
    let app = ExplorerApp::new(&[]);
    let e = render_view(app, "nope", 10, 10).unwrap_err();
    assert!(
        e.contains("unknown view 'nope'") && e.contains("lit-sphere"),
        "{e}"
    );
    let app = ExplorerApp::new(&[]);
    assert!(
        render_view(app, "polar", 0, 10)
            .unwrap_err()
            .contains("outside")
    );
}

#[test]
fn the_lit_sphere_on_the_gpu_matches_the_cpu_renderer() {
    if !gpu_or_skip() {
        return;
    }
    let gpu = SharedGpu::default();
    for model in ["ggx", "f416", "lambert"] {
        let mut entry = BrdfEntry::open(model, [0, 0, 0]).unwrap();
        let scene = sphere_scene(40.0, 120.0, 128);
        let mut image = LitImage::default();
        image
            .update(
                "k".into(),
                &scene,
                &mut entry,
                &gpu,
                brdfx_render::Sampling::Mis,
                false,
            )
            .unwrap();
        assert_eq!(
            image.device,
            Some(Device::Gpu),
            "{model} was not drawn on the GPU"
        );
        let gpu_pixels = image.frame().to_srgb8(0.0);
        let brdf = entry.reflectance(&gpu).unwrap();
        let (mesh, _) = scene.object.build_mesh().unwrap();
        let cpu = brdfx_render::render_mesh(
            &scene,
            &mesh,
            brdf.cpu().unwrap(),
            None,
            Default::default(),
            &|_| {},
        );
        let cpu_pixels = cpu.to_srgb8(0.0);
        let inside = inside_silhouette(&cpu_pixels);
        let differences: Vec<f64> = inside
            .iter()
            .flat_map(|&(x, y)| {
                let (a, b) = (gpu_pixels.get_pixel(x, y).0, cpu_pixels.get_pixel(x, y).0);
                (0..3).map(move |c| (f64::from(a[c]) - f64::from(b[c])).abs())
            })
            .collect();
        let mean = differences.iter().sum::<f64>() / differences.len() as f64;
        assert!(
            mean < 1.0,
            "{model}: mean difference {mean}/255 inside the sphere"
        );
        let grey: Vec<f64> = inside
            .iter()
            .map(|&(x, y)| {
                cpu_pixels
                    .get_pixel(x, y)
                    .0
                    .iter()
                    .map(|&c| f64::from(c))
                    .sum()
            })
            .collect();
        assert!(
            standard_deviation(&grey) > 5.0,
            "{model}: the sphere is not lit"
        );
    }
}

/// The pixels of a [`sphere_scene`] image (unit sphere, orthographic, 2.2 units high) whose
/// centres lie within 0.95 of the sphere's radius: inside its silhouette, clear of the
/// tessellated rim and the pixels it cuts.
fn inside_silhouette(image: &image::RgbImage) -> Vec<(u32, u32)> {
    let (width, height) = image.dimensions();
    let to_scene = |i: u32, side: u32| ((i as f64 + 0.5) / side as f64 - 0.5) * 2.2;
    let inside: Vec<(u32, u32)> = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .filter(|&(x, y)| to_scene(x, width).hypot(to_scene(y, height)) < 0.95)
        .collect();
    // π 0.95² / 2.2² of the image: 58.6 %.
    let share = inside.len() as f64 / f64::from(width * height);
    assert!((share - 0.586).abs() < 0.01, "{share}");
    inside
}

fn standard_deviation(xs: &[f64]) -> f64 {
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64).sqrt()
}

#[test]
fn the_active_view_exports_as_png() {
    if !gpu_or_skip() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut app = ExplorerApp::new(&["ggx".to_string()]);
    app.state.export_dir = dir.path().display().to_string();
    app.state.active_view = "lit-sphere".to_string();
    app.export_view_png();
    assert!(app.state.errors.is_empty(), "{:?}", app.state.errors);
    let image = image::open(dir.path().join("lit-sphere.png"))
        .unwrap()
        .to_rgba8();
    assert_eq!(image.dimensions(), (1000, 700));
    assert!(spread(&image) > 5.0);
}
