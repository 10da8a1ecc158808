//! Pearson's χ² goodness-of-fit test of a direction sampler against its claimed density, as
//! Mitsuba 3's `chi2.py` does it (W. Jakob et al., `mitsuba/python/chi2.py`, `ChiSquareTest`):
//!
//! 1. draw `N` samples and histogram them on a grid over the hemisphere, cells uniform in
//!    `(cos θ, φ)` (equal solid angle);
//! 2. integrate the density over every cell numerically and multiply by `N` for the expected
//!    counts: adaptive cubature in `(θ, φ)`, a `q × q` midpoint rule on a rectangle compared with
//!    the same rule on its four quarters, quarters refined until the two agree (to
//!    [`QUADRATURE_TOLERANCE`] relative, or an absolute `0.05/N`, a twentieth of a sample, at most
//!    [`QUADRATURE_DEPTH`] levels), which resolves narrow lobes and the steps of tabulated
//!    densities;
//! 3. sort the cells by expected count and pool those under [`MIN_EXPECTED`] until each pool
//!    expects at least that many; a sample in a cell whose expected count is zero fails outright;
//! 4. the statistic `Σ (observed − expected)²/expected` over cells and pools has
//!    `terms − 1` degrees of freedom; its p-value is the regularised upper incomplete gamma
//!    function `Q(dof/2, χ²/2)` ([`regularized_gamma_q`], Numerical Recipes' series and
//!    continued fraction);
//! 5. the hypothesis "the samples follow the density" is rejected when the p-value is below a
//!    significance level corrected for the number of tests run (Šidák: [`sidak_significance`]).
//!
//! Samples the sampler refuses (`None`) are not counted; the density must then integrate to the
//! probability of a sample, which the test checks along with the shape.

use super::random::uniform_pair;
use crate::model::Brdf;
use glam::Vec3;
use std::f64::consts::PI;

/// Cells expecting fewer samples than this are pooled (Mitsuba 3 and textbooks use 5).
pub const MIN_EXPECTED: f64 = 5.0;

/// Relative agreement at which the adaptive cubature stops refining a rectangle.
pub const QUADRATURE_TOLERANCE: f64 = 1e-3;

/// The most times the adaptive cubature halves a cell's sides.
pub const QUADRATURE_DEPTH: u32 = 6;

/// Grid, sample count, quadrature and seed of one test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Chi2Config {
    /// Cells in `cos θ ∈ [0, 1]`.
    pub theta_cells: usize,
    /// Cells in `φ ∈ [−π, π)`.
    pub phi_cells: usize,
    pub samples: u32,
    /// Midpoint-rule points per rectangle along each axis in the adaptive cubature.
    pub quadrature: usize,
    /// The most times the cubature halves a cell's sides (0: the plain `q × q` midpoint rule,
    /// better for piecewise-constant densities such as tabulated samplers', whose many steps
    /// make refinement expensive).
    pub depth: u32,
    pub seed: u32,
}

impl Chi2Config {
    /// 10 × 20 cells, 100 000 samples, 6 × 6 cubature points per rectangle.
    pub const DEFAULT: Self = Self {
        theta_cells: 10,
        phi_cells: 20,
        samples: 100_000,
        quadrature: 6,
        depth: QUADRATURE_DEPTH,
        seed: 1,
    };

    /// For piecewise-constant (tabulated) densities: a plain 48 × 48 midpoint rule per cell
    /// (32 × 32 was too coarse for Beard-Maxwell's table at θv = 85°, whose steps are steep).
    pub const TABULATED: Self = Self {
        quadrature: 48,
        depth: 0,
        ..Self::DEFAULT
    };
}

/// What one test found.
#[derive(Clone, Debug, PartialEq)]
pub struct Chi2Outcome {
    pub statistic: f64,
    pub degrees_of_freedom: usize,
    pub p_value: f64,
    /// Samples that landed in cells of zero expected count (any is a failure).
    pub samples_in_empty_cells: u64,
    /// Fraction of draws that returned a direction.
    pub sampled_fraction: f64,
    /// The density's integral over the hemisphere by the quadrature.
    pub integrated_pdf: f64,
}

impl Chi2Outcome {
    /// Whether the hypothesis survives at `significance` (already corrected for the number of
    /// tests, see [`sidak_significance`]).
    pub fn passes(&self, significance: f64) -> bool {
        self.samples_in_empty_cells == 0 && self.p_value >= significance
    }

