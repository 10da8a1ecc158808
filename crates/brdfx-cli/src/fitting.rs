//! `brdfx tabulate` (a model into a MERL file), `brdfx fit` (a model fitted to a MERL file, or
//! every model to many with `--all`), and the loading of `.binary` files wherever a model goes.

use crate::CliResult;
use crate::args::{FitArgs, TabulateArgs};
use crate::evaluate::parameters;
use crate::output::write_file;
use brdfx_core::measured::merl::READ_CAP_BYTES;
use brdfx_core::measured::{Interpolation, Measured, tabulate};
use brdfx_core::models::{REGISTRY, lookup};
use brdfx_fit::report::{fit_toml, set_arguments};
use brdfx_fit::space::Tie;
use brdfx_fit::table::{csv, fit_material, markdown};
use brdfx_fit::{FitOptions, FitPoints, Grid, Metric, Reference, fit, fit_isotropic};
use std::path::{Path, PathBuf};

/// Whether a model argument names a MERL `.binary` file.
pub fn is_merl_file(model: &str) -> bool {
    model.ends_with(".binary")
}

/// A MERL file as a measured model (trilinear), or a one-line error naming the file.
pub fn load_measured(path: &str) -> Result<Measured, String> {
    let bytes = brdfx_io::read_capped(Path::new(path), READ_CAP_BYTES, "MERL file")
        .map_err(|e| e.to_string())?;
    Measured::from_bytes(&bytes, Interpolation::Trilinear).map_err(|e| format!("{path}: {e}"))
}

/// The material's name: the file name without `.binary`.
fn material_name(path: &str) -> String {
    Path::new(path)
        .file_stem()
        .map_or(path.to_string(), |s| s.to_string_lossy().into_owned())
}

fn check_binary_output(path: &Path) -> Result<(), String> {
    if path.extension().and_then(|e| e.to_str()) != Some("binary") {
        return Err(format!(
            "{}: a MERL file must end in .binary",
            path.display()
        ));
    }
    Ok(())
}

pub fn tabulate_command(args: &TabulateArgs) -> CliResult {
    check_binary_output(&args.output)?;
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let model = info.instantiate(&values).map_err(|e| e.to_string())?;
    let table = tabulate(model.as_ref());
    write_file(&args.output, &table.to_bytes())?;
    say!(
        "{}: {} tabulated into the MERL grid ({} of 1458000 bins below the horizon, unmeasured)",
        args.output.display(),
        info.id,
        table.unmeasured_bins()
    );
    Ok(())
}

pub fn fit_command(args: &FitArgs) -> CliResult {
    let metric = Metric::parse(&args.metric)?;
    let fit_points = FitPoints::parse(&args.grid, args.cutoff)?;
    let report_grid = Grid {
        cutoff_degrees: args.cutoff,
        ..Grid::REPORT
    };
    if args.all {
        return fit_all(args, metric, &fit_points, &report_grid);
    }
    let [model, data] = args.inputs.as_slice() else {
        return Err(
            "brdfx fit takes MODEL DATA.binary (or --all DATA.binary…), e.g. brdfx fit ggx gold.binary"
                .to_string(),
        );
    };
    let info = lookup(model).map_err(|e| e.to_string())?;
    let base = parameters(info, &args.set)?;
    let mut init = base.clone();
    init.apply_assignments(&args.init)
        .map_err(|e| e.to_string())?;
    let fixed: Vec<String> = args
        .set
        .iter()
        .filter_map(|a| a.split_once('=').map(|(name, _)| name.trim().to_string()))
        .collect();
    let measured = load_measured(data)?;
    let ties = args
        .tie
        .iter()
        .map(|t| Tie::parse(t))
        .collect::<Result<Vec<_>, _>>()?;
    let options = FitOptions {
        metric,
        fixed,
        ties,
        grey: args.grey.clone(),
        start_fractions: FitOptions::start_fractions_for(args.starts as usize),
        ..FitOptions::default()
    };
    let fit_reference = fit_points.reference(&measured)?;
    let found = if args.isotropic {
        fit_isotropic(info, &base, &init, &fit_reference, &options)?
    } else {
        fit(info, &base, &init, &fit_reference, &options)?
    };
    let errors = found.errors(&Reference::measured(&measured, &report_grid)?);
    say!(
        "{} fitted to {} ({} metric, on the {})",
        info.id,
        data,
        metric.name(),
        fit_points.describe()
    );
    say!("{}", set_arguments(&found.values));
    for (start, error) in &found.other_minima {
        say!(
            "start {start} ended in another minimum: {} {error:.6e}, {:.1} % above the best (start {})",
            metric.name(),
            100.0 * (error / found.error - 1.0),
            found.best_start
        );
    }
    if let Some((error, values)) = &found.untied {
        say!(
            "untied from this isotropic optimum: {} {error:.6e} on the fitted points against {:.6e} ({}); not kept, the data are isotropic (docs/fitting.md)",
            metric.name(),
            found.error,
            brdfx_fit::report::set_line(values)
        );
    }
    for bound in &found.at_bounds {
        say!("at a bound: {bound} (admissible range; the fit could not go further)");
    }
    for m in Metric::ALL {
        say!("error {:<9} {:.6e}", m.name(), errors.get(m));
    }
    say!(
        "{} iterations, {} evaluations, {} starts (best: {}), {}, {:.2} s",
        found.iterations,
        found.evaluations,
        found.starts,
        found.best_start,
        found.termination,
        found.seconds
    );
    if let Some(dir) = &args.figures {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let fitted = info.instantiate(&found.values).map_err(|e| e.to_string())?;
        let title = format!("{} fitted to {}", info.id, material_name(data));
        let files =
            brdfx_paper::fit_figure::write_fit_figures(&measured, fitted.as_ref(), &title, dir)
                .map_err(|e| e.to_string())?;
        say!("wrote {} figure files into {}", files.len(), dir.display());
    }
    let toml = fit_toml(&found, data, &errors);
    match &args.output {
        Some(path) => {
            write_file(path, toml.as_bytes())?;
            say!("wrote {}", path.display());
        }
        None => say!("\n{toml}"),
    }
    Ok(())
}

