//! Measured (MERL) BRDFs on the GPU: the table as one storage buffer of RGB triples in the
//! core's bin order, looked up by `shaders/merl.wgsl` exactly as `brdfx_core::measured::Measured`
//! looks it up (nearest bin or trilinear interpolation, in `f32`). The renderer shades a
//! [`crate::RenderMaterial::Measured`] with it; the tests below compare it with the core.

use brdfx_core::measured::{Interpolation, Measured, MerlTable};

/// `shaders/merl.wgsl`: `merl_brdf(L, V, trilinear)`. Needs the library prelude and
/// `fn merl_value(i: u32) -> f32` (float `i` of [`table_floats`]) from the including module.
pub const MERL_WGSL: &str = include_str!("../shaders/merl.wgsl");

/// The table as `merl.wgsl` reads it: bin `i`'s red, green and blue at `3i`, `3i + 1`, `3i + 2`
/// (sr⁻¹; negative: unmeasured), 4 374 000 floats (17.5 MB).
pub fn table_floats(table: &MerlTable) -> Vec<f32> {
    table.values().iter().flatten().copied().collect()
}

/// The WGSL argument `trilinear` for a model's interpolation.
pub fn is_trilinear(measured: &Measured) -> bool {
    measured.interpolation() == Interpolation::Trilinear
}

#[cfg(test)]
#[path = "measured_tests.rs"]
mod tests;
