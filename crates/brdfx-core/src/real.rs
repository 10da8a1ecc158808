//! A minimal floating-point abstraction so that the lobes run in `f32` for shading and in
//! `f64` for the paper's error analysis, from one definition.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The operations the lobe formulas need, implemented for `f32` and `f64`.
pub trait Real:
    Copy
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    const ZERO: Self;
    const ONE: Self;
    fn from_f64(x: f64) -> Self;
    fn to_f64(self) -> f64;
    fn max(self, other: Self) -> Self;
    fn min(self, other: Self) -> Self;
    fn powf(self, e: Self) -> Self;
    fn exp(self) -> Self;
    fn acos(self) -> Self;
    fn cos(self) -> Self;
    fn sqrt(self) -> Self;
    /// The smallest `t` whose `2^squarings`-th power is a normal number (`≥ MIN_POSITIVE`),
    /// rounded up by 1e-4 relative so that repeated squaring's rounding cannot cross it; for
    /// `squarings ≤ 6`, beyond which it is 0.
    fn normal_power_floor(squarings: u32) -> Self;
}

macro_rules! impl_real {
    ($t:ty, $floors:expr) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline(always)]
            fn powf(self, e: Self) -> Self {
                <$t>::powf(self, e)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                <$t>::exp(self)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                <$t>::acos(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                <$t>::cos(self)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn normal_power_floor(squarings: u32) -> Self {
                const FLOORS: [$t; 7] = $floors;
                if squarings < 7 {
                    FLOORS[squarings as usize] * 1.0001
                } else {
                    0.0
                }
            }
        }
    };
}

// MIN_POSITIVE^(1/2^s) for s = 0 … 6, computed independently in double precision (Python).
impl_real!(
    f32,
    [
        1.175_494_4e-38,
        1.084_202_2e-19,
        3.292_722_5e-10,
        1.814_586e-5,
        4.259_796e-3,
        6.526_711e-2,
        0.255_474_28,
    ]
);
impl_real!(
    f64,
    [
        2.225_073_858_507_201_4e-308,
        1.491_668_146_240_041_3e-154,
        1.221_338_669_755_462e-77,
        3.494_765_614_108_422_4e-39,
        5.911_654_264_339_57e-20,
        2.431_389_369_134_357_6e-10,
        1.559_291_303_488_337e-5,
    ]
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powers_at_the_floor_are_normal_and_below_it_subnormal() {
        for s in 1..=6u32 {
            let floor = f32::normal_power_floor(s);
            let power = |mut t: f32| {
                for _ in 0..s {
                    t *= t;
                }
                t
            };
            assert!(power(floor).is_normal(), "s={s}");
            assert!(!power(floor * 0.99).is_normal(), "s={s}");
            let floor64 = f64::normal_power_floor(s);
            let mut t = floor64;
            for _ in 0..s {
                t *= t;
            }
            assert!(t.is_normal(), "f64 s={s}");
        }
    }
}