    /// [`Self::passes`], and the density's integral equal to the fraction of draws that
    /// returned a direction (within 5 binomial standard errors of `samples` draws plus the
    /// quadrature's `quadrature_error`) and not above 1 by more than `quadrature_error`.
    pub fn accepts(&self, significance: f64, samples: u32, quadrature_error: f64) -> bool {
        let f = self.sampled_fraction;
        let mass_tolerance = 5.0 * (f * (1.0 - f) / f64::from(samples)).sqrt() + quadrature_error;
        self.passes(significance)
            && (self.integrated_pdf - f).abs() <= mass_tolerance
            && self.integrated_pdf <= 1.0 + quadrature_error
    }
}

/// The per-test significance that keeps the chance of any false rejection among `tests`
/// independent tests at `alpha`: `1 − (1 − α)^(1/tests)` (Šidák 1967).
pub fn sidak_significance(alpha: f64, tests: usize) -> f64 {
    1.0 - (1.0 - alpha).powf(1.0 / tests.max(1) as f64)
}

fn cell_of(l: Vec3, cfg: &Chi2Config) -> Option<usize> {
    if !l.is_finite() || l.z <= 0.0 {
        return None;
    }
    let z = f64::from(l.z.min(1.0));
    let i = ((z * cfg.theta_cells as f64) as usize).min(cfg.theta_cells - 1);
    let phi = f64::from(l.y).atan2(f64::from(l.x));
    let j = (((phi + PI) / (2.0 * PI) * cfg.phi_cells as f64) as usize).min(cfg.phi_cells - 1);
    Some(i * cfg.phi_cells + j)
}

/// A rectangle `[θ0, θ1] × [φ0, φ1]` of the hemisphere.
#[derive(Clone, Copy)]
struct Rect {
    theta: (f64, f64),
    phi: (f64, f64),
}

impl Rect {
    /// `∫ pdf sin θ dθ dφ` by the `q × q` midpoint rule.
    fn midpoint(&self, q: usize, pdf: &impl Fn(Vec3) -> f32) -> f64 {
        let dt = (self.theta.1 - self.theta.0) / q as f64;
        let dp = (self.phi.1 - self.phi.0) / q as f64;
        let mut sum = 0.0;
        for a in 0..q {
            let (st, ct) = (self.theta.0 + (a as f64 + 0.5) * dt).sin_cos();
            for b in 0..q {
                let phi = self.phi.0 + (b as f64 + 0.5) * dp;
                let l = Vec3::new((st * phi.cos()) as f32, (st * phi.sin()) as f32, ct as f32);
                let p = f64::from(pdf(l));
                if p.is_finite() {
                    sum += p * st;
                }
            }
        }
        sum * dt * dp
    }

    fn quarters(&self) -> [Rect; 4] {
        let tm = 0.5 * (self.theta.0 + self.theta.1);
        let pm = 0.5 * (self.phi.0 + self.phi.1);
        let (t, p) = (self.theta, self.phi);
        [
            Rect {
                theta: (t.0, tm),
                phi: (p.0, pm),
            },
            Rect {
                theta: (t.0, tm),
                phi: (pm, p.1),
            },
            Rect {
                theta: (tm, t.1),
                phi: (p.0, pm),
            },
            Rect {
                theta: (tm, t.1),
                phi: (pm, p.1),
            },
        ]
    }

    /// Adaptive cubature: this rectangle's estimate `coarse` against its quarters'.
    fn adaptive(
        &self,
        coarse: f64,
        q: usize,
        absolute: f64,
        depth: u32,
        pdf: &impl Fn(Vec3) -> f32,
    ) -> f64 {
        let quarters = self.quarters();
        let parts = quarters.map(|r| r.midpoint(q, pdf));
        let fine: f64 = parts.iter().sum();
        if depth == 0 || (fine - coarse).abs() <= (QUADRATURE_TOLERANCE * fine.abs()).max(absolute)
        {
            return fine;
        }
        quarters
            .iter()
            .zip(parts)
            .map(|(r, part)| r.adaptive(part, q, absolute / 4.0, depth - 1, pdf))
            .sum()
    }
}

