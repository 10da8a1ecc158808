//! A model's sampling strategy as plain data ([`SamplingPlan`]): which specular strategy its
//! one-sample diffuse/specular mixture ([`LobeMixture`]) uses, with what parameters, and how the
//! mixture's selection probability depends on the view. [`crate::Brdf::sample_local`] and
//! [`crate::Brdf::pdf_local`] execute the plan by default, so a model states its sampler once,
//! as data, beside `f`; another back end (the GPU renderer's WGSL twin in `brdfx-gpu`) reads
//! the same data and draws the same directions for the same random numbers.
//!
//! Every strategy here is documented, with its source, where its warp lives
//! ([`super::half_vector`], [`super::microfacet`], [`super::tabulated`]). Conventions as the
//! parent module's: local frame (normal `+Z`), densities per unit solid angle (sr⁻¹).

use super::half_vector::HalfVectorDensity;
use super::microfacet::{
    ashikhmin_shirley_half_vector_pdf_with, ashikhmin_shirley_half_vector_with,
    beckmann_half_vector_pdf, beckmann_half_vector_with, cosine_lobe_around_pdf_with,
    cosine_lobe_around_with, ggx_visible_normal_multiple_with, ggx_visible_reflection_pdf,
    reflect_about_multiple,
};
use super::mixture::LobeMixture;
use super::tabulated::TabulatedSampler;
use crate::geometry::mirror;
use crate::microfacet::{fresnel_dielectric, fresnel_schlick};
use crate::vector_math::{Libm, Maths};
use glam::Vec3;
use std::f32::consts::PI;

/// The strategy chosen with probability `q` (the rest is cosine-weighted). `repr(u8)`, a tag
/// of its own, for the reason [`HalfVectorDensity`]'s is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(u8)]
pub enum SpecularStrategy<'a> {
    /// None: the plan is cosine-weighted hemisphere sampling alone (Lambert, Oren-Nayar, and
    /// any model without a better sampler).
    Diffuse,
    /// A half vector from an isotropic density of `N·H` (Blinn, the cosine-power lobes, Schlick,
    /// Gauss), reflected: [`HalfVectorDensity`].
    HalfVector(HalfVectorDensity),
    /// GGX visible normals of `V` (Heitz 2018, drawn by Dupuy & Benyoub 2023's spherical
    /// caps), reflected: [`ggx_visible_normal`](super::microfacet::ggx_visible_normal).
    GgxVisible { alpha: f32 },
    /// Beckmann half vectors with density `D·(N·H)` (Walter 2005), reflected:
    /// [`beckmann_half_vector`](super::microfacet::beckmann_half_vector).
    Beckmann { alpha_x: f32, alpha_y: f32 },
    /// Ashikhmin-Shirley's half vectors (2000, eq. 9), reflected:
    /// [`ashikhmin_shirley_half_vector`](super::microfacet::ashikhmin_shirley_half_vector).
    AshikhminShirley { nu: f32, nv: f32 },
    /// `L` itself from `(n+1)/(2π) cos^n` around the mirror direction of `V` (Lafortune &
    /// Willems 1994): [`cosine_lobe_around`](super::microfacet::cosine_lobe_around).
    MirrorLobe { n: f32 },
    /// A tabulated distribution of `L` per view-angle bin: [`TabulatedSampler`].
    Tabulated(&'a TabulatedSampler),
}

/// How the specular albedo estimate depends on `cos θ_V`: the factor applied to
/// [`SamplingPlan::specular_albedo`] before the selection probability is formed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViewFactor {
    /// 1.
    One,
    /// Schlick's Fresnel `F0 + (1 − F0)(1 − cos θ_V)⁵` (Schlick 1994).
    Schlick { f0: f32 },
    /// The unpolarised dielectric Fresnel reflectance of relative index `ior` (as
    /// [`fresnel_dielectric`]).
    Dielectric { ior: f32 },
    /// `min(2π cos θ_V/(n + 1), π)`: the albedo of the mirror lobe `cos^n` (Phong, Lafortune).
    MirrorLobe { n: f32 },
}

