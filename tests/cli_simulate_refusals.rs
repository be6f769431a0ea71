//! `orthoglide simulate`'s bad-input contract: every bad flag and config exits 2 with one line
//! naming the bad value, and writes nothing.

mod common;

use std::path::Path;

use common::{expect_refusal, scratch_dir};

/// Runs `simulate` with each set of extra arguments and expects its refusal.
fn expect_refusals(out: &Path, cases: Vec<(Vec<&str>, &str)>) {
    let out_arg = out.to_str().unwrap();
    for (extra, mentions) in cases {
        let mut args = vec!["simulate", "--out", out_arg];
        args.extend(extra);
        expect_refusal(&args, mentions, out);
    }
}

#[test]
fn bad_flags_exit_2_with_one_line_and_no_output_file() {
    let dir = scratch_dir("bad-flags");
    let out = dir.join("never.json");
    let paper_to = "-0.1,0.07,-0.11";
    expect_refusals(
        &out,
        vec![
            (vec!["--to", "0.5,0.5,0.5"], "--to"),
            (vec!["--from", "0,0.3,0.2", "--to", paper_to], "--from"),
            (vec!["--to", "0.15,0.15,0.15"], "parallel singularity"),
            (vec!["--to", "NaN,0,0"], "NaN"),
            (vec!["--to", "inf,0,0"], "inf"),
            (vec!["--to", "0,0"], "got 2"),
            (vec!["--to", "0,0,0,0"], "got 4"),
            (vec!["--to", "a,b,c"], "'a'"),
            (vec!["--to", paper_to, "--duration", "0"], "--duration"),
            (vec!["--to", paper_to, "--duration", "-1"], "--duration"),
            (vec!["--to", paper_to, "--duration", "nan"], "--duration"),
            (vec!["--to", paper_to, "--samples", "1"], "--samples"),
            (
                vec!["--to", paper_to, "--samples", "100000000000"],
                "--samples",
            ),
            (
                vec!["--to", paper_to, "--duration", "1e-300"],
                "--duration 1e-300: must lie in [0.001, 10000] s",
            ),
            (vec!["--to", paper_to, "--samples", "-3"], "--samples"),
            (
                vec!["--to", paper_to, "--case", "com-line/linear"],
                "linear",
            ),
            (
                vec!["--to", paper_to, "--case", "sideways/quintic"],
                "sideways",
            ),
            (vec!["--to", paper_to, "--format", "yaml"], "yaml"),
            (
                vec![
                    "--from",
                    "-0.219,-0.176,-0.215",
                    "--to",
                    "-0.216,0.043,-0.197",
                    "--samples",
                    "101",
                ],
                "sample",
            ),
            (vec![], "--to"),
        ],
    );
    // A folder that does not exist: refused, nothing created.
    let nowhere = dir.join("no/such/dir/out.json");
    expect_refusal(
        &[
            "simulate",
            "--to",
            paper_to,
            "--out",
            nowhere.to_str().unwrap(),
        ],
        "--out",
        &nowhere,
    );
}

#[test]
fn bad_configs_exit_2_naming_the_key_and_write_nothing() {
    let dir = scratch_dir("bad-configs");
    let out = dir.join("never.json");
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let configs = [
        ("zero.toml", "[masses]\nleg_kg = 0\n", "masses.leg_kg"),
        (
            "negative.toml",
            "[masses]\nslider_kg = -0.2\n",
            "masses.slider_kg",
        ),
        (
            "fraction.toml",
            "[mass_centres]\nslider_fraction = 1.2\n",
            "mass_centres.slider_fraction",
        ),
        (
            "huge.toml",
            "[geometry]\nleg_length_m = 1e300\n",
            "geometry.leg_length_m = 1e300 is invalid: must lie in (0, 100] m",
        ),
        (
            "malformed.toml",
            "[geometry\nleg_length_m = 0.31\n",
            "malformed TOML",
        ),
        (
            "gravity.toml",
            "[environment]\ngravity_mps2 = [0.0, 0.0, -1e4]\n",
            "environment.gravity_mps2 = -10000 is invalid: must lie in [-100, 100] m/s^2",
        ),
        (
            "nan.toml",
            "[environment]\ngravity_mps2 = [nan, 0.0, 0.0]\n",
            "environment.gravity_mps2 = NaN",
        ),
    ];
    let paths: Vec<(String, &str)> = configs
        .iter()
        .map(|(name, text, mentions)| (write(name, text), *mentions))
        .collect();
    let missing = dir.join("absent.toml");
    let mut cases: Vec<(Vec<&str>, &str)> = paths
        .iter()
        .map(|(path, mentions)| {
            (
                vec!["--to", "-0.1,0.07,-0.11", "--config", path.as_str()],
                *mentions,
            )
        })
        .collect();
    cases.push((
        vec![
            "--to",
            "-0.1,0.07,-0.11",
            "--config",
            missing.to_str().unwrap(),
        ],
        "absent.toml",
    ));
    expect_refusals(&out, cases);
}
