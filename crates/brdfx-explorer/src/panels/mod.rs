//! The panels around the views: the BRDF list, the global controls, the error panel and the
//! fit panel.

pub mod brdf_list;
pub mod errors;
pub mod fit;
pub mod global_controls;
