//! The layouts of a phone and a tablet: the view above the charts, the chart menu, the map and
//! the key a finger opens, the bar's one row, a phone on its side, and scroll handles that show
//! without a hovering pointer.

use egui_kittest::kittest::Queryable;
use orthoglide::app::SummarySink;

use super::{options, rect, sized_harness, summary};

#[test]
fn a_phone_gets_the_view_above_the_charts_with_every_handle_on_it() {
    let sink = SummarySink::default();
    let (width, height) = (390.0, 844.0);
    let mut harness = sized_harness("", (width, height), Some(sink.clone()));
    harness.run_steps(6);
    let summary = summary(&sink);
    let [x, y, w, h] = rect(&summary["viewport_px"]);
    assert!(
        w * h >= 0.35 * f64::from(width * height),
        "the 3D view covers {:.0} % of the screen",
        100.0 * w * h / f64::from(width * height)
    );
    for handle in ["origin", "x", "y", "z"] {
        let point = summary["handles"][handle].as_array().unwrap();
        let (px, py) = (point[0].as_f64().unwrap(), point[1].as_f64().unwrap());
        assert!(
            px >= x && px <= x + w && py >= y && py <= y + h,
            "handle {handle} at ({px}, {py}) is outside the view {x} {y} {w} {h}"
        );
    }
    // Long enough for a fingertip: 0.08 m came to 25-30 px here, under the COM ball.
    let at = |handle: &str| {
        let point = summary["handles"][handle].as_array().unwrap();
        (point[0].as_f64().unwrap(), point[1].as_f64().unwrap())
    };
    let origin = at("origin");
    let longest = ["x", "y", "z"]
        .map(|axis| {
            let tip = at(axis);
            (tip.0 - origin.0).hypot(tip.1 - origin.1)
        })
        .into_iter()
        .fold(0.0, f64::max);
    assert!(longest >= 39.5, "the longest handle is {longest:.0} px");
    let [_, charts_y, _, charts_h] = rect(&summary["charts_px"]);
    assert!(charts_y >= y + h - 1.0, "the charts sit below the view");
    // The charts' scrolling area lies on the screen and holds a whole chart (110 pt at least;
    // a point is a CSS pixel on a phone), the charts fitted to it, without scrolling the
    // panel: the seven chart checkboxes wait in a menu rather than take three rows above it.
    assert!(
        charts_y + charts_h <= f64::from(height) + 1.0 && charts_h >= 110.0,
        "the charts take {charts_y:.0}..{:.0} px of {height} px",
        charts_y + charts_h
    );
    harness.snapshot_options("app_narrow", &options());
}

#[test]
fn a_phone_frames_its_robot_under_the_first_look_hint_and_fills_the_view_once_it_goes() {
    let sink = SummarySink::default();
    let mut harness = sized_harness("", (390.0, 844.0), Some(sink.clone()));
    harness.run_steps(6);
    let hint_bottom = harness.get_by_label("Got it").rect().bottom();
    let [_, view_y, _, view_h] = rect(&summary(&sink)["viewport_px"]);
    let [_, robot_y, _, robot_h] = rect(&summary(&sink)["robot_px"]);
    // The hint spans the view's width: the robot's picture must start below it (it covered the
    // top slider), and still take most of what the hint leaves.
    assert!(
        robot_y >= f64::from(hint_bottom),
        "the robot starts at {robot_y:.0} px, under the hint that ends at {hint_bottom:.0} px"
    );
    let free_h = view_y + view_h - f64::from(hint_bottom);
    assert!(
        robot_h >= 0.6 * free_h,
        "the robot is {robot_h:.0} px tall in {free_h:.0} px"
    );
    harness.get_by_label("Got it").click();
    harness.run_steps(4);
    assert!(harness.query_by_label("Got it").is_none());
    // Framed for the whole view again: the picture moves up into the room the hint had (by
    // half of it, where the view's width is what limits the picture's size), no smaller but
    // for perspective (the framing fits the whole motion's points, and the picture measured is
    // at t = 0.5 s, seen from the moved camera: 207 then 202 px with the one-row phone bar).
    let [_, robot_y_after, _, robot_h_after] = rect(&summary(&sink)["robot_px"]);
    let (centre_before, centre_after) =
        (robot_y + 0.5 * robot_h, robot_y_after + 0.5 * robot_h_after);
    let covered = f64::from(hint_bottom) - view_y;
    assert!(
        centre_after < centre_before - 0.25 * covered && robot_h_after >= 0.97 * robot_h,
        "the robot's middle from {centre_before:.0} to {centre_after:.0} px, its height from \
         {robot_h:.0} to {robot_h_after:.0} px, once the hint covering {covered:.0} px went"
    );
}

#[test]
fn a_phone_chooses_its_charts_from_a_menu() {
    let mut harness = sized_harness("", (390.0, 844.0), None);
    harness.run_steps(6);
    // Folded away: the checkboxes are not on the panel until the menu opens. Nor has *Record*
    // its loop count there, which wrapped to a row of its own.
    assert!(harness.query_by_label("F x, y, z").is_none());
    harness.get_by_label("More").click();
    harness.run_steps(2);
    harness.get_by_label("Record");
    assert!(harness.query_by_label("recording length").is_none());
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    harness.get_by_label("Choose charts (3 of 7)").click();
    harness.run_steps(2);
    harness.get_by_label("F x, y, z").click();
    harness.run_steps(2);
    harness.get_by_label("Choose charts (4 of 7)");
}

