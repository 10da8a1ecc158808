//! Wavefront OBJ loading (through `tobj`) with a defined repair of bad data.
//!
//! Every object and group of the file is merged into one [`Mesh`]; materials (`mtllib`) are
//! ignored. Polygons are cut into triangles by ear clipping on their best-fit plane
//! ([`crate::polygon`]), so a concave face covers its own outline, not its convex hull. The
//! repair, reported in [`ObjReport`]:
//!
//! * elements with fewer than 3 vertices (lines `l`, faces `f` of 1 or 2 vertices) are
//!   skipped and counted: the renderer draws surfaces (`tobj` itself ignores points `p`);
//! * triangles touching a vertex with a NaN or infinite coordinate are dropped;
//! * triangles with a repeated vertex or no area (their corners collinear to `f32` precision,
//!   whatever the mesh's scale) are dropped;
//! * vertices left unused are removed;
//! * when the file has no normals for every vertex, or any normal is zero or non-finite,
//!   smooth normals are computed from the triangles for the whole mesh;
//! * tangents follow the texture coordinates' `+u` where the file has them, else the
//!   projection of world `+x` (see [`Mesh::compute_default_tangents`]).
//!
//! Errors (never a panic), each one line: a file that cannot be read (missing, larger than
//! [`MAX_OBJ_BYTES`], a device, binary data such as an image), a line `tobj` cannot parse or a
//! face that refers to a vertex, normal or texture coordinate that does not exist (with the
//! line's number and text), or no usable triangle.

use crate::mesh::{Mesh, MeshError, remap_vertices};
use crate::polygon::triangulate;
use glam::Vec3;
use std::fmt;
use std::path::Path;

/// The largest OBJ file read, bytes (about 30 million triangles).
pub const MAX_OBJ_BYTES: u64 = 2 << 30;

/// What the loader had to repair.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ObjReport {
    /// Triangles after triangulating every polygon, before the repairs.
    pub triangles_read: usize,
    /// Points, lines and faces of fewer than 3 vertices, skipped.
    pub skipped_points_and_lines: usize,
    pub dropped_non_finite: usize,
    pub dropped_degenerate: usize,
    pub unused_vertices_removed: usize,
    pub normals_computed: bool,
}

impl ObjReport {
    /// One line per repair made (empty when the file was clean).
    pub fn warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if self.skipped_points_and_lines > 0 {
            out.push(format!(
                "skipped {} point(s), line(s) or face(s) with fewer than 3 vertices",
                self.skipped_points_and_lines
            ));
        }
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

/// Where a parse error is: the 1-based line and its text (cut to [`QUOTED_CHARS`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ObjLine {
    pub number: usize,
    pub text: String,
}

/// How much of a bad line an error quotes, characters.
const QUOTED_CHARS: usize = 60;

/// Why an OBJ file could not be turned into a mesh.
#[derive(Debug)]
pub enum ObjError {
    /// The file could not be read (missing, too large, not a file, not text).
    Read(brdfx_io::ReadError),
    /// The text could not be parsed, or a face index points past the data it indexes;
    /// `line` is the first line at which the parser fails, when it could be found.
    Parse {
        path: String,
        line: Option<ObjLine>,
        reason: String,
    },
    /// The repaired mesh is still unusable (e.g. no triangle left).
    Mesh { path: String, error: MeshError },
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ObjError::Read(e) => write!(f, "{e}"),
            ObjError::Parse {
                path,
                line: Some(line),
                reason,
            } => write!(f, "OBJ {path}:{}: {reason}: `{}`", line.number, line.text),
            ObjError::Parse {
                path,
                line: None,
                reason,
            } => write!(f, "OBJ '{path}': {reason}"),
            ObjError::Mesh { path, error } => write!(f, "OBJ '{path}': {error}"),
        }
    }
}

impl std::error::Error for ObjError {}

