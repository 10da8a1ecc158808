//! `brdfx sample`: directions drawn by a model's importance sampler for one view, as CSV.

use crate::CliResult;
use crate::args::SampleArgs;
use crate::evaluate::{direction, parameters};
use brdfx_core::geometry::spherical_from_direction;
use brdfx_core::models::lookup;
use brdfx_core::sampling::random::uniform_pair;

/// Prints `theta_deg,phi_deg,pdf,weight_r,weight_g,weight_b` for each draw that returns a
/// direction; draw `i` uses `uniform_pair(seed, 0, i, 0)`.
pub fn sample(args: &SampleArgs) -> CliResult {
    let info = lookup(&args.model).map_err(|e| e.to_string())?;
    let values = parameters(info, &args.set)?;
    let model = info.instantiate(&values).map_err(|e| e.to_string())?;
    let v = direction(args.view);
    if v.z <= 0.0 {
        return Err(format!(
            "--view θ = {}° is at or below the horizon: nothing to sample",
            args.view.theta_degrees
        ));
    }
    say!("theta_deg,phi_deg,pdf,weight_r,weight_g,weight_b");
    for i in 0..args.samples {
        if let Some(s) = model.sample(v, uniform_pair(args.seed, 0, i, 0)) {
            let (theta, phi) = spherical_from_direction(s.l);
            say!(
                "{:.6},{:.6},{:.9e},{:.9e},{:.9e},{:.9e}",
                theta.to_degrees(),
                phi.to_degrees(),
                s.pdf,
                s.weight.x,
                s.weight.y,
                s.weight.z
            );
        }
    }
    Ok(())
}
