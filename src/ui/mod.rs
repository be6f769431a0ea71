//! egui pieces shared by the interactive app and the headless figures: overlays and charts.

pub mod axes;
mod chart_labels;
mod chart_marks;
pub mod charts;
mod component_labels;
pub mod corner_key;
mod crossings;
pub mod duration_chart;
mod halo_label;
pub mod heatmap;
pub mod overlay;
pub mod payload_chart;
pub mod sweep_chart;
#[cfg(test)]
mod test_curves;
#[cfg(test)]
mod test_paint;
pub mod ticks;
pub mod wording;

use std::sync::Arc;

use crate::scene::Colour;

/// A palette colour as egui's type (egui takes sRGB bytes, as the palette holds them).
pub fn colour32(colour: Colour) -> egui::Color32 {
    egui::Color32::from_rgba_unmultiplied(colour.r, colour.g, colour.b, colour.a)
}

/// egui's Ubuntu Light cut down to the characters the app shows (`scripts/subset-font.sh`):
/// 110 KB instead of 362 KB, 54 KB gzipped instead of 171 KB in the web build.
const TEXT_FONT: &[u8] = include_bytes!("../../assets/fonts/UbuntuLight-Orthoglide.ttf");

/// One text face for everything (monospace included), plus egui's icon font: egui's default set
/// adds a monospace face that would cost the web build 150 KB.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        "Ubuntu-Light".into(),
        Arc::new(egui::FontData::from_static(TEXT_FONT)),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Every character the app's own text can contain: the non-ASCII ones written in the sources
    /// (literally or as `\u{..}` escapes) and the symbols of units and of the physics.
    fn characters_the_app_writes() -> Vec<char> {
        let mut found: Vec<char> = (' '..='~').collect();
        // (Ubuntu Light has no arrows; the full face would not draw them either.)
        found.extend("°µ²³±×·−–—≤≥≈√∞λμρΔ…“”‘’".chars());
        let mut stack = vec![std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")];
        while let Some(path) = stack.pop() {
            if path.is_dir() {
                stack.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            found.extend(text.chars().filter(|c| *c > '~'));
            for escape in text.split("\\u{").skip(1) {
                let hex: String = escape
                    .chars()
                    .take_while(|c| c.is_ascii_hexdigit())
                    .collect();
                found.extend(u32::from_str_radix(&hex, 16).ok().and_then(char::from_u32));
            }
        }
        found.sort_unstable();
        found.dedup();
        found
    }

    #[test]
    fn the_cut_down_font_has_every_character_the_app_writes_and_no_cyrillic() {
        let ctx = egui::Context::default();
        install_fonts(&ctx);
        let mut output = ctx.run_ui(egui::RawInput::default(), |_| {});
        // egui insists that a frame's font-atlas upload is taken, even in a test.
        output.textures_delta.clear();
        let font = egui::FontId::proportional(14.0);
        let missing: String = characters_the_app_writes()
            .into_iter()
            .filter(|c| !ctx.fonts_mut(|fonts| fonts.has_glyph(&font, *c)))
            .collect();
        assert!(missing.is_empty(), "missing glyphs: {missing:?}");
        // The full Ubuntu Light has Cyrillic; the cut-down face must be the one installed.
        let cyrillic_zhe = char::from_u32(0x416).unwrap();
        assert!(!ctx.fonts_mut(|fonts| fonts.has_glyph(&font, cyrillic_zhe)));
    }
}
