//! The fuzz targets: raw bytes in, `Err(description)` when an invariant breaks. Input a parser
//! refuses is fine (that is its job); what an accepted input must satisfy is stated per target.

use brdfx_core::models::REGISTRY;
use brdfx_core::{Brdf, ParamKind, ParamValue};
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

    /// Any `f32` bit pattern (NaNs, infinities, subnormals and both zeros included).
    fn bits(&mut self) -> f32 {
        f32::from_bits(u32::from_le_bytes([
            self.byte(),
            self.byte(),
            self.byte(),
            self.byte(),
        ]))
    }

    /// A unit vector over the whole sphere, half of it below the horizon.
    fn unit_vector(&mut self) -> Vec3 {
        let theta = self.unit() * std::f32::consts::PI;
        let phi = self.unit() * std::f32::consts::TAU;
        Vec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    }

    /// A direction of any of the kinds [`brdfx_core::Brdf::f`] accepts, the first byte picking
    /// the kind: a unit vector over the whole sphere; a grazing one (`z` exactly `±0`, or
    /// within `10⁻⁴⁵…1` of the horizon on either side, subnormals included); a unit vector
    /// scaled by `10⁻⁴⁰…10³⁸` (non-normalised, tiny and huge); the zero vector; a unit vector
    /// with one component NaN or ±∞; or three arbitrary bit patterns.
    fn direction(&mut self) -> Vec3 {
        match self.byte() % 6 {
            0 => self.unit_vector(),
            1 => {
                let d = self.unit_vector();
                let z = match self.byte() % 4 {
                    0 => 0.0,
                    1 => -0.0,
                    side => {
                        let sign = if side == 2 { 1.0 } else { -1.0 };
                        sign * 10f32.powf(-45.0 * self.unit())
                    }
                };
                d.with_z(z)
            }
            2 => self.unit_vector() * 10f32.powf(78.0 * self.unit() - 40.0),
            3 => Vec3::ZERO,
            4 => {
                let mut d = self.unit_vector();
                let axis = usize::from(self.byte()) % 3;
                d[axis] =
                    [f32::NAN, f32::INFINITY, f32::NEG_INFINITY][usize::from(self.byte()) % 3];
                d
            }
            _ => Vec3::new(self.bits(), self.bits(), self.bits()),
        }
    }
}

/// Whether [`brdfx_core::Brdf::f`]'s contract makes `f` zero for direction `d`: a zero or
/// non-finite vector, or one at or below the horizon (`z ≤ 0`, `-0` included).
fn gives_zero(d: Vec3) -> bool {
    !d.is_finite() || d == Vec3::ZERO || d.z <= 0.0
}

/// [`brdfx_core::Brdf::f`] of a registered model (first byte) at parameters drawn from its
/// declared ranges (end points included) and two directions of any kind ([`Bytes::direction`]:
/// below the horizon, grazing, non-normalised, zero, non-finite). `f` must keep the trait's
/// contract: finite and non-negative always, and zero where a direction is zero, non-finite or
/// at or below the horizon; and `eval_local` must be finite for the unit directions above the
/// horizon that `f` hands it whose cosines' product `l.z · v.z` is at least `f32::MIN_POSITIVE`
/// (nearer the horizon it may overflow, which `f` and the renderer's shading map to zero; see
/// [`brdfx_core::Brdf::eval_local`]).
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
    let (l, v) = (bytes.direction(), bytes.direction());
    keeps_the_contract(model.as_ref(), l, v).map_err(|e| format!("{} {values:?}: {e}", info.id))
}

/// The contract of [`brdfx_core::Brdf::f`] (and `eval_local`'s) at one pair, as [`brdf_eval`]
/// states it.
fn keeps_the_contract(model: &dyn Brdf, l: Vec3, v: Vec3) -> Result<(), String> {
    let f = model.f(l, v);
    if !(f.is_finite() && f.min_element() >= 0.0) {
        return Err(format!("f({l}, {v}) = {f}"));
    }
    if (gives_zero(l) || gives_zero(v)) && f != Vec3::ZERO {
        return Err(format!(
            "f({l}, {v}) = {f}, not zero for a zero, non-finite or below-horizon direction"
        ));
    }
    let above = |d: Vec3| d.try_normalize().filter(|d| d.z > 0.0);
    if let (Some(l), Some(v)) = (above(l), above(v))
        && l.z * v.z >= f32::MIN_POSITIVE
    {
        let local = model.eval_local(l, v);
        if !local.is_finite() {
            return Err(format!("eval_local({l}, {v}) = {local} above the horizon"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each kind of [`Bytes::direction`], from its first byte (the rest zero or given).
    #[test]
    fn directions_of_every_kind_are_drawn() {
        let draw = |data: &[u8]| Bytes(data).direction();
        assert_eq!(draw(&[0, 0, 0]), Vec3::Z);
        assert_eq!(draw(&[0, 255, 0]).z, -1.0);
        assert_eq!(draw(&[1, 0, 0, 0]).z.to_bits(), 0.0f32.to_bits());
        assert_eq!(draw(&[1, 0, 0, 1]).z.to_bits(), (-0.0f32).to_bits());
        let grazing = draw(&[1, 0, 0, 3, 255]).z;
        assert!(grazing.is_sign_negative() && grazing > -1e-44, "{grazing}");
        assert!(draw(&[2, 0, 0, 255]).z > 1e37);
        assert!(draw(&[2, 0, 0, 0]).length() < 1e-39);
        assert_eq!(draw(&[3]), Vec3::ZERO);
        assert!(draw(&[4, 0, 0, 0, 0]).x.is_nan());
        assert_eq!(draw(&[4, 0, 0, 2, 1]).z, f32::INFINITY);
        let bits = draw(&[5, 0, 0, 0xc0, 0x7f, 1, 0, 0, 0x80]);
        assert!(bits.x.is_nan() && bits.y == -1.4e-45 && bits.z == 0.0);
    }

    /// Every model at its defaults keeps the contract at a pair of each kind of direction
    /// with each other kind (the fuzz harness varies the parameters and values).
    #[test]
    fn every_model_keeps_the_contract_for_every_kind_of_direction() {
        // θ = π/4 and 3π/4 (bytes 7, 0, 0x40 and 7, 0, 0xc0: a quarter and three quarters of
        // π), θ just past π/2 (7, 0, 0x80), φ = 0 or π/2.
        let kinds: Vec<Vec3> = [
            &[0, 7, 0, 0x40, 7, 0, 0x40][..],
            &[0, 7, 0, 0xc0, 0],
            &[1, 7, 0, 0x80, 0, 0],
            &[1, 7, 0, 0x80, 0, 1],
            &[1, 7, 0, 0x80, 0, 2, 255],
            &[1, 7, 0, 0x80, 0, 3, 255],
            &[1, 7, 0, 0x80, 0, 2, 7, 0, 0x80],
            &[2, 7, 0, 0x40, 0, 255],
            &[2, 7, 0, 0x40, 0, 0],
            &[3],
            &[4, 7, 0, 0x40, 0, 0, 0],
            &[4, 7, 0, 0x40, 0, 2, 1],
            &[5, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 1, 0, 0, 0],
        ]
        .iter()
        .map(|data| Bytes(data).direction())
        .collect();
        let mut broken = Vec::new();
        for info in REGISTRY {
            let model = info.default_model();
            for &l in &kinds {
                for &v in &kinds {
                    if let Err(e) = keeps_the_contract(model.as_ref(), l, v) {
                        broken.push(format!("{}: {e}", info.id));
                    }
                }
            }
        }
        assert!(broken.is_empty(), "{}", broken.join("\n"));
    }
}
