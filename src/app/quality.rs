//! The 3D view's quality (multisampling and render scale), lowered while frames are slow and
//! restored when nothing moves.
//!
//! On a software renderer (a blocklisted GPU, SwiftShader) the 3D view's samples are most of its
//! cost: four per pixel with multisampling, then the resolve. Dropping to one sample first keeps
//! the full resolution, then fewer pixels keep playback and dragging fluid; a still picture is
//! drawn at full quality again.

/// How the 3D view is drawn this frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Quality {
    /// The share of the view's pixels (per axis) the scene is rendered at.
    pub render_scale: f32,
    /// Edges anti-aliased by 4x multisampling.
    pub multisampled: bool,
}

impl Quality {
    /// Samples per pixel: the renderer's multisampling, or one.
    pub(super) fn msaa_samples(self) -> u32 {
        if self.multisampled {
            crate::render::RendererSettings::default().sample_count
        } else {
            1
        }
    }
}

const fn quality(render_scale: f32, multisampled: bool) -> Quality {
    Quality {
        render_scale,
        multisampled,
    }
}

/// The steps tried, best first.
const STEPS: [Quality; 4] = [
    quality(1.0, true),
    quality(1.0, false),
    quality(0.75, false),
    quality(0.5, false),
];
/// Slower than this between frames (under 24 frames a second) counts as slow.
const SLOW_INTERVAL_S: f64 = 1.0 / 24.0;
/// This many slow frames in a row step the quality down (about a second at 4 frames a second).
const SLOW_STREAK: u32 = 4;

/// The controller: which step of `STEPS` it is on, and the current streak of slow frames.
#[derive(Debug, Clone, Default)]
pub(super) struct QualityControl {
    step: usize,
    slow_frames: u32,
}

impl QualityControl {
    /// Takes the last frame's interval and whether anything moves (playback, a drag); returns
    /// how to draw this frame.
    pub(super) fn update(&mut self, interval_s: f64, moving: bool) -> Quality {
        if !moving {
            // A still picture: full quality, and the next motion starts from there.
            self.step = 0;
            self.slow_frames = 0;
            return STEPS[0];
        }
        if interval_s > SLOW_INTERVAL_S {
            self.slow_frames += 1;
        } else {
            self.slow_frames = 0;
        }
        if self.slow_frames >= SLOW_STREAK && self.step + 1 < STEPS.len() {
            self.step += 1;
            self.slow_frames = 0;
        }
        STEPS[self.step]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slow_motion_drops_multisampling_then_pixels_and_stillness_restores() {
        let mut control = QualityControl::default();
        let best = quality(1.0, true);
        assert_eq!(control.update(0.2, true), best);
        let mut seen = vec![best];
        for _ in 0..SLOW_STREAK * 4 {
            let now = control.update(0.2, true);
            if seen.last() != Some(&now) {
                seen.push(now);
            }
        }
        // One sample per pixel first, at full resolution; then fewer pixels, down to half.
        assert_eq!(
            seen,
            [
                best,
                quality(1.0, false),
                quality(0.75, false),
                quality(0.5, false)
            ]
        );
        // Fast frames hold the quality where it is.
        assert_eq!(control.update(0.01, true), quality(0.5, false));
        assert_eq!(control.update(0.2, false), best);
        // A short hiccup does not step down.
        for _ in 0..SLOW_STREAK - 1 {
            assert_eq!(control.update(0.2, true), best);
        }
        assert_eq!(control.update(0.01, true), best);
    }
}
