//! `brdfx render`: a scene file (or the paper's teapot) with command-line overrides, on the CPU
//! or the GPU, to an image file.

use crate::CliResult;
use crate::args::RenderArgs;
use crate::evaluate::{is_brdf_file, load_brdf_file};
use crate::fitting::{is_merl_file, load_measured};
use brdfx_render::output::check_output_path;
use brdfx_render::{Frame, PreparedScene, RenderOptions, Scene, parse_image_size};
use indicatif::{ProgressBar, ProgressStyle};
use std::time::{Duration, Instant};

/// The scene with every command-line override applied.
fn scene(args: &RenderArgs) -> Result<Scene, String> {
    let mut scene = match &args.scene {
        Some(path) => Scene::from_file(path).map_err(|e| e.to_string())?,
        None => Scene::default_teapot(),
    };
    if let Some(model) = args
        .model
        .as_deref()
        .filter(|m| !is_brdf_file(m) && !is_merl_file(m))
    {
        scene.set_model(model).map_err(|e| e.to_string())?;
    }
    if let Some(mesh) = &args.mesh {
        scene.set_mesh(mesh);
    }
    if let Some(size) = &args.size {
        let (width, height) = parse_image_size(size).map_err(|e| e.to_string())?;
        scene.set_size(width, height).map_err(|e| e.to_string())?;
    }
    if let Some(spp) = args.spp {
        scene
            .set_samples_per_pixel(spp)
            .map_err(|e| e.to_string())?;
    }
    if let Some(exposure) = args.exposure {
        if !exposure.is_finite() {
            return Err(format!(
                "--exposure must be a finite number of stops, got {exposure}"
            ));
        }
        scene.output.exposure = exposure;
    }
    let file_model = args
        .model
        .as_deref()
        .is_some_and(|m| is_brdf_file(m) || is_merl_file(m));
    if !file_model {
        for assignment in &args.set {
            scene
                .set_param_assignment(assignment)
                .map_err(|e| e.to_string())?;
        }
    }
    scene.validate().map_err(|e| e.to_string())?;
    Ok(scene)
}

/// A progress bar that appears only if the render is still running after a second.
fn progress_bar() -> (ProgressBar, Instant) {
    let bar = ProgressBar::hidden();
    bar.set_length(1000);
    bar.set_style(
        ProgressStyle::with_template("rendering [{bar:40}] {percent:>3}% {elapsed}")
            .expect("the template is valid")
            .progress_chars("=> "),
    );
    (bar, Instant::now())
}

/// Renders on the CPU, with the measured model of a MERL file in place of the scene's material
/// when `--model` names one.
fn render_cpu(args: &RenderArgs, scene: &Scene) -> Result<Frame, String> {
    let mut prepared = PreparedScene::new(scene).map_err(|e| e.to_string())?;
    if let Some(path) = args.model.as_deref().filter(|m| is_merl_file(m)) {
        prepared.brdf = Box::new(load_measured(path)?);
    }
    if let Some(report) = &prepared.obj_report {
        for warning in report.warnings() {
            eprintln!("brdfx: warning: {warning}");
        }
    }
    let (bar, start) = progress_bar();
    let shown = std::sync::atomic::AtomicBool::new(false);
    let options = RenderOptions {
        sampling: args.sampling,
        seed: args.seed,
        ..RenderOptions::default()
    };
    let frame = prepared.render(options, &|fraction| {
        if start.elapsed() > Duration::from_secs(1)
            && !shown.swap(true, std::sync::atomic::Ordering::Relaxed)
        {
            bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
        bar.set_position((fraction.clamp(0.0, 1.0) * 1000.0) as u64);
    });
    bar.finish_and_clear();
    Ok(frame)
}

fn render_gpu(args: &RenderArgs, scene: &Scene) -> Result<Frame, String> {
    let ctx = crate::gpu::context("rendering on the GPU")?;
    let options = brdfx_gpu::GpuRenderOptions {
        sampling: args.sampling,
        seed: args.seed,
    };
    let render = |material: &brdfx_gpu::RenderMaterial<'_>| {
        brdfx_gpu::render_gpu_with_options(&ctx, scene, material, options)
            .map_err(|e| e.to_string())
    };
    if let Some(path) = args.model.as_deref().filter(|m| is_merl_file(m)) {
        return render(&brdfx_gpu::RenderMaterial::Measured(&load_measured(path)?));
    }
    match args.model.as_deref().filter(|m| is_brdf_file(m)) {
        Some(path) => {
            let (file, values) = load_brdf_file(path, &args.set)?;
            render(&brdfx_gpu::RenderMaterial::File(&file, &values))
        }
        None => render(&brdfx_gpu::RenderMaterial::Builtin(
            scene.material.model(),
            scene.material.values(),
        )),
    }
}

pub fn render(args: &RenderArgs) -> CliResult {
    // The destination is checked before any work: a render is not lost to `-o x.jpg`.
    check_output_path(&args.output).map_err(|e| e.to_string())?;
    let merl_file = args.model.as_deref().is_some_and(is_merl_file);
    if merl_file && !args.set.is_empty() {
        return Err("a MERL file has no parameters (no --set)".to_string());
    }
    let scene = scene(args)?;
    let brdf_file = args.model.as_deref().is_some_and(is_brdf_file);
    if brdf_file && !args.gpu {
        eprintln!("brdfx: note: a .brdf model is GLSL and renders on the GPU");
    }
    let start = Instant::now();
    let frame = if args.gpu || brdf_file {
        render_gpu(args, &scene)?
    } else {
        render_cpu(args, &scene)?
    };
    let elapsed = start.elapsed();
    frame.check_finite().map_err(|e| e.to_string())?;
    crate::output::create_parent(&args.output)?;
    frame
        .save(&args.output, scene.output.exposure)
        .map_err(|e| e.to_string())?;
    say!(
        "wrote {} ({}×{}, {} on the {}, {:.0} ms)",
        args.output.display(),
        frame.width,
        frame.height,
        args.model.as_deref().unwrap_or(scene.material.model().id),
        if args.gpu || brdf_file { "GPU" } else { "CPU" },
        elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}
