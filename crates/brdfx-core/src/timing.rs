//! A small timing harness: medians of repeated runs, for `brdfx bench` and the paper's cost
//! table. Criterion benches cover the same kernels with full statistics.

use std::time::Instant;

/// Runs `work` `warmup` times, then `repeats` times timing each run, and returns the median
/// seconds of one run.
pub fn median_seconds(warmup: usize, repeats: usize, mut work: impl FnMut()) -> f64 {
    for _ in 0..warmup {
        work();
    }
    let mut times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let start = Instant::now();
            work();
            start.elapsed().as_secs_f64()
        })
        .collect();
    median(&mut times)
}

/// The median of a non-empty slice (sorts it); NaN for an empty one.
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(|a, b| a.total_cmp(b));
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        0.5 * (values[mid - 1] + values[mid])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 2.0, 3.0]), 2.5);
        assert!(median(&mut []).is_nan());
    }
}
