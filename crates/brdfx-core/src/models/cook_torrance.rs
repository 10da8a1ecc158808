//! Torrance-Sparrow / Cook-Torrance microfacet model (K. E. Torrance & E. M. Sparrow 1967;
//! R. L. Cook & K. E. Torrance, "A reflectance model for computer graphics", TOG 1982), in
//! Walter et al.'s (2007) normalisation:
//! `f = diffuse/π + specular · D(H) F(V·H) G(L, V) / (4 (N·L)(N·V))`,
//! with `D` Beckmann or a Gaussian in the angle, `F` Schlick's or the exact dielectric Fresnel
//! from `ior`, and the V-groove `G`.
//!
//! Sampled ([`SamplingPlan`]) as a one-sample mixture of cosine-weighted directions and the facet
//! distribution: Beckmann by `D·cos θh` (Walter et al. 2007, eq. 28; not Beckmann's visible
//! normals, whose inversion is iterative, Jakob 2014), the Gaussian by a truncated Rayleigh
//! density in `θh` ([`HalfVectorDensity::Rayleigh`] with `n = 2/m²`). Albedo estimates:
//! `A_d = mean(diffuse)`, `A_s = mean(specular) · F(N·V)`.

use crate::columns::{
    EvalLocal, PairColumns, PairFormula, RgbColumns, by_pairs, by_triples, eval_columns,
    eval_columns_unguarded, eval_triples,
};
use crate::microfacet::{
    beckmann, f0_from_ior, fresnel_dielectric, fresnel_schlick, gaussian_angle, v_groove_g,
};
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::half_vector::HalfVectorDensity;
use crate::sampling::mixture::mean;
use crate::sampling::plan::{SamplingPlan, SpecularStrategy, ViewFactor};
use glam::Vec3;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Distribution {
    Beckmann,
    Gaussian,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fresnel {
    Schlick,
    Dielectric,
}

#[derive(Clone, Copy, Debug)]
pub struct CookTorrance {
    pub roughness: f32,
    pub distribution: Distribution,
    pub fresnel: Fresnel,
    pub ior: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

impl Brdf for CookTorrance {
    /// Vectorised with Beckmann's distribution (its exponential is
    /// [`crate::vector_math::exp`]); pair by pair with Gaussian facets, whose `acos` does not
    /// vectorise.
    fn f_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        match self.distribution {
            Distribution::Beckmann => eval_columns(pairs, out, BeckmannFacets(self)),
            Distribution::Gaussian => by_pairs(self, pairs, out),
        }
    }

    /// The same two forms as `f_columns`.
    fn f_triples(&self, l: &[[f32; 3]], v: &[[f32; 3]], out: &mut [[f32; 3]]) {
        match self.distribution {
            Distribution::Beckmann => eval_triples(l, v, out, BeckmannFacets(self)),
            Distribution::Gaussian => by_triples(self, l, v, out),
        }
    }

    /// The same two forms as `f_columns`, in the unguarded loop.
    fn eval_local_columns(&self, pairs: &PairColumns, out: &mut RgbColumns) {
        match self.distribution {
            Distribution::Beckmann => eval_columns_unguarded(pairs, out, BeckmannFacets(self)),
            Distribution::Gaussian => eval_columns_unguarded(pairs, out, EvalLocal(self)),
        }
    }

    #[inline(always)]
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        match self.distribution {
            Distribution::Beckmann => BeckmannFacets(self).eval(l, v),
            Distribution::Gaussian => self.with_facets(l, v, |h| gaussian_angle(h, self.roughness)),
        }
    }

    fn sampling_plan(&self) -> SamplingPlan<'_> {
        let m = self.roughness;
        SamplingPlan {
            diffuse_albedo: mean(self.diffuse),
            specular_albedo: mean(self.specular),
            view_factor: match self.fresnel {
                Fresnel::Schlick => ViewFactor::Schlick {
                    f0: f0_from_ior(self.ior),
                },
                Fresnel::Dielectric => ViewFactor::Dielectric { ior: self.ior },
            },
            strategy: match self.distribution {
                Distribution::Beckmann => SpecularStrategy::Beckmann {
                    alpha_x: m,
                    alpha_y: m,
                },
                Distribution::Gaussian => SpecularStrategy::HalfVector(self.gaussian_density()),
            },
        }
    }
}

/// The model with Beckmann's facets, as the loop of `f_columns` calls it: without the other
/// distribution's `acos` in the loop's body, which would keep it from vectorising.
struct BeckmannFacets<'a>(&'a CookTorrance);

impl PairFormula for BeckmannFacets<'_> {
    #[inline(always)]
    fn eval(&self, l: Vec3, v: Vec3) -> Vec3 {
        let m = self.0.roughness;
        self.0.with_facets(l, v, |h| beckmann(h, m, m))
    }
}

impl CookTorrance {
    /// `diffuse/π + specular · D F G / (4 (N·L)(N·V))` with `D = facets(H)`.
    #[inline(always)]
    fn with_facets(&self, l: Vec3, v: Vec3, facets: impl Fn(Vec3) -> f32) -> Vec3 {
        let h = (l + v).normalize();
        let d = facets(h);
        let f = self.fresnel(v.dot(h));
        let g = v_groove_g(l, v, h);
        lambert_term(self.diffuse) + self.specular * (d * f * g / (4.0 * l.z * v.z))
    }

    #[inline(always)]
    fn fresnel(&self, cos: f32) -> f32 {
        match self.fresnel {
            Fresnel::Schlick => fresnel_schlick(Vec3::splat(f0_from_ior(self.ior)), cos).x,
            Fresnel::Dielectric => fresnel_dielectric(cos, self.ior),
        }
    }

    /// `exp(−(θ/m)²) = exp(−nθ²/2)` with `n = 2/m²`.
    fn gaussian_density(&self) -> HalfVectorDensity {
        HalfVectorDensity::Rayleigh {
            n: 2.0 / (self.roughness * self.roughness),
        }
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "roughness",
        "facet slope m (Beckmann α, or Gaussian width in radians)",
        0.02,
        0.7,
        0.2,
    )
    .admitting(1e-4, 2.0),
    ParamSpec::choice(
        "distribution",
        "facet distribution D",
        &["beckmann", "gaussian"],
        0,
    ),
    ParamSpec::choice("fresnel", "Fresnel factor F", &["schlick", "dielectric"], 0),
    ParamSpec::float("ior", "relative index of refraction η", 1.01, 4.0, 1.5),
    DIFFUSE,
    SPECULAR,
];

fn build(values: &ParamValues) -> Result<Box<dyn Brdf>, ParamError> {
    Ok(Box::new(CookTorrance {
        roughness: values.float("roughness"),
        distribution: [Distribution::Beckmann, Distribution::Gaussian]
            [values.choice("distribution")],
        fresnel: [Fresnel::Schlick, Fresnel::Dielectric][values.choice("fresnel")],
        ior: values.float("ior"),
        diffuse: values.colour("diffuse"),
        specular: values.colour("specular"),
    }))
}

pub const INFO: ModelInfo = ModelInfo {
    id: "cook_torrance",
    name: "Torrance-Sparrow / Cook-Torrance",
    source: "diffuse/π + specular·D F G/(4 N·L N·V), Beckmann|Gaussian D, Schlick|exact F, V-groove G; Cook & Torrance 1982",
    reciprocal: true,
    energy_normalised: true,
    anisotropic: false,
    params: PARAMS,
    build,
};
