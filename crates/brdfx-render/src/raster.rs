//! Triangle visibility: which triangle a primary ray through a sample point hits first, and
//! where.
//!
//! Each triangle is set up once as affine functions of the pixel coordinates (homogeneous
//! rasterisation, after Olano & Greer 1997): with the primary ray `o + t·d` affine in `(x, y)`
//! (see [`crate::camera::RayGenerator`]), the Möller–Trumbore numerators of the barycentrics
//! `u`, `v`, their determinant `w` and the numerator of `t` are affine in `(x, y)`, so coverage is
//! three sign tests and the hit is exactly the ray's: `u = U/w`, `v = V/w`, `t = T/w`, perspective
//! correct by construction, with no clipping (a point behind the camera has `t ≤ 0`).
//!
//! The coefficients are computed in `f64` relative to each triangle's screen rectangle and
//! stored in `f32`. Each row's span is solved from the conditions once, then the conditions
//! are stepped along it as one four-lane vector. Coverage admits a barycentric slack of
//! [`EDGE_SLACK`] so that triangles sharing an edge leave no pinholes (the depth test settles
//! the overlap, the lower triangle index winning ties, so the result does not depend on
//! scheduling).

use crate::camera::{Camera, RayGenerator};
use crate::mesh::Mesh;
use glam::{DVec3, Vec3, Vec4};

/// Coverage slack in barycentric units.
pub const EDGE_SLACK: f32 = 2e-5;

/// `c + dx·x + dy·y` for pixel coordinates relative to a triangle's origin.
#[derive(Clone, Copy, Debug, Default)]
struct Affine2 {
    c: f32,
    dx: f32,
    dy: f32,
}

impl Affine2 {
    #[inline(always)]
    fn at(self, x: f32, y: f32) -> f32 {
        self.c + self.dx * x + self.dy * y
    }

    /// `base·dir(x, y)` as an affine function about `(ox, oy)`, for `dir = d0 + x·dx + y·dy`.
    #[inline(always)]
    fn dot(base: DVec3, d0: DVec3, ddx: DVec3, ddy: DVec3, ox: f64, oy: f64) -> Affine2 {
        let (c, dx, dy) = (base.dot(d0), base.dot(ddx), base.dot(ddy));
        Affine2 {
            c: (c + dx * ox + dy * oy) as f32,
            dx: dx as f32,
            dy: dy as f32,
        }
    }
}

/// One triangle ready to rasterise.
#[derive(Clone, Copy, Debug)]
pub struct RasterTriangle {
    /// Inclusive pixel rectangle that may hold covered sample points.
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
    ox: f32,
    oy: f32,
    /// `s·U`, `s·V`, `s·(w − U − V)`: all `≥ 0` inside.
    e0: Affine2,
    e1: Affine2,
    e2: Affine2,
    /// `s·w`, positive where the ray meets the triangle's plane in front of the camera.
    w: Affine2,
    /// `s·T`, so `t = T/w`.
    t: Affine2,
    /// The inside conditions as bounds on the column, for [`RasterTriangle::row_span`].
    bounds: [ColumnBound; 4],
}

/// One inside condition `g(x, y) = base(y) + slope·x ≥ 0` solved for `x` along a row:
/// `x ≥ −base/slope` for a positive slope, `x ≤ −base/slope` for a negative one, all or
/// nothing for a zero slope.
#[derive(Clone, Copy, Debug)]
struct ColumnBound {
    c: f32,
    dy: f32,
    /// `−1/slope`, or 0 for a zero slope.
    neg_inv_slope: f32,
    side: BoundSide,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum BoundSide {
    Lower,
    Upper,
    Constant,
}

impl ColumnBound {
    /// `e + slack·w ≥ 0`.
    fn new(e: Affine2, w: Affine2, slack: f32) -> Self {
        let slope = e.dx + slack * w.dx;
        let side = if slope > 0.0 {
            BoundSide::Lower
        } else if slope < 0.0 {
            BoundSide::Upper
        } else {
            BoundSide::Constant
        };
        Self {
            c: e.c + slack * w.c,
            dy: e.dy + slack * w.dy,
            neg_inv_slope: if side == BoundSide::Constant {
                0.0
            } else {
                -1.0 / slope
            },
            side,
        }
    }
}

/// Where a ray meets a triangle: `P = (1 − u − v)·A + u·B + v·C`, at ray parameter `t` (the
/// depth along the view axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub u: f32,
    pub v: f32,
    pub t: f32,
}

