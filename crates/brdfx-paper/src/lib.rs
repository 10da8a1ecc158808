//! # brdfx-paper
//!
//! Reproduces the figures and numbers of Romanyuk et al. (2023), "Development of combined
//! light reflectance model based on cosine-power functions" (restated in
//! `docs/paper.md`), and extends them with a cost–accuracy study of the cosine-power
//! family. [`reproduce`] writes into one directory:
//!
//! * `fig2` … `fig8` as `.svg`, `.png` and the `.csv` behind each, and `fig9.png`, the
//!   teapot rendered by `brdfx-render`;
//! * `energy.csv`, `.svg`, `.png`: the directional albedo of `f_416` beside Blinn's ([`energy`]);
//! * `coverage.csv` (per-`n` shares of `f_416` served by `f_4`) and `cost_table.csv`;
//! * `summary.json` ([`summary`]) and `report.md` ([`report`]).
//!
//! All accuracy metrics are computed in `f64` with the core's lobes; timings (optional) use
//! the core's `f32` scalar and batched paths.

pub mod cost;
pub mod coverage;
pub mod csv;
pub mod energy;
pub mod error;
pub mod figures;
pub mod fit_figure;
pub mod font;
pub mod lobes;
pub mod merge_fit;
pub mod metrics;
pub mod plot;
pub mod report;
pub mod sampling;
pub mod study;
pub mod summary;
pub mod tables;
pub mod teapot_figure;

pub use error::PaperError;
use std::path::PathBuf;

/// What to reproduce and where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PaperOptions {
    /// The directory to write into (created if missing).
    pub out_dir: PathBuf,
    /// Whether to time the lobes for the cost table (slower; leave off in tests).
    pub timing: bool,
}

/// What [`reproduce`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperOutput {
    /// Every file written, in writing order.
    pub files: Vec<PathBuf>,
    /// The contents of `summary.json`.
    pub summary: serde_json::Value,
}

/// Computes the study and writes every figure, table, `summary.json` and `report.md`.
///
/// Everything is written first into a staging folder inside `out_dir` and moved into place
/// only once the whole set exists, so a failure (or an interruption) leaves the previous set
/// as it was and no half-written one; files of other names in `out_dir` are never touched.
pub fn reproduce(opts: &PaperOptions) -> Result<PaperOutput, PaperError> {
    let dir = &opts.out_dir;
    std::fs::create_dir_all(dir).map_err(|e| PaperError::io(dir, e))?;
    let staging = dir.join(format!(".brdfx-partial-{}", std::process::id()));
    std::fs::create_dir_all(&staging).map_err(|e| PaperError::io(&staging, e))?;
    let written = write_set(&staging, opts.timing).and_then(|staged| {
        staged
            .files
            .iter()
            .map(|file| {
                let target = dir.join(file.strip_prefix(&staging).unwrap_or(file));
                std::fs::rename(file, &target).map_err(|e| PaperError::io(&target, e))?;
                Ok(target)
            })
            .collect::<Result<Vec<_>, _>>()
            .map(|files| PaperOutput {
                files,
                summary: staged.summary,
            })
    });
    // The staging folder is empty after a success; after a failure it holds the partial set.
    let _ = std::fs::remove_dir_all(&staging);
    written
}

