//! The range of every numeric control of the explorer, declared once: the sliders, drags and
//! scrolls keep a value inside its range, and a workspace file ([`crate::workspace`]) is
//! refused when one of its values lies outside (NaN included), so a file can set nothing the
//! controls could not.
//!
//! Angles are in degrees, as the controls show them. `albedo_seed` has no range: every `u32`
//! is a seed.

use std::fmt::Display;
use std::ops::RangeInclusive;

/// The closed interval `[min, max]` of one control.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range<T> {
    pub min: T,
    pub max: T,
}

impl<T: Copy + PartialOrd + Display> Range<T> {
    /// The interval as a slider or drag value takes it.
    pub fn inclusive(self) -> RangeInclusive<T> {
        self.min..=self.max
    }

    /// `x` if it lies in the range, else one line naming the setting `key` (a NaN is outside
    /// every range).
    pub fn check(self, key: &str, x: T) -> Result<T, String> {
        if self.inclusive().contains(&x) {
            Ok(x)
        } else {
            Err(format!(
                "{key} = {x} is outside [{}, {}], the range of its control",
                self.min, self.max
            ))
        }
    }
}

impl Range<f32> {
    /// `x` moved into the range (a NaN goes to `min`), for controls that clamp (drag, scroll).
    pub fn clamp(self, x: f32) -> f32 {
        if x.is_nan() {
            self.min
        } else {
            x.clamp(self.min, self.max)
        }
    }
}

/// The incident direction's polar angle (global controls).
pub const THETA_I_DEG: Range<f32> = Range {
    min: 0.0,
    max: 90.0,
};
/// Azimuths over the whole circle: the incident φ, the θV plot's φV, the lit sphere's light
/// φ, and the orbits' yaw.
pub const AZIMUTH_DEG: Range<f32> = Range {
    min: 0.0,
    max: 360.0,
};
/// The fixed half or difference angle of the θH and θD plots.
pub const FIXED_THETA_DEG: Range<f32> = Range {
    min: 0.0,
    max: 90.0,
};
/// φD of the θH, θD and image-slice views (the half of the circle that reciprocity leaves).
pub const PHI_D_DEG: Range<f32> = Range {
    min: 0.0,
    max: 180.0,
};
/// The albedo view's samples per angle.
pub const ALBEDO_SAMPLES: Range<u32> = Range {
    min: 2,
    max: 1_000_000,
};
/// Exposure in stops (image slice, lit views).
pub const EXPOSURE: Range<f32> = Range {
    min: -10.0,
    max: 10.0,
};
/// Display gamma (image slice, lit views).
pub const GAMMA: Range<f32> = Range { min: 1.0, max: 3.0 };
/// The lit sphere's light polar angle: up to 180° (behind the sphere) with "double θ".
pub const SPHERE_LIGHT_THETA_DEG: Range<f32> = Range {
    min: 0.0,
    max: 180.0,
};
/// The orbits' pitch (3D lobe, lit object): short of the poles, where yaw is undefined.
pub const PITCH_DEG: Range<f32> = Range {
    min: -89.0,
    max: 89.0,
};
/// The 3D lobe's zoom factor.
pub const LOBE_ZOOM: Range<f32> = Range {
    min: 0.1,
    max: 10.0,
};
/// The lit object's zoom factor.
pub const OBJECT_ZOOM: Range<f32> = Range { min: 0.2, max: 5.0 };

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ends_are_inside_and_nan_is_outside() {
        assert_eq!(GAMMA.check("g", 1.0), Ok(1.0));
        assert_eq!(GAMMA.check("g", 3.0), Ok(3.0));
        let e = GAMMA.check("g", 3.5).unwrap_err();
        assert_eq!(e, "g = 3.5 is outside [1, 3], the range of its control");
        assert!(GAMMA.check("g", f32::NAN).unwrap_err().contains("NaN"));
        assert!(ALBEDO_SAMPLES.check("s", 1).is_err());
        assert_eq!(GAMMA.clamp(f32::NAN), 1.0);
        assert_eq!(GAMMA.clamp(7.0), 3.0);
    }
}
