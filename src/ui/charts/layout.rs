//! How a chart's height and width are shared: the headroom above the data that keeps the legend
//! and the peak labels off the curves, the room the axes take, their ticks, and axis titles that
//! fit.

use egui_plot::AxisHints;

use super::ChartKind;
use crate::ui::ticks;
use crate::units::DisplayUnit;

/// Space above the data, as a share of its range, where the legend and the labels sit clear of
/// the curves: at least this much, more on a short chart (`headroom_share`).
const MIN_HEADROOM: f64 = 0.6;
/// The same for a chart without a legend (a projector's, a phone's, a narrow one), where only
/// labels sit there: at 0.6 a projector's force chart left two fifths of its height empty above
/// the peak.
const MIN_HEADROOM_WITHOUT_LEGEND: f64 = 0.25;
/// A peak label as it stands above its marker, in points: its text and halo at the largest
/// small text (a projector's 12.5 pt, at 1.3 lines and 1.5 pt of halo each side: 19.25 pt) and
/// its lift off the diamond (its 6 pt radius and 3 pt).
const LIFTED_LABEL_PT: f32 = 28.25;
/// A legend row's height and what the legend's frame adds, in points (measured on egui_plot's
/// legend: two rows take about 41 pt).
const LEGEND_ROW_PT: f32 = 18.0;
const LEGEND_FRAME_PT: f32 = 10.0;

/// The height a legend of `rows` entries takes at the plot's top, in points.
pub(super) fn legend_height_pt(rows: usize) -> f32 {
    LEGEND_FRAME_PT + LEGEND_ROW_PT * rows as f32
}
/// A peak label's height above its marker, in points.
const PEAK_LABEL_PT: f32 = 18.0;
/// What the time axis, its numbers and its title take of a chart's height, in points.
const TIME_AXIS_PT: f32 = 34.0;

/// The time axis's label, with the key to a component chart's line styles where the chart is wide
/// enough for it.
pub(super) fn x_axis_label(ui: &egui::Ui, kind: ChartKind) -> &'static str {
    if !kind.has_components() {
        return "t [s]";
    }
    // The label is centred under the plot, which is narrower than the chart by the y axis.
    let room = ui.available_width() - 2.0 * Y_AXIS_ALLOWANCE_PT;
    // One wording at every width, the line styles drawn in text (a long dash, two short ones,
    // dots): a newcomer moving between a laptop and a projector met three keys for one chart.
    const KEYED: &str = "t [s]   x ——  y – –  z ···";
    if axis_text_width_pt(ui, KEYED) <= room {
        KEYED
    } else {
        "t [s]"
    }
}

/// How wide an axis title is in body text, in points (egui caches the layout).
fn axis_text_width_pt(ui: &egui::Ui, text: &str) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    ui.painter()
        .layout_no_wrap(text.to_string(), font, egui::Color32::PLACEHOLDER)
        .size()
        .x
}

/// The y axis's title in `unit`, short where the long one would run past a chart `height_pt`
/// tall (on a projector it ran into the playback row above).
pub(super) fn y_axis_label(
    ui: &egui::Ui,
    kind: ChartKind,
    unit: DisplayUnit,
    height_pt: f32,
) -> String {
    let mut titles = kind.titles(unit);
    let shortest = titles.pop().unwrap_or_default();
    // The title is centred beside the plot, which leaves room for the x axis below it.
    titles
        .into_iter()
        .find(|title| axis_text_width_pt(ui, title) <= height_pt - 2.0 * X_AXIS_ALLOWANCE_PT)
        .unwrap_or(shortest)
}

/// The least distance between grid lines, in points (egui_plot's default).
const GRID_LINE_MIN_PX: f64 = 8.0;

/// How far apart, in pixels, the tick labels of the time axis stand at the least: twice the
/// widest ("0.05", "12.5"). At 80 px a laptop's three charts labelled a 1 s motion 0 and 1 only,
/// and a 3 s one 0 and 2, its end unlabelled.
const X_LABEL_PX: f64 = 60.0;
/// How far apart, in pixels, the tick labels of a value axis stand at the least.
const Y_LABEL_PX: f64 = 30.0;

