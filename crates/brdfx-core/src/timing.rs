//! A small timing harness: medians of repeated runs, for `brdfx bench` and the paper's cost
//! table. Criterion benches cover the same kernels with full statistics.

use std::time::Instant;

/// Runs `work` `warmup` times, then `repeats` times timing each run, and returns the median
/// seconds of one run.
pub fn median_seconds(warmup: usize, repeats: usize, mut work: impl FnMut()) -> f64 {
    for _ in 0..warmup {
        work();
    }
    let mut times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let start = Instant::now();
            work();
            start.elapsed().as_secs_f64()
        })
        .collect();
    median(&mut times)
}

/// The median of a non-empty slice (sorts it); NaN for an empty one.
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(|a, b| a.total_cmp(b));
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        0.5 * (values[mid - 1] + values[mid])
    }
}

/// [`median`] of the values without reordering them (it sorts a copy); NaN for none.
pub fn median_of(values: &[f64]) -> f64 {
    median(&mut values.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&mut []).is_nan());
    }

    #[test]
    fn median_of_leaves_its_input_alone() {
        let values = [3.0, 1.0, 4.0, 2.0];
        assert_eq!(median_of(&values), 2.5);
        assert_eq!(values, [3.0, 1.0, 4.0, 2.0]);
        assert!(median_of(&[]).is_nan());
    }
}

/// Nanoseconds per evaluation of one lobe, on the scalar and on the batched path.
#[derive(Clone, Debug, PartialEq)]
pub struct LobeTiming {
    pub label: String,
    /// One call of [`crate::batch::Lobe::eval`] per input, each input passed through
    /// `black_box` so the loop cannot be vectorised: the cost a branchy shader pays per point.
    pub scalar_ns: f64,
    /// The scalar path over the same inputs sorted by angle, as neighbouring pixels of a
    /// highlight arrive: branches become predictable.
    pub scalar_coherent_ns: f64,
    /// [`crate::batch::Lobe::eval_batch`] over the whole input slice, divided by its length.
    pub batch_ns: f64,
}

/// `count` values of `c = cos γ` with `γ` spread evenly over `[0, 1.25 · lim(n)]` (capped at
/// `π/2`), in a fixed pseudo-random order: the highlight and a margin past its cut, where a
/// renderer spends its specular work, with branches that a predictor cannot learn.
pub fn highlight_inputs(count: usize, n: f32) -> Vec<f32> {
    let lim = crate::join::lim_angle(crate::lobe::CosinePower::A16, f64::from(n))
        .unwrap_or(std::f64::consts::FRAC_PI_2);
    let gamma_max = (1.25 * lim).min(std::f64::consts::FRAC_PI_2);
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut values: Vec<f32> = (0..count)
        .map(|i| ((i as f64 + 0.5) / count as f64 * gamma_max).cos() as f32)
        .collect();
    // Fisher-Yates with a fixed xorshift sequence: the same order on every run.
    for i in (1..values.len()).rev() {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        values.swap(i, (state % (i as u64 + 1)) as usize);
    }
    values
}

/// Times `lobe` over `inputs` (see [`LobeTiming`]), median of `repeats` runs after a warm-up.
pub fn time_lobe(lobe: &crate::batch::Lobe, inputs: &[f32], repeats: usize) -> LobeTiming {
    use std::hint::black_box;
    let count = inputs.len().max(1) as f64;
    let scalar_over = |values: &[f32]| {
        median_seconds(2, repeats, || {
            let mut sum = 0.0f32;
            for &c in values {
                sum += lobe.eval(black_box(c));
            }
            black_box(sum);
        })
    };
    let scalar = scalar_over(inputs);
    let mut sorted = inputs.to_vec();
    sorted.sort_by(|a, b| b.total_cmp(a));
    let scalar_coherent = scalar_over(&sorted);
    let mut out = vec![0.0f32; inputs.len()];
    let batch = median_seconds(2, repeats, || {
        lobe.eval_batch(black_box(inputs), &mut out);
        black_box(&out);
    });
    LobeTiming {
        label: lobe.label(),
        scalar_ns: scalar * 1e9 / count,
        scalar_coherent_ns: scalar_coherent * 1e9 / count,
        batch_ns: batch * 1e9 / count,
    }
}

/// `count` direction pairs `(L, V)` for timing models: both cosine-distributed over the upper
/// hemisphere from a Fibonacci lattice, `V` in a scrambled order, the same on every run.
pub fn direction_pairs(count: usize) -> Vec<(glam::Vec3, glam::Vec3)> {
    use crate::albedo::{cosine_sample, fibonacci_point};
    (0..count)
        .map(|k| {
            let l = cosine_sample(fibonacci_point(k, count));
            let v = cosine_sample(fibonacci_point((k * 7 + 3) % count, count));
            (l, v)
        })
        .collect()
}