impl RasterTriangle {
    /// The pixel columns of row `y` whose sample points, at `y + offset.1` and
    /// `x + offset.0`, may be covered: the solution of the four affine inside conditions along
    /// the row, widened against rounding (the caller still tests each pixel).
    #[inline]
    pub fn row_span(&self, y: u32, offset: (f32, f32)) -> Option<(u32, u32)> {
        let yy = y as f32 + offset.1 - self.oy;
        let (mut lo, mut hi) = (f32::NEG_INFINITY, f32::INFINITY);
        for bound in &self.bounds {
            let base = bound.c + bound.dy * yy;
            match bound.side {
                BoundSide::Lower => lo = lo.max(base * bound.neg_inv_slope),
                BoundSide::Upper => hi = hi.min(base * bound.neg_inv_slope),
                BoundSide::Constant if base < 0.0 => return None,
                BoundSide::Constant => {}
            }
        }
        // Columns x with x + offset.0 − ox in [lo, hi].
        let shift = self.ox - offset.0;
        // Widened by two pixels, so truncation can stand in for floor and ceil (which are
        // library calls on baseline x86-64).
        let first = (lo + shift - 2.0).max(self.x0 as f32);
        let last = (hi + shift + 2.0).min(self.x1 as f32);
        (first <= last).then_some((first as u32, last as u32))
    }

    /// The barycentrics `(u, v)` of the ray through `(x, y)`, without the coverage test (for
    /// shading a sample the visibility pass found covered).
    #[inline(always)]
    pub fn barycentrics(&self, x: f32, y: f32) -> (f32, f32) {
        let (x, y) = (x - self.ox, y - self.oy);
        let inv_w = 1.0 / self.w.at(x, y);
        (self.e0.at(x, y) * inv_w, self.e1.at(x, y) * inv_w)
    }

    /// Depth-tests row `y`, columns `columns` (from [`RasterTriangle::row_span`]), against
    /// the row's `depth` and `ids` slices (indexed by column), writing `index` where this
    /// triangle is nearer. The inside conditions `e + slack·w ≥ 0` (which also imply `w > 0`)
    /// are stepped along the row as one four-lane vector; a sample with `w = 0` gets an
    /// infinite depth and never wins.
    #[inline]
    pub fn rasterise_row(
        &self,
        index: u32,
        y: u32,
        columns: (u32, u32),
        offset: (f32, f32),
        depth: &mut [f32],
        ids: &mut [u32],
    ) {
        let (x0, x1) = columns;
        let yy = y as f32 + offset.1 - self.oy;
        let xx = x0 as f32 + offset.0 - self.ox;
        let w = self.w;
        let slackened = |e: Affine2| {
            (
                e.at(xx, yy) + EDGE_SLACK * w.at(xx, yy),
                e.dx + EDGE_SLACK * w.dx,
            )
        };
        let ((g0, s0), (g1, s1), (g2, s2)) =
            (slackened(self.e0), slackened(self.e1), slackened(self.e2));
        let mut g = Vec4::new(g0, g1, g2, w.at(xx, yy));
        let step = Vec4::new(s0, s1, s2, w.dx);
        let mut t = self.t.at(xx, yy);
        let x0 = x0 as usize;
        let x1 = x1 as usize;
        for (d, id) in depth[x0..=x1].iter_mut().zip(&mut ids[x0..=x1]) {
            if g.cmpge(Vec4::ZERO).all() {
                let z = t / g.w;
                if z > 0.0 && z < *d {
                    *d = z;
                    *id = index;
                }
            }
            g += step;
            t += self.t.dx;
        }
    }

