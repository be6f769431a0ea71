//! The layouts by window: from a phone to a desktop nothing runs off, a projector's large view,
//! a short presentation window's chart beside the view, the laptop's panels and keys.

use egui::accesskit::Role;
use egui_kittest::kittest::{By, Queryable};
use orthoglide::app::SummarySink;

use super::{options, rect, sized_harness, summary};

#[test]
fn a_laptop_chooses_the_recording_length_from_a_drop_down() {
    let mut harness = sized_harness("", (1024.0, 768.0), None);
    harness.run_steps(6);
    let length = || By::new().label("recording length");
    harness.get(length().value("1 loop")).click();
    harness.run_steps(2);
    harness.get_by_label("5 loops").click();
    harness.run_steps(2);
    harness.get(length().value("5 loops"));
}

#[test]
fn the_charts_leave_their_legends_to_the_coloured_names_above() {
    // At 1024 px, three charts of about 220 pt, the legends covered half their curves; at
    // 1400 px, about 330 pt each, they held a third of the plots' height above the data.
    for width in [1400.0, 1024.0] {
        let mut harness = sized_harness("", (width, 900.0), None);
        harness.run_steps(6);
        let entries = harness
            .query_all_by_label("platform line · quintic")
            .count();
        assert_eq!(entries, 0, "at {width} px, legends");
        harness.get_by_label("COM line · bang-bang against platform line · quintic");
    }
}

#[test]
fn a_kiosk_says_what_the_method_is_in_a_line_and_offers_no_downloads() {
    let caption = "The solid robot moves its centre of mass (the magenta ball) on a straight \
                   line, the translucent one its platform: the lower |F|, the less the robot \
                   shakes its base.";
    let mut harness = sized_harness("kiosk=1", (1280.0, 720.0), None);
    harness.run_steps(6);
    let line = harness.get_by_label(caption).rect();
    let now = harness.get_by_label("|F| now:").rect();
    // One line: no taller than the 20 pt readout's, in type of at most 16 pt.
    assert!(line.height() <= now.height(), "{line:?} against {now:?}");
    // A visitor's recording would download to the stand's laptop; a presenter keeps *Record*.
    assert!(harness.query_by_label("Record").is_none());
    harness.snapshot_options("app_kiosk", &options());
    // Not where the cases are not the two planning modes it speaks of, where one robot only is
    // drawn, where the line would not fit (640 px), nor outside a kiosk; each a presentation.
    for (query, width) in [
        ("kiosk=1&case1=com-line/quintic", 1280.0),
        ("kiosk=1&both=0", 1280.0),
        ("kiosk=1", 640.0),
        ("present=1", 1280.0),
    ] {
        let mut harness = sized_harness(query, (width, 720.0), None);
        harness.run_steps(6);
        harness.get_by_label("|F| now:");
        assert!(
            harness.query_by_label(caption).is_none(),
            "{query} at {width}"
        );
    }
    let mut presenting = sized_harness("present=1", (1280.0, 720.0), None);
    presenting.run_steps(6);
    presenting.get_by_label("Record");
    // Nor on a stand's tablet that a visitor took out of presentation, where *More* holds the
    // rest of the bar.
    let mut tablet = sized_harness("kiosk=1", (768.0, 1024.0), None);
    tablet.run_steps(6);
    tablet.get_by_label("Presentation").click();
    tablet.run_steps(4);
    tablet.get_by_label("More").click();
    tablet.run_steps(2);
    tablet.get_by_label("Reset view");
    assert!(tablet.query_by_label("Record").is_none());
    // The link, but no files either.
    tablet.get_by_label("Share").click();
    tablet.run_steps(2);
    tablet.get_by_label("Copy link");
    assert!(tablet.query_by_label_contains("Download").is_none());
}

#[test]
fn a_projector_sees_the_robot_fill_the_view() {
    for (width, height) in [(1280.0, 720.0), (1920.0, 1080.0)] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("present=1", (width, height), Some(sink.clone()));
        harness.run_steps(6);
        let summary = summary(&sink);
        let [view_x, _, view_width, view_height] = rect(&summary["viewport_px"]);
        let [_, _, _, robot_height] = rect(&summary["robot_px"]);
        assert!(
            robot_height >= 0.5 * view_height,
            "{width}x{height}: the robot is {robot_height:.0} px of a {view_height:.0} px view"
        );
        // A 16:9 screen has the chart beside the view, which is most of the window's height.
        let [chart_x, ..] = rect(&summary["charts_px"]);
        assert!(
            chart_x >= view_x + view_width && view_height >= 0.6 * f64::from(height),
            "{width}x{height}: the chart at x {chart_x:.0}, the view {view_width:.0} x {view_height:.0}"
        );
        if width == 1280.0 {
            harness.snapshot_options("app_presentation_720p", &options());
        }
    }
}

