use super::*;

/// A machine whose frame takes `page_s` for everything but the 3D view, plus `view_s` for the
/// view at full quality: half of that with coarse meshes and one sample per pixel, and then in
/// proportion to the pixels drawn.
struct Machine {
    page_s: f64,
    view_s: f64,
}

impl Machine {
    fn frame_s(&self, quality: Quality) -> f64 {
        let per_pixel_share = if quality.multisampled { 1.0 } else { 0.5 };
        self.page_s + self.view_s * per_pixel_share * f64::from(quality.render_scale).powi(2)
    }

    /// `frames` frames of motion, each told the interval of the one before; the quality of each.
    fn run(&self, control: &mut QualityControl, frames: usize) -> Vec<Quality> {
        let mut interval_s = self.frame_s(FULL);
        (0..frames)
            .map(|_| {
                let quality = control.update(interval_s, true);
                interval_s = self.frame_s(quality);
                quality
            })
            .collect()
    }
}

/// The 3D view's cost is most of the frame (a small window on a software renderer).
const VIEW_BOUND: Machine = Machine {
    page_s: 0.02,
    view_s: 0.4,
};

/// The page's own pixels are most of the frame (a projector's screen on a software renderer).
const PAGE_BOUND: Machine = Machine {
    page_s: 0.2,
    view_s: 0.1,
};

fn distinct(qualities: &[Quality]) -> Vec<Quality> {
    let mut seen: Vec<Quality> = Vec::new();
    for quality in qualities {
        if seen.last() != Some(quality) {
            seen.push(*quality);
        }
    }
    seen
}

fn assert_trial(trial: StepTrial, render_scale: f32, before_s: f64, after_s: f64, kept: bool) {
    assert_eq!(trial.render_scale, render_scale);
    assert_eq!(trial.msaa_samples, 1);
    assert!((trial.before_ms - before_s * 1e3).abs() < 1e-9, "{trial:?}");
    assert!((trial.after_ms - after_s * 1e3).abs() < 1e-9, "{trial:?}");
    assert_eq!(trial.kept, kept, "{trial:?}");
}

#[test]
fn where_the_view_costs_the_frame_every_step_down_pays_and_is_kept() {
    let mut control = QualityControl::default();
    let qualities = VIEW_BOUND.run(&mut control, 40);
    let coarse = |render_scale| Quality {
        render_scale,
        multisampled: false,
        mesh_detail: MeshDetail::Coarse,
        path_segments: PATH_SEGMENTS / 4,
    };
    assert_eq!(
        distinct(&qualities),
        [FULL, coarse(1.0), coarse(0.75), coarse(0.5)]
    );
    // 0.02 + 0.2 s without multisampling (that step is not tried: it always takes work away),
    // then 0.2 s times the share of pixels drawn, 0.5625 and 0.25.
    let trials: Vec<_> = control.trials().collect();
    assert_eq!(trials.len(), 2);
    assert_trial(trials[0], 0.75, 0.22, 0.1325, true);
    assert_trial(trials[1], 0.5, 0.1325, 0.07, true);
    // Down from full quality at the first very slow frame, then each step measured over its
    // trial before the next: one frame left out, then `TRIAL_FRAMES`.
    let first_at_half = qualities.iter().position(|q| *q == coarse(0.5));
    assert_eq!(first_at_half, Some(2 + 1 + TRIAL_FRAMES));
    // At half the pixels with its trial over, nothing lower is left for the view.
    assert!(control.at_lowest());
}

#[test]
fn the_view_is_at_its_lowest_only_once_no_step_down_is_left_to_try() {
    let mut control = QualityControl::default();
    assert!(!control.at_lowest(), "full quality can step down");
    let (mut interval_s, mut first_at_half, mut lowest_from) =
        (VIEW_BOUND.frame_s(FULL), None, None);
    for frame in 0..40 {
        let quality = control.update(interval_s, true);
        interval_s = VIEW_BOUND.frame_s(quality);
        if quality == lowered(0.5) {
            first_at_half.get_or_insert(frame);
        }
        if control.at_lowest() {
            lowest_from.get_or_insert(frame);
        } else {
            assert!(
                lowest_from.is_none(),
                "at its lowest, then not, at frame {frame}"
            );
        }
    }
    // Half the pixels is the last step, but only once its trial (a frame left out, then
    // `TRIAL_FRAMES`) has shown that it pays: until then it may still go back up.
    let first_at_half = first_at_half.expect("half the pixels reached");
    assert_eq!(lowest_from, Some(first_at_half + 1 + TRIAL_FRAMES));
}

