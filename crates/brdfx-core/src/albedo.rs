//! Directional albedo `ρ(V) = ∫ f(L, V) cos θ_L dω_L`: the share of light arriving from `V`
//! that the surface reflects (≤ 1 for an energy-conserving model; by reciprocity also the
//! share reflected towards `V` under uniform white light, the "white furnace").
//!
//! Two estimators:
//! * [`estimate_albedo`]: Monte Carlo with a chosen [`AlbedoStrategy`] (uniform, cosine, the
//!   model's own sampler, or multiple importance sampling of cosine and model sampling with
//!   Veach's power heuristic), with the standard error of the mean per channel. Random numbers
//!   come from [`crate::sampling::random::uniform_pair`], so a seed fixes the result. The
//!   model's samples are drawn [`BATCH`] estimates at a time by [`Brdf::sample_columns`] (and,
//!   for MIS, the densities of the cosine draws by [`Brdf::pdf_columns`]), which give each
//!   draw's value whatever the batch, so the result does not depend on how the estimates are
//!   split between calls; it equals the draw-by-draw estimate within those kernels' rounding.
//! * [`directional_albedo`]: deterministic quasi-Monte Carlo, cosine-weighted (Malley's method)
//!   over a rank-1 (Fibonacci) lattice, for invariant tests and plots.

use crate::columns::PairColumns;
use crate::model::Brdf;
use crate::sampling::columns::{DrawColumns, SampleColumns};
use crate::sampling::{
    cosine_hemisphere_pdf, power_heuristic, random::uniform_pair, uniform_hemisphere,
    uniform_hemisphere_pdf,
};
use glam::{DVec3, Vec2, Vec3};
use std::f32::consts::PI;

/// The k-th of `count` points of a Fibonacci lattice in `[0, 1)²`.
pub fn fibonacci_point(k: usize, count: usize) -> Vec2 {
    const GOLDEN: f64 = 0.618_033_988_749_894_9;
    let u = (k as f64 + 0.5) / count as f64;
    let v = (k as f64 * GOLDEN).fract();
    Vec2::new(u as f32, v as f32)
}

/// Cosine-weighted direction on the upper hemisphere for a point of `[0, 1)²`.
pub fn cosine_sample(p: Vec2) -> Vec3 {
    let r = p.x.sqrt();
    let phi = 2.0 * PI * p.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), (1.0 - p.x).max(0.0).sqrt())
}

/// `∫ f(L, V) cos θ_L dω_L` with `samples` cosine-weighted lattice directions `L`.
pub fn directional_albedo(model: &dyn Brdf, v: Vec3, samples: usize) -> Vec3 {
    let sum: Vec3 = (0..samples)
        .map(|k| model.f(cosine_sample(fibonacci_point(k, samples)), v))
        .sum();
    sum * (PI / samples as f32)
}

/// How [`estimate_albedo`] draws its directions `L`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlbedoStrategy {
    /// Uniform over the hemisphere (density `1/2π`).
    Uniform,
    /// Cosine-weighted (density `cos θ/π`).
    Cosine,
    /// The model's own sampler, [`Brdf::sample`].
    Brdf,
    /// Half the samples cosine-weighted and half from [`Brdf::sample`], each weighted by Veach's
    /// power heuristic against the other's density (Veach 1997, §9.2): robust where one of the
    /// two is poor (a diffuse base under a sharp lobe, or a sampler that misses grazing light).
    Mis,
}

impl AlbedoStrategy {
    /// Every strategy, in the order of the command line's list.
    pub const ALL: [AlbedoStrategy; 4] = [Self::Uniform, Self::Cosine, Self::Brdf, Self::Mis];

    /// The strategy called `name` (as [`Self::name`] gives it), or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| {
                format!("unknown albedo strategy '{name}' (expected uniform, cosine, brdf or mis)")
            })
    }

    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Cosine => "cosine",
            Self::Brdf => "brdf",
            Self::Mis => "mis",
        }
    }
}

/// A Monte Carlo estimate of the directional albedo, per RGB channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlbedoEstimate {
    /// The estimate of `∫ f cos θ_L dω_L` (dimensionless).
    pub mean: Vec3,
    /// The standard error of `mean` (sample standard deviation / √N), from the same samples.
    pub standard_error: Vec3,
    /// The number of independent estimates averaged (for `Mis`, pairs of one sample of each
    /// strategy).
    pub count: usize,
}

