//! The TOML scene format as serde reads it, and its translation into a validated [`Scene`]
//! (the format is documented in [the module above](super)).

use super::error::{SceneError, TextPosition, invalid};
use super::{
    DEFAULT_DIFFUSE, DEFAULT_FOV_Y_DEGREES, DEFAULT_LIGHT_DIRECTION, DEFAULT_LIGHT_INTENSITY,
    DEFAULT_LIGHT_IRRADIANCE, DEFAULT_LIGHT_POSITION, DEFAULT_SPECULAR, Light, Material,
    MeshSource, Scene,
};
use crate::camera::Projection;
use crate::environment::{Environment, EnvironmentSource, Sky};
use brdfx_core::models::lookup;
use glam::Vec3;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The largest scene file read, bytes (a scene of 100 000 lights is about 10 MiB).
pub const MAX_SCENE_BYTES: u64 = 64 << 20;

/// Exactly three numbers, `[x, y, z]`: a longer or shorter array is an error that names its
/// length (serde's `[f32; 3]` would ignore a fourth value).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Xyz([f32; 3]);

impl<'de> Deserialize<'de> for Xyz {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let values = Vec::<f32>::deserialize(deserializer)?;
        <[f32; 3]>::try_from(values.as_slice())
            .map(Xyz)
            .map_err(|_| serde::de::Error::invalid_length(values.len(), &"3 numbers [x, y, z]"))
    }
}

/// How much of the line at a TOML error a message quotes, characters.
const QUOTED_CHARS: usize = 60;

/// The 1-based line and column of byte `offset` of `text`.
fn line_and_column(text: &str, offset: usize) -> (usize, usize) {
    let mut end = offset.min(text.len());
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    let before = &text[..end];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (
        1 + before.matches('\n').count(),
        1 + before[line_start..].chars().count(),
    )
}

/// A TOML reader's error as one line with its position (its own text spans several lines,
/// with a quote of the input).
fn toml_error(text: &str, error: &toml::de::Error) -> SceneError {
    let at = error.span().map(|span| {
        let (line, column) = line_and_column(text, span.start);
        TextPosition {
            file: None,
            line,
            column,
        }
    });
    let mut message = error.message().trim().replace('\n', "; ");
    if let Some(at) = &at {
        let line = text.lines().nth(at.line - 1).unwrap_or("").trim();
        if !line.is_empty() {
            let quoted: String = line.chars().take(QUOTED_CHARS).collect();
            let more = if line.chars().count() > QUOTED_CHARS {
                "…"
            } else {
                ""
            };
            message = format!("{message}: `{quoted}{more}`");
        }
    }
    SceneError::Toml { at, message }
}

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
    position: Option<Xyz>,
    look_at: Option<Xyz>,
    up: Option<Xyz>,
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
    position: Option<Xyz>,
    intensity: Option<Xyz>,
    direction: Option<Xyz>,
    irradiance: Option<Xyz>,
    shadows: Option<bool>,
    // Environment lights.
    file: Option<String>,
    radiance: Option<Xyz>,
    rotation_degrees: Option<f32>,
    scale: Option<f32>,
    // The analytic sky.
    zenith: Option<Xyz>,
    horizon: Option<Xyz>,
    ground: Option<Xyz>,
    sun_radiance: Option<Xyz>,
    sun_elevation_degrees: Option<f32>,
    sun_azimuth_degrees: Option<f32>,
    sun_radius_degrees: Option<f32>,
}

