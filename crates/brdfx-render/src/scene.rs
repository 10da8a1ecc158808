//! Scenes: a camera, lights, one object with one material, and output settings; read from TOML
//! and adjusted by the command line's overrides.
//!
//! The file format (every table and every key optional; a missing key takes the value of
//! [`Scene::default_teapot`]; unknown keys are errors):
//!
//! ```toml
//! [camera]
//! position = [0.0, 0.0, 5.0]      # scene units, y-up world
//! look_at = [0.0, 0.0, 0.0]
//! up = [0.0, 1.0, 0.0]
//! fov_y_degrees = 30.0            # vertical field of view, degrees, in (0, 180)
//! # projection = "orthographic"   # then `ortho_height`: the image's height in scene units
//! width = 512                     # pixels, 1 ..= 16384, width·height ≤ 2^28
//! height = 512
//! samples_per_pixel = 1           # 1 ..= 1024; 1 is one sample at each pixel's centre
//!
//! [[light]]
//! kind = "point"                  # or "directional" with `direction` and `irradiance`
//! position = [2.0, 3.0, 4.0]
//! intensity = [10.0, 10.0, 10.0]  # radiant intensity, linear RGB, W/sr
//! # shadows = true                # overrides [output] shadows for this light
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

use crate::camera::{Camera, Projection};
use crate::mesh::{Mesh, MeshError};
use crate::obj::{ObjError, ObjReport, load_obj};
use crate::teapot;
use brdfx_core::models::lookup;
use brdfx_core::params::split_assignment;
use brdfx_core::{Brdf, ModelInfo, ParamError, ParamValue, ParamValues};
use glam::{Affine3A, EulerRot, Quat, Vec3};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// The largest image side accepted, pixels.
pub const MAX_IMAGE_SIDE: u32 = 16384;
/// The largest image area accepted, pixels (2^28).
pub const MAX_IMAGE_PIXELS: u64 = 1 << 28;
/// The largest number of samples per pixel accepted.
pub const MAX_SAMPLES_PER_PIXEL: u32 = 1024;

// The default scene's values, also used for keys a file leaves out.
const DEFAULT_FOV_Y_DEGREES: f32 = 30.0;
const DEFAULT_DIFFUSE: [f32; 3] = [0.5; 3];
const DEFAULT_SPECULAR: [f32; 3] = [1.0; 3];
const DEFAULT_LIGHT_POSITION: [f32; 3] = [3.0, 5.0, 6.0];
const DEFAULT_LIGHT_INTENSITY: [f32; 3] = [80.0; 3];
const DEFAULT_LIGHT_DIRECTION: [f32; 3] = [-0.4, -0.7, -0.6];
const DEFAULT_LIGHT_IRRADIANCE: [f32; 3] = [2.0; 3];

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

/// Which geometry the object is.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshSource {
    /// Newell's teapot (see [`crate::teapot`]).
    Teapot,
    /// A unit UV sphere centred at the origin.
    Sphere,
    /// A unit square in the `xz` plane facing `+y`.
    Plane,
    /// A Wavefront OBJ file.
    Obj(PathBuf),
}

impl MeshSource {
    /// `teapot`, `sphere`, `plane`, or anything else as a path (resolved against `base`).
    pub fn parse(text: &str, base: Option<&Path>) -> MeshSource {
        match text {
            "teapot" => MeshSource::Teapot,
            "sphere" => MeshSource::Sphere,
            "plane" => MeshSource::Plane,
            path => {
                let path = PathBuf::from(path);
                match base {
                    Some(dir) if path.is_relative() => MeshSource::Obj(dir.join(path)),
                    _ => MeshSource::Obj(path),
                }
            }
        }
    }
}

/// The one object of a scene: its mesh and its placement.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    pub mesh: MeshSource,
    /// Uniform scale (the sphere's radius, the plane's half side), > 0.
    pub scale: f32,
    pub translate: Vec3,
    /// Rotations about x, then y, then z, degrees.
    pub rotate_degrees: Vec3,
    /// Teapot: quads per patch side; sphere: `4·tessellation` rings and twice as many
    /// segments; plane: divisions per side. 1 ..= 256.
    pub tessellation: u32,
}

impl Object {
    /// Object-to-world transform: scale, then rotate, then translate.
    pub fn transform(&self) -> Affine3A {
        let r = self.rotate_degrees;
        let rotation = Quat::from_euler(
            EulerRot::ZYX,
            r.z.to_radians(),
            r.y.to_radians(),
            r.x.to_radians(),
        );
        Affine3A::from_scale_rotation_translation(Vec3::splat(self.scale), rotation, self.translate)
    }

