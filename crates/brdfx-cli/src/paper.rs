//! `brdfx paper`: the reproduction of the paper, written into one directory.

use crate::CliResult;
use crate::args::PaperArgs;
use brdfx_paper::{PaperOptions, reproduce};

pub fn paper(args: &PaperArgs) -> CliResult {
    let start = std::time::Instant::now();
    let output = reproduce(&PaperOptions {
        out_dir: args.out.clone(),
        timing: !args.no_timing,
    })
    .map_err(|e| e.to_string())?;
    let summary = &output.summary;
    say!(
        "wrote {} files into {} in {:.1} s",
        output.files.len(),
        args.out.display(),
        start.elapsed().as_secs_f64()
    );
    say!(
        "mean efficiency gain {:.2} % (published 27.3 %); see {}",
        summary["efficiency_gain_percent"]["mean_approx_merge"]
            .as_f64()
            .unwrap_or(f64::NAN),
        args.out.join("report.md").display()
    );
    Ok(())
}
