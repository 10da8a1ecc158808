//! Renders the default teapot, or a scene file, to an image: `render_scene [SCENE.toml] OUT`.

use brdfx_render::{Scene, render};
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (scene, out) = match args.as_slice() {
        [out] => (Scene::default_teapot(), out.clone()),
        [scene, out] => (Scene::from_file(Path::new(scene))?, out.clone()),
        _ => return Err("usage: render_scene [SCENE.toml] OUT.png".into()),
    };
    let start = std::time::Instant::now();
    let frame = render(&scene, &|_| {})?;
    eprintln!("rendered in {:.1} ms", start.elapsed().as_secs_f64() * 1e3);
    frame.save(Path::new(&out), scene.output.exposure)?;
    Ok(())
}
