//! Wavefront OBJ loading (through `tobj`) with a defined repair of bad data.
//!
//! Every object and group of the file is merged into one [`Mesh`]; polygons are triangulated;
//! materials (`mtllib`) are ignored. The repair, reported in [`ObjReport`]:
//!
//! * triangles touching a vertex with a NaN or infinite coordinate are dropped;
//! * triangles with a repeated vertex or zero area are dropped;
//! * vertices left unused are removed;
//! * when the file has no normals for every vertex, or any normal is zero or non-finite,
//!   smooth normals are computed from the triangles for the whole mesh;
//! * tangents follow the texture coordinates' `+u` where the file has them, else the
//!   projection of world `+x` (see [`Mesh::compute_default_tangents`]).
//!
//! Errors (never a panic): a file that cannot be read, a face that refers to a vertex, normal
//! or texture coordinate that does not exist, unparsable numbers, or no usable triangle.

use crate::mesh::{Mesh, MeshError, remap_vertices};
use glam::Vec3;
use std::fmt;
use std::io::BufRead;
use std::path::Path;

/// What the loader had to repair.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ObjReport {
    pub triangles_read: usize,
    pub dropped_non_finite: usize,
    pub dropped_degenerate: usize,
    pub unused_vertices_removed: usize,
    pub normals_computed: bool,
}

impl ObjReport {
    /// One line per repair made (empty when the file was clean).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.dropped_non_finite > 0 {
            out.push(format!(
                "dropped {} triangle(s) with NaN or infinite coordinates",
                self.dropped_non_finite
            ));
        }
        if self.dropped_degenerate > 0 {
            out.push(format!(
                "dropped {} degenerate triangle(s)",
                self.dropped_degenerate
            ));
        }
        if self.normals_computed {
            out.push("computed smooth normals (the file had none or bad ones)".to_string());
        }
        out
    }
}

/// Why an OBJ file could not be turned into a mesh.
#[derive(Debug)]
pub enum ObjError {
    /// The file could not be read or parsed; `reason` is tobj's or the system's message.
    Load { path: String, reason: String },
    /// A face index points past the data it indexes.
    BadIndex { path: String, reason: String },
    /// The repaired mesh is still unusable (e.g. no triangle left).
    Mesh { path: String, error: MeshError },
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ObjError::Load { path, reason } => write!(f, "cannot load OBJ '{path}': {reason}"),
            ObjError::BadIndex { path, reason } => write!(f, "OBJ '{path}': {reason}"),
            ObjError::Mesh { path, error } => write!(f, "OBJ '{path}': {error}"),
        }
    }
}

impl std::error::Error for ObjError {}

/// Loads and repairs an OBJ file (see the module documentation).
pub fn load_obj(path: &Path) -> Result<(Mesh, ObjReport), ObjError> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| ObjError::Load {
        path: name.clone(),
        reason: e.to_string(),
    })?;
    read_obj(&mut std::io::BufReader::new(file), &name)
}

