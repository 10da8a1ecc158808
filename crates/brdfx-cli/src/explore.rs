//! `brdfx explore`: launches the explorer (crate `brdfx-explorer`), or draws one view of it
//! headless, or times its plots.

use crate::CliResult;
use crate::args::ExploreArgs;
use brdfx_explorer::ExplorerApp;

pub fn explore(args: &ExploreArgs) -> CliResult {
    if args.bench {
        say!("plot,median_ms_for_4_brdfs,runs");
        for t in brdfx_explorer::bench::plot_timings(31)? {
            say!("{},{:.3},{}", t.plot, t.median_ms, t.runs);
        }
        let adapter = brdfx_explorer::gpu::SharedGpu::default()
            .context()
            .map_or_else(|e| e, |c| c.adapter_description());
        say!("window 1280x800 on {adapter}: views,median_frame_ms,p99_frame_ms,frames");
        for (view, beside, frames) in [
            ("polar", None, 60),
            ("lit-sphere", None, 20),
            ("lit-object", None, 20),
            ("lit-sphere", Some("lit-object"), 20),
            ("lobe-3d", None, 20),
        ] {
            let t = brdfx_explorer::bench::frame_timings(view, beside, frames)?;
            let views = beside.map_or(view.to_string(), |b| format!("{view}+{b}"));
            say!("{views},{:.1},{:.1},{}", t.median_ms, t.p99_ms, t.frames);
        }
        return Ok(());
    }
    let renderer = brdfx_explorer::window_renderer(&args.renderer, || {
        brdfx_gpu::context::default_adapter_is_hardware() == Some(true)
    })?;
    if args.bench_window {
        let timings = brdfx_explorer::bench::window_timings(renderer)?;
        say!(
            "window 1280x800, {}: views,median_frame_ms,p99_frame_ms,frames",
            brdfx_explorer::renderer_name(renderer)
        );
        for (views, t) in timings {
            say!("{views},{:.1},{:.1},{}", t.median_ms, t.p99_ms, t.frames);
        }
        return Ok(());
    }
    let Some(view) = &args.screenshot else {
        eprintln!(
            "brdfx explore: the window is drawn with {}",
            brdfx_explorer::renderer_name(renderer)
        );
        return brdfx_explorer::run_window(&args.files, args.workspace.as_deref(), renderer);
    };
    let (width, height) = brdfx_render::parse_image_size(&args.size).map_err(|e| e.to_string())?;
    let mut app = ExplorerApp::new(&args.files);
    if let Some(path) = &args.workspace {
        app.load_workspace(path);
    }
    if let Some(problem) = app.state.errors.first() {
        return Err(problem.clone());
    }
    brdfx_explorer::screenshot::save_view(app, view, width, height, &args.output)?;
    say!("wrote {}", args.output.display());
    Ok(())
}
