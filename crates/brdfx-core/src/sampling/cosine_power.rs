//! Exact inverse-CDF sampling of the half-vector cosine `c = N·H` with density proportional to
//! a cosine-power lobe `f_a` or a two-piece lobe `f_ab` / `f_416` (brdfx's own derivation; no
//! published source).
//!
//! # Derivation
//! Every member depends on `c` only through `x = n(1 − c)`: `f_a = (1 − x/a)^a` for `x ≤ a`,
//! zero beyond. We sample `c ∈ [0, 1]` with density `p(c) ∝ lobe(c)` (no extra `c` factor), and
//! the half vector's azimuth uniformly, so the half vector's density per unit solid angle is
//! `p_h(H) = p(c)/(2π)` (since `dω_h = dc dφ`) and, by the reflection Jacobian, `L`'s is
//! `p_h/(4 |V·H|)`. With `dc = −dx/n`, sampling `c ∝ lobe(c)` on `[0, 1]` is sampling
//! `x ∝ lobe(x)` on `[0, n]`.
//!
//! One piece: the member `f_a` on `x ∈ [x0, x1] ⊂ [0, a]`. With `t = 1 − x/a`,
//! `∫ (1 − x/a)^a dx = −a/(a+1) · t^(a+1)`, so the piece's integral is
//! `I = a/(a+1) · (t0^(a+1) − t1^(a+1)) = a/(a+1) · t0^(a+1) · q`, `q = 1 − (t1/t0)^(a+1)`, and the
//! CDF measured from `x0` is `F(x) = (1 − (t/t0)^(a+1)) / q`. Setting `F = u` and solving:
//! `(t/t0)^(a+1) = 1 − u q`, hence
//!
//! `x = x0 − a · t0 · expm1(ln1p(−u q)/(a+1))`.
//!
//! This form has no cancellation: `ln1p` and `expm1` keep `x − x0` accurate to a few ulps when
//! `u q` is tiny (the half vector close to the piece's start, e.g. `c → 1` for any `n`), and `q`
//! itself is computed as `−expm1((a+1) · ln1p(−(x1 − x0)/(a − x0)))`, accurate for narrow pieces.
//! `c = 1 − x/n` then loses nothing for large `n` because `x` is `O(a)`; the sine of the half
//! angle is taken as `√(d(2 − d))`, `d = x/n`, not as `√(1 − c²)`.
//!
//! Two pieces: the near member `f_a` on `[0, min(x_merge, n)]`, the far member `f_b` on
//! `[min(x_merge, n), min(b, n)]` (the far member is zero past `x = b`, i.e. `γ = lim(n)`). A
//! first uniform number picks the near piece with probability `I_near/(I_near + I_far)` and is
//! rescaled to `[0, 1]` for that piece's inversion, so the mixture's density is
//! `lobe(x)/(I_near + I_far)` everywhere: exactly proportional to the lobe, continuous or not at
//! the join. In `c`: `p(c) = n · lobe(c)/(I_near + I_far)`. A single member `f_a` is the case
//! with an empty far piece (`x_merge ≥ a`).
//!
//! The lobe's own unnormalised integral `∫₀¹ lobe(c) dc = (I_near + I_far)/n` is kept too; the
//! diffuse/specular mixture uses it to estimate the specular albedo.

use crate::lobe::CosinePower;
use crate::vector_math::{Libm, Maths};

/// The density `∝ (1 − x/a)^a` on `x ∈ [x0, x1]`, `0 ≤ x0 ≤ x1 ≤ a`, sampled exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerPiece {
    member: CosinePower,
    x0: f32,
    x1: f32,
    /// `t0 = 1 − x0/a`.
    t0: f32,
    /// `1 − (t1/t0)^(a+1)`: the share of `[x0, a]`'s mass that lies in `[x0, x1]`.
    q: f32,
    /// `∫_{x0}^{x1} (1 − x/a)^a dx`.
    integral: f32,
    /// `a · t0`, the scale of the inversion's `expm1` (one number to pick per draw, not two).
    a_t0: f32,
    /// `1/(a + 1)`, kept rather than taken where it is used: a loop whose draws pick one of
    /// two pieces would select between the two pieces' `a + 1` and divide by the one picked.
    recip_a1: f32,
}

