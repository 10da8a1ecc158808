//! The fuzz targets: raw bytes in, `Err(description)` when an invariant breaks. Input a parser
//! refuses is fine (that is its job); what an accepted input must satisfy is stated per target.

use brdfx_core::models::REGISTRY;
use brdfx_core::{ParamKind, ParamValue};
use brdfx_render::{MeshSource, Scene, render};
use glam::Vec3;

/// Scene TOML. An accepted scene (without an OBJ file, which would be read from disk) must
/// render — at 8×8, one sample, tessellation ≤ 4, its first 16 lights — to a frame of finite
/// radiance, or refuse with an error.
pub fn scene_toml(data: &[u8]) -> Result<(), String> {
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(());
    };
    let Ok(mut scene) = Scene::from_toml_str(text) else {
        return Ok(());
    };
    if matches!(scene.object.mesh, MeshSource::Obj(_)) {
        return Ok(());
    }
    scene.set_size(8, 8).map_err(|e| e.to_string())?;
    scene.samples_per_pixel = 1;
    scene.object.tessellation = scene.object.tessellation.min(4);
    scene.lights.truncate(16);
    match render(&scene, &|_| {}) {
        Ok(frame) => frame
            .check_finite()
            .map_err(|e| format!("accepted scene renders non-finite: {e}")),
        Err(_) => Ok(()),
    }
}

/// Wavefront OBJ. An accepted file must give a valid mesh (finite positions, unit orthogonal
/// frames, indices in range, at least one triangle).
pub fn obj(data: &[u8]) -> Result<(), String> {
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(());
    };
    match brdfx_render::obj::read_obj(text, "fuzz.obj") {
        Ok((mesh, _report)) => mesh
            .validate()
            .map_err(|e| format!("accepted OBJ gives an invalid mesh: {e}")),
        Err(_) => Ok(()),
    }
}

/// Disney `.brdf` files, through `brdfx-gpu`'s parser (not naga, which the GPU path runs
/// later). An accepted file must have finite defaults inside their own ranges, a uniform
/// block for them and a GLSL wrapper.
#[cfg(feature = "gpu")]
pub fn brdf_file(data: &[u8]) -> Result<(), String> {
    let Ok(text) = std::str::from_utf8(data) else {
        return Ok(());
    };
    let Ok(file) = brdfx_gpu::BrdfFile::parse("fuzz.brdf", text) else {
        return Ok(());
    };
    let defaults = file.defaults();
    if let Some(x) = defaults.to_floats().into_iter().find(|x| !x.is_finite()) {
        return Err(format!("accepted .brdf file has a non-finite default {x}"));
    }
    file.uniform_bytes(&defaults)
        .map_err(|e| format!("accepted .brdf file has no uniform block: {e}"))?;
    let _ = file.wrapped_glsl();
    Ok(())
}

/// Reads bytes as numbers in `[0, 1]`, then zeros once they run out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let (first, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        first
    }

    /// A fraction in `[0, 1]`, with both ends common (byte 0 and 255 give exactly 0 and 1).
    fn unit(&mut self) -> f32 {
        match self.byte() {
            0 => 0.0,
            255 => 1.0,
            _ => f32::from(u16::from_le_bytes([self.byte(), self.byte()])) / 65535.0,
        }
    }
}

/// [`brdfx_core::Brdf::f`] of a registered model (first byte) at parameters drawn from its
/// declared ranges (end points included) and two directions: `f` must be finite and
/// non-negative for any directions, and `eval_local` finite for unit directions above the
/// horizon (the renderer's shading calls it directly).
pub fn brdf_eval(data: &[u8]) -> Result<(), String> {
    let mut bytes = Bytes(data);
    let info = REGISTRY[usize::from(bytes.byte()) % REGISTRY.len()];
    let mut values = info.defaults();
    for spec in info.params {
        let value = match spec.kind {
            ParamKind::Float { min, max } => {
                ParamValue::Float((min + bytes.unit() * (max - min)).clamp(min, max))
            }
            ParamKind::Colour { max } => {
                ParamValue::Colour([bytes.unit() * max, bytes.unit() * max, bytes.unit() * max])
            }
            ParamKind::Bool => ParamValue::Bool(bytes.byte() % 2 == 1),
            ParamKind::Choice { options } => {
                ParamValue::Choice(usize::from(bytes.byte()) % options.len())
            }
        };
        values
            .set(spec.name, value)
            .map_err(|e| format!("{}: a value drawn in range was refused: {e}", info.id))?;
    }
    let Ok(model) = info.instantiate(&values) else {
        return Ok(());
    };
    let direction = |bytes: &mut Bytes| {
        let theta = bytes.unit() * std::f32::consts::FRAC_PI_2;
        let phi = bytes.unit() * std::f32::consts::TAU;
        Vec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    };
    let (l, v) = (direction(&mut bytes), direction(&mut bytes));
    let f = model.f(l, v);
    if !(f.is_finite() && f.min_element() >= 0.0) {
        return Err(format!("{} {values:?}: f({l}, {v}) = {f}", info.id));
    }
    if l.z > 0.0 && v.z > 0.0 {
        let local = model.eval_local(l.normalize(), v.normalize());
        if !local.is_finite() {
            return Err(format!(
                "{} {values:?}: eval_local({l}, {v}) = {local} above the horizon",
                info.id
            ));
        }
    }
    Ok(())
}
