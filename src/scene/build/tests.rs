//! The scene built from a comparison: its legend with and without a frame.

use super::*;
use crate::physics::{CaseSpec, MotionRequest};

#[test]
fn the_legend_without_a_frame_is_the_frames_legend() {
    let params = RobotParams::default();
    let comparison = Comparison::run(&params, &MotionRequest::paper(), &CaseSpec::PAPER)
        .expect("the paper's motion solves");
    let both = SceneOptions::for_cases(2, 0.3);
    let one = SceneOptions {
        robots: vec![(1, RobotLook::Solid)],
        ..SceneOptions::for_cases(2, 0.3)
    };
    for options in [both, one] {
        let rows = comparison_legend(&comparison, &options);
        let frame = comparison_scene_with(&params, &comparison, &options);
        assert_eq!(rows, frame.legend);
        // The short keys take the frame's scale: the same words as the full key's.
        let scale = frame.force_arrow_scale_text().expect("arrows are drawn");
        assert!(rows[1].text.ends_with(&format!("({scale})")), "{scale}");
        // The COM, the arrows, and each case's two paths.
        assert_eq!(rows.len(), 2 + 2 * comparison.cases.len());
        // The largest peak of the drawn robots (the quintic's 1.934 N with both, the
        // bang-bang's 1.314 N alone) gets the 120 mm arrow, or a little less for a round
        // scale: 62.05 mm per N written 60, 91.32 written 80.
        let largest_n = options
            .robots
            .iter()
            .map(|&(index, _)| comparison.cases[index].summary.peak_force_n)
            .fold(0.0, f64::max);
        let mm_per_n: f64 = rows[1]
            .text
            .rsplit_once('(')
            .and_then(|(_, scale)| scale.strip_suffix(" mm per N)"))
            .and_then(|number| number.parse().ok())
            .unwrap_or_else(|| panic!("no scale in {:?}", rows[1]));
        let round_mm_per_n = if largest_n > 1.5 { 60.0 } else { 80.0 };
        assert_eq!(mm_per_n, round_mm_per_n);
        let ghosts = rows
            .iter()
            .filter(|r| r.text.contains("translucent"))
            .count();
        assert_eq!(ghosts, usize::from(options.robots.len() == 2));
        // One arrow row, in the drawn robots' colours: one arrow for one robot.
        let Swatch::Arrows(second) = rows[1].swatch else {
            panic!("{:?}", rows[1]);
        };
        let one = options.robots.len() == 1;
        assert_eq!(rows[1].text.starts_with("arrow at the COM"), one);
        assert_eq!(second == rows[1].colour, one);
        if one {
            assert_eq!(second, palette::case_colour(1));
        }
    }
}