impl PowerPiece {
    /// The piece of `member` on `[x0, x1]` (clamped into `[0, a]`; an inverted interval is empty).
    pub fn new(member: CosinePower, x0: f32, x1: f32) -> Self {
        let a = member.exponent() as f32;
        let x0 = x0.clamp(0.0, a);
        let x1 = x1.clamp(x0, a);
        let t0 = 1.0 - x0 / a;
        let q = if t0 > 0.0 {
            -((a + 1.0) * (-(x1 - x0) / (a - x0)).ln_1p()).exp_m1()
        } else {
            0.0
        };
        let integral = a / (a + 1.0) * t0.powi(member.exponent() as i32 + 1) * q;
        Self {
            member,
            x0,
            x1,
            t0,
            q,
            integral,
            a_t0: a * t0,
            recip_a1: (a + 1.0).recip(),
        }
    }

    /// `∫_{x0}^{x1} f_a(x) dx`.
    pub fn integral(&self) -> f32 {
        self.integral
    }

    /// The member `f_a`.
    pub fn member(&self) -> CosinePower {
        self.member
    }

    /// `(x0, x1)`, the piece's interval.
    pub fn bounds(&self) -> (f32, f32) {
        (self.x0, self.x1)
    }

    /// `(t0, q)` of the inversion: `t0 = 1 − x0/a`, `q = 1 − (t1/t0)^(a+1)`.
    pub fn inversion(&self) -> (f32, f32) {
        (self.t0, self.q)
    }

    /// The `x` with CDF `u ∈ [0, 1]` (see the module's derivation), inside `[x0, x1]`.
    pub fn sample(&self, u: f32) -> f32 {
        self.sample_with::<Libm>(u)
    }

    /// [`Self::sample`] with the `ln_1p` and `exp_m1` of `M` ([`crate::vector_math::Maths`]).
    #[inline(always)]
    pub fn sample_with<M: Maths>(&self, u: f32) -> f32 {
        invert::<M>(self.x0, self.x1, self.a_t0, self.q, self.recip_a1, u)
    }
}

/// The inversion of [`PowerPiece::sample_with`] on the piece's numbers: `x0, x1, q` as
/// [`PowerPiece`]'s fields, `a_t0 = a · t0` and `1/(a + 1)` (a multiplication in the loop: where the piece is
/// fixed for a loop over draws, so is this reciprocal, which the compiler then takes once, and
/// a division costs several multiplications). `x` is kept in `[x0, x1]` by two selects rather than `f32::clamp`
/// (whose check of its bounds is a branch to a panic), so that a loop whose draws use different
/// pieces vectorises; the same value as `clamp` for `x0 ≤ x1`, NaN included.
#[inline(always)]
fn invert<M: Maths>(x0: f32, x1: f32, a_t0: f32, q: f32, recip_a1: f32, u: f32) -> f32 {
    let x = x0 - a_t0 * M::exp_m1(M::ln_1p(-u * q) * recip_a1);
    let x = if x < x0 { x0 } else { x };
    if x > x1 { x1 } else { x }
}

/// The exact half-vector cosine sampler of a (one- or two-piece) cosine-power lobe, density
/// `p(c) = n · lobe(c)/I` on `[0, 1]` (see the module's derivation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CosinePowerSampler {
    near: CosinePower,
    far: CosinePower,
    n: f32,
    x_merge: f32,
    pieces: [PowerPiece; 2],
    /// Probability of the near piece.
    near_probability: f32,
    /// `1/p` of the near piece's probability `p`: the rescaling of the uniform number into
    /// the near piece, kept for the reason [`PowerPiece`] keeps `1/(a + 1)`.
    recip_near_probability: f32,
    /// `1/(1 − p)`, the far piece's rescaling (a field of its own: picked from an array, the
    /// two were selected as a pair of 64-bit lanes and narrowed again).
    recip_far_probability: f32,
    /// `I_near + I_far`, the lobe's integral over `x ∈ [0, n]`.
    integral_x: f32,
}

