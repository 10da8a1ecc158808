//! The prepared environment: a latitude–longitude grid of radiance texels with its rotation and
//! the piecewise-constant distribution that importance-samples it.
//!
//! ## Conventions (shared with any GPU port)
//! - World frame: `+Y` is up. A direction `d` (unit) of the **map** has polar angle
//!   `θ = acos(d.y)` from `+Y` and azimuth `φ = atan2(d.x, −d.z)` in `(−π, π]`, so `φ = 0` is
//!   `−Z` and `φ = π/2` is `+X`.
//! - Texture coordinates: `u = 0.5 + φ / (2π)`, `v = θ / π`, both in `[0, 1]`; inversely
//!   `d = (sin θ sin φ, cos θ, −sin θ cos φ)` with `φ = 2π(u − 0.5)`, `θ = πv`. The centre of
//!   the image (`u = v = 0.5`) is the horizon towards `−Z`, what the default camera (at `+Z`
//!   looking at the origin) sees behind the object.
//! - Texels: [`EnvironmentMap::texels`] holds `width · height` linear RGB radiances
//!   (W·m⁻²·sr⁻¹, already multiplied by the scene's `scale`), row-major, **top row first**
//!   (row 0 is next to the zenith); texel `(i, j)` covers `u ∈ [i/W, (i+1)/W)`,
//!   `v ∈ [j/H, (j+1)/H)`.
//! - Lookup is **nearest texel** (piecewise constant), so the radiance is exactly constant on
//!   each cell of the sampling distribution.
//! - Rotation: the map is turned by `rotation` radians about `+Y` (right-hand rule): map
//!   direction `m` appears in world direction `R_y(rotation) · m`, where
//!   `R_y(α)·(x, y, z) = (x cos α + z sin α, y, −x sin α + z cos α)`.
//! - Importance sampling (pbrt-v3's `InfiniteAreaLight`, Pharr, Jakob & Humphreys, *Physically
//!   Based Rendering*, §12.6 and §14.2.4): a [`Distribution2D`] over the texel grid proportional
//!   to [`EnvironmentMap::sampling_weights`] = luminance (Rec. 709: `0.2126 r + 0.7152 g +
//!   0.0722 b`) times `sin θ` at the row's centre. A point `(u, v)` with density `p_uv` becomes
//!   the direction above with density per unit solid angle `p_uv / (2π² sin θ)`, since
//!   `dω = sin θ dθ dφ = 2π² sin θ du dv`.

use brdfx_core::sampling::Distribution2D;
use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// Rec. 709 luminance of linear RGB.
pub fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// `(u, v)` of a unit map direction (see the module's conventions).
pub fn direction_to_uv(d: Vec3) -> Vec2 {
    let phi = d.x.atan2(-d.z);
    // atan2 keeps its precision near the poles, where acos(y) loses it.
    let theta = (d.x * d.x + d.z * d.z).sqrt().atan2(d.y);
    Vec2::new(0.5 + phi * (0.5 / PI), theta / PI)
}

/// The unit map direction of `(u, v)` (see the module's conventions).
pub fn uv_to_direction(uv: Vec2) -> Vec3 {
    let phi = 2.0 * PI * (uv.x - 0.5);
    let theta = PI * uv.y;
    let (sin_t, cos_t) = theta.sin_cos();
    let (sin_p, cos_p) = phi.sin_cos();
    Vec3::new(sin_t * sin_p, cos_t, -sin_t * cos_p)
}

/// A direction drawn from the environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentSample {
    /// Unit world direction towards the environment.
    pub direction: Vec3,
    /// Radiance arriving from it (W·m⁻²·sr⁻¹).
    pub radiance: Vec3,
    /// Density per unit solid angle (sr⁻¹), `> 0`, equal to [`EnvironmentMap::pdf`].
    pub pdf: f32,
}

/// Radiance from every direction at infinity, with its sampling distribution.
#[derive(Clone, Debug)]
pub struct EnvironmentMap {
    width: usize,
    height: usize,
    texels: Vec<Vec3>,
    /// Radians about `+Y`.
    rotation: f32,
    /// `(sin, cos)` of `rotation`.
    turn: (f32, f32),
    weights: Vec<f32>,
    distribution: Distribution2D,
}

