//! Indexed triangle meshes with a per-vertex shading frame, and the built-in shapes.
//!
//! Conventions: world space is right-handed and **y-up**; lengths are in scene units. Every
//! vertex carries a unit normal and a unit tangent orthogonal to it; the bitangent is
//! `normal × tangent`, so `(tangent, bitangent, normal)` is the right-handed local frame in which
//! [`brdfx_core::Brdf::f`] is evaluated (tangent `+X`, bitangent `+Y`, normal `+Z`). Triangles
//! are wound counter-clockwise seen from the side the normals point to; the renderer shades both
//! sides, so an inconsistent winding costs nothing but the geometric orientation.

use glam::{Affine3A, Mat3, Vec3};
use std::f32::consts::{PI, TAU};
use std::fmt;

/// A triangle mesh ready to render: equal-length vertex arrays and triangles indexing them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    /// Unit shading normals, one per vertex.
    pub normals: Vec<Vec3>,
    /// Unit tangents, one per vertex, orthogonal to the normal (the anisotropic models' `+X`).
    pub tangents: Vec<Vec3>,
    /// Counter-clockwise vertex index triples.
    pub triangles: Vec<[u32; 3]>,
}

/// What is wrong with a mesh's data.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshError {
    /// The vertex arrays have different lengths.
    LengthMismatch {
        positions: usize,
        normals: usize,
        tangents: usize,
    },
    /// A triangle refers to a vertex that does not exist.
    IndexOutOfRange {
        triangle: usize,
        index: u32,
        vertices: usize,
    },
    /// A position, normal or tangent is NaN or infinite.
    NonFinite { what: &'static str, vertex: usize },
    /// A normal or tangent is not unit, or the tangent is not orthogonal to the normal.
    BadFrame { vertex: usize },
    /// No triangle with a non-zero area is left.
    Empty,
    /// The mesh has more vertices than a `u32` index can address.
    TooLarge { vertices: usize },
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::LengthMismatch {
                positions,
                normals,
                tangents,
            } => write!(
                f,
                "mesh arrays differ in length: {positions} positions, {normals} normals, {tangents} tangents"
            ),
            MeshError::IndexOutOfRange {
                triangle,
                index,
                vertices,
            } => write!(
                f,
                "triangle {triangle} refers to vertex {index}, but the mesh has {vertices} vertices"
            ),
            MeshError::NonFinite { what, vertex } => {
                write!(f, "vertex {vertex} has a non-finite {what}")
            }
            MeshError::BadFrame { vertex } => write!(
                f,
                "vertex {vertex}: normal and tangent are not a unit orthogonal pair"
            ),
            MeshError::Empty => write!(f, "the mesh has no triangle with a non-zero area"),
            MeshError::TooLarge { vertices } => {
                write!(f, "the mesh has {vertices} vertices, more than 2^32")
            }
        }
    }
}

impl std::error::Error for MeshError {}

/// Axis-aligned bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    pub min: Vec3,
    pub max: Vec3,
}

impl Bounds {
    pub fn centre(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }
}

/// A unit vector orthogonal to the unit vector `n`, continuous except where `n` is near `±up`:
/// the projection of `preferred` onto the plane of `n` when that is well defined, else of the
/// world axis least aligned with `n`.
pub fn orthogonal_tangent(n: Vec3, preferred: Vec3) -> Vec3 {
    let project = |d: Vec3| (d - n * n.dot(d)).try_normalize();
    if let Some(t) = project(preferred).filter(|_| preferred.is_finite()) {
        return t;
    }
    let a = n.abs();
    let axis = if a.x <= a.y && a.x <= a.z {
        Vec3::X
    } else if a.y <= a.z {
        Vec3::Y
    } else {
        Vec3::Z
    };
    project(axis).unwrap_or(Vec3::X)
}

/// The unit normal of triangle `(a, b, c)` (right-hand rule), or `None` when its corners are
/// collinear to `f32` precision: `|e₁ × e₂| ≤ ε·|e₁|·|e₂|` with `ε` = `f32::EPSILON`, the sine of
/// its angle at `a` below what `f32` coordinates resolve. Computed in `f64` relative to `a`, so
/// the test and the normal are the same for a triangle 1e-12 or 5e9 units across.
pub fn triangle_normal(a: Vec3, b: Vec3, c: Vec3) -> Option<Vec3> {
    let (e1, e2) = ((b - a).as_dvec3(), (c - a).as_dvec3());
    let cross = e1.cross(e2);
    let area = cross.length();
    let scale = e1.length() * e2.length();
    if !(area.is_finite() && area > f64::from(f32::EPSILON) * scale) {
        return None;
    }
    Some((cross / area).as_vec3())
}

