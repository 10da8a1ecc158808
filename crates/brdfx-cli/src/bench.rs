//! `brdfx bench`: nanoseconds per evaluation and per sample of each lobe and model (scalar and
//! over columns, one core and in bulk on every thread), measured in one run.

use crate::CliResult;
use crate::args::BenchArgs;
use brdfx_core::models::REGISTRY;
use brdfx_core::timing::{
    BrdfTiming, DrawLayout, LobeBenchmark, direction_pairs, median_seconds, time_brdf,
    time_columns_threads, time_half_vector_samplers, time_sampler, time_sampler_batch,
};
use serde_json::json;

pub fn bench(args: &BenchArgs) -> CliResult {
    if !(args.n.is_finite() && args.n >= 1.0) {
        return Err(format!(
            "--n must be a finite shininess ≥ 1, got {}",
            args.n
        ));
    }
    if args.gpu {
        return bench_gpu(args);
    }
    if args.fit {
        return bench_fit(args);
    }
    let (inputs, repeats) = if args.quick { (4096, 21) } else { (4096, 201) };
    let lobes = LobeBenchmark::run(args.n, inputs, repeats);
    let pairs = direction_pairs(1024);
    let brdf_repeats = if args.quick { 11 } else { 101 };
    let models: Vec<(&str, BrdfTiming)> = REGISTRY
        .iter()
        .map(|info| {
            (
                info.id,
                time_brdf(info.default_model().as_ref(), &pairs, brdf_repeats),
            )
        })
        .collect();
    // Short runs (1024 draws), many repeats: a run that fits in a time slice is not preempted.
    let views: Vec<_> = direction_pairs(4).into_iter().map(|(_, v)| v).collect();
    let (draws, sample_repeats) = if args.quick { (256, 21) } else { (256, 201) };
    let samplers: Vec<f64> = REGISTRY
        .iter()
        .map(|info| time_sampler(info.default_model().as_ref(), &views, draws, sample_repeats))
        .collect();
    // Both layouts of one call per model, (columns, rows), timed one after the other.
    let sampler_batches: Vec<(f64, f64)> = REGISTRY
        .iter()
        .map(|info| {
            let model = info.default_model();
            let time =
                |layout| time_sampler_batch(model.as_ref(), &views, draws, sample_repeats, layout);
            (time(DrawLayout::Columns), time(DrawLayout::Rows))
        })
        .collect();
    // 10⁶ pairs in memory on every thread: what `Model.eval` from Python is set against.
    let threads = rayon_threads();
    let (bulk_pairs, bulk_repeats) = if args.quick {
        (1 << 18, 5)
    } else {
        (1_000_000, 7)
    };
    let bulk: Vec<f64> = REGISTRY
        .iter()
        .map(|info| {
            time_columns_threads(
                info.default_model().as_ref(),
                bulk_pairs,
                threads,
                bulk_repeats,
            )
        })
        .collect();
    let half_vectors = time_half_vector_samplers(args.n, 1024, repeats);
    // The tabulated sampler's build: a fresh material's first draw builds its table.
    let table_build_ms = brdfx_core::models::lookup("beard_maxwell").map_or(f64::NAN, |info| {
        median_seconds(0, if args.quick { 1 } else { 3 }, || {
            std::hint::black_box(info.default_model().sample(views[0], [0.5, 0.5]));
        }) * 1e3
    });
    let frame_repeats = if args.quick { 5 } else { 15 };
    let frames = brdfx_render::bench_frames(1024, &["blinn", "f16", "f416"], frame_repeats)
        .map_err(|e| e.to_string())?;
    let ratio = |a: &str, b: &str| lobes.ratio(a, b).unwrap_or((f64::NAN, f64::NAN));
    let (f416_f16_scalar, f416_f16_batch) = ratio("f416", "f16");
    let (f16_powf_scalar, f16_powf_batch) = ratio("f16", "powf");
    let coherent = |label: &str| lobes.get(label).map_or(f64::NAN, |t| t.scalar_coherent_ns);
    let f416_f16_coherent = coherent("f416") / coherent("f16");
    if args.json {
        let lobe_rows: Vec<_> = lobes
            .timings
            .iter()
            .map(|t| {
                json!({"lobe": t.label, "scalar_ns": t.scalar_ns,
                            "scalar_coherent_ns": t.scalar_coherent_ns, "batch_ns": t.batch_ns})
            })
            .collect();
        let model_rows: Vec<_> = models
            .iter()
            .zip(&samplers)
            .zip(&sampler_batches)
            .zip(&bulk)
            .map(|((((id, t), sample), (sample_columns, sample_rows)), bulk)| json!({"model": id, "scalar_ns": t.scalar_ns, "batch_ns": t.batch_ns, "columns_ns": t.columns_ns, "triples_ns": t.triples_ns, "arithmetic_ns": t.arithmetic_ns, "columns_over_arithmetic": t.columns_over_arithmetic(), "sample_ns": sample, "sample_columns_ns": sample_columns, "sample_rows_ns": sample_rows, "sample_columns_over_columns": sample_columns / t.columns_ns, "bulk_columns_ns": bulk}))
            .collect();
        let half_vector_rows: Vec<_> = half_vectors
            .iter()
            .map(|(label, ns)| json!({"sampler": label, "ns": ns}))
            .collect();
        let out = json!({
            "n": args.n, "inputs": inputs, "repeats": repeats, "statistic": "median",
            "bulk_pairs": bulk_pairs, "bulk_threads": threads, "bulk_repeats": bulk_repeats,
            "lobes": lobe_rows, "models": model_rows, "render_frames": frames,
            "half_vector_samplers": half_vector_rows, "table_build_ms": table_build_ms,
            "ratios": {
                "f416_over_f16_scalar": f416_f16_scalar,
                "f416_over_f16_scalar_coherent": f416_f16_coherent,
                "f416_over_f16_batch": f416_f16_batch,
                "f16_over_powf_scalar": f16_powf_scalar,
                "f16_over_powf_batch": f16_powf_batch,
            },
        });
        say!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    say!(
        "Lobes, n = {}, {inputs} values of N·H over the highlight, median of {repeats} runs (ns per evaluation)",
        args.n
    );
    say!(
        "{:<10} {:>12} {:>14} {:>10}",
        "lobe",
        "scalar",
        "scalar sorted",
        "batched"
    );
    for t in &lobes.timings {
        say!(
            "{:<10} {:>12.3} {:>14.3} {:>10.3}",
            t.label,
            t.scalar_ns,
            t.scalar_coherent_ns,
            t.batch_ns
        );
    }
    say!();
    say!(
        "f416 / f16: scalar {f416_f16_scalar:.2}, scalar sorted {f416_f16_coherent:.2}, batched {f416_f16_batch:.2}  (the paper claims 0.73)"
    );
    say!(
        "f16 / powf: scalar {f16_powf_scalar:.3} ({:.1}× faster), batched {f16_powf_batch:.3} ({:.1}× faster)",
        1.0 / f16_powf_scalar,
        1.0 / f16_powf_batch
    );
    say!();
    say!(
        "Models at their defaults, f(L, V) over 1024 direction pairs, median of {brdf_repeats} runs (ns)"
    );
    say!(
        "and Brdf::sample at {} views × {draws} draws, median of {sample_repeats} runs (ns per sample)",
        views.len()
    );
    say!("(columns: Brdf::f_columns, structure of arrays, vectorised; one core;");
    say!(
        " arith: eval_local alone in the same loop on pre-normalised pairs, the model's arithmetic;"
    );
    say!(
        " s.cols: Brdf::sample_columns over the same draws as sample, one call; s.cols/c: its cost in f_columns;"
    );
    say!(" s.rows: Brdf::sample_rows over the same draws held as rows, one call;");
    say!(
        " bulk: f_columns over {bulk_pairs} pairs in memory on {threads} threads, median of {bulk_repeats})"
    );
    say!(
        "{:<18} {:>8} {:>8} {:>8} {:>8} {:>8} {:>11} {:>8} {:>9} {:>8} {:>9} {:>8} {:>7}",
        "model",
        "scalar",
        "batched",
        "columns",
        "triples",
        "arith",
        "cols/arith",
        "sample",
        "sample/f",
        "s.cols",
        "s.cols/c",
        "s.rows",
        "bulk"
    );
    let rows = models
        .iter()
        .zip(&samplers)
        .zip(&sampler_batches)
        .zip(&bulk);
    for ((((id, t), sample), (sample_columns, sample_rows)), bulk) in rows {
        say!(
            "{id:<18} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>11.2} {sample:>8.2} {:>9.2} {sample_columns:>8.2} {:>9.2} {sample_rows:>8.2} {bulk:>7.2}",
            t.scalar_ns,
            t.batch_ns,
            t.columns_ns,
            t.triples_ns,
            t.arithmetic_ns,
            t.columns_over_arithmetic(),
            sample / t.scalar_ns,
            sample_columns / t.columns_ns
        );
    }
    say!("beard_maxwell's sampling table (16 × 64 × 64 cells) builds in {table_build_ms:.1} ms");
    say!();
    say!(
        "Half-vector samplers, n = {}, 1024 draws, median of {repeats} runs (ns per half vector)",
        args.n
    );
    let blinn = half_vectors.first().map_or(f64::NAN, |(_, ns)| *ns);
    for (label, ns) in &half_vectors {
        say!("{label:<18} {ns:>8.2}  ({:.2}× powf-Blinn)", ns / blinn);
    }
    say!();
    say!(
        "Render: 1024×1024 teapot, 1 sample per pixel, one point light, median of {frame_repeats} frames"
    );
    say!("{}", brdfx_render::bench::timing_table(&frames).trim_end());
    Ok(())
}

/// `brdfx bench --gpu`: lobe throughput on the adapter found, and SPIR-V instruction counts.
fn bench_gpu(args: &BenchArgs) -> CliResult {
    let ctx = crate::gpu::context("bench --gpu")?;
    let count = if args.quick { 1 << 18 } else { 1 << 22 };
    let timings = brdfx_gpu::bench::bench_lobes(&ctx, count).map_err(|e| e.to_string())?;
    if args.json {
        let rows: Vec<_> = timings
            .iter()
            .map(|t| {
                let workloads: serde_json::Map<String, serde_json::Value> = t
                    .lobe_evaluations_per_second
                    .iter()
                    .map(|(w, rate)| (w.name().to_string(), json!(rate)))
                    .collect();
                json!({
                    "lobe": t.lobe, "function": t.function,
                    "lobe_evaluations_per_second": workloads,
                    "model_evaluations_per_second": t.model_evaluations_per_second,
                    "spirv_arithmetic": t.spirv.arithmetic(),
                    "spirv_opcodes": t.spirv.0,
                    "timing": format!("{:?}", t.timing),
                })
            })
            .collect();
        let out =
            json!({"adapter": ctx.adapter_description(), "evaluations": count, "lobes": rows});
        say!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
    } else {
        say!("{}", brdfx_gpu::bench::report(&ctx, &timings).trim_end());
    }
    Ok(())
}

/// `brdfx bench --fit`: the fitting pipeline's timings (medians of one run).
fn bench_fit(args: &BenchArgs) -> CliResult {
    let threads = rayon_threads();
    if !args.json {
        say!("fitting, {threads} threads (medians of one run)");
    }
    let b = brdfx_fit::bench::run(args.quick, &mut |material, seconds| {
        // Progress goes to stderr, so that `--json` output stays one object.
        eprintln!("  fit --all: {material} done in {seconds:.1} s");
    });
    // `fit --all` of the 100 MERL materials, at this run's mean time per material.
    let hundred_seconds = 100.0 * b.all_seconds / b.all_materials.max(1) as f64;
    if args.json {
        let out = json!({
            "threads": threads,
            "report_grid_pairs": b.report_pairs,
            "fit_points": b.fit_points,
            "all_metrics_ms": b.all_metrics_ms,
            "one_metric_residuals_ms": b.residuals_ms,
            "fit_seconds": b.fit_seconds,
            "fit_iterations": b.fit_iterations,
            "fit_evaluations": b.fit_evaluations,
            "fit_all": {
                "materials": b.all_materials,
                "models": b.all_models,
                "seconds": b.all_seconds,
                "extrapolated_100_materials_seconds": hundred_seconds,
                "per_material": b.per_material.iter()
                    .map(|(m, s)| json!({"material": m, "seconds": s}))
                    .collect::<Vec<_>>(),
            },
        });
        say!("{out}");
    } else {
        say!(
            "  every metric, GGX, 90x90x180 grid ({} pairs): {:.1} ms",
            b.report_pairs,
            b.all_metrics_ms
        );
        say!(
            "  one metric's residuals, same grid:              {:.1} ms ({:.1} ns per pair)",
            b.residuals_ms,
            b.residuals_ms * 1e6 / b.report_pairs as f64
        );
        say!(
            "  one GGX fit (MERL bins, {} points, 4 starts):  {:.2} s, {} iterations, {} evaluations",
            b.fit_points,
            b.fit_seconds,
            b.fit_iterations,
            b.fit_evaluations
        );
        say!(
            "  fit --all, {} materials x {} models:            {:.1} s ({:.1} s per material)",
            b.all_materials,
            b.all_models,
            b.all_seconds,
            b.all_seconds / b.all_materials.max(1) as f64
        );
        say!(
            "  fit --all, 100 materials x {} models (extrapolated): {:.1} min",
            b.all_models,
            hundred_seconds / 60.0
        );
    }
    Ok(())
}

/// The worker threads rayon runs on.
fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