/// Nanoseconds per evaluation of a model four ways (medians of `repeats` runs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrdfTiming {
    /// One dynamic call of [`crate::Brdf::f`] per pair.
    pub scalar_ns: f64,
    /// [`crate::Brdf::f_batch`] over all pairs (one dynamic call, pairs as `(Vec3, Vec3)`).
    pub batch_ns: f64,
    /// [`crate::Brdf::f_columns`] over all pairs (structure of arrays, vectorised).
    pub columns_ns: f64,
    /// [`crate::Brdf::f_triples`] over all pairs held as `x, y, z` rows (NumPy's `(N, 3)`
    /// layout: the same loop reading and writing interleaved numbers).
    pub triples_ns: f64,
    /// The arithmetic floor: [`crate::Brdf::eval_local_columns`] over the same pairs normalised
    /// beforehand (outside the timed region), i.e. the model's `eval_local` alone in the
    /// columns path's vectorised loop, with no normalisation, no horizon or finiteness check
    /// and no clamp: the lobe-plus-geometry arithmetic that `columns_ns` is measured against.
    pub arithmetic_ns: f64,
}

impl BrdfTiming {
    /// `columns_ns / arithmetic_ns`: what the columns path pays on top of the model's own
    /// arithmetic (normalisation, guards, and for a model that goes pair by pair, the lost
    /// vectorisation); below 1 where `f_columns` runs a faster form than `eval_local`
    /// (the two-piece lobes' branch-free batch form).
    pub fn columns_over_arithmetic(&self) -> f64 {
        self.columns_ns / self.arithmetic_ns
    }
}

/// [`BrdfTiming`] of `model` over `pairs`.
pub fn time_brdf(
    model: &dyn crate::Brdf,
    pairs: &[(glam::Vec3, glam::Vec3)],
    repeats: usize,
) -> BrdfTiming {
    use crate::columns::{PairColumns, RgbColumns};
    use std::hint::black_box;
    let count = pairs.len().max(1) as f64;
    let scalar = median_seconds(2, repeats, || {
        let mut sum = glam::Vec3::ZERO;
        for &(l, v) in pairs {
            sum += model.f(l, v);
        }
        black_box(sum);
    });
    let mut out = vec![glam::Vec3::ZERO; pairs.len()];
    let batched = median_seconds(2, repeats, || {
        model.f_batch(black_box(pairs), &mut out);
        black_box(&out);
    });
    let mut rgb = RgbColumns::zeros(pairs.len());
    let mut time_columns = |columns: &PairColumns, run: &dyn Fn(&PairColumns, &mut RgbColumns)| {
        median_seconds(2, repeats, || {
            run(black_box(columns), &mut rgb);
            black_box(&rgb);
        })
    };
    let by_columns = time_columns(&PairColumns::from_pairs(pairs), &|p, o| {
        model.f_columns(p, o)
    });
    let unit = pairs
        .iter()
        .map(|&(l, v)| (unit_above_or_normal(l), unit_above_or_normal(v)));
    let arithmetic = time_columns(&unit.collect(), &|p, o| model.eval_local_columns(p, o));
    let (l, v): (Vec<[f32; 3]>, Vec<[f32; 3]>) = pairs
        .iter()
        .map(|(l, v)| (l.to_array(), v.to_array()))
        .unzip();
    let mut triples = vec![[0.0; 3]; pairs.len()];
    let by_triples = median_seconds(2, repeats, || {
        model.f_triples(black_box(&l), black_box(&v), &mut triples);
        black_box(&triples);
    });
    BrdfTiming {
        scalar_ns: scalar * 1e9 / count,
        batch_ns: batched * 1e9 / count,
        columns_ns: by_columns * 1e9 / count,
        triples_ns: by_triples * 1e9 / count,
        arithmetic_ns: arithmetic * 1e9 / count,
    }
}

/// `d` normalised if that is a direction strictly above the horizon, the normal `+Z` otherwise:
/// an input that `eval_local` accepts.
fn unit_above_or_normal(d: glam::Vec3) -> glam::Vec3 {
    d.try_normalize()
        .filter(|d| d.z > 0.0)
        .unwrap_or(glam::Vec3::Z)
}

