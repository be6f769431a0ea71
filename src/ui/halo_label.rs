//! A chart label with a halo of the background colour round its letters, on a see-through plate:
//! a curve passes behind its words, faint, and stays in sight.
//!
//! An opaque plate under the words hid the curve beneath it, so a peak or constant label cut a
//! gap into the other case's curve. A halo alone kept the curve at full strength between the
//! letters, and a thick curve through "0.1726 N" read as "0/1726": the plate dims what passes
//! behind the words, the halo clears each glyph's edge.
//!
//! A plot item of its own rather than egui_plot's text: the plot fits its bounds to every item's,
//! and this one counts only its anchor point, as egui_plot's text does, and lays out its text as
//! that does (small text style).

use egui::epaint::TextShape;
use egui::{Align2, Color32, Shape, Ui};
use egui_plot::{PlotBounds, PlotGeometry, PlotItem, PlotItemBase, PlotPoint, PlotTransform};

/// Room between the words and what is placed beside them, in points: the halo's reach.
pub(super) const HALO_PT: f32 = 1.5;

/// How much of the background the plate lays over what is behind the words: the curve keeps
/// the rest, 20 %, faint beside the words' full colour. At 40 % a review still read a curve or
/// the cursor through the digits where a small chart left a label no place off them.
const PLATE_OPACITY: f32 = 0.8;

/// Where the halo's copies of the words stand round them, as unit steps: eight directions.
const HALO_DIRECTIONS: [(f32, f32); 8] = [
    (1.0, 0.0),
    (-1.0, 0.0),
    (0.0, 1.0),
    (0.0, -1.0),
    (0.7, 0.7),
    (-0.7, 0.7),
    (0.7, -0.7),
    (-0.7, -0.7),
];

/// Text at a point of the plot, anchored by `anchor`, with a halo, on a see-through plate.
pub(super) struct HaloLabel {
    base: PlotItemBase,
    id: egui_plot::ItemId,
    at: PlotPoint,
    text: egui::WidgetText,
    colour: Color32,
    anchor: Align2,
    style: egui::TextStyle,
}

impl HaloLabel {
    /// `text` in `colour` (strong), at `at`; `id` tells the plot's items apart.
    pub(super) fn new(
        id: impl std::hash::Hash,
        at: PlotPoint,
        text: String,
        colour: Color32,
        anchor: Align2,
    ) -> Self {
        Self {
            base: PlotItemBase::new(String::new()),
            id: egui_plot::ItemId::new(id),
            at,
            // Coloured on the text itself: `strong` wins over an item's colour, and labels came
            // out black, so nothing said which case a value belonged to.
            text: egui::RichText::new(text).strong().color(colour).into(),
            colour,
            anchor,
            style: egui::TextStyle::Small,
        }
    }

    /// In `style` instead of the small text.
    pub(super) fn in_style(self, style: egui::TextStyle) -> Self {
        Self { style, ..self }
    }
}

impl PlotItem for HaloLabel {
    fn shapes(&self, ui: &Ui, transform: &PlotTransform, shapes: &mut Vec<Shape>) {
        let galley = self.text.clone().into_galley(
            ui,
            Some(egui::TextWrapMode::Extend),
            f32::INFINITY,
            self.style.clone(),
        );
        let position = transform.position_from_point(&self.at);
        let rect = self.anchor.anchor_size(position, galley.size());
        let halo = crate::ui::colour32(crate::scene::palette::BACKGROUND);
        shapes.push(Shape::rect_filled(
            rect.expand(HALO_PT),
            2.0,
            halo.gamma_multiply(PLATE_OPACITY),
        ));
        // In whole pixels: glyphs are placed on the pixel grid, so a fractional step would round
        // unevenly from one side to the other.
        let pixels_per_point = ui.ctx().pixels_per_point();
        let reach_px = (HALO_PT * pixels_per_point).round().max(1.0);
        for (dx, dy) in HALO_DIRECTIONS {
            let step =
                egui::vec2((dx * reach_px).round(), (dy * reach_px).round()) / pixels_per_point;
            shapes.push(
                TextShape::new(rect.min + step, galley.clone(), halo)
                    .with_override_text_color(halo)
                    .into(),
            );
        }
        shapes.push(TextShape::new(rect.min, galley, self.colour).into());
    }

    fn initialize(&mut self, _x_range: std::ops::RangeInclusive<f64>) {}