/// The number of independent estimates [`estimate_albedo`] averages for `samples` directions:
/// at least 2; for [`AlbedoStrategy::Mis`] `samples/2` (each estimate draws one direction of
/// each kind).
pub fn estimate_count(samples: usize, strategy: AlbedoStrategy) -> usize {
    match strategy {
        AlbedoStrategy::Mis => (samples / 2).max(2),
        _ => samples.max(2),
    }
}

/// Estimates `ρ(V)` with `samples` directions drawn by `strategy` (at least 2 are used; for
/// [`AlbedoStrategy::Mis`] `samples/2` of each kind). `v` below the horizon or zero gives 0.
/// The result is a function of `(model, v, samples, strategy, seed)` only.
pub fn estimate_albedo(
    model: &dyn Brdf,
    v: Vec3,
    samples: usize,
    strategy: AlbedoStrategy,
    seed: u32,
) -> AlbedoEstimate {
    let mut sums = AlbedoSums::default();
    sums.add(
        model,
        v,
        strategy,
        seed,
        0..estimate_count(samples, strategy),
    );
    sums.estimate()
}

/// Running sums of independent estimates of `ρ(V)`, for an estimate built over several calls
/// (the explorer adds a slice of estimates per frame): adding the index ranges `0..a`,
/// `a..b`, … in order gives exactly [`estimate_albedo`]'s result for `b` estimates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AlbedoSums {
    sum: DVec3,
    sum_sq: DVec3,
    /// The estimates summed so far.
    pub count: usize,
}

impl AlbedoSums {
    /// Adds the estimates of index `indices` (estimate `k` draws from
    /// `uniform_pair(seed, 0, k, ·)`, so disjoint ranges are independent).
    pub fn add(
        &mut self,
        model: &dyn Brdf,
        v: Vec3,
        strategy: AlbedoStrategy,
        seed: u32,
        indices: std::ops::Range<usize>,
    ) {
        if matches!(strategy, AlbedoStrategy::Brdf | AlbedoStrategy::Mis) {
            return self.add_sampled(model, v, strategy, seed, indices);
        }
        for k in indices {
            let u = uniform_pair(seed, 0, k as u32, 0);
            self.push(one_estimate(
                model,
                v,
                strategy == AlbedoStrategy::Uniform,
                u,
            ));
        }
    }

    fn push(&mut self, x: Vec3) {
        let x = x.as_dvec3();
        self.sum += x;
        self.sum_sq += x * x;
        self.count += 1;
    }

    /// [`Self::add`] for the strategies that draw from the model: [`BATCH`] estimates at a
    /// time, the model's draws by one [`Brdf::sample_columns`] call and (MIS) the model's
    /// density of the cosine draws by one [`Brdf::pdf_columns`] call; the estimates are summed
    /// in index order, as one at a time.
    fn add_sampled(
        &mut self,
        model: &dyn Brdf,
        v: Vec3,
        strategy: AlbedoStrategy,
        seed: u32,
        indices: std::ops::Range<usize>,
    ) {
        let mut draws = DrawColumns::default();
        let mut samples = SampleColumns::default();
        let mut cosine_pairs = PairColumns::default();
        let mut cosine_pdfs = Vec::new();
        let mut start = indices.start;
        while start < indices.end {
            let batch = start..(start + BATCH).min(indices.end);
            let count = batch.len();
            draws.resize(count);
            samples.resize(count);
            for (i, k) in batch.clone().enumerate() {
                let u = uniform_pair(seed, 0, k as u32, 0);
                for axis in 0..3 {
                    draws.v[axis][i] = v[axis];
                }
                (draws.u[0][i], draws.u[1][i]) = (u[0], u[1]);
            }
            model.sample_columns(&draws, &mut samples);
            if strategy == AlbedoStrategy::Mis {
                cosine_pairs.resize(count);
                cosine_pdfs.resize(count, 0.0);
                for (i, k) in batch.clone().enumerate() {
                    let l = crate::sampling::cosine_hemisphere(uniform_pair(seed, 0, k as u32, 1));
                    for axis in 0..3 {
                        cosine_pairs.l[axis][i] = l[axis];
                        cosine_pairs.v[axis][i] = v[axis];
                    }
                }
                model.pdf_columns(&cosine_pairs, &mut cosine_pdfs);
            }
            for (i, k) in batch.clone().enumerate() {
                let drawn = samples.get(i);
                let x = if strategy == AlbedoStrategy::Mis {
                    let from_brdf = drawn.map_or(Vec3::ZERO, |s| {
                        s.weight * power_heuristic(s.pdf, cosine_hemisphere_pdf(s.l.z))
                    });
                    let cosine_pdf = cosine_hemisphere_pdf(cosine_pairs.l[2][i]);
                    let u = uniform_pair(seed, 0, k as u32, 1);
                    let from_cosine = one_estimate(model, v, false, u)
                        * power_heuristic(cosine_pdf, cosine_pdfs[i]);
                    from_brdf + from_cosine
                } else {
                    drawn.map_or(Vec3::ZERO, |s| s.weight)
                };
                self.push(x);
            }
            start = batch.end;
        }
    }