    /// The mesh in world space, validated; the OBJ loader's repair report when there is one.
    pub fn build_mesh(&self) -> Result<(Mesh, Option<ObjReport>), SceneError> {
        let level = self.tessellation;
        let (mut mesh, report) = match &self.mesh {
            MeshSource::Teapot => (teapot::teapot(level), None),
            MeshSource::Sphere => (Mesh::sphere(1.0, 8 * level, 4 * level), None),
            MeshSource::Plane => (Mesh::plane(1.0, level), None),
            MeshSource::Obj(path) => {
                let (mesh, report) = load_obj(path).map_err(SceneError::Obj)?;
                (mesh, Some(report))
            }
        };
        mesh.transform(self.transform());
        mesh.validate().map_err(SceneError::Mesh)?;
        Ok((mesh, report))
    }
}

/// The surface: a reflectance model from the registry with its parameter values.
#[derive(Clone, Debug)]
pub struct Material {
    model: &'static ModelInfo,
    values: ParamValues,
    /// The parameters set explicitly, by name, as text (kept across a change of model).
    explicit: BTreeMap<String, String>,
}

impl Material {
    /// The model at its defaults.
    pub fn new(model: &'static ModelInfo) -> Self {
        Self {
            model,
            values: model.defaults(),
            explicit: BTreeMap::new(),
        }
    }

    pub fn model(&self) -> &'static ModelInfo {
        self.model
    }

    /// The validated parameter values.
    pub fn values(&self) -> &ParamValues {
        &self.values
    }

    /// Sets a parameter from text (`"120"`, `"0.5,0.5,0.5"`, `"true"`, an option name).
    pub fn set_param(&mut self, name: &str, text: &str) -> Result<(), SceneError> {
        self.values
            .set_text(name, text)
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))?;
        self.explicit.insert(name.to_string(), text.to_string());
        Ok(())
    }

    /// Sets a colour parameter if the model declares it (`diffuse`, `specular`); ignored
    /// otherwise (e.g. `specular` on Lambert).
    pub fn set_colour_if_present(&mut self, name: &str, rgb: [f32; 3]) -> Result<(), SceneError> {
        if !self.values.has(name) {
            return Ok(());
        }
        self.values
            .set(name, ParamValue::Colour(rgb))
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))?;
        self.explicit.insert(
            name.to_string(),
            format!("{},{},{}", rgb[0], rgb[1], rgb[2]),
        );
        Ok(())
    }

    /// Switches to another model, keeping the explicitly set parameters the new model also
    /// has and accepts; the others are dropped (`n` means nothing to Lambert, and `n = 120`
    /// is out of Beard–Maxwell's range).
    pub fn set_model(&mut self, model: &'static ModelInfo) {
        let explicit = std::mem::take(&mut self.explicit);
        *self = Material::new(model);
        for (name, text) in explicit {
            if self.values.has(&name) {
                // A value the new model refuses is dropped, as documented.
                let _ = self.set_param(&name, &text);
            }
        }
    }

    /// Builds the model.
    pub fn build(&self) -> Result<Box<dyn Brdf>, SceneError> {
        self.model
            .instantiate(&self.values)
            .map_err(|e| SceneError::Param(self.model.id.to_string(), e))
    }
}

impl PartialEq for Material {
    /// Same model id and same values.
    fn eq(&self, other: &Self) -> bool {
        self.model.id == other.model.id && self.values == other.values
    }
}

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
    pub object: Object,
    pub material: Material,
    pub output: OutputSettings,
}

/// Why a scene was refused.
#[derive(Debug)]
pub enum SceneError {
    /// The file could not be read.
    Io(PathBuf, std::io::Error),
    /// The text is not valid TOML or has unknown keys or wrong types.
    Toml(String),
    /// A value is out of range; `field` is its TOML path.
    Invalid {
        field: String,
        reason: String,
    },
    /// The model id is not in the registry.
    UnknownModel(brdfx_core::models::UnknownModel),
    /// A parameter was refused by the model.
    Param(String, ParamError),
    Obj(ObjError),
    Mesh(MeshError),
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Io(path, e) => write!(f, "cannot read scene '{}': {e}", path.display()),
            SceneError::Toml(message) => write!(f, "scene file: {message}"),
            SceneError::Invalid { field, reason } => write!(f, "scene: {field}: {reason}"),
            SceneError::UnknownModel(e) => write!(f, "scene: {e}"),
            SceneError::Param(model, e) => write!(f, "scene: model '{model}': {e}"),
            SceneError::Obj(e) => write!(f, "scene: {e}"),
            SceneError::Mesh(e) => write!(f, "scene: mesh: {e}"),
        }
    }
}

