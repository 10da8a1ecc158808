//! The limits a scene must keep, and the check of every value.

use super::error::{SceneError, invalid};
use super::{Light, Scene};
use crate::camera::Projection;
use crate::environment::{Environment, EnvironmentSource};
use glam::Vec3;

/// The largest image side accepted, pixels.
pub const MAX_IMAGE_SIDE: u32 = 16384;
/// The largest image area accepted, pixels (2^28).
pub const MAX_IMAGE_PIXELS: u64 = 1 << 28;
/// The largest number of samples per pixel accepted.
pub const MAX_SAMPLES_PER_PIXEL: u32 = 1 << 16;

/// The largest magnitude of a coordinate accepted (camera, lights, object placement, mesh
/// vertices), scene units: squares of distances stay far inside `f32`'s range (≈ 3.4e38).
pub const MAX_COORDINATE: f32 = 1e15;
/// The largest radiant intensity (W/sr) or irradiance (W/m²) of one light, per channel: with
/// the largest value a model's `f` takes (about 1e7 sr⁻¹ at grazing angles) and a million
/// lights, radiance stays below 1e29, finite in `f32`. A point light on the surface itself
/// can still make a pixel infinite: [`crate::Frame::check_finite`] catches that before saving.
pub const MAX_RADIOMETRIC: f32 = 1e15;
/// The narrowest vertical field of view accepted, degrees: below it the pixel footprint
/// (`tan(fov/2)/height`) reaches `f32`'s resolution of directions and CPU and GPU disagree.
pub const MIN_FOV_Y_DEGREES: f32 = 1e-3;
/// The widest vertical field of view accepted, degrees.
pub const MAX_FOV_Y_DEGREES: f32 = 179.0;

/// `v` as `[x, y, z]`, large and small numbers in exponent form (`[1e30, 0.0, 0.0]`).
fn show(v: Vec3) -> String {
    format!("[{:?}, {:?}, {:?}]", v.x, v.y, v.z)
}

/// Checks that every component of `v` is finite and within ±[`MAX_COORDINATE`].
fn check_coordinates(field: &str, v: Vec3) -> Result<(), SceneError> {
    if !v.is_finite() {
        return Err(invalid(field, format!("{} is not finite", show(v))));
    }
    if v.abs().max_element() > MAX_COORDINATE {
        return Err(invalid(
            field,
            format!("{} is beyond ±{MAX_COORDINATE:e} scene units", show(v)),
        ));
    }
    Ok(())
}

/// Checks a light's power: finite, no negative channel, at most [`MAX_RADIOMETRIC`].
fn check_power(field: &str, v: Vec3, unit: &str) -> Result<(), SceneError> {
    if !v.is_finite() {
        return Err(invalid(field, format!("{} is not finite", show(v))));
    }
    if v.min_element() < 0.0 {
        return Err(invalid(
            field,
            format!("{} has a negative channel", show(v)),
        ));
    }
    if v.max_element() > MAX_RADIOMETRIC {
        return Err(invalid(
            field,
            format!("{} exceeds {MAX_RADIOMETRIC:e} {unit} per channel", show(v)),
        ));
    }
    Ok(())
}

/// Checks light number `index` (its fields are named `light[index].…`).
fn check_light(index: usize, light: &Light) -> Result<(), SceneError> {
    let field = |key: &str| format!("light[{index}].{key}");
    match *light {
        Light::Point {
            position,
            intensity,
            ..
        } => {
            check_coordinates(&field("position"), position)?;
            check_power(&field("intensity"), intensity, "W/sr")
        }
        Light::Directional {
            direction,
            irradiance,
            ..
        } => {
            check_coordinates(&field("direction"), direction)?;
            if direction.try_normalize().is_none() {
                return Err(invalid(
                    &field("direction"),
                    format!(
                        "{} is zero or too short to give a direction",
                        show(direction)
                    ),
                ));
            }
            check_power(&field("irradiance"), irradiance, "W/m²")
        }
    }
}

/// Checks `value` (named `field`) is finite and in `[low, high]`.
fn check_range(field: &str, value: f32, low: f32, high: f32) -> Result<(), SceneError> {
    if value.is_finite() && (low..=high).contains(&value) {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("{value} is outside [{low}, {high}]"),
        ))
    }
}

/// Checks the environment light (its fields are named `environment.…`).
fn check_environment(environment: &Environment) -> Result<(), SceneError> {
    let field = |key: &str| format!("environment.{key}");
    check_range(
        &field("rotation_degrees"),
        environment.rotation_degrees,
        -360.0,
        360.0,
    )?;
    check_range(&field("scale"), environment.scale, 0.0, MAX_RADIOMETRIC)?;
    let scaled = |key: &str, v: Vec3| {
        check_power(&field(key), v, "W·m⁻²·sr⁻¹")?;
        check_power(
            &field(key),
            v * environment.scale,
            "W·m⁻²·sr⁻¹ after `scale`",
        )
    };
    match &environment.source {
        EnvironmentSource::File(_) => Ok(()),
        EnvironmentSource::Constant(radiance) => scaled("radiance", *radiance),
        EnvironmentSource::Sky(sky) => {
            scaled("zenith", sky.zenith)?;
            scaled("horizon", sky.horizon)?;
            scaled("ground", sky.ground)?;
            scaled("sun_radiance", sky.sun_radiance)?;
            check_range(
                &field("sun_elevation_degrees"),
                sky.sun_elevation_degrees,
                -90.0,
                90.0,
            )?;
            check_range(
                &field("sun_azimuth_degrees"),
                sky.sun_azimuth_degrees,
                -360.0,
                360.0,
            )?;
            check_range(
                &field("sun_radius_degrees"),
                sky.sun_radius_degrees,
                0.0,
                90.0,
            )
        }
    }
}

