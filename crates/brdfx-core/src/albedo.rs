//! Directional albedo `ρ(V) = ∫ f(L, V) cos θ_L dω_L` by quasi-Monte Carlo, for energy checks
//! and plots. Samples are cosine-weighted (Malley's method) over a rank-1 (Fibonacci) lattice,
//! so the estimate is `π/N Σ f(L_k, V)` and needs no random-number generator.

use crate::model::Brdf;
use glam::{Vec2, Vec3};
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

/// `∫ f(L, V) cos θ_L dω_L` with `samples` cosine-weighted directions `L`.
pub fn directional_albedo(model: &dyn Brdf, v: Vec3, samples: usize) -> Vec3 {
    let sum: Vec3 = (0..samples)
        .map(|k| model.f(cosine_sample(fibonacci_point(k, samples)), v))
        .sum();
    sum * (PI / samples as f32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::lambert::Lambert;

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
}