    /// Coverage and depth at pixel coordinates `(x, y)`: the hit if the sample is inside and in
    /// front of the camera.
    #[inline(always)]
    pub fn hit(&self, x: f32, y: f32) -> Option<Hit> {
        let (x, y) = (x - self.ox, y - self.oy);
        let w = self.w.at(x, y);
        let slack = -EDGE_SLACK * w;
        let e0 = self.e0.at(x, y);
        let e1 = self.e1.at(x, y);
        let e2 = self.e2.at(x, y);
        if w > 0.0 && e0 >= slack && e1 >= slack && e2 >= slack {
            let inv_w = 1.0 / w;
            let t = self.t.at(x, y) * inv_w;
            if t > 0.0 {
                return Some(Hit {
                    u: e0 * inv_w,
                    v: e1 * inv_w,
                    t,
                });
            }
        }
        None
    }
}

/// Maps world points to pixel coordinates: the inverse of the ray generator.
struct Projector {
    rays: RayGenerator,
    right: Vec3,
    up: Vec3,
    forward: Vec3,
    /// Pixels per unit along `right` and `up` on the image plane.
    per_right: f32,
    per_up: f32,
}

impl Projector {
    fn new(camera: &Camera) -> Self {
        let b = camera.basis();
        let rays = camera.ray_generator();
        // One pixel step moves the ray along `right` (x) or `up` (y) only.
        Self {
            rays,
            right: b.right,
            up: b.up,
            forward: b.forward,
            per_right: 1.0 / (rays.dir_dx + rays.origin_dx).dot(b.right),
            per_up: 1.0 / (rays.dir_dy + rays.origin_dy).dot(b.up),
        }
    }

    /// The screen position of `p`, `None` at or behind a pinhole's eye.
    #[inline]
    fn project(&self, p: Vec3) -> Option<(f32, f32)> {
        let q = if self.rays.is_perspective() {
            let rel = p - self.rays.origin0;
            let z = rel.dot(self.forward);
            if z <= 1e-9 {
                return None;
            }
            rel * (1.0 / z) - self.rays.dir0
        } else {
            p - self.rays.origin0
        };
        Some((
            q.dot(self.right) * self.per_right,
            q.dot(self.up) * self.per_up,
        ))
    }
}

/// Sets up every triangle of `mesh` for `camera`; `None` for a triangle that cannot be seen
/// (behind the camera, off screen, or seen exactly edge-on).
pub fn setup_triangles(mesh: &Mesh, camera: &Camera) -> Vec<Option<RasterTriangle>> {
    use rayon::prelude::*;
    let projector = Projector::new(camera);
    mesh.triangles
        .par_iter()
        .map(|tri| setup_triangle(mesh, camera, &projector, tri))
        .collect()
}

