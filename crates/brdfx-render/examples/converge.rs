//! The convergence study and the IBL rate without the CLI (a smaller release build):
//! `converge [SIZE] [REFERENCE_SPP] [MAX_SPP] [RATE_SIZE] [RATE_SPP]`. Prints every frame of
//! the sweep as `material,sampling,spp,seconds,rmse`; `brdfx converge` runs the same study
//! and adds the tables and the plot.

use brdfx_render::converge::{StudySettings, convergence_study, ibl_throughput};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<u32> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()?;
    let arg = |i: usize, default: u32| args.get(i).copied().unwrap_or(default);
    let settings = StudySettings {
        size: arg(0, 64),
        reference_spp: arg(1, 16384),
        max_spp: arg(2, 1024),
        seed: 1,
    };
    let results = convergence_study(&settings, &|line| eprintln!("{line}"))?;
    println!("material,sampling,spp,seconds,rmse");
    for r in &results {
        eprintln!(
            "{}: {} pixels, reference {:.1} s, reference RMS {:.4}",
            r.material.label, r.pixels, r.reference_seconds, r.reference_rms
        );
        for (sampling, points) in &r.sweeps {
            for p in points {
                println!(
                    "{},{},{},{:.6},{:.6e}",
                    r.material.model, sampling, p.spp, p.seconds, p.rmse
                );
            }
        }
    }
    for (sampling, seconds, rate) in ibl_throughput(arg(3, 512), arg(4, 8), 1)? {
        println!("rate,{sampling},{seconds:.4},{rate:.0}");
    }
    Ok(())
}
