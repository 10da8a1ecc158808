//! Specular lobes as plain scalar functions of `c = N·H` (the cosine of the angle `γ` between
//! the normal and the half vector) and the shininess `n`.
//!
//! All lobes here are *unnormalised*, peak value 1 at `c = 1`, as the paper uses them; they carry
//! no cosine factor. Inputs outside `[0, 1]` for `c` are clamped, so any `c` gives a finite,
//! non-negative value; `n` must be positive (models validate it).
//!
//! The cosine-power family `f_a = max(0, 1 − (n/a)(1 − c))^a`, `a` a power of two, is R. F. Lyon's
//! "Phong Shading Reformulation for Hardware Renderer Simplification" (Apple TR #43, 1993) and the
//! paper's reference \[8\]. Writing `x = n (1 − c)`, `f_a = max(0, 1 − x/a)^a`: every member depends
//! on `c` and `n` only through `x`, and `f_B = c^n → e^{−x}` for large `n`.

use crate::join::JoinRule;
use crate::real::Real;

/// Blinn's lobe `f_B = c^n` (J. F. Blinn, "Models of light reflection for computer synthesized
/// pictures", SIGGRAPH 1977), evaluated with `powf`: the reference and the baseline cost.
#[inline]
pub fn blinn<T: Real>(c: T, n: T) -> T {
    c.max(T::ZERO).min(T::ONE).powf(n)
}

/// `x = n (1 − c)`, the variable every cosine-power lobe depends on.
#[inline(always)]
pub fn lobe_x<T: Real>(c: T, n: T) -> T {
    n * (T::ONE - c.min(T::ONE))
}

/// `max(0, 1 − x/a)^a` with `a = 2^SQUARINGS`, by repeated squaring (no `powf`).
///
/// A base whose power would be subnormal (below `MIN_POSITIVE`, about 1e-38 in `f32`) is
/// flushed to zero first: such values are invisible, and producing them costs a microcode
/// assist of about a hundred cycles on x86, which measurably slowed `f_16` near `lim(n)`.
#[inline(always)]
pub fn cosine_power_of_x<const SQUARINGS: u32, T: Real>(x: T) -> T {
    let a = T::from_f64(f64::from(1u32 << SQUARINGS));
    let t = T::ONE - x / a;
    let mut t = if t < T::normal_power_floor(SQUARINGS) {
        T::ZERO
    } else {
        t
    };
    let mut i = 0;
    while i < SQUARINGS {
        t = t * t;
        i += 1;
    }
    t
}

/// The cosine-power lobe `f_a(c) = max(0, (n/a)(c − 1) + 1)^a` with `a = 2^SQUARINGS`.
#[inline(always)]
pub fn cosine_power<const SQUARINGS: u32, T: Real>(c: T, n: T) -> T {
    cosine_power_of_x::<SQUARINGS, T>(lobe_x(c, n))
}

/// The members of the cosine-power family this crate offers, `a = 2 … 64`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum CosinePower {
    A2,
    A4,
    A8,
    A16,
    A32,
    A64,
}

impl CosinePower {
    pub const ALL: [CosinePower; 6] = [
        CosinePower::A2,
        CosinePower::A4,
        CosinePower::A8,
        CosinePower::A16,
        CosinePower::A32,
        CosinePower::A64,
    ];

    /// The member with exponent `a`, if `a` is one of 2, 4, …, 64.
    pub fn from_exponent(a: u32) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.exponent() == a)
    }

    /// Number of squarings, `log2 a`.
    pub fn squarings(self) -> u32 {
        self as u32 + 1
    }

    /// The exponent `a`.
    pub fn exponent(self) -> u32 {
        1 << self.squarings()
    }

    /// `f_a` as a function of `x = n(1 − c)`.
    #[inline(always)]
    pub fn eval_x<T: Real>(self, x: T) -> T {
        match self {
            CosinePower::A2 => cosine_power_of_x::<1, T>(x),
            CosinePower::A4 => cosine_power_of_x::<2, T>(x),
            CosinePower::A8 => cosine_power_of_x::<3, T>(x),
            CosinePower::A16 => cosine_power_of_x::<4, T>(x),
            CosinePower::A32 => cosine_power_of_x::<5, T>(x),
            CosinePower::A64 => cosine_power_of_x::<6, T>(x),
        }
    }

    /// [`Self::eval_x`] with the member as a value rather than a branch to a type: the same
    /// multiplications (each of the six possible squarings applied or not), so the same bits,
    /// and a loop over members that vary from element to element vectorises. `x/a` is taken
    /// as `x · (1/a)`, the same bits since `a` is a power of two (so `1/a` is exact and both
    /// round the one value `x 2⁻ᵏ`), and a multiplication where a loop with the member fixed
    /// takes the reciprocal once (the compiler, not knowing `a` a power of two, would divide).
    #[inline(always)]
    pub fn eval_x_by_value(self, x: f32) -> f32 {
        let squarings = self.squarings();
        let a = self.exponent() as f32;
        let t = 1.0 - x * a.recip();
        let mut t = if t < f32::normal_power_floor(squarings) {
            0.0
        } else {
            t
        };
        for k in 0..6 {
            let squared = t * t;
            t = if k < squarings { squared } else { t };
        }
        t
    }

    /// `f_a(c)` for shininess `n`.
    #[inline(always)]
    pub fn eval<T: Real>(self, c: T, n: T) -> T {
        self.eval_x(lobe_x(c, n))
    }
}

