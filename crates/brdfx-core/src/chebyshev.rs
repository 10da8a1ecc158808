//! Chebyshev approximation on an interval, as the paper uses it to approximate `merge(n)`
//! (its formula is that of Press et al., *Numerical Recipes*, §5.8, `chebft` / `chebpc` / `pcshft`).
//!
//! With `m` nodes on `[a, b]`:
//! `c_j = (2/m) Σ_{k=1..m} f(x_k) cos(π j (k − ½)/m)`, `x_k = cos(π(k − ½)/m)(b − a)/2 + (b + a)/2`,
//! and `f(x) ≈ Σ_{k=0..m−1} c_k T_k(y) − c_0/2` with `y = (x − (b + a)/2) / ((b − a)/2)`.
//! The result is a polynomial of degree `m − 1` that interpolates `f` at the Chebyshev nodes.

use std::f64::consts::PI;

/// A Chebyshev series fitted on `[a, b]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ChebyshevFit {
    pub a: f64,
    pub b: f64,
    /// `c_0 … c_{m−1}` in the Numerical Recipes convention (the sum subtracts `c_0/2`).
    pub coefficients: Vec<f64>,
}

impl ChebyshevFit {
    /// Fits `f` on `[a, b]` with `m ≥ 1` nodes. Panics if `m == 0` or the interval is empty,
    /// which are programming errors.
    pub fn fit(f: impl Fn(f64) -> f64, a: f64, b: f64, m: usize) -> Self {
        assert!(m >= 1 && b > a, "Chebyshev fit needs m ≥ 1 and a < b");
        let half = (b - a) / 2.0;
        let mid = (b + a) / 2.0;
        let samples: Vec<f64> = (1..=m)
            .map(|k| f((PI * (k as f64 - 0.5) / m as f64).cos() * half + mid))
            .collect();
        let coefficients = (0..m)
            .map(|j| {
                let sum: f64 = samples
                    .iter()
                    .enumerate()
                    .map(|(k, fk)| fk * (PI * j as f64 * (k as f64 + 0.5) / m as f64).cos())
                    .sum();
                2.0 / m as f64 * sum
            })
            .collect();
        Self { a, b, coefficients }
    }

    /// Evaluates the series at `x` (Clenshaw's recurrence).
    pub fn eval(&self, x: f64) -> f64 {
        let y = (x - (self.b + self.a) / 2.0) / ((self.b - self.a) / 2.0);
        let (mut d, mut dd) = (0.0, 0.0);
        for &c in self.coefficients.iter().skip(1).rev() {
            (d, dd) = (2.0 * y * d - dd + c, d);
        }
        y * d - dd + 0.5 * self.coefficients[0]
    }

    /// Ordinary polynomial coefficients in `x`, lowest degree first: `f(x) ≈ Σ p_i x^i`.
    pub fn to_polynomial(&self) -> Vec<f64> {
        let m = self.coefficients.len();
        // Power series in y: Σ c_k T_k(y) − c_0/2, with T_{k+1} = 2y T_k − T_{k−1}.
        let mut in_y = vec![0.0; m];
        let mut t_prev = vec![0.0; m];
        let mut t_curr = vec![0.0; m];
        t_curr[0] = 1.0;
        for (k, &c) in self.coefficients.iter().enumerate() {
            if k == 1 {
                t_prev = std::mem::replace(&mut t_curr, vec![0.0; m]);
                t_curr[1] = 1.0;
            } else if k > 1 {
                let mut next = vec![0.0; m];
                for i in 0..m {
                    if i > 0 {
                        next[i] += 2.0 * t_curr[i - 1];
                    }
                    next[i] -= t_prev[i];
                }
                t_prev = std::mem::replace(&mut t_curr, next);
            }
            for i in 0..m {
                in_y[i] += c * t_curr[i];
            }
        }
        in_y[0] -= 0.5 * self.coefficients[0];
        // Substitute y = α x + β and expand by Horner's scheme on polynomials.
        let alpha = 2.0 / (self.b - self.a);
        let beta = -(self.b + self.a) / (self.b - self.a);
        let mut in_x = vec![0.0; m];
        for &coefficient in in_y.iter().rev() {
            // in_x ← in_x · (α x + β) + coefficient
            let mut next = vec![0.0; m];
            for i in 0..m {
                next[i] += in_x[i] * beta;
                if i + 1 < m {
                    next[i + 1] += in_x[i] * alpha;
                }
            }
            next[0] += coefficient;
            in_x = next;
        }
        in_x
    }
}

/// Evaluates an ordinary polynomial, coefficients lowest degree first.
pub fn eval_polynomial(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_polynomial_of_lower_degree_exactly() {
        // A cubic is reproduced exactly by four nodes, in both forms.
        let cubic = |x: f64| 2.0 - 0.5 * x + 0.25 * x * x - 0.125 * x * x * x;
        let fit = ChebyshevFit::fit(cubic, 1.0, 8.0, 4);
        let poly = fit.to_polynomial();
        for (got, want) in poly.iter().zip([2.0, -0.5, 0.25, -0.125]) {
            assert!((got - want).abs() < 1e-12, "{poly:?}");
        }
        for x in [1.0, 2.5, 7.9] {
            assert!((fit.eval(x) - cubic(x)).abs() < 1e-12);
        }
    }

    #[test]
    fn interpolates_at_the_nodes() {
        // With m = 2 the fit is the line through f at the two Chebyshev nodes.
        let f = |x: f64| x.ln();
        let fit = ChebyshevFit::fit(f, 10.0, 30.0, 2);
        let node = |k: f64| (PI * (k - 0.5) / 2.0).cos() * 10.0 + 20.0;
        for k in [1.0, 2.0] {
            assert!((fit.eval(node(k)) - f(node(k))).abs() < 1e-12);
        }
        let p = fit.to_polynomial();
        assert!((eval_polynomial(&p, 17.0) - fit.eval(17.0)).abs() < 1e-12);
    }

    #[test]
    fn converges_for_a_smooth_function() {
        let fit = ChebyshevFit::fit(f64::exp, -1.0, 1.0, 12);
        for i in 0..=20 {
            let x = -1.0 + i as f64 / 10.0;
            assert!((fit.eval(x) - x.exp()).abs() < 1e-10);
        }
    }
}
