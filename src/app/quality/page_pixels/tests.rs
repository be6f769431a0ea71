//! When the page draws fewer pixels than the screen has and when the screen's again, on
//! frames whose facts the tests set out one by one.

use super::*;

/// A frame of playback (or not) at the lowest quality or not, at the screen's pixels.
fn frame(interval_s: f64, counts: bool, view_at_lowest: bool, ratio: f32) -> PageFrame {
    PageFrame {
        interval_s,
        counts,
        view_at_lowest,
        px_per_css_px: ratio,
        at_fewer: false,
        now_s: 0.0,
        moving: counts,
        pressed: false,
        may_change: true,
    }
}

/// Feeds `frames` counted frames at the lowest quality; the changes asked for.
fn run(pixels: &mut PagePixels, interval_s: f64, frames: usize, ratio: f32) -> Vec<f32> {
    (0..frames)
        .filter_map(|_| pixels.update(frame(interval_s, true, true, ratio)))
        .map(|change| match change {
            PageDensity::Fewer(ratio) => ratio,
            PageDensity::Screen => f32::NAN,
        })
        .collect()
}

#[test]
fn a_dense_screen_switches_after_four_very_slow_frames_and_asks_once_only() {
    let mut pixels = PagePixels::default();
    // The first counted frame follows others: its interval is not a frame of playback's.
    assert_eq!(run(&mut pixels, 1.0, 4, 2.0), Vec::<f32>::new());
    assert_eq!(
        pixels.update(frame(1.0, true, true, 2.0)),
        Some(PageDensity::Fewer(1.0))
    );
    // The switch did not come off: still slow and dense, but not asked again, and not
    // noted.
    assert_eq!(run(&mut pixels, 1.0, 20, 2.0), Vec::<f32>::new());
    assert_eq!(pixels.switched_from(), None, "noted only once it came off");
    // Once the page is seen at fewer pixels, the screen's ratio when it was asked is noted.
    let switched = PageFrame {
        px_per_css_px: 1.0,
        at_fewer: true,
        ..frame(1.0, true, true, 2.0)
    };
    assert_eq!(pixels.update(switched), None);
    assert_eq!(
        pixels.switched_from(),
        Some(2.0),
        "the screen's, not the page's"
    );
}

#[test]
fn a_plain_or_zoomed_screen_never_switches_however_slow() {
    for ratio in [1.0, 1.1, 1.25, 1.49] {
        let mut pixels = PagePixels::default();
        assert!(run(&mut pixels, 2.0, 50, ratio).is_empty(), "{ratio}");
    }
    let mut pixels = PagePixels::default();
    assert_eq!(run(&mut pixels, 2.0, 5, 1.5), [1.0]);
}

#[test]
fn only_very_slow_counted_frames_at_the_lowest_quality_count() {
    // 7 frames a second: slow, not very slow.
    let mut pixels = PagePixels::default();
    assert!(run(&mut pixels, 1.0 / 7.0, 50, 3.0).is_empty());
    // While the 3D view can still step down, it does that first; and frames that do not
    // count (a drag, a hidden page, a recording) never add up.
    for (counts, view_at_lowest) in [(true, false), (false, true)] {
        let mut pixels = PagePixels::default();
        for _ in 0..50 {
            let asked = pixels.update(frame(1.0, counts, view_at_lowest, 3.0));
            assert_eq!(asked, None, "counts {counts}, at lowest {view_at_lowest}");
        }
    }
    // A frame that does not count between slow ones breaks the streak, as a faster one does.
    let mut pixels = PagePixels::default();
    for _ in 0..10 {
        for _ in 0..3 {
            assert_eq!(pixels.update(frame(1.0, true, true, 2.0)), None);
        }
        assert_eq!(pixels.update(frame(1.0, false, true, 2.0)), None);
    }
    let mut pixels = PagePixels::default();
    for _ in 0..10 {
        for interval_s in [1.0, 1.0, 1.0, 1.0 / 30.0] {
            assert_eq!(pixels.update(frame(interval_s, true, true, 2.0)), None);
        }
    }
}

/// A frame of a page that switched from a 2x screen, drawn at fewer pixels or not.
fn after_switch(now_s: f64, at_fewer: bool, moving: bool, pressed: bool) -> PageFrame {
    PageFrame {
        now_s,
        moving,
        pressed,
        at_fewer,
        px_per_css_px: if at_fewer { 1.0 } else { 2.0 },
        ..frame(0.05, false, true, 2.0)
    }
}

/// A page seen at fewer pixels after its first switch, at 0 s.
fn switched_page() -> PagePixels {
    let mut pixels = PagePixels::default();
    assert_eq!(run(&mut pixels, 1.0, 5, 2.0), [1.0]);
    assert_eq!(pixels.update(after_switch(0.0, true, true, false)), None);
    assert_eq!(pixels.switched_from(), Some(2.0));
    pixels
}

const STILL_S: f64 = RESTORE_AFTER_STILL_S;

