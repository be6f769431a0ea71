//! The reduction map as a heatmap with a colour bar, shared by the app's *Map* view and the
//! headless `orthoglide map --format png`.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2, pos2, vec2};

use super::colour32;
use crate::physics::Vec3;
use crate::physics::map::{MapSpec, ReductionMap};
use crate::physics::sweep::Status;
use crate::scene::palette;

mod colour_bar;
mod colours;
mod legend;
mod range_line;

pub use colours::{ColourScale, MapQuantity, diverging, status_colour};

/// What the user did on the map this frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeatmapResponse {
    /// The target of the cell clicked, if any.
    pub clicked_target_m: Option<Vec3>,
    /// The cell under the pointer, by index into `map.cells`.
    pub hovered_cell: Option<usize>,
    /// Where the plot square was drawn.
    pub plot_rect: Rect,
}

/// Draws the map into the available width, square plot plus colour bar and legend, with text
/// sized from `font_px`; `target_m` is marked where it lies on the slice.
pub fn show(
    ui: &mut egui::Ui,
    map: &ReductionMap,
    quantity: MapQuantity,
    target_m: Option<Vec3>,
    font_px: f32,
) -> HeatmapResponse {
    let (u, v, normal) = map.spec.plane.axes();
    let title = format!(
        // "Against case 1", not "reduction": a reduction of "−36 %" read as a double negative.
        // Case 2 named: "peak force against case 1" left a newcomer asking whose.
        "{} of case 2 against case 1, {} slice at {} = {} m",
        quantity.figure(),
        map.spec.plane.name(),
        AXIS_NAMES[normal],
        super::wording::signed_number(map.spec.at_m, 3)
    );
    // A label, so that a narrow column wraps the title instead of cutting it.
    ui.label(
        egui::RichText::new(title)
            .size(font_px)
            .color(colour32(palette::TEXT)),
    );
    if let Some(line) = range_line::range_line(&map.cells, quantity) {
        ui.label(
            egui::RichText::new(line)
                .size(font_px)
                .color(colour32(palette::TEXT)),
        );
    }
    let scale = ColourScale::of(map, quantity);
    let bar_width = colour_bar::width(ui, &scale, font_px);
    let margin = font_px * 2.6;
    let available = ui.available_size();
    // The legend may run under the colour bar, to the column's edge, and wraps there.
    let small = small_font(font_px);
    let legend_texts = legend::entry_texts(&map.cells);
    let (legend_places, legend_rows, legend_width) = legend::layout(
        &legend::entry_widths(ui.painter(), &small, &legend_texts),
        font_px,
        available.x - margin,
    );
    let legend_height = font_px * (1.8 + LEGEND_ROW_EM * (legend_rows.max(1) - 1) as f32);
    let side = (available.x - bar_width - margin * 1.5)
        .min(available.y - margin * 1.5 - legend_height)
        .max(60.0);
    let (rect, response) = ui.allocate_exact_size(
        vec2(
            (side + bar_width + margin * 1.5).max(legend_width + margin),
            side + margin * 1.5 + legend_height,
        ),
        Sense::click(),
    );
    let canvas = Canvas {
        painter: ui.painter_at(rect),
        plot: Rect::from_min_size(rect.min + vec2(margin, margin * 0.5), Vec2::splat(side)),
        side,
        margin,
        font_px,
        text: colour32(palette::TEXT),
        cell_size: side / map.spec.resolution as f32,
        extent_m: map.spec.extent_m,
        axes: (u, v),
        legend_places,
        legend_texts,
    };
    canvas.cells(map, quantity, &scale);
    canvas.axes();
    canvas.markers(map, target_m);
    canvas.colour_bar(&scale);
    canvas.legend();
    let plot = canvas.plot;
    let hovered_cell = response.hover_pos().and_then(|pos| cell_at(map, plot, pos));
    if let Some(index) = hovered_cell {
        let cell = &map.cells[index];
        let what = match quantity.of(&cell.point) {
            Some(r) if cell.point.status == Status::Ok => quantity.worded(r),
            _ => cell.point.status.name().replace('-', " "),
        };
        let t = &cell.target_m;
        response.clone().on_hover_text(format!(
            "target ({:.3}, {:.3}, {:.3}) m: {what}; click to move the target here",
            t.x, t.y, t.z
        ));
    }
    HeatmapResponse {
        clicked_target_m: response
            .clicked()
            .then(|| response.interact_pointer_pos())
            .flatten()
            .and_then(|pos| cell_at(map, plot, pos))
            .map(|index| map.cells[index].target_m),
        hovered_cell,
        plot_rect: plot,
    }
}

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// Where and how the heatmap draws: the plot square and the sizes derived from the font.
struct Canvas {
    painter: egui::Painter,
    plot: Rect,
    side: f32,
    margin: f32,
    font_px: f32,
    text: Color32,
    cell_size: f32,
    extent_m: f64,
    /// The in-plane axes (across, up), as indices 0..3.
    axes: (usize, usize),
    /// Each legend entry's row and offset from the plot's left (`legend::layout`): the rect was
    /// allocated as wide as the widest row.
    legend_places: Vec<(usize, f32)>,
    /// Each legend entry's words, in `legend::STATUSES`' order.
    legend_texts: [String; 3],
}

