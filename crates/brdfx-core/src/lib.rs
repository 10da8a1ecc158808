//! # brdfx-core
//!
//! Reflectance models and the maths behind them, with no dependency heavier than `glam`:
//!
//! * [`geometry`]: the local shading frame, directions from angles, the half vector and
//!   Rusinkiewicz's half/difference angles;
//! * [`lobe`]: specular lobes as scalar functions of `c = N·H` and `n` (Blinn, the cosine-power
//!   family `f_a`, the combined `f_416` and `f_ab`, Schlick, Gauss);
//! * [`join`]: `merge(n)` and `lim(n)`, exact and approximated;
//! * [`chebyshev`]: Chebyshev fitting and conversion to ordinary polynomials;
//! * [`model`], [`models`]: the [`Brdf`] trait, model metadata and every built-in model;
//! * [`batch`]: lobes over slices, written to vectorise; [`columns`]: every model over direction
//!   pairs in structure-of-arrays form ([`Brdf::f_columns`]), the same values as `f`, vectorised;
//! * [`sampling`]: importance sampling (the [`Sample`] a model's sampler returns, hemisphere
//!   warps, MIS heuristics, piecewise-constant distributions, counter-based random numbers);
//! * [`measured`]: MERL measured BRDFs (the `.binary` format, tabulation of any model, a
//!   table as a [`Brdf`]);
//! * [`albedo`]: directional albedo by quasi-Monte Carlo;
//! * [`timing`]: a small harness for medians of repeated timings;
//! * [`vector_math`]: `exp` and `atan2` in plain arithmetic, so that loops calling them vectorise.
//!
//! Conventions: the normal is `+Z`; `L` and `V` point away from the surface; angles are radians;
//! `f` is in sr⁻¹ and excludes the cosine factor.

pub mod albedo;
pub mod batch;
pub mod chebyshev;
pub mod columns;
pub mod geometry;
pub mod join;
pub mod lobe;
pub mod measured;
pub mod microfacet;
pub mod model;
pub mod models;
pub mod params;
pub mod real;
pub mod sampling;
pub mod timing;
pub mod vector_math;

pub use glam;
pub use model::{Brdf, ModelInfo};
pub use params::{ParamError, ParamKind, ParamSpec, ParamValue, ParamValues};
pub use sampling::Sample;