    /// The mean and its standard error (zero error below 2 estimates; zeros for none).
    pub fn estimate(&self) -> AlbedoEstimate {
        let n = self.count.max(1) as f64;
        let mean = self.sum / n;
        let variance = if self.count > 1 {
            ((self.sum_sq - self.sum * mean) / (n - 1.0)).max(DVec3::ZERO)
        } else {
            DVec3::ZERO
        };
        AlbedoEstimate {
            mean: mean.as_vec3(),
            standard_error: (variance / n).map(f64::sqrt).as_vec3(),
            count: self.count,
        }
    }
}

/// The estimates [`AlbedoSums::add`] draws from the model in one call of
/// [`Brdf::sample_columns`].
pub const BATCH: usize = 256;

/// One independent estimate of `ρ(V)` from the uniform pair `u`, with `L` uniform over the
/// hemisphere (`uniform`) or cosine-weighted (the strategies that do not draw from the model;
/// [`AlbedoSums::add_sampled`] does the others).
fn one_estimate(model: &dyn Brdf, v: Vec3, uniform: bool, u: [f32; 2]) -> Vec3 {
    if uniform {
        let l = uniform_hemisphere(u);
        model.f(l, v) * (l.z / uniform_hemisphere_pdf(l.z))
    } else {
        let l = crate::sampling::cosine_hemisphere(u);
        divide(model.f(l, v) * l.z, cosine_hemisphere_pdf(l.z))
    }
}