/// `∫ pdf` over every cell (row-major, `cos θ` rows) by adaptive cubature in `(θ, φ)`.
fn integrate_cells(cfg: &Chi2Config, pdf: &impl Fn(Vec3) -> f32) -> Vec<f64> {
    let q = cfg.quadrature.max(1);
    let absolute = 0.05 / f64::from(cfg.samples.max(1));
    let mut cells = Vec::with_capacity(cfg.theta_cells * cfg.phi_cells);
    for i in 0..cfg.theta_cells {
        // cos θ from (i+1)/T down to i/T: θ from acos((i+1)/T) to acos(i/T).
        let t0 = ((i + 1) as f64 / cfg.theta_cells as f64).min(1.0).acos();
        let t1 = (i as f64 / cfg.theta_cells as f64).acos();
        for j in 0..cfg.phi_cells {
            let p0 = -PI + 2.0 * PI * j as f64 / cfg.phi_cells as f64;
            let p1 = -PI + 2.0 * PI * (j + 1) as f64 / cfg.phi_cells as f64;
            let cell = Rect {
                theta: (t0, t1),
                phi: (p0, p1),
            };
            let coarse = cell.midpoint(q, pdf);
            cells.push(if cfg.depth == 0 {
                coarse
            } else {
                cell.adaptive(coarse, q, absolute, cfg.depth, pdf)
            });
        }
    }
    cells
}

/// Runs the test of `sample` (uniform pair → direction, or `None`) against `pdf` (sr⁻¹).
pub fn chi2_test(
    cfg: &Chi2Config,
    mut sample: impl FnMut([f32; 2]) -> Option<Vec3>,
    pdf: impl Fn(Vec3) -> f32,
) -> Chi2Outcome {
    let mut observed = vec![0u64; cfg.theta_cells * cfg.phi_cells];
    let mut drawn = 0u64;
    for k in 0..cfg.samples {
        if let Some(cell) = sample(uniform_pair(cfg.seed, 0, k, 0)).and_then(|l| cell_of(l, cfg)) {
            observed[cell] += 1;
            drawn += 1;
        }
    }
    let integrals = integrate_cells(cfg, &pdf);
    let n = f64::from(cfg.samples);
    let mut cells: Vec<(f64, u64)> = integrals.iter().map(|p| p * n).zip(observed).collect();
    cells.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut samples_in_empty_cells = 0;
    let (mut statistic, mut terms) = (0.0, 0usize);
    let (mut pool_expected, mut pool_observed) = (0.0, 0u64);
    for &(expected, obs) in &cells {
        if expected <= 1e-9 * n {
            samples_in_empty_cells += obs;
            continue;
        }
        if expected < MIN_EXPECTED {
            pool_expected += expected;
            pool_observed += obs;
            if pool_expected >= MIN_EXPECTED {
                statistic += (pool_observed as f64 - pool_expected).powi(2) / pool_expected;
                terms += 1;
                pool_expected = 0.0;
                pool_observed = 0;
            }
            continue;
        }
        statistic += (obs as f64 - expected).powi(2) / expected;
        terms += 1;
    }
    if pool_expected > 0.0 {
        statistic += (pool_observed as f64 - pool_expected).powi(2) / pool_expected;
        terms += 1;
    }
    let dof = terms.saturating_sub(1).max(1);
    Chi2Outcome {
        statistic,
        degrees_of_freedom: dof,
        p_value: chi2_survival(statistic, dof),
        samples_in_empty_cells,
        sampled_fraction: drawn as f64 / n,
        integrated_pdf: integrals.iter().sum(),
    }
}

/// The test of a model's [`Brdf::sample`] against its [`Brdf::pdf`] for the view `v`.
pub fn chi2_test_brdf(cfg: &Chi2Config, model: &dyn Brdf, v: Vec3) -> Chi2Outcome {
    chi2_test(
        cfg,
        |u| model.sample(v, u).map(|s| s.l),
        |l| model.pdf(v, l),
    )
}

/// The same test of the model's [`Brdf::sample_columns`]: every draw of the test made in one
/// call over columns (the same uniform pairs, in the same order, as [`chi2_test_brdf`]).
pub fn chi2_test_brdf_columns(cfg: &Chi2Config, model: &dyn Brdf, v: Vec3) -> Chi2Outcome {
    use super::columns::{DrawColumns, SampleColumns};
    let draws: Vec<(Vec3, [f32; 2])> = (0..cfg.samples)
        .map(|k| (v, uniform_pair(cfg.seed, 0, k, 0)))
        .collect();
    let mut samples = SampleColumns::zeros(draws.len());
    model.sample_columns(&DrawColumns::from_draws(&draws), &mut samples);
    let mut next = 0;
    chi2_test(
        cfg,
        |_| {
            next += 1;
            samples.get(next - 1).map(|s| s.l)
        },
        |l| model.pdf(v, l),
    )
}

