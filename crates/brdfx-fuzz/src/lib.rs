//! # brdfx-fuzz
//!
//! Fuzz targets for every input brdfx reads — scene TOML, Wavefront OBJ, Disney `.brdf` files —
//! and for [`brdfx_core::Brdf::f`] over random parameters of every registered model and any
//! directions (below the horizon, grazing, non-normalised, zero, non-finite).
//!
//! Each target ([`targets`]) takes raw bytes and returns `Err` with a description when an
//! invariant breaks (a non-finite value where the contract promises a finite one, an accepted
//! input the rest of the pipeline cannot use); a panic is a failure too. Two drivers run them:
//!
//! * `cargo test -p brdfx-fuzz` (and so CI, on stable Rust): [`mutate`] derives inputs from the
//!   small seed corpus in `corpus/<target>/` by a fixed-seed sequence of byte and token
//!   mutations, a bounded number of cases per target (`BRDFX_FUZZ_CASES` overrides it), under
//!   proptest, which shrinks a failing input before reporting it;
//! * the coverage-guided `cargo fuzz` targets in the repository's `fuzz/` folder (outside the
//!   workspace, for local use with a nightly toolchain), which call the same functions.
//!
//! An input that once failed is kept as a regression test in `tests/regressions.rs`.

pub mod mutate;
pub mod targets;
