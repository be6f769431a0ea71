//! Label placement: apart from one another, off the markers, clear of the plates over the view.

use super::*;

fn overlap(a: &Rect, b: &Rect) -> bool {
    a.intersects(*b)
}

#[test]
fn labels_at_one_point_move_apart_and_frame_labels_give_way() {
    let at = Pos2::new(100.0, 100.0);
    let size = Vec2::new(30.0, 12.0);
    // COM, start and end on top of each other, then five axis letters and region names.
    let mut labels = vec![(at, size, false); 3];
    labels.extend([(at, size, true); 5]);
    let spots = place_labels(&labels, &[]);
    let placed: Vec<Rect> = spots.iter().flatten().copied().collect();
    for (i, a) in placed.iter().enumerate() {
        for b in &placed[i + 1..] {
            assert!(!overlap(a, b), "{a:?} over {b:?}");
        }
    }
    // Every motion label is drawn, at its anchor or one label's size (and a gap) from it,
    // across, along or both.
    for spot in &spots[..3] {
        let spot = spot.expect("a motion label is never dropped");
        let off = spot.center() - at;
        assert!(
            off.x.abs() <= size.x + 3.0 && off.y.abs() <= size.y + 3.0,
            "{spot:?}"
        );
    }
    // Nine spots around the point: the three motion labels leave six, for the five others.
    assert_eq!(spots[3..].iter().flatten().count(), 5);
    // And a sixth frame label would have the last; a seventh, none.
    let mut crowded = labels.clone();
    crowded.extend([(at, size, true); 2]);
    assert_eq!(place_labels(&crowded, &[]).iter().flatten().count(), 9);
}

#[test]
fn a_sphere_at_the_target_covers_its_perspective_size_on_screen() {
    let camera = OrbitCamera::default();
    let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(800.0, 600.0));
    let radius_m = 0.02;
    let right = camera.view().inverse().x_axis.truncate();
    let disc = screen_disc(rect, &camera, right, camera.target, radius_m).expect("in front");
    // At the target, distance d from the eye: r / (d tan(fov / 2)) of half the height.
    let half_fov = (camera.fov_y_deg / 2.0).to_radians();
    let expected_px = radius_m / (camera.distance_m * half_fov.tan()) * 300.0;
    assert!(
        (disc.width() / 2.0 - expected_px).abs() < 0.01 * expected_px,
        "{disc:?}"
    );
    assert!((disc.center() - rect.center()).length() < 0.01, "{disc:?}");
}

#[test]
fn a_frame_label_under_a_plate_stands_beside_it_and_a_motion_label_keeps_its_anchor() {
    let camera = OrbitCamera::default();
    let view = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
    // Both at the point the camera looks at, the view's middle.
    let label = |text: &str, context| Label {
        anchor: camera.target,
        text: text.into(),
        colour: palette::TEXT,
        context,
    };
    let scene = Scene {
        labels: vec![label("workspace", true)],
        ..Scene::default()
    };
    // A plate over the view's middle, reaching a few points past it on the right.
    let plate = Rect::from_min_max(Pos2::new(200.0, 250.0), Pos2::new(405.0, 350.0));
    let spots = |scene: &Scene, covered: &[Rect]| {
        let covered = covered.to_vec();
        let scene = scene.clone();
        crate::ui::test_paint::painted_words(view.size(), 1, move |ui| {
            let painter = ui.painter();
            painter.extend(label_shapes(painter, view, &scene, &camera, 14.0, &covered));
        })
    };
    // With nothing over the view, on its anchor: over the plate's place.
    let bare = spots(&scene, &[]);
    assert!(
        bare.iter().all(|word| word.rect.intersects(plate)),
        "{bare:?}"
    );
    // Under the plate it moves to the first free place, right of it, whole.
    let moved = spots(&scene, &[plate]);
    assert!(!moved.is_empty(), "a free place was right of the plate");
    for word in &moved {
        assert!(!word.rect.intersects(plate), "{word:?} under {plate:?}");
        assert!(word.rect.left() > plate.right() - 1.0, "{word:?}");
    }
    // Where every place around it is under the plate, a frame label is left out, and a
    // motion label stays on its anchor.
    let wide = view.shrink(50.0);
    assert!(spots(&scene, &[wide]).is_empty());
    let motion = Scene {
        labels: vec![label("end", false)],
        ..Scene::default()
    };
    let kept = spots(&motion, &[wide]);
    assert!(!kept.is_empty());
    assert!(
        kept.iter()
            .all(|word| (word.rect.center() - view.center()).length() < 3.0),
        "{kept:?}"
    );
}

#[test]
fn labels_step_off_the_com_marker() {
    let size = Vec2::new(30.0, 12.0);
    let marker = Rect::from_center_size(Pos2::new(100.0, 100.0), Vec2::splat(24.0));
    // "start" and an axis letter both anchored on the marker.
    let labels = [
        (Pos2::new(100.0, 100.0), size, false),
        (Pos2::new(104.0, 102.0), size, true),
    ];
    let spots = place_labels(&labels, &[marker]);
    for spot in &spots {
        let spot = spot.expect("both find a free place around the marker");
        assert!(!overlap(&spot, &marker), "{spot:?} covers the marker");
    }
    // Where every place around it is taken, a motion label still goes on its anchor.
    let boxed_in = Rect::from_center_size(Pos2::new(100.0, 100.0), Vec2::splat(200.0));
    let spots = place_labels(&labels, &[boxed_in]);
    assert_eq!(spots[0], Some(Rect::from_center_size(labels[0].0, size)));
    assert_eq!(spots[1], None);
}

#[test]
fn a_motion_label_keeps_its_anchor_when_a_frame_label_came_first() {
    let size = Vec2::new(30.0, 12.0);
    let labels = [
        (Pos2::new(50.0, 50.0), size, true),
        (Pos2::new(52.0, 50.0), size, false),
    ];
    let spots = place_labels(&labels, &[]);
    assert_eq!(spots[1], Some(Rect::from_center_size(labels[1].0, size)));
    assert!(!overlap(
        &spots[0].expect("moved aside"),
        &spots[1].unwrap()
    ));
}