#[test]
fn a_switched_page_takes_the_screens_pixels_back_once_still_and_leaves_them_when_moving() {
    let mut pixels = switched_page();
    // Playing at fewer pixels: nothing to change, nothing due.
    for step in 0..20 {
        let now_s = 0.25 * f64::from(step);
        assert_eq!(pixels.update(after_switch(now_s, true, true, false)), None);
        assert_eq!(pixels.restore_due_in_s(now_s), None);
    }
    // Paused at 5 s: still, but not yet for long enough.
    let paused_s = 5.0;
    for still_s in [0.0, 0.5, 1.0, STILL_S - 0.01] {
        let now_s = paused_s + still_s;
        assert_eq!(pixels.update(after_switch(now_s, true, false, false)), None);
        let due_s = pixels.restore_due_in_s(now_s).expect("due");
        assert!(
            (due_s - (STILL_S - still_s)).abs() < 1e-9,
            "{now_s}: {due_s}"
        );
    }
    let restored_s = paused_s + STILL_S;
    assert_eq!(
        pixels.update(after_switch(restored_s, true, false, false)),
        Some(PageDensity::Screen)
    );
    // Not asked again while the change comes, nor due once it has.
    let coming = after_switch(restored_s + 0.1, true, false, false);
    assert_eq!(pixels.update(coming), None);
    let come_s = restored_s + 1.0;
    assert_eq!(
        pixels.update(after_switch(come_s, false, false, false)),
        None
    );
    assert_eq!(pixels.restore_due_in_s(come_s), None);
    // A press alone (a click on a button) keeps the screen's pixels; a drag or playback
    // goes back to fewer at once, without four slow frames.
    let pressed_s = restored_s + 1.5;
    assert_eq!(
        pixels.update(after_switch(pressed_s, false, false, true)),
        None
    );
    assert_eq!(
        pixels.update(after_switch(pressed_s + 0.1, false, true, true)),
        Some(PageDensity::Fewer(1.0))
    );
    let coming = after_switch(pressed_s + 0.2, false, true, true);
    assert_eq!(pixels.update(coming), None);
    // Released: still from then on, back at the screen's pixels a still moment later.
    let released_s = pressed_s + 0.5;
    assert_eq!(
        pixels.update(after_switch(released_s, true, false, false)),
        None
    );
    let almost_s = released_s + STILL_S - 0.1;
    assert_eq!(
        pixels.update(after_switch(almost_s, true, false, false)),
        None
    );
    assert_eq!(
        pixels.update(after_switch(released_s + STILL_S, true, false, false)),
        Some(PageDensity::Screen)
    );
}

#[test]
fn a_press_a_hidden_page_or_a_recording_holds_the_pixels_as_they_are() {
    let mut pixels = switched_page();
    // Held down for minutes (a press that never became a drag): no restore.
    for step in 0..100 {
        let now_s = f64::from(step);
        assert_eq!(pixels.update(after_switch(now_s, true, false, true)), None);
        assert_eq!(pixels.restore_due_in_s(now_s), None);
    }
    // Released at 100 s, then still past the restore's time, but hidden or recording:
    // nothing asked and no frame due, where the same frames on a page that may change ask
    // for the screen's pixels.
    let at_fewer_still = |now_s, may_change| PageFrame {
        may_change,
        ..after_switch(now_s, true, false, false)
    };
    let mut held = pixels.clone();
    for (now_s, asked) in [
        (100.0, None),
        (100.0 + STILL_S + 1.0, Some(PageDensity::Screen)),
    ] {
        assert_eq!(pixels.update(at_fewer_still(now_s, true)), asked, "{now_s}");
        assert_eq!(held.update(at_fewer_still(now_s, false)), None, "{now_s}");
        assert_eq!(held.restore_due_in_s(now_s), None, "no frame loop: {now_s}");
    }
    // Nor does playback there take the page to fewer pixels.
    let mut held = switched_page();
    let restored = PageFrame {
        may_change: false,
        ..after_switch(300.0, false, true, false)
    };
    assert_eq!(held.update(restored), None);
    let mut free = switched_page();
    let restored = after_switch(300.0, false, true, false);
    assert_eq!(free.update(restored), Some(PageDensity::Fewer(1.0)));
    // A page that never switched never restores, however still.
    let mut pixels = PagePixels::default();
    for step in 0..10 {
        let now_s = 10.0 * f64::from(step);
        assert_eq!(
            pixels.update(after_switch(now_s, false, false, false)),
            None
        );
        assert_eq!(pixels.restore_due_in_s(now_s), None);
    }
}

#[test]
fn a_refused_change_is_asked_again_every_two_seconds_not_every_frame() {
    let mut pixels = switched_page();
    // The page stays at fewer pixels whatever is asked: the still picture's restore is
    // asked once it is due, then every two seconds, not on the frames between.
    let asked: Vec<f64> = (0..=(4.0 * (STILL_S + 5.0)) as u32)
        .map(|step| 0.25 * f64::from(step))
        .filter(|&now_s| {
            pixels
                .update(after_switch(now_s, true, false, false))
                .is_some()
        })
        .collect();
    assert_eq!(asked, [STILL_S, STILL_S + 2.0, STILL_S + 4.0]);
    // A frame is asked for when the next try is due, not before (no frame loop).
    let due_s = pixels.restore_due_in_s(STILL_S + 5.0).expect("still due");
    assert!((due_s - 1.0).abs() < 1e-9, "{due_s}");
}

#[test]
fn a_screen_whose_ratio_changed_is_not_asked_to_restore_once_restored() {
    // Switched on a 2x screen, then moved to a 1x one and restored there: the page's
    // ratio is below the one noted, but it is at the screen's pixels, and stays there.
    let mut pixels = switched_page();
    let on_plain_screen = |now_s| PageFrame {
        px_per_css_px: 1.0,
        ..after_switch(now_s, false, false, false)
    };
    for step in 0..100 {
        let now_s = 1.0 + f64::from(step);
        assert_eq!(pixels.update(on_plain_screen(now_s)), None, "{now_s}");
        assert_eq!(pixels.restore_due_in_s(now_s), None, "{now_s}");
    }
}
