//! The scene's light sources.

use glam::Vec3;

/// A light source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    /// An isotropic point source: radiant `intensity` (W/sr, linear RGB) at `position`.
    Point {
        position: Vec3,
        intensity: Vec3,
        /// Per-light shadow switch; `None` follows [`OutputSettings::shadows`].
        shadows: Option<bool>,
    },
    /// A source at infinity whose light travels along `direction` (unit), with `irradiance`
    /// (W/m², linear RGB) on a surface facing it.
    Directional {
        direction: Vec3,
        irradiance: Vec3,
        shadows: Option<bool>,
    },
}

impl Light {
    /// Whether this light casts shadows given the scene-wide switch.
    pub fn casts_shadows(&self, scene_default: bool) -> bool {
        match *self {
            Light::Point { shadows, .. } | Light::Directional { shadows, .. } => {
                shadows.unwrap_or(scene_default)
            }
        }
    }
}
