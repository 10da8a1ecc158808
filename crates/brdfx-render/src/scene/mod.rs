//! Scenes: a camera, lights, one object with one material, and output settings; read from TOML
//! and adjusted by the command line's overrides.
//!
//! The file format (every table and every key optional; a missing key takes the value of
//! [`Scene::default_teapot`]; unknown keys are errors):
//!
//! ```toml
//! [camera]
//! position = [0.0, 0.0, 5.0]      # scene units, y-up world; every coordinate within ±1e15
//! look_at = [0.0, 0.0, 0.0]
//! up = [0.0, 1.0, 0.0]
//! fov_y_degrees = 30.0            # vertical field of view, degrees, in [0.001, 179]
//! # projection = "orthographic"   # then `ortho_height`: the image's height in scene units
//! width = 512                     # pixels, 1 ..= 16384, width·height ≤ 2^28
//! height = 512
//! samples_per_pixel = 1           # 1 ..= 65536; 1 is one sample at each pixel's centre
//!
//! [[light]]
//! kind = "point"                  # or "directional" with `direction` and `irradiance`
//! position = [2.0, 3.0, 4.0]
//! intensity = [10.0, 10.0, 10.0]  # radiant intensity, linear RGB, W/sr, each in [0, 1e15]
//! # shadows = true                # overrides [output] shadows for this light
//!
//! [[light]]                       # at most one environment light per scene, one of:
//! kind = "sky"                    # the built-in analytic sky (environment::sky), keys:
//! # zenith = [0.10, 0.20, 0.45]   #   radiances W·m⁻²·sr⁻¹, each in [0, 1e15]
//! # horizon = [0.70, 0.75, 0.80]
//! # ground = [0.12, 0.10, 0.08]
//! # sun_radiance = [2000.0, 1900.0, 1700.0]
//! # sun_elevation_degrees = 35.0  #   [-90, 90] above the horizon
//! # sun_azimuth_degrees = 150.0   #   [-360, 360]: 0 towards −Z, 90 towards +X
//! # sun_radius_degrees = 1.5      #   [0, 90]
//! # kind = "environment"          # an equirectangular image: file = "sky.exr" (.exr, .hdr,
//! #                               #   .pfm; relative to the scene file's folder)
//! # kind = "constant"             # radiance = [1.0, 1.0, 1.0] from every direction
//! # rotation_degrees = 0.0        # sky and file: turn about +Y (right-hand), [-360, 360]
//! # scale = 1.0                   # every kind: radiance multiplier, [0, 1e15]
//! # shadows = true                # as for the other lights
//!
//! [object]
//! mesh = "sphere"                 # "teapot", "sphere", "plane", or a path to an .obj
//! scale = 1.0                     # uniform; the sphere's radius, the plane's half side
//! translate = [0.0, 0.0, 0.0]
//! rotate_degrees = [0.0, 0.0, 0.0]  # about x, then y, then z
//! tessellation = 16               # teapot: quads per patch side; sphere: 4× rings
//!
//! [material]
//! diffuse = [0.5, 0.5, 0.5]       # the model's `diffuse` parameter, where it has one
//! specular_model = "f416"         # any id of brdfx_core::models::REGISTRY
//! specular = [1.0, 1.0, 1.0]      # the model's `specular` parameter, where it has one
//! params = { n = 120.0 }          # any parameter of the model, by name
//!
//! [output]
//! exposure = 0.0                  # stops, for the 8-bit image only
//! shadows = false                 # shadows from every light
//! ```
//!
//! A directional light's `direction` is the way its light travels (so `[0, -1, 0]` shines
//! straight down) and its `irradiance` (W/m², linear RGB) is measured on a surface facing it.
//! A relative `.obj` path is resolved against the scene file's folder.
//!
//! An environment light sends radiance from infinitely far in every direction, also seen
//! behind the object. The world's up axis is `+Y`; an image's `(u, v)` maps to directions as
//! [`crate::environment::map`] documents (`u = 0.5` is `−Z`, `u = 0.75` is `+X`, `v = 0` the
//! zenith).

