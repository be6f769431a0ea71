//! egui_plot charts of a comparison: force, moment and actuators against a shared time axis.

use egui::Color32;
use egui_plot::{
    Legend, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text, VLine,
};

use super::colour32;
use crate::physics::{CaseSummary, Sample, Vec3};
use crate::scene::Colour;

/// One case as the charts see it.
#[derive(Debug, Clone, Copy)]
pub struct CaseSeries<'a> {
    pub name: &'a str,
    pub colour: Colour,
    pub samples: &'a [Sample],
    pub summary: &'a CaseSummary,
}

/// A comparison's cases paired with their names and palette colours, in case order.
pub fn case_series<'a>(
    comparison: &'a crate::physics::Comparison,
    names: &'a [String],
) -> Vec<CaseSeries<'a>> {
    comparison
        .cases
        .iter()
        .zip(names)
        .enumerate()
        .map(|(index, (case, name))| CaseSeries {
            name: name.as_str(),
            colour: crate::scene::palette::case_colour(index),
            samples: &case.samples,
            summary: &case.summary,
        })
        .collect()
}

/// What a chart plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// |F|(t), peaks marked.
    ForceMagnitude,
    /// F_x, F_y, F_z.
    ForceComponents,
    /// |M|(t), peaks marked.
    MomentMagnitude,
    /// rho_x, rho_y, rho_z.
    ActuatorPositions,
    /// rho_x', rho_y', rho_z'.
    ActuatorSpeeds,
}

impl ChartKind {
    pub const ALL: [ChartKind; 5] = [
        ChartKind::ForceMagnitude,
        ChartKind::ForceComponents,
        ChartKind::MomentMagnitude,
        ChartKind::ActuatorPositions,
        ChartKind::ActuatorSpeeds,
    ];

    pub fn title(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "shaking force |F| [N]",
            ChartKind::ForceComponents => "force components F_x, F_y, F_z [N]",
            ChartKind::MomentMagnitude => "shaking moment |M| [N m]",
            ChartKind::ActuatorPositions => "actuators rho_x, rho_y, rho_z [m]",
            ChartKind::ActuatorSpeeds => "actuator speeds [m/s]",
        }
    }

    fn components(self, sample: &Sample) -> Option<Vec3> {
        match self {
            ChartKind::ForceComponents => Some(sample.force_n),
            ChartKind::ActuatorPositions => Some(sample.actuators_m),
            ChartKind::ActuatorSpeeds => Some(sample.actuator_speed_mps),
            ChartKind::ForceMagnitude | ChartKind::MomentMagnitude => None,
        }
    }

    fn magnitude(self, sample: &Sample) -> f64 {
        match self {
            ChartKind::MomentMagnitude => sample.moment_nm.norm(),
            _ => sample.force_n.norm(),
        }
    }

    fn peak(self, summary: &CaseSummary) -> Option<(f64, f64, &'static str)> {
        match self {
            ChartKind::ForceMagnitude => {
                Some((summary.peak_force_time_s, summary.peak_force_n, "N"))
            }
            ChartKind::MomentMagnitude => {
                Some((summary.peak_moment_time_s, summary.peak_moment_nm, "N m"))
            }
            _ => None,
        }
    }
}

/// Points drawn per line: more than a chart is pixels wide buys nothing but frame time.
const MAX_POINTS_PER_LINE: usize = 500;

/// Every k-th sample and the last one, so a line never has more than `MAX_POINTS_PER_LINE`.
fn thinned(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    let stride = samples.len().div_ceil(MAX_POINTS_PER_LINE).max(1);
    let last = samples.len().checked_sub(1).filter(|&i| i % stride != 0);
    samples
        .iter()
        .step_by(stride)
        .chain(last.and_then(|i| samples.get(i)))
}

const COMPONENT_STYLES: [(LineStyle, &str); 3] = [
    (LineStyle::Solid, "x"),
    (LineStyle::Dashed { length: 8.0 }, "y"),
    (LineStyle::Dotted { spacing: 5.0 }, "z"),
];

