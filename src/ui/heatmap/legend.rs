//! The heatmap's status legend: a swatch and a name for each status that carries no value, in
//! as many rows as the width needs (in one row it was cut off beside a phone's 3D view).

use egui::{FontId, Painter};

use crate::physics::map::MapCell;
use crate::physics::sweep::Status;

/// The statuses the legend names, in its order.
pub(super) const STATUSES: [Status; 3] = [
    Status::Unreachable,
    Status::LeavesReachableSet,
    Status::Singular,
];

/// What the legend writes for `status` on a map of `cells`: its name and how many cells have
/// it. A swatch alone left a newcomer looking for grey and purple cells that were not there.
pub(super) fn entry_text(status: Status, cells: &[MapCell]) -> String {
    let name = status.name().replace('-', " ");
    match cells
        .iter()
        .filter(|cell| cell.point.status == status)
        .count()
    {
        0 => format!("{name}: none"),
        1 => format!("{name}: 1 cell"),
        count => format!("{name}: {count} cells"),
    }
}

/// Each entry's text on a map of `cells`, in the legend's order.
pub(super) fn entry_texts(cells: &[MapCell]) -> [String; 3] {
    STATUSES.map(|status| entry_text(status, cells))
}

/// Each entry's width (swatch, its gap and `texts`) in `font`, whose size sets the swatch.
pub(super) fn entry_widths(painter: &Painter, font: &FontId, texts: &[String; 3]) -> [f32; 3] {
    std::array::from_fn(|index| {
        let text = painter.layout_no_wrap(texts[index].clone(), font.clone(), egui::Color32::BLACK);
        swatch_pt(font) + SWATCH_GAP_PT + text.size().x
    })
}

/// The swatch's side for text in `font`.
pub(super) fn swatch_pt(font: &FontId) -> f32 {
    font.size
}

/// Between a swatch and its name, in points.
pub(super) const SWATCH_GAP_PT: f32 = 4.0;

/// Where the entries go: each one's row and offset from the left, entries `gap` apart, rows
/// filled in order up to `limit` wide (an entry wider than `limit` gets a row of its own);
/// with the number of rows and the widest row's width.
pub(super) fn layout(widths: &[f32], gap: f32, limit: f32) -> (Vec<(usize, f32)>, usize, f32) {
    let mut places = Vec::with_capacity(widths.len());
    let (mut row, mut x, mut widest) = (0, 0.0_f32, 0.0_f32);
    for &width in widths {
        if x > 0.0 && x + width > limit {
            row += 1;
            x = 0.0;
        }
        places.push((row, x));
        widest = widest.max(x + width);
        x += width + gap;
    }
    let rows = if widths.is_empty() { 0 } else { row + 1 };
    (places, rows, widest)
}

#[cfg(test)]
mod tests {
    use super::layout;

    #[test]
    fn entries_fill_a_row_then_wrap_and_a_wide_one_stands_alone() {
        // 100 + 10 + 80 = 190 fits in 200; the third, 60 more after a gap, does not.
        let (places, rows, widest) = layout(&[100.0, 80.0, 60.0], 10.0, 200.0);
        assert_eq!(places, vec![(0, 0.0), (0, 110.0), (1, 0.0)]);
        assert_eq!((rows, widest), (2, 190.0));
        // All in one row where the width allows: 100 + 10 + 80 + 10 + 60.
        let (_, rows, widest) = layout(&[100.0, 80.0, 60.0], 10.0, 500.0);
        assert_eq!((rows, widest), (1, 260.0));
        // Wider than the limit: its own row, never an empty one before it.
        let (places, rows, _) = layout(&[300.0, 50.0], 10.0, 200.0);
        assert_eq!(places, vec![(0, 0.0), (1, 0.0)]);
        assert_eq!(rows, 2);
    }
}
