//! The pinhole and orthographic cameras: primary rays and the equivalent view/projection
//! matrices.
//!
//! Pixel coordinates: `x` grows to the right and `y` downwards, row 0 is the top of the image,
//! and pixel `(i, j)` covers `[i, i+1) × [j, j+1)` with its centre at `(i + ½, j + ½)`.
//! The camera looks from `position` towards `look_at`; `up` fixes the roll (it need not be
//! orthogonal to the view direction, only not parallel to it). Angles are degrees in the
//! public fields, radians inside.

use glam::{Mat4, Vec3};

/// How the camera projects.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// A pinhole with this vertical field of view, degrees, in `(0, 180)`.
    Perspective { fov_y_degrees: f32 },
    /// Parallel rays; the image spans `height` scene units vertically.
    Orthographic { height: f32 },
}

/// A camera with its image size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub position: Vec3,
    pub look_at: Vec3,
    pub up: Vec3,
    pub projection: Projection,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

/// The orthonormal camera frame: `right`, `up` and `forward` (towards `look_at`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraBasis {
    pub right: Vec3,
    pub up: Vec3,
    pub forward: Vec3,
}

/// A ray `origin + t · direction`. `direction` is not normalised (see [`RayGenerator`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    pub direction: Vec3,
}

/// Primary rays as affine functions of the pixel coordinates `(x, y)`:
/// `origin = origin0 + x·origin_dx + y·origin_dy`, `direction = dir0 + x·dir_dx + y·dir_dy`.
/// For a pinhole the origin is constant; for an orthographic camera the direction is. The
/// direction is unnormalised, with unit component along `forward`, so the ray parameter `t`
/// is the depth along the view axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayGenerator {
    pub origin0: Vec3,
    pub origin_dx: Vec3,
    pub origin_dy: Vec3,
    pub dir0: Vec3,
    pub dir_dx: Vec3,
    pub dir_dy: Vec3,
}

impl RayGenerator {
    /// The ray through pixel coordinates `(x, y)`.
    #[inline]
    pub fn ray(&self, x: f32, y: f32) -> Ray {
        Ray {
            origin: self.origin0 + x * self.origin_dx + y * self.origin_dy,
            direction: self.dir0 + x * self.dir_dx + y * self.dir_dy,
        }
    }

    /// Whether the camera is a pinhole (constant origin).
    pub fn is_perspective(&self) -> bool {
        self.origin_dx == Vec3::ZERO && self.origin_dy == Vec3::ZERO
    }
}

impl Camera {
    /// Width over height.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height.max(1) as f32
    }

    /// The camera frame. Falls back to a perpendicular `up` when `up` is parallel to the view
    /// direction (the scene validation refuses that case; this keeps the maths total).
    pub fn basis(&self) -> CameraBasis {
        let forward = (self.look_at - self.position)
            .try_normalize()
            .unwrap_or(Vec3::NEG_Z);
        let right = forward
            .cross(self.up)
            .try_normalize()
            .unwrap_or_else(|| forward.any_orthonormal_vector());
        CameraBasis {
            right,
            up: right.cross(forward),
            forward,
        }
    }

    /// Half the extent of the image plane at unit depth (perspective) or in scene units
    /// (orthographic), vertically.
    fn half_height(&self) -> f32 {
        match self.projection {
            Projection::Perspective { fov_y_degrees } => (0.5 * fov_y_degrees.to_radians()).tan(),
            Projection::Orthographic { height } => 0.5 * height,
        }
    }

    /// Primary rays for this camera (see [`RayGenerator`]).
    pub fn ray_generator(&self) -> RayGenerator {
        let b = self.basis();
        let half_h = self.half_height();
        let half_w = half_h * self.aspect();
        // Screen point at pixel (x, y): (2x/W − 1)·half_w·right + (1 − 2y/H)·half_h·up.
        let sx = 2.0 * half_w / self.width.max(1) as f32 * b.right;
        let sy = -2.0 * half_h / self.height.max(1) as f32 * b.up;
        let corner = -half_w * b.right + half_h * b.up;
        match self.projection {
            Projection::Perspective { .. } => RayGenerator {
                origin0: self.position,
                origin_dx: Vec3::ZERO,
                origin_dy: Vec3::ZERO,
                dir0: b.forward + corner,
                dir_dx: sx,
                dir_dy: sy,
            },
            Projection::Orthographic { .. } => RayGenerator {
                origin0: self.position + corner,
                origin_dx: sx,
                origin_dy: sy,
                dir0: b.forward,
                dir_dx: Vec3::ZERO,
                dir_dy: Vec3::ZERO,
            },
        }
    }

    /// The ray through the centre of pixel `(i, j)`.
    pub fn pixel_centre_ray(&self, i: u32, j: u32) -> Ray {
        self.ray_generator().ray(i as f32 + 0.5, j as f32 + 0.5)
    }

    /// The right-handed world-to-view matrix (the camera looks down `−z` in view space).
    pub fn view_matrix(&self) -> Mat4 {
        let b = self.basis();
        Mat4::look_to_rh(self.position, b.forward, b.up)
    }

    /// The view-to-clip matrix with depth mapped to `[0, 1]` (the wgpu/Vulkan/D3D convention),
    /// `y` up in clip space. Consistent with [`Camera::ray_generator`]: a point on the ray
    /// through pixel `(x, y)` lands at NDC `(2x/W − 1, 1 − 2y/H)`.
    pub fn projection_matrix(&self, near: f32, far: f32) -> Mat4 {
        match self.projection {
            Projection::Perspective { fov_y_degrees } => {
                Mat4::perspective_rh(fov_y_degrees.to_radians(), self.aspect(), near, far)
            }
            Projection::Orthographic { height } => {
                let half_h = 0.5 * height;
                let half_w = half_h * self.aspect();
                Mat4::orthographic_rh(-half_w, half_w, -half_h, half_h, near, far)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(projection: Projection) -> Camera {
        Camera {
            position: Vec3::new(1.0, 2.0, 5.0),
            look_at: Vec3::new(0.0, 0.5, 0.0),
            up: Vec3::Y,
            projection,
            width: 64,
            height: 32,
        }
    }

    #[test]
    fn rays_agree_with_the_matrices() {
        for projection in [
            Projection::Perspective {
                fov_y_degrees: 40.0,
            },
            Projection::Orthographic { height: 3.0 },
        ] {
            let cam = camera(projection);
            let clip = cam.projection_matrix(0.1, 100.0) * cam.view_matrix();
            for (x, y) in [(0.5, 0.5), (10.0, 20.0), (63.5, 31.5), (32.0, 16.0)] {
                let ray = cam.ray_generator().ray(x, y);
                let p = ray.origin + 3.0 * ray.direction;
                let ndc = clip.project_point3(p);
                let expected = (2.0 * x / 64.0 - 1.0, 1.0 - 2.0 * y / 32.0);
                assert!((ndc.x - expected.0).abs() < 1e-4, "{ndc} vs {expected:?}");
                assert!((ndc.y - expected.1).abs() < 1e-4, "{ndc} vs {expected:?}");
            }
        }
    }

    #[test]
    fn centre_ray_looks_at_the_target() {
        let cam = camera(Projection::Perspective {
            fov_y_degrees: 30.0,
        });
        let ray = cam.ray_generator().ray(32.0, 16.0);
        let towards = (cam.look_at - cam.position).normalize();
        assert!((ray.direction.normalize() - towards).length() < 1e-5);
        assert!((ray.direction.dot(cam.basis().forward) - 1.0).abs() < 1e-5);
    }
}
