//! Triangulation of a planar (or nearly planar) polygon in 3D, convex or not, by ear clipping.
//!
//! The polygon is projected onto its best-fit plane, the one orthogonal to its Newell normal
//! (Newell's method: the normal that sums the signed areas of the polygon's projections onto
//! the coordinate planes, exact for a planar polygon and a least-squares fit otherwise); the
//! projected outline is cut into triangles by `earcut` (Mapbox's ear-clipping algorithm, which
//! copes with concave outlines, repeated vertices and collinear runs). Every triangle keeps the
//! polygon's winding, so its normal points the way the Newell normal does.
//!
//! The arithmetic is in `f64`, with the positions taken relative to the polygon's first vertex:
//! a polygon 1e-12 or 5e9 units across triangulates as a unit one does.

use glam::{DVec2, DVec3, Vec3};

/// The polygon's Newell normal (not normalised; zero for a degenerate polygon), in `f64`,
/// relative to its first vertex.
pub fn newell_normal(points: &[Vec3]) -> DVec3 {
    let Some(&origin) = points.first() else {
        return DVec3::ZERO;
    };
    let local: Vec<DVec3> = points.iter().map(|p| (*p - origin).as_dvec3()).collect();
    let mut normal = DVec3::ZERO;
    for (i, p) in local.iter().enumerate() {
        let q = local[(i + 1) % local.len()];
        normal += p.cross(q);
    }
    normal
}

/// Triangles covering the polygon `points` (in order around its outline), as index triples
/// into `points`, wound like the polygon. A polygon of `n` vertices gives `n − 2` triangles
/// when its projected outline is simple; fewer when it is degenerate or crosses itself (a
/// polygon with no area gives none).
pub fn triangulate(points: &[Vec3]) -> Vec<[usize; 3]> {
    match points.len() {
        0..=2 => return Vec::new(),
        3 => return vec![[0, 1, 2]],
        _ => {}
    }
    let Some(normal) = newell_normal(points).try_normalize() else {
        return Vec::new();
    };
    // A right-handed basis (u, v, normal): counter-clockwise in (u, v) is the polygon's winding.
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let origin = points[0];
    let flat: Vec<[f64; 2]> = points
        .iter()
        .map(|p| {
            let d = (*p - origin).as_dvec3();
            [d.dot(u), d.dot(v)]
        })
        .collect();
    let mut indices: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(flat.iter().copied(), &[], &mut indices);
    let corner = |i: u32| DVec2::from(flat[i as usize]);
    indices
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [t[0], t[1], t[2]];
            let area = (corner(b) - corner(a)).perp_dot(corner(c) - corner(a));
            let tri = if area >= 0.0 { [a, b, c] } else { [a, c, b] };
            tri.map(|i| i as usize)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Twice the signed area of triangle `t` of `points` along `normal`.
    fn signed_area(points: &[Vec3], t: [usize; 3], normal: DVec3) -> f64 {
        let [a, b, c] = t.map(|i| points[i].as_dvec3());
        (b - a).cross(c - a).dot(normal)
    }

    #[test]
    fn a_concave_polygon_is_not_filled_to_its_hull() {
        // An L: the fan from vertex 0 would cover the missing square at (1..2, 1..2).
        let points = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(2.0, 0.0, 0.0),
            Vec3::new(2.0, 1.0, 0.0),
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(1.0, 2.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
        ];
        let triangles = triangulate(&points);
        assert_eq!(triangles.len(), 4);
        let total: f64 = triangles
            .iter()
            .map(|&t| signed_area(&points, t, DVec3::Z))
            .sum();
        assert!(
            (total - 6.0).abs() < 1e-9,
            "twice the L's area is 6, got {total}"
        );
        for &t in &triangles {
            assert!(signed_area(&points, t, DVec3::Z) > 0.0, "winding kept");
        }
    }

    #[test]
    fn tiny_and_huge_polygons_triangulate() {
        for scale in [1e-12_f32, 5e9] {
            let points: Vec<Vec3> = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
                .iter()
                .map(|&[x, z]| Vec3::new(x * scale, 3.0 * scale, z * scale))
                .collect();
            assert_eq!(triangulate(&points).len(), 2, "scale {scale}");
        }
    }

    #[test]
    fn degenerate_polygons_give_nothing() {
        let line = [Vec3::ZERO, Vec3::X, 2.0 * Vec3::X, 3.0 * Vec3::X];
        assert!(triangulate(&line).is_empty());
        assert!(triangulate(&[Vec3::ZERO, Vec3::X]).is_empty());
    }

    proptest! {
        /// A star-shaped polygon (concave for most radii) in an arbitrary plane: n − 2
        /// triangles, all wound like the polygon, covering exactly its area.
        #[test]
        fn star_polygons_are_covered_exactly(
            radii in prop::collection::vec(0.2f64..1.0, 4..24),
            tilt in 0.0f64..3.0,
            offset in -100.0f32..100.0,
        ) {
            let n = radii.len();
            let (s, c) = tilt.sin_cos();
            let normal = DVec3::new(0.0, -s, c);
            let points: Vec<Vec3> = radii
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    let (x, y) = (r * a.cos(), r * a.sin());
                    (DVec3::new(x, y * c, y * s).as_vec3()) + Vec3::splat(offset)
                })
                .collect();
            let triangles = triangulate(&points);
            prop_assert_eq!(triangles.len(), n - 2);
            let polygon = newell_normal(&points).length();
            let covered: f64 = triangles.iter().map(|&t| signed_area(&points, t, normal)).sum();
            for &t in &triangles {
                prop_assert!(signed_area(&points, t, normal) >= -1e-6);
            }
            prop_assert!((covered - polygon).abs() <= 1e-3 * polygon, "{} vs {}", covered, polygon);
        }
    }
}
