//! The regular grid of incident and outgoing directions the metrics sum over, and the reference
//! values sampled on it.
//!
//! The data are isotropic, so the incident azimuth is fixed at `φi = 0`: a grid point is
//! `(θi, θo, φo)` at the centres of `theta × theta × phi` cells over `[0, π/2]² × [0, 2π)`.
//! Points with `θi` or `θo` above the grazing cut-off are left out, as Ngan et al. 2005 left out
//! measurements beyond 80° (default [`Grid::DEFAULT_CUTOFF_DEGREES`]); so are points whose data
//! bin is unmeasured.

use crate::metric::{CHUNK, MetricColumns};
use brdfx_core::Brdf;
use brdfx_core::geometry::direction_from_spherical;
use brdfx_core::glam::Vec3;
use brdfx_core::measured::Measured;
use rayon::prelude::*;
use std::f32::consts::{FRAC_PI_2, PI};
use std::ops::Range;

/// The grid's resolution and cut-off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Cells along each of `θi` and `θo` over `[0, 90°]`.
    pub theta: usize,
    /// Cells along `φo` over `[0, 360°)`.
    pub phi: usize,
    /// Grid points with `θi` or `θo` above this angle (degrees) are left out.
    pub cutoff_degrees: f32,
}

impl Grid {
    /// Ngan et al.'s grazing cut-off, degrees.
    pub const DEFAULT_CUTOFF_DEGREES: f32 = 80.0;

    /// The grid errors are reported on: 90 × 90 × 180 cells (1°, 1°, 2°), 80 × 80 × 180 =
    /// 1 152 000 pairs below the cut-off.
    pub const REPORT: Grid = Grid {
        theta: 90,
        phi: 180,
        cutoff_degrees: Self::DEFAULT_CUTOFF_DEGREES,
    };

    /// The grid a fit minimises over by default: 30 × 30 × 60 cells (3°, 3°, 6°), 27 × 27 × 60
    /// = 43 740 pairs below the cut-off.
    pub const FIT: Grid = Grid {
        theta: 30,
        phi: 60,
        cutoff_degrees: Self::DEFAULT_CUTOFF_DEGREES,
    };

    /// A grid of `theta × theta × phi` cells with `cutoff_degrees`, or an error saying which
    /// value is out of range (θ cells in [2, 360], φ cells in [2, 720], cut-off in [1°, 90°]).
    pub fn new(theta: usize, phi: usize, cutoff_degrees: f32) -> Result<Grid, String> {
        if !(2..=360).contains(&theta) || !(2..=720).contains(&phi) {
            return Err(format!(
                "grid {theta}x{phi}: θ cells must be in [2, 360] and φ cells in [2, 720]"
            ));
        }
        if !(1.0..=90.0).contains(&cutoff_degrees) {
            return Err(format!(
                "cut-off {cutoff_degrees}°: the grazing cut-off must be in [1, 90] degrees"
            ));
        }
        Ok(Grid {
            theta,
            phi,
            cutoff_degrees,
        })
    }

    /// The `θ` cell centres below the cut-off (radians), in order.
    fn thetas(&self) -> Vec<f32> {
        let d_theta = FRAC_PI_2 / self.theta as f32;
        let cutoff = self.cutoff_degrees.to_radians();
        (0..self.theta)
            .map(|i| (i as f32 + 0.5) * d_theta)
            .filter(|&t| t <= cutoff)
            .collect()
    }

    /// The rows of `θi` below the cut-off.
    pub fn rows(&self) -> usize {
        self.thetas().len()
    }

    /// Every grid point below the cut-off.
    pub fn pairs(&self) -> Vec<Pair> {
        self.row_pairs(0..self.rows())
    }

    /// The grid points of the `θi` rows `rows` (below the cut-off, counted from `θi = 0`), in
    /// the order of [`Self::pairs`]: `θi`, then `θo`, then `φo`.
    pub fn row_pairs(&self, rows: Range<usize>) -> Vec<Pair> {
        let d_theta = FRAC_PI_2 / self.theta as f32;
        let d_phi = 2.0 * PI / self.phi as f32;
        let thetas = self.thetas();
        let rows = rows.start.min(thetas.len())..rows.end.min(thetas.len());
        let mut pairs = Vec::with_capacity(rows.len() * thetas.len() * self.phi);
        for &theta_i in &thetas[rows] {
            let l = direction_from_spherical(theta_i, 0.0);
            for &theta_o in &thetas {
                for k in 0..self.phi {
                    let v = direction_from_spherical(theta_o, (k as f32 + 0.5) * d_phi);
                    pairs.push(Pair {
                        l,
                        v,
                        cos_i: theta_i.cos(),
                        sin_i: theta_i.sin(),
                        sin_o: theta_o.sin(),
                        cell: d_theta * d_theta * d_phi,
                    });
                }
            }
        }
        pairs
    }
}

/// One grid point: the directions, the trigonometry the metrics weigh by, and the cell's
/// measure `Δθi Δθo Δφo` (radians³; for a point at a MERL bin, the measure in those coordinates
/// that the bins it stands for cover, [`crate::bins`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair {
    pub l: Vec3,
    pub v: Vec3,
    pub cos_i: f32,
    pub sin_i: f32,
    pub sin_o: f32,
    pub cell: f32,
}

