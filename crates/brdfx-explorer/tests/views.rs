//! Every view drawn headless through egui's wgpu renderer (lavapipe in CI), the lit sphere's
//! pixels against the CPU renderer's image of the same sphere, and a fit driven through the
//! fit panel's controls, with the panel's golden picture.

use brdfx_explorer::ExplorerApp;
use brdfx_explorer::entry::BrdfEntry;
use brdfx_explorer::gpu::SharedGpu;
use brdfx_explorer::lit::{Device, LitImage, LitRenderer};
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

/// The description of the adapter the pictures are drawn on.
fn adapter() -> String {
    SharedGpu::default()
        .context()
        .map(|c| c.adapter_description())
        .unwrap_or_default()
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

/// How a picture compared with its golden screenshot.
enum Golden {
    /// `BRDFX_UPDATE_SNAPSHOTS` is set: the picture is the golden now.
    Written,
    /// Not on lavapipe: not compared.
    Skipped,
    Matches,
    /// Why not (the picture is saved for a look).
    Differs(String),
}

/// `image` against its golden screenshot `tests/snapshots/{name}.png`: written instead when
/// `BRDFX_UPDATE_SNAPSHOTS` is set, skipped off lavapipe; a picture that differs is saved in
/// `failed`.
fn check_golden(
    name: &str,
    image: &image::RgbaImage,
    on_lavapipe: bool,
    failed: &std::path::Path,
) -> Golden {
    let golden_path = std::path::Path::new(SNAPSHOTS).join(format!("{name}.png"));
    if std::env::var_os("BRDFX_UPDATE_SNAPSHOTS").is_some() {
        std::fs::create_dir_all(SNAPSHOTS).unwrap();
        image.save(&golden_path).unwrap();
        return Golden::Written;
    }
    if !on_lavapipe {
        return Golden::Skipped;
    }
    let golden = image::open(&golden_path)
        .unwrap_or_else(|e| panic!("{}: {e}", golden_path.display()))
        .to_rgba8();
    assert_eq!(golden.dimensions(), image.dimensions(), "{name}");
    let differing = differing_pixels(image, &golden);
    let (width, height) = image.dimensions();
    let allowed = (DIFFERING_SHARE * f64::from(width * height)) as usize;
    if differing <= allowed {
        return Golden::Matches;
    }
    image.save(failed.join(format!("{name}.png"))).unwrap();
    Golden::Differs(format!(
        "{name}: {differing} pixels differ from {} (at most {allowed})",
        golden_path.display()
    ))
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
    let adapter = adapter();
    let on_lavapipe = is_lavapipe(&adapter);
    let dir = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    let mut skipped = 0;
    for view in view_names() {
        let app = ExplorerApp::new(&["f416".to_string(), "ggx".to_string()]);
        let image = render_view(app, view, 640, 420).unwrap_or_else(|e| panic!("{view}: {e}"));
        assert_eq!(image.dimensions(), (640, 420), "{view}");
        let s = spread(&image);
        assert!(s > 5.0, "{view}: the picture is blank (spread {s})");
        match check_golden(view, &image, on_lavapipe, dir.path()) {
            Golden::Skipped => skipped += 1,
            Golden::Differs(message) => failures.push(message),
            Golden::Written | Golden::Matches => {}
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
        // The GPU renderer on any GPU ("auto" takes the CPU on a software one).
        let mut image = LitImage::default();
        image.renderer = LitRenderer::Gpu;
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

/// The GGX material of brdfx-fit's recovery tests: α 0.2, diffuse 0.1, specular 0.7 (ior 1.5,
/// GGX's default).
fn ggx_truth() -> brdfx_core::ParamValues {
    let mut truth = brdfx_core::models::lookup("ggx").unwrap().defaults();
    truth
        .apply_assignments(&["alpha=0.2", "diffuse=0.1", "specular=0.7"])
        .unwrap();
    truth
}

/// [`ggx_truth`] tabulated into the MERL file `ggx-alpha-0.2.binary` in `dir` (no noise), as
/// `brdfx tabulate` writes it; its path.
fn tabulated_ggx_file(dir: &std::path::Path) -> String {
    let truth = ggx_truth();
    let model = brdfx_core::models::lookup("ggx")
        .unwrap()
        .instantiate(&truth)
        .unwrap();
    let path = dir.join("ggx-alpha-0.2.binary");
    std::fs::write(
        &path,
        brdfx_core::measured::tabulate(model.as_ref()).to_bytes(),
    )
    .unwrap();
    path.display().to_string()
}

/// The whole explorer at 1280 × 800 with the MERL file `data` open, two frames drawn.
fn fit_harness(data: String) -> egui_kittest::Harness<'static, ExplorerApp> {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_ui_state(
            |ui, app: &mut ExplorerApp| app.show(ui),
            ExplorerApp::new(&[data]),
        );
    h.run_steps(2);
    h
}

/// Steps frames, `pause_ms` apart, while the fit panel's fit runs in the background; fails
/// with `what` after 15 minutes.
fn step_until_the_fit_ends(
    h: &mut egui_kittest::Harness<'static, ExplorerApp>,
    pause_ms: u64,
    what: &str,
) {
    let started = std::time::Instant::now();
    while h.state().fit.is_running() {
        assert!(started.elapsed().as_secs() < 900, "{what}");
        std::thread::sleep(std::time::Duration::from_millis(pause_ms));
        h.run_steps(1);
    }
}

/// A tabulated GGX material opened, GGX fitted to it through the fit panel's "Fit" button
/// (frames stepped while it runs in the background): the fitted model joins the list and is
/// drawn with the data, α and every other value come back within 2 % (the tolerance of
/// brdfx-fit's recovery tests),
/// the errors and the `--set` arguments are shown; on lavapipe the panel is its golden
/// picture (`tests/snapshots/fit-panel.png`).
#[test]
fn a_fit_in_the_explorer_recovers_ggx_and_shows_its_errors() {
    use brdfx_core::ParamValue;
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable;
    let dir = tempfile::tempdir().unwrap();
    let data = tabulated_ggx_file(dir.path());
    let mut h = fit_harness(data);
    // GGX and Ngan's metric are the panel's choices at first.
    h.get_by_label("Fit").click();
    h.run_steps(2);
    assert!(h.state().fit.is_running());
    h.get_by_label("Cancel");
    step_until_the_fit_ends(&mut h, 50, "the fit did not finish in 15 minutes");
    h.run_steps(2);
    let state = &h.state().state;
    assert!(state.errors.is_empty(), "{:?}", state.errors);
    let labels: Vec<&str> = state.entries.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(
        labels,
        ["ggx-alpha-0.2.binary", "ggx fit of ggx-alpha-0.2.binary"]
    );
    // Every value within 2 % of the truth, α included.
    let fitted = &state.entries[1].values;
    let truth = ggx_truth();
    for (spec, (want, got)) in truth
        .specs()
        .iter()
        .zip(truth.values().iter().zip(fitted.values()))
    {
        let pairs: Vec<(f32, f32)> = match (*want, *got) {
            (ParamValue::Float(a), ParamValue::Float(b)) => vec![(a, b)],
            (ParamValue::Colour(a), ParamValue::Colour(b)) => a.into_iter().zip(b).collect(),
            _ => continue,
        };
        for (a, b) in pairs {
            assert!((a - b).abs() <= 0.02 * a, "{} = {b}, truth {a}", spec.name);
        }
    }
    // Both are drawn by every view.
    assert_eq!(state.plotted_entries().count(), 2);
    // The list's group and the panel name the fit; the panel shows every metric's error.
    assert!(
        h.get_all_by_label("ggx fit of ggx-alpha-0.2.binary")
            .count()
            >= 2
    );
    for metric in brdfx_fit::Metric::ALL {
        h.get_by_label(metric.name());
    }
    h.get_by_label_contains("--set alpha=");
    h.get_by_label("no value at a bound of its admissible range");
    // "save fit .bparam" writes the fitted values, which open again as they were to the six
    // decimals of Disney's format.
    h.state_mut().state.export_dir = dir.path().display().to_string();
    h.get_by_label("save fit .bparam").click();
    h.run_steps(2);
    let bparam = dir.path().join("ggx_fit_of_ggx-alpha-0_2_binary.bparam");
    let reopened = BrdfEntry::open(&bparam.display().to_string(), [0; 3])
        .unwrap_or_else(|e| panic!("{e}; {:?}", h.state().state.notices));
    let fitted = h.state().state.entries[1].values.to_floats();
    let read = reopened.values.to_floats();
    assert_eq!(read.len(), fitted.len());
    for (a, b) in read.iter().zip(&fitted) {
        assert!(
            (a - b).abs() <= 1e-6,
            "{read:?} read back, {fitted:?} fitted"
        );
    }

    if !gpu_or_skip() {
        return;
    }
    let app = std::mem::replace(h.state_mut(), ExplorerApp::new(&[]));
    let mut shot = Harness::builder()
        .with_size(egui::vec2(420.0, 520.0))
        .wgpu()
        .build_ui_state(|ui, app: &mut ExplorerApp| app.show_fit_panel(ui), app);
    shot.run_steps(3);
    let image = shot.render().unwrap();
    let adapter = adapter();
    match check_golden("fit-panel", &image, is_lavapipe(&adapter), dir.path()) {
        Golden::Skipped => report_skipped_comparisons(1, &adapter),
        Golden::Differs(message) => {
            let kept = dir.keep();
            panic!(
                "{message}\nthe picture drawn is in {}; BRDFX_UPDATE_SNAPSHOTS=1 accepts it",
                kept.display()
            );
        }
        Golden::Written | Golden::Matches => {}
    }
}

/// "Cancel", pressed while the fit runs, ends it without a result: nothing joins the list and
/// the panel says so.
#[test]
fn a_fit_cancelled_in_the_explorer_adds_nothing() {
    use egui_kittest::kittest::Queryable;
    let dir = tempfile::tempdir().unwrap();
    let data = tabulated_ggx_file(dir.path());
    let mut h = fit_harness(data);
    h.get_by_label("Fit").click();
    h.run_steps(1);
    h.get_by_label("Cancel").click();
    h.run_steps(1);
    step_until_the_fit_ends(&mut h, 20, "the fit did not end");
    h.run_steps(1);
    assert_eq!(h.state().state.entries.len(), 1);
    assert!(
        h.state().state.errors.is_empty(),
        "{:?}",
        h.state().state.errors
    );
    h.get_by_label(brdfx_fit::CANCELLED);
}
