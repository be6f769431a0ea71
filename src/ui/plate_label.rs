//! A chart label on a plate of the background colour: a curve passes under its words instead of
//! through them.
//!
//! A plot item of its own rather than a polygon under egui_plot's text: the plot fits its bounds
//! to every item's, and a polygon the size of the text would have grown the bounds a little more
//! on each frame a label stood near the top. This one counts only its anchor point, as egui_plot's
//! text does, and lays out its text as that does (small text style).

use egui::epaint::TextShape;
use egui::{Align2, Color32, Shape, Ui};
use egui_plot::{PlotBounds, PlotGeometry, PlotItem, PlotItemBase, PlotPoint, PlotTransform};

/// Room between the words and the plate's edge, in points.
pub(super) const PLATE_PAD_PT: f32 = 1.5;

/// Text at a point of the plot, anchored by `anchor`, on a plate.
pub(super) struct PlateLabel {
    base: PlotItemBase,
    id: egui_plot::ItemId,
    at: PlotPoint,
    text: egui::WidgetText,
    colour: Color32,
    anchor: Align2,
}

impl PlateLabel {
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
        }
    }
}

impl PlotItem for PlateLabel {
    fn shapes(&self, ui: &Ui, transform: &PlotTransform, shapes: &mut Vec<Shape>) {
        let galley = self.text.clone().into_galley(
            ui,
            Some(egui::TextWrapMode::Extend),
            f32::INFINITY,
            egui::TextStyle::Small,
        );
        let position = transform.position_from_point(&self.at);
        let rect = self.anchor.anchor_size(position, galley.size());
        let plate = crate::ui::colour32(crate::scene::palette::BACKGROUND).gamma_multiply(0.85);
        shapes.push(Shape::rect_filled(rect.expand(PLATE_PAD_PT), 2.0, plate));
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
