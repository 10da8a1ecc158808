//! Image-based lighting at a shading point: the one-sample estimators of the reflected
//! environment radiance `L_o(V) = ∫ f(L, V) L_env(L) V(L) cos θ_L dω_L` (`V(L)`: visibility).
//!
//! - [`Sampling::Brdf`]: `L` from [`Brdf::sample`], estimate `weight · L_env(L) · V(L)`.
//! - [`Sampling::Light`]: `L` from [`EnvironmentMap::sample`], estimate
//!   `f · L_env · V · cos θ_L / p_env`.
//! - [`Sampling::Mis`]: one sample of each, combined by Veach's power heuristic (β = 2;
//!   E. Veach, *Robust Monte Carlo Methods for Light Transport Simulation*, PhD thesis,
//!   Stanford 1997, §9.2), each weighted by `p_own² / (p_brdf² + p_env²)`: two samples per
//!   call, unbiased for any pair of densities that cover the integrand together.
//!
//! Random numbers come from the caller (`u_brdf`, `u_light`), so the estimate is a pure
//! function of them: the renderer draws them with
//! [`brdfx_core::sampling::random::uniform_pair`] per pixel and sample.

use crate::environment::EnvironmentMap;
use brdfx_core::Brdf;
use brdfx_core::sampling::Sample;
use brdfx_core::sampling::power_heuristic;
use glam::Vec3;
use std::fmt;
use std::str::FromStr;

/// How directions towards the environment are drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Sampling {
    /// By the BRDF's own sampler.
    Brdf,
    /// By the environment's luminance.
    Light,
    /// One of each, combined by the power heuristic.
    #[default]
    Mis,
}

impl Sampling {
    /// Every strategy, in the order of tables and plots.
    pub const ALL: [Sampling; 3] = [Sampling::Brdf, Sampling::Light, Sampling::Mis];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Sampling::Brdf => "brdf",
            Sampling::Light => "light",
            Sampling::Mis => "mis",
        }
    }
}

impl fmt::Display for Sampling {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Sampling {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Sampling::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| format!("unknown sampling '{s}' (expected brdf, light or mis)"))
    }
}

/// An orthonormal shading frame: tangent, bitangent, normal in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingFrame {
    pub t: Vec3,
    pub b: Vec3,
    pub n: Vec3,
}

impl ShadingFrame {
    /// World direction `d` in the local frame (normal `+Z`).
    #[inline]
    pub fn to_local(&self, d: Vec3) -> Vec3 {
        Vec3::new(d.dot(self.t), d.dot(self.b), d.dot(self.n))
    }

    /// Local direction `l` in the world.
    #[inline]
    pub fn to_world(&self, l: Vec3) -> Vec3 {
        self.t * l.x + self.b * l.y + self.n * l.z
    }
}

/// `f(L, V)` without NaN or negative values (the shading loop's guard).
pub type Evaluate<'a> = &'a dyn Fn(Vec3, Vec3) -> Vec3;

/// One estimate of the environment light reflected towards `v` (local, unit, above the
/// horizon) at a point with shading `frame`, from `brdf_sample` (the model's sample for `v`,
/// `brdf.sample(v, u_brdf)` or the same drawn over columns with `Brdf::sample_columns`; not
/// read when `sampling` is [`Sampling::Light`]) and a light sample for `u_light`; `visible(d)`
/// says whether world direction `d` reaches the environment unoccluded. Never NaN: samples
/// without weight are skipped.
#[allow(clippy::too_many_arguments)]
pub fn estimate(
    environment: &EnvironmentMap,
    brdf: &dyn Brdf,
    evaluate: Evaluate,
    sampling: Sampling,
    frame: &ShadingFrame,
    v: Vec3,
    brdf_sample: Option<Sample>,
    u_light: [f32; 2],
    visible: &dyn Fn(Vec3) -> bool,
) -> Vec3 {
    let mut sum = Vec3::ZERO;
    if sampling != Sampling::Light
        && let Some(s) = brdf_sample
    {
        let d = frame.to_world(s.l);
        let radiance = environment.radiance(d);
        if radiance != Vec3::ZERO && visible(d) {
            let w = if sampling == Sampling::Mis {
                power_heuristic(s.pdf, environment.pdf(d))
            } else {
                1.0
            };
            sum += s.weight * radiance * w;
        }
    }
    if sampling != Sampling::Brdf
        && let Some(s) = environment.sample(u_light)
    {
        let l = frame.to_local(s.direction);
        if l.z > 0.0 && s.radiance != Vec3::ZERO {
            let f = evaluate(l, v);
            if f != Vec3::ZERO && visible(s.direction) {
                let w = if sampling == Sampling::Mis {
                    power_heuristic(s.pdf, brdf.pdf(v, l))
                } else {
                    1.0
                };
                let contribution = f * s.radiance * (l.z * w / s.pdf);
                if contribution.is_finite() {
                    sum += contribution;
                }
            }
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::models::lookup;
    use brdfx_core::sampling::random::uniform_pair;

    #[test]
    fn names_round_trip() {
        for s in Sampling::ALL {
            assert_eq!(s.name().parse::<Sampling>().unwrap(), s);
        }
        assert!(
            "both"
                .parse::<Sampling>()
                .unwrap_err()
                .contains("brdf, light or mis")
        );
    }

    /// At one point, the three strategies estimate the same integral (a bright spot in a dim
    /// map seen by a glossy GGX): the means agree within five standard errors.
    #[test]
    fn strategies_agree_at_a_point() {
        let (w, h) = (64, 32);
        let texels = (0..w * h)
            .map(|k| {
                if k == 10 * w + 40 {
                    Vec3::splat(500.0)
                } else {
                    Vec3::splat(0.2 + 0.1 * ((k % 7) as f32))
                }
            })
            .collect();
        let env = EnvironmentMap::new(w, h, texels, 0.4);
        let mut model = lookup("ggx").unwrap().defaults();
        model.set_text("alpha", "0.3").unwrap();
        let brdf = lookup("ggx").unwrap().instantiate(&model).unwrap();
        let frame = ShadingFrame {
            t: Vec3::X,
            b: Vec3::NEG_Z,
            n: Vec3::Y,
        };
        let v = Vec3::new(0.3, 0.2, 0.9).normalize();
        let eval = |l: Vec3, v: Vec3| brdf.f(l, v);
        let n = 40_000u32;
        let stats: Vec<(f64, f64)> = Sampling::ALL
            .iter()
            .map(|&s| {
                let (mut sum, mut sq) = (0.0f64, 0.0f64);
                for k in 0..n {
                    let x = estimate(
                        &env,
                        brdf.as_ref(),
                        &eval,
                        s,
                        &frame,
                        v,
                        brdf.sample(v, uniform_pair(9, 0, k, 0)),
                        uniform_pair(9, 0, k, 1),
                        &|_| true,
                    )
                    .x as f64;
                    sum += x;
                    sq += x * x;
                }
                let mean = sum / n as f64;
                (mean, ((sq / n as f64 - mean * mean) / n as f64).sqrt())
            })
            .collect();
        for i in 0..3 {
            for j in 0..i {
                let (a, b) = (stats[i], stats[j]);
                let z = (a.0 - b.0).abs() / (a.1 * a.1 + b.1 * b.1).sqrt();
                assert!(z < 5.0, "{stats:?}");
            }
        }
        assert!(stats[0].0 > 0.0);
    }
}