impl Mesh {
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Floats per vertex in [`Mesh::interleaved_vertices`].
    pub const INTERLEAVED_STRIDE: usize = 9;

    /// The vertices as one flat array for a GPU vertex buffer: per vertex the position, the
    /// normal and the tangent, three `f32` each ([`Mesh::INTERLEAVED_STRIDE`] in all).
    pub fn interleaved_vertices(&self) -> Vec<f32> {
        let mut out = Vec::with_capacity(Self::INTERLEAVED_STRIDE * self.positions.len());
        for ((p, n), t) in self.positions.iter().zip(&self.normals).zip(&self.tangents) {
            out.extend_from_slice(&p.to_array());
            out.extend_from_slice(&n.to_array());
            out.extend_from_slice(&t.to_array());
        }
        out
    }

    /// The triangles as one flat index array (three per triangle, counter-clockwise).
    pub fn flat_indices(&self) -> Vec<u32> {
        self.triangles.iter().flatten().copied().collect()
    }

    /// The bounds of the positions (`None` for an empty mesh).
    pub fn bounds(&self) -> Option<Bounds> {
        let first = *self.positions.first()?;
        let (min, max) = self
            .positions
            .iter()
            .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        Some(Bounds { min, max })
    }

    /// A UV sphere of the given radius centred at the origin, with `segments` divisions in
    /// longitude and `rings` in latitude (clamped to at least 3 and 2). The tangent follows
    /// increasing longitude (`∂P/∂φ`), which at the poles falls back to the pole's neighbours.
    pub fn sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
        let segments = segments.max(3);
        let rings = rings.max(2);
        let mut mesh = Mesh::default();
        for j in 0..=rings {
            let theta = PI * j as f32 / rings as f32;
            let (sin_t, cos_t) = theta.sin_cos();
            for i in 0..=segments {
                let phi = TAU * i as f32 / segments as f32;
                let (sin_p, cos_p) = phi.sin_cos();
                let n = Vec3::new(sin_t * cos_p, cos_t, -sin_t * sin_p);
                mesh.positions.push(radius * n);
                mesh.normals.push(n);
                // ∂P/∂φ ∝ (−sin φ, 0, −cos φ): well defined at every latitude.
                mesh.tangents
                    .push(orthogonal_tangent(n, Vec3::new(-sin_p, 0.0, -cos_p)));
            }
        }
        let row = segments + 1;
        for j in 0..rings {
            for i in 0..segments {
                let a = j * row + i;
                let b = a + row;
                if j != 0 {
                    mesh.triangles.push([a, b, a + 1]);
                }
                if j != rings - 1 {
                    mesh.triangles.push([a + 1, b, b + 1]);
                }
            }
        }
        mesh
    }

    /// A square in the `xz` plane, side `2·half_size`, centred at the origin, facing `+y`, with
    /// its tangent along `+x`; split into `divisions²` quads (at least one).
    pub fn plane(half_size: f32, divisions: u32) -> Mesh {
        let d = divisions.max(1);
        let mut mesh = Mesh::default();
        for j in 0..=d {
            for i in 0..=d {
                let x = half_size * (2.0 * i as f32 / d as f32 - 1.0);
                let z = half_size * (2.0 * j as f32 / d as f32 - 1.0);
                mesh.positions.push(Vec3::new(x, 0.0, z));
                mesh.normals.push(Vec3::Y);
                mesh.tangents.push(Vec3::X);
            }
        }
        let row = d + 1;
        for j in 0..d {
            for i in 0..d {
                let a = j * row + i;
                let b = a + row;
                mesh.triangles.push([a, b, a + 1]);
                mesh.triangles.push([a + 1, b, b + 1]);
            }
        }
        mesh
    }

    /// Applies an affine transform: positions by `transform`, normals by its inverse transpose,
    /// tangents by its linear part, then re-orthonormalises the frame. A singular transform
    /// leaves the frame as the fallback of [`orthogonal_tangent`].
    pub fn transform(&mut self, transform: Affine3A) {
        let linear = Mat3::from(transform.matrix3);
        let normal_matrix = linear.inverse().transpose();
        for p in &mut self.positions {
            *p = transform.transform_point3(*p);
        }
        for (n, t) in self.normals.iter_mut().zip(&mut self.tangents) {
            let new_n = (normal_matrix * *n).try_normalize().unwrap_or(*n);
            *t = orthogonal_tangent(new_n, linear * *t);
            *n = new_n;
        }
    }

    /// Area-and-angle-weighted smooth vertex normals from the triangles (for meshes that carry
    /// none). A vertex used only by degenerate triangles gets `+y`.
    pub fn compute_smooth_normals(&mut self) {
        let mut sums = vec![Vec3::ZERO; self.positions.len()];
        for tri in &self.triangles {
            let [a, b, c] = tri.map(|i| self.positions[i as usize]);
            let face = triangle_normal(a, b, c).unwrap_or(Vec3::ZERO);
            for (k, &i) in tri.iter().enumerate() {
                let (p, q, r) = match k {
                    0 => (a, b, c),
                    1 => (b, c, a),
                    _ => (c, a, b),
                };
                let angle = (q - p).as_dvec3().angle_between((r - p).as_dvec3()) as f32;
                if angle.is_finite() {
                    sums[i as usize] += face * angle;
                }
            }
        }
        self.normals = sums
            .into_iter()
            .map(|s| s.try_normalize().unwrap_or(Vec3::Y))
            .collect();
    }

    /// Tangents from texture coordinates (`uvs[i]` per vertex): the direction of increasing
    /// `u`, accumulated over the triangles and orthogonalised against the normal; where the
    /// coordinates are missing or degenerate, [`Mesh::compute_default_tangents`]' choice.
    pub fn compute_tangents_from_uvs(&mut self, uvs: &[[f32; 2]]) {
        let mut sums = vec![Vec3::ZERO; self.positions.len()];
        if uvs.len() == self.positions.len() {
            for tri in &self.triangles {
                let [a, b, c] = tri.map(|i| i as usize);
                let (e1, e2) = (
                    self.positions[b] - self.positions[a],
                    self.positions[c] - self.positions[a],
                );
                let (du1, dv1) = (uvs[b][0] - uvs[a][0], uvs[b][1] - uvs[a][1]);
                let (du2, dv2) = (uvs[c][0] - uvs[a][0], uvs[c][1] - uvs[a][1]);
                let det = du1 * dv2 - du2 * dv1;
                if det.abs() > 1e-12 {
                    let t = (e1 * dv2 - e2 * dv1) / det;
                    if t.is_finite() {
                        for i in [a, b, c] {
                            sums[i] += t;
                        }
                    }
                }
            }
        }
        self.tangents = self
            .normals
            .iter()
            .zip(sums)
            .map(|(&n, s)| orthogonal_tangent(n, if s == Vec3::ZERO { Vec3::X } else { s }))
            .collect();
    }

    /// Tangents with no texture coordinates to follow: the projection of world `+x` onto each
    /// vertex's tangent plane (the axis least aligned with the normal where `+x` is parallel).
    pub fn compute_default_tangents(&mut self) {
        self.tangents = self
            .normals
            .iter()
            .map(|&n| orthogonal_tangent(n, Vec3::X))
            .collect();
    }

    /// Removes triangles with a repeated index or no area (see [`triangle_normal`]).
    /// Returns how many were removed.
    pub fn remove_degenerate_triangles(&mut self) -> usize {
        let before = self.triangles.len();
        let positions = &self.positions;
        self.triangles.retain(|&[a, b, c]| {
            if a == b || b == c || a == c {
                return false;
            }
            let [p, q, r] = [a, b, c].map(|i| positions[i as usize]);
            triangle_normal(p, q, r).is_some()
        });
        before - self.triangles.len()
    }

    /// Removes triangles that touch a vertex with a non-finite position. Returns how many.
    pub fn remove_non_finite_triangles(&mut self) -> usize {
        let before = self.triangles.len();
        let positions = &self.positions;
        self.triangles
            .retain(|tri| tri.iter().all(|&i| positions[i as usize].is_finite()));
        before - self.triangles.len()
    }

    /// Drops the vertices no triangle uses and renumbers the triangles in order of first use.
    /// Returns the old-to-new vertex map (`None` for a removed vertex), for carrying other
    /// per-vertex data along with [`remap_vertices`].
    pub fn remove_unreferenced_vertices(&mut self) -> Vec<Option<u32>> {
        let mut old_to_new = vec![None; self.positions.len()];
        let mut next = 0u32;
        for tri in &mut self.triangles {
            for i in tri.iter_mut() {
                let slot = &mut old_to_new[*i as usize];
                *i = *slot.get_or_insert_with(|| {
                    next += 1;
                    next - 1
                });
            }
        }
        self.positions = remap_vertices(&self.positions, &old_to_new);
        self.normals = remap_vertices(&self.normals, &old_to_new);
        self.tangents = remap_vertices(&self.tangents, &old_to_new);
        old_to_new
    }

    /// Checks the invariants the renderer relies on: equal array lengths, indices in range,
    /// finite data, unit orthogonal frames, at least one triangle.
    pub fn validate(&self) -> Result<(), MeshError> {
        let vertices = self.positions.len();
        if self.normals.len() != vertices || self.tangents.len() != vertices {
            return Err(MeshError::LengthMismatch {
                positions: vertices,
                normals: self.normals.len(),
                tangents: self.tangents.len(),
            });
        }
        if u32::try_from(vertices).is_err() {
            return Err(MeshError::TooLarge { vertices });
        }
        for (triangle, tri) in self.triangles.iter().enumerate() {
            if let Some(&index) = tri.iter().find(|&&i| i as usize >= vertices) {
                return Err(MeshError::IndexOutOfRange {
                    triangle,
                    index,
                    vertices,
                });
            }
        }
        for vertex in 0..vertices {
            for (what, v) in [
                ("position", self.positions[vertex]),
                ("normal", self.normals[vertex]),
                ("tangent", self.tangents[vertex]),
            ] {
                if !v.is_finite() {
                    return Err(MeshError::NonFinite { what, vertex });
                }
            }
            let (n, t) = (self.normals[vertex], self.tangents[vertex]);
            if (n.length() - 1.0).abs() > 1e-3
                || (t.length() - 1.0).abs() > 1e-3
                || n.dot(t).abs() > 1e-3
            {
                return Err(MeshError::BadFrame { vertex });
            }
        }
        if self.triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        Ok(())
    }
}

