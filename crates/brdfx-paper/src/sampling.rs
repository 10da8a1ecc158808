//! Grids and ranges shared by the metrics and the figures.

/// The paper's shininess range for Figs. 3 and 5: `n = 1 … 1000`.
pub const N_MIN: u32 = 1;
/// The upper end of every shininess range in the paper.
pub const N_MAX: u32 = 1000;
/// The lower end of the error figures' range (Figs. 6–8): `n = 4 … 1000`.
pub const ERROR_N_MIN: u32 = 4;

/// `count ≥ 2` evenly spaced values from `a` to `b`, both included.
pub fn linspace(a: f64, b: f64, count: usize) -> Vec<f64> {
    let count = count.max(2);
    let step = (b - a) / (count - 1) as f64;
    (0..count).map(|i| a + step * i as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linspace_includes_both_ends() {
        let v = linspace(0.0, 1.0, 5);
        assert_eq!(v, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }
}