/// tobj's error in the terms of the file format.
fn describe(error: &tobj::LoadError) -> String {
    use tobj::LoadError as E;
    match error {
        E::PositionParseError => "a vertex position `v` needs 3 (or 4) numbers".to_string(),
        E::NormalParseError => "a normal `vn` needs 3 numbers".to_string(),
        E::TexcoordParseError => "a texture coordinate `vt` needs 1 to 3 numbers".to_string(),
        E::FaceParseError => "a face `f` index is not a number (or is 0)".to_string(),
        E::FaceVertexOutOfBounds => "a face refers to a vertex `v` that does not exist".to_string(),
        E::FaceTexCoordOutOfBounds => {
            "a face refers to a texture coordinate `vt` that does not exist".to_string()
        }
        E::FaceNormalOutOfBounds => {
            "a face refers to a normal `vn` that does not exist".to_string()
        }
        other => other.to_string(),
    }
}

/// tobj's options: polygons kept whole (triangulated here), points and lines kept (counted
/// and skipped here), one index per vertex.
const LOAD_OPTIONS: tobj::LoadOptions = tobj::LoadOptions {
    single_index: true,
    triangulate: false,
    ignore_points: false,
    ignore_lines: false,
};

fn parse(text: &str) -> Result<Vec<tobj::Model>, tobj::LoadError> {
    let (models, _materials) = tobj::load_obj_buf(&mut text.as_bytes(), &LOAD_OPTIONS, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })?;
    Ok(models)
}

/// The first line of `text` whose prefix up to it `fails`, by bisection over line ends
/// (`fails` must hold for the whole text and, once it holds for a prefix, for every longer
/// one: true of a parser that fails at a bad line, since OBJ refers only backwards).
fn first_failing_line(text: &str, fails: impl Fn(&str) -> bool) -> Option<ObjLine> {
    let ends: Vec<usize> = text
        .match_indices('\n')
        .map(|(i, _)| i + 1)
        .chain((!text.ends_with('\n')).then_some(text.len()))
        .collect();
    let (mut lo, mut hi) = (0, ends.len().checked_sub(1)?);
    if !fails(&text[..ends[hi]]) {
        return None;
    }
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if fails(&text[..ends[mid]]) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let start = if lo == 0 { 0 } else { ends[lo - 1] };
    let line = text[start..ends[lo]].trim_end();
    let mut quoted: String = line.chars().take(QUOTED_CHARS).collect();
    if line.chars().count() > QUOTED_CHARS {
        quoted.push('…');
    }
    Some(ObjLine {
        number: lo + 1,
        text: quoted,
    })
}

/// Checks every index of every face (`f`) and line (`l`) against the elements it refers to
/// (`v`, `vt`, `vn`): a positive index at most their number in the file, a negative
/// (relative) one at most their number so far. `tobj` would overflow on an index near the
/// range of `usize` (a panic, or in a release build a wrapped, wrong index).
fn check_face_indices(text: &str, name: &str) -> Result<(), ObjError> {
    let kinds = ["v", "vt", "vn"];
    let mut total = [0i64; 3];
    for line in text.lines() {
        if let Some(k) = kinds
            .iter()
            .position(|&k| line.split_whitespace().next() == Some(k))
        {
            total[k] += 1;
        }
    }
    let mut so_far = [0i64; 3];
    for (number, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let keyword = words.next();
        if let Some(k) = kinds.iter().position(|&k| keyword == Some(k)) {
            so_far[k] += 1;
            continue;
        }
        if !matches!(keyword, Some("f" | "l")) {
            continue;
        }
        for word in words {
            for (k, part) in word.split('/').enumerate().take(3) {
                let Ok(index) = part.parse::<i64>() else {
                    continue;
                };
                if index > total[k] || index < -so_far[k] {
                    let text: String = line.trim().chars().take(QUOTED_CHARS).collect();
                    return Err(ObjError::Parse {
                        path: name.to_string(),
                        line: Some(ObjLine {
                            number: number + 1,
                            text,
                        }),
                        reason: format!(
                            "index {index} refers to a `{}` that does not exist",
                            kinds[k]
                        ),
                    });
                }
            }
        }
    }
    Ok(())
}

/// Loads and repairs an OBJ file (see the module documentation).
pub fn load_obj(path: &Path) -> Result<(Mesh, ObjReport), ObjError> {
    let text = brdfx_io::read_text_capped(path, MAX_OBJ_BYTES, "OBJ").map_err(ObjError::Read)?;
    read_obj(&text, &path.display().to_string())
}

