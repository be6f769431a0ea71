//! What egui paints, for tests: every text shape and where it lies, with no renderer.

use egui::{Pos2, Rect, Vec2};

/// A text egui painted: its words, the rectangle its galley takes, and whether it stands
/// upright (a y axis's title is turned on its side, and its rectangle is not where it lies).
#[derive(Debug, Clone)]
pub(super) struct PaintedWord {
    pub(super) text: String,
    pub(super) rect: Rect,
    pub(super) upright: bool,
}

/// Runs `draw` for `frames` frames in a window `size` points large, with the app's fonts, and
/// returns the texts painted in the last (egui_plot sizes its axes from the frame before).
pub(super) fn painted_words(
    size: Vec2,
    frames: usize,
    mut draw: impl FnMut(&mut egui::Ui),
) -> Vec<PaintedWord> {
    let ctx = egui::Context::default();
    super::install_fonts(&ctx);
    let input = egui::RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, size)),
        ..Default::default()
    };
    let mut output = egui::FullOutput::default();
    for _ in 0..frames.max(1) {
        output = ctx.run_ui(input.clone(), &mut draw);
        // No renderer takes the font atlas here.
        output.textures_delta.clear();
    }
    output
        .shapes
        .iter()
        .filter_map(|clipped| match &clipped.shape {
            egui::Shape::Text(text) => Some(PaintedWord {
                text: text.galley.text().to_string(),
                rect: Rect::from_min_size(text.pos, text.galley.size()),
                upright: text.angle == 0.0,
            }),
            _ => None,
        })
        .collect()
}
