//! Headless figures of sweeps: the reduction map as a heatmap, a 1D sweep as line charts.

use egui::{FontId, RichText};
use egui_plot::{Legend, Line, Plot, PlotPoints};
use image::RgbaImage;

use super::Figures;
use crate::physics::map::ReductionMap;
use crate::physics::sweep::{CasePeaks, Status, SweepPoint};
use crate::render::headless::GpuError;
use crate::scene::palette;
use crate::ui::colour32;
use crate::ui::heatmap::{self, MapQuantity};
use crate::units::DisplayUnit;

impl Figures {
    /// The reduction map of `quantity`, with its colour bar, the start and the status legend.
    pub fn map_frame(
        &mut self,
        map: &ReductionMap,
        quantity: MapQuantity,
        size_px: [u32; 2],
    ) -> Result<RgbaImage, GpuError> {
        self.egui_figure(size_px, |ui| {
            heatmap::show(ui, map, quantity, None, 16.0);
        })
    }

    /// An egui-only figure on the background colour, with a margin.
    fn egui_figure(
        &mut self,
        size_px: [u32; 2],
        mut build: impl FnMut(&mut egui::Ui),
    ) -> Result<RgbaImage, GpuError> {
        self.check_size(size_px)?;
        let texture = self.canvas(size_px);
        let view = texture.create_view(&Default::default());
        self.paint_egui(&view, size_px, Some(palette::BACKGROUND), |ui| {
            egui::Frame::new()
                .inner_margin(16.0)
                .show(ui, |ui| build(ui));
        })?;
        self.read(&texture)
    }

    /// A 1D sweep: each case's peak force and moment against the swept value (`label` with its
    /// unit), and its peak actuator power where the sweep worked it out; failed points left
    /// out of the lines and listed under them.
    pub fn sweep_frame(
        &mut self,
        label: &str,
        case_names: &[String],
        values: &[f64],
        points: &[SweepPoint],
        size_px: [u32; 2],
    ) -> Result<RgbaImage, GpuError> {
        type Pick = fn(&CasePeaks) -> Option<f64>;
        let mut charts: Vec<(&'static str, &'static str, Pick)> = vec![
            ("peak |F|", "N", |p| Some(p.peak_force_n)),
            ("peak |M|", "N m", |p| Some(p.peak_moment_nm)),
        ];
        let with_actuators = points
            .iter()
            .flat_map(|p| &p.peaks)
            .any(|p| p.peak_actuator_power_w.is_some());
        if with_actuators {
            charts.push(("peak actuator power", "W", |p| p.peak_actuator_power_w));
        }
        let title = if with_actuators {
            format!("Peak shaking force, moment and actuator power against {label}")
        } else {
            format!("Peak shaking force and moment against {label}")
        };
        self.egui_figure(size_px, |ui| {
            ui.label(
                RichText::new(title.as_str())
                    .font(FontId::proportional(20.0))
                    .color(colour32(palette::TEXT)),
            );
            let failed: Vec<String> = values
                .iter()
                .zip(points)
                .filter(|(_, p)| p.status != Status::Ok)
                .map(|(v, p)| format!("{v}: {}", p.status.name()))
                .collect();
            if !failed.is_empty() {
                ui.label(format!("not run through: {}", failed.join(", ")));
            }
            let height = (ui.available_height() - 16.0) / charts.len() as f32;
            for &(quantity, base, pick) in &charts {
                let peaks = || points.iter().flat_map(|p| p.peaks.iter().filter_map(pick));
                // In the unit the app's charts would take: a slow sweep's forces in mN.
                let unit = DisplayUnit::for_values(base, peaks());
                ui.label(format!("{quantity} [{}]", unit.name()));
                let largest = unit.of(peaks().fold(0.0, f64::max));
                // From zero, with headroom above the curves for the legend.
                Plot::new(quantity)
                    .height(height - 20.0)
                    .include_y(0.0)
                    .include_y(largest * 1.35)
                    .legend(Legend::default())
                    .x_axis_label(label)
                    .allow_drag(false)
                    .allow_scroll(false)
                    .show(ui, |plot| {
                        for (case, name) in case_names.iter().enumerate() {
                            let line: PlotPoints = values
                                .iter()
                                .zip(points)
                                .filter_map(|(v, p)| {
                                    let peak = pick(p.peaks.get(case)?)?;
                                    Some([*v, unit.of(peak)])
                                })
                                .collect();
                            let colour = palette::CASES[case % palette::CASES.len()];
                            plot.line(
                                Line::new(name.clone(), line)
                                    .color(colour32(colour))
                                    .width(2.0),
                            );
                        }
                    });
            }
        })
    }
}
