//! The shaking force drawn as an arrow at each robot's COM, one scale for a whole frame.

use glam::Vec3;

use super::build::{CaseView, locate, to_scene};
use super::palette::{self, Colour};
use super::robot::{self, RobotLook};
use super::{Layer, Scene, Shape, Solid};
use crate::physics::Sample;
use crate::units::{DisplayUnit, without_trailing_zeros};

/// The longest force arrow in a frame; every arrow in it shares the scale.
const FORCE_ARROW_MAX_M: f64 = 0.12;
const FORCE_ARROW_RADIUS_M: f32 = 0.0045;
const FORCE_ARROW_HEAD_M: f32 = 0.022;
/// The dark rim round the solid robot's arrow: about a pixel at 1080p, where the shaft is ten.
const ARROW_RIM_M: f32 = 0.0012;

/// A frame's force arrows: their length per newton, and the unit their key writes it in (the
/// largest drawn peak's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrowScale {
    /// Metres of arrow per newton.
    pub m_per_n: f32,
    /// The unit the key writes the scale per.
    pub unit: DisplayUnit,
}

/// The arrows' scale: the largest peak |F| of the drawn cases gets the longest arrow, or a
/// little less, so the cases compare at a glance and the arrows stay readable for any motion.
/// The scale is a round number of millimetres per unit of the largest peak (60 mm per N, not
/// 62.05): the key reads at a glance, and nearby targets share a scale, so their arrows compare
/// between frames too. None where nothing is drawn to scale (no force, or a peak so small that
/// its scale overflows f32: a link may carry masses of 1e-300 kg).
pub(super) fn scale_for(cases: &[CaseView], robots: &[(usize, RobotLook)]) -> Option<ArrowScale> {
    let peak_n = robots
        .iter()
        .filter_map(|&(index, _)| cases.get(index))
        .flat_map(|case| case.samples.iter())
        .map(|s| s.force_n.norm())
        .fold(0.0, f64::max);
    if !(peak_n > 0.0 && peak_n.is_finite()) {
        return None;
    }
    let unit = DisplayUnit::for_largest("N", peak_n);
    let mm_per_unit = 1000.0 * FORCE_ARROW_MAX_M / (peak_n * unit.scale());
    let m_per_n = (round_down(mm_per_unit)? * unit.scale() / 1000.0) as f32;
    (m_per_n.is_finite() && m_per_n > 0.0).then_some(ArrowScale { m_per_n, unit })
}

/// Steps of at most a third: the longest arrow keeps at least three quarters of its length.
const ROUND_MANTISSAS: [f64; 10] = [1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0];

/// The largest round number (a `ROUND_MANTISSAS` times a power of ten) not above `value`,
/// give or take a billionth: 120 mm for 0.1 N is 1200 mm per N, whatever f64's last digit says.
fn round_down(value: f64) -> Option<f64> {
    if !(value > 0.0 && value.is_finite()) {
        return None;
    }
    // Nudged before the decade is taken, so 1200 does not fall into the decade below.
    let nudged = value * (1.0 + 1e-9);
    let power = 10f64.powf(nudged.log10().floor());
    ROUND_MANTISSAS
        .iter()
        .rev()
        .map(|mantissa| mantissa * power)
        .find(|&round| round <= nudged)
}

/// The key's words for a frame's arrows, in the unit of the largest drawn peak (the one that
/// gets the longest arrow): "60 mm per N", and for a 20 s motion "20 mm per mN" rather than
/// "20000 mm per N". With one robot drawn this is its peak's unit, which may be smaller than
/// the force chart's, which holds both cases.
pub(super) fn scale_text(scale: ArrowScale) -> String {
    let mm_per_unit = 1000.0 * f64::from(scale.m_per_n) / scale.unit.scale();
    format!("{} mm per {}", round_text(mm_per_unit), scale.unit.name())
}

