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
    draw: impl FnMut(&mut egui::Ui),
) -> Vec<PaintedWord> {
    painted(size, frames, None, draw)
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

/// Every straight line segment egui painted in the last of `frames` frames, with the pointer
/// resting at `pointer` from the first (hovering, no button down).
pub(super) fn painted_segments(
    size: Vec2,
    frames: usize,
    pointer: Pos2,
    draw: impl FnMut(&mut egui::Ui),
) -> Vec<[Pos2; 2]> {
    painted(size, frames, Some(pointer), draw)
        .shapes
        .iter()
        .filter_map(|clipped| match &clipped.shape {
            egui::Shape::LineSegment { points, .. } => Some(*points),
            _ => None,
        })
        .collect()
}

/// The output of the last of `frames` frames of `draw`, with the app's fonts, in a window
/// `size` points large, the pointer resting at `pointer` where one is given.
fn painted(
    size: Vec2,
    frames: usize,
    pointer: Option<Pos2>,
    mut draw: impl FnMut(&mut egui::Ui),
) -> egui::FullOutput {
    let ctx = egui::Context::default();
    super::install_fonts(&ctx);
    let input = egui::RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, size)),
        ..Default::default()
    };
    let mut output = egui::FullOutput::default();
    for frame in 0..frames.max(1) {
        let mut input = input.clone();
        if let Some(pointer) = pointer.filter(|_| frame == 0) {
            input.events.push(egui::Event::PointerMoved(pointer));
        }
        output = ctx.run_ui(input, &mut draw);
        // No renderer takes the font atlas here.
        output.textures_delta.clear();
    }
    output
}
