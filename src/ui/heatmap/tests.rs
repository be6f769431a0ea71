//! The map as painted: its words inside it, the start's name, and the status key's counts.

use super::*;
use crate::physics::map::Plane;

fn spec(plane: Plane, at_m: f64) -> MapSpec {
    MapSpec {
        plane,
        at_m,
        extent_m: 0.15,
        resolution: 25,
    }
}

#[test]
fn the_start_says_its_height_where_it_lies_off_the_slice() {
    let home = Vec3::new(0.0, 0.0, 0.0);
    // The paper's motion: from home to a target 0.11 m below it.
    assert_eq!(
        start_name(&spec(Plane::Xy, -0.11), &home),
        "start (z = 0.000 m)"
    );
    // The slice's normal is the axis named: y for the zx plane.
    assert_eq!(
        start_name(&spec(Plane::Zx, 0.05), &Vec3::new(0.0, 0.02, 0.3)),
        "start (y = 0.020 m)"
    );
    // On the slice, to within the last digit shown.
    assert_eq!(start_name(&spec(Plane::Yz, 0.0), &home), "start");
    assert_eq!(
        start_name(&spec(Plane::Yz, 0.0), &Vec3::new(0.0002, 0.1, 0.1)),
        "start"
    );
}

/// Every text shape the map paints, with where it lies, for a map shown `width_pt` wide.
fn painted_words(map: &ReductionMap, width_pt: f32) -> (Rect, Vec<(String, Rect)>) {
    let mut canvas = Rect::NOTHING;
    let words = crate::ui::test_paint::painted_words(vec2(width_pt, 900.0), 1, |ui| {
        let target_m = Some(map.cells[0].target_m);
        show(ui, map, MapQuantity::Force, target_m, 14.0);
        // The title and the canvas the map allocated, and nothing to their right.
        canvas = ui.min_rect();
    });
    let words = words
        .into_iter()
        .map(|word| (word.text, word.rect))
        .collect();
    (canvas, words)
}

/// The paper's motion mapped on a 9 × 9 xy slice through its target, `extent_m` each way.
fn paper_map(extent_m: f64) -> ReductionMap {
    let params = crate::physics::RobotParams::default();
    let request = crate::physics::MotionRequest::paper();
    crate::physics::map::map_plane(
        &params,
        &params,
        &request,
        &crate::physics::CaseSpec::PAPER,
        &MapSpec {
            resolution: 9,
            extent_m,
            ..spec(Plane::Xy, request.to_m.z)
        },
    )
    .expect("the slice maps")
}

#[test]
fn the_colour_bar_and_the_markers_keep_their_words_inside_the_map() {
    let map = paper_map(0.15);
    // A phone's column and a laptop's half.
    for width_pt in [370.0, 340.0, 600.0] {
        let (canvas, words) = painted_words(&map, width_pt);
        assert!(words.iter().any(|(text, _)| text.ends_with("% lower")));
        for (text, rect) in &words {
            assert!(
                canvas.expand(0.5).contains_rect(*rect),
                "{width_pt} pt: {text:?} at {rect:?} leaves {canvas:?}"
            );
        }
    }
}

#[test]
fn the_legend_counts_the_cells_of_each_status() {
    // Around the paper's target every cell runs.
    let (_, words) = painted_words(&paper_map(0.12), 600.0);
    for entry in [
        "unreachable: none",
        "leaves reachable set: none",
        "singular: none",
    ] {
        assert!(words.iter().any(|(text, _)| text == entry), "{entry}");
    }
    // The paper's method pays on every cell around its target (30 to 36 % on the app's slice).
    assert!(
        words
            .iter()
            .any(|(text, _)| text.starts_with("lower in every cell: by ")),
        "no range line in {words:?}"
    );
    // Twice the leg length across: a target is out of reach where a leg's L^2 - p_j^2 - p_k^2
    // is not positive (eq. 1-3), counted here from the targets alone.
    let map = paper_map(0.3);
    let leg_m = crate::physics::RobotParams::default().geometry.leg_length_m;
    let out_of_reach = map
        .cells
        .iter()
        .filter(|cell| {
            let p = cell.target_m;
            let squared = [p.x * p.x, p.y * p.y, p.z * p.z];
            let others = |i: usize| squared.iter().sum::<f64>() - squared[i];
            (0..3).any(|i| leg_m * leg_m - others(i) <= 0.0)
        })
        .count();
    assert!(out_of_reach > 0);
    let (_, words) = painted_words(&map, 600.0);
    let expected = format!("unreachable: {out_of_reach} cells");
    assert!(
        words.iter().any(|(text, _)| *text == expected),
        "{expected} not in {words:?}"
    );
}
