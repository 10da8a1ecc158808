//! Sampling `L` through the half vector `H`: draw `H` from a density `p_h` per unit solid angle,
//! reflect `V` about it (`L = 2(V·H)H − V`), and the density of `L` is `p_h/(4 |V·H|)` (the
//! Jacobian of the reflection; Torrance & Sparrow 1967, Walter et al. 2007 eq. 14). A draw whose
//! `L` falls below the horizon is lost, so these samplers' densities integrate over the
//! hemisphere to the probability that the draw stays above it (at most 1).
//!
//! [`HalfVectorDensity`] holds the isotropic densities of `c = N·H` used for the paper's lobes of
//! `c` (each density per unit `c` on `[0, 1]`, azimuth uniform, so `p_h = p(c)/(2π)`).

use super::cosine_power::CosinePowerSampler;
use crate::vector_math::{Libm, Maths};
use glam::Vec3;
use std::f32::consts::{FRAC_1_PI, FRAC_PI_2, PI};

/// `L = 2(V·H)H − V`, the reflection of `v` about the unit `h`.
#[inline]
pub fn reflect(v: Vec3, h: Vec3) -> Vec3 {
    2.0 * v.dot(h) * h - v
}

/// The density of `L = reflect(V, H)` per unit solid angle, for a half-vector density `pdf_h`
/// (sr⁻¹): `pdf_h/(4 |V·H|)`; zero when `V·H = 0`.
#[inline]
pub fn light_pdf(pdf_h: f32, v: Vec3, h: Vec3) -> f32 {
    let vh = v.dot(h).abs();
    if vh > 0.0 { pdf_h / (4.0 * vh) } else { 0.0 }
}

/// The half vector of `l` and `v` (unit), or `None` when they are opposite.
#[inline]
pub fn half_vector_of(l: Vec3, v: Vec3) -> Option<Vec3> {
    (l + v).try_normalize()
}

/// The unit vector with `1 − cos θ = one_minus_c` (given directly, to keep precision near the
/// pole) and the azimuth of `turns` turns (`φ = 2π · turns`).
#[inline]
pub fn from_one_minus_cos(one_minus_c: f32, turns: f32) -> Vec3 {
    from_one_minus_cos_with::<Libm>(one_minus_c, turns)
}

/// [`from_one_minus_cos`] with the trigonometry of `M` ([`crate::vector_math::Maths`]).
#[inline(always)]
pub fn from_one_minus_cos_with<M: Maths>(one_minus_c: f32, turns: f32) -> Vec3 {
    let d = one_minus_c.clamp(0.0, 1.0);
    let sin = (d * (2.0 - d)).max(0.0).sqrt();
    let (s, c) = M::sin_cos_turns(turns);
    Vec3::new(sin * c, sin * s, 1.0 - d)
}

/// `1 − h.z` for a unit `h`, accurate near the pole: `(h.x² + h.y²)/(1 + h.z)`.
#[inline]
pub fn one_minus_cos(h: Vec3) -> f32 {
    (h.x * h.x + h.y * h.y) / (1.0 + h.z)
}

/// An isotropic density of the half vector's cosine `c = N·H` on `[0, 1]`, with a uniform
/// azimuth; `p_h(H) = p(c)/(2π)` per unit solid angle.
///
/// `repr(u8)`: the variant is a tag of its own, not a niche in a field's value (without it,
/// the variant is read from the `CosinePower` members inside [`CosinePowerSampler`]), so that
/// where a loop makes one variant ([`crate::sampling::columns`]) the compiler knows it and the
/// loop has no switch on it, which would keep it from vectorising.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(u8)]
pub enum HalfVectorDensity {
    /// `p(c) = (n + 1) c^n`, inverted as `c = u^(1/(n+1))` with `powf`: proportional to Blinn's
    /// lobe (the classic Blinn-Phong half-vector sampler, e.g. Walter 2005 / pbrt-v3's
    /// `BlinnDistribution`, here without the extra cosine).
    Power { n: f32 },
    /// Exactly proportional to a (two-piece) cosine-power lobe: [`CosinePowerSampler`].
    CosinePower(CosinePowerSampler),
    /// `p(c) ∝ 1/(n − (n − 1)c)` for Schlick's rational lobe `c/(n − (n − 1)c)`: the lobe
    /// divided by `c`. Its CDF from `c = 1` is `ln(n − (n−1)c)/ln n`, so
    /// `c = 1 − expm1(u ln n)/(n − 1)` (brdfx's inversion; Schlick 1994 gives none for this
    /// lobe). The ratio lobe/density is `c ∈ [0, 1]`, so the weight is bounded.
    Schlick { n: f32 },
    /// A Rayleigh density in the half angle `γ`, `p(γ) ∝ γ exp(−nγ²/2)` truncated to
    /// `[0, π/2]`, inverted as `γ = √(−2 ln1p(−u M)/n)`, `M = 1 − exp(−nπ²/8)`. For the lobe
    /// `exp(−nγ²/2)` the solid-angle density is `lobe · γ/sin γ` up to a constant, within a
    /// factor π/2 of proportional (the Gaussian lobe; Cook-Torrance's Gaussian facets).
    Rayleigh { n: f32 },
}

