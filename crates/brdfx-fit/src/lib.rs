//! # brdfx-fit
//!
//! Analytic models fitted to measured data (MERL tables, or any [`brdfx_core::Brdf`] used as the
//! reference):
//!
//! * [`grid`]: the regular grid of incident and outgoing directions, with the grazing cut-off,
//!   and the reference values sampled on it;
//! * [`bins`]: a MERL table's own bin centres as the points, without interpolation;
//! * [`points`]: which of the two a fit sums over ([`FitPoints`]);
//! * [`metric`]: the error metrics of Ngan et al. 2005 and Löw et al. 2012 and a relative L2,
//!   each with its formula and unit;
//! * [`space`]: free parameters as unbounded coordinates mapped into the admissible ranges,
//!   ties (`nu=nv`) and grey colours, and the values a fit leaves at a bound;
//! * [`starts`]: a start from the data's own peak (width, height, floor);
//! * [`fit`](mod@fit): Levenberg–Marquardt from several starts, on the equivalent
//!   `n + 1`-row system of [`compact`]; a running fit's [`Progress`] and cancel, and the fit
//!   taken apart into its starts ([`Fitter`]) for a caller without threads;
//! * [`stepped`]: a model's errors on a grid over measured data in bounded pieces, for a caller
//!   without threads ([`SteppedErrors`]);
//! * [`table`]: every model fitted to each material, ranked, as CSV and Markdown;
//! * [`report`]: a fit as a `--set` line and as TOML;
//! * [`bench`]: timings for `brdfx bench --fit`.
//!
//! Conventions as in `brdfx-core`: `f` in sr⁻¹ without the cosine, angles in radians.

pub mod bench;
pub mod bins;
pub mod compact;
pub mod fit;
pub mod grid;
pub mod metric;
pub mod points;
pub mod report;
pub mod space;
pub mod starts;
pub mod stepped;
pub mod table;

#[cfg(test)]
mod tests;

pub use bins::Bins;
pub use fit::{CANCELLED, Fit, FitOptions, Fitter, Progress, fit, fit_isotropic};
pub use grid::{Grid, Reference};
pub use metric::{Errors, Metric};
pub use points::FitPoints;
pub use stepped::SteppedErrors;
