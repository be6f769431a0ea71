//! The 3D view's render scale, lowered while frames are slow and restored when nothing moves.
//!
//! On a software renderer (a blocklisted GPU, SwiftShader) the 3D view's pixel count is most of
//! a frame's cost, so fewer pixels keep playback and dragging fluid; a still picture is drawn
//! at full resolution again.

/// The scales tried, best first.
const SCALES: [f32; 3] = [1.0, 0.75, 0.5];
/// Slower than this between frames (under 24 frames a second) counts as slow.
const SLOW_INTERVAL_S: f64 = 1.0 / 24.0;
/// This many slow frames in a row step the scale down.
const SLOW_STREAK: u32 = 8;

/// The controller: which step of `SCALES` it is on, and the current streak of slow frames.
#[derive(Debug, Clone, Default)]
pub(super) struct RenderScale {
    step: usize,
    slow_frames: u32,
}

impl RenderScale {
    /// Takes the last frame's interval and whether anything moves (playback, a drag); returns
    /// the scale to render this frame at.
    pub(super) fn update(&mut self, interval_s: f64, moving: bool) -> f32 {
        if !moving {
            // A still picture: full quality, and the next motion starts from there.
            self.step = 0;
            self.slow_frames = 0;
            return SCALES[0];
        }
        if interval_s > SLOW_INTERVAL_S {
            self.slow_frames += 1;
        } else {
            self.slow_frames = 0;
        }
        if self.slow_frames >= SLOW_STREAK && self.step + 1 < SCALES.len() {
            self.step += 1;
            self.slow_frames = 0;
        }
        SCALES[self.step]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slow_motion_steps_down_and_stillness_restores() {
        let mut scale = RenderScale::default();
        assert_eq!(scale.update(0.2, true), 1.0);
        let mut last = 1.0;
        for _ in 0..SLOW_STREAK * 3 {
            last = scale.update(0.2, true);
        }
        assert_eq!(
            last, 0.5,
            "three streaks of slow frames reach the lowest scale"
        );
        // Fast frames hold the scale where it is.
        assert_eq!(scale.update(0.01, true), 0.5);
        assert_eq!(scale.update(0.2, false), 1.0);
        // A short hiccup does not step down.
        for _ in 0..SLOW_STREAK - 1 {
            assert_eq!(scale.update(0.2, true), 1.0);
        }
        assert_eq!(scale.update(0.01, true), 1.0);
    }
}