    fn color(&self) -> Color32 {
        self.colour
    }

    fn allow_hover(&self) -> bool {
        false
    }

    fn id(&self) -> egui_plot::ItemId {
        self.id
    }

    fn geometry(&self) -> PlotGeometry<'_> {
        PlotGeometry::None
    }

    fn bounds(&self) -> PlotBounds {
        let mut bounds = PlotBounds::NOTHING;
        bounds.extend_with(&self.at);
        bounds
    }

    fn base(&self) -> &PlotItemBase {
        &self.base
    }

    fn base_mut(&mut self) -> &mut PlotItemBase {
        &mut self.base
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui_plot::{Line, Plot, PlotPoints};

    const CURVE: Color32 = Color32::from_rgb(0, 0, 255);
    const WORDS: Color32 = Color32::from_rgb(230, 0, 0);

    /// The pixels of the curve's colour in the middle eighth of a plot with a thick rising curve
    /// through its middle and, if `labelled`, a label centred on that curve, wider than the
    /// eighth: a curve crosses a peak label at a slant, as the other case's curve does.
    fn curve_pixels_under_the_words(labelled: bool) -> CurvePixels {
        let mut harness = egui_kittest::Harness::builder()
            .with_size(egui::vec2(400.0, 120.0))
            .wgpu()
            .with_theme(egui::Theme::Light)
            .with_context_setup(crate::ui::install_fonts)
            .build_ui(move |ui| {
                Plot::new("halo")
                    .show_axes(false)
                    .show_grid(false)
                    .allow_drag(false)
                    .allow_zoom(false)
                    .allow_scroll(false)
                    .include_x(0.0)
                    .include_x(1.0)
                    .include_y(-1.0)
                    .include_y(1.0)
                    .show(ui, |plot| {
                        plot.line(
                            Line::new("curve", PlotPoints::from(vec![[0.0, -1.0], [1.0, 1.0]]))
                                .color(CURVE)
                                .width(4.0),
                        );
                        if labelled {
                            plot.add(HaloLabel::new(
                                "label",
                                PlotPoint::new(0.5, 0.0),
                                "peak 0.03282 N m".to_string(),
                                WORDS,
                                Align2::CENTER_CENTER,
                            ));
                        }
                    });
            });
        harness.run();
        let image = harness.render().expect("the software adapter renders");
        let (width, height) = image.dimensions();
        let band = (7 * width / 16)..(9 * width / 16);
        // How much bluer than the greys round it (the background, the halo) each pixel is.
        let blueness: Vec<i32> = band
            .flat_map(|x| (0..height).map(move |y| (x, y)))
            .map(|(x, y)| {
                let [r, g, b, _] = image.get_pixel(x, y).0;
                i32::from(b) - i32::from(r.max(g))
            })
            .collect();
        // The curve at full strength, and at a fifth of it through the plate (a blue-grey).
        let count = |least: i32| blueness.iter().filter(|&&blue| blue > least).count();
        CurvePixels {
            in_sight: count(8),
            at_full_strength: count(60),
        }
    }

    /// The curve's pixels in the band: any trace of it, and those at full strength.
    struct CurvePixels {
        in_sight: usize,
        at_full_strength: usize,
    }

    #[test]
    fn a_curve_under_a_label_stays_in_sight_dimmed() {
        let bare = curve_pixels_under_the_words(false);
        let labelled = curve_pixels_under_the_words(true);
        assert!(
            bare.in_sight > 100,
            "the curve drew {} pixels",
            bare.in_sight
        );
        // The words and their halo take part of the curve; between the letters and over the
        // small ones it stays in sight (41 % of its pixels here; an opaque plate kept only
        // those above and below it, 12 %)...
        assert!(
            labelled.in_sight < bare.in_sight && labelled.in_sight * 4 > bare.in_sight,
            "{} of the curve's {} pixels are in sight under the label",
            labelled.in_sight,
            bare.in_sight
        );
        // ...but dimmed where it passes behind the words: at full strength only outside the
        // plate (11 % here; 35 % with the plate at 60 %, 43 % with none).
        assert!(
            labelled.at_full_strength * 4 < bare.at_full_strength,
            "{} of the curve's {} pixels keep their full strength under the label",
            labelled.at_full_strength,
            bare.at_full_strength
        );
    }
}
