//! The panels around the views: the BRDF list, the global controls and the error panel.

pub mod brdf_list;
pub mod errors;
pub mod global_controls;