#[test]
fn a_short_projector_window_puts_the_chart_beside_the_view() {
    let sink = SummarySink::default();
    let mut harness = sized_harness("present=1", (640.0, 360.0), Some(sink.clone()));
    harness.run_steps(6);
    let summary = summary(&sink);
    let [view_x, view_y, view_width, view_height] = rect(&summary["viewport_px"]);
    let [chart_x, chart_y, chart_width, chart_height] = rect(&summary["charts_px"]);
    // Below it the chart left the view a 95 px strip of the 360 px window.
    assert!(
        view_height >= 0.5 * 360.0,
        "the view is {view_height:.0} px of 360"
    );
    assert!(
        chart_x >= view_x + view_width && chart_x + chart_width <= 640.5,
        "the chart {chart_x:.0}+{chart_width:.0} is not right of the view {view_x:.0}+{view_width:.0}"
    );
    assert!(
        chart_y < view_y + view_height && chart_y + chart_height > view_y,
        "the chart does not sit beside the view"
    );
    let [_, _, _, robot_height] = rect(&summary["robot_px"]);
    assert!(
        robot_height >= 0.5 * view_height,
        "the robot is {robot_height:.0} px of a {view_height:.0} px view"
    );
    harness.snapshot_options("app_presentation_640x360", &options());
}

#[test]
fn a_small_presentation_window_keeps_each_reading_on_one_line() {
    let mut harness = sized_harness("present=1", (640.0, 360.0), None);
    harness.run_steps(6);
    let now = harness.get_by_label("|F| now:").rect();
    // Case 2's reading, then case 1's: the headline's percentages are case 2's against case 1.
    let readings: Vec<egui::Rect> = [
        "COM line · bang-bang 1.",
        "against",
        "platform line · quintic 1.",
    ]
    .into_iter()
    .map(|text| harness.get_by_label_contains(text).rect())
    .collect();
    assert!(readings[0].right() < readings[1].left() && readings[1].right() < readings[2].left());
    for reading in &readings {
        assert!(
            reading.top() >= now.top() - 1.0 && reading.bottom() <= now.bottom() + 1.0,
            "{reading:?} is not on the line of {now:?}"
        );
    }
    // The readout names the cases; the headline does not say them again.
    assert!(
        harness
            .query_by_label("COM line · bang-bang against platform line · quintic")
            .is_none()
    );
}

/// The right edge of the widget furthest right, in pixels (accesskit scales points by the zoom).
pub(super) fn rightmost_widget_px(
    harness: &egui_kittest::Harness<'_, orthoglide::app::OrthoglideApp>,
) -> f64 {
    use egui_kittest::kittest::NodeT;
    harness
        .query_all(By::new())
        .filter_map(|node| node.accesskit_node().bounding_box())
        .map(|rect| rect.x1)
        .fold(0.0, f64::max)
}

/// How the 3D view, the charts and the parameters share a window.
#[derive(Debug, PartialEq)]
enum Arrangement {
    /// The view as wide as the window, the charts under it, the parameters in a drawer.
    Stacked,
    /// The charts right of the view, the parameters in a drawer.
    ChartsBeside,
    /// The parameters on the left, the view and the charts beside them.
    Panels,
}