#[inline]
fn setup_triangle(
    mesh: &Mesh,
    camera: &Camera,
    projector: &Projector,
    tri: &[u32; 3],
) -> Option<RasterTriangle> {
    let rays = &projector.rays;
    let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
    let (w_px, h_px) = (camera.width as f32, camera.height as f32);
    // Screen rectangle, the whole screen when the triangle crosses a pinhole's eye plane.
    let projected = [a, b, c].map(|p| projector.project(p));
    let (mut lo, mut hi) = (
        (f32::INFINITY, f32::INFINITY),
        (f32::NEG_INFINITY, f32::NEG_INFINITY),
    );
    let visible = projected.iter().filter(|p| p.is_some()).count();
    if visible == 0 {
        return None;
    }
    if visible < 3 {
        lo = (0.0, 0.0);
        hi = (w_px, h_px);
    } else {
        for (x, y) in projected.into_iter().flatten() {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
    }
    if !(lo.0.is_finite() && lo.1.is_finite() && hi.0.is_finite() && hi.1.is_finite()) {
        return None;
    }
    let x0 = (lo.0 - 1.0).floor().max(0.0);
    let y0 = (lo.1 - 1.0).floor().max(0.0);
    let x1 = (hi.0 + 1.0).floor().min(w_px - 1.0);
    let y1 = (hi.1 + 1.0).floor().min(h_px - 1.0);
    if x0 > x1 || y0 > y1 {
        return None;
    }
    let (ox, oy) = (f64::from(x0), f64::from(y0));

    let [a, b, c] = [a, b, c].map(|p| p.as_dvec3());
    let (e1, e2) = (b - a, c - a);
    let (e0f, e1f, wf, tf) = if rays.is_perspective() {
        let tvec = rays.origin0.as_dvec3() - a;
        let (ua, vb, wc) = (e2.cross(tvec), tvec.cross(e1), e2.cross(e1));
        let k = e2.dot(vb);
        if k == 0.0 || !k.is_finite() {
            return None;
        }
        let s = k.signum();
        let (d0, ddx, ddy) = (
            rays.dir0.as_dvec3(),
            rays.dir_dx.as_dvec3(),
            rays.dir_dy.as_dvec3(),
        );
        let f = |v: DVec3| Affine2::dot(s * v, d0, ddx, ddy, ox, oy);
        let t = Affine2 {
            c: (s * k) as f32,
            dx: 0.0,
            dy: 0.0,
        };
        (f(ua), f(vb), f(wc), t)
    } else {
        let d = rays.dir0.as_dvec3();
        let det = d.dot(e2.cross(e1));
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let s = det.signum();
        // tvec(x, y) = origin(x, y) − a, affine: apply each fixed vector to it.
        let (t0, tdx, tdy) = (
            rays.origin0.as_dvec3() - a,
            rays.origin_dx.as_dvec3(),
            rays.origin_dy.as_dvec3(),
        );
        let f = |v: DVec3| Affine2::dot(s * v, t0, tdx, tdy, ox, oy);
        let w = Affine2 {
            c: (s * det) as f32,
            dx: 0.0,
            dy: 0.0,
        };
        (f(d.cross(e2)), f(e1.cross(d)), w, f(e1.cross(e2)))
    };
    let e2f = Affine2 {
        c: wf.c - e0f.c - e1f.c,
        dx: wf.dx - e0f.dx - e1f.dx,
        dy: wf.dy - e0f.dy - e1f.dy,
    };
    Some(RasterTriangle {
        x0: x0 as u32,
        y0: y0 as u32,
        x1: x1 as u32,
        y1: y1 as u32,
        ox: ox as f32,
        oy: oy as f32,
        e0: e0f,
        e1: e1f,
        e2: e2f,
        w: wf,
        t: tf,
        bounds: [
            ColumnBound::new(e0f, wf, EDGE_SLACK),
            ColumnBound::new(e1f, wf, EDGE_SLACK),
            ColumnBound::new(e2f, wf, EDGE_SLACK),
            ColumnBound::new(wf, wf, 0.0),
        ],
    })
}

/// Triangle indices per horizontal band of `band_height` rows, each list in increasing
/// triangle order.
pub fn bin_into_bands(
    triangles: &[Option<RasterTriangle>],
    image_height: u32,
    band_height: u32,
) -> Vec<Vec<u32>> {
    let bands = image_height.div_ceil(band_height) as usize;
    let mut lists = vec![Vec::new(); bands];
    for (index, tri) in triangles.iter().enumerate() {
        if let Some(tri) = tri {
            for band in (tri.y0 / band_height)..=(tri.y1 / band_height) {
                lists[band as usize].push(index as u32);
            }
        }
    }
    lists
}

/// A band's visibility buffer: the nearest triangle per pixel for one sample position.
pub struct VisibilityBuffer {
    pub width: u32,
    pub rows: u32,
    /// Ray parameter of the nearest hit, `+∞` where none.
    pub depth: Vec<f32>,
    /// The nearest triangle's index, [`VisibilityBuffer::NONE`] where none.
    pub triangle: Vec<u32>,
}

impl VisibilityBuffer {
    pub const NONE: u32 = u32::MAX;

    pub fn new() -> Self {
        Self {
            width: 0,
            rows: 0,
            depth: Vec::new(),
            triangle: Vec::new(),
        }
    }

    /// Clears the buffer for a band of `rows × width` pixels.
    pub fn reset(&mut self, width: u32, rows: u32) {
        let n = (width * rows) as usize;
        self.width = width;
        self.rows = rows;
        self.depth.clear();
        self.depth.resize(n, f32::INFINITY);
        self.triangle.clear();
        self.triangle.resize(n, Self::NONE);
    }

    /// Rasterises the listed triangles for the band starting at image row `band_y0`, sampling
    /// each pixel at `(i + offset.0, j + offset.1)`.
    pub fn rasterise(
        &mut self,
        triangles: &[Option<RasterTriangle>],
        list: &[u32],
        band_y0: u32,
        offset: (f32, f32),
    ) {
        let band_y1 = band_y0 + self.rows - 1;
        for &index in list {
            let Some(tri) = &triangles[index as usize] else {
                continue;
            };
            let (y0, y1) = (tri.y0.max(band_y0), tri.y1.min(band_y1));
            for y in y0..=y1 {
                let Some(columns) = tri.row_span(y, offset) else {
                    continue;
                };
                let row = ((y - band_y0) * self.width) as usize;
                let end = row + self.width as usize;
                tri.rasterise_row(
                    index,
                    y,
                    columns,
                    offset,
                    &mut self.depth[row..end],
                    &mut self.triangle[row..end],
                );
            }
        }
    }
}

impl Default for VisibilityBuffer {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Projection;

    fn camera(projection: Projection) -> Camera {
        Camera {
            position: Vec3::new(0.3, 0.2, 4.0),
            look_at: Vec3::ZERO,
            up: Vec3::Y,
            projection,
            width: 40,
            height: 30,
        }
    }

    /// The raster hit agrees with a direct ray–triangle intersection at every pixel.
    #[test]
    fn hits_match_ray_intersection() {
        let mesh = Mesh::sphere(1.0, 12, 6);
        for projection in [
            Projection::Perspective {
                fov_y_degrees: 40.0,
            },
            Projection::Orthographic { height: 3.0 },
        ] {
            let cam = camera(projection);
            let setups = setup_triangles(&mesh, &cam);
            let rays = cam.ray_generator();
            let mut covered = 0;
            for (index, tri) in mesh.triangles.iter().enumerate() {
                let Some(setup) = &setups[index] else {
                    continue;
                };
                let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
                for j in 0..cam.height {
                    for i in 0..cam.width {
                        let (x, y) = (i as f32 + 0.5, j as f32 + 0.5);
                        let ray = rays.ray(x, y);
                        if let Some(hit) = setup.hit(x, y) {
                            covered += 1;
                            assert!((setup.x0..=setup.x1).contains(&i));
                            assert!((setup.y0..=setup.y1).contains(&j));
                            let p = a + hit.u * (b - a) + hit.v * (c - a);
                            let q = ray.origin + hit.t * ray.direction;
                            assert!((p - q).length() < 1e-4, "{p} vs {q}");
                            assert!(hit.u >= -1e-3 && hit.v >= -1e-3 && hit.u + hit.v <= 1.001);
                        }
                    }
                }
            }
            assert!(covered > 100);
        }
    }

    #[test]
    fn closed_mesh_has_no_pinholes() {
        // Every pixel whose centre ray meets the sphere's tessellation well inside its
        // silhouette is covered by some triangle.
        let mesh = Mesh::sphere(1.0, 24, 12);
        let cam = camera(Projection::Perspective {
            fov_y_degrees: 40.0,
        });
        let setups = setup_triangles(&mesh, &cam);
        let lists = bin_into_bands(&setups, cam.height, 8);
        let mut missing = 0;
        for (band, list) in lists.iter().enumerate() {
            let y0 = band as u32 * 8;
            let rows = 8.min(cam.height - y0);
            let mut vis = VisibilityBuffer::new();
            vis.reset(cam.width, rows);
            vis.rasterise(&setups, list, y0, (0.5, 0.5));
            for r in 0..rows {
                for i in 0..cam.width {
                    let ray = cam.pixel_centre_ray(i, y0 + r);
                    let d = ray.direction.normalize();
                    let b = ray.origin.dot(d);
                    let disc = b * b - ray.origin.length_squared() + 0.9 * 0.9;
                    if disc > 0.0
                        && vis.triangle[(r * cam.width + i) as usize] == VisibilityBuffer::NONE
                    {
                        missing += 1;
                    }
                }
            }
        }
        assert_eq!(missing, 0);
    }
}
