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
    for (args, mentions) in cases {
        let output = orthoglide(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.contains(mentions),
            "{args:?}: '{mentions}' not in {stderr}"
        );
        assert!(
            !out.exists() && !dir.join("x.jpg").exists() && !dir.join("f").exists(),
            "{args:?} wrote output"
        );
    }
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
