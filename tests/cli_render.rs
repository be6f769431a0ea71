//! `orthoglide render` and `orthoglide chart` through the binary, on the software adapter.

mod common;
#[path = "cli_render/refusals.rs"]
mod refusals;

use std::path::Path;
use std::process::Command;

use common::{orthoglide, scratch_dir};

fn succeed(args: &[&str]) {
    let output = orthoglide(args);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn load(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|err| panic!("{}: {err}", path.display()))
        .to_rgba8()
}

/// Distinct colours in a frame: a blank or flat frame has a handful.
fn colour_count(image: &image::RgbaImage) -> usize {
    let mut colours: Vec<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    colours.len()
}

#[test]
fn default_frame_and_chart_are_drawn() {
    let dir = scratch_dir("default");
    let (frame, chart) = (dir.join("frame.png"), dir.join("chart.png"));
    succeed(&[
        "render",
        "--out",
        frame.to_str().unwrap(),
        "--chart",
        chart.to_str().unwrap(),
    ]);
    let image = load(&frame);
    assert_eq!(image.dimensions(), (1280, 720));
    assert!(colour_count(&image) > 500, "the frame looks blank");
    // A corner shows the background, sRGB-encoded exactly as the palette says.
    let corner = image.get_pixel(1270, 10).0;
    let background = orthoglide::scene::palette::BACKGROUND;
    assert_eq!(corner, [background.r, background.g, background.b, 255]);
    let chart = load(&chart);
    assert_eq!(chart.dimensions(), (1280, 720));
    assert!(colour_count(&chart) > 50);
}

#[test]
fn an_animation_has_evenly_spaced_distinct_frames() {
    let dir = scratch_dir("frames");
    let frames = dir.join("frames");
    succeed(&[
        "render",
        "--frames",
        "3",
        "--out-dir",
        frames.to_str().unwrap(),
        "--width",
        "320",
        "--height",
        "180",
    ]);
    let names: Vec<String> = {
        let mut names: Vec<_> = std::fs::read_dir(&frames)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        names
    };
    assert_eq!(
        names,
        ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
    );
    let images: Vec<_> = names.iter().map(|n| load(&frames.join(n))).collect();
    assert!(images.iter().all(|i| i.dimensions() == (320, 180)));
    assert_ne!(
        images[0], images[1],
        "the robot did not move between frames"
    );
    assert_ne!(images[1], images[2]);
}

#[test]
fn chart_subcommand_writes_the_comparison() {
    let dir = scratch_dir("chart");
    let out = dir.join("c.png");
    succeed(&[
        "chart",
        "--to",
        "0.05,-0.05,0.05",
        "--width",
        "640",
        "--height",
        "360",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(load(&out).dimensions(), (640, 360));
}

/// 0.8 s of motion played at half speed (1.6 s), in small frames: what the animation tests time.
const SHORT_ANIMATION: &[&str] = &[
    "--speed",
    "0.5",
    "--duration",
    "0.8",
    "--width",
    "160",
    "--height",
    "90",
];

#[test]
fn a_gif_has_the_frames_asked_for_timed_to_the_motion() {
    use image::AnimationDecoder;
    let dir = scratch_dir("gif");
    let gif = dir.join("motion.gif");
    succeed(
        &[
            &["render", "--frames", "7", "--gif", gif.to_str().unwrap()],
            SHORT_ANIMATION,
        ]
        .concat(),
    );
    let file = std::io::BufReader::new(std::fs::File::open(&gif).unwrap());
    let frames = image::codecs::gif::GifDecoder::new(file)
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 7);
    let total_ms: f64 = frames
        .iter()
        .map(|f| {
            let (numerator, denominator) = f.delay().numer_denom_ms();
            f64::from(numerator) / f64::from(denominator)
        })
        .sum();
    // 0.8 s of motion at half speed plays for 1.6 s.
    assert!((total_ms - 1600.0).abs() <= 10.0, "{total_ms} ms");
    assert_eq!(frames[0].buffer().dimensions(), (160, 90));
    // Only the GIF was asked for.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn an_apng_holds_the_still_frames_timed_to_the_motion() {
    let dir = scratch_dir("apng");
    let (apng, stills) = (dir.join("motion.png"), dir.join("frames"));
    let (apng_arg, stills_arg) = (apng.to_str().unwrap(), stills.to_str().unwrap());
    let frames = [
        "render",
        "--frames",
        "7",
        "--apng",
        apng_arg,
        "--out-dir",
        stills_arg,
    ];
    succeed(&[&frames[..], SHORT_ANIMATION].concat());
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&apng).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let control = reader.info().animation_control.expect("an acTL chunk");
    assert_eq!((control.num_frames, control.num_plays), (7, 0));
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    let mut total_ms = 0.0;
    for index in 0..7 {
        let frame = reader.next_frame(&mut buffer).unwrap();
        assert_eq!((frame.width, frame.height), (160, 90));
        let timing = reader.info().frame_control.expect("an fcTL chunk");
        total_ms += 1000.0 * f64::from(timing.delay_num) / f64::from(timing.delay_den);
        // Every frame is the still PNG of the same instant, pixel for pixel.
        let still = image::open(stills.join(format!("frame_{index:04}.png")))
            .unwrap()
            .to_rgba8();
        assert!(
            buffer[..frame.buffer_size()] == *still.as_raw(),
            "frame {index}"
        );
    }
    // 0.8 s of motion at half speed plays for 1.6 s, to the millisecond.
    assert!((total_ms - 1600.0).abs() < 1e-9, "{total_ms} ms");
}

#[test]
fn a_shared_link_renders_its_state() {
    let dir = scratch_dir("state");
    let (frame, chart) = (dir.join("link.png"), dir.join("link_chart.png"));
    let link = "http://127.0.0.1:8080/?to=0.05,-0.06,0.04&duration=0.8&case2=com-line/s-curve:0.3&t=0.2&az=120&el=35&dist=0.9&workspace=0";
    succeed(&[
        "render",
        "--state",
        link,
        "--out",
        frame.to_str().unwrap(),
        "--width",
        "320",
        "--height",
        "180",
    ]);
    succeed(&[
        "chart",
        "--state",
        link,
        "--out",
        chart.to_str().unwrap(),
        "--width",
        "320",
        "--height",
        "180",
    ]);
    assert_eq!(load(&frame).dimensions(), (320, 180));
    // The same frame as the flags that spell the link out.
    let spelled = dir.join("spelled.png");
    succeed(&[
        "render",
        "--to",
        "0.05,-0.06,0.04",
        "--duration",
        "0.8",
        "--case",
        "platform-line/quintic",
        "--case",
        "com-line/s-curve:0.3",
        "--time",
        "0.2",
        "--azimuth",
        "120",
        "--elevation",
        "35",
        "--distance",
        "0.9",
        "--no-workspace",
        "--out",
        spelled.to_str().unwrap(),
        "--width",
        "320",
        "--height",
        "180",
    ]);
    assert_eq!(
        load(&frame),
        load(&spelled),
        "the link and its flags draw the same frame"
    );
}

#[test]
fn no_adapter_says_what_to_install() {
    let dir = scratch_dir("no-adapter");
    let out = dir.join("x.png");
    // No Metal on Linux: no adapter at all.
    let output = Command::new(env!("CARGO_BIN_EXE_orthoglide"))
        .args(["render", "--out", out.to_str().unwrap()])
        .env("WGPU_BACKEND", "metal")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("mesa-vulkan-drivers"), "{stderr}");
    assert!(!out.exists());
}
