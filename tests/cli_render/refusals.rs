//! `render` and `chart` refuse bad input: exit 2, one line naming the bad value, nothing
//! written.

use std::path::Path;

use crate::common::{orthoglide, scratch_dir};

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
