//! The 3D view's quality (multisampling, mesh detail, path pieces and render scale), lowered
//! while frames are slow and restored when nothing moves.
//!
//! On a software renderer (a blocklisted GPU, SwiftShader) the 3D view costs in two ways: its
//! triangles (about 120 000 for the paper's scene, with its tube and beads: two thirds of a
//! 640x360 frame on SwiftShader, measured by leaving the 3D pass out) and its samples (four per
//! pixel with multisampling, then the resolve). The first step down draws the round shapes with
//! a quarter of the triangles, the paths with a quarter of the pieces, and one sample per pixel
//! at full resolution; fewer pixels follow. A still picture is drawn at full quality again.

use crate::render::MeshDetail;
use crate::scene::build::PATH_SEGMENTS;

/// Path pieces in a lowered step: a quarter, still smooth on a moving picture.
const LOWERED_PATH_SEGMENTS: usize = PATH_SEGMENTS / 4;

/// How the 3D view is drawn this frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Quality {
    /// The share of the view's pixels (per axis) the scene is rendered at.
    pub render_scale: f32,
    /// Edges anti-aliased by 4x multisampling.
    pub multisampled: bool,
    /// How finely cylinders, spheres and cones are tessellated.
    pub mesh_detail: MeshDetail,
    /// Straight pieces per path (each a cylinder, twice with its see-through twin).
    pub path_segments: usize,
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

/// The best quality: what a still picture is drawn with.
pub(super) const FULL: Quality = Quality {
    render_scale: 1.0,
    multisampled: true,
    mesh_detail: MeshDetail::Fine,
    path_segments: PATH_SEGMENTS,
};

/// A lowered step: one sample per pixel, coarse meshes, `render_scale` of the pixels per axis.
const fn lowered(render_scale: f32) -> Quality {
    Quality {
        render_scale,
        multisampled: false,
        mesh_detail: MeshDetail::Coarse,
        path_segments: LOWERED_PATH_SEGMENTS,
    }
}

/// The steps tried, best first.
const STEPS: [Quality; 4] = [FULL, lowered(1.0), lowered(0.75), lowered(0.5)];
/// Slower than this between frames (under 24 frames a second) counts as slow.
const SLOW_INTERVAL_S: f64 = 1.0 / 24.0;
/// This many slow frames in a row step the quality down (about a second at 4 frames a second).
const SLOW_STREAK: u32 = 4;
/// Faster than this (over 48 frames a second) counts as fast: twice the slow rate, so that a step
/// up that costs up to twice as much does not fall straight back.
const FAST_INTERVAL_S: f64 = SLOW_INTERVAL_S / 2.0;
/// This many fast frames in a row step the quality back up.
const FAST_STREAK: u32 = 8;
/// A frame slower than this (under 6 frames a second) steps down at once: waiting for a streak
/// of them would cost the first second of every drag on a software renderer.
const VERY_SLOW_INTERVAL_S: f64 = 1.0 / 6.0;

/// The controller: the step of `STEPS` that motion is drawn at, and the current streaks.
///
/// The step outlives a still picture: the machine that needed it for one drag needs it for the
/// next, which then starts fluid instead of spending a second of slow frames finding it again.
#[derive(Debug, Clone, Default)]
pub(super) struct QualityControl {
    step: usize,
    slow_frames: u32,
    fast_frames: u32,
    /// Whether the last frame moved: only then is the interval to this one a frame of motion
    /// (after a still picture it spans idle time and the still frame's full-quality draw).
    was_moving: bool,
}

