//! Torrance-Sparrow / Cook-Torrance microfacet model (K. E. Torrance & E. M. Sparrow 1967;
//! R. L. Cook & K. E. Torrance, "A reflectance model for computer graphics", TOG 1982), in
//! Walter et al.'s (2007) normalisation:
//! `f = diffuse/π + specular · D(H) F(V·H) G(L, V) / (4 (N·L)(N·V))`,
//! with `D` Beckmann or a Gaussian in the angle, `F` Schlick's or the exact dielectric Fresnel
//! from `ior`, and the V-groove `G`.
//!
//! Sampled as a one-sample mixture ([`LobeMixture`]) of cosine-weighted directions and the facet
//! distribution: Beckmann by `D·cos θh` (Walter et al. 2007, eq. 28; not Beckmann's visible
//! normals, whose inversion is iterative, Jakob 2014), the Gaussian by a truncated Rayleigh
//! density in `θh` ([`HalfVectorDensity::Rayleigh`] with `n = 2/m²`). Albedo estimates:
//! `A_d = mean(diffuse)`, `A_s = mean(specular) · F(N·V)`.

use crate::microfacet::{
    beckmann, f0_from_ior, fresnel_dielectric, fresnel_schlick, gaussian_angle, v_groove_g,
};
use crate::model::{Brdf, DIFFUSE, ModelInfo, SPECULAR, lambert_term, sample_towards};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::sampling::Sample;
use crate::sampling::half_vector::HalfVectorDensity;
use crate::sampling::microfacet::{beckmann_half_vector, beckmann_half_vector_pdf};
use crate::sampling::mixture::{LobeMixture, mean};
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
    fn eval_local(&self, l: Vec3, v: Vec3) -> Vec3 {
        let h = (l + v).normalize();
        let d = match self.distribution {
            Distribution::Beckmann => beckmann(h, self.roughness, self.roughness),
            Distribution::Gaussian => gaussian_angle(h, self.roughness),
        };
        let f = self.fresnel(v.dot(h));
        let g = v_groove_g(l, v, h);
        lambert_term(self.diffuse) + self.specular * (d * f * g / (4.0 * l.z * v.z))
    }

    fn sample_local(&self, v: Vec3, u: [f32; 2]) -> Option<Sample> {
        let m = self.roughness;
        let l = self
            .mixture(v)
            .sample_reflected(v, u, |u| match self.distribution {
                Distribution::Beckmann => beckmann_half_vector(m, m, u),
                Distribution::Gaussian => self.gaussian_density().sample(u),
            });
        sample_towards(self, v, l)
    }

    fn pdf_local(&self, v: Vec3, l: Vec3) -> f32 {
        let m = self.roughness;
        self.mixture(v)
            .pdf_reflected(v, l, |h| match self.distribution {
                Distribution::Beckmann => beckmann_half_vector_pdf(h, m, m),
                Distribution::Gaussian => self.gaussian_density().pdf_h(h),
            })
    }
}

impl CookTorrance {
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

    fn mixture(&self, v: Vec3) -> LobeMixture {
        LobeMixture::from_albedos(mean(self.diffuse), mean(self.specular) * self.fresnel(v.z))
    }
}

const PARAMS: &[ParamSpec] = &[
    ParamSpec::float(
        "roughness",
        "facet slope m (Beckmann α, or Gaussian width in radians)",
        0.02,
        0.7,
        0.2,
    ),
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