/// `P(X ≥ statistic)` for `X ~ χ²(dof)`: `Q(dof/2, statistic/2)`.
pub fn chi2_survival(statistic: f64, dof: usize) -> f64 {
    regularized_gamma_q(0.5 * dof as f64, 0.5 * statistic.max(0.0))
}

/// `ln Γ(a)` for `a > 0` (Lanczos, g = 7, 9 terms, as in Numerical Recipes 3rd ed. §6.1).
fn ln_gamma(a: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if a < 0.5 {
        return (PI / (PI * a).sin()).ln() - ln_gamma(1.0 - a);
    }
    let x = a - 1.0;
    let t = x + 7.5;
    let series: f64 = G[0]
        + G[1..]
            .iter()
            .enumerate()
            .map(|(i, g)| g / (x + i as f64 + 1.0))
            .sum::<f64>();
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + series.ln()
}

/// The regularised upper incomplete gamma function `Q(a, x) = Γ(a, x)/Γ(a)`, `a > 0`, `x ≥ 0`:
/// the series for `P` when `x < a + 1`, otherwise Lentz's continued fraction for `Q`
/// (Numerical Recipes 3rd ed. §6.2, `gser`/`gcf`).
pub fn regularized_gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let prefactor = (-x + a * x.ln() - ln_gamma(a)).exp();
    if x < a + 1.0 {
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-16 {
                break;
            }
        }
        (1.0 - sum * prefactor).clamp(0.0, 1.0)
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (prefactor * h).clamp(0.0, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::{cosine_hemisphere, cosine_hemisphere_pdf, uniform_hemisphere};

    #[test]
    fn incomplete_gamma_matches_scipy() {
        // Golden values from SciPy 1.x, computed independently:
        //   from scipy.special import gammaincc; from scipy.stats import chi2
        //   [gammaincc(a, x) for a, x in [(0.5,0.1),(1,1),(3,2.5),(10,12),(99.5,120),(0.5,30)]]
        //   chi2.sf(250, 199), chi2.sf(10, 3)
        let golden = [
            (0.5, 0.1, 0.654_720_846_018_576_8),
            (1.0, 1.0, 0.367_879_441_171_442_45),
            (3.0, 2.5, 0.543_813_115_883_329_7),
            (10.0, 12.0, 0.242_392_161_670_512_45),
            (99.5, 120.0, 0.024_895_856_450_504_877),
            (0.5, 30.0, 9.485_737_571_073_857e-15),
        ];
        for (a, x, want) in golden {
            let got = regularized_gamma_q(a, x);
            assert!(
                (got - want).abs() <= 1e-10 * want.max(1e-4),
                "Q({a}, {x}) = {got}, want {want}"
            );
        }
        assert!((chi2_survival(250.0, 199) - 0.008_230_113_044_724_758).abs() < 1e-10);
        assert!((chi2_survival(10.0, 3) - 0.018_566_135_463_043_25).abs() < 1e-10);
    }

    #[test]
    fn sidak_correction() {
        assert!((sidak_significance(0.01, 1) - 0.01).abs() < 1e-15);
        // 1 − 0.99^(1/100), independently in Python: 1.0049830824165884e-4.
        assert!((sidak_significance(0.01, 100) - 1.004_983_082_416_588_4e-4).abs() < 1e-12);
    }

    #[test]
    fn a_correct_sampler_passes_and_a_wrong_density_fails() {
        let cfg = Chi2Config::DEFAULT;
        let right = chi2_test(
            &cfg,
            |u| Some(cosine_hemisphere(u)),
            |l| cosine_hemisphere_pdf(l.z),
        );
        assert!(right.passes(0.01), "{right:?}");
        assert!((right.integrated_pdf - 1.0).abs() < 1e-3, "{right:?}");
        let wrong = chi2_test(
            &cfg,
            |u| Some(uniform_hemisphere(u)),
            |l| cosine_hemisphere_pdf(l.z),
        );
        assert!(!wrong.passes(1e-6), "{wrong:?}");
    }
}
