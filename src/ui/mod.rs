//! egui pieces shared by the interactive app and the headless figures: overlays and charts.

pub mod charts;
pub mod overlay;

use crate::scene::Colour;

pub fn colour32(colour: Colour) -> egui::Color32 {
    egui::Color32::from_rgba_unmultiplied(colour.r, colour.g, colour.b, colour.a)
}
