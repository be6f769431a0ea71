//! `orthoglide render` and `orthoglide chart` through the binary, on the software adapter.

mod common;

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

/// Each command exits 2 with one line that mentions its text, and writes nothing into `dir`.
fn expect_refusals(dir: &Path, cases: Vec<(Vec<&str>, &str)>) {
    for (args, mentions) in cases {
        let output = orthoglide(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.contains(mentions),
            "{args:?}: '{mentions}' not in {stderr}"
        );
        let written: Vec<_> = std::fs::read_dir(dir).unwrap().collect();
        assert!(written.is_empty(), "{args:?} wrote {written:?}");
    }
}

#[test]
fn bad_gif_and_state_inputs_exit_2_and_write_nothing() {
    let dir = scratch_dir("bad-gif-state");
    let out_path = dir.join("x.png");
    let out_arg = out_path.to_str().unwrap();
    let gif_path = dir.join("x.gif");
    let gif = gif_path.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["render", "--frames", "3"],
            "--out-dir DIR, --gif FILE.gif or --apng FILE.png",
        ),
        (vec!["render", "--frames", "3", "--apng", gif], "--apng"),
        (vec!["render", "--apng", out_arg], "--frames"),
        (
            vec![
                "render",
                "--frames",
                "500",
                "--apng",
                out_arg,
                "--duration",
                "0.1",
            ],
            "at most 100 frames",
        ),
        (
            vec![
                "render",
                "--frames",
                "1",
                "--apng",
                out_arg,
                "--duration",
                "8",
                "--speed",
                "0.1",
            ],
            "80.0 s",
        ),
        (
            vec!["render", "--frames", "3", "--gif", out_arg],
            "must end in .gif",
        ),
        (
            vec!["render", "--frames", "3", "--gif", gif, "--speed", "0"],
            "--speed 0",
        ),
        (vec!["render", "--gif", gif], "--frames"),
        (
            vec![
                "render",
                "--frames",
                "500",
                "--gif",
                gif,
                "--duration",
                "0.1",
            ],
            "at most 10 frames",
        ),
        (
            vec![
                "render",
                "--frames",
                "2000",
                "--gif",
                gif,
                "--duration",
                "100",
                "--width",
                "4000",
                "--height",
                "4000",
            ],
            "GB",
        ),
        (
            vec!["render", "--state", "to=abc&duration=1", "--out", out_arg],
            "--state: 'to'",
        ),
        (
            vec!["render", "--state", "zzz=1", "--out", out_arg],
            "--state: 'zzz': unknown key",
        ),
        (
            vec!["render", "--state", "to=0.3,0.3,0.3", "--out", out_arg],
            "--to",
        ),
        (
            vec!["chart", "--state", "duration=0", "--out", out_arg],
            "--state: 'duration'",
        ),
        (
            vec![
                "render", "--state", "to=0,0,0", "--to", "0,0,0", "--out", out_arg,
            ],
            "cannot be used with",
        ),
    ];
    expect_refusals(&dir, cases);
}

#[test]
fn bad_inputs_exit_2_and_write_nothing() {
    let dir = scratch_dir("bad");
    let out = dir.join("x.png");
    let out_arg = out.to_str().unwrap();
    let (jpg, frames_dir, txt) = (dir.join("x.jpg"), dir.join("f"), dir.join("c.txt"));
    let (jpg, frames_dir, txt) = (
        jpg.to_str().unwrap(),
        frames_dir.to_str().unwrap(),
        txt.to_str().unwrap(),
    );
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["render", "--time", "5", "--out", out_arg], "--time"),
        (vec!["render", "--time", "nan", "--out", out_arg], "--time"),
        (vec!["render", "--time", "-0.1", "--out", out_arg], "--time"),
        (vec!["render", "--width", "0", "--out", out_arg], "--width"),
        (
            vec!["render", "--height", "100000", "--out", out_arg],
            "--height",
        ),
        (vec!["render", "--width", "-5", "--out", out_arg], "--width"),
        (
            vec!["render", "--elevation", "95", "--out", out_arg],
            "elevation",
        ),
        (
            vec!["render", "--distance", "-1", "--out", out_arg],
            "distance",
        ),
        (
            vec!["render", "--azimuth", "inf", "--out", out_arg],
            "finite",
        ),
        (
            vec!["render", "--to", "0.3,0.3,0.3", "--out", out_arg],
            "--to",
        ),
        (vec!["render", "--out", jpg], ".png"),
        (
            vec!["render", "--frames", "0", "--out-dir", frames_dir],
            "--frames",
        ),
        (vec!["render"], "--out"),
        (vec!["chart", "--out", txt], ".png"),
    ];
    expect_refusals(&dir, cases);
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