mod error;
mod file;
mod light;
mod material;
mod object;
mod validation;

pub use error::SceneError;
pub use file::MAX_SCENE_BYTES;
pub use light::Light;
pub use material::Material;
pub use object::{MeshSource, Object, SuppliedFile};
pub use validation::{
    MAX_COORDINATE, MAX_FOV_Y_DEGREES, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE, MAX_RADIOMETRIC,
    MAX_SAMPLES_PER_PIXEL, MIN_FOV_Y_DEGREES, check_image_size, parse_image_size,
};

use crate::camera::{Camera, Projection};
use crate::environment::Environment;
use crate::teapot;
use brdfx_core::models::lookup;
use brdfx_core::params::split_assignment;
use error::invalid;
use glam::Vec3;

// The default scene's values, also used for keys a file leaves out.
const DEFAULT_FOV_Y_DEGREES: f32 = 30.0;
const DEFAULT_DIFFUSE: [f32; 3] = [0.5; 3];
const DEFAULT_SPECULAR: [f32; 3] = [1.0; 3];
const DEFAULT_LIGHT_POSITION: [f32; 3] = [3.0, 5.0, 6.0];
const DEFAULT_LIGHT_INTENSITY: [f32; 3] = [80.0; 3];
const DEFAULT_LIGHT_DIRECTION: [f32; 3] = [-0.4, -0.7, -0.6];
const DEFAULT_LIGHT_IRRADIANCE: [f32; 3] = [2.0; 3];

/// How the result is written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputSettings {
    /// Stops applied (as `2^exposure`) before 8-bit encoding; float outputs ignore it.
    pub exposure: f32,
    /// Shadows from every light that does not say otherwise.
    pub shadows: bool,
}

/// A complete, validated scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub camera: Camera,
    /// Samples per pixel, 1 ..= [`MAX_SAMPLES_PER_PIXEL`].
    pub samples_per_pixel: u32,
    pub lights: Vec<Light>,
    /// The environment light, at most one (see [`crate::environment`]).
    pub environment: Option<Environment>,
    pub object: Object,
    pub material: Material,
    pub output: OutputSettings,
}

impl Default for Scene {
    fn default() -> Self {
        Self::default_teapot()
    }
}

impl Scene {
    /// The paper's Fig. 9 setting: the teapot seen from slightly above with `f_416` at its
    /// default `n = 120`, a grey diffuse term and a white highlight from one point light, on black.
    pub fn default_teapot() -> Scene {
        let model = lookup("f416").expect("f416 is registered");
        let mut material = Material::new(model);
        material
            .set_colour_if_present("diffuse", DEFAULT_DIFFUSE)
            .and_then(|_| material.set_colour_if_present("specular", DEFAULT_SPECULAR))
            .expect("the default material is valid");
        Scene {
            camera: Camera {
                position: Vec3::new(0.0, 1.5, 4.6),
                look_at: Vec3::new(0.0, 0.0, 0.0),
                up: Vec3::Y,
                projection: Projection::Perspective {
                    fov_y_degrees: DEFAULT_FOV_Y_DEGREES,
                },
                width: 512,
                height: 512,
            },
            samples_per_pixel: 1,
            lights: vec![Light::Point {
                position: Vec3::from(DEFAULT_LIGHT_POSITION),
                intensity: Vec3::from(DEFAULT_LIGHT_INTENSITY),
                shadows: None,
            }],
            environment: None,
            object: Object {
                mesh: MeshSource::Teapot,
                scale: 1.0,
                translate: Vec3::ZERO,
                rotate_degrees: Vec3::ZERO,
                tessellation: teapot::DEFAULT_LEVEL,
            },
            material,
            output: OutputSettings {
                exposure: 0.0,
                shadows: false,
            },
        }
    }

    // --- Overrides, as the command line applies them. -------------------------------------