/// Nanoseconds per call of [`crate::Brdf::sample`] (scalar, one dynamic call per draw) over
/// `views × draws` pairs of view and uniform numbers (the counter-based PCG pairs); median of
/// `repeats` runs.
pub fn time_sampler(
    model: &dyn crate::Brdf,
    views: &[glam::Vec3],
    draws: u32,
    repeats: usize,
) -> f64 {
    use crate::sampling::random::uniform_pair;
    use std::hint::black_box;
    let us: Vec<[f32; 2]> = (0..draws).map(|i| uniform_pair(1, 0, i, 0)).collect();
    let count = (views.len() * us.len()).max(1) as f64;
    median_seconds(2, repeats, || {
        let mut sum = 0.0f32;
        for &v in views {
            for &u in &us {
                if let Some(s) = model.sample(black_box(v), black_box(u)) {
                    sum += s.pdf;
                }
            }
        }
        black_box(sum);
    }) * 1e9
        / count
}

/// How a batch of draws and its samples are held for [`time_sampler_batch`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawLayout {
    /// Structure of arrays: [`crate::Brdf::sample_columns`].
    Columns,
    /// Rows (NumPy's `(N, 3)` and `(N, 2)`): [`crate::Brdf::sample_rows`].
    Rows,
}

/// Nanoseconds per sample of [`crate::Brdf::sample_columns`] or [`crate::Brdf::sample_rows`]
/// (`layout`) over the same `views × draws` pairs as [`time_sampler`], all in one call; median
/// of `repeats` runs.
pub fn time_sampler_batch(
    model: &dyn crate::Brdf,
    views: &[glam::Vec3],
    draws: u32,
    repeats: usize,
    layout: DrawLayout,
) -> f64 {
    use crate::sampling::columns::{DrawColumns, DrawRows, SampleColumns, SampleRows};
    use crate::sampling::random::uniform_pair;
    use std::hint::black_box;
    let pairs: Vec<(glam::Vec3, [f32; 2])> = views
        .iter()
        .flat_map(|&v| (0..draws).map(move |i| (v, uniform_pair(1, 0, i, 0))))
        .collect();
    let columns = DrawColumns::from_draws(&pairs);
    let v: Vec<[f32; 3]> = pairs.iter().map(|(v, _)| v.to_array()).collect();
    let u: Vec<[f32; 2]> = pairs.iter().map(|&(_, u)| u).collect();
    let n = pairs.len();
    let mut out = SampleColumns::zeros(n);
    let (mut l, mut pdf, mut weight) = (vec![[0.0; 3]; n], vec![0.0; n], vec![[0.0; 3]; n]);
    median_seconds(2, repeats, || {
        match layout {
            DrawLayout::Columns => model.sample_columns(black_box(&columns), &mut out),
            DrawLayout::Rows => {
                let rows = SampleRows {
                    l: &mut l,
                    pdf: &mut pdf,
                    weight: &mut weight,
                };
                model.sample_rows(black_box(DrawRows { v: &v, u: &u }), rows, &mut out);
            }
        }
        black_box((&out, &l, &pdf, &weight));
    }) * 1e9
        / n.max(1) as f64
}

/// Nanoseconds per pair of [`crate::Brdf::f_columns`] over `count` pairs ([`direction_pairs`])
/// on `threads` threads: the pairs split into columns of [`BULK_CHUNK`] pairs, each thread
/// evaluating its contiguous share chunk by chunk into columns made beforehand (the kernel's
/// throughput on the whole machine, with the pairs and values in memory rather than in cache:
/// the figure the Python binding's `Model.eval` is set against). Median of `repeats` runs.
pub fn time_columns_threads(
    model: &dyn crate::Brdf,
    count: usize,
    threads: usize,
    repeats: usize,
) -> f64 {
    use crate::columns::{PairColumns, RgbColumns};
    let pairs = direction_pairs(count);
    let chunks: Vec<PairColumns> = pairs
        .chunks(BULK_CHUNK)
        .map(PairColumns::from_pairs)
        .collect();
    let mut outs: Vec<RgbColumns> = chunks.iter().map(|c| RgbColumns::zeros(c.len())).collect();
    let threads = threads.max(1);
    let share = chunks.len().div_ceil(threads).max(1);
    median_seconds(1, repeats, || {
        std::thread::scope(|scope| {
            for (inputs, outputs) in chunks.chunks(share).zip(outs.chunks_mut(share)) {
                scope.spawn(move || {
                    for (pairs, out) in inputs.iter().zip(outputs) {
                        model.f_columns(pairs, out);
                    }
                });
            }
        });
        std::hint::black_box(&outs);
    }) * 1e9
        / count.max(1) as f64
}

/// Pairs per chunk in [`time_columns_threads`].
pub const BULK_CHUNK: usize = 4096;

