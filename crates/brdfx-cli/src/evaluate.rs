//! `brdfx eval`: one model, one pair of directions.

use crate::CliResult;
use crate::args::{Angles, EvalArgs};
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::models::lookup;
use brdfx_core::{ModelInfo, ParamValues};
use serde_json::json;

/// The model's defaults with every `NAME=VALUE` applied, or the first error.
pub fn parameters(info: &ModelInfo, assignments: &[String]) -> Result<ParamValues, String> {
    let mut values = info.defaults();
    for assignment in assignments {
        let (name, text) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set expects NAME=VALUE, got '{assignment}'"))?;
        values
            .set_text(name.trim(), text)
            .map_err(|e| e.to_string())?;
    }
    Ok(values)
}

fn direction(angles: Angles) -> brdfx_core::glam::Vec3 {
    direction_from_spherical(
        angles.theta_degrees.to_radians(),
        angles.phi_degrees.to_radians(),
    )
}

pub fn eval(args: &EvalArgs) -> CliResult {
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let model = info.instantiate(&values).map_err(|e| e.to_string())?;
    let (l, v) = (direction(args.light), direction(args.view));
    let f = model.f(l, v);
    let note = if l.z <= 0.0 || v.z <= 0.0 {
        Some("a direction is at or below the horizon: f = 0 by convention")
    } else {
        None
    };
    if args.json {
        let out = json!({
            "model": info.id,
            "light_degrees": [args.light.theta_degrees, args.light.phi_degrees],
            "view_degrees": [args.view.theta_degrees, args.view.phi_degrees],
            "f": [f.x, f.y, f.z],
            "note": note,
        });
        say!("{out}");
    } else {
        say!("{:.9} {:.9} {:.9}", f.x, f.y, f.z);
        if let Some(note) = note {
            eprintln!("brdfx: note: {note}");
        }
    }
    Ok(())
}