impl ViewFactor {
    /// The factor at `cos θ_V = cos_v`.
    #[inline]
    pub fn at(&self, cos_v: f32) -> f32 {
        match *self {
            ViewFactor::One => 1.0,
            ViewFactor::Schlick { f0 } => fresnel_schlick(Vec3::splat(f0), cos_v).x,
            ViewFactor::Dielectric { ior } => fresnel_dielectric(cos_v, ior),
            ViewFactor::MirrorLobe { n } => (2.0 * PI / (n + 1.0) * cos_v).min(PI),
        }
    }
}

/// A model's sampler as data: the one-sample mixture of cosine-weighted directions and
/// `strategy`, the latter chosen with probability `q = A_s/(A_s + A_d)`, where
/// `A_d = diffuse_albedo` and `A_s = specular_albedo · view_factor(cos θ_V)` are the model's
/// albedo estimates (each model documents its own).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingPlan<'a> {
    pub diffuse_albedo: f32,
    pub specular_albedo: f32,
    pub view_factor: ViewFactor,
    pub strategy: SpecularStrategy<'a>,
}

impl<'a> SamplingPlan<'a> {
    /// Cosine-weighted hemisphere sampling (Malley's method): the default of every model.
    pub const DIFFUSE: SamplingPlan<'static> = SamplingPlan {
        diffuse_albedo: 1.0,
        specular_albedo: 0.0,
        view_factor: ViewFactor::One,
        strategy: SpecularStrategy::Diffuse,
    };

    /// `strategy` alone (`q = 1` whatever the view).
    pub fn only(strategy: SpecularStrategy<'a>) -> Self {
        Self {
            diffuse_albedo: 0.0,
            specular_albedo: 1.0,
            view_factor: ViewFactor::One,
            strategy,
        }
    }

    /// The mixture's selection probability for unit `v`.
    pub fn mixture(&self, v: Vec3) -> LobeMixture {
        if self.strategy == SpecularStrategy::Diffuse {
            return LobeMixture::from_albedos(1.0, 0.0);
        }
        LobeMixture::from_albedos(
            self.diffuse_albedo,
            self.specular_albedo * self.view_factor.at(v.z),
        )
    }

    /// A direction for unit `v` above the horizon and `u ∈ [0, 1]²` (not normalised for the
    /// reflected strategies; [`crate::model::sample_towards`] does it), or `None`.
    pub fn sample(&self, v: Vec3, u: [f32; 2]) -> Option<Vec3> {
        self.sample_with::<Libm>(self.mixture(v), v, u)
    }

    /// [`Self::sample`] with the mixture `mixture` (`self.mixture(v)`, computed by the caller)
    /// and the functions of `M` ([`crate::vector_math::Maths`]) in every strategy but the
    /// tabulated one, which keeps libm's (its table lookup does not vectorise).
    #[inline(always)]
    pub fn sample_with<M: Maths>(
        &self,
        mixture: LobeMixture,
        v: Vec3,
        u: [f32; 2],
    ) -> Option<Vec3> {
        // `ref density`: a copy of a cosine-power sampler per draw would stay in memory and
        // keep the loop over columns from vectorising.
        match self.strategy {
            SpecularStrategy::Diffuse => mixture.sample_with::<M>(
                u,
                #[inline(always)]
                |_| None,
            ),
            SpecularStrategy::HalfVector(ref density) => mixture.sample_reflected_with::<M>(
                v,
                u,
                #[inline(always)]
                |u| density.sample_with::<M>(u),
            ),
            SpecularStrategy::GgxVisible { alpha } => mixture.sample_with::<M>(
                u,
                #[inline(always)]
                |u| {
                    let h = ggx_visible_normal_multiple_with::<M>(v, alpha, alpha, u);
                    Some(reflect_about_multiple(v, h))
                },
            ),
            SpecularStrategy::Beckmann { alpha_x, alpha_y } => mixture.sample_reflected_with::<M>(
                v,
                u,
                #[inline(always)]
                |u| beckmann_half_vector_with::<M>(alpha_x, alpha_y, u),
            ),
            SpecularStrategy::AshikhminShirley { nu, nv } => mixture.sample_reflected_with::<M>(
                v,
                u,
                #[inline(always)]
                |u| ashikhmin_shirley_half_vector_with::<M>(nu, nv, u),
            ),
            SpecularStrategy::MirrorLobe { n } => mixture.sample_with::<M>(
                u,
                #[inline(always)]
                |u| Some(cosine_lobe_around_with::<M>(mirror(v), n, u)),
            ),
            SpecularStrategy::Tabulated(table) => mixture.sample_with::<M>(
                u,
                #[inline(always)]
                |u| table.sample(v, u),
            ),
        }
    }

    /// The density per unit solid angle (sr⁻¹) with which [`Self::sample`] draws unit `l`.
    pub fn pdf(&self, v: Vec3, l: Vec3) -> f32 {
        self.pdf_with::<Libm>(self.mixture(v), v, l)
    }

    /// [`Self::pdf`] with the mixture `mixture` and the functions of `M`, as
    /// [`Self::sample_with`].
    #[inline(always)]
    pub fn pdf_with<M: Maths>(&self, mixture: LobeMixture, v: Vec3, l: Vec3) -> f32 {
        match self.strategy {
            SpecularStrategy::Diffuse => mixture.pdf(
                l,
                #[inline(always)]
                || 0.0,
            ),
            SpecularStrategy::HalfVector(ref density) => mixture.pdf_reflected(
                v,
                l,
                #[inline(always)]
                |h| density.pdf_h_with::<M>(h),
            ),
            SpecularStrategy::GgxVisible { alpha } => mixture.pdf(
                l,
                #[inline(always)]
                || ggx_visible_reflection_pdf(v, l, alpha),
            ),
            SpecularStrategy::Beckmann { alpha_x, alpha_y } => mixture.pdf_reflected(
                v,
                l,
                #[inline(always)]
                |h| beckmann_half_vector_pdf(h, alpha_x, alpha_y),
            ),
            SpecularStrategy::AshikhminShirley { nu, nv } => mixture.pdf_reflected(
                v,
                l,
                #[inline(always)]
                |h| ashikhmin_shirley_half_vector_pdf_with::<M>(h, nu, nv),
            ),
            SpecularStrategy::MirrorLobe { n } => mixture.pdf(
                l,
                #[inline(always)]
                || cosine_lobe_around_pdf_with::<M>(mirror(v), n, l),
            ),
            SpecularStrategy::Tabulated(table) => mixture.pdf(
                l,
                #[inline(always)]
                || table.pdf(v, l),
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::{cosine_hemisphere, cosine_hemisphere_pdf};

    #[test]
    fn the_diffuse_plan_is_malleys_method() {
        let v = Vec3::new(0.6, 0.0, 0.8);
        for u in [[0.0, 0.0], [0.3, 0.7], [1.0, 1.0], [0.999, 0.01]] {
            let l = SamplingPlan::DIFFUSE.sample(v, u).unwrap();
            assert_eq!(l, cosine_hemisphere(u));
            assert_eq!(SamplingPlan::DIFFUSE.pdf(v, l), cosine_hemisphere_pdf(l.z));
        }
    }

    #[test]
    fn view_factors_at_normal_and_grazing_view() {
        assert_eq!(ViewFactor::One.at(0.3), 1.0);
        assert!((ViewFactor::Schlick { f0: 0.04 }.at(1.0) - 0.04).abs() < 1e-7);
        assert!((ViewFactor::Schlick { f0: 0.04 }.at(0.0) - 1.0).abs() < 1e-6);
        // (1.5 − 1)²/(1.5 + 1)² at normal incidence.
        assert!((ViewFactor::Dielectric { ior: 1.5 }.at(1.0) - 0.04).abs() < 1e-6);
        assert!((ViewFactor::MirrorLobe { n: 9.0 }.at(0.5) - PI / 10.0).abs() < 1e-6);
        assert_eq!(ViewFactor::MirrorLobe { n: 0.5 }.at(1.0), PI);
    }
}
