//! The scene built from a comparison: its legend with and without a frame.

use super::*;
use crate::physics::{CaseSpec, MotionRequest};
use crate::scene::{Layer, Shape, Solid, Swatch};

/// The prototype and the paper's motion, both cases solved.
fn paper_comparison() -> (RobotParams, Comparison) {
    let params = RobotParams::default();
    let comparison = Comparison::run(&params, &MotionRequest::paper(), &CaseSpec::PAPER)
        .expect("the paper's motion solves");
    (params, comparison)
}

#[test]
fn the_legend_without_a_frame_is_the_frames_legend() {
    let (params, comparison) = paper_comparison();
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
            .filter(|r| r.text.contains("(translucent robot)"))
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

#[test]
fn the_translucent_robots_arrow_is_a_wider_see_through_sleeve_under_the_solid_ones() {
    // Mid-motion both COMs stand close and both forces point along the motion: arrows of one
    // width lay one over the other.
    let (params, comparison) = paper_comparison();
    let time_s = 0.3;
    let options = SceneOptions::for_cases(2, time_s);
    let frame = comparison_scene_with(&params, &comparison, &options);
    // The arrows' parts: what the frame has that the same frame without arrows has not.
    let plain = SceneOptions {
        show_force_arrows: false,
        ..options
    };
    let plain = comparison_scene_with(&params, &comparison, &plain);
    let arrow_parts: Vec<&Solid> = frame
        .solids
        .iter()
        .filter(|s| !plain.solids.contains(s))
        .collect();
    assert!(arrow_parts.iter().all(|s| s.layer == Layer::Overlay));
    let of_shape = |shape: Shape| -> Vec<&Solid> {
        arrow_parts
            .iter()
            .copied()
            .filter(|s| s.shape == shape)
            .collect()
    };
    let shafts = of_shape(Shape::Cylinder);
    let [sleeve, rim, core] = shafts.as_slice() else {
        panic!(
            "three arrow shafts (sleeve, rim, core), found {}",
            shafts.len()
        );
    };
    // The overlay is drawn in order: the sleeve first, so the solid robot's arrow shows on it,
    // then the solid robot's dark rim, a little wider than its arrow, under it.
    let radius_m = |s: &Solid| s.transform.transform_vector3(glam::Vec3::X).length();
    assert!((radius_m(sleeve) / radius_m(core) - 2.0).abs() < 1e-4);
    let rim_m = radius_m(rim) - radius_m(core);
    assert!((0.5e-3..2e-3).contains(&rim_m), "a rim of {rim_m} m");
    assert_eq!(rim.colour, palette::COM_OUTLINE);
    assert_eq!(
        sleeve.colour,
        palette::case_colour(0).with_alpha(sleeve.colour.a)
    );
    assert!(sleeve.colour.a < 200, "{:?}", sleeve.colour);
    assert_eq!(core.colour, palette::case_colour(1));
    // Each arrow, shaft and head, stays |F| long at the frame's scale: the baseline's the
    // quintic's at t, the core the bang-bang's constant 1.314 N.
    let scale = frame.force_arrow_scale.expect("arrows are drawn").m_per_n;
    let heads = of_shape(Shape::Cone);
    let [sleeve_head, rim_head, core_head] = heads.as_slice() else {
        panic!("three arrow heads, found {}", heads.len());
    };
    // The rim's head reaches past the arrow's tip and below its neck, and is wider.
    let along = |s: &Solid| s.transform.transform_vector3(glam::Vec3::Z).length();
    assert!(along(rim_head) > along(core_head) + 2.0 * rim_m);
    assert!(radius_m(rim_head) > radius_m(core_head));
    assert_eq!(rim_head.colour, palette::COM_OUTLINE);
    for (index, (shaft, head)) in [(sleeve, *sleeve_head), (core, *core_head)]
        .into_iter()
        .enumerate()
    {
        let force_n = arrows::force_at(&comparison.cases[index].samples, time_s)
            .expect("t is inside the motion")
            .length();
        let length_m = along(shaft) + along(head);
        assert!(
            (length_m - force_n * scale).abs() < 1e-5,
            "case {index}: {length_m} m for {force_n} N"
        );
    }
}

#[test]
fn the_translucent_robots_com_is_a_halo_round_the_solid_robots_ball() {
    let (params, comparison) = paper_comparison();
    let time_s = 0.3;
    let frame = comparison_scene_with(&params, &comparison, &SceneOptions::for_cases(2, time_s));
    let com = |index: usize| {
        pose_at(&params, &comparison.cases[index].samples, time_s)
            .expect("t is inside the motion")
            .com
    };
    let radius_m = |s: &Solid| s.transform.transform_vector3(glam::Vec3::X).length();
    let centre = |s: &Solid| s.transform.transform_point3(glam::Vec3::ZERO);
    let balls: Vec<(usize, &Solid)> = frame
        .solids
        .iter()
        .enumerate()
        .filter(|(_, s)| s.layer == Layer::Overlay && s.shape == Shape::Sphere)
        .collect();
    // The largest mark at the baseline's COM (its path's bead for the instant is there too).
    let halo = balls
        .iter()
        .filter(|(_, s)| centre(s).distance(com(0)) < 1e-6)
        .max_by(|a, b| radius_m(a.1).total_cmp(&radius_m(b.1)))
        .expect("the baseline's COM is marked");
    let solid_ball = balls
        .iter()
        .find(|(_, s)| centre(s).distance(com(1)) < 1e-6 && s.colour == palette::COM)
        .expect("the balanced robot's ball");
    // The two COMs stand closer than a ball's width: a mark the size of the ball or smaller
    // would hide behind it.
    assert!(com(0).distance(com(1)) < robot::COM_OUTLINE_RADIUS_M);
    assert!(radius_m(halo.1) > robot::COM_OUTLINE_RADIUS_M * 1.2);
    assert_eq!(
        halo.1.colour,
        palette::case_colour(0).with_alpha(halo.1.colour.a)
    );
    assert!(halo.1.colour.a < 200);
    // Drawn first, so the solid ball stays whole on top of it.
    assert!(halo.0 < solid_ball.0);
}

#[test]
fn a_payload_is_a_steel_block_under_each_platform_and_a_row_of_the_key() {
    let mut params = RobotParams::default();
    let request = MotionRequest::paper();
    let blocks = |scene: &Scene| -> Vec<Solid> {
        scene
            .solids
            .iter()
            .filter(|s| s.shape == Shape::Cube && s.colour == palette::PAYLOAD)
            .cloned()
            .collect()
    };
    let bare = Comparison::run(&params, &request, &CaseSpec::PAPER).expect("solves");
    let options = SceneOptions::for_cases(2, 0.3);
    let scene = comparison_scene_with(&params, &bare, &options);
    assert!(blocks(&scene).is_empty());
    assert!(!scene.legend.iter().any(|row| row.swatch == Swatch::Block));
    params.masses.payload_kg = 0.5;
    let carrying = Comparison::run(&params, &request, &CaseSpec::PAPER).expect("solves");
    let solid_only = SceneOptions {
        robots: vec![(1, RobotLook::Solid)],
        ..SceneOptions::for_cases(2, 0.3)
    };
    let scene = comparison_scene_with(&params, &carrying, &solid_only);
    let [block] = blocks(&scene).try_into().expect("one block for one robot");
    // 0.5 kg of steel (7850 kg/m^3) is a cube of 39.9 mm: (0.5 / 7850)^(1/3) = 0.03993 m.
    // The unit cube is [-1, 1]^3: its x column is half the side.
    let side_m = 2.0 * block.transform.x_axis.truncate().length();
    assert!((side_m - 0.039_93).abs() < 1e-4, "{side_m}");
    // Under the platform, touching its underside (the platform's half side is 24 mm).
    let pose = pose_at(&params, &carrying.cases[1].samples, 0.3).expect("a pose");
    let below = pose.platform - block.origin();
    assert!(below.x.abs() < 1e-6 && below.y.abs() < 1e-6, "{below:?}");
    assert!((below.z - (0.024 + 0.5 * side_m)).abs() < 1e-4, "{below:?}");
    // Named beside it, once: on the solid robot.
    let named = |scene: &Scene| {
        scene
            .labels
            .iter()
            .filter(|label| label.text == "payload 0.5 kg")
            .count()
    };
    assert_eq!(named(&scene), 1);
    // Its anchor lies outside the block's keep-clear sphere, which a context label inside it
    // could never leave (it would be dropped): a 2 kg block's too.
    for kg in [0.5, 2.0, 1e6] {
        params.masses.payload_kg = kg;
        let heavy = Comparison::run(&params, &request, &CaseSpec::PAPER).expect("solves");
        let scene = comparison_scene_with(&params, &heavy, &solid_only);
        let [block] = blocks(&scene).try_into().expect("one block");
        let label = scene
            .labels
            .iter()
            .find(|label| label.text.starts_with("payload "))
            .expect("named");
        let (_, keep_clear_m) = scene
            .label_keep_clear
            .iter()
            .copied()
            .find(|(centre, _)| *centre == block.origin())
            .expect("the block is kept clear of");
        assert!(
            label.anchor.distance(block.origin()) > keep_clear_m,
            "{kg} kg"
        );
    }
    params.masses.payload_kg = 0.5;
    let row = scene.legend.last().expect("rows");
    assert_eq!(row.swatch, Swatch::Block);
    assert!(row.text.contains("the payload, 0.5 kg"), "{}", row.text);
    // Both robots carry it: a block each (the translucent one's in its case's colour).
    let cubes = |scene: &Scene| {
        scene
            .solids
            .iter()
            .filter(|s| s.shape == Shape::Cube)
            .count()
    };
    let with = comparison_scene_with(&params, &carrying, &options);
    let without = comparison_scene_with(&RobotParams::default(), &bare, &options);
    assert_eq!(cubes(&with), cubes(&without) + 2);
    assert_eq!(named(&with), 1);
}
