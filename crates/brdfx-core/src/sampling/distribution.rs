//! Piecewise-constant distributions on `[0, 1)` and `[0, 1)²`, as pbrt-v4's
//! `PiecewiseConstant1D`/`PiecewiseConstant2D` (Pharr, Jakob & Humphreys, *Physically Based
//! Rendering*, 4th ed., §A.1 and §A.5): sampling by inverting the tabulated CDF, with the density
//! relative to the unit interval or square. Used for environment maps and for the tabulated
//! samplers of models without an analytic inverse.
//!
//! The density returned by `sample` is computed by the same expression as `pdf` at that point,
//! so the two agree exactly. CDFs are accumulated in `f64`.

use glam::Vec2;

/// A piecewise-constant density on `[0, 1)` proportional to non-negative `values` (one per
/// equal-width cell). All-zero (or empty) input gives the uniform density.
#[derive(Clone, Debug, PartialEq)]
pub struct Distribution1D {
    values: Vec<f32>,
    /// `cdf[i]` = mass of cells `0..i`; `cdf[len] = 1`.
    cdf: Vec<f64>,
    /// `∫ values` over `[0, 1)` (the mean of `values`), before the uniform fallback.
    integral: f64,
}

impl Distribution1D {
    /// The distribution proportional to `values`; negative or non-finite entries count as zero.
    pub fn new(values: &[f32]) -> Self {
        let mut values: Vec<f32> = values
            .iter()
            .map(|&x| if x.is_finite() && x > 0.0 { x } else { 0.0 })
            .collect();
        if values.is_empty() {
            values.push(0.0);
        }
        let n = values.len();
        let mut cdf = Vec::with_capacity(n + 1);
        cdf.push(0.0);
        let mut sum = 0.0f64;
        for &x in &values {
            sum += x as f64 / n as f64;
            cdf.push(sum);
        }
        let integral = sum;
        if integral > 0.0 {
            for c in &mut cdf {
                *c /= integral;
            }
        } else {
            values.iter_mut().for_each(|x| *x = 1.0);
            for (i, c) in cdf.iter_mut().enumerate() {
                *c = i as f64 / n as f64;
            }
        }
        *cdf.last_mut().expect("cdf has n + 1 entries") = 1.0;
        Self {
            values,
            cdf,
            integral,
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Always false: an empty input becomes one uniform cell.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The normalised CDF at the cell edges: `len() + 1` values from 0 to 1 (for shaders that
    /// sample the same distribution).
    pub fn cdf(&self) -> &[f64] {
        &self.cdf
    }

    /// `∫₀¹ values(x) dx` of the input (zero for an all-zero input).
    pub fn integral(&self) -> f64 {
        self.integral
    }

    /// The density of cell `i` relative to `[0, 1)`.
    fn cell_pdf(&self, i: usize) -> f32 {
        let n = self.values.len();
        ((self.cdf[i + 1] - self.cdf[i]) * n as f64) as f32
    }

    /// The cell that contains `x` (clamped to the interval).
    pub fn cell_of(&self, x: f32) -> usize {
        let n = self.values.len();
        ((x.max(0.0) * n as f32) as usize).min(n - 1)
    }

    /// The density at `x ∈ [0, 1)`.
    pub fn pdf(&self, x: f32) -> f32 {
        self.cell_pdf(self.cell_of(x))
    }

    /// `(x, pdf(x), cell)` for a uniform `u ∈ [0, 1]`. `x` lies in `[0, 1)` and the cell with
    /// zero mass is never returned.
    pub fn sample(&self, u: f32) -> (f32, f32, usize) {
        let n = self.values.len();
        let u = (u.clamp(0.0, 1.0) as f64).min(1.0 - f64::EPSILON);
        // The last i with cdf[i] <= u, among cells of positive mass.
        let mut i = self.cdf.partition_point(|&c| c <= u).saturating_sub(1);
        i = i.min(n - 1);
        while i + 1 < n && self.cdf[i + 1] <= self.cdf[i] {
            i += 1;
        }
        let width = self.cdf[i + 1] - self.cdf[i];
        let t = if width > 0.0 {
            ((u - self.cdf[i]) / width).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let x = ((i as f64 + t) / n as f64) as f32;
        // Rounding must not move x into a neighbouring cell, or pdf(x) would disagree.
        let x = x.clamp(
            i as f32 / n as f32,
            f32::from_bits(((i + 1) as f32 / n as f32).to_bits() - 1),
        );
        let i = self.cell_of(x);
        (x, self.cell_pdf(i), i)
    }
}

/// A piecewise-constant density on `[0, 1)²` proportional to a `width × height` grid of
/// non-negative values in row-major order (row `y` holds cells `y·width .. (y+1)·width`); `x`
/// varies along a row.
#[derive(Clone, Debug, PartialEq)]
pub struct Distribution2D {
    width: usize,
    height: usize,
    rows: Vec<Distribution1D>,
    marginal: Distribution1D,
}

impl Distribution2D {
    /// The distribution proportional to `values` (`width · height` of them). Panics if the
    /// length is not `width · height` or either size is zero (a programming error).
    pub fn new(values: &[f32], width: usize, height: usize) -> Self {
        assert!(
            width > 0 && height > 0,
            "distribution grid must not be empty"
        );
        assert_eq!(values.len(), width * height, "grid size mismatch");
        let rows: Vec<Distribution1D> = values.chunks(width).map(Distribution1D::new).collect();
        let row_mass: Vec<f32> = rows.iter().map(|r| r.integral() as f32).collect();
        let marginal = Distribution1D::new(&row_mass);
        Self {
            width,
            height,
            rows,
            marginal,
        }
    }

    /// `(width, height)` of the grid.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// The distribution of the row coordinate `y`.
    pub fn marginal(&self) -> &Distribution1D {
        &self.marginal
    }

    /// The distribution of `x` within each row, row `y` at index `y`.
    pub fn rows(&self) -> &[Distribution1D] {
        &self.rows
    }

    /// `∫∫ values` over the unit square.
    pub fn integral(&self) -> f64 {
        self.marginal.integral()
    }

    /// The density at `p ∈ [0, 1)²` relative to the unit square.
    pub fn pdf(&self, p: Vec2) -> f32 {
        let y = self.marginal.cell_of(p.y);
        self.marginal.pdf(p.y) * self.rows[y].pdf(p.x)
    }

    /// A point of `[0, 1)²` and its density for uniform `u ∈ [0, 1]²` (`u[1]` picks the row).
    pub fn sample(&self, u: [f32; 2]) -> (Vec2, f32) {
        let (y, pdf_y, row) = self.marginal.sample(u[1]);
        let (x, pdf_x, _) = self.rows[row].sample(u[0]);
        (Vec2::new(x, y), pdf_y * pdf_x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_dimensional_sampling_follows_the_values_and_agrees_with_pdf() {
        let d = Distribution1D::new(&[1.0, 0.0, 3.0, 0.0]);
        assert!((d.integral() - 1.0).abs() < 1e-12);
        let mut counts = [0usize; 4];
        let n = 40_000;
        for k in 0..n {
            let u = (k as f32 + 0.5) / n as f32;
            let (x, pdf, cell) = d.sample(u);
            assert!((0.0..1.0).contains(&x));
            assert_eq!(pdf, d.pdf(x));
            counts[cell] += 1;
        }
        assert_eq!(counts[1] + counts[3], 0, "zero cells are never drawn");
        assert!(
            (counts[2] as f64 / counts[0] as f64 - 3.0).abs() < 0.01,
            "{counts:?}"
        );
        assert_eq!(d.pdf(0.6), 3.0);
    }

    #[test]
    fn degenerate_input_becomes_uniform() {
        for values in [&[][..], &[0.0, 0.0][..], &[f32::NAN, -1.0][..]] {
            let d = Distribution1D::new(values);
            let (x, pdf, _) = d.sample(0.3);
            assert!((0.0..1.0).contains(&x) && pdf == 1.0, "{values:?}");
        }
    }

    #[test]
    fn ends_of_the_unit_interval_stay_inside() {
        let d = Distribution1D::new(&[0.0, 2.0, 5.0, 0.0]);
        for u in [0.0, 1.0, f32::from_bits(1.0f32.to_bits() - 1)] {
            let (x, pdf, _) = d.sample(u);
            assert!((0.25..0.75).contains(&x), "{u} -> {x}");
            assert_eq!(pdf, d.pdf(x));
        }
    }

    #[test]
    fn two_dimensional_density_integrates_to_one_and_matches_samples() {
        let (w, h) = (5, 3);
        let values: Vec<f32> = (0..w * h).map(|i| (i % 4) as f32).collect();
        let d = Distribution2D::new(&values, w, h);
        let mut total = 0.0f64;
        for y in 0..h {
            for x in 0..w {
                let p = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
                total += d.pdf(p) as f64 / (w * h) as f64;
                let expected = values[y * w + x] as f64 / (d.integral() * (w * h) as f64);
                assert!((d.pdf(p) as f64 / (w * h) as f64 - expected).abs() < 1e-6);
            }
        }
        assert!((total - 1.0).abs() < 1e-6, "{total}");
        for k in 0..1000 {
            let u = [(k as f32 * 0.618_034).fract(), (k as f32 + 0.5) / 1000.0];
            let (p, pdf) = d.sample(u);
            assert_eq!(pdf, d.pdf(p));
            assert!(pdf > 0.0);
        }
    }
}
