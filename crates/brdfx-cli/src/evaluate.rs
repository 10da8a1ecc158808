//! `brdfx eval`: one model, one pair of directions.

use crate::CliResult;
use crate::args::{Angles, EvalArgs};
use crate::fitting::{is_merl_file, load_measured};
use crate::gpu::context;
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::glam::Vec3;
use brdfx_core::models::lookup;
use brdfx_core::{Brdf, ModelInfo, ParamValues};
use brdfx_gpu::{BrdfFile, evaluate_builtin};
use serde_json::json;
use std::path::Path;

/// The model's defaults with every `NAME=VALUE` applied, or the first error.
pub fn parameters(info: &ModelInfo, assignments: &[String]) -> Result<ParamValues, String> {
    let mut values = info.defaults();
    values
        .apply_assignments(assignments)
        .map_err(|e| e.to_string())?;
    Ok(values)
}

/// Whether a model argument names a Disney `.brdf` file rather than a built-in model: it ends
/// in `.brdf`, or it is a path (has a directory part) to an existing file other than a MERL
/// `.binary` file.
pub fn is_brdf_file(model: &str) -> bool {
    let path = Path::new(model);
    model.ends_with(".brdf")
        || (!is_merl_file(model) && path.components().count() > 1 && path.is_file())
}

/// Loads a `.brdf` file, printing its warnings, with `--set` applied to its parameters.
pub fn load_brdf_file(
    path: &str,
    assignments: &[String],
) -> Result<(BrdfFile, ParamValues), String> {
    let file = BrdfFile::load(path).map_err(|e| e.to_string())?;
    for warning in &file.warnings {
        eprintln!("brdfx: warning: {warning}");
    }
    let mut values = file.defaults();
    values
        .apply_assignments(assignments)
        .map_err(|e| e.to_string())?;
    Ok((file, values))
}

pub fn direction(angles: Angles) -> Vec3 {
    direction_from_spherical(
        angles.theta_degrees.to_radians(),
        angles.phi_degrees.to_radians(),
    )
}

/// `f(L, V)` on the CPU (built-in models) and on the GPU (`.brdf` files, or with `--gpu`).
struct Evaluation {
    model: String,
    cpu: Option<Vec3>,
    gpu: Option<Vec3>,
    /// The sampler's density `pdf(V, L)` (sr⁻¹), with `--pdf`.
    pdf: Option<f32>,
}

fn evaluate(args: &EvalArgs, l: Vec3, v: Vec3) -> Result<Evaluation, String> {
    if is_merl_file(&args.model) {
        if !args.set.is_empty() || args.gpu {
            return Err("a MERL file has no parameters and evaluates on the CPU only".to_string());
        }
        let measured = load_measured(&args.model)?;
        return Ok(Evaluation {
            model: args.model.clone(),
            cpu: Some(measured.f(l, v)),
            gpu: None,
            pdf: args.pdf.then(|| measured.pdf(v, l)),
        });
    }
    if is_brdf_file(&args.model) {
        if args.pdf {
            return Err("--pdf needs a built-in model (a .brdf file has no sampler)".to_string());
        }
        let (file, values) = load_brdf_file(&args.model, &args.set)?;
        let ctx = context("evaluating a .brdf file")?;
        let f = file
            .evaluate(&ctx, &values, &[(l, v)])
            .map_err(|e| e.to_string())?;
        return Ok(Evaluation {
            model: args.model.clone(),
            cpu: None,
            gpu: f.first().copied(),
            pdf: None,
        });
    }
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let model = info.instantiate(&values).map_err(|e| e.to_string())?;
    let gpu = if args.gpu {
        let ctx = context("--gpu")?;
        let f = evaluate_builtin(&ctx, info.id, &values, &[(l, v)]).map_err(|e| e.to_string())?;
        f.first().copied()
    } else {
        None
    };
    Ok(Evaluation {
        model: info.id.to_string(),
        cpu: Some(model.f(l, v)),
        gpu,
        pdf: args.pdf.then(|| model.pdf(v, l)),
    })
}

pub fn eval(args: &EvalArgs) -> CliResult {
    let (l, v) = (direction(args.light), direction(args.view));
    let result = evaluate(args, l, v)?;
    let note = (l.z <= 0.0 || v.z <= 0.0)
        .then_some("a direction is at or below the horizon: f = 0 by convention");
    let rgb = |f: Option<Vec3>| f.map(|f| [f.x, f.y, f.z]);
    if args.json {
        let out = json!({
            "model": result.model,
            "light_degrees": [args.light.theta_degrees, args.light.phi_degrees],
            "view_degrees": [args.view.theta_degrees, args.view.phi_degrees],
            "f": rgb(result.cpu.or(result.gpu)),
            "f_cpu": rgb(result.cpu),
            "f_gpu": rgb(result.gpu),
            "pdf": result.pdf,
            "note": note,
        });
        say!("{out}");
    } else {
        let line = |f: Vec3| format!("{:.9} {:.9} {:.9}", f.x, f.y, f.z);
        match (result.cpu, result.gpu) {
            (Some(cpu), Some(gpu)) => {
                say!("cpu {}", line(cpu));
                say!("gpu {}", line(gpu));
            }
            (Some(f), None) | (None, Some(f)) => say!("{}", line(f)),
            (None, None) => return Err("no value was computed".to_string()),
        }
        if let Some(pdf) = result.pdf {
            say!("pdf {pdf:.9}");
        }
        if let Some(note) = note {
            eprintln!("brdfx: note: {note}");
        }
    }
    Ok(())
}
