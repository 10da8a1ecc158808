//! The scene's one object: which mesh, and where it is.

use super::error::invalid;
use super::{MAX_COORDINATE, SceneError};
use crate::mesh::Mesh;
use crate::obj::{ObjReport, load_obj, read_supplied_obj};
use crate::teapot;
use glam::{Affine3A, EulerRot, Quat, Vec3};
use std::path::{Path, PathBuf};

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
    /// A Wavefront OBJ file's bytes, given without a path (a file handed to a web page).
    SuppliedObj(SuppliedFile),
}

/// A file's bytes under its name, shared rather than copied: two are the same file when they
/// share their bytes or hold equal ones. Its `Debug` form names it by its name, size and
/// where its bytes are, never the bytes themselves (views key their caches by it).
#[derive(Clone)]
pub struct SuppliedFile {
    pub name: String,
    pub bytes: std::sync::Arc<[u8]>,
}

impl PartialEq for SuppliedFile {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
            && (std::sync::Arc::ptr_eq(&self.bytes, &other.bytes) || self.bytes == other.bytes)
    }
}

impl std::fmt::Debug for SuppliedFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "SuppliedFile({:?}, {} bytes at {:p})",
            self.name,
            self.bytes.len(),
            self.bytes.as_ptr()
        )
    }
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
            MeshSource::SuppliedObj(file) => {
                let (mesh, report) = read_supplied_obj(file).map_err(SceneError::Obj)?;
                (mesh, Some(report))
            }
        };
        mesh.transform(self.transform());
        mesh.validate().map_err(SceneError::Mesh)?;
        let reach = mesh
            .positions
            .iter()
            .fold(0.0f32, |m, p| m.max(p.abs().max_element()));
        if reach > MAX_COORDINATE {
            return Err(invalid(
                "object",
                format!(
                    "the placed mesh reaches {reach:e} scene units from the origin, beyond ±{MAX_COORDINATE:e}"
                ),
            ));
        }
        Ok((mesh, report))
    }
}
