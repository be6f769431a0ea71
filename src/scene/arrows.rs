//! The shaking force drawn as an arrow at each robot's COM, one scale for a whole frame.

use glam::Vec3;

use super::build::{CaseView, locate, to_scene};
use super::palette::Colour;
use super::robot::{self, RobotLook};
use super::{Layer, Scene, Shape, Solid};
use crate::physics::Sample;
use crate::units::{DisplayUnit, measured};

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

/// The key's words for `scale_m_per_n`, per the unit the largest drawn peak (the one that gets
/// the longest arrow) reads in: "62.05 mm per N", and for a 20 s motion "24.82 mm per mN"
/// rather than "24818 mm per N". With one robot drawn this is its peak's unit, which may be
/// smaller than the force chart's, which holds both cases.
pub(super) fn scale_text(scale_m_per_n: f32) -> String {
    let largest_n = f64::from(FORCE_ARROW_MAX_M / scale_m_per_n);
    let unit = DisplayUnit::for_largest("N", largest_n);
    let mm_per_unit = 1000.0 * f64::from(scale_m_per_n) / unit.scale();
    format!("{} mm per {}", measured(mm_per_unit), unit.name())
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

    #[test]
    fn the_key_writes_the_scale_per_unit_of_the_largest_peak() {
        // The longest arrow, 120 mm, is the largest peak: the paper's 1.934 N over 1 s, and
        // 1.934 N / 400 = 4.835 mN over 20 s (forces go as 1/T^2).
        assert_eq!(scale_text(0.12 / 1.934), "62.05 mm per N");
        assert_eq!(scale_text(0.12 / (1.934 / 400.0)), "24.82 mm per mN");
        // Over 1000 s: 1.934 µN.
        assert_eq!(scale_text(0.12 / 1.934e-6), "62.05 mm per \u{b5}N");
    }
}
