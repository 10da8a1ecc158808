//! Prints the GPU lobe benchmark: `cargo run -p brdfx-gpu --example bench_gpu [COUNT]`.

fn main() -> Result<(), brdfx_gpu::GpuError> {
    let count = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1 << 20);
    let Some(ctx) = brdfx_gpu::GpuContext::new()? else {
        eprintln!("no GPU adapter");
        return Ok(());
    };
    let timings = brdfx_gpu::bench::bench_lobes(&ctx, count)?;
    print!("{}", brdfx_gpu::bench::report(&ctx, &timings));
    Ok(())
}
