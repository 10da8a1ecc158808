//! Linear radiance to 8-bit display values, for the lit views and the image slice:
//! `(2^exposure · x)^(1/gamma)` clamped to `[0, 1]`, times 255 and rounded ([`level`]; gamma
//! 2.2 is close to sRGB's curve), a non-finite value black.
//!
//! A lit view of a 1280×800 window shows some 700 000 pixels, three `powf` each, and the CPU
//! renderer hands it a new image every frame. So a [`DisplayEncoding`] computes, once per
//! exposure and gamma, the level at the start of each bucket of values that share a float's
//! exponent and top seven mantissa bits (16 257 buckets span `[0, 1]`) and the smallest value of
//! each level (the thresholds): encoding a number is then a table lookup and a comparison or
//! two, with exactly [`level`]'s result (both tables come from [`level`] itself, which rises
//! with the value).

use brdfx_render::Frame;

/// The display level of linear `x`: `((x · scale)^inverse_gamma)` clamped to `[0, 1]`, times
/// 255, plus ½, truncated; 0 for a non-finite `x` (the formula, in `f32`, that
/// [`DisplayEncoding`] tabulates).
pub fn level(x: f32, scale: f32, inverse_gamma: f32) -> u8 {
    let y = if x.is_finite() {
        (x * scale).max(0.0)
    } else {
        0.0
    };
    (y.powf(inverse_gamma).min(1.0) * 255.0 + 0.5) as u8
}

/// [`level`] for one exposure (stops) and display gamma, by table (see the module's
/// documentation).
pub struct DisplayEncoding {
    scale: f32,
    /// The level of the smallest value of each bucket (`y.to_bits() >> 16` for `y ∈ [0, 1]`).
    bucket_level: Vec<u8>,
    /// `thresholds[k]`: the smallest `y = x · scale` in `[0, 1]` of level `k` or more.
    thresholds: [f32; 256],
}

/// The number of buckets: those of the values from 0 to 1 inclusive.
const BUCKETS: usize = (0x3f80_0000 >> 16) + 1;

impl DisplayEncoding {
    /// The encoding of `2^exposure · x` with gamma `gamma` (at least 0.1).
    pub fn new(exposure: f32, gamma: f32) -> Self {
        let scale = exposure.exp2();
        let inverse_gamma = 1.0 / gamma.max(0.1);
        let level_of = |y: f32| level(y, 1.0, inverse_gamma);
        let thresholds = std::array::from_fn(|k| {
            if k == 0 {
                return 0.0;
            }
            // The smallest bit pattern in [0, 1] whose value has level ≥ k (positive floats
            // order as their bits do; 1 has level 255).
            let (mut low, mut high) = (0u32, 1.0f32.to_bits());
            while low < high {
                let mid = low + (high - low) / 2;
                if usize::from(level_of(f32::from_bits(mid))) >= k {
                    high = mid;
                } else {
                    low = mid + 1;
                }
            }
            f32::from_bits(low)
        });
        let bucket_level = (0..BUCKETS as u32)
            .map(|b| level_of(f32::from_bits(b << 16)))
            .collect();
        Self {
            scale,
            bucket_level,
            thresholds,
        }
    }

    /// [`level`] of `x` at this exposure and gamma.
    #[inline]
    pub fn encode(&self, x: f32) -> u8 {
        let y = if x.is_finite() { x * self.scale } else { 0.0 };
        if y >= 1.0 {
            return self.level_at_one();
        }
        if y.is_nan() || y <= 0.0 {
            // Zero, a negative value, NaN (an infinite scale times zero).
            return self.bucket_level[0];
        }
        let mut k = self.bucket_level[(y.to_bits() >> 16) as usize];
        while k < u8::MAX && y >= self.thresholds[usize::from(k) + 1] {
            k += 1;
        }
        k
    }

    fn level_at_one(&self) -> u8 {
        self.bucket_level[BUCKETS - 1]
    }

    /// `frame` as an sRGB-less 8-bit image (each channel encoded alone, opaque).
    pub fn image(&self, frame: &Frame) -> egui::ColorImage {
        let pixels = frame
            .pixels
            .iter()
            .map(|p| {
                egui::Color32::from_rgb(self.encode(p[0]), self.encode(p[1]), self.encode(p[2]))
            })
            .collect();
        egui::ColorImage::new([frame.width as usize, frame.height as usize], pixels)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Levels worked by hand: 0.5 at gamma 1 is 128 (127.5 + ½); 0.5 at gamma 2.2 is
    /// 0.5^(1/2.2) = 0.72974 → 186.58 → 186; 0.25 at exposure +1 and gamma 2 is 0.5^(1/2) =
    /// 0.70711 → 180.81 → 180; 0.001 at gamma 2.2 is 0.043288 → 11.54 → 11.
    #[test]
    fn levels_worked_by_hand() {
        let cases = [
            (0.5, 0.0, 1.0, 128),
            (0.5, 0.0, 2.2, 186),
            (0.25, 1.0, 2.0, 180),
            (0.001, 0.0, 2.2, 11),
            (3.0, 0.0, 2.2, 255),
            (-1.0, 0.0, 2.2, 0),
            (f32::NAN, 0.0, 2.2, 0),
            (f32::INFINITY, 0.0, 2.2, 0),
        ];
        for (x, exposure, gamma, want) in cases {
            let table = DisplayEncoding::new(exposure, gamma);
            assert_eq!(
                level(x, exposure.exp2(), 1.0 / gamma),
                want,
                "{x} {exposure} {gamma}"
            );
            assert_eq!(table.encode(x), want, "{x} {exposure} {gamma}");
        }
    }

    /// The table gives the formula's level for values across every bucket, at exposures and
    /// gammas across the controls' ranges (and the extreme gamma 0.1, twenty levels a bucket).
    #[test]
    fn the_table_is_the_formula() {
        for (exposure, gamma) in [(0.0, 2.2), (-6.0, 1.0), (3.5, 3.0), (0.0, 0.1), (1.0, 0.5)] {
            let table = DisplayEncoding::new(exposure, gamma);
            let (scale, inverse_gamma) = (f32::exp2(exposure), 1.0 / gamma);
            // Every 97th bit pattern of the positive floats up to 2^13: all buckets, many
            // values within each.
            for bits in (0..0x4600_0000u32).step_by(97) {
                let x = f32::from_bits(bits);
                assert_eq!(
                    table.encode(x),
                    level(x, scale, inverse_gamma),
                    "x = {x:e} at exposure {exposure}, gamma {gamma}"
                );
            }
            for x in [0.0, -0.0, -3.0, f32::MAX, f32::NAN, f32::NEG_INFINITY] {
                assert_eq!(table.encode(x), level(x, scale, inverse_gamma), "{x}");
            }
        }
    }
}