#[test]
fn from_a_phone_to_a_desktop_nothing_runs_off_the_window() {
    use Arrangement::*;
    // A tablet held upright, 768 px, got the panels: the playback row ran 46 px past the
    // window's edge and the third chart was cut off. A phone on its side, 932x430, got them
    // too, with a 120 px strip of 3D view.
    for ((width, height), expected) in [
        ((390.0, 844.0), Stacked),
        ((768.0, 1024.0), Stacked),
        ((834.0, 1112.0), Stacked),
        ((640.0, 360.0), ChartsBeside),
        ((844.0, 390.0), ChartsBeside),
        ((932.0, 430.0), ChartsBeside),
        ((880.0, 700.0), Panels),
        ((1024.0, 768.0), Panels),
        ((1280.0, 590.0), Panels),
        ((1400.0, 900.0), Panels),
    ] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", (width, height), Some(sink.clone()));
        harness.run_steps(6);
        let rightmost = rightmost_widget_px(&harness);
        assert!(
            rightmost <= f64::from(width) + 0.5,
            "at {width}x{height} a widget ends at {rightmost:.0} pt"
        );
        let [view_x, view_y, view_w, view_h] = rect(&summary(&sink)["viewport_px"]);
        let [charts_x, charts_y, _, _] = rect(&summary(&sink)["charts_px"]);
        let parameters = harness.query_by_label("leg length L [m]").is_some();
        let arrangement = if parameters {
            Panels
        } else if charts_x >= view_x + view_w - 1.0 {
            ChartsBeside
        } else {
            assert!(
                view_w >= f64::from(width) - 20.0 && charts_y >= view_y + view_h - 1.0,
                "at {width}x{height} the view and the charts neither stack nor stand side by side"
            );
            Stacked
        };
        assert_eq!(arrangement, expected, "at {width}x{height}");
        // Beside the charts the view keeps the window's height below the top bar (which wraps
        // to two rows at 640 px).
        if arrangement == ChartsBeside {
            assert!(
                view_h >= 0.7 * f64::from(height),
                "at {width}x{height} the view is {view_h:.0} px tall"
            );
        }
    }
}

#[test]
fn on_a_laptop_the_explanation_takes_the_parameters_place_until_closed() {
    for (width, beside) in [(1024.0, false), (1400.0, true)] {
        let mut harness = sized_harness("", (width, 800.0), None);
        harness.run_steps(6);
        harness.get_by_label("Explain").click();
        harness.run_steps(4);
        let panel_left = harness.get_by_label("How it works").rect().min.x;
        // The split the ranking holds, for the paper's motion: 27.5 % from the profile, 32.1 %
        // in all (the figures, from the CLI's table).
        harness.get_by_label_contains(
            "lowers the peak shaking force by 32.1 %; the bang-bang profile alone, on the platform \
             line, lowers it by 27.5 %, so planning in COM space adds 4.6",
        );
        // The middle keeps its width: its playback row ends left of the explanation (at
        // 1024 px, beside both panels, it ran under it).
        let row_end = harness
            .get_by_label("Scrub through the motion")
            .rect()
            .max
            .x;
        assert!(
            row_end <= panel_left,
            "at {width} px the playback row ends at {row_end} under the explanation at {panel_left}"
        );
        let time_slider_pt = harness
            .query_all(By::new().role(Role::Slider))
            .map(|slider| slider.rect().width())
            .fold(0.0, f32::max);
        assert!(
            time_slider_pt >= 150.0,
            "at {width} px the time slider is {time_slider_pt} pt"
        );
        let parameters = harness.query_by_label("leg length L [m]").is_some();
        assert_eq!(parameters, beside, "at {width} px");
        if !beside {
            harness.get_by_label("Close").click();
            harness.run_steps(4);
            assert!(harness.query_by_label("How it works").is_none());
            harness.get_by_label("leg length L [m]");
        }
    }
}

#[test]
fn a_laptop_sees_every_reduction_of_the_ranking() {
    // At 1024 px the table runs past the window: the reductions used to be its last columns,
    // cut off there; now each stands beside its figure, and the actuator columns scroll.
    let mut harness = sized_harness("tab=ranking", (1024.0, 768.0), None);
    harness.run_steps(6);
    for header in ["F vs case 1", "M vs case 1"] {
        let right = harness.get_by_label(header).rect().max.x;
        assert!(right <= 1024.0, "{header} ends at {right}");
    }
    // platform-line/bang-bang's force reduction for the paper's motion (1.402 N against
    // 1.934 N): the profile's share of the method's reduction.
    let cell = harness.get_by_label("\u{2212}27.5 %").rect();
    assert!(cell.max.x <= 1024.0, "the reduction ends at {}", cell.max.x);
}

