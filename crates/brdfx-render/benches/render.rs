//! Criterion bench of whole frames: the 1024×1024 teapot at 1 sample per pixel with one point
//! light, for Blinn, `f_16` and `f_416`, plus the visibility-only frame (constant shading).

use brdfx_render::bench::bench_scene;
use brdfx_render::{PreparedScene, RenderOptions, ShadingMode};
use criterion::{Criterion, criterion_group, criterion_main};

fn frames(c: &mut Criterion) {
    let mut group = c.benchmark_group("teapot_1024");
    group.sample_size(20);
    for model in ["blinn", "f16", "f416"] {
        let scene = bench_scene(1024, model).expect("bench scene");
        let prepared = PreparedScene::new(&scene).expect("bench scene builds");
        group.bench_function(model, |b| {
            b.iter(|| prepared.render(RenderOptions::default(), &|_| {}))
        });
    }
    let scene = bench_scene(1024, "f416").expect("bench scene");
    let prepared = PreparedScene::new(&scene).expect("bench scene builds");
    let constant = RenderOptions {
        shading: ShadingMode::Constant,
        aux: false,
        ..Default::default()
    };
    group.bench_function("visibility_only", |b| {
        b.iter(|| prepared.render(constant, &|_| {}))
    });
    group.finish();
}

criterion_group!(benches, frames);
criterion_main!(benches);
