//! `brdfx.render`: brdfx-render's CPU renderer (or brdfx-gpu's) on a scene given as a TOML file, TOML text or a
//! dict of the same schema (`crates/brdfx-render/README.md`).

use crate::gpu::{BrdfFileModel, context};
use crate::model::Model;
use brdfx_gpu::{GpuRenderOptions, RenderMaterial, render_gpu_with_options};
use brdfx_render::{PreparedScene, RenderOptions, Sampling, Scene, SceneError};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use std::path::PathBuf;

fn scene_error(e: SceneError) -> PyErr {
    match e {
        SceneError::Read(e) => PyOSError::new_err(e.to_string()),
        e => PyValueError::new_err(e.to_string()),
    }
}

/// A Python value of a scene dict as TOML; `key` is its dotted path for errors.
fn toml_value(value: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    if let Ok(b) = value.extract::<bool>() {
        return Ok(toml::Value::Boolean(b));
    }
    if let Ok(i) = value.extract::<i64>() {
        return Ok(toml::Value::Integer(i));
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(toml::Value::Float(x));
    }
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(toml::Value::String(s.to_cow()?.into_owned()));
    }
    if let Ok(d) = value.cast::<PyDict>() {
        return toml_table(d, key).map(toml::Value::Table);
    }
    if value.is_instance_of::<PyList>()
        || value.is_instance_of::<PyTuple>()
        || value.hasattr("__array__")?
    {
        let items: Vec<Bound<'_, PyAny>> = value.try_iter()?.collect::<PyResult<_>>()?;
        return items
            .iter()
            .enumerate()
            .map(|(i, item)| toml_value(item, &format!("{key}[{i}]")))
            .collect::<PyResult<_>>()
            .map(toml::Value::Array);
    }
    Err(PyTypeError::new_err(format!(
        "scene key '{key}': cannot write a {} as TOML",
        value.get_type().name()?
    )))
}

fn toml_table(dict: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (k, v) in dict.iter() {
        let k: String = k.extract().map_err(|_| {
            PyTypeError::new_err(format!("scene keys must be strings (in '{prefix}')"))
        })?;
        let path = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        table.insert(k, toml_value(&v, &path)?);
    }
    Ok(table)
}

/// The scene `scene` names: `None` the paper's teapot; a path (`str` without a newline, `=`
/// or `[`, or `os.PathLike`) a TOML file; other `str` TOML text; a dict the same schema.
fn load_scene(scene: Option<&Bound<'_, PyAny>>) -> PyResult<Scene> {
    let Some(scene) = scene else {
        return Ok(Scene::default_teapot());
    };
    if let Ok(d) = scene.cast::<PyDict>() {
        let text = toml::to_string(&toml_table(d, "")?)
            .map_err(|e| PyValueError::new_err(format!("scene dict: {e}")))?;
        return Scene::from_toml_str(&text).map_err(scene_error);
    }
    if let Ok(s) = scene.cast::<PyString>() {
        let s = s.to_cow()?.into_owned();
        if s.contains(['\n', '=', '[']) {
            return Scene::from_toml_str(&s).map_err(scene_error);
        }
        return Scene::from_file(&PathBuf::from(s)).map_err(scene_error);
    }
    if let Ok(path) = scene.extract::<PathBuf>() {
        return Scene::from_file(&path).map_err(scene_error);
    }
    Err(PyTypeError::new_err(format!(
        "scene must be None, a path, TOML text or a dict, not {}",
        scene.get_type().name()?
    )))
}

/// What `material=` of [`render`] holds.
enum Material<'a> {
    /// The scene's own.
    Scene,
    Model(&'a Model),
    File(&'a BrdfFileModel),
}

/// The `material=` argument of [`render`].
fn material<'a>(value: Option<&'a Bound<'_, PyAny>>) -> PyResult<Material<'a>> {
    let Some(value) = value else {
        return Ok(Material::Scene);
    };
    if let Ok(m) = value.cast::<Model>() {
        return Ok(Material::Model(m.get()));
    }
    if let Ok(f) = value.cast::<BrdfFileModel>() {
        return Ok(Material::File(f.get()));
    }
    Err(PyTypeError::new_err(format!(
        "material must be a brdfx.Model, a brdfx.BrdfFile or None, not {}",
        value.get_type().name()?
    )))
}

/// Renders ``scene`` and returns linear radiance (W·m⁻²·sr⁻¹) as float32 of shape
/// ``(height, width, 3)``, top row first, exactly as ``brdfx render`` computes it before
/// writing ``.exr``/``.pfm``. ``scene``: ``None`` (the paper's teapot, ``f416`` with
/// ``n = 120``), a TOML file path, TOML text, or a dict of the same schema (relative OBJ paths
/// then resolve against the working folder).
///
/// ``material``: ``None`` for the scene's own; a :class:`Model` (built-in, with its own parameter
/// values, or measured data from :func:`read_merl`, as ``brdfx render --model FILE.binary``) in
/// place of the scene's whole material; or a :class:`BrdfFile`, which renders on the GPU. ``gpu=True`` renders on the GPU renderer
/// (``brdfx render --gpu``; ``RuntimeError`` without an adapter; measured data renders on the
/// CPU only). ``sampling`` (``"brdf"``, ``"light"`` or ``"mis"``) and ``seed`` choose how an
/// environment light is sampled, as ``--sampling`` and ``--seed``. The GIL is released while
/// rendering. Scene errors raise ``ValueError`` (``OSError`` when the file cannot be read) with
/// the CLI's message.
#[pyfunction]
#[pyo3(signature = (scene = None, *, material = None, gpu = false, sampling = "mis", seed = 0))]
pub fn render<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    material: Option<&Bound<'py, PyAny>>,
    gpu: bool,
    sampling: &str,
    seed: u32,
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    let scene = load_scene(scene)?;
    scene.validate().map_err(scene_error)?;
    let sampling: Sampling = sampling.parse().map_err(PyValueError::new_err)?;
    let material = self::material(material)?;
    let on_gpu = gpu || matches!(material, Material::File(_));
    let frame = if on_gpu {
        let gpu_material = match material {
            Material::Scene => {
                RenderMaterial::Builtin(scene.material.model(), scene.material.values())
            }
            Material::Model(m) => {
                let (info, values) = m.registry("rendering on the GPU")?;
                RenderMaterial::Builtin(info, values)
            }
            Material::File(f) => RenderMaterial::File(f.file(), f.values()),
        };
        let ctx = context(py, "rendering on the GPU")?;
        let options = GpuRenderOptions { sampling, seed };
        py.detach(|| render_gpu_with_options(ctx, &scene, &gpu_material, options))
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?
    } else {
        let brdf = match material {
            Material::Model(m) => Some(m.boxed_brdf()),
            _ => None,
        };
        let options = RenderOptions {
            sampling,
            seed,
            ..RenderOptions::default()
        };
        py.detach(|| {
            PreparedScene::new(&scene).map(|mut prepared| {
                if let Some(brdf) = brdf {
                    prepared.brdf = brdf;
                }
                prepared.render(options, &|_| {})
            })
        })
        .map_err(|e| PyValueError::new_err(e.to_string()))?
    };
    frame
        .check_finite()
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let (w, h) = (frame.width as usize, frame.height as usize);
    let data: Vec<f32> = frame.pixels.into_iter().flatten().collect();
    crate::arrays::to_numpy(py, data, &[h, w], 3)
}