/// Nanoseconds per half vector drawn by each density of [`crate::sampling::half_vector`] at
/// shininess `n`: `powf`-Blinn's `c = u^(1/(n+1))` beside the exact cosine-power samplers
/// (`f_4`, `f_16`, `f_416`), Schlick's and the Rayleigh one; `(label, ns)`, medians of `repeats`.
pub fn time_half_vector_samplers(n: f32, draws: u32, repeats: usize) -> Vec<(String, f64)> {
    use crate::join::JoinRule;
    use crate::lobe::{CosinePower, TwoPieceLobe};
    use crate::sampling::cosine_power::CosinePowerSampler;
    use crate::sampling::half_vector::HalfVectorDensity;
    use crate::sampling::random::uniform_pair;
    use std::hint::black_box;
    let f416 = TwoPieceLobe::f416(n, JoinRule::Exact);
    let densities = [
        ("powf-Blinn", HalfVectorDensity::Power { n }),
        (
            "f4 exact",
            HalfVectorDensity::CosinePower(CosinePowerSampler::single(CosinePower::A4, n)),
        ),
        (
            "f16 exact",
            HalfVectorDensity::CosinePower(CosinePowerSampler::single(CosinePower::A16, n)),
        ),
        (
            "f416 exact",
            HalfVectorDensity::CosinePower(CosinePowerSampler::two_piece(
                f416.near,
                f416.far,
                n,
                f416.x_merge,
            )),
        ),
        ("schlick", HalfVectorDensity::Schlick { n }),
        ("gauss (Rayleigh)", HalfVectorDensity::Rayleigh { n }),
    ];
    let us: Vec<[f32; 2]> = (0..draws).map(|i| uniform_pair(2, 0, i, 0)).collect();
    densities
        .iter()
        .map(|(label, density)| {
            let seconds = median_seconds(2, repeats, || {
                let mut sum = glam::Vec3::ZERO;
                for &u in &us {
                    sum += black_box(density).sample(black_box(u));
                }
                black_box(sum);
            });
            (label.to_string(), seconds * 1e9 / us.len().max(1) as f64)
        })
        .collect()
}

/// The lobe table of `brdfx bench`: every lobe timed in one run, with the ratios the paper's
/// claim and this project's aims are about.
#[derive(Clone, Debug, PartialEq)]
pub struct LobeBenchmark {
    pub n: f32,
    pub inputs: usize,
    pub repeats: usize,
    pub timings: Vec<LobeTiming>,
}

impl LobeBenchmark {
    /// Times powf Blinn, `f_2 … f_64`, `f_416` (exact and Chebyshev join), Schlick and Gauss.
    pub fn run(n: f32, inputs: usize, repeats: usize) -> Self {
        use crate::batch::Lobe;
        use crate::join::JoinRule;
        use crate::lobe::{CosinePower, TwoPieceLobe};
        let values = highlight_inputs(inputs, n);
        let mut lobes = vec![Lobe::Blinn { n }];
        lobes.extend(CosinePower::ALL.map(|power| Lobe::CosinePower { power, n }));
        lobes.push(Lobe::TwoPiece(TwoPieceLobe::f416(n, JoinRule::Exact)));
        lobes.push(Lobe::Schlick { n });
        lobes.push(Lobe::Gauss { n });
        let timings = lobes
            .iter()
            .map(|lobe| time_lobe(lobe, &values, repeats))
            .collect();
        Self {
            n,
            inputs,
            repeats,
            timings,
        }
    }

    /// The timing with this label (`powf`, `f16`, `f416`, …).
    pub fn get(&self, label: &str) -> Option<&LobeTiming> {
        self.timings.iter().find(|t| t.label == label)
    }

    /// `numerator / denominator` of scalar and of batched ns per evaluation.
    pub fn ratio(&self, numerator: &str, denominator: &str) -> Option<(f64, f64)> {
        let (a, b) = (self.get(numerator)?, self.get(denominator)?);
        Some((a.scalar_ns / b.scalar_ns, a.batch_ns / b.batch_ns))
    }
}

#[cfg(test)]
mod lobe_benchmark_tests {
    use super::*;

    #[test]
    fn highlight_inputs_cover_the_lobe_in_a_fixed_order() {
        let a = highlight_inputs(1000, 120.0);
        assert_eq!(a, highlight_inputs(1000, 120.0));
        assert!(a.iter().all(|c| (0.0..=1.0).contains(c)));
        let lim_cos = (120.0f32 - 16.0) / 120.0;
        let past_cut = a.iter().filter(|&&c| c < lim_cos).count();
        assert!((150..250).contains(&past_cut), "{past_cut}");
    }

    #[test]
    fn benchmark_reports_every_lobe_and_ratios() {
        let b = LobeBenchmark::run(120.0, 256, 3);
        for label in ["powf", "f4", "f16", "f416", "schlick", "gauss"] {
            let t = b.get(label).unwrap();
            assert!(t.scalar_ns > 0.0 && t.batch_ns > 0.0, "{label}");
        }
        assert!(b.ratio("f416", "f16").is_some());
        assert!(b.ratio("f416", "nothing").is_none());
    }
}
