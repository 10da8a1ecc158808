//! Every built-in model, one file each, and the registry that lists them.
//!
//! To add a model: write `models/your_model.rs` with a type implementing [`crate::Brdf`] and a
//! `pub const INFO: ModelInfo`, then add one `mod` line and one line to [`REGISTRY`].

pub mod ashikhmin_shirley;
pub mod beard_maxwell;
pub mod blinn;
pub mod cook_torrance;
pub mod cosine_power;
pub mod f416;
pub mod fab;
pub mod gauss;
pub mod ggx;
pub mod lafortune;
pub mod lambert;
pub mod oren_nayar;
pub mod phong;
pub mod sampling_cases;
pub mod schlick;
pub mod ward;

use crate::model::ModelInfo;

/// All built-in models, in listing order.
pub const REGISTRY: &[&ModelInfo] = &[
    &f416::INFO,
    &fab::INFO,
    &blinn::INFO,
    &cosine_power::F2,
    &cosine_power::F4,
    &cosine_power::F8,
    &cosine_power::F16,
    &cosine_power::F32,
    &cosine_power::F64,
    &schlick::INFO,
    &gauss::INFO,
    &phong::INFO,
    &lafortune::INFO,
    &lambert::INFO,
    &oren_nayar::INFO,
    &ward::ISOTROPIC,
    &ward::ANISOTROPIC,
    &cook_torrance::INFO,
    &ggx::INFO,
    &ashikhmin_shirley::INFO,
    &beard_maxwell::INFO,
];

/// The model with this id, if any.
pub fn find(id: &str) -> Option<&'static ModelInfo> {
    REGISTRY.iter().copied().find(|m| m.id == id)
}

/// The model with this id, or an error that lists the known ids.
pub fn lookup(id: &str) -> Result<&'static ModelInfo, UnknownModel> {
    find(id).ok_or_else(|| UnknownModel(id.to_string()))
}

/// An id that names no built-in model.
#[derive(Clone, Debug, PartialEq)]
pub struct UnknownModel(pub String);

impl std::fmt::Display for UnknownModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ids: Vec<&str> = REGISTRY.iter().map(|m| m.id).collect();
        write!(f, "unknown model '{}' (known: {})", self.0, ids.join(", "))
    }
}

impl std::error::Error for UnknownModel {}

#[cfg(test)]
pub(crate) mod parameter_sweep;

#[cfg(test)]
mod tests;

#[cfg(test)]
pub(crate) mod sampling_tests;
