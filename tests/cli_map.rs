//! `orthoglide map`, `orthoglide sweep` and `simulate --plan-config` through the binary:
//! contracts, agreement with `simulate`, and the bad-input rule.

mod common;

use std::collections::BTreeSet;

use common::{expect_refusal, json_of as json, orthoglide, scratch_dir};

fn coordinates(value: &serde_json::Value) -> String {
    let a = value.as_array().expect("a vector");
    a.iter()
        .map(|c| c.as_f64().unwrap().to_string())
        .collect::<Vec<_>>()
        .join(",")
}

#[test]
fn map_cells_agree_with_simulate_for_their_targets() {
    let map_args = [
        "map",
        "--plane",
        "yz",
        "--at",
        "0.02",
        "--extent",
        "0.3",
        "--resolution",
        "5",
        "--samples",
        "101",
        "--from",
        "0.01,0,0",
    ];
    let map = json(&map_args);
    // Asked for the actuator power, the same cells also hold each case's peak actuator power.
    let with_power = json(&[&map_args[..], &["--quantity", "actuator-power"]].concat());
    assert_eq!(map["plane"], "yz");
    assert_eq!(map["at_m"], 0.02);
    let cells = map["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 25);
    let mut statuses = BTreeSet::new();
    for (cell, powered) in cells.iter().zip(with_power["cells"].as_array().unwrap()) {
        // Only where it was asked for: the map's keys stay as they were.
        assert!(cell.get("peak_actuator_power_w").is_none());
        assert_eq!(powered["peak_force_n"], cell["peak_force_n"]);
        let status = cell["status"].as_str().unwrap().to_string();
        assert!(
            ["ok", "unreachable", "leaves-reachable-set", "singular"].contains(&status.as_str())
        );
        assert_eq!(cell["target_m"][0], 0.02, "the yz slice is at x = 0.02");
        let to = coordinates(&cell["target_m"]);
        let output = orthoglide(&[
            "simulate",
            "--from",
            "0.01,0,0",
            "--to",
            &to,
            "--samples",
            "101",
            "--format",
            "json",
        ]);
        if status == "ok" {
            let simulated: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
            for case in 0..2 {
                assert_eq!(
                    cell["peak_force_n"][case], simulated["cases"][case]["peak_force_n"],
                    "{to}"
                );
                // The map's lanes and `simulate`'s sample the same way: equal to the last bit.
                assert_eq!(
                    cell["peak_moment_nm"][case], simulated["cases"][case]["peak_moment_nm"],
                    "{to}"
                );
            }
            assert_eq!(
                cell["force_reduction_percent"],
                simulated["force_reduction_percent"]
            );
            for case in 0..2 {
                assert_eq!(
                    powered["peak_actuator_power_w"][case],
                    simulated["cases"][case]["peak_actuator_power_w"],
                    "{to}"
                );
            }
            let reduction = powered["actuator_power_reduction_percent"]
                .as_f64()
                .unwrap();
            let simulated_reduction = simulated["cases"][1]["actuator_power_reduction_percent"]
                .as_f64()
                .unwrap();
            assert!((reduction - simulated_reduction).abs() < 1e-9, "{to}");
        } else {
            // simulate refuses the same target, and the map says why in the same words.
            assert_eq!(output.status.code(), Some(2), "{to}: {status}");
            assert!(cell["peak_force_n"][0].is_null());
            assert!(cell["error"].is_string());
            // Asked for, the actuators' keys are on every cell, null where it failed.
            assert_eq!(
                powered.get("actuator_power_reduction_percent"),
                Some(&serde_json::Value::Null)
            );
            assert!(powered["peak_actuator_power_w"][0].is_null());
        }
        statuses.insert(status);
    }
    assert!(
        statuses.contains("ok") && statuses.contains("unreachable"),
        "{statuses:?}"
    );
}

#[test]
fn map_writes_csv_and_a_heatmap() {
    let dir = scratch_dir("map-outputs");
    let csv_path = dir.join("map.csv");
    let png_path = dir.join("map.png");
    let base = [
        "map",
        "--resolution",
        "7",
        "--samples",
        "51",
        "--extent",
        "0.28",
    ];
    let run = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend(extra);
        let output = orthoglide(&args);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    };
    run(&["--format", "csv", "--out", csv_path.to_str().unwrap()]);
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 49);
    assert!(lines[0].starts_with("x_m,y_m,z_m,status,peak_force_n platform-line/quintic"));
    // The corners of a 0.28 m square at z = 0 are beyond the legs' reach.
    assert!(lines[1].contains(",unreachable,"), "{}", lines[1]);
    assert!(!lines[0].contains("actuator"), "{}", lines[0]);
    // With the actuator power: its columns last, empty where a cell failed, filled elsewhere.
    run(&[
        "--quantity",
        "actuator-power",
        "--format",
        "csv",
        "--out",
        csv_path.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].ends_with(
            ",peak_actuator_power_w platform-line/quintic,peak_actuator_power_w com-line/bang-bang,\
             actuator_power_reduction_percent"
        ),
        "{}",
        lines[0]
    );
    assert!(lines[1].ends_with(",,,"), "{}", lines[1]);
    // Row 3, column 2 of the 7 x 7: (-0.093, 0, 0), a motion (the middle cell is the start).
    let middle = lines[1 + 23];
    let fields: Vec<&str> = middle.split(',').collect();
    assert_eq!(fields[3], "ok", "{middle}");
    assert!(
        fields[fields.len() - 3].parse::<f64>().unwrap() > 0.0,
        "{middle}"
    );
    run(&[
        "--format",
        "png",
        "--width",
        "640",
        "--height",
        "560",
        "--out",
        png_path.to_str().unwrap(),
    ]);
    let image = image::open(&png_path).unwrap().to_rgba8();
    assert_eq!(image.dimensions(), (640, 560));
    // The unreachable corners are drawn in their own dark grey, not as a reduction.
    let dark = image
        .pixels()
        .filter(|p| p[0] == 0x4A && p[1] == 0x4D && p[2] == 0x52)
        .count();
    assert!(dark > 500, "{dark} unreachable pixels");
}

