//! `orthoglide simulate` through the binary: its table, JSON and CSV (the bad-input contract is
//! in `cli_simulate_refusals.rs`).

mod common;

use common::{assert_close, json_of as json, orthoglide, scratch_dir};
use orthoglide::physics::Vec3;

fn vec3(value: &serde_json::Value) -> Vec3 {
    let a = value.as_array().expect("an array");
    Vec3::new(
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    )
}

#[test]
fn table_summarises_the_paper_comparison() {
    let output = orthoglide(&["simulate", "--to", "-0.1,0.07,-0.11"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    for needle in [
        "platform-line/quintic",
        "com-line/bang-bang",
        "0.181247",
        "0.342029",
        "0.174956",
        "%",
    ] {
        assert!(text.contains(needle), "missing {needle} in\n{text}");
    }
    assert!(text.lines().count() < 20, "the table has no samples");
}

#[test]
fn a_motion_that_stays_put_writes_its_zero_forces_alike_in_every_row() {
    // From home to home nothing moves: each actuator holds only its share of gravity, which
    // pulls along z alone, so the x and y actuators exert exactly nothing in both cases.
    let output = orthoglide(&["simulate", "--to", "0,0,0"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).unwrap();
    let effort_rows: Vec<&str> = text
        .lines()
        .skip_while(|line| !line.starts_with("actuator effort"))
        .filter(|line| line.starts_with("platform-line/") || line.starts_with("com-line/"))
        .collect();
    assert_eq!(effort_rows.len(), 2, "{text}");
    for row in effort_rows {
        assert!(
            row.contains(" 0.000, 0.000, "),
            "the x and y forces of {row:?} are not written as zeros"
        );
    }
}

#[test]
fn a_slow_motions_table_reads_in_smaller_units() {
    let table = |duration: &str| {
        let output = orthoglide(&[
            "simulate",
            "--to",
            "-0.1,0.07,-0.11",
            "--duration",
            duration,
        ]);
        assert!(output.status.success());
        String::from_utf8(output.stdout).unwrap()
    };
    // The first figure of a case's row: its peak |F|.
    let peak_force = |text: &str, case: &str| -> f64 {
        let row = text
            .lines()
            .find(|line| line.starts_with(case))
            .unwrap_or_else(|| panic!("no {case} row in\n{text}"));
        row[case.len()..]
            .split_whitespace()
            .next()
            .unwrap()
            .parse()
            .unwrap()
    };
    let (fast, slow) = (table("1"), table("20"));
    assert!(
        fast.contains("peak|F| [N]") && fast.contains("peak|M| [N m]"),
        "{fast}"
    );
    // Over 20 s the accelerations, so the forces, are 400 times smaller: 4.835 mN, 103.4 µN m.
    assert!(slow.contains("peak|F| [mN]"), "{slow}");
    assert!(slow.contains("peak|M| [\u{b5}N m]"), "{slow}");
    for case in ["platform-line/quintic", "com-line/bang-bang"] {
        let (in_n, in_mn) = (peak_force(&fast, case), peak_force(&slow, case));
        let expected_mn = 1000.0 * in_n / 400.0;
        assert!(
            (in_mn - expected_mn).abs() <= 1e-3 * expected_mn,
            "{case}: {in_mn} mN against {in_n} N / 400"
        );
    }
    // The actuator effort changes by under a twentieth of a percent between the two cases
    // there: it reads as no change, not as a loss.
    assert!(!slow.contains("-0.0 %"), "{slow}");
}

#[test]
fn json_contract_keys_and_values() {
    let doc = json(&[
        "simulate",
        "--to",
        "-0.1,0.07,-0.11",
        "--format",
        "json",
        "--samples",
        "501",
    ]);
    let cases = doc["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    assert_eq!(cases[0]["name"], "platform-line/quintic");
    assert_eq!(cases[1]["name"], "com-line/bang-bang");
    for case in cases {
        for key in ["peak_force_n", "peak_moment_nm", "rms_force_n"] {
            assert!(case[key].as_f64().unwrap() > 0.0, "{key}");
        }
        for end in ["start", "end"] {
            for key in ["platform_m", "actuators_m", "com_m"] {
                vec3(&case[end][key]);
            }
        }
        let samples = &case["samples"];
        assert_eq!(samples["t_s"].as_array().unwrap().len(), 501);
        for key in ["platform_m", "actuators_m", "com_m", "force_n", "moment_nm"] {
            assert_eq!(samples[key].as_array().unwrap().len(), 501, "{key}");
        }
        assert_close(samples["t_s"][500].as_f64().unwrap(), 1.0, 1e-15, "last t");
        let end = vec3(&case["end"]["actuators_m"]);
        common::assert_vec_close(
            &end,
            &Vec3::new(0.1812472, 0.3420294, 0.1749561),
            1e-7,
            "paper actuators",
        );
    }
    // Case 2's peak is 4 M |D| / t_f^2 with D from eq. (8).
    let to = Vec3::new(-0.1, 0.07, -0.11);
    let d = common::eq8(common::ik(to), to) - common::eq8(common::ik(Vec3::zeros()), Vec3::zeros());
    assert_close(
        cases[1]["peak_force_n"].as_f64().unwrap(),
        4.0 * common::total_mass() * d.norm(),
        1e-12,
        "peak",
    );
    let reduction = 100.0
        * (1.0
            - cases[1]["peak_force_n"].as_f64().unwrap()
                / cases[0]["peak_force_n"].as_f64().unwrap());
    assert_close(
        doc["force_reduction_percent"].as_f64().unwrap(),
        reduction,
        1e-9,
        "reduction",
    );
    assert!(doc["moment_reduction_percent"].as_f64().is_some());
}

#[test]
fn json_carries_the_actuator_effort_per_sample_and_case() {
    let dir = scratch_dir("effort");
    let config = dir.join("sideways.toml");
    std::fs::write(&config, "[environment]\ngravity_mps2 = [0.0, -9.81, 0.0]\n").unwrap();
    let doc = json(&[
        "simulate",
        "--to",
        "-0.1,0.07,-0.11",
        "--format",
        "json",
        "--samples",
        "301",
        "--config",
        config.to_str().unwrap(),
    ]);
    assert_eq!(doc["parameters"]["environment"]["gravity_mps2"][1], -9.81);
    let cases = doc["cases"].as_array().unwrap();
    let axis_peak = |case: &serde_json::Value| {
        (0..3)
            .map(|i| case["peak_actuator_force_n"][i].as_f64().unwrap())
            .fold(0.0, f64::max)
    };
    for case in cases {
        let forces = case["samples"]["actuator_forces_n"].as_array().unwrap();
        let powers = case["samples"]["actuator_powers_w"].as_array().unwrap();
        let speeds = case["samples"]["actuator_speeds_mps"].as_array().unwrap();
        assert_eq!(forces.len(), 301);
        for axis in 0..3 {
            let peak = forces
                .iter()
                .map(|f| f[axis].as_f64().unwrap().abs())
                .fold(0.0, f64::max);
            assert_eq!(case["peak_actuator_force_n"][axis].as_f64().unwrap(), peak);
            assert!(case["rms_actuator_force_n"][axis].as_f64().unwrap() <= peak);
        }
        // P = f rho', sample by sample.
        for ((f, p), v) in forces.iter().zip(powers).zip(speeds) {
            for axis in 0..3 {
                let expected = f[axis].as_f64().unwrap() * v[axis].as_f64().unwrap();
                assert_close(p[axis].as_f64().unwrap(), expected, 1e-12, "power");
            }
        }
        for key in ["peak_actuator_power_w", "positive_work_j"] {
            assert!(case[key].as_f64().unwrap() > 0.0, "{key}");
        }
    }
    // With gravity along -y the y actuator carries the weight.
    let peaks: Vec<f64> = (0..3)
        .map(|i| cases[0]["peak_actuator_force_n"][i].as_f64().unwrap())
        .collect();
    assert!(peaks[1] > peaks[0] && peaks[1] > peaks[2], "{peaks:?}");
    let expected = 100.0 * (axis_peak(&cases[0]) - axis_peak(&cases[1])) / axis_peak(&cases[0]);
    assert_close(
        cases[1]["actuator_force_reduction_percent"]
            .as_f64()
            .unwrap(),
        expected,
        1e-9,
        "actuator force reduction",
    );
    assert!(
        cases[0]["actuator_force_reduction_percent"]
            .as_f64()
            .unwrap()
            .abs()
            < 1e-12
    );
}

#[test]
fn csv_has_a_unit_header_and_a_row_per_sample_and_case() {
    let dir = scratch_dir("csv");
    let out = dir.join("motion.csv");
    let output = orthoglide(&[
        "simulate",
        "--to",
        "0.05,-0.05,0.02",
        "--samples",
        "11",
        "--format",
        "csv",
        "--case",
        "platform-line/cycloidal",
        "--case",
        "com-line/s-curve:0.5",
        "--case",
        "com-line/trapezoidal",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(output.stdout.is_empty());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "case");
    for column in [
        "t_s",
        "platform_x_m",
        "actuator_z_m",
        "com_y_m",
        "force_x_n",
        "moment_z_nm",
        "actuator_speed_x_mps",
        "actuator_force_z_n",
        "actuator_power_y_w",
    ] {
        assert!(header.contains(&column), "{column}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 33);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert_eq!(rows[11][0], "com-line/s-curve:0.5");
    assert_eq!(rows[32][0], "com-line/trapezoidal");
    let t = header.iter().position(|c| *c == "t_s").unwrap();
    assert_eq!(rows[10][t].parse::<f64>().unwrap(), 1.0);
    // Nothing but the output is left in the folder.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}