impl QualityControl {
    /// Takes the last frame's interval and whether anything moves (playback, a drag); returns
    /// how to draw this frame.
    pub(super) fn update(&mut self, interval_s: f64, moving: bool) -> Quality {
        let measured = std::mem::replace(&mut self.was_moving, moving);
        if !moving {
            // A still picture: full quality; the next motion resumes at the step it needed.
            self.slow_frames = 0;
            self.fast_frames = 0;
            return FULL;
        }
        if !measured {
            return STEPS[self.step];
        }
        self.slow_frames = if interval_s > SLOW_INTERVAL_S {
            self.slow_frames + 1
        } else {
            0
        };
        self.fast_frames = if interval_s < FAST_INTERVAL_S {
            self.fast_frames + 1
        } else {
            0
        };
        let step_down = self.slow_frames >= SLOW_STREAK || interval_s > VERY_SLOW_INTERVAL_S;
        if step_down && self.step + 1 < STEPS.len() {
            self.step += 1;
            self.slow_frames = 0;
        }
        if self.fast_frames >= FAST_STREAK && self.step > 0 {
            self.step -= 1;
            self.fast_frames = 0;
        }
        STEPS[self.step]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slow_motion_drops_multisampling_then_pixels_and_stillness_restores() {
        // 10 frames a second: slow, not very slow.
        let slow_s = 0.1;
        let mut control = QualityControl::default();
        let best = FULL;
        assert_eq!(control.update(slow_s, true), best);
        let mut seen = vec![best];
        for _ in 0..SLOW_STREAK * 4 {
            let now = control.update(slow_s, true);
            if seen.last() != Some(&now) {
                seen.push(now);
            }
        }
        // Coarse meshes and one sample per pixel first, at full resolution; then fewer pixels,
        // down to half.
        let coarse = |render_scale| Quality {
            render_scale,
            multisampled: false,
            mesh_detail: MeshDetail::Coarse,
            path_segments: PATH_SEGMENTS / 4,
        };
        assert_eq!(seen, [best, coarse(1.0), coarse(0.75), coarse(0.5)]);
        assert_eq!(best.mesh_detail, MeshDetail::Fine);
        assert_eq!(best.path_segments, PATH_SEGMENTS);
        assert!(best.multisampled && best.render_scale == 1.0);
        // Frames at an ordinary rate hold the quality where it is.
        for _ in 0..FAST_STREAK * 2 {
            assert_eq!(control.update(0.03, true), coarse(0.5));
        }
        // A still picture is drawn at full quality, and the next motion resumes at half scale
        // at once instead of spending slow frames on the way down.
        assert_eq!(control.update(slow_s, false), best);
        assert_eq!(control.update(slow_s, true), coarse(0.5));
        // A run of fast frames steps back up, one step at a time.
        for _ in 0..FAST_STREAK - 1 {
            assert_eq!(control.update(0.01, true), coarse(0.5));
        }
        assert_eq!(control.update(0.01, true), coarse(0.75));
        for _ in 0..FAST_STREAK * 3 {
            control.update(0.01, true);
        }
        assert_eq!(control.update(0.01, true), best);
        // A short hiccup does not step down.
        for _ in 0..SLOW_STREAK - 1 {
            assert_eq!(control.update(slow_s, true), best);
        }
        assert_eq!(control.update(0.03, true), best);
    }

    #[test]
    fn a_very_slow_frame_steps_down_at_once_but_idle_time_does_not() {
        let mut control = QualityControl::default();
        // The first frame of a motion follows a still picture (or seconds of idle time): its
        // interval says nothing about the motion's frames.
        assert_eq!(control.update(3.0, true), FULL);
        // Then each frame under 6 a second steps down without waiting for a streak.
        assert_eq!(control.update(0.3, true), lowered(1.0));
        assert_eq!(control.update(0.3, true), lowered(0.75));
        assert_eq!(control.update(0.3, true), lowered(0.5));
        assert_eq!(control.update(0.3, true), lowered(0.5));
        // Still, then moving again after a long pause: the pause is not a slow frame.
        assert_eq!(control.update(0.3, false), FULL);
        assert_eq!(control.update(5.0, true), lowered(0.5));
        for _ in 0..FAST_STREAK {
            control.update(0.01, true);
        }
        assert_eq!(control.update(0.05, false), FULL);
        assert_eq!(control.update(5.0, true), lowered(0.75));
    }
}