/// `f_4`: two squarings.
#[inline]
pub fn f4<T: Real>(c: T, n: T) -> T {
    cosine_power::<2, T>(c, n)
}

/// `f_16`: four squarings, the accurate member.
#[inline]
pub fn f16<T: Real>(c: T, n: T) -> T {
    cosine_power::<4, T>(c, n)
}

/// A lobe joined from two members of the cosine-power family: the `near` one in the highlight's
/// epicentre (`x ≤ x_merge`), the `far` one in the attenuation zone beyond, zero where the far
/// one reaches zero (`γ ≥ lim(n)`). With `near = 4`, `far = 16` this is the paper's `f_416`;
/// other pairs are the generalisation `f_ab` (e.g. `f_2,8`, `f_8,32`).
///
/// The join is held as `x_merge = n (1 − cos merge(n))`, computed once per `n`, so one
/// evaluation costs one comparison plus the chosen member.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoPieceLobe {
    pub near: CosinePower,
    pub far: CosinePower,
    pub n: f32,
    pub join: JoinRule,
    /// The join in the `x` variable: the near member applies for `x ≤ x_merge`.
    pub x_merge: f32,
}

impl TwoPieceLobe {
    /// The lobe for shininess `n > 0` with the join found by `join`.
    pub fn new(near: CosinePower, far: CosinePower, n: f32, join: JoinRule) -> Self {
        let merge = join.merge_angle(near, far, f64::from(n));
        let x_merge = f64::from(n) * (1.0 - merge.cos());
        Self {
            near,
            far,
            n,
            join,
            x_merge: x_merge as f32,
        }
    }

    /// The paper's `f_416` with the given join rule.
    pub fn f416(n: f32, join: JoinRule) -> Self {
        Self::new(CosinePower::A4, CosinePower::A16, n, join)
    }

    /// The join angle `merge(n)` in radians.
    pub fn merge_angle(&self) -> f32 {
        (1.0 - self.x_merge / self.n).clamp(-1.0, 1.0).acos()
    }

    /// Which piece serves `c`.
    #[inline]
    pub fn zone(&self, c: f32) -> LobeZone {
        let x = lobe_x(c, self.n);
        if x <= self.x_merge {
            LobeZone::Epicentre
        } else if self.far.eval_x(x) > 0.0 {
            LobeZone::Attenuation
        } else {
            LobeZone::Cut
        }
    }

    /// The lobe's value at `c = N·H`.
    #[inline]
    pub fn eval(&self, c: f32) -> f32 {
        let x = lobe_x(c, self.n);
        if x <= self.x_merge {
            self.near.eval_x(x)
        } else {
            self.far.eval_x(x)
        }
    }

    /// The lobe in `f64`, for error analysis.
    pub fn eval_f64(&self, c: f64) -> f64 {
        let x = lobe_x(c, f64::from(self.n));
        if x <= f64::from(self.x_merge) {
            self.near.eval_x(x)
        } else {
            self.far.eval_x(x)
        }
    }
}

/// The piece of a [`TwoPieceLobe`] that serves a given `c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LobeZone {
    /// `γ ≤ merge(n)`: the near (cheap) member, `f_4` for `f_416`.
    Epicentre,
    /// `merge(n) < γ < lim(n)`: the far member, `f_16` for `f_416`.
    Attenuation,
    /// `γ ≥ lim(n)`: zero.
    Cut,
}

/// C. Schlick's rational approximation of the power, `c / (n − n c + c)` ("A Fast Alternative to
/// Phong's Specular Model", Graphics Gems IV, 1994). Exact at `c = 0` and `c = 1`.
#[inline]
pub fn schlick<T: Real>(c: T, n: T) -> T {
    let c = c.max(T::ZERO).min(T::ONE);
    c / (n - n * c + c)
}