#[test]
fn a_phone_gets_a_map_it_can_tap() {
    // Beside the target's figures the map was 60 pt wide on a phone held upright, and 100 pt
    // on a phone on its side; the figures now go under it.
    for (size, least_side) in [((390.0, 844.0), 240.0), ((932.0, 430.0), 150.0)] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("tab=map", size, Some(sink.clone()));
        harness.run_steps(8);
        let [_, _, side, _] = rect(&summary(&sink)["map_plot_px"]);
        assert!(
            side >= least_side,
            "at {size:?} the map is {side:.0} px wide"
        );
        harness.get_by_label("At the target");
    }
}

#[test]
fn a_phone_on_its_side_shows_one_chart_it_can_read() {
    // Beside the view the charts column leaves about 165 px under the controls at 844x390;
    // capped at a fifth of the screen's height, the first chart was a 70 px plot with two ticks.
    for (width, height) in [(844.0, 390.0), (932.0, 430.0)] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", (width, height), Some(sink.clone()));
        harness.run_steps(6);
        let axis = &summary(&sink)["chart_time_axis"];
        let plot_height = axis["plot_height"].as_f64().expect("the |F| plot's height");
        let middle_y = axis["middle_y"].as_f64().expect("the |F| plot's middle");
        assert!(
            plot_height >= 110.0,
            "at {width}x{height} the |F| plot is {plot_height:.0} px tall"
        );
        // Whole on screen, not under the window's bottom edge.
        assert!(
            middle_y + plot_height / 2.0 <= f64::from(height),
            "at {width}x{height} the |F| plot ends at {:.0} px",
            middle_y + plot_height / 2.0
        );
    }
}

#[test]
fn a_phone_opens_a_key_to_which_robot_is_which() {
    // Without it nothing on a phone said which robot was which case: the wide layout's legend
    // would cover the robot, and the charts' colour line names curves, not robots.
    let sink = SummarySink::default();
    let mut harness = sized_harness("", (390.0, 844.0), Some(sink.clone()));
    harness.run_steps(6);
    let said = "solid, compared: COM line · bang-bang";
    assert!(
        harness.query_by_label_contains(said).is_none(),
        "open at first"
    );
    harness.get_by_label("Key").click();
    harness.run_steps(3);
    let key = harness.get_by_label_contains(said).rect();
    assert!(
        harness
            .get_by_label_contains("translucent, baseline: platform line · quintic")
            .rect()
            == key
    );
    // Inside the view, and wholly on the phone's screen.
    let [x, y, w, h] = rect(&summary(&sink)["viewport_px"]);
    assert!(
        f64::from(key.left()) >= x
            && f64::from(key.right()) <= (x + w).min(390.0)
            && f64::from(key.top()) >= y
            && f64::from(key.bottom()) <= y + h,
        "the key {key:?} outside the view {:?}",
        [x, y, w, h]
    );
    harness.get_by_label("Hide key").click();
    harness.run_steps(3);
    assert!(
        harness.query_by_label_contains(said).is_none(),
        "closed again"
    );
}

#[test]
fn a_narrow_bar_keeps_one_row_with_the_title_that_fits_and_the_rest_behind_more() {
    // In two rows the bar took 44 of the 3D view's points at 390 x 844. A phone's bar has room
    // for the short title only; a tablet's held upright for the whole (it was cut to the short
    // one with half the bar empty at 768 x 1024).
    for (size, title) in [
        ((390.0, 844.0), "Orthoglide"),
        ((360.0, 740.0), "Orthoglide"),
        ((540.0, 960.0), "Orthoglide Balance Lab"),
        ((768.0, 1024.0), "Orthoglide Balance Lab"),
    ] {
        let mut harness = sized_harness("", size, None);
        harness.run_steps(6);
        let title = harness.get_by_label(title).rect();
        for label in ["Parameters", "Explain", "More"] {
            let button = harness.get_by_label(label).rect();
            assert!(
                button.top() < title.bottom() && button.bottom() > title.top(),
                "at {size:?} {label} {button:?} is not on the title's row {title:?}"
            );
            assert!(button.right() <= size.0, "at {size:?} {label} runs off");
        }
        assert!(harness.query_by_label("Presentation").is_none());
        harness.get_by_label("More").click();
        harness.run_steps(2);
        for label in ["Presentation", "Record", "Reset view", "Share"] {
            harness.get_by_label(label);
        }
    }
}

#[test]
fn a_touch_screen_shows_where_it_scrolls_without_a_hovering_pointer() {
    // egui's floating scroll bars show only under a hovering pointer, which a finger never is:
    // a phone had no sign that more charts lie below the first. Its layouts show a faint
    // handle at rest; a desktop's, which a mouse hovers, keep egui's.
    for (size, at_rest) in [
        ((390.0, 844.0), true),
        ((844.0, 390.0), true),
        ((1280.0, 800.0), false),
    ] {
        let mut harness = sized_harness("", size, None);
        harness.run_steps(4);
        let opacity = harness
            .ctx
            .global_style()
            .spacing
            .scroll
            .dormant_handle_opacity;
        assert_eq!(opacity > 0.0, at_rest, "at {size:?}: {opacity}");
    }
}

#[test]
fn a_phones_charts_leave_their_scroll_handle_its_own_strip() {
    // At rest the handle is in sight on a touch screen (it shows where one scrolls), at the
    // panel's right edge: it stood over the plots' right edge, 6 pt wide.
    let handle_pt = 6.0;
    for size in [(390.0, 844.0), (768.0, 1024.0)] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", size, Some(sink.clone()));
        harness.run_steps(6);
        let report = summary(&sink);
        let plot_right = report["chart_time_axis"]["right_x"].as_f64().unwrap();
        // The panel's margins are alike on both sides.
        let [charts_left, ..] = rect(&report["charts_px"]);
        let panel_right = f64::from(size.0) - charts_left;
        assert!(
            plot_right + handle_pt <= panel_right + 0.5,
            "at {size:?} the plot ends at {plot_right} px, the panel at {panel_right} px"
        );
    }
}
