//! One-sample mixture of a diffuse (cosine-weighted) and a specular strategy, for models that
//! are a diffuse term plus a specular lobe (Veach 1997, §9.2.2's one-sample model with fixed
//! selection probabilities). The specular strategy is chosen with probability
//! `q = A_s/(A_s + A_d)` from estimates of the two terms' directional albedos (each model
//! documents its estimates); the density is the mixture `q p_s + (1 − q) cos θ/π`, so `pdf(V, L)`
//! is the density of `sample` whichever strategy drew `L`.

use super::half_vector::reflect;
use super::{cosine_hemisphere_pdf, cosine_hemisphere_with};
use crate::vector_math::{Libm, Maths};
use glam::Vec3;

/// The selection probability of the specular strategy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LobeMixture {
    pub specular_probability: f32,
}

impl LobeMixture {
    /// `q = A_s/(A_s + A_d)` from albedo estimates (negative or non-finite ones read as 0); with
    /// both zero the model reflects nothing and `q = 1/2`. Without a diffuse term `q = 1`, as
    /// `A_s/A_s` is, selected rather than divided: a loop over views whose plan has no diffuse
    /// term then takes no division per view.
    #[inline(always)]
    pub fn from_albedos(diffuse: f32, specular: f32) -> Self {
        let clean = |x: f32| if x.is_finite() && x > 0.0 { x } else { 0.0 };
        let (d, s) = (clean(diffuse), clean(specular));
        let q = if d + s > 0.0 {
            if d == 0.0 { 1.0 } else { s / (d + s) }
        } else {
            0.5
        };
        Self {
            specular_probability: q,
        }
    }

    /// `L` for `u`: `u[0]` picks the strategy and is rescaled to `[0, 1]` for it.
    pub fn sample(
        &self,
        u: [f32; 2],
        specular: impl FnOnce([f32; 2]) -> Option<Vec3>,
    ) -> Option<Vec3> {
        self.sample_with::<Libm>(u, specular)
    }

    /// [`Self::sample`] with the cosine-weighted warp's trigonometry from `M`
    /// ([`crate::vector_math::Maths`]).
    #[inline(always)]
    pub fn sample_with<M: Maths>(
        &self,
        u: [f32; 2],
        specular: impl FnOnce([f32; 2]) -> Option<Vec3>,
    ) -> Option<Vec3> {
        let q = self.specular_probability;
        let chosen = q > 0.0 && (u[0] < q || q >= 1.0);
        // The rescaled `u[0]`, `u[0]/q` or `(u[0] − q)/(1 − q)`, with one division: a loop over
        // columns computes both branches, and a division costs as much as the rest of a branch.
        let (above, width) = if chosen {
            (u[0], q)
        } else {
            (u[0] - q, 1.0 - q)
        };
        let rescaled = above / width;
        if chosen {
            specular([rescaled.min(1.0), u[1]])
        } else {
            Some(cosine_hemisphere_with::<M>([
                rescaled.clamp(0.0, 1.0),
                u[1],
            ]))
        }
    }

    /// `q p_s + (1 − q) cos θ/π` at `l`; `specular` gives `p_s` and is called only when `q > 0`.
    #[inline(always)]
    pub fn pdf(&self, l: Vec3, specular: impl FnOnce() -> f32) -> f32 {
        let q = self.specular_probability;
        let ps = if q > 0.0 { q * specular() } else { 0.0 };
        ps + (1.0 - q) * cosine_hemisphere_pdf(l.z)
    }
}

impl LobeMixture {
    /// [`Self::sample`] with a specular strategy that draws a half vector `H` and reflects `v`.
    pub fn sample_reflected(
        &self,
        v: Vec3,
        u: [f32; 2],
        half_vector: impl FnOnce([f32; 2]) -> Vec3,
    ) -> Option<Vec3> {
        self.sample_reflected_with::<Libm>(v, u, half_vector)
    }

    /// [`Self::sample_reflected`] with the functions of `M`, as [`Self::sample_with`].
    #[inline(always)]
    pub fn sample_reflected_with<M: Maths>(
        &self,
        v: Vec3,
        u: [f32; 2],
        half_vector: impl FnOnce([f32; 2]) -> Vec3,
    ) -> Option<Vec3> {
        self.sample_with::<M>(
            u,
            #[inline(always)]
            |u| Some(reflect(v, half_vector(u))),
        )
    }

    /// [`Self::pdf`] for [`Self::sample_reflected`] at unit `v` and `l`, given the half
    /// vector's density `pdf_h` (zero where `l` and `v` are opposite). The reflection's
    /// Jacobian `1/(4 V·H)` ([`super::half_vector::light_pdf`]) is taken as `1/(2 |L + V|)`:
    /// for unit `L` and `V`, `V·H = cos θ_d = |L + V|/2` (Rusinkiewicz 1998's difference
    /// angle), so the one reciprocal that normalises `H` gives it too, with no dot product and
    /// no division, and without the cancellation of `V·H` computed where `L` is nearly `−V`.
    #[inline(always)]
    pub fn pdf_reflected(&self, v: Vec3, l: Vec3, pdf_h: impl FnOnce(Vec3) -> f32) -> f32 {
        self.pdf(
            l,
            #[inline(always)]
            || {
                // `half_vector_of` without its branch.
                let sum = l + v;
                let recip = sum.length_recip();
                let h = sum * recip;
                let pdf = pdf_h(h) * (0.5 * recip);
                if recip.is_finite() && recip > 0.0 {
                    pdf
                } else {
                    0.0
                }
            },
        )
    }
}

/// The mean of an RGB colour's channels, the scalar the albedo estimates use.
pub fn mean(c: Vec3) -> f32 {
    (c.x + c.y + c.z) / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selection_follows_the_albedos() {
        assert_eq!(
            LobeMixture::from_albedos(0.0, 1.0).specular_probability,
            1.0
        );
        assert_eq!(
            LobeMixture::from_albedos(1.0, 0.0).specular_probability,
            0.0
        );
        assert_eq!(
            LobeMixture::from_albedos(0.0, 0.0).specular_probability,
            0.5
        );
        assert_eq!(
            LobeMixture::from_albedos(f32::NAN, 3.0).specular_probability,
            1.0
        );
        let m = LobeMixture::from_albedos(0.75, 0.25);
        let mut specular = 0;
        for i in 0..1000 {
            m.sample([(i as f32 + 0.5) / 1000.0, 0.3], |_| {
                specular += 1;
                None
            });
        }
        assert_eq!(specular, 250);
    }
}
