//! `cargo bench -p brdfx-fit`: the timings of `brdfx bench --fit` (see `brdfx_fit::bench`),
//! built with the release profile without building the whole CLI. `BRDFX_BENCH_QUICK=1` runs
//! the quick variant.

fn main() {
    let quick = std::env::var("BRDFX_BENCH_QUICK").is_ok_and(|v| v == "1");
    let b = brdfx_fit::bench::run(quick, &mut |material, seconds| {
        eprintln!("  {material}: {seconds:.1} s")
    });
    println!("{b:#?}");
    println!(
        "one metric's residuals: {:.1} ns per pair",
        b.residuals_ms * 1e6 / b.report_pairs as f64
    );
}