impl Canvas {
    fn small(&self) -> FontId {
        small_font(self.font_px)
    }

    /// Metres in the plane to screen: the first axis across, the second up; cell centres at
    /// the grid points.
    fn to_screen(&self, pu: f64, pv: f64) -> Pos2 {
        let span = 2.0 * self.extent_m;
        let fu = ((pu + self.extent_m) / span) as f32;
        let fv = ((pv + self.extent_m) / span) as f32;
        let inner = self.side - self.cell_size;
        pos2(
            self.plot.left() + self.cell_size * 0.5 + fu * inner,
            self.plot.bottom() - self.cell_size * 0.5 - fv * inner,
        )
    }

    fn cells(&self, map: &ReductionMap, quantity: MapQuantity, scale: &ColourScale) {
        let (u, v) = self.axes;
        for cell in &map.cells {
            let centre = self.to_screen(cell.target_m[u], cell.target_m[v]);
            let colour = match (cell.point.status, quantity.of(&cell.point)) {
                (Status::Ok, Some(reduction)) => scale.colour(reduction),
                // The start itself: no motion, nothing to reduce.
                (Status::Ok, None) => Color32::from_rgb(0xF7, 0xF7, 0xF7),
                (status, _) => status_colour(status),
            };
            let cell_rect = Rect::from_center_size(centre, Vec2::splat(self.cell_size + 0.5));
            self.painter.rect_filled(cell_rect, 0.0, colour);
            if cell.point.status == Status::LeavesReachableSet && self.cell_size >= 6.0 {
                // Hatched, so that it reads as "no value" and not as a pale reduction.
                self.painter.line_segment(
                    [cell_rect.left_bottom(), cell_rect.right_top()],
                    Stroke::new(1.0, Color32::from_rgb(0x70, 0x6E, 0x68)),
                );
            }
        }
    }

    fn label(&self, at: Pos2, align: Align2, text: impl ToString) -> Rect {
        self.painter
            .text(at, align, text.to_string(), self.small(), self.text)
    }

    /// The frame, ticks at both edges and zero, and the axis names.
    fn axes(&self) {
        let plot = self.plot;
        self.painter.rect_stroke(
            plot,
            0.0,
            Stroke::new(1.0, self.text),
            egui::StrokeKind::Outside,
        );
        let extent = self.extent_m;
        for value in [-extent, 0.0, extent] {
            let x = self.to_screen(value, 0.0).x;
            let y = self.to_screen(0.0, value).y;
            let tick = format!("{value:.2}");
            self.label(pos2(x, plot.bottom() + 2.0), Align2::CENTER_TOP, &tick);
            self.label(pos2(plot.left() - 3.0, y), Align2::RIGHT_CENTER, &tick);
        }
        let (u, v) = self.axes;
        self.label(
            pos2(plot.center().x, plot.bottom() + self.font_px * 1.1),
            Align2::CENTER_TOP,
            format!("{} [m]", AXIS_NAMES[u]),
        );
        self.label(
            pos2(plot.left() - 3.0, plot.top() - 2.0),
            Align2::RIGHT_BOTTOM,
            format!("{} [m]", AXIS_NAMES[v]),
        );
    }

    /// A marker's name, `gap` right of its centre `at`, or left of it where it would run past
    /// the square's right edge (a start near the edge had "0.000 m)" over the colour bar's gap),
    /// or under it where neither side has room.
    fn marker_label(&self, at: Pos2, gap: f32, text: &str) {
        let width = self
            .painter
            .layout_no_wrap(text.to_string(), self.small(), self.text)
            .size()
            .x;
        let plot = self.plot;
        if at.x + gap + width <= plot.right() {
            self.label(at + vec2(gap, 0.0), Align2::LEFT_CENTER, text);
        } else if at.x - gap - width >= plot.left() {
            self.label(at - vec2(gap, 0.0), Align2::RIGHT_CENTER, text);
        } else {
            // On neither side: under the marker, moved in to stay inside the square.
            let half = 0.5 * width;
            let x = at.x.clamp(
                plot.left() + half,
                (plot.right() - half).max(plot.left() + half),
            );
            self.label(pos2(x, at.y + gap), Align2::CENTER_TOP, text);
        }
    }

