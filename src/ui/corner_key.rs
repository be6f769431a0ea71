//! A key in a corner of the 3D view that wraps its lines rather than cover the robot.

use egui::{Pos2, Rect, Vec2};

/// Room kept between the key's plate and what it keeps clear of, in points (the plate's own
/// 3 pt margin and a little air).
const CLEARANCE_PT: f32 = 6.0;

/// Whether a key of `size` whose top left is `corner` covers one of `keep_clear`.
pub fn covers(corner: Pos2, size: Vec2, keep_clear: &[Rect]) -> bool {
    nearest_covered_left(corner, size, keep_clear).is_some()
}

/// The left edge of the leftmost of `keep_clear` that a key of `size` at `corner` covers.
fn nearest_covered_left(corner: Pos2, size: Vec2, keep_clear: &[Rect]) -> Option<f32> {
    let plate = Rect::from_min_size(corner, size).expand(CLEARANCE_PT);
    keep_clear
        .iter()
        .filter(|thing| thing.intersects(plate))
        .map(|thing| thing.left())
        .reduce(f32::min)
}

/// The width at which to wrap a key whose top left is `corner` so that it covers none of
/// `keep_clear`: unwrapped (infinite) where that is clear; else the room left of the nearest
/// thing it covers, narrowed again while the taller key that wrapping makes still covers
/// something. Never under `least_pt`: where clearing would take that, the last width tried
/// stays, as a key too narrow to read helps no one. `size_at(width)` is the key's size wrapped
/// at `width`.
pub fn wrap_width_clear_of(
    corner: Pos2,
    keep_clear: &[Rect],
    least_pt: f32,
    size_at: impl Fn(f32) -> Vec2,
) -> f32 {
    let mut width = f32::INFINITY;
    // Each step only narrows, and a key has a handful of lines: a few steps settle it.
    for _ in 0..4 {
        let Some(nearest_left) = nearest_covered_left(corner, size_at(width), keep_clear) else {
            return width;
        };
        let room = nearest_left - CLEARANCE_PT - corner.x;
        if room < least_pt {
            return width;
        }
        width = room;
    }
    width
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A key of `words` words of 40 pt each, 20 pt a line, wrapped at whole words.
    fn key(words: usize) -> impl Fn(f32) -> Vec2 {
        move |width| {
            let per_line = ((width / 40.0).floor() as usize).clamp(1, words);
            let lines = words.div_ceil(per_line);
            Vec2::new(per_line as f32 * 40.0, lines as f32 * 20.0)
        }
    }

    #[test]
    fn a_key_clear_of_everything_keeps_its_lines() {
        let far = Rect::from_min_size(Pos2::new(500.0, 0.0), Vec2::splat(50.0));
        let width = wrap_width_clear_of(Pos2::new(6.0, 6.0), &[far], 100.0, key(8));
        assert_eq!(width, f32::INFINITY);
        assert!(!covers(Pos2::new(6.0, 6.0), key(8)(width), &[far]));
    }

    #[test]
    fn a_key_wraps_short_of_the_slider_it_would_cover() {
        // Eight words on one line reach x = 326; a slider at x = 250 under the key's top.
        let slider = Rect::from_min_size(Pos2::new(250.0, 10.0), Vec2::splat(60.0));
        let corner = Pos2::new(6.0, 6.0);
        let width = wrap_width_clear_of(corner, &[slider], 100.0, key(8));
        // 250 - 6 - 6 = 238 pt: five words a line, two lines (40 pt tall), left of the slider.
        assert_eq!(width, 238.0);
        let plate = Rect::from_min_size(corner, key(8)(width));
        assert_eq!(plate.max.x, 206.0);
        assert!(!plate.expand(CLEARANCE_PT).intersects(slider));
        assert!(covers(corner, key(8)(f32::INFINITY), &[slider]));
        assert!(!covers(corner, key(8)(width), &[slider]));
    }

    #[test]
    fn a_taller_wrapped_key_narrows_again_for_what_lies_below_its_first_lines() {
        // Unwrapped, the key (one line, 20 pt) covers only the first slider; wrapped short of it,
        // it grows to two lines and reaches the second, lower and further left.
        let high = Rect::from_min_size(Pos2::new(250.0, 0.0), Vec2::new(60.0, 20.0));
        let low = Rect::from_min_size(Pos2::new(170.0, 40.0), Vec2::new(60.0, 20.0));
        let corner = Pos2::new(6.0, 6.0);
        let width = wrap_width_clear_of(corner, &[high, low], 100.0, key(8));
        assert_eq!(width, 170.0 - 12.0);
        let plate = Rect::from_min_size(corner, key(8)(width)).expand(CLEARANCE_PT);
        assert!(
            !plate.intersects(high) && !plate.intersects(low),
            "{plate:?}"
        );
    }

    #[test]
    fn a_key_that_cannot_clear_without_turning_unreadable_stays_whole() {
        // A slider right beside the corner: clearing it would leave 34 pt.
        let slider = Rect::from_min_size(Pos2::new(46.0, 0.0), Vec2::splat(60.0));
        let width = wrap_width_clear_of(Pos2::new(6.0, 6.0), &[slider], 100.0, key(8));
        assert_eq!(width, f32::INFINITY);
    }
}
