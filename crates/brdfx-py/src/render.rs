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

/// How deep a scene dict may nest (tables and arrays together). The schema nests three levels
/// (`[[lights]]` → a light → its `colour` array); anything deeper than this is refused rather
/// than recursed into without bound.
pub const MAX_SCENE_DEPTH: usize = 32;

/// The containers (dicts, lists, tuples) being converted, outermost first, for
/// [`toml_value`]'s cycle and depth checks.
type Ancestors = Vec<usize>;

/// Enters `value` as a container at `key`: a `ValueError` when it is one of its own ancestors
/// (a cycle) or lies deeper than [`MAX_SCENE_DEPTH`].
fn enter(value: &Bound<'_, PyAny>, key: &str, ancestors: &mut Ancestors) -> PyResult<()> {
    let id = value.as_ptr() as usize;
    if ancestors.contains(&id) {
        return Err(PyValueError::new_err(format!(
            "scene key '{key}': the {} contains itself (a cycle cannot be written as TOML)",
            value.get_type().name()?
        )));
    }
    if ancestors.len() >= MAX_SCENE_DEPTH {
        return Err(PyValueError::new_err(format!(
            "scene key '{key}': nested deeper than {MAX_SCENE_DEPTH} levels"
        )));
    }
    ancestors.push(id);
    Ok(())
}

/// A Python value of a scene dict as TOML; `key` is its dotted path for errors.
fn toml_value(
    value: &Bound<'_, PyAny>,
    key: &str,
    ancestors: &mut Ancestors,
) -> PyResult<toml::Value> {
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
        return toml_table(d, key, ancestors).map(toml::Value::Table);
    }
    if value.is_instance_of::<PyList>()
        || value.is_instance_of::<PyTuple>()
        || value.hasattr("__array__")?
    {
        enter(value, key, ancestors)?;
        let items: Vec<Bound<'_, PyAny>> = value.try_iter()?.collect::<PyResult<_>>()?;
        let array = items
            .iter()
            .enumerate()
            .map(|(i, item)| toml_value(item, &format!("{key}[{i}]"), ancestors))
            .collect::<PyResult<_>>()
            .map(toml::Value::Array);
        ancestors.pop();
        return array;
    }
    Err(PyTypeError::new_err(format!(
        "scene key '{key}': cannot write a {} as TOML",
        value.get_type().name()?
    )))
}

fn toml_table(
    dict: &Bound<'_, PyDict>,
    prefix: &str,
    ancestors: &mut Ancestors,
) -> PyResult<toml::Table> {
    enter(dict.as_any(), prefix, ancestors)?;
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
        table.insert(k, toml_value(&v, &path, ancestors)?);
    }
    ancestors.pop();
    Ok(table)
}

/// A scene dict as TOML text (the `ValueError`s of [`toml_value`] for cycles and depth).
fn scene_dict_toml(dict: &Bound<'_, PyDict>) -> PyResult<String> {
    toml::to_string(&toml_table(dict, "", &mut Ancestors::new())?)
        .map_err(|e| PyValueError::new_err(format!("scene dict: {e}")))
}

/// The scene `scene` names: `None` the paper's teapot; a path (`str` without a newline, `=`
/// or `[`, or `os.PathLike`) a TOML file; other `str` TOML text; a dict the same schema.
fn load_scene(scene: Option<&Bound<'_, PyAny>>) -> PyResult<Scene> {
    let Some(scene) = scene else {
        return Ok(Scene::default_teapot());
    };
    if let Ok(d) = scene.cast::<PyDict>() {
        return Scene::from_toml_str(&scene_dict_toml(d)?).map_err(scene_error);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The message of the error a scene dict built by `build` raises.
    fn refusal(build: impl for<'py> FnOnce(Python<'py>) -> Bound<'py, PyDict>) -> String {
        Python::initialize();
        Python::attach(|py| {
            let err = scene_dict_toml(&build(py)).unwrap_err();
            assert!(err.is_instance_of::<pyo3::exceptions::PyValueError>(py));
            err.value(py).to_string()
        })
    }

    #[test]
    fn a_dict_that_contains_itself_is_refused() {
        let message = refusal(|py| {
            let camera = PyDict::new(py);
            camera.set_item("fov", 40.0).unwrap();
            camera.set_item("again", &camera).unwrap();
            let scene = PyDict::new(py);
            scene.set_item("camera", camera).unwrap();
            scene
        });
        assert_eq!(
            message,
            "scene key 'camera.again': the dict contains itself (a cycle cannot be written as TOML)"
        );
    }

    #[test]
    fn a_list_that_contains_itself_is_refused() {
        let message = refusal(|py| {
            let lights = PyList::empty(py);
            lights.append(1.0).unwrap();
            lights.append(&lights).unwrap();
            let scene = PyDict::new(py);
            scene.set_item("lights", lights).unwrap();
            scene
        });
        assert_eq!(
            message,
            "scene key 'lights[1]': the list contains itself (a cycle cannot be written as TOML)"
        );
    }

    #[test]
    fn deep_nesting_is_refused_and_shared_values_are_not_cycles() {
        let message = refusal(|py| {
            let scene = PyDict::new(py);
            let mut inner = scene.clone();
            for _ in 0..10_000 {
                let next = PyDict::new(py);
                inner.set_item("a", &next).unwrap();
                inner = next;
            }
            scene
        });
        assert!(
            message.ends_with("nested deeper than 32 levels"),
            "{message}"
        );
        assert!(!message.contains('\n'));

        Python::initialize();
        Python::attach(|py| {
            let colour = PyList::new(py, [1.0, 0.5, 0.25]).unwrap();
            let light = |py| {
                let light = PyDict::new(py);
                light.set_item("colour", &colour).unwrap();
                light
            };
            let scene = PyDict::new(py);
            scene
                .set_item("lights", PyList::new(py, [light(py), light(py)]).unwrap())
                .unwrap();
            let text = scene_dict_toml(&scene).unwrap();
            assert_eq!(
                text.matches("colour = [1.0, 0.5, 0.25]").count(),
                2,
                "{text}"
            );
        });
    }
}