impl EnvironmentMap {
    /// The map of `width × height` texels (row-major, top row first, linear RGB; negative or
    /// non-finite values count as zero) turned by `rotation` radians about `+Y`. Panics if the
    /// size is zero or does not match `texels` (a programming error: the readers check sizes).
    pub fn new(width: usize, height: usize, texels: Vec<Vec3>, rotation: f32) -> Self {
        assert!(width > 0 && height > 0, "environment map must not be empty");
        assert_eq!(texels.len(), width * height, "texel count mismatch");
        let texels: Vec<Vec3> = texels
            .into_iter()
            .map(|c| {
                if c.is_finite() {
                    c.max(Vec3::ZERO)
                } else {
                    Vec3::ZERO
                }
            })
            .collect();
        let mut weights = Vec::with_capacity(texels.len());
        for (j, row) in texels.chunks(width).enumerate() {
            let sin_theta = (PI * (j as f32 + 0.5) / height as f32).sin();
            weights.extend(row.iter().map(|&c| luminance(c) * sin_theta));
        }
        let distribution = Distribution2D::new(&weights, width, height);
        let rotation = if rotation.is_finite() { rotation } else { 0.0 };
        Self {
            width,
            height,
            texels,
            rotation,
            turn: rotation.sin_cos(),
            weights,
            distribution,
        }
    }

    /// A map of constant `radiance`: 32 × 16 equal texels, so the sampling density is close
    /// to uniform over the sphere.
    pub fn constant(radiance: Vec3) -> Self {
        Self::new(32, 16, vec![radiance; 32 * 16], 0.0)
    }

    /// `(width, height)` in texels.
    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// The texels, row-major, top row first (see the module's conventions).
    pub fn texels(&self) -> &[Vec3] {
        &self.texels
    }

    /// The rotation about `+Y`, radians.
    pub fn rotation(&self) -> f32 {
        self.rotation
    }

    /// The distribution [`Self::sample`] draws texture coordinates from (over the texel grid,
    /// `x = u`, rows `y = v`), for a GPU port that samples the same map.
    pub fn distribution(&self) -> &Distribution2D {
        &self.distribution
    }

    /// The unnormalised weights the sampling distribution is built from, one per texel in the
    /// texels' order: luminance times `sin θ` at the row's centre.
    pub fn sampling_weights(&self) -> &[f32] {
        &self.weights
    }

    /// `R_y(rotation) · m`: a map direction in the world.
    fn to_world(&self, m: Vec3) -> Vec3 {
        let (s, c) = self.turn;
        Vec3::new(m.x * c + m.z * s, m.y, -m.x * s + m.z * c)
    }

    /// `R_y(−rotation) · d`: a world direction in the map.
    fn to_map(&self, d: Vec3) -> Vec3 {
        let (s, c) = self.turn;
        Vec3::new(d.x * c - d.z * s, d.y, d.x * s + d.z * c)
    }

    /// The texel index that holds `uv`.
    fn texel_index(&self, uv: Vec2) -> usize {
        let i = ((uv.x * self.width as f32) as usize).min(self.width - 1);
        let j = ((uv.y * self.height as f32) as usize).min(self.height - 1);
        j * self.width + i
    }