#[test]
fn a_layout_said_to_be_settled_is_the_one_the_next_frame_shows() {
    // egui lays a panel out by the content of the frame before, and egui_plot its axes by the
    // tick labels of the frame before, so after a resize the |F| plot's left edge moves for a
    // few frames; a tool that reads it (or a pointer that aims by it) needs to know when it
    // stops.
    let sink = SummarySink::default();
    let mut harness = sized_harness("", (1400.0, 900.0), Some(sink.clone()));
    harness.run_steps(4);
    for size in [(1024.0, 768.0), (1920.0, 1080.0), (1400.0, 900.0)] {
        harness.set_size(egui::vec2(size.0, size.1));
        let mut axes = Vec::new();
        let settled = (0..8).find_map(|_| {
            harness.step();
            let now = summary(&sink);
            axes.push(now["chart_time_axis"].clone());
            (now["layout_settled"] == true).then_some(now)
        });
        let now = settled.unwrap_or_else(|| panic!("at {size:?} never settled: {axes:?}"));
        assert!(
            axes.len() > 1,
            "at {size:?} the resized frame was called settled"
        );
        harness.step();
        let next = summary(&sink);
        for key in ["chart_time_axis", "charts_px", "viewport_px"] {
            assert_eq!(
                now[key], next[key],
                "at {size:?} {key} moved after a settled frame"
            );
        }
    }
}

#[test]
fn every_screen_at_rest_stops_asking_for_frames() {
    // A frame whose layout moved asks for the next one at once; were some screen never to
    // settle (a scroll bar that comes and goes, a panel that feeds back on its content), the
    // app would draw without end on a still picture, a laptop's battery the cost.
    let screens: [((f32, f32), Option<&str>); 7] = [
        ((1400.0, 900.0), None),
        ((1400.0, 900.0), Some("Compare all profiles")),
        ((1400.0, 900.0), Some("Map")),
        ((1024.0, 768.0), Some("Explain")),
        ((390.0, 844.0), None),
        ((390.0, 844.0), Some("Parameters")),
        ((844.0, 390.0), None),
    ];
    for (size, click) in screens {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", size, Some(sink.clone()));
        harness.run_steps(4);
        if let Some(label) = click {
            harness.get_by_label(label).click();
        }
        let settled_after = (0..10).position(|_| {
            harness.step();
            summary(&sink)["layout_settled"] == true
        });
        assert!(
            settled_after.is_some(),
            "{size:?} {click:?}: still moving after 10 frames"
        );
        for _ in 0..3 {
            harness.step();
            assert_eq!(
                summary(&sink)["layout_settled"],
                true,
                "{size:?} {click:?}: moved again at rest"
            );
        }
    }
}

#[test]
fn a_desktop_keeps_the_key_in_the_panel_under_its_rows_and_off_the_view() {
    // Tall enough: the key under the View rows, inside the window, left of the 3D view.
    for size in [(1400.0, 900.0), (1280.0, 720.0), (1024.0, 768.0)] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", size, Some(sink.clone()));
        harness.run_steps(6);
        let heading = harness.get_by_label("Key to the 3D view").rect();
        let last_row = harness
            .get_by_label("COM line · bang-bang: COM path")
            .rect();
        let last_view_row = harness.get_by_label("reachable set").rect();
        let [view_x, ..] = rect(&summary(&sink)["viewport_px"]);
        assert!(
            heading.top() > last_view_row.bottom()
                && f64::from(last_row.right()) <= view_x
                && last_row.bottom() <= size.1,
            "at {size:?} the key from {heading:?} to {last_row:?}, the view from x = {view_x}"
        );
        assert!(
            harness
                .query_by_label("Key: what the colours mean")
                .is_none()
                && harness.query_by_label("Hide key").is_none(),
            "at {size:?} the view has a key of its own too"
        );
    }
    // Too short for it, or the panel given to the explanation: the key folds over the view.
    for (size, click) in [((1280.0, 560.0), None), ((1024.0, 768.0), Some("Explain"))] {
        let mut harness = sized_harness("", size, None);
        harness.run_steps(6);
        if let Some(label) = click {
            harness.get_by_label(label).click();
            harness.run_steps(4);
        }
        assert!(
            harness.query_by_label("Key to the 3D view").is_none(),
            "at {size:?} {click:?}"
        );
        let folded = harness
            .query_by_label("Key: what the colours mean")
            .is_some();
        let open = harness.query_by_label("Hide key").is_some();
        assert!(folded || open, "at {size:?} {click:?} no key anywhere");
    }
}
