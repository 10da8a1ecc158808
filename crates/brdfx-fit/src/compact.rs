//! The least-squares system LM is given, in `n + 1` rows instead of one row per residual.
//!
//! Levenberg–Marquardt uses the residuals `r` (m of them) and the Jacobian `J` (m × n) only
//! through `JᵀJ`, `Jᵀr` and `‖r‖`: its step solves `(JᵀJ + λD²) p = −Jᵀr`, its predicted and
//! actual reductions use `‖Jp‖`, `pᵀJᵀr` and `‖r‖`, and its scaling the column norms of `J`. Any
//! system with the same three quantities takes the same steps. Here the residual vector is
//! `r̃ = (‖r‖, 0, …, 0)` (n + 1 entries), and the Jacobian has `gᵀ/‖r‖` (with `g = Jᵀr`) as its
//! first row and below it `B` (n × n) with `BᵀB = JᵀJ − g gᵀ/‖r‖²`, which is positive
//! semidefinite by Cauchy–Schwarz (`(pᵀg)² = (Jp · r)² ≤ ‖Jp‖² ‖r‖²`); `B = Λ^½ Vᵀ` from its
//! eigendecomposition. Then `J̃ᵀJ̃ = JᵀJ`, `J̃ᵀr̃ = g` and `‖r̃‖ = ‖r‖`.
//!
//! The residual vector at a trial point does not depend on the Jacobian, so LM's order of calls
//! (residuals at a trial point, the Jacobian there only if the step is accepted) is kept. The
//! QR factorisation LM runs on every Jacobian then costs `O(n³)` instead of `O(m n²)`: with
//! m = 131 220 residuals on the default fitting grid it was, before, most of a fit's time.
//! `JᵀJ` and `Jᵀr` are accumulated in `f64`, chunk by chunk, without storing `J`.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// `(‖r‖, 0, …, 0)`, `n + 1` entries for `n` parameters.
pub fn residuals(norm: f64, n: usize) -> DVector<f64> {
    let mut out = DVector::zeros(n + 1);
    out[0] = norm;
    out
}

/// The `(n + 1) × n` Jacobian of the compact system for `JᵀJ` (`jtj`, symmetric), `Jᵀr`
/// (`jtr`) and `‖r‖` (`norm`).
pub fn jacobian(jtj: &DMatrix<f64>, jtr: &DVector<f64>, norm: f64) -> DMatrix<f64> {
    let n = jtr.len();
    let mut out = DMatrix::zeros(n + 1, n);
    let mut rest = jtj.clone();
    if norm > 0.0 {
        out.row_mut(0).copy_from(&(jtr / norm).transpose());
        rest -= jtr * jtr.transpose() / (norm * norm);
    }
    let eigen = SymmetricEigen::new(rest);
    for (k, &lambda) in eigen.eigenvalues.iter().enumerate() {
        let scale = lambda.max(0.0).sqrt();
        for j in 0..n {
            out[(k + 1, j)] = scale * eigen.eigenvectors[(j, k)];
        }
    }
    out
}

/// Adds the rows `rows` of a Jacobian (column-major, `rows.len() / n` rows each column) and
/// their residuals `r` to `jtj` (both triangles) and `jtr`.
pub fn accumulate(rows: &[f64], r: &[f64], jtj: &mut DMatrix<f64>, jtr: &mut DVector<f64>) {
    let n = jtr.len();
    let m = r.len();
    let column = |j: usize| &rows[j * m..(j + 1) * m];
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    for a in 0..n {
        for b in 0..=a {
            let d = dot(column(a), column(b));
            jtj[(a, b)] += d;
            if a != b {
                jtj[(b, a)] += d;
            }
        }
        jtr[a] += dot(column(a), r);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::sampling::random::uniform_pair;

    /// A dense m × n matrix and m-vector of numbers in (−1, 1).
    fn random(m: usize, n: usize, seed: u32) -> (DMatrix<f64>, DVector<f64>) {
        let u =
            |i: usize, j: usize| 2.0 * uniform_pair(seed, i as u32, j as u32, 0)[0] as f64 - 1.0;
        (
            DMatrix::from_fn(m, n, &u),
            DVector::from_fn(m, |i, _| u(i, n)),
        )
    }

    #[test]
    fn the_compact_system_has_the_normal_equations_of_the_full_one() {
        for (n, seed) in [(1, 1), (3, 2), (8, 3), (15, 4)] {
            let (j, r) = random(300, n, seed);
            // Accumulated in two chunks of rows, as a fit does.
            let (mut jtj, mut jtr) = (DMatrix::zeros(n, n), DVector::zeros(n));
            for rows in [0..120, 120..300] {
                let part = j.rows(rows.start, rows.len()).into_owned();
                accumulate(part.as_slice(), &r.as_slice()[rows], &mut jtj, &mut jtr);
            }
            let full_jtj = j.transpose() * &j;
            let full_jtr = j.transpose() * &r;
            assert!((&jtj - &full_jtj).norm() <= 1e-12 * full_jtj.norm());
            assert!((&jtr - &full_jtr).norm() <= 1e-12 * full_jtr.norm());

            let compact_j = jacobian(&jtj, &jtr, r.norm());
            let compact_r = residuals(r.norm(), n);
            assert_eq!(compact_j.shape(), (n + 1, n));
            let got_jtj = compact_j.transpose() * &compact_j;
            let got_jtr = compact_j.transpose() * &compact_r;
            assert!(
                (got_jtj - &full_jtj).norm() <= 1e-10 * full_jtj.norm(),
                "n = {n}"
            );
            assert!(
                (got_jtr - &full_jtr).norm() <= 1e-10 * full_jtr.norm(),
                "n = {n}"
            );
            assert_eq!(compact_r.norm(), r.norm());
        }
    }

    #[test]
    fn a_zero_residual_keeps_the_jacobians_normal_matrix() {
        let (j, _) = random(40, 3, 9);
        let jtj = j.transpose() * &j;
        let compact = jacobian(&jtj, &DVector::zeros(3), 0.0);
        assert!((compact.row(0).norm()) == 0.0);
        assert!((compact.transpose() * &compact - &jtj).norm() <= 1e-10 * jtj.norm());
    }
}