/// Draws one chart; `cursor_s` draws the linked time cursor. Returns the time under a click or
/// drag, so a caller can scrub the animation from the chart.
pub fn chart(
    ui: &mut egui::Ui,
    id: &str,
    kind: ChartKind,
    cases: &[CaseSeries],
    cursor_s: Option<f64>,
    height: f32,
    interactive: bool,
) -> Option<f64> {
    // Headroom above the highest peak, so the legend and peak labels sit clear of the curves.
    let headroom = cases
        .iter()
        .filter_map(|case| kind.peak(case.summary).map(|(_, peak, _)| peak))
        .fold(0.0, f64::max)
        * 1.45;
    let response = Plot::new(id)
        .height(height)
        .legend(Legend::default())
        .x_axis_label("t [s]")
        .y_axis_label(kind.title())
        .link_axis(egui::Id::unique("orthoglide time axis"), [true, false])
        .link_cursor(egui::Id::unique("orthoglide time cursor"), [true, false])
        .allow_zoom(interactive)
        .allow_drag(interactive)
        .allow_scroll(interactive)
        .allow_boxed_zoom(interactive)
        .include_y(0.0)
        .include_y(headroom)
        .show(ui, |plot| {
            for case in cases {
                let colour = colour32(case.colour);
                match kind {
                    ChartKind::ForceMagnitude | ChartKind::MomentMagnitude => {
                        let points: PlotPoints = case
                            .samples
                            .iter()
                            .map(|s| [s.t_s, kind.magnitude(s)])
                            .collect();
                        plot.line(Line::new(case.name, points).color(colour).width(2.5));
                    }
                    _ => {
                        for (axis, (style, suffix)) in COMPONENT_STYLES.iter().enumerate() {
                            let points: PlotPoints = thinned(case.samples)
                                .filter_map(|s| kind.components(s).map(|v| [s.t_s, v[axis]]))
                                .collect();
                            plot.line(
                                Line::new(format!("{} {suffix}", case.name), points)
                                    .color(colour)
                                    .style(*style)
                                    .width(2.0),
                            );
                        }
                    }
                }
                if let Some((time, peak, unit)) = kind.peak(case.summary) {
                    plot.points(
                        // Unnamed items stay out of the legend.
                        Points::new("", vec![[time, peak]])
                            .id(("peak", case.name))
                            .shape(MarkerShape::Diamond)
                            .radius(6.0)
                            .color(colour),
                    );
                    plot.text(
                        Text::new(
                            "",
                            PlotPoint::new(time, peak * 1.06),
                            egui::RichText::new(format!("peak {peak:.3} {unit}")).strong(),
                        )
                        .id(("peak label", case.name))
                        .color(colour),
                    );
                }
            }
            if let Some(t) = cursor_s {
                plot.vline(
                    VLine::new("", t)
                        .id("time cursor")
                        .color(Color32::from_gray(90))
                        .width(1.5),
                );
            }
            let pressed = plot.response().is_pointer_button_down_on();
            plot.pointer_coordinate()
                .filter(|_| pressed)
                .map(|point| point.x)
        });
    if interactive { response.inner } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_both_ends_and_bounds_the_count() {
        for n in [0usize, 1, 2, 499, 500, 501, 1001, 100_000] {
            let samples: Vec<Sample> = (0..n)
                .map(|k| Sample {
                    t_s: k as f64,
                    ..Sample::default()
                })
                .collect();
            let kept: Vec<f64> = thinned(&samples).map(|s| s.t_s).collect();
            assert!(kept.len() <= MAX_POINTS_PER_LINE + 1, "{n}: {}", kept.len());
            if n > 0 {
                assert_eq!(kept.first(), Some(&0.0));
                assert_eq!(kept.last(), Some(&((n - 1) as f64)));
                assert!(kept.windows(2).all(|w| w[0] < w[1]));
            }
        }
    }
}