    /// Radiance arriving from world direction `d` (any length; zero or non-finite gives zero).
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        match d.try_normalize() {
            Some(d) => self.texels[self.texel_index(direction_to_uv(self.to_map(d)))],
            None => Vec3::ZERO,
        }
    }

    /// The density per unit solid angle (sr⁻¹) with which [`Self::sample`] draws world
    /// direction `d`; zero for a zero or non-finite `d` and at the poles.
    pub fn pdf(&self, d: Vec3) -> f32 {
        let Some(m) = d.try_normalize().map(|d| self.to_map(d)) else {
            return 0.0;
        };
        let sin_theta = (m.x * m.x + m.z * m.z).sqrt();
        if sin_theta <= 0.0 {
            return 0.0;
        }
        let uv = direction_to_uv(m).clamp(Vec2::ZERO, Vec2::splat(1.0 - f32::EPSILON));
        let pdf = self.distribution.pdf(uv) / (2.0 * PI * PI * sin_theta);
        if pdf.is_finite() { pdf } else { 0.0 }
    }

    /// A world direction drawn with density ∝ luminance · (texel's solid angle), for uniform
    /// `u ∈ [0, 1]²`; `None` at a pole or where the map is black. The returned density is
    /// [`Self::pdf`] of the direction and the radiance [`Self::radiance`] of it, computed by
    /// the same code, so the two always agree.
    pub fn sample(&self, u: [f32; 2]) -> Option<EnvironmentSample> {
        let (uv, _) = self.distribution.sample(u);
        let direction = self.to_world(uv_to_direction(uv)).try_normalize()?;
        let pdf = self.pdf(direction);
        let radiance = self.radiance(direction);
        (pdf > 0.0).then_some(EnvironmentSample {
            direction,
            radiance,
            pdf,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use brdfx_core::sampling::{random::uniform_pair, uniform_sphere};

    /// A small map with structure in both directions and a bright spot.
    fn test_map(rotation: f32) -> EnvironmentMap {
        spotted_map(rotation, 200.0)
    }

    /// The test map with a spot of radiance `spot` in texel (17, 4).
    fn spotted_map(rotation: f32, spot: f32) -> EnvironmentMap {
        let (w, h) = (24, 12);
        let texels = (0..w * h)
            .map(|k| {
                let (i, j) = (k % w, k / w);
                let base = 0.1 + 0.05 * ((i * 7 + j * 3) % 5) as f32;
                let spot = if (i, j) == (17, 4) { spot } else { 0.0 };
                Vec3::new(base + spot, 0.5 * base, 2.0 * base)
            })
            .collect();
        EnvironmentMap::new(w, h, texels, rotation)
    }

    #[test]
    fn uv_and_directions_are_inverse() {
        for k in 0..500 {
            let uv = Vec2::new(
                (k as f32 * 0.618_034).fract(),
                0.01 + 0.98 * (k as f32 + 0.5) / 500.0,
            );
            let d = uv_to_direction(uv);
            assert!((d.length() - 1.0).abs() < 1e-5);
            let back = direction_to_uv(d);
            let du = (back.x - uv.x).abs();
            assert!(
                du.min(1.0 - du) < 1e-4 && (back.y - uv.y).abs() < 1e-4,
                "{uv} {back}"
            );
        }
        // The documented axes.
        assert!((uv_to_direction(Vec2::new(0.5, 0.5)) - Vec3::NEG_Z).length() < 1e-6);
        assert!((uv_to_direction(Vec2::new(0.75, 0.5)) - Vec3::X).length() < 1e-6);
        assert!((uv_to_direction(Vec2::new(0.3, 0.0)) - Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn rotation_turns_the_map_about_up() {
        let map = test_map(0.0);
        let turned = test_map(std::f32::consts::FRAC_PI_2);
        // R_y(90°) takes −Z to −X: what the unturned map shows at −Z, the turned one shows at −X.
        for d in [Vec3::NEG_Z, Vec3::new(0.3, 0.4, -0.8)] {
            let world = Vec3::new(d.z, d.y, -d.x);
            assert_eq!(map.radiance(d), turned.radiance(world));
        }
    }

    #[test]
    fn sample_and_pdf_agree_and_follow_the_radiance() {
        for rotation in [0.0, 1.3] {
            let map = test_map(rotation);
            let mut bright = 0usize;
            let n = 20_000;
            for k in 0..n {
                let s = map
                    .sample(uniform_pair(3, 0, k, 0))
                    .expect("the map is not black");
                assert!((s.direction.length() - 1.0).abs() < 1e-5);
                assert_eq!(s.pdf, map.pdf(s.direction));
                assert_eq!(s.radiance, map.radiance(s.direction));
                // The density is proportional to luminance where sin θ is the row's.
                let uv = direction_to_uv(map.to_map(s.direction));
                let p_uv = map.distribution.pdf(uv);
                let sin_theta = (PI * uv.y).sin();
                let expected = p_uv / (2.0 * PI * PI * sin_theta);
                assert!(
                    (s.pdf - expected).abs() <= 1e-3 * expected,
                    "{} {expected}",
                    s.pdf
                );
                bright += (s.radiance.x > 100.0) as usize;
            }
            // The spot's share of the luminance · sin θ mass, computed from the weights.
            let total: f64 = map.weights.iter().map(|&w| w as f64).sum();
            let share = map.weights[4 * 24 + 17] as f64 / total;
            let seen = bright as f64 / n as f64;
            assert!(
                (seen - share).abs() < 5.0 * (share / n as f64).sqrt(),
                "{seen} vs {share}"
            );
        }
    }

    #[test]
    fn density_integrates_to_one_over_the_sphere() {
        // Uniform directions: E[pdf · 4π] = ∫ pdf dω (on the map without its spot, which
        // would hold 80 % of the density in 0.4 % of the sphere).
        let map = spotted_map(0.7, 0.0);
        let n = 200_000u32;
        let mean: f64 = (0..n)
            .map(|k| map.pdf(uniform_sphere(uniform_pair(11, 1, k, 0))) as f64)
            .sum::<f64>()
            / n as f64;
        let integral = mean * 4.0 * std::f64::consts::PI;
        assert!((integral - 1.0).abs() < 0.01, "{integral}");
        // And a midpoint rule on a grid finer than the texels, with the spot.
        let map = test_map(0.7);
        let (nu, nv) = (24 * 8, 12 * 8);
        let mut sum = 0.0f64;
        for j in 0..nv {
            for i in 0..nu {
                let uv = Vec2::new((i as f32 + 0.5) / nu as f32, (j as f32 + 0.5) / nv as f32);
                let theta = PI * uv.y;
                let d = map.to_world(uv_to_direction(uv));
                let d_omega = (2.0 * PI / nu as f32) * (PI / nv as f32) * theta.sin();
                sum += (map.pdf(d) * d_omega) as f64;
            }
        }
        assert!((sum - 1.0).abs() < 1e-3, "{sum}");
    }

    #[test]
    fn estimates_of_the_irradiance_by_sampling_match_the_sum_over_texels() {
        // ∫ L dω by light sampling against the exact sum over texels of L · (texel solid angle).
        let map = test_map(0.2);
        let (w, h) = map.size();
        let exact: f64 = (0..w * h)
            .map(|k| {
                let j = k / w;
                let solid_angle = (2.0 * std::f64::consts::PI / w as f64)
                    * ((std::f64::consts::PI * j as f64 / h as f64).cos()
                        - (std::f64::consts::PI * (j + 1) as f64 / h as f64).cos());
                luminance(map.texels[k]) as f64 * solid_angle
            })
            .sum();
        let n = 100_000u32;
        let estimate: f64 = (0..n)
            .filter_map(|k| map.sample(uniform_pair(5, 2, k, 0)))
            .map(|s| (luminance(s.radiance) / s.pdf) as f64)
            .sum::<f64>()
            / n as f64;
        assert!(
            (estimate / exact - 1.0).abs() < 0.01,
            "{estimate} vs {exact}"
        );
    }

    #[test]
    fn bad_inputs_give_defined_values() {
        let map = EnvironmentMap::new(2, 1, vec![Vec3::NAN, Vec3::splat(-1.0)], f32::NAN);
        assert_eq!(map.radiance(Vec3::X), Vec3::ZERO);
        assert_eq!(map.radiance(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(map.pdf(Vec3::ZERO), 0.0);
        assert_eq!(map.pdf(Vec3::Y), 0.0, "the pole");
        // A black map samples uniformly over (u, v); no NaN.
        let s = map.sample([0.3, 0.6]).unwrap();
        assert!(s.pdf.is_finite() && s.radiance == Vec3::ZERO);
        let c = EnvironmentMap::constant(Vec3::ONE);
        for u in [[0.0, 0.0], [1.0, 1.0], [0.5, 0.0]] {
            if let Some(s) = c.sample(u) {
                assert!(s.pdf.is_finite() && s.pdf > 0.0);
            }
        }
    }
}