impl LightFile {
    /// The keys this entry sets, besides `kind`.
    fn keys(&self) -> Vec<&'static str> {
        let set = [
            ("position", self.position.is_some()),
            ("intensity", self.intensity.is_some()),
            ("direction", self.direction.is_some()),
            ("irradiance", self.irradiance.is_some()),
            ("shadows", self.shadows.is_some()),
            ("file", self.file.is_some()),
            ("radiance", self.radiance.is_some()),
            ("rotation_degrees", self.rotation_degrees.is_some()),
            ("scale", self.scale.is_some()),
            ("zenith", self.zenith.is_some()),
            ("horizon", self.horizon.is_some()),
            ("ground", self.ground.is_some()),
            ("sun_radiance", self.sun_radiance.is_some()),
            (
                "sun_elevation_degrees",
                self.sun_elevation_degrees.is_some(),
            ),
            ("sun_azimuth_degrees", self.sun_azimuth_degrees.is_some()),
            ("sun_radius_degrees", self.sun_radius_degrees.is_some()),
        ];
        set.iter().filter(|(_, s)| *s).map(|(k, _)| *k).collect()
    }
}

/// The keys each kind of light takes, besides `kind`.
const POINT_KEYS: &[&str] = &["position", "intensity", "shadows"];
const DIRECTIONAL_KEYS: &[&str] = &["direction", "irradiance", "shadows"];
const ENVIRONMENT_KEYS: &[&str] = &["file", "rotation_degrees", "scale", "shadows"];
const CONSTANT_KEYS: &[&str] = &["radiance", "scale", "shadows"];
const SKY_KEYS: &[&str] = &[
    "zenith",
    "horizon",
    "ground",
    "sun_radiance",
    "sun_elevation_degrees",
    "sun_azimuth_degrees",
    "sun_radius_degrees",
    "rotation_degrees",
    "scale",
    "shadows",
];