impl CosinePowerSampler {
    /// The single member `f_a` with shininess `n > 0`.
    pub fn single(member: CosinePower, n: f32) -> Self {
        Self::two_piece(member, member, n, member.exponent() as f32)
    }

    /// `near` for `x ≤ x_merge`, `far` beyond, shininess `n > 0` (as [`crate::lobe::TwoPieceLobe`]).
    pub fn two_piece(near: CosinePower, far: CosinePower, n: f32, x_merge: f32) -> Self {
        let join = x_merge.min(n).max(0.0);
        let pieces = [
            PowerPiece::new(near, 0.0, join),
            PowerPiece::new(far, join, n.min(far.exponent() as f32)),
        ];
        let integral_x = pieces[0].integral() + pieces[1].integral();
        let near_probability = if integral_x > 0.0 {
            pieces[0].integral() / integral_x
        } else {
            1.0
        };
        Self {
            near,
            far,
            n,
            x_merge,
            pieces,
            near_probability,
            recip_near_probability: near_probability.recip(),
            recip_far_probability: (1.0 - near_probability).recip(),
            integral_x,
        }
    }

    /// The near and far members (equal for a single member).
    pub fn members(&self) -> (CosinePower, CosinePower) {
        (self.near, self.far)
    }

    /// This sampler with its members written anew as `members`, which must be
    /// [`Self::members`]: made inside a loop over draws from members the caller matched as
    /// constants, so that each member's squarings are constants of the loop, not selected
    /// (`f_416`'s loops over columns, [`crate::sampling::columns`]).
    #[inline(always)]
    pub(crate) fn with_known_members(self, members: (CosinePower, CosinePower)) -> Self {
        debug_assert_eq!(members, self.members());
        let (near, far) = members;
        Self { near, far, ..self }
    }

    /// `∫₀¹ lobe(c) dc`.
    pub fn lobe_integral(&self) -> f32 {
        self.integral_x / self.n
    }

    /// `x = n(1 − c)` for uniform `u ∈ [0, 1]` (`u` picks the piece, then is reused rescaled).
    pub fn sample_x(&self, u: f32) -> f32 {
        self.sample_x_with::<Libm>(u)
    }

    /// [`Self::sample_x`] with the functions of `M`. The piece is picked number by number (each
    /// of its numbers selected, not the piece), so that a loop whose draws fall in
    /// different pieces vectorises; the value is the picked piece's [`PowerPiece::sample_with`].
    #[inline(always)]
    pub fn sample_x_with<M: Maths>(&self, u: f32) -> f32 {
        let p = self.near_probability;
        // Without `||`'s branch, and both rescalings made, then one selected.
        let near = (u < p) | (p >= 1.0);
        let [n, f] = &self.pieces;
        let pick = |a: f32, b: f32| if near { a } else { b };
        // `u/p` or `(u − p)/(1 − p)` as a multiplication by the piece's reciprocal width (a
        // division per draw costs as much as the rest of the rescaling).
        let rescaled =
            pick(u, u - p) * pick(self.recip_near_probability, self.recip_far_probability);
        // At most 1 (the product may round above it); not below 0, as `u − p ≥ 0` where the
        // far piece is picked, so no lower bound is taken (NaN reads as 1, and `invert` keeps
        // `x` in the piece whatever `u` is).
        let u = rescaled.min(1.0);
        invert::<M>(
            pick(n.x0, f.x0),
            pick(n.x1, f.x1),
            pick(n.a_t0, f.a_t0),
            pick(n.q, f.q),
            pick(n.recip_a1, f.recip_a1),
            u,
        )
    }

    /// The density of `x` (per unit `x`), `lobe(x)/I`; the density per unit `c` is `n` times it.
    /// Both members are evaluated and the one that applies at `x` selected (the same value as
    /// evaluating that one alone), so that each member is fixed for a loop over draws and the
    /// loop vectorises.
    #[inline(always)]
    pub fn density_x(&self, x: f32) -> f32 {
        let near = self.near.eval_x_by_value(x);
        let far = self.far.eval_x_by_value(x);
        let lobe = if x <= self.x_merge { near } else { far };
        let outside = !(0.0..=self.n).contains(&x) || self.integral_x <= 0.0;
        // A multiplication by the reciprocal, which a loop over draws takes once.
        if outside {
            0.0
        } else {
            lobe * self.integral_x.recip()
        }
    }