/// Per-vertex data renumbered by an old-to-new map from [`Mesh::remove_unreferenced_vertices`];
/// an empty or short input yields the values it has (callers keep arrays the same length).
pub fn remap_vertices<T: Copy>(values: &[T], old_to_new: &[Option<u32>]) -> Vec<T> {
    let mut pairs: Vec<(u32, T)> = old_to_new
        .iter()
        .zip(values)
        .filter_map(|(new, &v)| new.map(|n| (n, v)))
        .collect();
    pairs.sort_by_key(|&(n, _)| n);
    pairs.into_iter().map(|(_, v)| v).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_and_plane_are_valid() {
        let s = Mesh::sphere(2.0, 16, 8);
        s.validate().unwrap();
        for (p, n) in s.positions.iter().zip(&s.normals) {
            assert!((p.length() - 2.0).abs() < 1e-5);
            assert!((*p / 2.0 - *n).length() < 1e-5);
        }
        // Counter-clockwise seen from outside: the face normal points outwards.
        for tri in &s.triangles {
            let [a, b, c] = tri.map(|i| s.positions[i as usize]);
            assert!((b - a).cross(c - a).dot(a + b + c) > 0.0);
        }
        let p = Mesh::plane(1.0, 2);
        p.validate().unwrap();
        for tri in &p.triangles {
            let [a, b, c] = tri.map(|i| p.positions[i as usize]);
            assert!((b - a).cross(c - a).y > 0.0);
        }
    }

    #[test]
    fn flat_arrays_for_the_gpu() {
        let p = Mesh::plane(1.0, 1);
        let v = p.interleaved_vertices();
        assert_eq!(v.len(), 4 * Mesh::INTERLEAVED_STRIDE);
        assert_eq!(&v[..9], &[-1.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0]);
        assert_eq!(p.flat_indices(), vec![0, 2, 1, 1, 2, 3]);
    }

    #[test]
    fn transform_keeps_the_frame_orthonormal() {
        let mut s = Mesh::sphere(1.0, 8, 4);
        s.transform(Affine3A::from_scale_rotation_translation(
            Vec3::new(1.0, 2.0, 0.5),
            glam::Quat::from_rotation_y(0.3),
            Vec3::new(1.0, 0.0, 0.0),
        ));
        s.validate().unwrap();
    }

    #[test]
    fn smooth_normals_of_a_sphere_point_outwards() {
        let mut s = Mesh::sphere(1.0, 32, 16);
        let reference = s.normals.clone();
        s.compute_smooth_normals();
        let used: std::collections::BTreeSet<u32> = s.triangles.iter().flatten().copied().collect();
        for &i in &used {
            let (n, r) = (s.normals[i as usize], reference[i as usize]);
            assert!(n.dot(r) > 0.99, "vertex {i}: {n} vs {r}");
        }
    }
}