/// `x / pdf`, or zero where the density is zero (a direction that cannot be drawn).
fn divide(x: Vec3, pdf: f32) -> Vec3 {
    if pdf > 0.0 { x / pdf } else { Vec3::ZERO }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::REGISTRY;
    use crate::models::lambert::Lambert;

    #[test]
    fn strategies_parse_by_their_names() {
        for s in AlbedoStrategy::ALL {
            assert_eq!(AlbedoStrategy::parse(s.name()), Ok(s));
        }
        let e = AlbedoStrategy::parse("importance").unwrap_err();
        assert!(e.contains("'importance'") && e.contains("mis"), "{e}");
    }

    #[test]
    fn lambert_albedo_is_its_reflectance() {
        let m = Lambert {
            diffuse: Vec3::new(0.2, 0.5, 1.0),
        };
        let a = directional_albedo(&m, Vec3::new(0.3, 0.1, 0.9).normalize(), 4096);
        assert!(
            (a - Vec3::new(0.2, 0.5, 1.0)).abs().max_element() < 1e-3,
            "{a}"
        );
    }

    #[test]
    fn every_strategy_finds_lamberts_albedo_and_cosine_sampling_has_no_variance() {
        let m = Lambert {
            diffuse: Vec3::new(0.25, 0.5, 1.0),
        };
        let v = Vec3::new(0.5, 0.0, 0.8).normalize();
        for strategy in AlbedoStrategy::ALL {
            let e = estimate_albedo(&m, v, 20_000, strategy, 3);
            let error = (e.mean - m.diffuse).abs();
            assert!(
                error.cmple(4.0 * e.standard_error + 1e-5).all(),
                "{strategy:?}: {e:?}"
            );
        }
        // f·cos/pdf is constant for cosine sampling of a Lambert surface.
        let e = estimate_albedo(&m, v, 1000, AlbedoStrategy::Cosine, 3);
        assert!(e.standard_error.max_element() < 1e-5, "{e:?}");
    }

    #[test]
    fn a_seed_fixes_the_estimate_and_another_seed_changes_it() {
        let m = crate::models::find("ggx").unwrap().default_model();
        let v = Vec3::new(0.6, 0.0, 0.8);
        let a = estimate_albedo(m.as_ref(), v, 512, AlbedoStrategy::Mis, 1);
        assert_eq!(
            a,
            estimate_albedo(m.as_ref(), v, 512, AlbedoStrategy::Mis, 1)
        );
        assert_ne!(
            a,
            estimate_albedo(m.as_ref(), v, 512, AlbedoStrategy::Mis, 2)
        );
    }

    #[test]
    fn sums_added_in_slices_equal_one_estimate() {
        let m = crate::models::find("ggx").unwrap().default_model();
        let v = Vec3::new(0.6, 0.0, 0.8);
        let whole = estimate_albedo(m.as_ref(), v, 300, AlbedoStrategy::Mis, 4);
        let mut sums = AlbedoSums::default();
        for range in [0..7, 7..64, 64..150] {
            sums.add(m.as_ref(), v, AlbedoStrategy::Mis, 4, range);
        }
        assert_eq!(sums.estimate(), whole);
        assert_eq!(whole.count, estimate_count(300, AlbedoStrategy::Mis));
        let empty = AlbedoSums::default().estimate();
        assert_eq!((empty.mean, empty.count), (Vec3::ZERO, 0));
    }

    #[test]
    fn strategies_agree_within_their_errors_for_every_model() {
        // Independent estimators of the same integral: every pair must agree within ~5σ
        // of their combined error, at normal and grazing incidence.
        for info in REGISTRY {
            let model = info.default_model();
            for theta in [0.2f32, 1.2, 1.5] {
                let v = Vec3::new(theta.sin(), 0.0, theta.cos());
                let e: Vec<AlbedoEstimate> = AlbedoStrategy::ALL
                    .iter()
                    .map(|&s| estimate_albedo(model.as_ref(), v, 40_000, s, 11))
                    .collect();
                for a in &e {
                    for b in &e {
                        let sigma = (a.standard_error * a.standard_error
                            + b.standard_error * b.standard_error)
                            .map(f32::sqrt);
                        let gap = (a.mean - b.mean).abs();
                        assert!(
                            gap.cmple(5.0 * sigma + 2e-3).all(),
                            "{} at θ={theta}: {a:?} vs {b:?}",
                            info.id
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn white_furnace_every_energy_normalised_model_reflects_at_most_what_arrives() {
        // Pure white specular (diffuse 0, specular 1) and pure white diffuse: ρ ≤ 1 within
        // 4σ at every incidence, for every model that claims energy normalisation.
        for info in REGISTRY.iter().filter(|m| m.energy_normalised) {
            let mut values = info.defaults();
            if values.set_text("diffuse", "0,0,0").is_ok() {
                values.set_text("specular", "1,1,1").ok();
            }
            let model = info.instantiate(&values).unwrap();
            for theta_deg in [0.0f32, 30.0, 60.0, 80.0, 89.0] {
                let theta = theta_deg.to_radians();
                let v = Vec3::new(theta.sin(), 0.0, theta.cos());
                let e = estimate_albedo(model.as_ref(), v, 40_000, AlbedoStrategy::Mis, 5);
                assert!(
                    (e.mean - 4.0 * e.standard_error).max_element() <= 1.0,
                    "{} at {theta_deg}°: {e:?}",
                    info.id
                );
            }
        }
        let white = Lambert { diffuse: Vec3::ONE };
        let e = estimate_albedo(&white, Vec3::Z, 1000, AlbedoStrategy::Cosine, 0);
        assert!((e.mean - Vec3::ONE).abs().max_element() < 1e-5);
    }

    #[test]
    fn bad_view_directions_give_zero_not_nan() {
        let m = crate::models::find("f416").unwrap().default_model();
        for v in [Vec3::ZERO, -Vec3::Z, Vec3::splat(f32::NAN), Vec3::X] {
            for strategy in AlbedoStrategy::ALL {
                let e = estimate_albedo(m.as_ref(), v, 64, strategy, 0);
                assert_eq!(e.mean, Vec3::ZERO, "{v} {strategy:?}");
                assert!(e.standard_error.is_finite());
            }
        }
    }
}
