//! egui pieces shared by the interactive app and the headless figures: overlays and charts.

mod chart_marks;
pub mod charts;
pub mod heatmap;
pub mod overlay;
pub mod wording;

use std::sync::Arc;

use crate::scene::Colour;

/// A palette colour as egui's type (egui takes sRGB bytes, as the palette holds them).
pub fn colour32(colour: Colour) -> egui::Color32 {
    egui::Color32::from_rgba_unmultiplied(colour.r, colour.g, colour.b, colour.a)
}

/// One text face for everything (monospace included), plus egui's icon font: egui's default set
/// adds a monospace face that would cost the web build 150 KB.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        "Ubuntu-Light".into(),
        Arc::new(egui::FontData::from_static(
            epaint_default_fonts::UBUNTU_LIGHT,
        )),
    );
    fonts.font_data.insert(
        "egui-icons".into(),
        Arc::new(egui::FontData::from_static(
            epaint_default_fonts::EGUI_ICONS,
        )),
    );
    let family = vec!["Ubuntu-Light".to_string(), "egui-icons".to_string()];
    fonts
        .families
        .insert(egui::FontFamily::Proportional, family.clone());
    fonts.families.insert(egui::FontFamily::Monospace, family);
    ctx.set_fonts(fonts);
}
