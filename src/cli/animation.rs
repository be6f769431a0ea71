//! Animations of a motion (GIF, APNG): the same frames as the PNG sequence, evenly timed.

use std::path::Path;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};

use super::{CliError, output};

/// The animated formats `render` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Format {
    /// 256 colours a frame, delays in whole centiseconds; plays everywhere.
    Gif,
    /// Full colour (the frames exactly as the PNGs), delays in milliseconds.
    Apng,
}

impl Format {
    /// The smallest step of a frame delay.
    fn tick_ms(self) -> u32 {
        match self {
            Format::Gif => 10,
            Format::Apng => 1,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Format::Gif => "GIF",
            Format::Apng => "APNG",
        }
    }
}

/// The encoder's quantiser speed: 1 is best, 30 fastest; 10 keeps a 60-frame slide quick.
const QUANTISER_SPEED: i32 = 10;

/// The frames wait in memory until the animation is encoded; past this a typo would exhaust it.
const MAX_FRAME_BYTES: u64 = 2 << 30;

/// An APNG delay is a fraction of 16-bit terms; in milliseconds that is at most 65.535 s.
const MAX_APNG_DELAY_MS: u32 = u16::MAX as u32;

/// Refuses an animation that would need frames shorter than its tick, longer than it can say,
/// or too much memory.
pub(super) fn check(
    format: Format,
    frames: usize,
    duration_s: f64,
    speed: f64,
    size_px: [u32; 2],
) -> Result<(), CliError> {
    let (tick_ms, name) = (format.tick_ms(), format.name());
    let ticks = (duration_s / speed * 1000.0 / f64::from(tick_ms)).round();
    if frames as f64 > ticks {
        return Err(CliError(format!(
            "--frames {frames}: a{} {name} playing {:.3} s holds at most {ticks} frames (one per {tick_ms} ms)",
            if format == Format::Apng { "n" } else { "" },
            duration_s / speed
        )));
    }
    if format == Format::Apng {
        let longest_ms = frame_delays_ms(format, duration_s, speed, frames)
            .into_iter()
            .max()
            .unwrap_or(0);
        if longest_ms > MAX_APNG_DELAY_MS {
            return Err(CliError(format!(
                "--frames {frames}: each APNG frame would last {:.1} s, longer than the 65.5 s an APNG frame can; use more frames or a higher --speed",
                f64::from(longest_ms) / 1000.0
            )));
        }
    }
    let bytes = frames as u64 * u64::from(size_px[0]) * u64::from(size_px[1]) * 4;
    if bytes > MAX_FRAME_BYTES {
        return Err(CliError(format!(
            "--frames {frames} at {}x{}: the {name}'s frames would take {:.1} GB; use fewer frames or a smaller --width/--height",
            size_px[0],
            size_px[1],
            bytes as f64 / 1e9
        )));
    }
    Ok(())
}

/// Each frame's delay in milliseconds, whole ticks of the format that add up to
/// `duration_s / speed` (rounded to a tick), so the animation plays the motion in real time at
/// `speed`.
pub(super) fn frame_delays_ms(
    format: Format,
    duration_s: f64,
    speed: f64,
    frames: usize,
) -> Vec<u32> {
    let tick_ms = format.tick_ms();
    let total_ticks = (duration_s / speed * 1000.0 / f64::from(tick_ms)).round();
    let boundary = |k: usize| (total_ticks * k as f64 / frames as f64).round() as u32;
    (0..frames)
        .map(|k| (boundary(k + 1) - boundary(k)) * tick_ms)
        .collect()
}

/// Writes the frames as a looping APNG, marked as sRGB (which the frames are), whole or not at
/// all.
pub(super) fn save_apng(
    path: &Path,
    frames: &[RgbaImage],
    delays_ms: &[u32],
) -> Result<(), CliError> {
    let Some(first) = frames.first() else {
        return Err(CliError("--apng: no frames to write".into()));
    };
    let fail = |err: png::EncodingError| CliError(format!("APNG encoding failed: {err}"));
    output::write_atomically(path, |out| {
        let mut encoder = png::Encoder::new(out, first.width(), first.height());
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        // 0 plays: loop forever, like the GIF.
        encoder.set_animated(frames.len() as u32, 0).map_err(fail)?;
        let mut writer = encoder.write_header().map_err(fail)?;
        for (image, &delay_ms) in frames.iter().zip(delays_ms) {
            // check() kept every delay within 16 bits.
            let delay_ms = u16::try_from(delay_ms).unwrap_or(u16::MAX);
            writer.set_frame_delay(delay_ms, 1000).map_err(fail)?;
            writer.write_image_data(image.as_raw()).map_err(fail)?;
        }
        writer.finish().map_err(fail)
    })
}

/// Writes the frames as a looping GIF, whole or not at all.
pub(super) fn save_gif(
    path: &Path,
    frames: &[RgbaImage],
    delays_ms: &[u32],
) -> Result<(), CliError> {
    output::write_atomically(path, |out| {
        let mut encoder = GifEncoder::new_with_speed(out, QUANTISER_SPEED);
        let fail = |err: image::ImageError| CliError(format!("GIF encoding failed: {err}"));
        encoder.set_repeat(Repeat::Infinite).map_err(fail)?;
        for (image, &delay_ms) in frames.iter().zip(delays_ms) {
            let frame =
                Frame::from_parts(image.clone(), 0, 0, Delay::from_numer_denom_ms(delay_ms, 1));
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
            for format in [Format::Gif, Format::Apng] {
                let tick = format.tick_ms();
                let delays = frame_delays_ms(format, duration, speed, frames);
                assert_eq!(delays.len(), frames);
                assert!(delays.iter().all(|d| d % tick == 0));
                let total: u32 = delays.iter().sum();
                let expected = (duration / speed * 1000.0).round() as u32;
                assert!(
                    total.abs_diff(expected) <= tick / 2,
                    "{total} vs {expected}"
                );
                let (least, most) = (delays.iter().min().unwrap(), delays.iter().max().unwrap());
                assert!(most - least <= tick, "even timing: {delays:?}");
            }
        }
    }
}
