//! The parameter sets that the invariant tests (`models::tests`) and the columns' agreement test
//! (`columns::tests`) run for every model. The discrete parameters (choices and flags) vary
//! jointly, every combination of them, so that each of `fab`'s pairs, each of `f416`'s joins and
//! each of Cook-Torrance's distribution × Fresnel pairs is reached; each combination then runs
//! with the floats at their defaults and with each float in turn at its minimum, a tenth of its
//! range and its maximum. A combination the model refuses (`fab` with `b ≤ a`) is left out and
//! counted, and the tests below hold those counts, so that a sweep cannot shrink unnoticed.

use crate::model::{Brdf, ModelInfo};
use crate::params::{ParamKind, ParamValue, ParamValues};

/// The values a discrete parameter takes in the sweep; empty for a float or a colour.
fn discrete_values(kind: ParamKind) -> Vec<ParamValue> {
    match kind {
        ParamKind::Choice { options } => (0..options.len()).map(ParamValue::Choice).collect(),
        ParamKind::Bool => vec![ParamValue::Bool(false), ParamValue::Bool(true)],
        ParamKind::Float { .. } | ParamKind::Colour { .. } => Vec::new(),
    }
}

/// Every combination of the discrete parameters, floats and colours at their defaults.
fn discrete_combinations(info: &ModelInfo) -> Vec<ParamValues> {
    let mut sets = vec![info.defaults()];
    for spec in info.params {
        let values = discrete_values(spec.kind);
        if values.is_empty() {
            continue;
        }
        sets = sets
            .iter()
            .flat_map(|set| {
                values.iter().map(move |&value| {
                    let mut set = set.clone();
                    set.set(spec.name, value).unwrap();
                    set
                })
            })
            .collect();
    }
    sets
}

/// The sweep's parameter sets for `info` and what became of them.
pub struct Sweep {
    /// The sets the model accepted, each with its instance.
    pub models: Vec<(ParamValues, Box<dyn Brdf>)>,
    /// How many sets the model refused.
    pub refused: usize,
}

/// The sweep of the module documentation over `info`'s parameters.
pub fn sweep(info: &ModelInfo) -> Sweep {
    let mut sets = Vec::new();
    for combination in discrete_combinations(info) {
        sets.push(combination.clone());
        for spec in info.params {
            if let ParamKind::Float { min, max } = spec.kind {
                for x in [min, min + 0.1 * (max - min), max] {
                    let mut set = combination.clone();
                    set.set(spec.name, ParamValue::Float(x)).unwrap();
                    sets.push(set);
                }
            }
        }
    }
    let total = sets.len();
    let models: Vec<_> = sets
        .into_iter()
        .filter_map(|set| Some((set.clone(), info.instantiate(&set).ok()?)))
        .collect();
    Sweep {
        refused: total - models.len(),
        models,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::REGISTRY;

    fn floats(info: &ModelInfo) -> usize {
        info.params
            .iter()
            .filter(|spec| matches!(spec.kind, ParamKind::Float { .. }))
            .count()
    }

    /// Every model but `fab` accepts every set: (product of the discrete parameters' counts) ×
    /// (1 + 3 per float) of them.
    #[test]
    fn every_model_but_fab_accepts_all_its_sets() {
        for info in REGISTRY.iter().filter(|info| info.id != "fab") {
            let combinations: usize = info
                .params
                .iter()
                .map(|spec| discrete_values(spec.kind).len().max(1))
                .product();
            let sweep = sweep(info);
            assert_eq!(sweep.refused, 0, "{}", info.id);
            assert_eq!(
                sweep.models.len(),
                combinations * (1 + 3 * floats(info)),
                "{}",
                info.id
            );
        }
    }

    #[test]
    fn the_discrete_parameters_vary_jointly() {
        let pairs = |id: &str, a: &str, b: &str| -> Vec<(usize, usize)> {
            let mut pairs: Vec<_> = sweep(crate::models::lookup(id).unwrap())
                .models
                .iter()
                .map(|(set, _)| (set.choice(a), set.choice(b)))
                .collect();
            pairs.sort_unstable();
            pairs.dedup();
            pairs
        };
        // fab: the 15 pairs a < b of its six exponents, each with n at its default and three
        // values of n (4 sets per pair); the 21 pairs with b ≤ a are refused.
        let want: Vec<(usize, usize)> = (0..6)
            .flat_map(|a| (a + 1..6).map(move |b| (a, b)))
            .collect();
        assert_eq!(want.len(), 15);
        assert_eq!(pairs("fab", "a", "b"), want);
        let fab = sweep(crate::models::lookup("fab").unwrap());
        assert_eq!((fab.models.len(), fab.refused), (15 * 4, 21 * 4));
        // Cook-Torrance: both distributions with both Fresnel factors.
        assert_eq!(
            pairs("cook_torrance", "distribution", "fresnel"),
            [(0, 0), (0, 1), (1, 0), (1, 1)]
        );
        // f416: each join rule.
        let f416 = crate::models::lookup("f416").unwrap();
        let joins: std::collections::BTreeSet<usize> = sweep(f416)
            .models
            .iter()
            .map(|(set, _)| set.choice("join"))
            .collect();
        assert_eq!(joins.len(), crate::join::JoinRule::ALL.len());
    }
}
