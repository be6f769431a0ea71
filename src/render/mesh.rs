//! The unit meshes (cube, cylinder, sphere, cone) at two levels of detail, counter-clockwise seen
//! from outside.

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

/// How finely the round shapes are tessellated.
///
/// On a software rasteriser the triangles, not the pixels, are most of a frame's cost: the
/// paper's scene has about 600 cylinders and 100 spheres (paths, beads, legs), 120 000 triangles
/// at `Fine`, 30 000 at `Coarse`. `Coarse` is for frames that move while frames are slow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MeshDetail {
    /// 24 segments around, 14 rings on a sphere: smooth silhouettes for still pictures.
    #[default]
    Fine,
    /// 8 segments around (10 and 6 rings on a sphere).
    Coarse,
}

impl MeshDetail {
    /// Every level, in the order `MeshSet` stores them.
    pub const ALL: [MeshDetail; 2] = [MeshDetail::Fine, MeshDetail::Coarse];

    /// Segments around the axis of cylinders and cones.
    fn segments(self) -> u32 {
        match self {
            MeshDetail::Fine => 24,
            MeshDetail::Coarse => 8,
        }
    }

    /// Segments around, and rings from pole to pole, of a sphere.
    fn sphere_grid(self) -> (u32, u32) {
        match self {
            MeshDetail::Fine => (24, 14),
            MeshDetail::Coarse => (10, 6),
        }
    }
}

/// Vertices and u32 indices of every unit mesh at every detail in one pair of buffers; indices
/// are absolute because WebGL2 has no base vertex.
#[derive(Debug, Default)]
pub struct MeshSet {
    /// The vertices of every shape, one shape after another.
    pub vertices: Vec<MeshVertex>,
    /// Triangle-list indices into `vertices`, three per triangle.
    pub indices: Vec<u32>,
    /// Index range per detail and shape, in `MeshDetail::ALL` and `Shape::ALL` order.
    pub ranges: Vec<std::ops::Range<u32>>,
}

impl MeshSet {
    /// Builds every unit mesh at every detail.
    pub fn build() -> Self {
        let mut set = MeshSet::default();
        for detail in MeshDetail::ALL {
            for shape in Shape::ALL {
                let start = set.indices.len() as u32;
                match shape {
                    Shape::Cube => set.cube(),
                    Shape::Cylinder => set.cylinder(detail.segments()),
                    Shape::Sphere => set.sphere(detail.sphere_grid()),
                    Shape::Cone => set.cone(detail.segments()),
                }
                set.ranges.push(start..set.indices.len() as u32);
            }
        }
        set
    }

