//! Criterion benches of the specular lobes, scalar and batched, with the data in cache
//! (4096 values of `c` over the highlight; see `brdfx_core::timing::highlight_inputs`).
//! `brdfx bench` runs the same kernels with a lighter harness.

use brdfx_core::batch::Lobe;
use brdfx_core::join::JoinRule;
use brdfx_core::lobe::{CosinePower, TwoPieceLobe};
use brdfx_core::timing::highlight_inputs;
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

fn lobes(n: f32) -> Vec<Lobe> {
    vec![
        Lobe::Blinn { n },
        Lobe::CosinePower {
            power: CosinePower::A4,
            n,
        },
        Lobe::CosinePower {
            power: CosinePower::A16,
            n,
        },
        Lobe::TwoPiece(TwoPieceLobe::f416(n, JoinRule::Exact)),
        Lobe::TwoPiece(TwoPieceLobe::f416(n, JoinRule::PaperChebyshev)),
        Lobe::Schlick { n },
        Lobe::Gauss { n },
    ]
}

fn bench_lobes(c: &mut Criterion) {
    let n = 120.0;
    let inputs = highlight_inputs(4096, n);
    let mut out = vec![0.0f32; inputs.len()];
    let mut group = c.benchmark_group("lobe");
    group.throughput(Throughput::Elements(inputs.len() as u64));
    for (index, lobe) in lobes(n).iter().enumerate() {
        let name = format!("{}#{index}", lobe.label());
        group.bench_with_input(BenchmarkId::new("scalar", &name), lobe, |b, lobe| {
            b.iter(|| {
                let mut sum = 0.0f32;
                for &c in &inputs {
                    sum += lobe.eval(black_box(c));
                }
                sum
            })
        });
        group.bench_with_input(BenchmarkId::new("batch", &name), lobe, |b, lobe| {
            b.iter(|| lobe.eval_batch(black_box(&inputs), &mut out))
        });
    }
    group.finish();
}

/// Every registered model at its defaults, `f(L, V)` over 1024 cosine-distributed pairs.
fn bench_models(c: &mut Criterion) {
    let pairs = brdfx_core::timing::direction_pairs(1024);
    let mut group = c.benchmark_group("brdf");
    group.throughput(Throughput::Elements(pairs.len() as u64));
    for info in brdfx_core::models::REGISTRY {
        let model = info.default_model();
        group.bench_function(info.id, |b| {
            b.iter(|| {
                let mut sum = brdfx_core::glam::Vec3::ZERO;
                for &(l, v) in &pairs {
                    sum += model.f(black_box(l), black_box(v));
                }
                sum
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_lobes, bench_models);
criterion_main!(benches);