impl HalfVectorDensity {
    /// A unit half vector for `u ∈ [0, 1]²` (`u[0]` the polar part, `u[1]` the azimuth).
    pub fn sample(&self, u: [f32; 2]) -> Vec3 {
        self.sample_with::<Libm>(u)
    }

    /// [`Self::sample`] with the functions of `M` ([`crate::vector_math::Maths`]): the polar
    /// coordinate drawn from `u[0]` ([`Self::polar_with`]), then the half vector at it and at
    /// the azimuth `u[1]` turns ([`Self::from_polar_with`]).
    #[inline(always)]
    pub fn sample_with<M: Maths>(&self, u: [f32; 2]) -> Vec3 {
        self.from_polar_with::<M>(self.polar_with::<M>(u[0]), u[1])
    }

    /// The polar coordinate this density draws for `u₀ ∈ [0, 1]`: `1 − cos θ_H`, or for
    /// [`Self::Rayleigh`] the half angle `γ` itself. A loop over columns runs this inversion
    /// (the costly part: an `ln` and an `exp` for the cosine-power lobes) as a pass of its own
    /// ([`crate::sampling::columns`]).
    #[inline(always)]
    pub fn polar_with<M: Maths>(&self, u0: f32) -> f32 {
        // By reference: a copy of the cosine-power sampler per draw would stay in memory and
        // keep a loop over draws from vectorising.
        match self {
            &HalfVectorDensity::Power { n } => 1.0 - M::pow(u0, 1.0 / (n + 1.0)),
            HalfVectorDensity::CosinePower(s) => s.sample_x_with::<M>(u0) * s.n().recip(),
            &HalfVectorDensity::Schlick { n } => {
                if n - 1.0 > 1e-4 {
                    M::exp_m1(u0 * n.ln()) / (n - 1.0)
                } else {
                    u0
                }
            }
            &HalfVectorDensity::Rayleigh { n } => {
                let m = -M::exp_m1(-n * PI * PI / 8.0);
                let gamma = (-2.0 * M::ln_1p(-u0 * m) / n).max(0.0).sqrt();
                gamma.min(FRAC_PI_2)
            }
        }
    }

    /// The unit half vector at the polar coordinate `polar` ([`Self::polar_with`]'s) and the
    /// azimuth of `u1` turns.
    #[inline(always)]
    pub fn from_polar_with<M: Maths>(&self, polar: f32, u1: f32) -> Vec3 {
        if let HalfVectorDensity::Rayleigh { .. } = self {
            let (s, c) = M::sin_cos(polar);
            let (sp, cp) = M::sin_cos_turns(u1);
            Vec3::new(s * cp, s * sp, c.max(0.0))
        } else {
            from_one_minus_cos_with::<M>(polar, u1)
        }
    }

    /// The density of `c` per unit `c` at the unit half vector `h` (zero below the horizon).
    pub fn cosine_density(&self, h: Vec3) -> f32 {
        self.cosine_density_with::<Libm>(h)
    }