#[test]
fn where_the_page_costs_the_frame_the_view_stays_sharp_until_a_retry_pays() {
    let mut control = QualityControl::default();
    let qualities = PAGE_BOUND.run(&mut control, 60);
    // Three quarters of the pixels would save 0.022 s of 0.25 (9 %: not worth a blockier
    // picture), so half is never tried.
    assert_eq!(qualities.last(), Some(&lowered(1.0)));
    let trials: Vec<_> = control.trials().collect();
    assert_eq!(trials.len(), 1);
    assert_trial(trials[0], 0.75, 0.25, 0.2 + 0.05 * 0.5625, false);
    // Back above the step that did not pay, which it will not try again for a while: as low as
    // it goes.
    assert!(control.at_lowest());
    let reverted_at = qualities.iter().rposition(|q| *q == lowered(0.75));
    let reverted_at = reverted_at.expect("three quarters was tried") + 1;
    // It holds for the retry's frames of motion, however slow they stay.
    let held = PAGE_BOUND.run(
        &mut control,
        RETRY_AFTER_FRAMES as usize - 2 - (60 - reverted_at),
    );
    assert!(held.iter().all(|q| *q == lowered(1.0)));
    // Then the view grows to be most of the frame (another layout): the retry pays.
    let retried = VIEW_BOUND.run(&mut control, 40);
    assert_eq!(retried.last(), Some(&lowered(0.5)));
    assert!(control.trials().all(|trial| trial.kept));
}

#[test]
fn a_still_picture_is_drawn_sharp_and_the_next_motion_resumes_where_it_was() {
    let mut control = QualityControl::default();
    VIEW_BOUND.run(&mut control, 40);
    assert_eq!(control.update(0.07, false), FULL);
    // The interval after a still picture spans idle time: not a slow frame.
    assert_eq!(control.update(5.0, true), lowered(0.5));
    // A run of fast frames steps back up, one step at a time, without a trial.
    for _ in 0..FAST_STREAK - 1 {
        assert_eq!(control.update(0.01, true), lowered(0.5));
    }
    assert_eq!(control.update(0.01, true), lowered(0.75));
    for _ in 0..FAST_STREAK * 3 {
        control.update(0.01, true);
    }
    assert_eq!(control.update(0.01, true), FULL);
    // A short hiccup, slow but not very slow, does not step down.
    for _ in 0..SLOW_STREAK - 1 {
        assert_eq!(control.update(0.1, true), FULL);
    }
    assert_eq!(control.update(0.03, true), FULL);
}

/// A controller whose frames at full quality took `full_s` and at one sample per pixel
/// `single_sample_s`, both very slow: down at once, first to one sample per pixel without a
/// trial, then to three quarters of the pixels, whose first frame (0.9 s, the next interval) is
/// left out.
fn trying_three_quarters(full_s: f64, single_sample_s: f64) -> QualityControl {
    let mut control = QualityControl::default();
    assert_eq!(control.update(full_s, true), FULL);
    assert_eq!(control.update(full_s, true), lowered(1.0));
    assert_eq!(control.update(single_sample_s, true), lowered(0.75));
    assert_eq!(control.update(0.9, true), lowered(0.75));
    assert_eq!(control.trials().count(), 0);
    control
}

#[test]
fn a_trial_cut_by_a_still_picture_leaves_out_the_frame_that_resizes_the_view() {
    let mut control = trying_three_quarters(0.42, 0.22);
    for _ in 0..2 {
        assert_eq!(control.update(0.1325, true), lowered(0.75));
    }
    assert_eq!(control.update(0.1325, false), FULL);
    assert_eq!(control.update(5.0, true), lowered(0.75));
    // Back at the step tried: its first frame resizes the view again and is left out too
    // (counted, it would end the trial a frame early).
    assert_eq!(control.update(0.9, true), lowered(0.75));
    for _ in 2..TRIAL_FRAMES - 1 {
        assert_eq!(control.update(0.1325, true), lowered(0.75));
    }
    assert_eq!(control.trials().count(), 0);
    control.update(0.1325, true);
    let trials: Vec<_> = control.trials().collect();
    assert_eq!(trials.len(), 1);
    assert_trial(trials[0], 0.75, 0.22, 0.1325, true);
}

#[test]
fn a_slow_frame_or_two_after_the_step_does_not_hide_that_it_pays() {
    let mut control = trying_three_quarters(0.3, 0.25);
    // Two more slow frames, then the step's own pace, a fifth faster than 0.25 s: the trial's
    // mean (0.267 s) would be slower than the step above, its median is 0.2 s.
    let mut trial_s = vec![0.4, 0.4];
    trial_s.resize(TRIAL_FRAMES, 0.2);
    for interval_s in trial_s {
        control.update(interval_s, true);
    }
    let trials: Vec<_> = control.trials().collect();
    assert_eq!(trials.len(), 1);
    assert_trial(trials[0], 0.75, 0.25, 0.2, true);
}