fn fit_all(
    args: &FitArgs,
    metric: Metric,
    fit_points: &FitPoints,
    report_grid: &Grid,
) -> CliResult {
    if args.inputs.is_empty() {
        return Err("brdfx fit --all takes one or more DATA.binary files".to_string());
    }
    if !args.set.is_empty() || !args.init.is_empty() || !args.tie.is_empty() {
        return Err("--set, --init and --tie apply to one model; not with --all".to_string());
    }
    let out: PathBuf = args.out.clone();
    let models: Vec<_> = REGISTRY.to_vec();
    let options = FitOptions {
        metric,
        grey: args.grey.clone(),
        start_fractions: FitOptions::start_fractions_for(args.starts as usize),
        ..FitOptions::default()
    };
    let started = std::time::Instant::now();
    let csv_path = out.join("fits.csv");
    let md_path = out.join("fits.md");
    let mut rows = Vec::new();
    let mut skipped = Vec::new();
    for data in &args.inputs {
        // A file that cannot be read or fitted is named and skipped, so that one bad file in a
        // long run costs only itself.
        // Every reason names the file: `load_measured`'s do already.
        let result = load_measured(data).and_then(|measured| {
            let named = |e: String| format!("{data}: {e}");
            Ok(fit_material(
                &material_name(data),
                &fit_points.reference(&measured).map_err(named)?,
                &Reference::measured(&measured, report_grid).map_err(named)?,
                &models,
                &options,
            ))
        });
        let (mut material_rows, failures) = match result {
            Ok(fitted) => fitted,
            Err(reason) => {
                eprintln!("brdfx: warning: skipped {reason}");
                skipped.push(data.clone());
                continue;
            }
        };
        for failure in failures {
            eprintln!("brdfx: warning: {failure}");
        }
        if let Some(best) = material_rows.first() {
            say!(
                "{}: best {} ({} {:.4e}), {:.1} s so far",
                best.material,
                best.model,
                metric.name(),
                best.errors.get(metric),
                started.elapsed().as_secs_f64()
            );
        }
        rows.append(&mut material_rows);
        // The table so far, after every material: a run stopped midway keeps what it did.
        write_file(&csv_path, csv(&rows).as_bytes())?;
        write_file(&md_path, markdown(&rows, metric).as_bytes())?;
    }
    let fitted = args.inputs.len() - skipped.len();
    if fitted == 0 {
        return Err(format!(
            "no file could be fitted ({} skipped, reasons above)",
            skipped.len()
        ));
    }
    say!(
        "{fitted} materials × {} models in {:.1} s: wrote {} and {}",
        models.len(),
        started.elapsed().as_secs_f64(),
        csv_path.display(),
        md_path.display()
    );
    if !skipped.is_empty() {
        return Err(format!(
            "the table leaves out {} of {} files, which could not be fitted: {}",
            skipped.len(),
            args.inputs.len(),
            skipped.join(", ")
        ));
    }
    Ok(())
}