impl std::error::Error for SceneError {}

fn invalid(field: &str, reason: impl Into<String>) -> SceneError {
    SceneError::Invalid {
        field: field.to_string(),
        reason: reason.into(),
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

// ---------------------------------------------------------------------------------------------
// The file format, as serde reads it. Every field is optional; `deny_unknown_fields` turns a
// misspelt key into an error that names it.

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    camera: Option<CameraFile>,
    light: Option<Vec<LightFile>>,
    object: Option<ObjectFile>,
    material: Option<MaterialFile>,
    output: Option<OutputFile>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct CameraFile {
    position: Option<[f32; 3]>,
    look_at: Option<[f32; 3]>,
    up: Option<[f32; 3]>,
    projection: Option<String>,
    fov_y_degrees: Option<f32>,
    ortho_height: Option<f32>,
    width: Option<u32>,
    height: Option<u32>,
    samples_per_pixel: Option<u32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LightFile {
    kind: Option<String>,
    position: Option<[f32; 3]>,
    intensity: Option<[f32; 3]>,
    direction: Option<[f32; 3]>,
    irradiance: Option<[f32; 3]>,
    shadows: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ObjectFile {
    mesh: Option<String>,
    scale: Option<f32>,
    translate: Option<[f32; 3]>,
    rotate_degrees: Option<[f32; 3]>,
    tessellation: Option<u32>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct MaterialFile {
    diffuse: Option<[f32; 3]>,
    specular_model: Option<String>,
    specular: Option<[f32; 3]>,
    params: Option<BTreeMap<String, toml::Value>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct OutputFile {
    exposure: Option<f32>,
    shadows: Option<bool>,
}

/// A TOML parameter value as the text [`ParamValues::set_text`] reads.
fn param_text(name: &str, value: &toml::Value) -> Result<String, SceneError> {
    let field = format!("material.params.{name}");
    let number = |v: &toml::Value| match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    match value {
        toml::Value::Boolean(b) => Ok(b.to_string()),
        toml::Value::String(s) => Ok(s.clone()),
        toml::Value::Array(items) => {
            let numbers: Option<Vec<String>> = items
                .iter()
                .map(|v| number(v).map(|x| x.to_string()))
                .collect();
            numbers
                .map(|n| n.join(","))
                .ok_or_else(|| invalid(&field, "an array must hold numbers"))
        }
        other => number(other)
            .map(|x| x.to_string())
            .ok_or_else(|| invalid(&field, format!("unsupported value {other}"))),
    }
}

fn finite_vec(field: &str, v: [f32; 3]) -> Result<Vec3, SceneError> {
    let v = Vec3::from(v);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(invalid(field, format!("{v} is not finite")))
    }
}

fn radiometric(field: &str, v: [f32; 3]) -> Result<Vec3, SceneError> {
    let v = finite_vec(field, v)?;
    if v.min_element() < 0.0 {
        Err(invalid(field, format!("{v} has a negative channel")))
    } else {
        Ok(v)
    }
}

fn unit_direction(field: &str, v: [f32; 3]) -> Result<Vec3, SceneError> {
    finite_vec(field, v)?
        .try_normalize()
        .ok_or_else(|| invalid(field, "the direction is zero"))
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

    /// Reads a scene file; relative OBJ paths are resolved against its folder.
    pub fn from_file(path: &Path) -> Result<Scene, SceneError> {
        let text =
            std::fs::read_to_string(path).map_err(|e| SceneError::Io(path.to_path_buf(), e))?;
        Self::parse(&text, path.parent())
    }

    /// Reads a scene from TOML text; relative OBJ paths stay relative to the working folder.
    pub fn from_toml_str(text: &str) -> Result<Scene, SceneError> {
        Self::parse(text, None)
    }

    fn parse(text: &str, base: Option<&Path>) -> Result<Scene, SceneError> {
        let file: SceneFile = toml::from_str(text).map_err(|e| SceneError::Toml(e.to_string()))?;
        let mut scene = Scene::default_teapot();

        let cam = file.camera.unwrap_or_default();
        let c = &mut scene.camera;
        if let Some(p) = cam.position {
            c.position = finite_vec("camera.position", p)?;
        }
        if let Some(p) = cam.look_at {
            c.look_at = finite_vec("camera.look_at", p)?;
        }
        if let Some(p) = cam.up {
            c.up = finite_vec("camera.up", p)?;
        }
        let fov = cam.fov_y_degrees.unwrap_or(DEFAULT_FOV_Y_DEGREES);
        c.projection = match cam.projection.as_deref().unwrap_or("perspective") {
            "perspective" => {
                if cam.ortho_height.is_some() {
                    return Err(invalid(
                        "camera.ortho_height",
                        "only used with projection = \"orthographic\"",
                    ));
                }
                Projection::Perspective { fov_y_degrees: fov }
            }
            "orthographic" => Projection::Orthographic {
                // By default the height that frames `look_at` as the field of view would.
                height: cam.ortho_height.unwrap_or_else(|| {
                    2.0 * (c.look_at - c.position).length() * (0.5 * fov.to_radians()).tan()
                }),
            },
            other => {
                return Err(invalid(
                    "camera.projection",
                    format!("'{other}' is not \"perspective\" or \"orthographic\""),
                ));
            }
        };
        if let Some(w) = cam.width {
            c.width = w;
        }
        if let Some(h) = cam.height {
            c.height = h;
        }
        if let Some(spp) = cam.samples_per_pixel {
            scene.samples_per_pixel = spp;
        }

        if let Some(lights) = file.light {
            scene.lights = lights
                .into_iter()
                .enumerate()
                .map(|(i, l)| Self::parse_light(i, l))
                .collect::<Result<_, _>>()?;
        }

        let obj = file.object.unwrap_or_default();
        if let Some(mesh) = obj.mesh {
            scene.object.mesh = MeshSource::parse(&mesh, base);
        }
        if let Some(s) = obj.scale {
            scene.object.scale = s;
        }
        if let Some(t) = obj.translate {
            scene.object.translate = finite_vec("object.translate", t)?;
        }
        if let Some(r) = obj.rotate_degrees {
            scene.object.rotate_degrees = finite_vec("object.rotate_degrees", r)?;
        }
        if let Some(level) = obj.tessellation {
            scene.object.tessellation = level;
        }

        let mat = file.material.unwrap_or_default();
        if let Some(id) = mat.specular_model {
            let model = lookup(&id).map_err(SceneError::UnknownModel)?;
            // The file names its own parameters: start the new model from its defaults.
            scene.material = Material::new(model);
            scene
                .material
                .set_colour_if_present("diffuse", DEFAULT_DIFFUSE)?;
            scene
                .material
                .set_colour_if_present("specular", DEFAULT_SPECULAR)?;
        }
        if let Some(d) = mat.diffuse {
            scene.material.set_colour_if_present("diffuse", d)?;
        }
        if let Some(s) = mat.specular {
            scene.material.set_colour_if_present("specular", s)?;
        }
        for (name, value) in mat.params.unwrap_or_default() {
            let text = param_text(&name, &value)?;
            scene.material.set_param(&name, &text)?;
        }

        let out = file.output.unwrap_or_default();
        if let Some(e) = out.exposure {
            scene.output.exposure = e;
        }
        if let Some(s) = out.shadows {
            scene.output.shadows = s;
        }

        scene.validate()?;
        Ok(scene)
    }

    fn parse_light(index: usize, l: LightFile) -> Result<Light, SceneError> {
        let field = |key: &str| format!("light[{index}].{key}");
        match l.kind.as_deref().unwrap_or("point") {
            "point" => {
                if l.direction.is_some() || l.irradiance.is_some() {
                    return Err(invalid(
                        &field("kind"),
                        "a point light takes `position` and `intensity`, not `direction`/`irradiance`",
                    ));
                }
                Ok(Light::Point {
                    position: finite_vec(
                        &field("position"),
                        l.position.unwrap_or(DEFAULT_LIGHT_POSITION),
                    )?,
                    intensity: radiometric(
                        &field("intensity"),
                        l.intensity.unwrap_or(DEFAULT_LIGHT_INTENSITY),
                    )?,
                    shadows: l.shadows,
                })
            }
            "directional" => {
                if l.position.is_some() || l.intensity.is_some() {
                    return Err(invalid(
                        &field("kind"),
                        "a directional light takes `direction` and `irradiance`, not `position`/`intensity`",
                    ));
                }
                Ok(Light::Directional {
                    direction: unit_direction(
                        &field("direction"),
                        l.direction.unwrap_or(DEFAULT_LIGHT_DIRECTION),
                    )?,
                    irradiance: radiometric(
                        &field("irradiance"),
                        l.irradiance.unwrap_or(DEFAULT_LIGHT_IRRADIANCE),
                    )?,
                    shadows: l.shadows,
                })
            }
            other => Err(invalid(
                &field("kind"),
                format!("'{other}' is not \"point\" or \"directional\""),
            )),
        }
    }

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
        let forward = c.look_at - c.position;
        if !c.position.is_finite() || !c.look_at.is_finite() || !c.up.is_finite() {
            return Err(invalid("camera", "position, look_at and up must be finite"));
        }
        if forward.length_squared() < 1e-12 {
            return Err(invalid("camera.look_at", "equals the camera position"));
        }
        if forward.normalize().cross(c.up).length_squared() < 1e-10 {
            return Err(invalid(
                "camera.up",
                "is zero or parallel to the view direction",
            ));
        }
        match c.projection {
            Projection::Perspective { fov_y_degrees } => {
                if !(fov_y_degrees > 0.0 && fov_y_degrees < 179.0) {
                    return Err(invalid(
                        "camera.fov_y_degrees",
                        format!("{fov_y_degrees} is outside (0, 179)"),
                    ));
                }
            }
            Projection::Orthographic { height } => {
                if !(height.is_finite() && height > 0.0) {
                    return Err(invalid(
                        "camera.ortho_height",
                        format!("{height} must be a positive number of scene units"),
                    ));
                }
            }
        }
        let o = &self.object;
        if !(o.scale.is_finite() && o.scale > 0.0) {
            return Err(invalid(
                "object.scale",
                format!("{} must be positive", o.scale),
            ));
        }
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
    fn reads_the_issue_example() {
        let scene = Scene::from_toml_str(ISSUE_SCENE).unwrap();
        assert_eq!(scene.object.mesh, MeshSource::Sphere);
        assert_eq!(scene.material.model().id, "f416");
        assert_eq!(scene.material.values().float("n"), 120.0);
        assert_eq!(scene.camera.position, Vec3::new(0.0, 0.0, 5.0));
        assert_eq!(
            scene.lights,
            vec![Light::Point {
                position: Vec3::new(2.0, 3.0, 4.0),
                intensity: Vec3::splat(10.0),
                shadows: None
            }]
        );
    }

    #[test]
    fn empty_file_is_the_default_teapot() {
        assert_eq!(Scene::from_toml_str("").unwrap(), Scene::default_teapot());
        Scene::default_teapot().validate().unwrap();
    }

    #[test]
    fn errors_are_clear() {
        let cases = [
            ("[camera]\nwidht = 3\n", "widht"),
            ("[camera]\nwidth = 0\n", "at least 1"),
            ("[camera]\nwidth = 20000\n", "at most"),
            ("[camera]\nwidth = -4\n", "width"),
            (
                "[material]\nspecular_model = \"nope\"\n",
                "unknown model 'nope'",
            ),
            ("[material]\nparams = { q = 1 }\n", "no parameter 'q'"),
            ("[material]\nparams = { n = -5 }\n", "outside"),
            ("[material]\ndiffuse = [2.0, 0.0, 0.0]\n", "diffuse"),
            ("[[light]]\nkind = \"spot\"\n", "spot"),
            ("[[light]]\nintensity = [1.0, -1.0, 1.0]\n", "negative"),
            ("[camera]\nprojection = \"fisheye\"\n", "fisheye"),
            ("[camera]\nlook_at = [0.0, 1.5, 4.6]\n", "equals"),
            ("[object]\nscale = 0.0\n", "positive"),
            ("[camera]\nsamples_per_pixel = 0\n", "samples_per_pixel"),
            ("[output]\nexposure = nan\n", "exposure"),
            ("not toml at all [", "scene file"),
        ];
        for (text, needle) in cases {
            let err = Scene::from_toml_str(text).unwrap_err().to_string();
            assert!(err.contains(needle), "{text:?} gave {err:?}");
        }
    }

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
    fn orthographic_and_directional() {
        let scene = Scene::from_toml_str(
            "[camera]\nprojection = \"orthographic\"\northo_height = 3.0\n\
             [[light]]\nkind = \"directional\"\ndirection = [0.0, -2.0, 0.0]\nirradiance = [1.0, 1.0, 1.0]\nshadows = true\n",
        )
        .unwrap();
        assert_eq!(
            scene.camera.projection,
            Projection::Orthographic { height: 3.0 }
        );
        assert!(scene.lights[0].casts_shadows(false));
        match scene.lights[0] {
            Light::Directional { direction, .. } => assert_eq!(direction, Vec3::NEG_Y),
            _ => panic!("not directional"),
        }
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