    /// The shininess `n`.
    #[inline(always)]
    pub fn n(&self) -> f32 {
        self.n
    }

    /// The near and far pieces.
    pub fn pieces(&self) -> &[PowerPiece; 2] {
        &self.pieces
    }

    /// The probability of the near piece.
    pub fn near_probability(&self) -> f32 {
        self.near_probability
    }

    /// `I_near + I_far`, the lobe's integral over `x ∈ [0, n]`.
    pub fn integral_x(&self) -> f32 {
        self.integral_x
    }

    /// The join `x_merge` (the near member applies at `x ≤ x_merge`).
    pub fn x_merge(&self) -> f32 {
        self.x_merge
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::join::JoinRule;
    use crate::lobe::TwoPieceLobe;

    #[test]
    fn piece_integrals_match_an_independent_quadrature() {
        // Independently, a Python midpoint rule (200 000 cells) of (1 - x/4)**4 on
        // [0, 0.33007375]: h = 0.33007375/N; sum((1-(i+0.5)*h/4)**4 for i in range(N))*h.
        let p = PowerPiece::new(CosinePower::A4, 0.0, 0.330_073_75);
        let want = 0.279_912_142_230_887_5;
        assert!(
            (f64::from(p.integral()) - want).abs() < 1e-6,
            "{}",
            p.integral()
        );
        // A full member on [0, a] integrates to a/(a+1).
        let full = PowerPiece::new(CosinePower::A16, 0.0, 16.0);
        assert!((full.integral() - 16.0 / 17.0).abs() < 1e-6);
    }

    #[test]
    fn inversion_hits_the_ends_and_is_monotone() {
        let p = PowerPiece::new(CosinePower::A16, 0.33, 16.0);
        assert_eq!(p.sample(0.0), 0.33);
        assert!((p.sample(1.0) - 16.0).abs() < 1e-4);
        let mut last = 0.0;
        for i in 0..=1000 {
            let x = p.sample(i as f32 / 1000.0);
            assert!(x >= last, "not monotone at {i}");
            last = x;
        }
    }

    #[test]
    fn cdf_at_the_sample_is_u() {
        // F(x) = (1 − (t/t0)^(a+1))/q evaluated in f64 from the sample must give back u.
        for (a, x0, x1) in [(CosinePower::A4, 0.0, 0.33), (CosinePower::A16, 0.33, 16.0)] {
            let piece = PowerPiece::new(a, x0, x1);
            let e = f64::from(a.exponent());
            let t = |x: f64| 1.0 - x / e;
            let q = 1.0 - (t(f64::from(x1)) / t(f64::from(x0))).powf(e + 1.0);
            for u in [1e-6f32, 0.01, 0.3, 0.7, 0.999] {
                let x = f64::from(piece.sample(u));
                let cdf = (1.0 - (t(x) / t(f64::from(x0))).powf(e + 1.0)) / q;
                assert!((cdf - f64::from(u)).abs() < 2e-5, "{a:?} u={u}: {cdf}");
            }
        }
    }

    #[test]
    fn two_piece_density_integrates_to_one_for_large_and_small_n() {
        for n in [1.0f32, 5.0, 120.0, 10_000.0] {
            let lobe = TwoPieceLobe::f416(n, JoinRule::Exact);
            let s = CosinePowerSampler::two_piece(lobe.near, lobe.far, n, lobe.x_merge);
            let end = n.min(16.0) as f64;
            let steps = 200_000;
            let dx = end / steps as f64;
            let total: f64 = (0..steps)
                .map(|i| f64::from(s.density_x(((i as f64 + 0.5) * dx) as f32)) * dx)
                .sum();
            assert!((total - 1.0).abs() < 1e-3, "n={n}: {total}");
            for u in [0.0, 0.5, 1.0] {
                let x = s.sample_x(u);
                assert!(
                    x.is_finite() && (0.0..=end as f32 + 1e-3).contains(&x),
                    "{x}"
                );
            }
        }
    }
}
