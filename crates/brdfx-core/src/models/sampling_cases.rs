//! The parameter sets on which every model's sampler is tested: the core's χ² tests and the
//! GPU renderer's parity tests both read them, so a new model is added to one list.

use super::lookup;
use crate::model::Brdf;

/// Parameter assignments `(name, text)` as `--set` takes them.
pub type Assignments = &'static [(&'static str, &'static str)];

/// Parameter sets per model: rough, shiny and (where it applies) anisotropic, some with a
/// diffuse term so that the mixture is exercised. Every registered model appears (a test
/// checks it).
pub const SAMPLING_CASES: &[(&str, &[Assignments])] = &[
    (
        "f416",
        &[
            &[("n", "8"), ("diffuse", "0.3")],
            &[("n", "1000")],
            &[("join", "chebyshev")],
        ],
    ),
    (
        "fab",
        &[
            &[("n", "50"), ("a", "2"), ("b", "8"), ("diffuse", "0.2")],
            &[("n", "1000")],
        ],
    ),
    (
        "blinn",
        &[&[("n", "5"), ("diffuse", "0.3")], &[("n", "1000")]],
    ),
    (
        "f2",
        &[&[("n", "1.5")], &[("n", "500"), ("diffuse", "0.3")]],
    ),
    ("f4", &[&[("n", "3")], &[("n", "500")]]),
    ("f8", &[&[("n", "3")], &[("n", "500")]]),
    (
        "f16",
        &[&[("n", "10"), ("diffuse", "0.3")], &[("n", "1000")]],
    ),
    ("f32", &[&[("n", "3")], &[("n", "500")]]),
    ("f64", &[&[("n", "40")], &[("n", "800")]]),
    (
        "schlick",
        &[&[("n", "4"), ("diffuse", "0.3")], &[("n", "1000")]],
    ),
    (
        "gauss",
        &[&[("n", "2")], &[("n", "1000"), ("diffuse", "0.2")]],
    ),
    (
        "phong",
        &[&[("n", "3"), ("diffuse", "0.3")], &[("n", "1000")]],
    ),
    (
        "lafortune",
        &[&[("n", "3"), ("diffuse", "0.3")], &[("n", "1000")]],
    ),
    ("lambert", &[&[]]),
    ("oren_nayar", &[&[("sigma", "0.3")], &[("sigma", "1.2")]]),
    (
        "ward",
        &[
            &[("alpha", "0.5"), ("diffuse", "0.3")],
            &[("alpha", "0.05")],
        ],
    ),
    (
        "ward_aniso",
        &[
            &[("alpha_x", "0.05"), ("alpha_y", "0.4")],
            &[("alpha_x", "0.5"), ("alpha_y", "0.1"), ("diffuse", "0.3")],
        ],
    ),
    (
        "cook_torrance",
        &[
            &[("roughness", "0.5"), ("diffuse", "0.3")],
            &[("roughness", "0.05")],
            &[
                ("roughness", "0.3"),
                ("distribution", "gaussian"),
                ("fresnel", "dielectric"),
            ],
            &[("roughness", "0.05"), ("distribution", "gaussian")],
        ],
    ),
    (
        "ggx",
        &[
            &[("alpha", "0.5"), ("diffuse", "0.3")],
            &[("alpha", "0.03")],
        ],
    ),
    (
        "ashikhmin_shirley",
        &[
            &[],
            &[("nu", "100"), ("nv", "100")],
            &[("nu", "1000"), ("nv", "10"), ("diffuse", "0")],
        ],
    ),
    (
        "beard_maxwell",
        &[&[], &[("s", "0.05"), ("b", "10"), ("volume", "0.1")]],
    ),
];

/// The model `id` with the assignments `set` over its defaults. Panics on a bad case (the
/// list above is fixed; a test instantiates every entry).
pub fn sampling_case(id: &str, set: &[(&str, &str)]) -> Box<dyn Brdf> {
    let info = lookup(id).unwrap();
    let mut values = info.defaults();
    for (name, text) in set {
        values
            .set_text(name, text)
            .unwrap_or_else(|e| panic!("{id}: {e}"));
    }
    info.instantiate(&values).unwrap()
}

/// Every case of [`SAMPLING_CASES`], labelled `"id [assignments]"`.
pub fn sampling_case_models() -> Vec<(String, Box<dyn Brdf>)> {
    SAMPLING_CASES
        .iter()
        .flat_map(|(id, sets)| {
            sets.iter()
                .map(move |set| (format!("{id} {set:?}"), sampling_case(id, set)))
        })
        .collect()
}
