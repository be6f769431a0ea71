//! The draw order of a scene's solids: pure, so it is tested without a GPU.
//!
//! Opaque solids are grouped by shape (fewer draw calls), translucent ones sorted back to front
//! (so blending composes correctly), overlays last; consecutive instances of one shape in one
//! layer become one instanced draw call.

use glam::Vec3;

use crate::scene::{Layer, Shape, Solid};

/// One draw call: a run of consecutive instances of one shape in one layer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct DrawRun {
    pub(super) layer: Layer,
    pub(super) shape: Shape,
    pub(super) instances: std::ops::Range<u32>,
}

/// The solids in the order they are drawn, seen from `eye`.
pub(super) fn draw_order(solids: &[Solid], eye: Vec3) -> Vec<&Solid> {
    let mut ordered: Vec<&Solid> = Vec::with_capacity(solids.len());
    for shape in Shape::ALL {
        ordered.extend(
            solids
                .iter()
                .filter(|s| s.layer == Layer::Opaque && s.shape == shape),
        );
    }
    let distance = |s: &Solid| {
        s.transform
            .transform_point3(Vec3::ZERO)
            .distance_squared(eye)
    };
    let mut translucent: Vec<&Solid> = solids
        .iter()
        .filter(|s| s.layer == Layer::Translucent)
        .collect();
    translucent.sort_by(|a, b| distance(b).total_cmp(&distance(a)));
    ordered.extend(translucent);
    ordered.extend(solids.iter().filter(|s| s.layer == Layer::Overlay));
    ordered
}

/// Groups ordered solids into draw calls.
pub(super) fn draw_runs(ordered: &[&Solid]) -> Vec<DrawRun> {
    let mut runs: Vec<DrawRun> = Vec::new();
    for (index, solid) in ordered.iter().enumerate() {
        let index = index as u32;
        match runs.last_mut() {
            Some(run) if run.layer == solid.layer && run.shape == solid.shape => {
                run.instances.end = index + 1;
            }
            _ => runs.push(DrawRun {
                layer: solid.layer,
                shape: solid.shape,
                instances: index..index + 1,
            }),
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::palette;

    fn sphere(x: f32, layer: Layer) -> Solid {
        Solid::sphere(Vec3::new(x, 0.0, 0.0), 0.01, palette::COM).with_layer(layer)
    }

    fn cylinder() -> Solid {
        Solid::segment(Shape::Cylinder, Vec3::ZERO, Vec3::Z, 0.01, palette::LEG)
    }

    #[test]
    fn opaque_first_by_shape_translucent_far_to_near_overlay_last() {
        let solids = [
            sphere(0.0, Layer::Overlay),
            sphere(1.0, Layer::Translucent),
            cylinder(),
            sphere(5.0, Layer::Translucent),
            sphere(3.0, Layer::Opaque),
            cylinder(),
        ];
        let eye = Vec3::new(-10.0, 0.0, 0.0);
        let ordered = draw_order(&solids, eye);
        let kinds: Vec<(Layer, Shape)> = ordered.iter().map(|s| (s.layer, s.shape)).collect();
        // Opaque grouped by shape (the two cylinders together), whatever the scene's order.
        assert_eq!(
            kinds[..3],
            [
                (Layer::Opaque, Shape::Cylinder),
                (Layer::Opaque, Shape::Cylinder),
                (Layer::Opaque, Shape::Sphere)
            ]
        );
        // The far translucent sphere (x = 5, 15 m from the eye) before the near one.
        let translucent_x: Vec<f32> = ordered[3..5]
            .iter()
            .map(|s| s.transform.transform_point3(Vec3::ZERO).x)
            .collect();
        assert_eq!(translucent_x, [5.0, 1.0]);
        assert_eq!(kinds[5], (Layer::Overlay, Shape::Sphere));
        let runs = draw_runs(&ordered);
        let layers: Vec<(Layer, Shape)> = runs.iter().map(|r| (r.layer, r.shape)).collect();
        assert_eq!(
            layers,
            [
                (Layer::Opaque, Shape::Cylinder),
                (Layer::Opaque, Shape::Sphere),
                (Layer::Translucent, Shape::Sphere),
                (Layer::Overlay, Shape::Sphere)
            ]
        );
        assert_eq!(runs[0].instances, 0..2);
        assert_eq!(runs[2].instances, 3..5);
    }
}