/// A round number as written: "60", "2.5", "1200", "0.15"; f32's digits rounded away.
fn round_text(value: f64) -> String {
    if !(value.is_finite() && value != 0.0) {
        return format!("{value}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    // One digit after the leading one covers every mantissa (1.2, 2.5).
    let decimals = (1 - magnitude).clamp(0, 20) as usize;
    without_trailing_zeros(&format!("{value:.decimals$}")).to_owned()
}

/// The shaking force at time t, interpolated between samples.
pub fn force_at(samples: &[Sample], time_s: f64) -> Option<Vec3> {
    let (index, next, fraction) = locate(samples, time_s)?;
    let force = samples[index]
        .force_n
        .lerp(&samples[next].force_n, fraction);
    Some(to_scene(&force))
}

/// A see-through robot's arrow is a sleeve this many times as wide as a solid robot's, in
/// its case's colour see-through. Both robots' COMs stay close and their forces point alike
/// (along the motion), so two arrows of one width lay one over the other, and the later hid
/// the earlier. Drawn first, the sleeve keeps the solid robot's arrow in sight inside it, and
/// either tip reads against the other.
const SLEEVE_WIDTH: f32 = 2.0;
/// The sleeve's alpha: about the see-through robot's.
const SLEEVE_ALPHA: u8 = 140;

/// F as an arrow from the COM, drawn through the robot like the COM marker; for a see-through
/// robot, a wider see-through sleeve (to be added before the solid robot's arrow).
pub(super) fn add(
    scene: &mut Scene,
    com: Vec3,
    force_n: Vec3,
    scale: ArrowScale,
    (colour, look): (Colour, RobotLook),
) {
    let length = force_n.length() * scale.m_per_n;
    // Not drawn where too short to see, nor where a force is not a number.
    if length.is_nan() || length < 1e-4 {
        return;
    }
    let (radius_m, colour) = match look {
        RobotLook::Solid => (FORCE_ARROW_RADIUS_M, colour),
        RobotLook::Ghost => (
            SLEEVE_WIDTH * FORCE_ARROW_RADIUS_M,
            colour.with_alpha(SLEEVE_ALPHA),
        ),
    };
    let direction = force_n / force_n.length();
    // From the marker's rim, so the arrow never covers the COM itself.
    let base = com + direction * robot::COM_OUTLINE_RADIUS_M;
    let head = FORCE_ARROW_HEAD_M.min(0.5 * length);
    let neck = base + direction * (length - head);
    let tip = base + direction * length;
    // The solid robot's arrow in a dark rim, as its COM ball: the force points along the
    // motion, so the arrow lies on its own case's path, in its colour, and on a projector its
    // edges were lost in the path's. The overlay ignores depth and keeps the order given, so
    // the rim drawn first shows only round the arrow.
    if look == RobotLook::Solid {
        let rim = ARROW_RIM_M;
        for solid in [
            Solid::segment(
                Shape::Cylinder,
                base,
                neck,
                radius_m + rim,
                palette::COM_OUTLINE,
            ),
            Solid::segment(
                Shape::Cone,
                neck - direction * rim,
                tip + direction * (2.0 * rim),
                HEAD_WIDTH * radius_m + rim,
                palette::COM_OUTLINE,
            ),
        ] {
            scene.solids.push(solid.with_layer(Layer::Overlay));
        }
    }
    for solid in [
        Solid::segment(Shape::Cylinder, base, neck, radius_m, colour),
        Solid::segment(Shape::Cone, neck, tip, HEAD_WIDTH * radius_m, colour),
    ] {
        scene
            .solids
            .push(solid.with_layer(Layer::Overlay).with_emissive(0.35));
    }
    scene.label_keep_clear.extend(keep_clear_along(
        base,
        direction * length,
        HEAD_WIDTH * radius_m,
    ));
}

/// The head's radius against the shaft's.
const HEAD_WIDTH: f32 = 2.2;

/// Spheres of `radius_m` (the arrow's head's) side by side from `base` along `arrow`, which
/// labels keep off: "COM" and "start" were drawn touching the arrow.
fn keep_clear_along(base: Vec3, arrow: Vec3, radius_m: f32) -> impl Iterator<Item = (Vec3, f32)> {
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
            let radius_m = HEAD_WIDTH * FORCE_ARROW_RADIUS_M;
            let spheres: Vec<(Vec3, f32)> = keep_clear_along(base, arrow, radius_m).collect();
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
                assert!(r <= radius_m + 1e-7);
            }
        }
    }

    #[test]
    fn the_key_writes_the_scale_per_unit_of_the_largest_peak() {
        // The longest arrow, 120 mm, is the largest peak: the paper's 1.934 N over 1 s (62.05
        // mm per N, written 60), and 1.934 N / 400 = 4.835 mN over 20 s (forces go as 1/T^2;
        // 24.82 mm per mN, written 20). Over 1000 s: 1.934 µN.
        let views = |peak_n: f64| scale_for_peak(peak_n).map(scale_text);
        assert_eq!(views(1.934).as_deref(), Some("60 mm per N"));
        assert_eq!(views(1.934 / 400.0).as_deref(), Some("20 mm per mN"));
        assert_eq!(views(1.934e-6).as_deref(), Some("60 mm per \u{b5}N"));
        // 120 mm for 0.5 N is 240 mm per N, just under 250; 0.1 N makes 1200, 1.2 N exactly
        // 100 (not the decade below's 80).
        assert_eq!(views(0.5).as_deref(), Some("200 mm per N"));
        assert_eq!(views(0.1).as_deref(), Some("1200 mm per N"));
        assert_eq!(views(1.2).as_deref(), Some("100 mm per N"));
        // The chart's unit at a prefix's edge: 10 mN reads in newtons (a hundredth of one).
        assert_eq!(views(0.01).as_deref(), Some("12000 mm per N"));
        assert_eq!(views(0.0099).as_deref(), Some("12 mm per mN"));
        // No force, or one whose scale overflows f32: no arrows.
        assert_eq!(views(0.0), None);
        assert_eq!(views(1e-300), None);
    }

    #[test]
    fn the_round_scale_keeps_the_longest_arrow_between_three_quarters_and_all_of_its_length() {
        // Peaks from 10 µN to 100 N, 97 per decade.
        for step in 0..=680 {
            let peak_n = 1e-5 * 10f64.powf(f64::from(step) / 97.0);
            let scale = scale_for_peak(peak_n).expect("a positive peak has a scale");
            let longest_m = peak_n * f64::from(scale.m_per_n);
            assert!(
                (0.75 * FORCE_ARROW_MAX_M..=FORCE_ARROW_MAX_M * (1.0 + 1e-6)).contains(&longest_m),
                "{peak_n} N: {longest_m} m"
            );
            // In the unit the charts write that peak in.
            assert_eq!(
                scale.unit,
                DisplayUnit::for_largest("N", peak_n),
                "{peak_n} N"
            );
            // The key's number is one of the round mantissas times a power of ten.
            let text = scale_text(scale);
            let number: f64 = text
                .split(' ')
                .next()
                .and_then(|n| n.parse().ok())
                .unwrap_or_else(|| panic!("{text}"));
            let mantissa = number / 10f64.powf(number.log10().floor());
            assert!(
                ROUND_MANTISSAS.iter().any(|m| (m - mantissa).abs() < 1e-6),
                "{peak_n} N: {text}"
            );
        }
    }

    /// The scale for one case whose largest |F| is `peak_n`.
    fn scale_for_peak(peak_n: f64) -> Option<ArrowScale> {
        let samples = [crate::physics::Sample {
            force_n: nalgebra::Vector3::new(0.0, 0.6 * peak_n, 0.8 * peak_n),
            ..crate::physics::Sample::default()
        }];
        let case = CaseView {
            samples: &samples,
            name: "test/case",
            colour: super::super::palette::case_colour(0),
        };
        scale_for(&[case], &[(0, RobotLook::Solid)])
    }
}
