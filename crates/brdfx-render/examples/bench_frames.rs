//! Prints the render benchmark table: `bench_frames [SIZE] [REPEATS] [MODEL…]`.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let size = args.first().map_or(Ok(1024), |s| s.parse())?;
    let repeats = args.get(1).map_or(Ok(15), |s| s.parse())?;
    let models: Vec<&str> = if args.len() > 2 {
        args[2..].iter().map(String::as_str).collect()
    } else {
        vec!["blinn", "f16", "f416"]
    };
    let timings = brdfx_render::bench_frames(size, &models, repeats)?;
    print!("{}", brdfx_render::bench::timing_table(&timings));
    Ok(())
}
