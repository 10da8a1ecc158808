//! The Utah teapot (Martin Newell, 1975) built from its 32 bicubic Bézier patches.
//!
//! Each patch is tessellated on a regular `level × level` grid in its `(u, v)` parameters.
//! Positions come from the Bernstein form; normals and tangents from the partial derivatives:
//! the outward normal is `∂P/∂v × ∂P/∂u` (in Newell's data `v` runs around the axis clockwise
//! seen from above and `u` along the profile), the tangent is `∂P/∂v` made orthogonal to it.
//!
//! The lid's top and the bottom patches collapse a whole row to one point (the knob's apex and
//! the bottom centre), where `∂P/∂v = 0` and the cross product vanishes; there the frame is
//! taken from a point a little way into the patch (both surfaces are flat at those points, so
//! this is the limit). No normal is ever NaN.
//!
//! Newell's data is z-up; [`teapot`] turns it y-up (`(x, y, z) → (x, z, −y)`, the spout towards
//! `+x`), centres its bounding box on the origin and scales it by [`TEAPOT_SCALE`], so the
//! teapot spans about 2.18 × 1.05 × 1.33 units with its base at `y ≈ −0.52`.

mod data;

pub use data::{CONTROL_POINTS, PATCHES};

use crate::mesh::{Mesh, orthogonal_tangent};
use glam::Vec3;

/// The factor Newell's coordinates are multiplied by in [`teapot`].
pub const TEAPOT_SCALE: f32 = 1.0 / 3.0;

/// The tessellation level of the default scene: 16 × 16 quads per patch (16 384 triangles).
pub const DEFAULT_LEVEL: u32 = 16;

/// Cubic Bernstein weights and their derivatives at `t`.
fn bernstein(t: f32) -> ([f32; 4], [f32; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [
            -3.0 * s * s,
            3.0 * s * s - 6.0 * t * s,
            6.0 * t * s - 3.0 * t * t,
            3.0 * t * t,
        ],
    )
}

/// A patch point: position and the partial derivatives `∂P/∂u`, `∂P/∂v`.
fn eval_patch(points: &[Vec3; 16], u: f32, v: f32) -> (Vec3, Vec3, Vec3) {
    let (bu, du) = bernstein(u);
    let (bv, dv) = bernstein(v);
    let mut p = Vec3::ZERO;
    let mut pu = Vec3::ZERO;
    let mut pv = Vec3::ZERO;
    for i in 0..4 {
        for j in 0..4 {
            let c = points[4 * i + j];
            p += bu[i] * bv[j] * c;
            pu += du[i] * bv[j] * c;
            pv += bu[i] * dv[j] * c;
        }
    }
    (p, pu, pv)
}

/// The unit outward normal and tangent at `(u, v)`, stepping into the patch where the
/// derivatives degenerate (a cross product below a millionth of the patch's squared size is
/// rounding noise, not a direction).
fn patch_frame(points: &[Vec3; 16], u: f32, v: f32) -> (Vec3, Vec3) {
    const STEP: f32 = 1e-3;
    let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), &p| {
        (lo.min(p), hi.max(p))
    });
    let threshold = 1e-6 * (hi - lo).length_squared();
    let mut probe = (u, v);
    for _ in 0..16 {
        let (_, pu, pv) = eval_patch(points, probe.0, probe.1);
        let cross = pv.cross(pu);
        if cross.length() > threshold
            && let Some(n) = cross.try_normalize()
        {
            return (n, orthogonal_tangent(n, pv));
        }
        // Move towards the patch centre and try again.
        probe = (
            probe.0 + STEP * (0.5 - probe.0).signum() * 4.0,
            probe.1 + STEP * (0.5 - probe.1).signum(),
        );
    }
    (Vec3::Z, Vec3::X)
}