/// `plot` with 1-2-5 ticks and the axes' titles: a grid line at least egui_plot's 8 px apart, a
/// label where its axis has room for one at full strength (60 px across, 30 px up), and none
/// where it has not: egui_plot faded in the labels of the next finer step from 60 px (20 up),
/// and those grey labels between the others read as disabled text. The values stay in base
/// units; the y axis's labels are written in `y_unit`. The time axis is labelled as one of
/// `x_scale` points per second would be, where given (a row's narrowest), by its own otherwise.
pub(crate) fn with_ticks<'a>(
    plot: egui_plot::Plot<'a>,
    (x_title, x_scale_pt_per_s): (&'static str, Option<f64>),
    (y_title, y_unit): (String, DisplayUnit),
) -> egui_plot::Plot<'a> {
    let spacer = |labelled_px: f64| {
        move |input: egui_plot::GridInput| {
            ticks::steps(input.base_step_size * labelled_px / GRID_LINE_MIN_PX)
        }
    };
    let shared_labelled_s = x_scale_pt_per_s
        .filter(|pt_per_s| *pt_per_s > 0.0)
        .map(|pt_per_s| X_LABEL_PX / pt_per_s);
    // The shared scale is the last frame's: never finer than this plot's own, so that a frame
    // after a zoom out (or Reset zoom after a deep zoom) does not ask egui_plot for a mark every
    // half millisecond over 20 s. Fresh, the narrowest plot's is the coarser anyway.
    let time_spacer = move |input: egui_plot::GridInput| {
        let own_labelled_s = input.base_step_size * X_LABEL_PX / GRID_LINE_MIN_PX;
        ticks::steps(shared_labelled_s.map_or(own_labelled_s, |s| s.max(own_labelled_s)))
    };
    // egui_plot labels every level whose lines stand far enough apart in this plot: a plot a
    // little wider than the narrowest would label a finer level too. Only the shared coarse
    // level is labelled then.
    let shared_coarse_s = shared_labelled_s.map(|s| ticks::steps(s)[2]);
    let time_label =
        move |mark: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| match shared_coarse_s {
            Some(coarse) if mark.step_size < coarse * (1.0 - 1e-9) => String::new(),
            _ => ticks::label(mark.value, mark.step_size),
        };
    let value_label = move |mark: egui_plot::GridMark, _: &std::ops::RangeInclusive<f64>| {
        let scale = y_unit.scale();
        ticks::label(mark.value * scale, mark.step_size * scale)
    };
    let labels_from = |labelled_px: f64| {
        let labelled_px = labelled_px as f32;
        egui::Rangef::new(labelled_px - 0.5, labelled_px)
    };
    plot.grid_spacing(egui::Rangef::new(GRID_LINE_MIN_PX as f32, 300.0))
        .x_grid_spacer(egui_plot::uniform_grid_spacer(time_spacer))
        .y_grid_spacer(egui_plot::uniform_grid_spacer(spacer(Y_LABEL_PX)))
        .custom_x_axes(vec![
            AxisHints::new_x()
                .formatter(time_label)
                .label(x_title)
                .label_spacing(labels_from(X_LABEL_PX)),
        ])
        .custom_y_axes(vec![
            AxisHints::new_y()
                .formatter(value_label)
                .label(y_title)
                .label_spacing(labels_from(Y_LABEL_PX)),
        ])
}

/// Room kept below the plot for the x axis's tick labels and title, in points.
const X_AXIS_ALLOWANCE_PT: f32 = 30.0;

/// Room kept for the y axis's tick labels and title, in points.
const Y_AXIS_ALLOWANCE_PT: f32 = 40.0;

