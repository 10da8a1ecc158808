//! A bounding-volume hierarchy over a mesh's triangles, for shadow rays (any-hit queries).
//!
//! Built by median splits of the triangle centroids along the widest axis; ties are broken by
//! triangle index, so the tree, and every answer, is the same on every run.
//!
//! Layout (what [`Bvh::nodes`] and [`Bvh::triangles`] expose, e.g. for a GPU transcription of
//! [`Bvh::occluded`]): node 0 is the root; an inner node's left child directly follows it and
//! its right child is at [`BvhNode::start_or_right`]; a leaf's triangles are
//! `triangles[start_or_right .. start_or_right + count]`, each stored as its corners
//! `(a, b − a, c − a)`, the edges already subtracted so a transcription does the same
//! arithmetic. Traversal keeps a stack of [`Bvh::STACK_SIZE`] node indices, pushes the right
//! child below the left one, and skips an inner node's children when the stack is full.

use crate::mesh::Mesh;
use glam::Vec3;

const LEAF_SIZE: usize = 4;

/// One node of the hierarchy: its bounding box and where its children or triangles are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BvhNode {
    pub min: Vec3,
    pub max: Vec3,
    /// Leaf: first index into [`Bvh::triangles`]; inner node: index of the right child (the
    /// left one is next).
    pub start_or_right: u32,
    /// Triangles in the leaf; 0 for an inner node.
    pub count: u32,
}

/// The hierarchy, holding its own copy of the triangle corners.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<BvhNode>,
    /// Triangle corners `(a, b − a, c − a)` in leaf order.
    triangles: Vec<[Vec3; 3]>,
}

impl Bvh {
    /// Node indices the traversal stack of [`Bvh::occluded`] holds.
    pub const STACK_SIZE: usize = 64;

    /// The hierarchy over `mesh`'s triangles.
    pub fn build(mesh: &Mesh) -> Bvh {
        let corners: Vec<[Vec3; 3]> = mesh
            .triangles
            .iter()
            .map(|t| t.map(|i| mesh.positions[i as usize]))
            .collect();
        let centroids: Vec<Vec3> = corners.iter().map(|c| (c[0] + c[1] + c[2]) / 3.0).collect();
        let mut order: Vec<u32> = (0..corners.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * corners.len() / LEAF_SIZE + 1);
        if !order.is_empty() {
            build_node(&corners, &centroids, &mut order, 0, &mut nodes);
        }
        let triangles = order
            .iter()
            .map(|&i| {
                let [a, b, c] = corners[i as usize];
                [a, b - a, c - a]
            })
            .collect();
        Bvh { nodes, triangles }
    }

    /// The nodes, root first (empty for a mesh without triangles); see the module
    /// documentation for the layout.
    pub fn nodes(&self) -> &[BvhNode] {
        &self.nodes
    }

    /// The triangles as `(a, b − a, c − a)`, in the order the leaves index them.
    pub fn triangles(&self) -> &[[Vec3; 3]] {
        &self.triangles
    }

    /// Whether any triangle meets the segment `origin + t·direction`, `t ∈ (0, t_max)`.
    pub fn occluded(&self, origin: Vec3, direction: Vec3, t_max: f32) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let inv = direction.recip();
        let mut stack = [0u32; Self::STACK_SIZE];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let index = stack[top];
            let node = self.nodes[index as usize];
            if !slab_hit(node.min, node.max, origin, inv, t_max) {
                continue;
            }
            if node.count > 0 {
                let start = node.start_or_right as usize;
                for tri in &self.triangles[start..start + node.count as usize] {
                    if segment_hits_triangle(tri, origin, direction, t_max) {
                        return true;
                    }
                }
            } else if top + 2 <= stack.len() {
                // The left child directly follows its parent.
                stack[top] = node.start_or_right;
                stack[top + 1] = index + 1;
                top += 2;
            }
        }
        false
    }
}

fn build_node(
    corners: &[[Vec3; 3]],
    centroids: &[Vec3],
    order: &mut [u32],
    offset: usize,
    nodes: &mut Vec<BvhNode>,
) -> u32 {
    let (min, max) = order.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), &i| {
            let c = corners[i as usize];
            (
                lo.min(c[0]).min(c[1]).min(c[2]),
                hi.max(c[0]).max(c[1]).max(c[2]),
            )
        },
    );
    let me = nodes.len() as u32;
    nodes.push(BvhNode {
        min,
        max,
        start_or_right: offset as u32,
        count: order.len() as u32,
    });
    if order.len() <= LEAF_SIZE {
        return me;
    }
    let extent = max - min;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| {
        centroids[a as usize][axis]
            .total_cmp(&centroids[b as usize][axis])
            .then(a.cmp(&b))
    });
    let (left, right) = order.split_at_mut(mid);
    build_node(corners, centroids, left, offset, nodes);
    let right_index = build_node(corners, centroids, right, offset + mid, nodes);
    nodes[me as usize].start_or_right = right_index;
    nodes[me as usize].count = 0;
    me
}

#[inline]
fn slab_hit(min: Vec3, max: Vec3, origin: Vec3, inv: Vec3, t_max: f32) -> bool {
    let t0 = (min - origin) * inv;
    let t1 = (max - origin) * inv;
    let near = t0.min(t1).max_element().max(0.0);
    let far = t0.max(t1).min_element().min(t_max);
    near <= far
}

/// Möller–Trumbore for `tri = (a, b − a, c − a)`, `t ∈ (0, t_max)`.
#[inline]
fn segment_hits_triangle(tri: &[Vec3; 3], origin: Vec3, direction: Vec3, t_max: f32) -> bool {
    let [a, e1, e2] = *tri;
    let p = direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-20 {
        return false;
    }
    let inv = 1.0 / det;
    let tvec = origin - a;
    let u = tvec.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let q = tvec.cross(e1);
    let v = direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    let t = e2.dot(q) * inv;
    t > 0.0 && t < t_max
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_occludes_what_is_behind_it() {
        let mesh = Mesh::sphere(1.0, 16, 8);
        let bvh = Bvh::build(&mesh);
        let from = Vec3::new(0.0, 0.0, -3.0);
        assert!(bvh.occluded(from, Vec3::Z, 10.0));
        assert!(!bvh.occluded(from, Vec3::Z, 1.5));
        assert!(!bvh.occluded(from, Vec3::new(0.0, 1.0, 0.0), 10.0));
        assert!(!bvh.occluded(from, Vec3::new(1.2, 0.0, 3.0), 10.0));
        // Brute force agrees on a fan of rays.
        for k in 0..200 {
            let angle = k as f32 * 0.031;
            let dir = Vec3::new(angle.sin() * 0.5, angle.cos() * 0.3, 1.0);
            let brute = mesh.triangles.iter().any(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                segment_hits_triangle(&[a, b - a, c - a], from, dir, 10.0)
            });
            assert_eq!(bvh.occluded(from, dir, 10.0), brute, "ray {k}");
        }
    }
}