/// Writes the whole set into `dir`.
fn write_set(dir: &std::path::Path, timing: bool) -> Result<PaperOutput, PaperError> {
    let study = study::Study::run(timing);
    let mut files = figures::write_all(&study, dir)?;
    files.extend(tables::write_all(&study, dir)?);
    let energy = energy::Energy::run();
    files.extend(energy.write(dir)?);
    let fig9_path = dir.join("fig9.png");
    let (panels, fig9) = brdfx_render::fig9(timing).map_err(|e| PaperError::plot(&fig9_path, e))?;
    teapot_figure::write(&fig9_path, &panels, &fig9)?;
    files.push(fig9_path.clone());
    let mut summary = summary::summary(&study);
    summary["fig9"] = serde_json::to_value(&fig9).map_err(|source| PaperError::Json {
        path: fig9_path,
        source,
    })?;
    summary["fig9"]["image"] = "fig9.png".into();
    let json_path = dir.join("summary.json");
    let json = serde_json::to_string_pretty(&summary).map_err(|source| PaperError::Json {
        path: json_path.clone(),
        source,
    })?;
    error::write_file(&json_path, (json + "\n").as_bytes())?;
    files.push(json_path);
    let report_path = dir.join("report.md");
    let report = format!(
        "{}\n## 8. The teapot (Fig. 9)\n\n{}\n## 9. Energy (ours)\n\n{}",
        report::report(&study),
        fig9.markdown(),
        energy.markdown()
    );
    error::write_file(&report_path, report.as_bytes())?;
    files.push(report_path);
    Ok(PaperOutput { files, summary })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unique_temp_dir(name: &str) -> PathBuf {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        std::env::temp_dir().join(format!("brdfx-paper-{name}-{}-{nanos}", std::process::id()))
    }

    fn csv_lines(dir: &std::path::Path, name: &str) -> Vec<String> {
        std::fs::read_to_string(dir.join(name))
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect()
    }

    #[test]
    fn writes_every_file_with_the_fixed_csv_formats() {
        let dir = unique_temp_dir("smoke");
        let out = reproduce(&PaperOptions {
            out_dir: dir.clone(),
            timing: false,
        })
        .unwrap();
        let mut expected = vec!["summary.json".to_string(), "report.md".to_string()];
        for stem in (2..=8)
            .map(|fig| format!("fig{fig}"))
            .chain(["energy".into()])
        {
            for ext in ["png", "svg", "csv"] {
                expected.push(format!("{stem}.{ext}"));
            }
        }
        for name in &expected {
            let path = dir.join(name);
            assert!(out.files.contains(&path), "{name} not reported");
            assert!(
                std::fs::metadata(&path).unwrap().len() > 0,
                "{name} is empty"
            );
        }
        let fig5 = csv_lines(&dir, "fig5.csv");
        assert_eq!(fig5[0], "n,gain_percent");
        assert_eq!(fig5.len(), 1 + 1000);
        assert!(fig5[1].starts_with("1,") && fig5[1000].starts_with("1000,"));
        for name in ["fig6.csv", "fig7.csv"] {
            let lines = csv_lines(&dir, name);
            assert_eq!(lines[0], "n,f4,f16,f416", "{name}");
            assert_eq!(lines.len(), 1 + 997, "{name}");
            assert!(lines[1].starts_with("4,") && lines[997].starts_with("1000,"));
            assert!(lines.iter().skip(1).all(|l| l.split(',').count() == 4));
        }
        let s = &out.summary;
        for key in ["f4", "f16", "f416"] {
            assert!(s["max_rel_error_epicentre_percent"][key].is_f64());
            assert!(s["max_abs_error"][key].is_f64());
            assert!(s["median_max_abs_error"][key].is_f64());
        }
        let gain = &s["efficiency_gain_percent"];
        assert!(gain["mean_approx_merge"].is_f64() && gain["mean_exact_merge"].is_f64());
        assert!((s["merge_x_star"].as_f64().unwrap() - 0.3301).abs() < 1e-4);
        let on_disk: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap())
                .unwrap();
        let keys =
            |v: &serde_json::Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
        assert_eq!(keys(&on_disk), keys(s));
        let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
        assert!(report.contains("27.3") && report.contains("at the majority"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// Writes the full output to `/tmp/paper_out`, timed, for a look at the figures
    /// (`cargo test -p brdfx-paper --release -- --ignored --nocapture`).
    #[test]
    #[ignore]
    fn write_paper_out_for_inspection() {
        let start = std::time::Instant::now();
        let out = reproduce(&PaperOptions {
            out_dir: PathBuf::from("/tmp/paper_out"),
            timing: true,
        })
        .unwrap();
        println!("{} files in {:.2?}", out.files.len(), start.elapsed());
        println!("{}", serde_json::to_string_pretty(&out.summary).unwrap());
    }
}
