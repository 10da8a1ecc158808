//! `brdfx albedo`: directional albedo of one model over incident angles, as CSV with the Monte
//! Carlo standard error of every value.

use crate::CliResult;
use crate::args::{AlbedoArgs, AlbedoStrategyArg};
use crate::evaluate::parameters;
use crate::fitting::{is_merl_file, load_measured};
use brdfx_core::Brdf;
use brdfx_core::albedo::{AlbedoStrategy, estimate_albedo};
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::models::lookup;
use std::fmt::Write;

fn strategy(arg: AlbedoStrategyArg) -> AlbedoStrategy {
    match arg {
        AlbedoStrategyArg::Uniform => AlbedoStrategy::Uniform,
        AlbedoStrategyArg::Cosine => AlbedoStrategy::Cosine,
        AlbedoStrategyArg::Brdf => AlbedoStrategy::Brdf,
        AlbedoStrategyArg::Mis => AlbedoStrategy::Mis,
    }
}

pub fn albedo(args: &AlbedoArgs) -> CliResult {
    if !args.phi.is_finite() || args.phi.abs() > 360.0 {
        return Err(format!("φ = {}° is outside [-360, 360]", args.phi));
    }
    let model: Box<dyn Brdf> = if is_merl_file(&args.model) {
        if !args.set.is_empty() {
            return Err("a MERL file has no parameters (no --set)".to_string());
        }
        Box::new(load_measured(&args.model)?)
    } else {
        let info = lookup(&args.model).map_err(|e| e.to_string())?;
        info.instantiate(&parameters(info, &args.set)?)
            .map_err(|e| e.to_string())?
    };
    let strategy = strategy(args.strategy);
    let mut csv = String::from("theta_deg,albedo_r,albedo_g,albedo_b,stderr_r,stderr_g,stderr_b\n");
    for &theta in &args.theta.0 {
        let v = direction_from_spherical(theta.to_radians(), args.phi.to_radians());
        let e = estimate_albedo(
            model.as_ref(),
            v,
            args.samples as usize,
            strategy,
            args.seed,
        );
        let (m, s) = (e.mean, e.standard_error);
        writeln!(
            csv,
            "{theta},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
            m.x, m.y, m.z, s.x, s.y, s.z
        )
        .expect("writing to a String cannot fail");
    }
    match &args.output {
        Some(path) => crate::output::write_file(path, csv.as_bytes()),
        None => {
            for line in csv.lines() {
                say!("{line}");
            }
            Ok(())
        }
    }
}