/// Reads and repairs OBJ text from `reader`; `name` labels the errors.
pub fn read_obj(reader: &mut impl BufRead, name: &str) -> Result<(Mesh, ObjReport), ObjError> {
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) =
        tobj::load_obj_buf(reader, &options, |_| Err(tobj::LoadError::OpenFileFailed)).map_err(
            |e| match e {
                tobj::LoadError::FaceVertexOutOfBounds
                | tobj::LoadError::FaceTexCoordOutOfBounds
                | tobj::LoadError::FaceNormalOutOfBounds
                | tobj::LoadError::FaceColorOutOfBounds => ObjError::BadIndex {
                    path: name.to_string(),
                    reason: e.to_string(),
                },
                _ => ObjError::Load {
                    path: name.to_string(),
                    reason: e.to_string(),
                },
            },
        )?;

    let mut mesh = Mesh::default();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut all_have_normals = true;
    let mut all_have_uvs = true;
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len();
        let count = m.positions.len() / 3;
        mesh.positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Vec3::new(p[0], p[1], p[2])),
        );
        if m.normals.len() == 3 * count {
            normals.extend(
                m.normals
                    .chunks_exact(3)
                    .map(|n| Vec3::new(n[0], n[1], n[2])),
            );
        } else {
            all_have_normals = false;
            normals.resize(base + count, Vec3::ZERO);
        }
        if m.texcoords.len() == 2 * count {
            uvs.extend(m.texcoords.chunks_exact(2).map(|t| [t[0], t[1]]));
        } else {
            all_have_uvs = false;
            uvs.resize(base + count, [0.0; 2]);
        }
        for tri in m.indices.chunks_exact(3) {
            if let Some(&bad) = tri.iter().find(|&&i| i as usize >= count) {
                return Err(ObjError::BadIndex {
                    path: name.to_string(),
                    reason: format!("face refers to vertex {bad} of {count}"),
                });
            }
            mesh.triangles
                .push([0, 1, 2].map(|k| (base + tri[k] as usize) as u32));
        }
    }

    let mut report = ObjReport {
        triangles_read: mesh.triangles.len(),
        ..Default::default()
    };
    report.dropped_non_finite = mesh.remove_non_finite_triangles();
    report.dropped_degenerate = mesh.remove_degenerate_triangles();
    let old_to_new = mesh.remove_unreferenced_vertices();
    report.unused_vertices_removed = old_to_new.iter().filter(|n| n.is_none()).count();
    mesh.normals = remap_vertices(&normals, &old_to_new);
    let uvs = remap_vertices(&uvs, &old_to_new);

    let normals_ok = all_have_normals
        && mesh
            .normals
            .iter()
            .all(|n| n.is_finite() && n.length_squared() > 1e-20);
    if normals_ok {
        for n in &mut mesh.normals {
            *n = n.normalize();
        }
    } else {
        mesh.compute_smooth_normals();
        report.normals_computed = true;
    }
    if all_have_uvs && uvs.iter().flatten().all(|c| c.is_finite()) {
        mesh.compute_tangents_from_uvs(&uvs);
    } else {
        mesh.compute_default_tangents();
    }
    mesh.validate().map_err(|error| ObjError::Mesh {
        path: name.to_string(),
        error,
    })?;
    Ok((mesh, report))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_temp(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("brdfx-render-obj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    }

    const QUAD: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

    #[test]
    fn missing_normals_are_computed() {
        let path = write_temp("no_normals.obj", &format!("{QUAD}f 1 2 3 4\n"));
        let (mesh, report) = load_obj(&path).unwrap();
        assert!(report.normals_computed);
        assert_eq!(mesh.triangle_count(), 2);
        for n in &mesh.normals {
            assert!((*n - Vec3::Z).length() < 1e-6);
        }
    }

    #[test]
    fn file_normals_and_uvs_are_used() {
        let text = format!(
            "{QUAD}vn 0 0 2\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
        );
        let (mesh, report) = load_obj(&write_temp("uv.obj", &text)).unwrap();
        assert!(!report.normals_computed);
        for (n, t) in mesh.normals.iter().zip(&mesh.tangents) {
            assert!((*n - Vec3::Z).length() < 1e-6);
            assert!((*t - Vec3::X).length() < 1e-6);
        }
    }

    #[test]
    fn degenerate_and_nan_triangles_are_dropped() {
        let text = format!("{QUAD}v nan 0 0\nv 2 2 inf\nf 1 2 3\nf 1 1 2\nf 1 2 5\nf 2 3 6\n");
        let (mesh, report) = load_obj(&write_temp("bad.obj", &text)).unwrap();
        assert_eq!(mesh.triangle_count(), 1);
        assert_eq!(report.dropped_non_finite, 2);
        assert_eq!(report.dropped_degenerate, 1);
        assert_eq!(report.warnings().len(), 3);
        mesh.validate().unwrap();
    }

    #[test]
    fn bad_indices_are_errors() {
        for (name, text) in [
            ("index.obj", format!("{QUAD}f 1 2 9\n")),
            ("normal.obj", format!("{QUAD}vn 0 0 1\nf 1//1 2//7 3//1\n")),
            ("zero.obj", format!("{QUAD}f 0 1 2\n")),
        ] {
            let err = load_obj(&write_temp(name, &text)).unwrap_err();
            assert!(!err.to_string().is_empty(), "{name}");
        }
    }

    #[test]
    fn unusable_files_are_errors() {
        let missing = load_obj(Path::new("/nonexistent/file.obj")).unwrap_err();
        assert!(missing.to_string().contains("cannot load"));
        let empty = load_obj(&write_temp("empty.obj", "v 0 0 0\n")).unwrap_err();
        assert!(empty.to_string().contains("no triangle"), "{empty}");
        let all_bad = load_obj(&write_temp(
            "flat.obj",
            "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
        ));
        assert!(all_bad.is_err());
        let garbage = load_obj(&write_temp("garbage.obj", "v a b c\nf 1 2 3\n"));
        assert!(garbage.is_err());
    }
}