    /// Replaces the model (see [`Material::set_model`]).
    pub fn set_model(&mut self, id: &str) -> Result<(), SceneError> {
        let model = lookup(id).map_err(SceneError::UnknownModel)?;
        self.material.set_model(model);
        Ok(())
    }

    /// Sets a model parameter from text, e.g. `("n", "120")`.
    pub fn set_param(&mut self, name: &str, text: &str) -> Result<(), SceneError> {
        self.material.set_param(name, text)
    }

    /// Sets a parameter from `NAME=VALUE` text (the CLI's `--set`).
    pub fn set_param_assignment(&mut self, assignment: &str) -> Result<(), SceneError> {
        let (name, value) = split_assignment(assignment)
            .ok_or_else(|| invalid("set", format!("'{assignment}' is not NAME=VALUE")))?;
        self.set_param(name, value)
    }

    /// Replaces the mesh: `teapot`, `sphere`, `plane` or an OBJ path (relative to the
    /// working folder).
    pub fn set_mesh(&mut self, text: &str) {
        self.object.mesh = MeshSource::parse(text, None);
    }

    /// Sets the image size, refusing zero or absurd sizes.
    pub fn set_size(&mut self, width: u32, height: u32) -> Result<(), SceneError> {
        check_image_size(width, height)?;
        self.camera.width = width;
        self.camera.height = height;
        Ok(())
    }

    /// Sets the samples per pixel (1 ..= [`MAX_SAMPLES_PER_PIXEL`]).
    pub fn set_samples_per_pixel(&mut self, spp: u32) -> Result<(), SceneError> {
        let old = self.samples_per_pixel;
        self.samples_per_pixel = spp;
        self.validate()
            .inspect_err(|_| self.samples_per_pixel = old)
    }
}

/// The example scene of the issue that asked for this renderer, verbatim (for tests).
#[cfg(test)]
pub(crate) const ISSUE_SCENE: &str = r#"
[camera]
position = [0.0, 0.0, 5.0]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 1.0, 0.0]
fov_y_degrees = 30.0
width = 512
height = 512
samples_per_pixel = 1

[[light]]
kind = "point"
position = [2.0, 3.0, 4.0]
intensity = [10.0, 10.0, 10.0]

[object]
mesh = "sphere"
scale = 1.0

[material]
diffuse = [0.5, 0.5, 0.5]
specular_model = "f416"
specular = [1.0, 1.0, 1.0]
params = { n = 120.0 }

[output]
exposure = 0.0
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides() {
        let mut scene = Scene::default_teapot();
        scene.set_model("lambert").unwrap();
        assert_eq!(scene.material.model().id, "lambert");
        assert_eq!(scene.material.values().colour("diffuse"), Vec3::splat(0.5));
        scene.set_model("blinn").unwrap();
        scene.set_param_assignment("n=40").unwrap();
        assert_eq!(scene.material.values().float("n"), 40.0);
        assert!(scene.set_param("n", "abc").is_err());
        assert!(scene.set_model("unknown").is_err());
        assert!(scene.set_size(0, 10).is_err());
        assert!(scene.set_size(100_000, 10).is_err());
        scene.set_size(64, 32).unwrap();
        assert!(scene.set_samples_per_pixel(0).is_err());
        assert_eq!(scene.samples_per_pixel, 1);
        scene.set_samples_per_pixel(4).unwrap();
        scene.set_mesh("sphere");
        assert_eq!(scene.object.mesh, MeshSource::Sphere);
        assert_eq!(parse_image_size("1024x768").unwrap(), (1024, 768));
        assert!(parse_image_size("0x5").is_err());
        assert!(parse_image_size("wide").is_err());
    }

    #[test]
    fn meshes_build() {
        for mesh in ["teapot", "sphere", "plane"] {
            let mut scene = Scene::default_teapot();
            scene.set_mesh(mesh);
            scene.object.tessellation = 4;
            scene.object.build_mesh().unwrap();
        }
    }
}
