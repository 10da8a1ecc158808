//! Writes `fig9.png` into a folder and prints the report: `fig9 OUT_DIR [--timing]`.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = args.first().map_or("fig9-out", String::as_str);
    let timing = args.iter().any(|a| a == "--timing");
    let report = brdfx_render::fig9(std::path::Path::new(dir), timing)?;
    println!("{}", report.markdown());
    Ok(())
}
