//! Counter-based random numbers: every number is a hash of `(seed, stream, index, dimension)`,
//! so a pixel's samples do not depend on which thread draws them or in which order, and a GPU
//! shader reproduces them bit for bit with 32-bit integer arithmetic. The hash is the PCG-based
//! one recommended by Jarzynski & Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020.

/// The PCG hash of one 32-bit word (Jarzynski & Olano 2020, `pcg`).
#[inline]
pub fn pcg_hash(input: u32) -> u32 {
    let state = input.wrapping_mul(747_796_405).wrapping_add(2_891_336_453);
    let word = ((state >> ((state >> 28) + 4)) ^ state).wrapping_mul(277_803_737);
    (word >> 22) ^ word
}

/// A uniform float in `[0, 1)` from the top 24 bits of `bits` (exactly representable).
#[inline]
pub fn unit_float(bits: u32) -> f32 {
    (bits >> 8) as f32 * (1.0 / 16_777_216.0)
}

/// The `dimension`-th pair of uniform numbers in `[0, 1)²` of sample `index` of `stream` (e.g. a
/// pixel) under `seed`. The same arguments always give the same pair.
#[inline]
pub fn uniform_pair(seed: u32, stream: u32, index: u32, dimension: u32) -> [f32; 2] {
    let key = pcg_hash(seed ^ pcg_hash(stream ^ pcg_hash(index ^ pcg_hash(dimension))));
    [unit_float(key), unit_float(pcg_hash(key))]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_matches_the_published_reference_values() {
        // Independently computed with Python:
        // s=(x*747796405+2891336453)%2**32; w=(((s>>((s>>28)+4))^s)*277803737)%2**32; (w>>22)^w
        assert_eq!(pcg_hash(0), 129_708_002);
        assert_eq!(pcg_hash(1), 2_831_084_092);
    }

    #[test]
    fn pairs_are_uniform_in_the_unit_square() {
        let n = 100_000u32;
        let mut mean = [0.0f64; 2];
        let mut quadrant = [0u32; 4];
        for i in 0..n {
            let u = uniform_pair(7, 3, i, 0);
            assert!(u.iter().all(|x| (0.0..1.0).contains(x)));
            mean[0] += u[0] as f64 / n as f64;
            mean[1] += u[1] as f64 / n as f64;
            quadrant[(u[0] >= 0.5) as usize + 2 * (u[1] >= 0.5) as usize] += 1;
        }
        assert!(
            (mean[0] - 0.5).abs() < 0.005 && (mean[1] - 0.5).abs() < 0.005,
            "{mean:?}"
        );
        for q in quadrant {
            assert!((q as f64 / n as f64 - 0.25).abs() < 0.005, "{quadrant:?}");
        }
        assert_ne!(uniform_pair(7, 3, 0, 0), uniform_pair(7, 3, 0, 1));
        assert_ne!(uniform_pair(7, 3, 0, 0), uniform_pair(8, 3, 0, 0));
    }
}
