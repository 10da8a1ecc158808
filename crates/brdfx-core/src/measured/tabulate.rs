//! Any model written into the MERL grid, so that measured-format data can be made from analytic
//! models (for tests, and for users comparing a model with a measurement in the same format).

use super::grid::{BIN_COUNT, Bin};
use super::merl::MerlTable;
use crate::model::Brdf;

/// `model` sampled at every bin centre of the MERL grid (with `φh = 0`, so an anisotropic model
/// is read along its tangent), in sr⁻¹. A bin whose centre puts `L` or `V` at or below the
/// horizon is marked unmeasured, as in MERL's files.
pub fn tabulate(model: &dyn Brdf) -> MerlTable {
    let values = (0..BIN_COUNT)
        .map(|index| {
            let (l, v) = Bin::from_index(index).centre().to_directions();
            if l.z <= 0.0 || v.z <= 0.0 {
                [-1.0; 3]
            } else {
                model.f(l, v).to_array()
            }
        })
        .collect();
    MerlTable::new(values).expect("Brdf::f is finite, one triple per bin")
}
