//! Oren & Nayar's rough diffuse model, qualitative form ("Generalization of Lambert's
//! reflectance model", SIGGRAPH 1994):
//! `f = diffuse/π · (A + B · max(0, cos(φi − φo)) · sin α · tan β)`, `A = 1 − 0.5σ²/(σ² + 0.33)`,
//! `B = 0.45σ²/(σ² + 0.09)`, `α = max(θi, θo)`, `β = min(θi, θo)`; `σ` in radians.
//! Not declared energy-normalised: with `diffuse = 1` its albedo exceeds 1 by about 1 % at
//! grazing view for small `σ` (found by this crate's albedo test; the qualitative form's
//! approximation, not a bug). Sampled by the trait's default, cosine-weighted hemisphere sampling
//! (as pbrt-v3's `OrenNayar` does): `f/(diffuse/π)` lies in `[A, A + B · tan]`, bounded away from
//! grazing, so the weights stay near `diffuse`.

use crate::model::{Brdf, DIFFUSE, ModelInfo, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValue, ParamValues};
use glam::Vec3;

#[derive(Clone, Copy, Debug)]
pub struct OrenNayar {
    pub a: f32,
    pub b: f32,
    pub diffuse: Vec3,
}

impl OrenNayar {
    pub fn new(sigma: f32, diffuse: Vec3) -> Self {
        let s2 = sigma * sigma;
        Self {
            a: 1.0 - 0.5 * s2 / (s2 + 0.33),
            b: 0.45 * s2 / (s2 + 0.09),
            diffuse,
        }
    }
}

impl Brdf for OrenNayar {
    #[inline]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let sin_l = (1.0 - l.z * l.z).max(0.0).sqrt();
        let sin_v = (1.0 - v.z * v.z).max(0.0).sqrt();
        let sin_product = sin_l * sin_v;
        let cos_dphi = if sin_product > 1e-8 {
            ((l.x * v.x + l.y * v.y) / sin_product).max(0.0)
        } else {
            0.0
        };
        // sin α tan β with α = max(θ), β = min(θ): the larger angle has the smaller cosine.
        // cos β is at least the smallest normal f32, so that two directions within 10⁻³⁸ of
        // the horizon give a large finite value (≤ 10³⁸) rather than infinity; `f cos θ` of
        // either direction stays within `diffuse/π · (A + B)`.
        let (sin_alpha, tan_beta) = if l.z < v.z {
            (sin_l, sin_v / v.z.max(f32::MIN_POSITIVE))
        } else {
            (sin_v, sin_l / l.z.max(f32::MIN_POSITIVE))
        };
        lambert_term(self.diffuse) * (self.a + self.b * cos_dphi * sin_alpha * tan_beta)
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "sigma",
        "roughness σ, standard deviation of facet angles (radians)",
        0.0,
        1.5,
        0.3,
    ),
    ParamSpec {
        default: ParamValue::Colour([0.8, 0.8, 0.8]),
        ..DIFFUSE
    },
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(OrenNayar::new(
        values.float("sigma"),
        values.colour("diffuse"),
    )))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "oren_nayar",
    name: "Oren-Nayar",
    source: "diffuse/π·(A + B max(0, cos Δφ) sin α tan β); Oren & Nayar 1994 (qualitative model)",
    reciprocal: true,
    energy_normalised: false,
    anisotropic: false,
    params: PARAMS,
    build,
};

#[cfg(test)]
mod tests {
    use super::*;

    /// Two directions a subnormal `z` above the horizon (found by the fuzz target's direction
    /// kinds): `eval_local` is finite, and the grazing limit of `sin α tan β` is approached.
    #[test]
    fn directions_at_the_horizon_give_a_finite_value() {
        let model = OrenNayar::new(1.5, Vec3::ONE);
        for z in [f32::from_bits(1), 1e-40, f32::MIN_POSITIVE, 1e-30] {
            let d = Vec3::new((1.0 - z * z).sqrt(), 0.0, z);
            let f = model.eval_local(d, d);
            assert!(f.is_finite() && f.min_element() > 0.0, "z = {z:e}: {f}");
            // f · cos θ within diffuse/π · (A + B).
            assert!(
                f.x * z <= (model.a + model.b) / std::f32::consts::PI,
                "z = {z:e}: {f}"
            );
        }
    }
}
