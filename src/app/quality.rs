//! The 3D view's quality (multisampling, mesh detail, path pieces and render scale), lowered
//! while frames are slow and restored when nothing moves.
//!
//! On a software renderer (a blocklisted GPU, SwiftShader) the 3D view costs in two ways: its
//! triangles (about 120 000 for the paper's scene, with its tube and beads: two thirds of a
//! 640x360 frame on SwiftShader, measured by leaving the 3D pass out) and its samples (four per
//! pixel with multisampling, then the resolve). The first step down draws the round shapes with
//! a quarter of the triangles, the paths with a quarter of the pieces, and one sample per pixel
//! at full resolution; fewer pixels follow, each step kept only if it makes the frames faster:
//! where the time goes elsewhere (egui's own pixels on a large screen), the view stays sharper.
//! A still picture is drawn at full quality again.

use super::telemetry::{RollingMean, median};
use crate::render::MeshDetail;
use crate::scene::build::PATH_SEGMENTS;

pub(super) mod page_pixels;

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
/// Frames a step down in render scale is measured over before it has to show that it pays, after
/// one more left out (the first frame at a new size allocates the view's textures anew). Their
/// median is what counts: on SwiftShader the next frame or two are slow too, and their mean made
/// half the pixels at 640x360 look slower in two runs of three (123 against 144 and 156 ms),
/// where the run that kept them played at 10.8 frames/s against 8.4 and 7.4 at three quarters.
const TRIAL_FRAMES: usize = 6;
/// A step down is kept only where its frames' median is at most this share of the step above's
/// (the median of its last four). Where a frame's time goes to the page's own pixels (egui's, on
/// a projector's 1080p), fewer pixels in the 3D view would make it blocky and the frames no faster.
const KEPT_BELOW_SHARE: f64 = 0.9;
/// Frames of motion after which a step down that did not pay is tried again: the load may have
/// changed (another window size, another layout).
const RETRY_AFTER_FRAMES: u32 = 240;

/// How the latest try of a step down in render scale fared, for `summary()`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StepTrial {
    /// The render scale tried.
    pub render_scale: f32,
    /// The samples per pixel tried.
    pub msaa_samples: u32,
    /// The median frame interval at the step above, in milliseconds.
    pub before_ms: f64,
    /// The median frame interval at the step tried, in milliseconds.
    pub after_ms: f64,
    /// Whether the step paid (`after_ms` at most `KEPT_BELOW_SHARE` of `before_ms`) and stayed.
    pub kept: bool,
}

/// A step down being measured.
#[derive(Debug, Clone)]
struct Trial {
    /// The median interval at the step above.
    before_s: f64,
    /// The next interval spans the step's first frame, which is left out.
    settling: bool,
    intervals_s: Vec<f64>,
}

/// The controller: the step of `STEPS` that motion is drawn at, and the current streaks.
///
/// The step outlives a still picture: the machine that needed it for one drag needs it for the
/// next, which then starts fluid instead of spending a second of slow frames finding it again.
#[derive(Debug, Clone)]
pub(super) struct QualityControl {
    step: usize,
    slow_frames: u32,
    fast_frames: u32,
    /// Whether the last frame moved: only then is the interval to this one a frame of motion
    /// (after a still picture it spans idle time and the still frame's full-quality draw).
    was_moving: bool,
    /// The recent frame intervals at the current step: a trial's yardstick.
    at_step_s: RollingMean,
    trial: Option<Trial>,
    /// A step that lowering past did not pay, and the motion frames until it is tried again.
    floor: Option<(usize, u32)>,
    /// The latest trial of each step (index: the step tried).
    trials: [Option<StepTrial>; STEPS.len()],
}

impl Default for QualityControl {
    fn default() -> Self {
        Self {
            step: 0,
            slow_frames: 0,
            fast_frames: 0,
            was_moving: false,
            at_step_s: RollingMean::new(SLOW_STREAK as usize),
            trial: None,
            floor: None,
            trials: [None; STEPS.len()],
        }
    }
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
            if let Some(trial) = &mut self.trial {
                // The first frame back at the tried step resizes the view's textures again.
                trial.settling = true;
            }
            return STEPS[self.step];
        }
        if let Some((_, frames_left)) = &mut self.floor {
            *frames_left = frames_left.saturating_sub(1);
            if *frames_left == 0 {
                self.floor = None;
            }
        }
        if let Some(trial) = &mut self.trial {
            if std::mem::take(&mut trial.settling) {
                return STEPS[self.step];
            }
            trial.intervals_s.push(interval_s);
        }
        self.at_step_s.push(interval_s);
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
        if self
            .trial
            .as_ref()
            .is_some_and(|trial| trial.intervals_s.len() < TRIAL_FRAMES)
        {
            return STEPS[self.step];
        }
        if let Some(trial) = self.trial.take() {
            let after_s = median(trial.intervals_s);
            let kept = after_s <= KEPT_BELOW_SHARE * trial.before_s;
            let tried = STEPS[self.step];
            self.trials[self.step] = Some(StepTrial {
                render_scale: tried.render_scale,
                msaa_samples: tried.msaa_samples(),
                before_ms: trial.before_s * 1e3,
                after_ms: after_s * 1e3,
                kept,
            });
            if !kept {
                self.change_step(self.step - 1);
                self.floor = Some((self.step, RETRY_AFTER_FRAMES));
                return STEPS[self.step];
            }
            // Kept: its frames counted as a streak, so a step still slow goes on down at once.
        }
        let may_lower = self.floor.is_none_or(|(floor, _)| self.step < floor);
        let step_down = self.slow_frames >= SLOW_STREAK || interval_s > VERY_SLOW_INTERVAL_S;
        if step_down && may_lower && self.step + 1 < STEPS.len() {
            let next = self.step + 1;
            // Fewer pixels blur the picture: tried. One sample per pixel and coarse meshes take
            // work away whatever the bottleneck and blur nothing: taken. (Tried, the other
            // renderer's first frames, slow on SwiftShader, made that step look slower at
            // 1280x720 in one run of two.)
            if STEPS[next].render_scale < STEPS[self.step].render_scale {
                self.trial = Some(Trial {
                    before_s: self.at_step_s.median(),
                    settling: true,
                    intervals_s: Vec::with_capacity(TRIAL_FRAMES),
                });
            }
            self.change_step(next);
        } else if self.fast_frames >= FAST_STREAK && self.step > 0 {
            self.change_step(self.step - 1);
        }
        STEPS[self.step]
    }

    /// Whether motion is drawn at the lowest step it will take: the last one, or the one above
    /// a step that did not pay, with no trial under way.
    pub(super) fn at_lowest(&self) -> bool {
        let may_lower = self.floor.is_none_or(|(floor, _)| self.step < floor);
        self.trial.is_none() && (self.step + 1 == STEPS.len() || !may_lower)
    }

    /// The latest trial of each step down, best step first.
    pub(super) fn trials(&self) -> impl Iterator<Item = StepTrial> + '_ {
        self.trials.iter().flatten().copied()
    }

    fn change_step(&mut self, step: usize) {
        self.step = step;
        self.slow_frames = 0;
        self.fast_frames = 0;
        self.at_step_s = RollingMean::new(SLOW_STREAK as usize);
    }
}

#[cfg(test)]
mod tests;