    /// [`Self::cosine_density`] with the functions of `M`.
    #[inline(always)]
    pub fn cosine_density_with<M: Maths>(&self, h: Vec3) -> f32 {
        let density = match self {
            &HalfVectorDensity::Power { n } => (n + 1.0) * M::pow(h.z, n),
            HalfVectorDensity::CosinePower(s) => s.n() * s.density_x(s.n() * one_minus_cos(h)),
            &HalfVectorDensity::Schlick { n } => {
                let k = n - 1.0;
                if k > 1e-4 {
                    k / ((n - k * h.z) * n.ln())
                } else {
                    1.0
                }
            }
            &HalfVectorDensity::Rayleigh { n } => {
                let sin = (h.x * h.x + h.y * h.y).sqrt();
                let gamma = M::atan2(sin, h.z);
                let m = -M::exp_m1(-n * PI * PI / 8.0);
                // γ/sin γ → 1 at the pole.
                let ratio = if sin > 1e-7 { gamma / sin } else { 1.0 };
                n * ratio * M::exp(-0.5 * n * gamma * gamma) / m
            }
        };
        if h.z < 0.0 { 0.0 } else { density }
    }

    /// `∫₀¹ lobe(c) dc` of the lobe this density is made for (Blinn's `c^n`, the cosine-power
    /// lobe, Schlick's `c/(n − (n−1)c)`, the Gaussian `exp(−nγ²/2)`): exact for the first three,
    /// the small-angle value `(1 − e^(−nπ²/8))/n` for the Gaussian. Used to estimate albedos.
    pub fn lobe_integral(&self) -> f32 {
        match *self {
            HalfVectorDensity::Power { n } => 1.0 / (n + 1.0),
            HalfVectorDensity::CosinePower(s) => s.lobe_integral(),
            HalfVectorDensity::Schlick { n } => {
                let k = n - 1.0;
                if k > 1e-3 {
                    n / (k * k) * n.ln() - 1.0 / k
                } else {
                    0.5
                }
            }
            HalfVectorDensity::Rayleigh { n } => -(-n * PI * PI / 8.0).exp_m1() / n,
        }
    }

    /// The half vector's density per unit solid angle, `p(c)/(2π)`.
    pub fn pdf_h(&self, h: Vec3) -> f32 {
        self.pdf_h_with::<Libm>(h)
    }

    /// [`Self::pdf_h`] with the functions of `M`.
    #[inline(always)]
    pub fn pdf_h_with<M: Maths>(&self, h: Vec3) -> f32 {
        self.cosine_density_with::<M>(h) * (0.5 * FRAC_1_PI)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lobe::CosinePower;

    /// `∫₀¹ p(c) dc` by the midpoint rule on a grid fine near `c = 1` (in `γ`).
    fn integral(d: HalfVectorDensity) -> f64 {
        let steps = 400_000;
        let dg = f64::from(FRAC_PI_2) / steps as f64;
        (0..steps)
            .map(|i| {
                let g = (i as f64 + 0.5) * dg;
                let h = Vec3::new(g.sin() as f32, 0.0, g.cos() as f32);
                f64::from(d.cosine_density(h)) * g.sin() * dg
            })
            .sum()
    }

    #[test]
    fn every_density_integrates_to_one() {
        for n in [1.0f32, 20.0, 1000.0] {
            for d in [
                HalfVectorDensity::Power { n },
                HalfVectorDensity::Schlick { n },
                HalfVectorDensity::Rayleigh { n },
                HalfVectorDensity::CosinePower(CosinePowerSampler::single(CosinePower::A16, n)),
            ] {
                let total = integral(d);
                assert!((total - 1.0).abs() < 2e-3, "{d:?}: {total}");
            }
        }
    }

    #[test]
    fn samples_stay_on_the_hemisphere_at_the_corners() {
        for d in [
            HalfVectorDensity::Power { n: 10_000.0 },
            HalfVectorDensity::Schlick { n: 10_000.0 },
            HalfVectorDensity::Rayleigh { n: 1.0 },
            HalfVectorDensity::CosinePower(CosinePowerSampler::single(CosinePower::A2, 1.0)),
        ] {
            for u in [[0.0, 0.0], [1.0, 1.0], [0.5, 0.0]] {
                let h = d.sample(u);
                assert!(h.is_finite() && h.z >= 0.0 && (h.length() - 1.0).abs() < 1e-5);
                assert!(d.cosine_density(h).is_finite(), "{d:?} {u:?}");
            }
        }
    }

    #[test]
    fn reflection_jacobian() {
        let v = Vec3::new(0.6, 0.0, 0.8);
        let l = reflect(v, Vec3::Z);
        assert!((l - Vec3::new(-0.6, 0.0, 0.8)).length() < 1e-6);
        assert!((light_pdf(1.0, v, Vec3::Z) - 1.0 / 3.2).abs() < 1e-6);
    }
}