    /// The start (a ring) and the current target (a cross), where they lie in the square.
    fn markers(&self, map: &ReductionMap, target_m: Option<Vec3>) {
        let (u, v) = self.axes;
        let extent = self.extent_m;
        let inside = |p: &Vec3| p[u].abs() <= extent && p[v].abs() <= extent;
        let font_px = self.font_px;
        if inside(&map.from_m) {
            let at = self.to_screen(map.from_m[u], map.from_m[v]);
            self.painter
                .circle_stroke(at, font_px * 0.45, Stroke::new(2.5, Color32::BLACK));
            self.painter
                .circle_stroke(at, font_px * 0.45, Stroke::new(1.0, Color32::WHITE));
            let name = start_name(&map.spec, &map.from_m);
            self.marker_label(at, font_px * 0.6, &name);
        }
        if let Some(target) = target_m.filter(|t| inside(t)) {
            let at = self.to_screen(target[u], target[v]);
            let arm = font_px * 0.5;
            for stroke in [
                Stroke::new(3.0, Color32::WHITE),
                Stroke::new(1.5, Color32::BLACK),
            ] {
                self.painter
                    .line_segment([at - vec2(arm, 0.0), at + vec2(arm, 0.0)], stroke);
                self.painter
                    .line_segment([at - vec2(0.0, arm), at + vec2(0.0, arm)], stroke);
            }
            // Named as the start is: an unnamed cross read as a cursor. At the start itself the
            // start's label says where it is.
            if !inside(&map.from_m) || (target - map.from_m).norm() > 1e-9 {
                self.marker_label(at, arm * 1.2, "target");
            }
        }
    }

    /// The swatches of the statuses that carry no value, in rows that fit the canvas.
    fn legend(&self) {
        let small = self.small();
        let top = self.plot.bottom() + self.font_px * 2.6;
        let entries = legend::STATUSES.iter().zip(&self.legend_texts);
        for ((status, text), &(row, x)) in entries.zip(&self.legend_places) {
            let at = pos2(
                self.plot.left() + x,
                top + row as f32 * self.font_px * LEGEND_ROW_EM,
            );
            let swatch = Rect::from_min_size(at, Vec2::splat(legend::swatch_pt(&small)));
            self.painter
                .rect_filled(swatch, 0.0, status_colour(*status));
            self.label(
                pos2(swatch.right() + legend::SWATCH_GAP_PT, swatch.center().y),
                Align2::LEFT_CENTER,
                text,
            );
        }
    }
}

/// The start's name on a map of `spec`: with its height where it lies off the slice. Drawn in
/// the plane, a bare "start" read as a point of the slice's (the paper's start is at z = 0, its
/// target's slice at z = -0.11).
fn start_name(spec: &MapSpec, from_m: &Vec3) -> String {
    let (_, _, normal) = spec.plane.axes();
    // Off the slice by less than the name's last digit shows is on it.
    if (from_m[normal] - spec.at_m).abs() < 0.5e-3 {
        "start".to_string()
    } else {
        format!("start ({} = {:.3} m)", AXIS_NAMES[normal], from_m[normal])
    }
}

/// The font of the axes' and legend's text for a map whose text is `font_px`.
fn small_font(font_px: f32) -> FontId {
    FontId::proportional(font_px * 0.9)
}

/// The step from one legend row to the next, in the map's font sizes.
const LEGEND_ROW_EM: f32 = 1.4;

/// The cell under a screen point of the plot square.
fn cell_at(map: &ReductionMap, plot: Rect, pos: Pos2) -> Option<usize> {
    if !plot.contains(pos) {
        return None;
    }
    let n = map.spec.resolution;
    let column = (((pos.x - plot.left()) / plot.width()) * n as f32).floor() as usize;
    let row_from_top = (((pos.y - plot.top()) / plot.height()) * n as f32).floor() as usize;
    let row = n - 1 - row_from_top.min(n - 1);
    Some(row * n + column.min(n - 1))
}

#[cfg(test)]
mod tests;
