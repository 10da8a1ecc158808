//! The mutation harness: each target over inputs derived from its seed corpus, a bounded number
//! of cases from a fixed seed (the same inputs on every run and machine). Run longer with
//! `BRDFX_FUZZ_CASES=100000 cargo test --release -p brdfx-fuzz`.

use brdfx_fuzz::mutate::{cases, inputs, seeds};
use brdfx_fuzz::targets;
use proptest::test_runner::{Config, RngSeed, TestRunner};

/// Runs `target` over `default_cases` mutated seeds of `corpus`; fails with the shrunk input.
fn fuzz(
    corpus: &str,
    tokens: &'static [&'static str],
    default_cases: u32,
    target: fn(&[u8]) -> Result<(), String>,
) {
    let corpus_seeds = seeds(corpus);
    for seed in &corpus_seeds {
        target(seed).unwrap_or_else(|e| panic!("a {corpus} seed fails: {e}"));
    }
    let config = Config {
        cases: cases(default_cases),
        rng_seed: RngSeed::Fixed(7),
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let result = runner.run(&inputs(corpus_seeds, tokens), |data| {
        target(&data).map_err(|e| {
            proptest::test_runner::TestCaseError::fail(format!(
                "{e}\ninput: {:?}",
                String::from_utf8_lossy(&data)
            ))
        })
    });
    if let Err(e) = result {
        panic!("fuzz target {corpus}: {e}");
    }
}

const TOML_TOKENS: &[&str] = &[
    "\n[[light]]\n",
    "\n[camera]\n",
    "\n[object]\n",
    "\n[material]\n",
    "\n[output]\n",
    "position = [",
    "intensity = [",
    "direction = [",
    "fov_y_degrees = ",
    "ortho_height = ",
    "projection = \"orthographic\"\n",
    "kind = \"directional\"\n",
    "mesh = \"plane\"\n",
    "specular_model = \"",
    "ggx",
    "ward_aniso",
    "beard_maxwell",
    "params = { ",
    "scale = ",
    ", 0.0",
    "]",
    "\"",
    "=",
    "1e38",
    "nan",
    "-0.0",
    "shadows = true\n",
    "up = [0.0, 0.0, 1.0]\n",
];

const OBJ_TOKENS: &[&str] = &[
    "\nv ",
    "\nvn ",
    "\nvt ",
    "\nf ",
    "\nl ",
    "\np ",
    "\no x\n",
    "\ng y\n",
    "/",
    "//",
    " -1",
    " 0",
    " 1e38",
    " nan",
    " 2147483648",
    "\nf 1 2 3 4 5 6 7 8\n",
    "\nmtllib a.mtl\n",
    "\\\n",
];

#[cfg(feature = "gpu")]
const BRDF_TOKENS: &[&str] = &[
    "\n::begin parameters\n",
    "\n::end parameters\n",
    "\n::begin shader\n",
    "\n::end shader\n",
    "float ",
    "bool ",
    "color ",
    " 1 ",
    " 0 ",
    " 1e38",
    " nan",
    " -1",
    "\n#define X\n",
    "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(1.0); }\n",
    "analytic\n",
    "\u{feff}",
    "(",
    ")",
    "{",
    "}",
    ";",
];

#[test]
fn scene_toml() {
    fuzz("scene", TOML_TOKENS, 1500, targets::scene_toml);
}

#[test]
fn obj() {
    fuzz("obj", OBJ_TOKENS, 3000, targets::obj);
}

#[cfg(feature = "gpu")]
#[test]
fn brdf_file() {
    fuzz("brdf", BRDF_TOKENS, 3000, targets::brdf_file);
}

#[test]
fn brdf_eval() {
    fuzz("brdf_eval", &[], 20000, targets::brdf_eval);
}