/// The Gaussian lobe `exp(−n γ² / 2)` with `γ = acos c`, which matches `c^n` near the peak since
/// `ln cos γ ≈ −γ²/2` (the paper's Gauss form, as read in `docs/paper.md` §2).
#[inline]
pub fn gauss<T: Real>(c: T, n: T) -> T {
    let gamma = c.max(-T::ONE).min(T::ONE).acos();
    (-(n * gamma * gamma) / T::from_f64(2.0)).exp()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn members_by_value_give_eval_x_bit_for_bit() {
        for p in CosinePower::ALL {
            for i in 0..=20_000 {
                let x = 70.0 * i as f32 / 20_000.0;
                assert_eq!(
                    p.eval_x_by_value(x).to_bits(),
                    p.eval_x(x).to_bits(),
                    "{p:?} x={x}"
                );
            }
        }
    }

    #[test]
    fn family_matches_powers_at_n_equal_to_a() {
        // f_a at n = a is exactly c^a: max(0, c)^a.
        for c in [0.0f64, 0.1, 0.5, 0.77, 0.99, 1.0] {
            assert!((f4(c, 4.0) - c.powi(4)).abs() < 1e-15);
            assert!((f16(c, 16.0) - c.powi(16)).abs() < 1e-15);
            for p in CosinePower::ALL {
                let a = f64::from(p.exponent());
                assert!((p.eval(c, a) - c.powi(p.exponent() as i32)).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn golden_values() {
        // Computed independently in Python (double precision): n = 120, c = cos(0.1).
        let c = 0.1f64.cos();
        let x = 120.0 * (1.0 - c);
        assert!((x - 0.599_500_166_636_901_5).abs() < 1e-12);
        assert!((f4(c, 120.0) - 0.522_313_277_859_981_4).abs() < 1e-12);
        assert!((f16(c, 120.0) - 0.542_796_876_119_631_8).abs() < 1e-12);
        assert!((blinn(c, 120.0) - 0.548_261_632_286_582_2).abs() < 1e-12);
        assert!((schlick(0.5f64, 10.0) - 0.5 / 5.5).abs() < 1e-15);
        assert!(
            (gauss(0.0f64, 2.0) - (-(std::f64::consts::FRAC_PI_2.powi(2))).exp()).abs() < 1e-15
        );
    }

    #[test]
    fn f416_is_zero_past_the_limit_and_positive_before() {
        for n in [16.0f32, 50.0, 120.0, 1000.0] {
            let lobe = TwoPieceLobe::f416(n, JoinRule::Exact);
            let cos_lim = (n - 16.0) / n;
            assert_eq!(lobe.eval(cos_lim), 0.0);
            assert_eq!(lobe.eval(cos_lim - 1e-3), 0.0);
            // Halfway to the limit in x: f_16 = (1/2)^16 > 0.
            assert!(lobe.eval(1.0 - 8.0 / n) > 0.0);
            assert_eq!(lobe.zone(cos_lim - 1e-3), LobeZone::Cut);
            assert_eq!(lobe.zone(1.0), LobeZone::Epicentre);
        }
    }

    /// The ends the random draws reach only by chance: the peak `c = 1` (γ = 0) and just
    /// below it, `c = 0` (γ = π/2) and just above it, `c` past ±1, and `n` at its extremes and
    /// at the join's piece boundaries.
    #[test]
    fn lobes_are_finite_and_bounded_at_the_edges() {
        let cs = [
            -2.0f32,
            -1.0,
            -1e-30,
            0.0,
            1e-30,
            1e-7,
            0.5,
            1.0 - 6e-8,
            1.0,
            1.0 + 1e-7,
            2.0,
        ];
        for n in [1.0f32, 1.0 + 1e-6, 8.0, 16.0, 30.0, 150.0, 1000.0, 10000.0] {
            for c in cs {
                for join in JoinRule::ALL {
                    let lobe = TwoPieceLobe::f416(n, join);
                    assert!(
                        lobe.x_merge.is_finite() && lobe.x_merge >= 0.0,
                        "{join:?} {n}"
                    );
                    let v = lobe.eval(c);
                    assert!(
                        v.is_finite() && (0.0..=1.0).contains(&v),
                        "{join:?} n {n} c {c}: {v}"
                    );
                }
                for v in [blinn(c, n), f4(c, n), f16(c, n), schlick(c, n), gauss(c, n)] {
                    assert!(
                        v.is_finite() && (0.0..=1.0).contains(&v),
                        "n {n} c {c}: {v}"
                    );
                }
            }
        }
    }

    proptest! {
        #[test]
        fn lobes_are_finite_and_bounded(c in -2.0f32..2.0, n in 1.0f32..10000.0) {
            for v in [blinn(c, n), f4(c, n), f16(c, n), schlick(c, n), gauss(c, n),
                      TwoPieceLobe::f416(n, JoinRule::Exact).eval(c),
                      TwoPieceLobe::f416(n, JoinRule::PaperChebyshev).eval(c),
                      TwoPieceLobe::f416(n, JoinRule::PowerOfTwo).eval(c)] {
                prop_assert!(v.is_finite() && (0.0..=1.0).contains(&v), "{v}");
            }
        }

        #[test]
        fn no_nan_for_any_shininess(n in 1.0f32..10000.0, gamma in 0.0f32..std::f32::consts::FRAC_PI_2) {
            for join in JoinRule::ALL {
                let lobe = TwoPieceLobe::f416(n, join);
                prop_assert!(lobe.x_merge.is_finite() && lobe.x_merge >= 0.0);
                prop_assert!(lobe.eval(gamma.cos()).is_finite());
            }
        }
    }
}