/// Repairs and loads a supplied OBJ file's bytes with the checks of [`load_obj`]: at most
/// [`MAX_OBJ_BYTES`], UTF-8 text.
pub fn read_supplied_obj(file: &crate::scene::SuppliedFile) -> Result<(Mesh, ObjReport), ObjError> {
    let error = |problem| {
        ObjError::Read(brdfx_io::ReadError {
            path: std::path::PathBuf::from(&file.name),
            what: "OBJ",
            problem,
        })
    };
    if file.bytes.len() as u64 > MAX_OBJ_BYTES {
        return Err(error(brdfx_io::ReadProblem::TooLarge {
            max_bytes: MAX_OBJ_BYTES,
        }));
    }
    let text = brdfx_io::read::text_from_bytes(file.bytes.to_vec()).map_err(error)?;
    read_obj(&text, &file.name)
}

/// Parses and repairs OBJ `text`; `name` labels the errors.
pub fn read_obj(text: &str, name: &str) -> Result<(Mesh, ObjReport), ObjError> {
    check_face_indices(text, name)?;
    let models = parse(text).map_err(|e| ObjError::Parse {
        path: name.to_string(),
        line: first_failing_line(text, |prefix| parse(prefix).is_err()),
        reason: describe(&e),
    })?;

    let mut mesh = Mesh::default();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut all_have_normals = true;
    let mut all_have_uvs = true;
    let mut report = ObjReport::default();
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
        if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= count) {
            return Err(ObjError::Parse {
                path: name.to_string(),
                line: None,
                reason: format!("a face refers to vertex {bad} of {count}"),
            });
        }
        let positions = &mesh.positions[base..];
        let mut next = 0;
        let arities = face_arities(m);
        for arity in arities {
            let Some(face) = m.indices.get(next..next + arity) else {
                return Err(ObjError::Parse {
                    path: name.to_string(),
                    line: None,
                    reason: "the faces' vertex counts exceed the indices read".to_string(),
                });
            };
            next += arity;
            if arity < 3 {
                report.skipped_points_and_lines += 1;
                continue;
            }
            let corners: Vec<Vec3> = face.iter().map(|&i| positions[i as usize]).collect();
            let mut triangles = if corners.iter().all(|p| p.is_finite()) {
                triangulate(&corners)
            } else {
                Vec::new()
            };
            if triangles.is_empty() {
                // Non-finite or without area: a fan, which the repairs below drop and count.
                triangles = (1..arity - 1).map(|k| [0, k, k + 1]).collect();
            }
            mesh.triangles.extend(
                triangles
                    .iter()
                    .map(|t| t.map(|k| (base + face[k] as usize) as u32)),
            );
        }
    }

    report.triangles_read = mesh.triangles.len();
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

