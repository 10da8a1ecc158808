//! A tabulated sampler for isotropic models without an analytic inverse: one piecewise-constant
//! 2D distribution ([`Distribution2D`]) over the hemisphere of `L` per view-angle bin, built once
//! per material from `f · cos θ_L`, in the manner of pbrt-v4's `PiecewiseConstant2D` for
//! environment maps and of measured-BRDF samplers (e.g. Matusik et al. 2003's tabulated
//! inversion).
//!
//! Table layout ([`TableResolution`]): `view_bins` bins uniform in `θ_V ∈ [0, π/2]`, each table
//! built for its bin's centre; in each table, `theta_cells × phi_cells` cells uniform in
//! `(θ_L, φ_L − φ_V) ∈ [0, π/2] × [0, 2π)` (so the table is the same for every view azimuth; the
//! model must be isotropic). A cell's value is the mean of `f cos θ sin θ` (the last factor the
//! Jacobian of `(θ, φ)`) at 2×2 points inside it, plus 1 % of the table's mean value so that no
//! cell where `f > 0` between the points has zero probability (the estimator stays unbiased).
//! The density per unit solid angle is `p_square/(π² sin θ_L)` with `p_square` the table's
//! density on the unit square, computed by the same table in `sample` and `pdf`.
//!
//! Build cost: `view_bins · theta_cells · phi_cells · 4` evaluations of `f` (262 144 with the
//! default 16 × 64 × 64), measured by `brdfx bench`.

use super::Distribution2D;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_PI_2, PI};

/// Bin and cell counts of a [`TabulatedSampler`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TableResolution {
    pub view_bins: usize,
    pub theta_cells: usize,
    pub phi_cells: usize,
}

impl TableResolution {
    /// 16 view bins of 64 × 64 cells.
    pub const DEFAULT: Self = Self {
        view_bins: 16,
        theta_cells: 64,
        phi_cells: 64,
    };
}

/// The tabulated sampler of an isotropic model (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct TabulatedSampler {
    resolution: TableResolution,
    tables: Vec<Distribution2D>,
}

fn rotate_z(v: Vec3, angle: f32) -> Vec3 {
    let (s, c) = angle.sin_cos();
    Vec3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// `(θ, φ)` of a unit direction, `φ ∈ [0, 2π)`.
fn angles(d: Vec3) -> (f32, f32) {
    let theta = (d.x * d.x + d.y * d.y).sqrt().atan2(d.z);
    let phi = d.y.atan2(d.x);
    (theta, if phi < 0.0 { phi + 2.0 * PI } else { phi })
}

impl TabulatedSampler {
    /// Tables of `value(L, V)`, a non-negative scalar such as the mean of `f(L, V)` over the
    /// colour channels (the cosine and Jacobian are applied here).
    pub fn build(resolution: TableResolution, value: impl Fn(Vec3, Vec3) -> f32) -> Self {
        let TableResolution {
            view_bins,
            theta_cells,
            phi_cells,
        } = resolution;
        let tables = (0..view_bins)
            .map(|k| {
                let theta_v = (k as f32 + 0.5) / view_bins as f32 * FRAC_PI_2;
                let v = Vec3::new(theta_v.sin(), 0.0, theta_v.cos());
                let mut cells = Vec::with_capacity(theta_cells * phi_cells);
                for i in 0..theta_cells {
                    for j in 0..phi_cells {
                        let mut sum = 0.0f32;
                        for (a, b) in [(0.25, 0.25), (0.25, 0.75), (0.75, 0.25), (0.75, 0.75)] {
                            let theta = (i as f32 + a) / theta_cells as f32 * FRAC_PI_2;
                            let phi = (j as f32 + b) / phi_cells as f32 * 2.0 * PI;
                            let (st, ct) = theta.sin_cos();
                            let l = Vec3::new(st * phi.cos(), st * phi.sin(), ct);
                            let x = value(l, v) * ct * st;
                            sum += if x.is_finite() && x > 0.0 { x } else { 0.0 };
                        }
                        cells.push(0.25 * sum);
                    }
                }
                let mean = cells.iter().sum::<f32>() / cells.len() as f32;
                let floor = if mean > 0.0 { 0.01 * mean } else { 1.0 };
                cells.iter_mut().for_each(|c| *c += floor);
                Distribution2D::new(&cells, phi_cells, theta_cells)
            })
            .collect();
        Self { resolution, tables }
    }

    /// The bin and cell counts.
    pub fn resolution(&self) -> TableResolution {
        self.resolution
    }

    /// One table per view bin, bin 0 first (`θ_V` from 0): each over `(φ_L − φ_V, θ_L)` on the
    /// unit square, `phi_cells` wide and `theta_cells` high.
    pub fn tables(&self) -> &[Distribution2D] {
        &self.tables
    }

    fn table(&self, v: Vec3) -> &Distribution2D {
        let (theta_v, _) = angles(v);
        let k = (theta_v / FRAC_PI_2 * self.tables.len() as f32) as usize;
        &self.tables[k.min(self.tables.len() - 1)]
    }

    /// A direction for unit `v` above the horizon and `u ∈ [0, 1]²`.
    pub fn sample(&self, v: Vec3, u: [f32; 2]) -> Option<Vec3> {
        let (p, _) = self.table(v).sample(u);
        let theta = p.y * FRAC_PI_2;
        let phi = p.x * 2.0 * PI;
        let (st, ct) = theta.sin_cos();
        let l = Vec3::new(st * phi.cos(), st * phi.sin(), ct);
        let (_, phi_v) = angles(v);
        Some(rotate_z(l, phi_v))
    }

    /// The density per unit solid angle of [`Self::sample`] at unit `l`.
    pub fn pdf(&self, v: Vec3, l: Vec3) -> f32 {
        let (_, phi_v) = angles(v);
        let (theta, phi) = angles(rotate_z(l, -phi_v));
        let sin = theta.sin();
        if l.z <= 0.0 || sin <= 0.0 {
            return 0.0;
        }
        let p = Vec2::new(phi / (2.0 * PI), theta / FRAC_PI_2);
        self.table(v).pdf(p) / (PI * PI * sin)
    }
}
