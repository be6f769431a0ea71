//! The shaking force drawn as an arrow at each robot's COM, one scale for a whole frame.

use glam::Vec3;

use super::build::{CaseView, locate, to_scene};
use super::palette::Colour;
use super::robot::{self, RobotLook};
use super::{Layer, Scene, Shape, Solid};
use crate::physics::Sample;

/// The longest force arrow in a frame; every arrow in it shares the scale.
const FORCE_ARROW_MAX_M: f32 = 0.12;
const FORCE_ARROW_RADIUS_M: f32 = 0.0045;
const FORCE_ARROW_HEAD_M: f32 = 0.022;

/// Metres of arrow per newton: the largest peak |F| of the drawn cases gets the longest arrow,
/// so the cases compare at a glance and the arrows stay readable for any motion.
pub(super) fn scale_m_per_n(cases: &[CaseView], robots: &[(usize, RobotLook)]) -> Option<f32> {
    let peak = robots
        .iter()
        .filter_map(|&(index, _)| cases.get(index))
        .flat_map(|case| case.samples.iter())
        .map(|s| s.force_n.norm())
        .fold(0.0, f64::max);
    (peak > 0.0).then(|| FORCE_ARROW_MAX_M / peak as f32)
}

/// The shaking force at time t, interpolated between samples.
pub fn force_at(samples: &[Sample], time_s: f64) -> Option<Vec3> {
    let (index, next, fraction) = locate(samples, time_s)?;
    let force = samples[index]
        .force_n
        .lerp(&samples[next].force_n, fraction);
    Some(to_scene(&force))
}

/// F as an arrow from the COM, drawn through the robot like the COM marker.
pub(super) fn add(scene: &mut Scene, com: Vec3, force_n: Vec3, scale_m_per_n: f32, colour: Colour) {
    let length = force_n.length() * scale_m_per_n;
    if length < 1e-4 {
        return;
    }
    let direction = force_n / force_n.length();
    // From the marker's rim, so the arrow never covers the COM itself.
    let base = com + direction * robot::COM_OUTLINE_RADIUS_M;
    let head = FORCE_ARROW_HEAD_M.min(0.5 * length);
    let neck = base + direction * (length - head);
    for solid in [
        Solid::segment(Shape::Cylinder, base, neck, FORCE_ARROW_RADIUS_M, colour),
        Solid::segment(
            Shape::Cone,
            neck,
            base + direction * length,
            2.2 * FORCE_ARROW_RADIUS_M,
            colour,
        ),
    ] {
        scene
            .solids
            .push(solid.with_layer(Layer::Overlay).with_emissive(0.35));
    }
    scene
        .label_keep_clear
        .extend(keep_clear_along(base, direction * length));
}

/// Spheres as wide as the arrow's head, side by side from `base` along `arrow`, which labels
/// keep off: "COM" and "start" were drawn touching the arrow.
fn keep_clear_along(base: Vec3, arrow: Vec3) -> impl Iterator<Item = (Vec3, f32)> {
    let radius_m = 2.2 * FORCE_ARROW_RADIUS_M;
    let count = (arrow.length() / (2.0 * radius_m)).ceil().max(1.0) as usize;
    (0..count).map(move |k| {
        let along = (k as f32 + 0.5) / count as f32;
        (base + arrow * along, radius_m)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kept_clear_spheres_cover_the_whole_arrow_and_no_more() {
        let base = Vec3::new(0.1, -0.2, 0.05);
        for arrow in [
            Vec3::new(0.0, 0.0, 0.12),
            Vec3::new(0.03, -0.02, 0.0),
            Vec3::X * 1e-3,
        ] {
            let spheres: Vec<(Vec3, f32)> = keep_clear_along(base, arrow).collect();
            // Every point of the shaft lies in a sphere (spheres of radius r every 2r at most).
            for step in 0..=200 {
                let point = base + arrow * (step as f32 / 200.0);
                assert!(
                    spheres
                        .iter()
                        .any(|&(centre, r)| centre.distance(point) <= r + 1e-6),
                    "{point} of {arrow} is uncovered"
                );
            }
            // None reaches further than a sphere's radius beyond either end.
            for &(centre, r) in &spheres {
                let t = (centre - base).dot(arrow) / arrow.length_squared();
                assert!((0.0..=1.0).contains(&t), "{centre} is off the arrow");
                assert!(r <= 2.2 * FORCE_ARROW_RADIUS_M + 1e-7);
            }
        }
    }
}