/// The vertex count of each face of `mesh`, in order (tobj leaves `face_arities` empty when
/// every face is a triangle).
fn face_arities(mesh: &tobj::Mesh) -> Vec<usize> {
    if mesh.face_arities.is_empty() {
        vec![3; mesh.indices.len() / 3]
    } else {
        mesh.face_arities.iter().map(|&a| a as usize).collect()
    }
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
        assert!(missing.to_string().contains("cannot read OBJ"), "{missing}");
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

    /// Twice the area of the mesh's triangles, projected on `axis`.
    fn projected_area(mesh: &Mesh, axis: Vec3) -> f32 {
        mesh.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                (b - a).cross(c - a).dot(axis)
            })
            .sum()
    }

    #[test]
    fn a_concave_face_covers_its_outline_not_its_hull() {
        // An L-shaped hexagon, listed from a reflex-adjacent corner so that a fan overlaps.
        let text = "v 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4 5 6\n";
        let (mesh, report) = read_obj(text, "l.obj").unwrap();
        assert_eq!(mesh.triangle_count(), 4);
        assert_eq!(report.triangles_read, 4);
        let area = projected_area(&mesh, Vec3::Z);
        assert!(
            (area - 6.0).abs() < 1e-5,
            "twice the L's area is 6, got {area}"
        );
    }

    #[test]
    fn points_lines_and_short_faces_are_counted() {
        let text = format!("{QUAD}f 1 2 3 4\nf 1 2\nf 3\nl 1 2\np 4\n");
        let (mesh, report) = read_obj(&text, "short.obj").unwrap();
        assert_eq!(mesh.triangle_count(), 2);
        assert_eq!(report.skipped_points_and_lines, 3, "f 1 2, f 3 and l 1 2");
        assert!(
            report.warnings()[0].contains("skipped 3"),
            "{:?}",
            report.warnings()
        );
    }

    #[test]
    fn parse_errors_name_the_line() {
        let text = format!("# a comment\n{QUAD}v 1 two 3\nf 1 2 3\n");
        let err = read_obj(&text, "bad.obj").unwrap_err().to_string();
        assert_eq!(
            err,
            "OBJ bad.obj:6: a vertex position `v` needs 3 (or 4) numbers: `v 1 two 3`"
        );
        let err = read_obj(&format!("{QUAD}f 1 2 3\nf 1 2 x\n"), "f.obj").unwrap_err();
        assert!(err.to_string().starts_with("OBJ f.obj:6: "), "{err}");
        let err = read_obj(&format!("{QUAD}f 1 2 3\nf 1 2 17\n"), "i.obj").unwrap_err();
        assert!(err.to_string().starts_with("OBJ i.obj:6: "), "{err}");
    }

    #[test]
    fn binary_files_and_devices_are_refused_in_one_line() {
        let path = write_temp("image.obj", "");
        std::fs::write(&path, b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR").unwrap();
        let err = load_obj(&path).unwrap_err().to_string();
        assert!(err.contains("looks like a PNG image"), "{err}");
        #[cfg(unix)]
        {
            let err = load_obj(Path::new("/dev/zero")).unwrap_err().to_string();
            assert!(err.contains("a device, not a file"), "{err}");
        }
    }

    #[test]
    fn a_supplied_file_loads_as_its_text_would_with_the_same_refusals() {
        use crate::scene::SuppliedFile;
        let supplied = |name: &str, bytes: &[u8]| SuppliedFile {
            name: name.to_string(),
            bytes: std::sync::Arc::from(bytes),
        };
        let quad = format!("{QUAD}f 1 2 3 4\n");
        let (mesh, _) = read_supplied_obj(&supplied("quad.obj", quad.as_bytes())).unwrap();
        let (text_mesh, _) = read_obj(&quad, "quad.obj").unwrap();
        assert_eq!(mesh.positions, text_mesh.positions);
        assert_eq!(mesh.triangle_count(), 2);
        let png = supplied("image.obj", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR");
        let err = read_supplied_obj(&png).unwrap_err().to_string();
        assert!(
            err.contains("image.obj") && err.contains("looks like a PNG image"),
            "{err}"
        );
        let huge = supplied("huge.obj", &vec![b' '; MAX_OBJ_BYTES as usize + 1]);
        let err = read_supplied_obj(&huge).unwrap_err().to_string();
        assert!(err.contains("huge.obj"), "{err}");
        let a = supplied("quad.obj", QUAD.as_bytes());
        assert_eq!(a, a.clone());
        assert_eq!(a, supplied("quad.obj", QUAD.as_bytes()));
        assert_ne!(a, supplied("other.obj", QUAD.as_bytes()));
        assert!(!format!("{a:?}").contains("v "), "{a:?}");
    }

    #[test]
    fn huge_and_tiny_meshes_load() {
        for scale in ["5e9", "1e-12"] {
            let text =
                format!("v 0 0 0\nv {scale} 0 0\nv {scale} {scale} 0\nv 0 {scale} 0\nf 1 2 3 4\n");
            let (mesh, report) = read_obj(&text, "scaled.obj").unwrap();
            assert_eq!(mesh.triangle_count(), 2, "scale {scale}");
            assert_eq!(report.dropped_degenerate, 0, "scale {scale}");
            for n in &mesh.normals {
                assert!((*n - Vec3::Z).length() < 1e-5, "scale {scale}: normal {n}");
            }
        }
    }

    /// Found by the fuzz harness: tobj multiplied a huge normal or texture index and
    /// overflowed (a panic in a debug build).
    #[test]
    fn huge_and_relative_indices_are_errors_not_overflows() {
        for face in [
            "f 1//-9 2//1 3//1",
            "f 1/18446744073709551 2 3",
            "f -5 -1 -2",
            "l 1 -9",
        ] {
            let text = format!("{QUAD}vn 0 0 1\n{face}\n");
            let err = read_obj(&text, "i.obj").unwrap_err().to_string();
            assert!(err.starts_with("OBJ i.obj:6: index "), "{face}: {err}");
        }
    }
}
