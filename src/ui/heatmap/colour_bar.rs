//! The map's colour bar: the largest reduction (the deepest green) on top, its ends and middle
//! in the headline's words, and how much room that takes beside the square.

use egui::{Align2, Color32, Rect, pos2, vec2};

use super::colours::ColourScale;
use super::{Canvas, small_font};
use crate::ui::wording::reduction_tick;

/// The colour bar's width, in the map's type size, and the gap from it to its words, in points.
const BAR_EM: f32 = 0.9;
const BAR_GAP_PT: f32 = 4.0;

/// The width the bar and its words take beside the square, for text sized from `font_px`:
/// "36 % lower" ran past a phone's edge in a fixed share of the type size.
pub(super) fn width(ui: &egui::Ui, scale: &ColourScale, font_px: f32) -> f32 {
    let small = small_font(font_px);
    let widest_word_pt = [0.0, 0.5, 1.0]
        .map(|fraction| reduction_tick(scale.at(fraction)))
        .iter()
        .map(String::as_str)
        .chain(["largest", "smallest", "reduction", "increase", "unchanged"])
        .map(|text| {
            let galley =
                ui.painter()
                    .layout_no_wrap(text.to_string(), small.clone(), Color32::BLACK);
            galley.size().x
        })
        .fold(0.0, f32::max);
    (font_px * BAR_EM + BAR_GAP_PT + widest_word_pt + font_px * 0.3).max(font_px * 5.5)
}

impl Canvas {
    /// The colour bar: the largest reduction (the deepest green, the lowest peaks) on top.
    pub(super) fn colour_bar(&self, scale: &ColourScale) {
        let side = self.side;
        let bar = Rect::from_min_size(
            pos2(self.plot.right() + self.margin * 0.5, self.plot.top()),
            vec2(self.font_px * BAR_EM, side),
        );
        let steps = 48;
        for k in 0..steps {
            let f = k as f32 / steps as f32;
            let value = scale.at(1.0 - (f64::from(f) + 0.5 / f64::from(steps)));
            let y0 = bar.top() + f * side;
            self.painter.rect_filled(
                Rect::from_min_max(
                    pos2(bar.left(), y0),
                    pos2(bar.right(), y0 + side / steps as f32 + 0.5),
                ),
                0.0,
                scale.colour(value),
            );
        }
        let x = bar.right() + BAR_GAP_PT;
        let middle = middle_tick(scale, side, self.font_px);
        for (fraction, text) in [
            (0.0, reduction_tick(scale.at(0.0))),
            middle,
            (1.0, reduction_tick(scale.at(1.0))),
        ] {
            self.label(
                pos2(x, bar.bottom() - fraction as f32 * side),
                Align2::LEFT_CENTER,
                text,
            );
        }
        if side < self.font_px * 9.0 {
            // Too short for words between the numbers.
            return;
        }
        // One vocabulary at both ends, that of the map's title ("peak force reduction").
        let top = if scale.high_percent > 0.0 {
            "largest\nreduction"
        } else {
            "smallest\nincrease"
        };
        self.label(
            pos2(x, bar.top() + self.font_px * 1.2),
            Align2::LEFT_TOP,
            top,
        );
        let bottom = if scale.low_percent >= 0.0 {
            "smallest\nreduction"
        } else {
            "largest\nincrease"
        };
        self.label(
            pos2(x, bar.bottom() - self.font_px * 1.2),
            Align2::LEFT_BOTTOM,
            bottom,
        );
    }
}

/// The bar's middle tick, as (fraction of the height from the bottom, words): "unchanged" where
/// the range runs from a reduction to an increase and zero lies clear of the ends' words (a
/// reader looked for the white, no change, and found "3 % higher" beside it); the middle's value
/// otherwise.
fn middle_tick(scale: &ColourScale, side_pt: f32, font_px: f32) -> (f64, String) {
    let (low, high) = (scale.low_percent, scale.high_percent);
    if low < 0.0 && high > 0.0 {
        let zero = -low / (high - low);
        // The ends carry a number and two lines of words: 3.5 lines of room from either.
        let room = f64::from(3.5 * font_px / side_pt.max(1.0));
        if (room..=1.0 - room).contains(&zero) {
            return (zero, "unchanged".to_string());
        }
    }
    (0.5, reduction_tick(scale.at(0.5)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_across_zero_marks_no_change_where_there_is_room() {
        let across = ColourScale {
            low_percent: -12.0,
            high_percent: 6.0,
        };
        // 12 / 18 of the way up; 3.5 lines of 13 px leave 0.2 of a 230 px bar at either end.
        let (fraction, text) = middle_tick(&across, 230.0, 13.0);
        assert!((fraction - 12.0 / 18.0).abs() < 1e-12);
        assert_eq!(text, "unchanged");
        // Zero by an end, where the ends' words stand: the middle's value instead.
        let near_end = ColourScale {
            low_percent: -1.0,
            high_percent: 30.0,
        };
        assert_eq!(
            middle_tick(&near_end, 230.0, 13.0),
            (0.5, "15 % lower".to_string())
        );
        // A range of one sign has no zero on it.
        let lower = ColourScale {
            low_percent: 30.0,
            high_percent: 36.0,
        };
        assert_eq!(
            middle_tick(&lower, 230.0, 13.0),
            (0.5, "33 % lower".to_string())
        );
    }
}
