//! Image-based lighting: the environment a scene may have (at most one), as the scene file
//! describes it ([`Environment`]), and as the renderer uses it ([`EnvironmentMap`]: texels,
//! rotation and the sampling distribution, in plain arrays of `f32` that a GPU port can
//! upload; the conventions are in [`map`]).
//!
//! Sources: an equirectangular image file ([`file`]: `.exr`, `.hdr`, `.pfm`), a constant
//! radiance, or the built-in analytic [`sky`]. Every source is turned into the same
//! latitude–longitude map, so lookup and sampling have one implementation.

pub mod file;
pub mod map;
pub mod sky;

pub use file::{EnvironmentFileError, EnvironmentImage, read_environment_image};
pub use map::{EnvironmentMap, EnvironmentSample, direction_to_uv, luminance, uv_to_direction};
pub use sky::Sky;

use crate::scene::MAX_RADIOMETRIC;
use glam::Vec3;
use std::path::PathBuf;

/// Where an environment's radiance comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum EnvironmentSource {
    /// An equirectangular image (path resolved against the scene file's folder).
    File(PathBuf),
    /// The same radiance (W·m⁻²·sr⁻¹, linear RGB) from every direction.
    Constant(Vec3),
    /// The built-in analytic sky.
    Sky(Sky),
}

/// An environment light as the scene describes it: radiance arriving from infinitely far in
/// every direction, `scale` times the source's, the source turned by `rotation_degrees` about
/// the world's up axis `+Y` (right-hand rule).
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    pub source: EnvironmentSource,
    pub rotation_degrees: f32,
    pub scale: f32,
    /// Per-light shadow switch; `None` follows the scene's `[output] shadows`.
    pub shadows: Option<bool>,
}

impl Environment {
    /// The environment of a source, unturned and unscaled.
    pub fn new(source: EnvironmentSource) -> Self {
        Self {
            source,
            rotation_degrees: 0.0,
            scale: 1.0,
            shadows: None,
        }
    }

    /// The map the renderer samples: the file read (see [`file`]), the sky baked, or a
    /// constant map.
    pub fn build(&self) -> Result<EnvironmentMap, EnvironmentFileError> {
        let rotation = self.rotation_degrees.to_radians();
        Ok(match &self.source {
            EnvironmentSource::File(path) => {
                let image = read_environment_image(path)?;
                let texels: Vec<Vec3> = image.texels.into_iter().map(|c| c * self.scale).collect();
                if let Some(k) = texels
                    .iter()
                    .position(|c| c.max_element() > MAX_RADIOMETRIC)
                {
                    return Err(EnvironmentFileError::Format(
                        path.clone(),
                        format!(
                            "texel {k} times scale {} is {}, beyond {MAX_RADIOMETRIC:e} W·m⁻²·sr⁻¹",
                            self.scale, texels[k]
                        ),
                    ));
                }
                EnvironmentMap::new(image.width, image.height, texels, rotation)
            }
            EnvironmentSource::Constant(radiance) => {
                EnvironmentMap::constant(*radiance * self.scale)
            }
            EnvironmentSource::Sky(sky) => sky.bake(self.scale, rotation),
        })
    }
}