/// Newell's teapot in his own z-up coordinates, `level × level` quads per patch (at least 1).
pub fn newell_teapot(level: u32) -> Mesh {
    let level = level.max(1);
    let control: Vec<Vec3> = CONTROL_POINTS.iter().map(|&c| Vec3::from(c)).collect();
    let mut mesh = Mesh::default();
    let row = level + 1;
    for patch in &PATCHES {
        let points: [Vec3; 16] = std::array::from_fn(|k| control[patch[k] as usize]);
        let base = mesh.positions.len() as u32;
        for i in 0..=level {
            let u = i as f32 / level as f32;
            for j in 0..=level {
                let v = j as f32 / level as f32;
                let (p, _, _) = eval_patch(&points, u, v);
                let (n, t) = patch_frame(&points, u, v);
                mesh.positions.push(p);
                mesh.normals.push(n);
                mesh.tangents.push(t);
            }
        }
        for i in 0..level {
            for j in 0..level {
                let a = base + i * row + j;
                let b = a + row;
                // Counter-clockwise about the outward normal ∂P/∂v × ∂P/∂u.
                mesh.triangles.push([a, a + 1, b]);
                mesh.triangles.push([a + 1, b + 1, b]);
            }
        }
    }
    mesh.remove_degenerate_triangles();
    mesh
}

/// The teapot as the scenes use it: y-up, spout towards `+x`, centred, scaled by
/// [`TEAPOT_SCALE`] (see the module documentation).
pub fn teapot(level: u32) -> Mesh {
    let mut mesh = newell_teapot(level);
    let to_y_up = |p: Vec3| Vec3::new(p.x, p.z, -p.y);
    for p in &mut mesh.positions {
        *p = to_y_up(*p);
    }
    for n in &mut mesh.normals {
        *n = to_y_up(*n);
    }
    for t in &mut mesh.tangents {
        *t = to_y_up(*t);
    }
    let centre = mesh.bounds().map_or(Vec3::ZERO, |b| b.centre());
    for p in &mut mesh.positions {
        *p = (*p - centre) * TEAPOT_SCALE;
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_has_the_classic_size() {
        assert_eq!(CONTROL_POINTS.len(), 306);
        assert_eq!(PATCHES.len(), 32);
        assert!(PATCHES.iter().flatten().all(|&i| (i as usize) < 306));
    }

    #[test]
    fn normals_are_unit_and_finite_everywhere() {
        for level in [1, 2, 5, 16] {
            let mesh = teapot(level);
            mesh.validate().unwrap();
            for (i, n) in mesh.normals.iter().enumerate() {
                assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-4, "{i}: {n}");
            }
        }
    }

    #[test]
    fn normals_point_outwards() {
        // Body and lid: away from the vertical axis or upwards; bottom: downwards. The rim's
        // inner wall (radius below 1.45) faces the axis, so only its outer half is checked.
        let mesh = newell_teapot(8);
        let per_patch = mesh.positions.len() / 32;
        let mut bad = 0;
        for (k, (p, n)) in mesh.positions.iter().zip(&mesh.normals).enumerate() {
            let patch = k / per_patch;
            let radius = Vec3::new(p.x, p.y, 0.0).length();
            let outward = match patch {
                0..=3 if radius < 1.45 => true,
                0..=11 | 24..=27 => Vec3::new(p.x, p.y, 0.0).dot(*n) > -1e-3 || n.z > 0.0,
                20..=23 => n.z > -1e-3 || Vec3::new(p.x, p.y, 0.0).dot(*n) > 0.0,
                28..=31 => n.z < 1e-3,
                _ => true,
            };
            bad += usize::from(!outward);
        }
        assert_eq!(bad, 0);
    }

    #[test]
    fn collapsed_corners_take_the_flat_limit() {
        let mesh = newell_teapot(4);
        for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
            if (*p - Vec3::new(0.0, 0.0, 3.15)).length() < 1e-6 {
                assert!(n.z > 0.999, "knob apex normal {n}");
            }
            if p.length() < 1e-6 {
                assert!(n.z < -0.999, "bottom centre normal {n}");
            }
        }
    }

    #[test]
    fn y_up_teapot_is_upright_and_centred() {
        let b = teapot(4).bounds().unwrap();
        assert!(b.centre().length() < 1e-4);
        let size = b.size();
        assert!((size.y - 3.15 * TEAPOT_SCALE).abs() < 0.01, "{size}");
        assert!(size.x > size.y && size.x > size.z);
    }
}