/// The `pairs` for which `measured(L, V)` holds, with `data` there, in order.
pub(crate) fn sample_pairs(
    data: &dyn Brdf,
    measured: &(dyn Fn(Vec3, Vec3) -> bool + Sync),
    pairs: Vec<Pair>,
) -> (Vec<Pair>, Vec<Vec3>) {
    pairs
        .into_par_iter()
        .filter(|p| measured(p.l, p.v))
        .map(|p| (p, data.f(p.l, p.v)))
        .unzip()
}

/// `1/W` of the relative metric ([`crate::metric`]), `W = 3 Σ sin θi sin θo Δ` over `pairs`.
pub(crate) fn relative_weight(pairs: &[Pair]) -> f32 {
    let total: f64 = pairs
        .iter()
        .map(|p| (p.sin_i * p.sin_o * p.cell) as f64)
        .sum();
    (1.0 / (3.0 * total)) as f32
}

/// Reference values on a grid: the pairs where the data are measured and `f_ref` there (sr⁻¹),
/// with the same points in the metrics' columns ([`MetricColumns`]), made once here because every
/// residual evaluation of a fit reads them.
#[derive(Clone, Debug)]
pub struct Reference {
    pairs: Vec<Pair>,
    values: Vec<Vec3>,
    columns: Vec<MetricColumns>,
}

impl Reference {
    /// `data` sampled on `grid`, keeping the pairs for which `measured(L, V)` holds.
    pub fn sample(
        data: &dyn Brdf,
        measured: &(dyn Fn(Vec3, Vec3) -> bool + Sync),
        grid: &Grid,
    ) -> Self {
        let (pairs, values) = sample_pairs(data, measured, grid.pairs());
        Self::new(pairs, values)
    }

    /// The reference of `values` (sr⁻¹) at `pairs`; the two are zipped, the longer cut.
    pub fn new(mut pairs: Vec<Pair>, mut values: Vec<Vec3>) -> Self {
        let n = pairs.len().min(values.len());
        pairs.truncate(n);
        values.truncate(n);
        let relative_weight = relative_weight(&pairs);
        let columns = pairs
            .par_chunks(CHUNK)
            .zip(values.par_chunks(CHUNK))
            .map(|(pairs, values)| MetricColumns::new(pairs, values, relative_weight))
            .collect();
        Self::from_columns(pairs, values, columns)
    }

    /// The reference of `pairs`, `values` (as long) and their columns, made from them chunk by
    /// chunk as [`Self::new`] makes them.
    pub(crate) fn from_columns(
        pairs: Vec<Pair>,
        values: Vec<Vec3>,
        columns: Vec<MetricColumns>,
    ) -> Self {
        Self {
            pairs,
            values,
            columns,
        }
    }

    /// The grid points, below the cut-off and measured.
    pub fn pairs(&self) -> &[Pair] {
        &self.pairs
    }

    /// The data at [`Self::pairs`] (sr⁻¹).
    pub fn values(&self) -> &[Vec3] {
        &self.values
    }

    /// The points in [`CHUNK`]-long columns, in order.
    pub(crate) fn columns(&self) -> &[MetricColumns] {
        &self.columns
    }

    /// The measured bins of `data` on `grid`, or an error when none is.
    pub fn measured(data: &Measured, grid: &Grid) -> Result<Self, String> {
        let reference = Self::sample(data, &|l, v| data.is_measured(l, v), grid);
        if reference.is_empty() {
            return Err("the data have no measured bin on the grid".to_string());
        }
        Ok(reference)
    }

    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cut_off_leaves_out_grazing_rows() {
        assert_eq!(Grid::REPORT.pairs().len(), 80 * 80 * 180);
        assert_eq!(Grid::FIT.pairs().len(), 27 * 27 * 60);
        let all = Grid {
            cutoff_degrees: 90.0,
            ..Grid::FIT
        };
        assert_eq!(all.pairs().len(), 30 * 30 * 60);
    }

    #[test]
    fn rows_are_slices_of_the_whole() {
        let grid = Grid::FIT;
        assert_eq!(grid.rows(), 27);
        let whole = grid.pairs();
        let rows: Vec<Pair> = [0..5, 5..6, 6..27, 27..40]
            .into_iter()
            .flat_map(|rows| grid.row_pairs(rows))
            .collect();
        assert_eq!(rows, whole);
    }

    #[test]
    fn the_cells_cover_the_two_hemispheres() {
        // Σ sinθi sinθo Δθi Δθo Δφo over the whole grid → ∫∫∫ sinθi sinθo = 1 · 1 · 2π.
        let grid = Grid {
            cutoff_degrees: 90.0,
            ..Grid::FIT
        };
        let total: f64 = grid
            .pairs()
            .iter()
            .map(|p| (p.sin_i * p.sin_o * p.cell) as f64)
            .sum();
        assert!((total - 2.0 * std::f64::consts::PI).abs() < 3e-3, "{total}");
    }
}