/// The headroom that keeps the curves and their peak labels below the legend (top right) on a
/// chart `height_pt` tall with `legend_rows` entries: the data may fill only the height the
/// legend and a label leave free.
/// Without a legend, room for one label over the highest data (two labels that meet there are
/// stacked where the chart is tall enough, and the lifted one left out where it is not: two
/// labels' room doubled a phone chart's range).
pub(super) fn headroom_share(height_pt: f32, legend_rows: usize) -> f64 {
    let data_pt = (height_pt - TIME_AXIS_PT).max(1.0);
    let (reserved_pt, least) = if legend_rows == 0 {
        (LIFTED_LABEL_PT, MIN_HEADROOM_WITHOUT_LEGEND)
    } else {
        (legend_height_pt(legend_rows) + PEAK_LABEL_PT, MIN_HEADROOM)
    };
    // However short the chart, the data keep half of it: squeezed any flatter, a curve is no
    // longer read (on a projector's short chart the legend may then touch a curve's right end).
    let free_pt = (data_pt - reserved_pt).max(0.5 * data_pt);
    (f64::from(data_pt / free_pt) - 1.0).max(least)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_charts_get_the_headroom_their_legend_needs() {
        // Tall charts keep the fixed headroom.
        assert_eq!(headroom_share(400.0, 2), MIN_HEADROOM);
        for (height_pt, rows) in [(120.0, 2), (160.0, 2), (180.0, 3), (240.0, 2)] {
            let headroom = headroom_share(height_pt, rows);
            let data_pt = height_pt - 34.0;
            // The data's top, from the bottom of the plot, with a label above it...
            let label_top_pt = data_pt / (1.0 + headroom as f32) + 18.0;
            // ...stays below the legend's bottom edge.
            let legend_bottom_pt = data_pt - (10.0 + 18.0 * rows as f32);
            let fits = label_top_pt <= legend_bottom_pt + 1e-3;
            let squeezed = headroom_share(height_pt, rows) >= 1.0 - 1e-9;
            assert!(fits || squeezed, "{height_pt} pt, {rows} rows: {headroom}");
            assert!((MIN_HEADROOM..=1.0 + 1e-9).contains(&headroom));
        }
    }

    #[test]
    fn a_chart_without_a_legend_keeps_room_for_one_label_only() {
        // A peak label on a projector: 12.5 pt text at 1.3 lines with 1.5 pt of halo
        // above and below, standing 9 pt over its diamond.
        let label_pt = 1.3 * 12.5 + 2.0 * 1.5 + 9.0;
        for height_pt in [100.0_f32, 145.0, 200.0, 330.0, 600.0] {
            let headroom = headroom_share(height_pt, 0);
            let data_pt = height_pt - 34.0;
            // The data's top, from the plot's bottom, with a label over it...
            let labels_top_pt = data_pt / (1.0 + headroom as f32) + label_pt;
            // ...stays inside the plot, unless the data already keep only half of it.
            let squeezed = headroom >= 1.0 - 1e-9;
            assert!(
                labels_top_pt <= data_pt + 1e-3 || squeezed,
                "{height_pt} pt: {headroom}"
            );
            // And no more than that, down to a quarter of the range.
            assert!((0.25..=1.0 + 1e-9).contains(&headroom), "{headroom}");
        }
        // A phone's 145 pt chart: 111 pt of data, a label's 28.25 over it, 111 / 82.75 - 1 =
        // 0.34 of the range (two labels' room asked for the whole range again).
        assert!((headroom_share(145.0, 0) - 0.3414).abs() < 1e-3);
        // A tall projector chart needs less than a quarter: it keeps the quarter, where a
        // legend's chart keeps three fifths.
        assert_eq!(headroom_share(600.0, 0), 0.25);
        assert_eq!(headroom_share(600.0, 2), MIN_HEADROOM);
    }

    #[test]
    fn a_tall_moment_chart_says_about_which_point_and_a_short_one_keeps_the_symbol() {
        let ctx = egui::Context::default();
        crate::ui::install_fonts(&ctx);
        let unit = DisplayUnit::base("N m");
        let mut labels = Vec::new();
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
            for height_pt in [120.0, 260.0, 600.0] {
                labels.push(y_axis_label(
                    ui,
                    ChartKind::MomentMagnitude,
                    unit,
                    height_pt,
                ));
            }
            // The force has no longer title: a tall chart keeps its usual one.
            labels.push(y_axis_label(
                ui,
                ChartKind::ForceMagnitude,
                DisplayUnit::base("N"),
                600.0,
            ));
        });
        // egui insists that a frame's font-atlas upload is taken, even in a test.
        output.textures_delta.clear();
        assert_eq!(
            labels,
            [
                "|M| [N m]",
                "shaking moment |M| [N m]",
                "shaking moment |M| about O [N m]",
                "shaking force |F| [N]",
            ]
        );
    }
}