#[test]
fn sweep_and_plan_config_keep_their_contracts() {
    let dir = scratch_dir("plan-config");
    let carrying = dir.join("carrying.toml");
    std::fs::write(&carrying, "[masses]\npayload_kg = 0.8\n").unwrap();
    let bare = dir.join("bare.toml");
    std::fs::write(&bare, "").unwrap();
    let sweep = json(&["sweep", "--payload", "0:1:3", "--samples", "201"]);
    assert_eq!(sweep["swept"], "payload_kg");
    let points = sweep["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    assert_eq!(points[1]["value"], 0.5);
    assert!(points.iter().all(|p| p["status"] == "ok"));
    let to = "-0.1,0.07,-0.11";
    let plain = json(&[
        "simulate",
        "--to",
        to,
        "--samples",
        "201",
        "--format",
        "json",
    ]);
    let mismatched = json(&[
        "simulate",
        "--to",
        to,
        "--samples",
        "201",
        "--format",
        "json",
        "--config",
        carrying.to_str().unwrap(),
        "--plan-config",
        bare.to_str().unwrap(),
    ]);
    let keys = |v: &serde_json::Value| {
        v.as_object()
            .unwrap()
            .keys()
            .cloned()
            .collect::<BTreeSet<_>>()
    };
    assert!(keys(&plain).is_subset(&keys(&mismatched)));
    assert!(keys(&plain["cases"][1]).is_subset(&keys(&mismatched["cases"][1])));
    // The platform follows the plan made for the bare robot, exactly as the bare robot would.
    assert_eq!(
        plain["cases"][1]["samples"]["platform_m"],
        mismatched["cases"][1]["samples"]["platform_m"]
    );
    // The COM is the carrying robot's: off the bare robot's COM, and off its line.
    assert_ne!(
        plain["cases"][1]["samples"]["com_m"],
        mismatched["cases"][1]["samples"]["com_m"]
    );
    assert!(
        mismatched["cases"][1]["max_com_deviation_m"]
            .as_f64()
            .unwrap()
            > 1e-4
    );
    assert!(plain["cases"][1]["max_com_deviation_m"].as_f64().unwrap() < 1e-9);
}

#[test]
fn a_payload_sweep_with_the_actuators_agrees_with_simulate_at_each_payload() {
    let dir = scratch_dir("sweep-actuators");
    let args = ["sweep", "--payload", "0:1.2:3", "--samples", "201"];
    let plain = json(&args);
    let with_actuators = json(&[&args[..], &["--actuators"]].concat());
    let points = with_actuators["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for (k, (point, bare)) in points
        .iter()
        .zip(plain["points"].as_array().unwrap())
        .enumerate()
    {
        // Without the flag the keys stay as they were; with it, the loads do not change.
        assert!(bare.get("peak_actuator_power_w").is_none());
        assert_eq!(point["peak_force_n"], bare["peak_force_n"]);
        let payload_kg = 0.6 * k as f64;
        assert_eq!(point["value"].as_f64(), Some(payload_kg));
        let config = dir.join(format!("payload-{k}.toml"));
        std::fs::write(&config, format!("[masses]\npayload_kg = {payload_kg:?}\n")).unwrap();
        // The sweep's default target is the paper's, which `simulate` is given here.
        let simulated = json(&[
            "simulate",
            "--to",
            "-0.1,0.07,-0.11",
            "--samples",
            "201",
            "--format",
            "json",
            "--config",
            config.to_str().unwrap(),
        ]);
        for case in 0..2 {
            assert_eq!(
                point["peak_actuator_power_w"][case],
                simulated["cases"][case]["peak_actuator_power_w"],
                "{payload_kg} kg"
            );
        }
        let reduction = point["actuator_power_reduction_percent"].as_f64().unwrap();
        let simulated_reduction = simulated["cases"][1]["actuator_power_reduction_percent"]
            .as_f64()
            .unwrap();
        assert!(
            (reduction - simulated_reduction).abs() < 1e-9,
            "{payload_kg} kg"
        );
    }
    // The CSV gains the same columns, last.
    let csv = orthoglide(&[&args[..], &["--actuators", "--format", "csv"]].concat());
    assert!(csv.status.success());
    let text = String::from_utf8(csv.stdout).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.ends_with("actuator_power_reduction_percent"),
        "{header}"
    );
    assert_eq!(text.lines().count(), 4);
    // The PNG: one chart per figure, so the baseline's blue line crosses the figure's middle
    // column once per chart: twice (force, moment), three times with the actuators' power.
    let blue_crossings = |extra: &[&str]| {
        let png = dir.join("sweep.png");
        let status = orthoglide(
            &[
                &args[..],
                &["--format", "png", "--out", png.to_str().unwrap()],
                extra,
            ]
            .concat(),
        );
        assert!(
            status.status.success(),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
        let image = image::open(&png).unwrap().to_rgba8();
        let x = image.width() / 2;
        // The baseline's blue, #1F4E9C, as drawn (antialiased edges left out).
        let blue = |y: u32| {
            let [r, g, b, _] = image.get_pixel(x, y).0;
            r < 0x50 && (0x30..0x70).contains(&g) && b > 0x80
        };
        (1..image.height())
            .filter(|&y| blue(y) && !blue(y - 1))
            .count()
    };
    assert_eq!(blue_crossings(&[]), 2);
    assert_eq!(blue_crossings(&["--actuators"]), 3);
}

#[test]
fn bad_map_and_sweep_input_exits_2_with_one_line_and_no_file() {
    let dir = scratch_dir("bad-map");
    let out = dir.join("never.json");
    let png = dir.join("never.png");
    let o = out.to_str().unwrap();
    for (args, mentions) in [
        (vec!["map", "--plane", "xz", "--out", o], "--plane"),
        (vec!["map", "--extent", "0", "--out", o], "--extent 0"),
        (vec!["map", "--extent", "0.5", "--out", o], "--extent 0.5"),
        (vec!["map", "--extent", "NaN", "--out", o], "--extent NaN"),
        (
            vec!["map", "--resolution", "1", "--out", o],
            "--resolution 1",
        ),
        (
            vec!["map", "--resolution", "500", "--out", o],
            "--resolution 500",
        ),
        (vec!["map", "--at", "2", "--out", o], "--at 2"),
        (vec!["map", "--from", "0,0.3,0.2", "--out", o], "--from"),
        (vec!["map", "--duration", "-1", "--out", o], "--duration"),
        (vec!["map", "--samples", "1", "--out", o], "--samples"),
        (vec!["map", "--format", "png"], "--out"),
        (vec!["map", "--format", "png", "--out", o], ".png"),
        (vec!["sweep", "--payload", "0:1", "--out", o], "A:B:N"),
        (vec!["sweep", "--payload", "0:1:0", "--out", o], "count"),
        (
            vec!["sweep", "--payload", "-1:1:3", "--out", o],
            "payload_kg",
        ),
        (
            vec!["sweep", "--durations", "0:1:3", "--out", o],
            "--durations",
        ),
        (vec!["sweep", "--out", o], "--payload"),
        (
            vec!["sweep", "--payload", "0:1:3", "--samples", "1", "--out", o],
            "--samples 1",
        ),
    ] {
        expect_refusal(&args, mentions, &out);
    }
    assert!(!png.exists());
}
