//! Animated GIFs of a motion: the same frames as the PNG sequence, evenly timed.

use std::path::Path;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};

use super::{CliError, output};

/// GIF delays are whole centiseconds.
const TICK_MS: u32 = 10;
/// The encoder's quantiser speed: 1 is best, 30 fastest; 10 keeps a 60-frame slide quick.
const QUANTISER_SPEED: i32 = 10;

/// The frames wait in memory until the GIF is encoded; past this a typo would exhaust it.
const MAX_FRAME_BYTES: u64 = 2 << 30;

/// Refuses a GIF that would need frames shorter than a centisecond or too much memory.
pub(super) fn check(
    frames: usize,
    duration_s: f64,
    speed: f64,
    size_px: [u32; 2],
) -> Result<(), CliError> {
    let ticks = (duration_s / speed * 1000.0 / f64::from(TICK_MS)).round();
    if frames as f64 > ticks {
        return Err(CliError(format!(
            "--frames {frames}: a GIF playing {:.2} s holds at most {ticks} frames (one a centisecond)",
            duration_s / speed
        )));
    }
    let bytes = frames as u64 * u64::from(size_px[0]) * u64::from(size_px[1]) * 4;
    if bytes > MAX_FRAME_BYTES {
        return Err(CliError(format!(
            "--frames {frames} at {}x{}: the GIF's frames would take {:.1} GB; use fewer frames or a smaller --width/--height",
            size_px[0],
            size_px[1],
            bytes as f64 / 1e9
        )));
    }
    Ok(())
}

/// Each frame's delay in milliseconds, whole centiseconds that add up to `duration_s / speed`
/// (rounded to a centisecond), so the animation plays the motion in real time at `speed`.
pub(super) fn frame_delays_ms(duration_s: f64, speed: f64, frames: usize) -> Vec<u32> {
    let total_ticks = (duration_s / speed * 1000.0 / f64::from(TICK_MS)).round();
    let boundary = |k: usize| (total_ticks * k as f64 / frames as f64).round() as u32;
    (0..frames)
        .map(|k| (boundary(k + 1) - boundary(k)) * TICK_MS)
        .collect()
}

/// Writes the frames as a looping GIF, whole or not at all.
pub(super) fn save_gif(
    path: &Path,
    frames: Vec<RgbaImage>,
    delays_ms: &[u32],
) -> Result<(), CliError> {
    output::write_atomically(path, |out| {
        let mut encoder = GifEncoder::new_with_speed(out, QUANTISER_SPEED);
        let fail = |err: image::ImageError| CliError(format!("GIF encoding failed: {err}"));
        encoder.set_repeat(Repeat::Infinite).map_err(fail)?;
        for (image, &delay_ms) in frames.into_iter().zip(delays_ms) {
            let frame = Frame::from_parts(image, 0, 0, Delay::from_numer_denom_ms(delay_ms, 1));
            encoder.encode_frame(frame).map_err(fail)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_are_centiseconds_that_add_up_to_the_motion() {
        for (duration, speed, frames) in
            [(1.0, 1.0, 60), (0.8, 0.5, 7), (3.0, 2.0, 1), (1.0, 1.0, 33)]
        {
            let delays = frame_delays_ms(duration, speed, frames);
            assert_eq!(delays.len(), frames);
            assert!(delays.iter().all(|d| d % TICK_MS == 0));
            let total: u32 = delays.iter().sum();
            let expected = (duration / speed * 1000.0).round() as u32;
            assert!(
                total.abs_diff(expected) <= TICK_MS / 2,
                "{total} vs {expected}"
            );
            let (least, most) = (delays.iter().min().unwrap(), delays.iter().max().unwrap());
            assert!(most - least <= TICK_MS, "even timing: {delays:?}");
        }
    }
}