    /// The index range that draws one shape at one detail.
    pub fn range(&self, shape: Shape, detail: MeshDetail) -> std::ops::Range<u32> {
        let shape_index = Shape::ALL.iter().position(|s| *s == shape).unwrap_or(0);
        let detail_index = MeshDetail::ALL
            .iter()
            .position(|d| *d == detail)
            .unwrap_or(0);
        self.ranges[detail_index * Shape::ALL.len() + shape_index].clone()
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

    /// Point `k` of `segments` on the unit circle in the xy plane.
    fn ring_point(k: u32, segments: u32) -> Vec3 {
        let angle = TAU * k as f32 / segments as f32;
        Vec3::new(angle.cos(), angle.sin(), 0.0)
    }

    /// A flat disc at height z facing `normal` (+z or -z).
    fn cap(&mut self, z: f32, normal: Vec3, segments: u32) {
        let centre = self.vertex(Vec3::new(0.0, 0.0, z), normal);
        let first = self.vertices.len() as u32;
        for k in 0..=segments {
            self.vertex(Self::ring_point(k, segments) + Vec3::Z * z, normal);
        }
        for k in 0..segments {
            let (a, b) = (first + k, first + k + 1);
            if normal.z > 0.0 {
                self.indices.extend([centre, a, b]);
            } else {
                self.indices.extend([centre, b, a]);
            }
        }
    }

    fn cylinder(&mut self, segments: u32) {
        let first = self.vertices.len() as u32;
        for k in 0..=segments {
            let radial = Self::ring_point(k, segments);
            self.vertex(radial, radial);
            self.vertex(radial + Vec3::Z, radial);
        }
        for k in 0..segments {
            let (b0, t0, b1, t1) = (
                first + 2 * k,
                first + 2 * k + 1,
                first + 2 * k + 2,
                first + 2 * k + 3,
            );
            self.indices.extend([b0, b1, t1, b0, t1, t0]);
        }
        self.cap(1.0, Vec3::Z, segments);
        self.cap(0.0, Vec3::NEG_Z, segments);
    }

    fn sphere(&mut self, (segments, rings): (u32, u32)) {
        let first = self.vertices.len() as u32;
        for j in 0..=rings {
            let latitude =
                -std::f32::consts::FRAC_PI_2 + std::f32::consts::PI * j as f32 / rings as f32;
            for k in 0..=segments {
                let ring = Self::ring_point(k, segments) * latitude.cos();
                let point = Vec3::new(ring.x, ring.y, latitude.sin());
                self.vertex(point, point);
            }
        }
        let row = segments + 1;
        for j in 0..rings {
            for k in 0..segments {
                let (a, b) = (first + j * row + k, first + j * row + k + 1);
                let (c, d) = (a + row, b + row);
                // At the poles one triangle of each quad has zero area: leave it out.
                if j > 0 {
                    self.indices.extend([a, b, d]);
                }
                if j + 1 < rings {
                    self.indices.extend([a, d, c]);
                }
            }
        }
    }

    fn cone(&mut self, segments: u32) {
        for k in 0..segments {
            let (p0, p1) = (
                Self::ring_point(k, segments),
                Self::ring_point(k + 1, segments),
            );
            // For radius 1 and height 1 the side normal is (cos, sin, 1), normalised.
            let a = self.vertex(p0, p0 + Vec3::Z);
            let b = self.vertex(p1, p1 + Vec3::Z);
            let mid = (p0 + p1).normalize();
            let apex = self.vertex(Vec3::Z, mid + Vec3::Z);
            self.indices.extend([a, b, apex]);
        }
        self.cap(0.0, Vec3::NEG_Z, segments);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn triangles(set: &MeshSet, shape: Shape, detail: MeshDetail) -> Vec<[Vec3; 3]> {
        let range = set.range(shape, detail);
        set.indices[range.start as usize..range.end as usize]
            .chunks(3)
            .map(|t| [0, 1, 2].map(|i| Vec3::from(set.vertices[t[i] as usize].position)))
            .collect()
    }

    #[test]
    fn every_triangle_faces_outwards() {
        let set = MeshSet::build();
        for detail in MeshDetail::ALL {
            for shape in Shape::ALL {
                let centroid = match shape {
                    Shape::Cube | Shape::Sphere => Vec3::ZERO,
                    Shape::Cylinder => Vec3::Z * 0.5,
                    Shape::Cone => Vec3::Z * 0.25,
                };
                for [a, b, c] in triangles(&set, shape, detail) {
                    let normal = (b - a).cross(c - a);
                    let outward = (a + b + c) / 3.0 - centroid;
                    assert!(
                        normal.dot(outward) > 0.0,
                        "{shape:?} at {detail:?}: a triangle faces inwards"
                    );
                }
            }
        }
    }

    /// The surface area of each unit mesh against the shape's own (4 pi for the sphere, 4 pi for
    /// the cylinder with its caps, pi (1 + sqrt 2) for the cone): an inscribed polygon with n
    /// sides has sin(2 pi / n) n / (2 pi) of the circle's area, so both levels fall a little
    /// short, the coarse one more, and each draws the shape it is labelled with.
    #[test]
    fn both_levels_draw_the_same_unit_shapes() {
        use std::f32::consts::PI;
        let set = MeshSet::build();
        let area = |shape, detail| -> f32 {
            triangles(&set, shape, detail)
                .iter()
                .map(|[a, b, c]| 0.5 * (*b - *a).cross(*c - *a).length())
                .sum()
        };
        let exact = [
            (Shape::Cube, 24.0),
            (Shape::Cylinder, 4.0 * PI),
            (Shape::Sphere, 4.0 * PI),
            (Shape::Cone, PI * (1.0 + 2f32.sqrt())),
        ];
        for (shape, exact_area) in exact {
            let fine = area(shape, MeshDetail::Fine) / exact_area;
            let coarse = area(shape, MeshDetail::Coarse) / exact_area;
            assert!((0.97..=1.0001).contains(&fine), "{shape:?} fine: {fine}");
            assert!(
                (0.8..=1.0001).contains(&coarse),
                "{shape:?} coarse: {coarse}"
            );
            assert!(coarse <= fine + 1e-4, "{shape:?}: {coarse} > {fine}");
        }
        // The coarse level is the one with far fewer triangles for the round shapes.
        for shape in [Shape::Cylinder, Shape::Sphere, Shape::Cone] {
            let fine = set.range(shape, MeshDetail::Fine).len();
            let coarse = set.range(shape, MeshDetail::Coarse).len();
            assert!(coarse * 2 < fine, "{shape:?}: {coarse} vs {fine} indices");
        }
    }
}
