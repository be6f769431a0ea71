//! The unit meshes (cube, cylinder, sphere, cone), counter-clockwise seen from outside.

use std::f32::consts::TAU;

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

use crate::scene::Shape;

/// One vertex of a unit mesh, as the vertex shader reads it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// The position in the mesh's unit coordinates.
    pub position: [f32; 3],
    /// The unit outward normal; zero where none is defined.
    pub normal: [f32; 3],
}

/// Vertices and u32 indices of every unit mesh in one pair of buffers; indices are absolute
/// because WebGL2 has no base vertex.
#[derive(Debug, Default)]
pub struct MeshSet {
    /// The vertices of every shape, one shape after another.
    pub vertices: Vec<MeshVertex>,
    /// Triangle-list indices into `vertices`, three per triangle.
    pub indices: Vec<u32>,
    /// Index range per shape, in `Shape::ALL` order.
    pub ranges: Vec<std::ops::Range<u32>>,
}

const SEGMENTS: u32 = 24;
const RINGS: u32 = 14;

impl MeshSet {
    /// Builds every unit mesh, in `Shape::ALL` order.
    pub fn build() -> Self {
        let mut set = MeshSet::default();
        for shape in Shape::ALL {
            let start = set.indices.len() as u32;
            match shape {
                Shape::Cube => set.cube(),
                Shape::Cylinder => set.cylinder(),
                Shape::Sphere => set.sphere(),
                Shape::Cone => set.cone(),
            }
            set.ranges.push(start..set.indices.len() as u32);
        }
        set
    }

    /// The index range that draws one shape.
    pub fn range(&self, shape: Shape) -> std::ops::Range<u32> {
        let index = Shape::ALL.iter().position(|s| *s == shape).unwrap_or(0);
        self.ranges[index].clone()
    }

    fn vertex(&mut self, position: Vec3, normal: Vec3) -> u32 {
        self.vertices.push(MeshVertex {
            position: position.into(),
            normal: normal.normalize_or_zero().into(),
        });
        self.vertices.len() as u32 - 1
    }

    fn cube(&mut self) {
        // (normal, u, v) with u x v = normal, so (-u-v, u-v, u+v, -u+v) runs counter-clockwise.
        let faces = [
            (Vec3::X, Vec3::Y, Vec3::Z),
            (Vec3::NEG_X, Vec3::Z, Vec3::Y),
            (Vec3::Y, Vec3::Z, Vec3::X),
            (Vec3::NEG_Y, Vec3::X, Vec3::Z),
            (Vec3::Z, Vec3::X, Vec3::Y),
            (Vec3::NEG_Z, Vec3::Y, Vec3::X),
        ];
        for (n, u, v) in faces {
            let corners = [n - u - v, n + u - v, n + u + v, n - u + v];
            let first = self.vertex(corners[0], n);
            for corner in &corners[1..] {
                self.vertex(*corner, n);
            }
            self.indices
                .extend([first, first + 1, first + 2, first, first + 2, first + 3]);
        }
    }

    fn ring_point(k: u32) -> Vec3 {
        let angle = TAU * k as f32 / SEGMENTS as f32;
        Vec3::new(angle.cos(), angle.sin(), 0.0)
    }

    /// A flat disc at height z facing `normal` (+z or -z).
    fn cap(&mut self, z: f32, normal: Vec3) {
        let centre = self.vertex(Vec3::new(0.0, 0.0, z), normal);
        let first = self.vertices.len() as u32;
        for k in 0..=SEGMENTS {
            self.vertex(Self::ring_point(k) + Vec3::Z * z, normal);
        }
        for k in 0..SEGMENTS {
            let (a, b) = (first + k, first + k + 1);
            if normal.z > 0.0 {
                self.indices.extend([centre, a, b]);
            } else {
                self.indices.extend([centre, b, a]);
            }
        }
    }

    fn cylinder(&mut self) {
        let first = self.vertices.len() as u32;
        for k in 0..=SEGMENTS {
            let radial = Self::ring_point(k);
            self.vertex(radial, radial);
            self.vertex(radial + Vec3::Z, radial);
        }
        for k in 0..SEGMENTS {
            let (b0, t0, b1, t1) = (
                first + 2 * k,
                first + 2 * k + 1,
                first + 2 * k + 2,
                first + 2 * k + 3,
            );
            self.indices.extend([b0, b1, t1, b0, t1, t0]);
        }
        self.cap(1.0, Vec3::Z);
        self.cap(0.0, Vec3::NEG_Z);
    }

    fn sphere(&mut self) {
        let first = self.vertices.len() as u32;
        for j in 0..=RINGS {
            let latitude =
                -std::f32::consts::FRAC_PI_2 + std::f32::consts::PI * j as f32 / RINGS as f32;
            for k in 0..=SEGMENTS {
                let ring = Self::ring_point(k) * latitude.cos();
                let point = Vec3::new(ring.x, ring.y, latitude.sin());
                self.vertex(point, point);
            }
        }
        let row = SEGMENTS + 1;
        for j in 0..RINGS {
            for k in 0..SEGMENTS {
                let (a, b) = (first + j * row + k, first + j * row + k + 1);
                let (c, d) = (a + row, b + row);
                // At the poles one triangle of each quad has zero area: leave it out.
                if j > 0 {
                    self.indices.extend([a, b, d]);
                }
                if j + 1 < RINGS {
                    self.indices.extend([a, d, c]);
                }
            }
        }
    }

    fn cone(&mut self) {
        for k in 0..SEGMENTS {
            let (p0, p1) = (Self::ring_point(k), Self::ring_point(k + 1));
            // For radius 1 and height 1 the side normal is (cos, sin, 1), normalised.
            let a = self.vertex(p0, p0 + Vec3::Z);
            let b = self.vertex(p1, p1 + Vec3::Z);
            let mid = (p0 + p1).normalize();
            let apex = self.vertex(Vec3::Z, mid + Vec3::Z);
            self.indices.extend([a, b, apex]);
        }
        self.cap(0.0, Vec3::NEG_Z);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_triangle_faces_outwards() {
        let set = MeshSet::build();
        for shape in Shape::ALL {
            let range = set.range(shape);
            let centroid = match shape {
                Shape::Cube | Shape::Sphere => Vec3::ZERO,
                Shape::Cylinder => Vec3::Z * 0.5,
                Shape::Cone => Vec3::Z * 0.25,
            };
            for triangle in set.indices[range.start as usize..range.end as usize].chunks(3) {
                let [a, b, c] =
                    [0, 1, 2].map(|i| Vec3::from(set.vertices[triangle[i] as usize].position));
                let normal = (b - a).cross(c - a);
                let outward = (a + b + c) / 3.0 - centroid;
                assert!(
                    normal.dot(outward) > 0.0,
                    "{shape:?} triangle {triangle:?} faces inwards"
                );
            }
        }
    }
}
