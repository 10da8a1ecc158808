//! Deterministic `(L, V)` test and benchmark pairs that cover what a BRDF must survive:
//! ordinary hemisphere directions, near-mirror configurations (the highlight), grazing angles,
//! exactly the horizon, below the horizon, and degenerate (zero, non-unit) vectors.

use brdfx_core::glam::Vec3;

/// SplitMix64 (Steele, Lea & Flood 2014): tiny, deterministic, good enough for sampling.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }

    /// A unit direction with `cos θ` uniform in `[z_min, z_max]` and a uniform azimuth.
    pub fn direction(&mut self, z_min: f32, z_max: f32) -> Vec3 {
        let z = z_min + (z_max - z_min) * self.next_f32();
        let phi = std::f32::consts::TAU * self.next_f32();
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }
}

/// `count` pairs from `seed`: 40 % uniform over the upper hemisphere, 20 % near the mirror
/// direction, 15 % grazing (`cos θ < 10⁻²` for one of them), 20 % anywhere on the sphere
/// (about three quarters of those have a direction below the horizon), and 5 % special cases
/// (exactly on the horizon, zero vectors, unnormalised vectors, `L = V`).
pub fn random_pairs(count: usize, seed: u64) -> Vec<(Vec3, Vec3)> {
    let mut rng = SplitMix64::new(seed);
    (0..count)
        .map(|i| {
            let kind = rng.next_f32();
            if kind < 0.4 {
                (rng.direction(0.0, 1.0), rng.direction(0.0, 1.0))
            } else if kind < 0.6 {
                let l = rng.direction(0.0, 1.0);
                let mirror = Vec3::new(-l.x, -l.y, l.z);
                let jitter = rng.direction(-1.0, 1.0) * (0.2 * rng.next_f32().powi(3));
                (l, (mirror + jitter).normalize_or_zero())
            } else if kind < 0.75 {
                let grazing = rng.direction(0.0, 1e-2);
                let other = rng.direction(0.0, 1.0);
                if i % 2 == 0 {
                    (grazing, other)
                } else {
                    (other, grazing)
                }
            } else if kind < 0.95 {
                (rng.direction(-1.0, 1.0), rng.direction(-1.0, 1.0))
            } else {
                let l = rng.direction(0.0, 1.0);
                match i % 4 {
                    0 => (rng.direction(0.0, 0.0), l),
                    1 => (Vec3::ZERO, l),
                    2 => (l * 3.5, rng.direction(0.0, 1.0) * 0.25),
                    _ => (l, l),
                }
            }
        })
        .collect()
}
