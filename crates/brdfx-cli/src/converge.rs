//! `brdfx converge`: RMSE of the environment light's sampling strategies against a reference,
//! at equal samples and at equal time, as a table, a CSV and a log-log plot; then the CPU
//! renderer's samples per second under image-based lighting.

use crate::CliResult;
use crate::args::ConvergeArgs;
use brdfx_render::Sampling;
use brdfx_render::converge::{StudySettings, convergence_study, ibl_throughput};
use brdfx_render::scene::MAX_SAMPLES_PER_PIXEL;
use std::fmt::Write as _;

pub fn converge(args: &ConvergeArgs) -> CliResult {
    for (name, value) in [
        ("--reference-spp", args.reference_spp),
        ("--max-spp", args.max_spp),
        ("--rate-spp", args.rate_spp),
    ] {
        if !(1..=MAX_SAMPLES_PER_PIXEL).contains(&value) {
            return Err(format!(
                "{name} must lie in 1 ..= {MAX_SAMPLES_PER_PIXEL}, got {value}"
            ));
        }
    }
    let settings = StudySettings {
        size: args.size,
        reference_spp: args.reference_spp,
        max_spp: args.max_spp,
        seed: args.seed,
    };
    let results = convergence_study(&settings, &|line| eprintln!("brdfx: {line}"))
        .map_err(|e| e.to_string())?;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;

    let mut csv = String::from("material,sampling,spp,seconds,rmse\n");
    let mut curves = Vec::new();
    for r in &results {
        say!(
            "{} ({}² pixels, {} fully covered; reference {} spp MIS, {:.1} s; reference RMS {:.4})",
            r.material.label,
            args.size,
            r.pixels,
            args.reference_spp,
            r.reference_seconds,
            r.reference_rms
        );
        say!("  equal samples: RMSE (seconds)");
        let mut header = format!("  {:>6}", "spp");
        for (s, _) in &r.sweeps {
            let _ = write!(header, " {:>22}", s.name());
        }
        say!("{header}");
        let rows = r.sweeps[0].1.len();
        for i in 0..rows {
            let mut line = format!("  {:>6}", r.sweeps[0].1[i].spp);
            for (_, points) in &r.sweeps {
                let p = points[i];
                let _ = write!(line, " {:>12.5} ({:>6.3} s)", p.rmse, p.seconds);
            }
            say!("{line}");
        }
        for (sampling, points) in &r.sweeps {
            for p in points {
                let _ = writeln!(
                    csv,
                    "{},{},{},{:.6},{:.6e}",
                    r.material.model, sampling, p.spp, p.seconds, p.rmse
                );
            }
            curves.push((
                format!("{} {}", r.material.label, sampling),
                points.iter().map(|p| (p.spp as f64, p.rmse)).collect(),
                r.material.model != "ggx",
            ));
        }
        // MIS against the better of the other two, frame by frame.
        let worst = |value: &dyn Fn(usize, Sampling) -> Option<f64>| {
            (0..rows)
                .filter_map(|i| {
                    let mis = value(i, Sampling::Mis)?;
                    let best = [Sampling::Brdf, Sampling::Light]
                        .iter()
                        .filter_map(|&s| value(i, s))
                        .fold(f64::INFINITY, f64::min);
                    Some(mis / best)
                })
                .fold(0.0f64, f64::max)
        };
        let sweep = |s: Sampling| {
            &r.sweeps
                .iter()
                .find(|(t, _)| *t == s)
                .expect("every strategy")
                .1
        };
        let equal_samples = worst(&|i, s| Some(sweep(s)[i].rmse));
        let equal_time = worst(&|i, s| {
            let t = sweep(Sampling::Mis)[i].seconds;
            (sweep(Sampling::Mis)[i].spp >= 4).then_some(r.rmse_at_time(s, t)?)
        });
        say!(
            "  MIS RMSE / best other strategy's, worst case: {equal_samples:.3} at equal samples, \
             {equal_time:.3} at equal time"
        );
        // Equal time: every strategy at the times MIS took for its counts.
        let mis = &r
            .sweeps
            .iter()
            .find(|(s, _)| *s == Sampling::Mis)
            .expect("mis")
            .1;
        say!("  equal time: RMSE at the time MIS took for its spp");
        say!("{}", header.replace("   spp", "   MIS spp"));
        for p in mis.iter().filter(|p| p.spp >= 4) {
            let mut line = format!("  {:>6}", p.spp);
            for (s, _) in &r.sweeps {
                let at = r.rmse_at_time(*s, p.seconds);
                let _ = write!(
                    line,
                    " {:>12} ({:>6.3} s)",
                    at.map_or("-".to_string(), |v| format!("{v:.5}")),
                    p.seconds
                );
            }
            say!("{line}");
        }
    }
    let csv_path = args.out.join("converge.csv");
    crate::output::write_file(&csv_path, csv.as_bytes())?;
    let written = brdfx_paper::plot::log_log_chart(
        "Environment lighting: RMSE against a reference",
        "samples per pixel",
        "RMSE (W·m⁻²·sr⁻¹)",
        &curves,
        &args.out.join("converge"),
    )
    .map_err(|e| e.to_string())?;

    say!(
        "samples per second under IBL ({}², {} spp, rough GGX sphere, {} hardware threads):",
        args.rate_size,
        args.rate_spp,
        rayon_threads()
    );
    for (sampling, seconds, rate) in
        ibl_throughput(args.rate_size, args.rate_spp, args.seed).map_err(|e| e.to_string())?
    {
        say!(
            "  {:<6} {:>8.3} s  {:>8.3} M shaded samples/s",
            sampling.name(),
            seconds,
            rate / 1e6
        );
    }
    say!("wrote {}", csv_path.display());
    for path in written {
        say!("wrote {}", path.display());
    }
    Ok(())
}

/// The number of threads the renderer's pool uses.
fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