/// Checks an image size against [`MAX_IMAGE_SIDE`] and [`MAX_IMAGE_PIXELS`].
pub fn check_image_size(width: u32, height: u32) -> Result<(), SceneError> {
    if width == 0 || height == 0 {
        return Err(invalid(
            "camera.width/height",
            format!("image size {width}x{height} is empty; both sides must be at least 1 pixel"),
        ));
    }
    if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(invalid(
            "camera.width/height",
            format!("image size {width}x{height}: each side must be at most {MAX_IMAGE_SIDE}"),
        ));
    }
    if u64::from(width) * u64::from(height) > MAX_IMAGE_PIXELS {
        return Err(invalid(
            "camera.width/height",
            format!("image size {width}x{height} exceeds {MAX_IMAGE_PIXELS} pixels"),
        ));
    }
    Ok(())
}

/// Reads `WIDTHxHEIGHT` (also `WIDTH×HEIGHT`, or a single number for a square) and checks it.
pub fn parse_image_size(text: &str) -> Result<(u32, u32), SceneError> {
    let bad = || {
        invalid(
            "size",
            format!("cannot read '{text}' as WIDTHxHEIGHT (e.g. 1024x768)"),
        )
    };
    let parts: Vec<&str> = text.trim().split(['x', 'X', '×']).collect();
    let (w, h) = match parts.as_slice() {
        [side] => (side.trim(), side.trim()),
        [w, h] => (w.trim(), h.trim()),
        _ => return Err(bad()),
    };
    let w: u32 = w.parse().map_err(|_| bad())?;
    let h: u32 = h.parse().map_err(|_| bad())?;
    check_image_size(w, h)?;
    Ok((w, h))
}

impl Scene {
    /// Checks every value (the parsers and the overrides call it; [`crate::render()`] too).
    pub fn validate(&self) -> Result<(), SceneError> {
        let c = &self.camera;
        check_image_size(c.width, c.height)?;
        if !(1..=MAX_SAMPLES_PER_PIXEL).contains(&self.samples_per_pixel) {
            return Err(invalid(
                "camera.samples_per_pixel",
                format!(
                    "{} is outside 1 ..= {MAX_SAMPLES_PER_PIXEL}",
                    self.samples_per_pixel
                ),
            ));
        }
        for (field, v) in [
            ("camera.position", c.position),
            ("camera.look_at", c.look_at),
            ("camera.up", c.up),
        ] {
            check_coordinates(field, v)?;
        }
        let forward = c.look_at - c.position;
        let reach = c.position.abs().max(c.look_at.abs()).max_element();
        if forward == Vec3::ZERO || forward.abs().max_element() <= 1e-6 * reach {
            return Err(invalid("camera.look_at", "equals the camera position"));
        }
        let Some(up) = c.up.try_normalize() else {
            return Err(invalid("camera.up", "is zero"));
        };
        if forward.normalize().cross(up).length_squared() < 1e-10 {
            return Err(invalid(
                "camera.up",
                format!(
                    "{} is parallel to the view direction (look_at − position)",
                    show(c.up)
                ),
            ));
        }
        match c.projection {
            Projection::Perspective { fov_y_degrees } => {
                if !(MIN_FOV_Y_DEGREES..=MAX_FOV_Y_DEGREES).contains(&fov_y_degrees) {
                    return Err(invalid(
                        "camera.fov_y_degrees",
                        format!(
                            "{fov_y_degrees} is outside [{MIN_FOV_Y_DEGREES}, {MAX_FOV_Y_DEGREES}] degrees"
                        ),
                    ));
                }
            }
            Projection::Orthographic { height } => {
                if !(height.is_finite() && height > 0.0 && height <= MAX_COORDINATE) {
                    return Err(invalid(
                        "camera.ortho_height",
                        format!(
                            "{height} must be a positive number of scene units, at most {MAX_COORDINATE:e}"
                        ),
                    ));
                }
            }
        }
        for (index, light) in self.lights.iter().enumerate() {
            check_light(index, light)?;
        }
        if let Some(environment) = &self.environment {
            check_environment(environment)?;
        }
        let o = &self.object;
        if !(o.scale.is_finite() && o.scale > 0.0 && o.scale <= MAX_COORDINATE) {
            return Err(invalid(
                "object.scale",
                format!(
                    "{} must be positive and at most {MAX_COORDINATE:e}",
                    o.scale
                ),
            ));
        }
        check_coordinates("object.translate", o.translate)?;
        check_coordinates("object.rotate_degrees", o.rotate_degrees)?;
        if !(1..=256).contains(&o.tessellation) {
            return Err(invalid(
                "object.tessellation",
                format!("{} is outside 1 ..= 256", o.tessellation),
            ));
        }
        if !(self.output.exposure.is_finite() && self.output.exposure.abs() <= 64.0) {
            return Err(invalid(
                "output.exposure",
                format!("{} is outside [-64, 64] stops", self.output.exposure),
            ));
        }
        Ok(())
    }
}