/// One `[[light]]` entry: a light of [`Scene::lights`] or the scene's environment.
enum ParsedLight {
    Light(Light),
    Environment(Environment),
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ObjectFile {
    mesh: Option<String>,
    scale: Option<f32>,
    translate: Option<Xyz>,
    rotate_degrees: Option<Xyz>,
    tessellation: Option<u32>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct MaterialFile {
    diffuse: Option<Xyz>,
    specular_model: Option<String>,
    specular: Option<Xyz>,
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

fn unit_direction(field: &str, v: [f32; 3]) -> Result<Vec3, SceneError> {
    finite_vec(field, v)?
        .try_normalize()
        .ok_or_else(|| invalid(field, "the direction is zero"))
}

impl Scene {
    /// Reads a scene file; relative OBJ paths are resolved against its folder.
    pub fn from_file(path: &Path) -> Result<Scene, SceneError> {
        let text =
            brdfx_io::read_text_capped(path, MAX_SCENE_BYTES, "scene").map_err(SceneError::Read)?;
        Self::parse(&text, path.parent()).map_err(|error| match error {
            SceneError::Toml { at, message } => SceneError::Toml {
                at: at.map(|at| TextPosition {
                    file: Some(path.to_path_buf()),
                    ..at
                }),
                message,
            },
            error => SceneError::InFile {
                path: path.to_path_buf(),
                error: Box::new(error),
            },
        })
    }

    /// Reads a scene from TOML text; relative OBJ paths stay relative to the working folder.
    pub fn from_toml_str(text: &str) -> Result<Scene, SceneError> {
        Self::parse(text, None)
    }

    fn parse(text: &str, base: Option<&Path>) -> Result<Scene, SceneError> {
        let file: SceneFile = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
        let mut scene = Scene::default_teapot();

        let cam = file.camera.unwrap_or_default();
        let c = &mut scene.camera;
        if let Some(p) = cam.position {
            c.position = finite_vec("camera.position", p.0)?;
        }
        if let Some(p) = cam.look_at {
            c.look_at = finite_vec("camera.look_at", p.0)?;
        }
        if let Some(p) = cam.up {
            c.up = finite_vec("camera.up", p.0)?;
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
            scene.lights.clear();
            let mut environment_index = None;
            for (i, l) in lights.into_iter().enumerate() {
                match Self::parse_light(i, l, base)? {
                    ParsedLight::Light(light) => scene.lights.push(light),
                    ParsedLight::Environment(environment) => {
                        if let Some(first) = environment_index {
                            return Err(invalid(
                                &format!("light[{i}].kind"),
                                format!(
                                    "a scene has at most one environment light (light[{first}] is one)"
                                ),
                            ));
                        }
                        environment_index = Some(i);
                        scene.environment = Some(environment);
                    }
                }
            }
        }

        let obj = file.object.unwrap_or_default();
        if let Some(mesh) = obj.mesh {
            scene.object.mesh = MeshSource::parse(&mesh, base);
        }
        if let Some(s) = obj.scale {
            scene.object.scale = s;
        }
        if let Some(t) = obj.translate {
            scene.object.translate = finite_vec("object.translate", t.0)?;
        }
        if let Some(r) = obj.rotate_degrees {
            scene.object.rotate_degrees = finite_vec("object.rotate_degrees", r.0)?;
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
            scene.material.set_colour_if_present("diffuse", d.0)?;
        }
        if let Some(s) = mat.specular {
            scene.material.set_colour_if_present("specular", s.0)?;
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

    fn parse_light(
        index: usize,
        l: LightFile,
        base: Option<&Path>,
    ) -> Result<ParsedLight, SceneError> {
        let field = |key: &str| format!("light[{index}].{key}");
        let kind = l.kind.clone().unwrap_or_else(|| "point".to_string());
        let allowed = match kind.as_str() {
            "point" => POINT_KEYS,
            "directional" => DIRECTIONAL_KEYS,
            "environment" => ENVIRONMENT_KEYS,
            "constant" => CONSTANT_KEYS,
            "sky" => SKY_KEYS,
            other => {
                return Err(invalid(
                    &field("kind"),
                    format!(
                        "'{other}' is not \"point\", \"directional\", \"environment\", \"constant\" or \"sky\""
                    ),
                ));
            }
        };
        if let Some(key) = l.keys().into_iter().find(|k| !allowed.contains(k)) {
            return Err(invalid(
                &field(key),
                format!(
                    "does not apply to a {kind} light (it takes {})",
                    allowed.join(", ")
                ),
            ));
        }
        let colour = |key: &str, v: Option<Xyz>, default: Vec3| -> Result<Vec3, SceneError> {
            v.map_or(Ok(default), |v| finite_vec(&field(key), v.0))
        };
        let environment = |source: EnvironmentSource| {
            ParsedLight::Environment(Environment {
                source,
                rotation_degrees: l.rotation_degrees.unwrap_or(0.0),
                scale: l.scale.unwrap_or(1.0),
                shadows: l.shadows,
            })
        };
        Ok(match kind.as_str() {
            "point" => ParsedLight::Light(Light::Point {
                position: finite_vec(
                    &field("position"),
                    l.position.map_or(DEFAULT_LIGHT_POSITION, |v| v.0),
                )?,
                intensity: finite_vec(
                    &field("intensity"),
                    l.intensity.map_or(DEFAULT_LIGHT_INTENSITY, |v| v.0),
                )?,
                shadows: l.shadows,
            }),
            "directional" => ParsedLight::Light(Light::Directional {
                direction: unit_direction(
                    &field("direction"),
                    l.direction.map_or(DEFAULT_LIGHT_DIRECTION, |v| v.0),
                )?,
                irradiance: finite_vec(
                    &field("irradiance"),
                    l.irradiance.map_or(DEFAULT_LIGHT_IRRADIANCE, |v| v.0),
                )?,
                shadows: l.shadows,
            }),
            "environment" => {
                let Some(file) = &l.file else {
                    return Err(invalid(
                        &field("file"),
                        "an environment light needs `file` (an equirectangular .exr, .hdr or .pfm)",
                    ));
                };
                let path = Path::new(file);
                let path = match base {
                    Some(base) if path.is_relative() => base.join(path),
                    _ => path.to_path_buf(),
                };
                environment(EnvironmentSource::File(path))
            }
            "constant" => environment(EnvironmentSource::Constant(colour(
                "radiance",
                l.radiance,
                Vec3::ONE,
            )?)),
            _ => {
                let d = Sky::default();
                environment(EnvironmentSource::Sky(Sky {
                    zenith: colour("zenith", l.zenith, d.zenith)?,
                    horizon: colour("horizon", l.horizon, d.horizon)?,
                    ground: colour("ground", l.ground, d.ground)?,
                    sun_radiance: colour("sun_radiance", l.sun_radiance, d.sun_radiance)?,
                    sun_elevation_degrees: l
                        .sun_elevation_degrees
                        .unwrap_or(d.sun_elevation_degrees),
                    sun_azimuth_degrees: l.sun_azimuth_degrees.unwrap_or(d.sun_azimuth_degrees),
                    sun_radius_degrees: l.sun_radius_degrees.unwrap_or(d.sun_radius_degrees),
                }))
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::ISSUE_SCENE;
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
            ("not toml at all [", "scene, line 1"),
            (
                "[camera]\nposition = [0.0, 1.0, 5.0, 7.0]\n",
                "scene, line 2, column 12: invalid length 4, expected 3 numbers [x, y, z]",
            ),
            ("[[light]]\nposition = [1.0, 2.0]\n", "invalid length 2"),
            (
                "[[light]]\nintensity = [3e38, 3e38, 3e38]\n",
                "exceeds 1e15 W/sr",
            ),
            (
                "[[light]]\nkind = \"directional\"\nirradiance = [1e16, 0, 0]\n",
                "light[0].irradiance",
            ),
            (
                "[camera]\nfov_y_degrees = 1e-30\n",
                "outside [0.001, 179] degrees",
            ),
            ("[camera]\nfov_y_degrees = 179.5\n", "camera.fov_y_degrees"),
            (
                "[camera]\nposition = [1e30, 0.0, 0.0]\n",
                "[1e30, 0.0, 0.0] is beyond ±1e15",
            ),
            ("[camera]\nup = [0.0, 0.0, 0.0]\n", "camera.up: is zero"),
            ("[camera]\nup = [0.0, 1.5, 4.6]\n", "parallel"),
            ("[object]\nscale = 1e20\n", "object.scale"),
        ];
        for (text, needle) in cases {
            let err = Scene::from_toml_str(text).unwrap_err().to_string();
            assert!(err.contains(needle), "{text:?} gave {err:?}");
        }
    }

    #[test]
    fn environment_lights() {
        let scene = Scene::from_toml_str(
            "[[light]]\nkind = \"sky\"\nsun_elevation_degrees = 20.0\nscale = 0.5\n\
             [[light]]\nkind = \"directional\"\n",
        )
        .unwrap();
        assert_eq!(scene.lights.len(), 1, "the sky is not among the lights");
        let env = scene.environment.unwrap();
        assert_eq!(env.scale, 0.5);
        match env.source {
            EnvironmentSource::Sky(sky) => {
                assert_eq!(sky.sun_elevation_degrees, 20.0);
                assert_eq!(sky.zenith, Sky::default().zenith);
            }
            other => panic!("{other:?}"),
        }
        let scene =
            Scene::from_toml_str("[[light]]\nkind = \"constant\"\nradiance = [1, 2, 3]\n").unwrap();
        assert_eq!(
            scene.environment.unwrap().source,
            EnvironmentSource::Constant(Vec3::new(1.0, 2.0, 3.0))
        );
        let scene = Scene::parse(
            "[[light]]\nkind = \"environment\"\nfile = \"maps/sky.exr\"\nrotation_degrees = 90\n",
            Some(Path::new("/scenes")),
        )
        .unwrap();
        let env = scene.environment.unwrap();
        assert_eq!(env.rotation_degrees, 90.0);
        assert_eq!(
            env.source,
            EnvironmentSource::File(Path::new("/scenes/maps/sky.exr").to_path_buf())
        );
        assert!(Scene::from_toml_str("").unwrap().environment.is_none());
    }

    #[test]
    fn environment_errors_are_clear() {
        let cases = [
            (
                "[[light]]\nkind = \"sky\"\n[[light]]\nkind = \"constant\"\n",
                "light[1].kind: a scene has at most one environment light (light[0] is one)",
            ),
            (
                "[[light]]\nkind = \"environment\"\n",
                "light[0].file: an environment light needs",
            ),
            (
                "[[light]]\nkind = \"constant\"\nfile = \"a.exr\"\n",
                "light[0].file: does not apply to a constant light",
            ),
            (
                "[[light]]\nkind = \"point\"\nscale = 2.0\n",
                "light[0].scale: does not apply to a point light",
            ),
            (
                "[[light]]\nkind = \"sky\"\nradiance = [1, 1, 1]\n",
                "light[0].radiance",
            ),
            (
                "[[light]]\nkind = \"constant\"\nradiance = [1, -1, 1]\n",
                "negative",
            ),
            (
                "[[light]]\nkind = \"constant\"\nradiance = [1, nan, 1]\n",
                "not finite",
            ),
            (
                "[[light]]\nkind = \"constant\"\nradiance = [1e10, 1, 1]\nscale = 1e10\n",
                "after `scale`",
            ),
            (
                "[[light]]\nkind = \"sky\"\nscale = -1\n",
                "environment.scale: -1 is outside",
            ),
            (
                "[[light]]\nkind = \"sky\"\nrotation_degrees = inf\n",
                "environment.rotation_degrees",
            ),
            (
                "[[light]]\nkind = \"sky\"\nsun_elevation_degrees = 91\n",
                "sun_elevation_degrees",
            ),
            (
                "[[light]]\nkind = \"sky\"\nsun_radius_degrees = -1\n",
                "sun_radius_degrees",
            ),
            (
                "[[light]]\nkind = \"sky\"\nsun_radiance = [1e16, 0, 0]\n",
                "sun_radiance",
            ),
            ("[[light]]\nkind = \"sky\"\nturbidity = 3\n", "turbidity"),
        ];
        for (text, needle) in cases {
            let err = Scene::from_toml_str(text).unwrap_err().to_string();
            assert!(err.contains(needle), "{text:?} gave {err:?}");
            assert_eq!(err.lines().count(), 1);
        }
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
    fn far_cameras_and_tiny_up_vectors_are_judged_by_direction() {
        let scene =
            Scene::from_toml_str("[camera]\nposition = [0.0, 0.0, 1e14]\nup = [0.0, 1e-9, 0.0]\n")
                .unwrap();
        assert_eq!(scene.camera.position.z, 1e14);
    }

    #[test]
    fn files_are_read_capped_and_errors_name_them() {
        let dir = std::env::temp_dir().join(format!("brdfx-scene-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let bom = dir.join("bom.toml");
        std::fs::write(&bom, "\u{feff}[camera]\nwidth = 64\n").unwrap();
        assert_eq!(Scene::from_file(&bom).unwrap().camera.width, 64);
        let bad = dir.join("bad.toml");
        std::fs::write(
            &bad,
            "[camera]\nwidth = 64\n\n[[light]]\nintensity = [1, 2]\n",
        )
        .unwrap();
        let err = Scene::from_file(&bad).unwrap_err().to_string();
        assert!(
            err.starts_with(&format!("{}:5:13: ", bad.display())),
            "{err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
        let range = dir.join("range.toml");
        std::fs::write(&range, "[object]\nscale = -1\n").unwrap();
        let err = Scene::from_file(&range).unwrap_err().to_string();
        assert!(
            err.starts_with(&format!("scene '{}': object.scale", range.display())),
            "{err}"
        );
        #[cfg(unix)]
        {
            let err = Scene::from_file(Path::new("/dev/zero"))
                .unwrap_err()
                .to_string();
            assert_eq!(
                err,
                "cannot read scene '/dev/zero': it is a device, not a file"
            );
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}
