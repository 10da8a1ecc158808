//! Side-by-side timings of each sampler's three forms and of its model's `f_columns`, for the
//! models of every column strategy (GGX visible normals, the cosine-power pieces of `f416`,
//! Blinn's power, Beckmann's half vectors of Cook-Torrance and Ward, Ashikhmin-Shirley's, the
//! mirror lobe of Phong; Lambert's cosine-weighted hemisphere as the floor): ns per pair or
//! sample of `Brdf::f_columns`, `Brdf::sample` (one dynamic call per draw),
//! `Brdf::sample_columns`, `Brdf::sample_rows`, `Brdf::pdf` and `Brdf::pdf_columns`, one core, data in cache
//! (4 views × 256 draws, as `brdfx bench`). The models and forms are timed in turn, round after
//! round, and each figure is the median over the rounds of the medians within one, so drift on
//! a shared machine touches every column alike. `cargo bench -p brdfx-core --bench sampling`;
//! `-- --rounds N` for another number of rounds (default 15).

use brdfx_core::Brdf;
use brdfx_core::columns::PairColumns;
use brdfx_core::glam::Vec3;
use brdfx_core::models::find;
use brdfx_core::timing::{
    DrawLayout, direction_pairs, median_of, median_seconds, time_brdf, time_sampler,
    time_sampler_batch,
};
use std::hint::black_box;

const MODELS: [&str; 8] = [
    "ggx",
    "f416",
    "blinn",
    "cook_torrance",
    "ward",
    "ashikhmin_shirley",
    "phong",
    "lambert",
];

/// ns per pair of [`Brdf::pdf`] (`scalar`) or [`Brdf::pdf_columns`] over `pairs`.
fn time_pdf(model: &dyn Brdf, pairs: &[(Vec3, Vec3)], scalar: bool) -> f64 {
    let columns = PairColumns::from_pairs(pairs);
    let mut out = vec![0.0f32; pairs.len()];
    let seconds = median_seconds(2, 21, || {
        if scalar {
            for (o, &(l, v)) in out.iter_mut().zip(pairs) {
                *o = model.pdf(black_box(v), black_box(l));
            }
        } else {
            model.pdf_columns(black_box(&columns), &mut out);
        }
        black_box(&out);
    });
    seconds * 1e9 / pairs.len() as f64
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rounds = args
        .iter()
        .position(|a| a == "--rounds")
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse().ok())
        .unwrap_or(15usize);
    let views: Vec<Vec3> = direction_pairs(4).into_iter().map(|(_, v)| v).collect();
    let pairs = direction_pairs(1024);
    let models: Vec<Box<dyn Brdf>> = MODELS
        .iter()
        .map(|id| find(id).expect("a registered model").default_model())
        .collect();
    // [model][form][round]: f_columns, sample, sample_columns, pdf, pdf_columns, sample_rows.
    let mut times = vec![[(); 6].map(|_| Vec::new()); MODELS.len()];
    for _ in 0..rounds {
        for (model, t) in models.iter().zip(&mut times) {
            let m = model.as_ref();
            t[0].push(time_brdf(m, &pairs, 21).columns_ns);
            t[1].push(time_sampler(m, &views, 256, 21));
            t[2].push(time_sampler_batch(m, &views, 256, 21, DrawLayout::Columns));
            t[3].push(time_pdf(m, &pairs, true));
            t[4].push(time_pdf(m, &pairs, false));
            t[5].push(time_sampler_batch(m, &views, 256, 21, DrawLayout::Rows));
        }
    }
    println!(
        "ns per pair/sample, one core, medians of {rounds} interleaved rounds\n\
         {:<18} {:>9} {:>8} {:>8} {:>8} {:>11} {:>8} {:>8} {:>11}",
        "model",
        "f_columns",
        "sample",
        "s.cols",
        "s.rows",
        "s.cols/f_c",
        "pdf",
        "p.cols",
        "sample/s.c"
    );
    for (id, t) in MODELS.iter().zip(&times) {
        let [f, s, sc, p, pc, sr] = [0, 1, 2, 3, 4, 5].map(|k| median_of(&t[k]));
        println!(
            "{id:<18} {f:>9.2} {s:>8.1} {sc:>8.2} {sr:>8.2} {:>11.2} {p:>8.1} {pc:>8.2} {:>11.1}",
            sc / f,
            s / sc
        );
    }
}
