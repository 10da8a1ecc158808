//! A built-in analytic sky, so that a scene lit by an environment needs no image file: a
//! zenith-to-horizon gradient, a uniform ground and a sun disc, baked into a latitude–longitude
//! map of [`SKY_WIDTH`] × [`SKY_HEIGHT`] texels (see [`super::map`] for the conventions).
//!
//! The model (ours, deliberately simple; its shape follows the luminance gradient of
//! Preetham, Shirley & Smits, "A Practical Analytic Model for Daylight", SIGGRAPH 1999, without
//! its turbidity-dependent colour): for a map direction with `y = cos θ`,
//! - above the horizon (`y ≥ 0`): `L = zenith + (horizon − zenith) · (1 − y)⁴`;
//! - below it: `L = ground`;
//! - plus `sun_radiance` inside the disc of angular radius `sun_radius_degrees` around the sun
//!   direction (elevation above the horizon, azimuth `φ` as in the map: 0 towards `−Z`, 90°
//!   towards `+X`), judged at each texel's centre.
//!
//! With the defaults the sun (radiance 2000 over 2.2 msr, irradiance ≈ 4.3 W/m² at normal
//! incidence) carries about as much light as the rest of the sky, from a region 10⁴ times
//! brighter than the zenith: a high-dynamic-range environment on which BRDF sampling alone
//! misses the sun and light sampling alone wastes samples on glossy reflections of the sky.

use super::map::{EnvironmentMap, uv_to_direction};
use glam::{Vec2, Vec3};

/// The baked sky's width in texels (0.35° per texel).
pub const SKY_WIDTH: usize = 1024;
/// The baked sky's height in texels.
pub const SKY_HEIGHT: usize = 512;

/// The analytic sky's parameters (radiances in W·m⁻²·sr⁻¹, linear RGB).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sky {
    pub zenith: Vec3,
    pub horizon: Vec3,
    pub ground: Vec3,
    pub sun_radiance: Vec3,
    pub sun_elevation_degrees: f32,
    pub sun_azimuth_degrees: f32,
    pub sun_radius_degrees: f32,
}

impl Default for Sky {
    fn default() -> Self {
        Self {
            zenith: Vec3::new(0.10, 0.20, 0.45),
            horizon: Vec3::new(0.70, 0.75, 0.80),
            ground: Vec3::new(0.12, 0.10, 0.08),
            sun_radiance: Vec3::new(2000.0, 1900.0, 1700.0),
            sun_elevation_degrees: 35.0,
            sun_azimuth_degrees: 150.0,
            sun_radius_degrees: 1.5,
        }
    }
}

impl Sky {
    /// The unit map direction towards the sun's centre.
    pub fn sun_direction(&self) -> Vec3 {
        let elevation = self.sun_elevation_degrees.to_radians();
        let phi = self.sun_azimuth_degrees.to_radians();
        let (sin_e, cos_e) = elevation.sin_cos();
        Vec3::new(cos_e * phi.sin(), sin_e, -cos_e * phi.cos())
    }

    /// The sky's radiance towards map direction `d` (unit).
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        let base = if d.y >= 0.0 {
            let t = (1.0 - d.y).powi(4);
            self.zenith + (self.horizon - self.zenith) * t
        } else {
            self.ground
        };
        let cos_radius = self.sun_radius_degrees.to_radians().cos();
        if d.dot(self.sun_direction()) >= cos_radius {
            base + self.sun_radiance
        } else {
            base
        }
    }

    /// The sky baked at texel centres, scaled by `scale` and turned by `rotation` radians
    /// about `+Y`.
    pub fn bake(&self, scale: f32, rotation: f32) -> EnvironmentMap {
        let texels = (0..SKY_WIDTH * SKY_HEIGHT)
            .map(|k| {
                let (i, j) = (k % SKY_WIDTH, k / SKY_WIDTH);
                let uv = Vec2::new(
                    (i as f32 + 0.5) / SKY_WIDTH as f32,
                    (j as f32 + 0.5) / SKY_HEIGHT as f32,
                );
                self.radiance(uv_to_direction(uv)) * scale
            })
            .collect();
        EnvironmentMap::new(SKY_WIDTH, SKY_HEIGHT, texels, rotation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sun_is_where_its_angles_say_and_carries_its_solid_angle() {
        let sky = Sky::default();
        let sun = sky.sun_direction();
        assert!((sun.y - 35f32.to_radians().sin()).abs() < 1e-6);
        // Azimuth 90° is +X in the map's convention.
        let east = Sky {
            sun_azimuth_degrees: 90.0,
            sun_elevation_degrees: 0.0,
            ..sky
        };
        assert!((east.sun_direction() - Vec3::X).length() < 1e-6);
        let map = sky.bake(1.0, 0.0);
        assert!(map.radiance(sun).x > 1000.0);
        assert!(map.radiance(-sun).x < 1.0);
        // Light sampling finds the sun's irradiance: radiance · 2π(1 − cos r), within the
        // texel discretisation of the disc's edge.
        let n = 50_000u32;
        let mut sun_power = 0.0f64;
        for k in 0..n {
            let s = map
                .sample(brdfx_core::sampling::random::uniform_pair(1, 0, k, 0))
                .unwrap();
            if s.radiance.x > 1000.0 {
                sun_power += (sky.sun_radiance.x / s.pdf) as f64;
            }
        }
        let expected = sky.sun_radiance.x as f64
            * 2.0
            * std::f64::consts::PI
            * (1.0 - (sky.sun_radius_degrees as f64).to_radians().cos());
        let got = sun_power / n as f64;
        assert!((got / expected - 1.0).abs() < 0.1, "{got} vs {expected}");
    }
}
