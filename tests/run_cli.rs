//! End-to-end tests of `sail scenario` and `sail run`.

use serde_json::Value;
use std::process::{Command, Output};

fn sail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sail"))
        .args(args)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sail-run-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn scenario_list_and_show_print_every_preset_as_complete_toml() {
    let list = sail(&["scenario", "list"]);
    assert!(list.status.success());
    let text = String::from_utf8(list.stdout).unwrap();
    for name in [
        "paper-model-a",
        "paper-model-b",
        "simulink-head-model-a",
        "simulink-head-model-b",
    ] {
        assert!(text.contains(name), "{text}");
        let show = sail(&["scenario", "show", name]);
        assert!(show.status.success(), "{}", stderr(&show));
        let toml_text = String::from_utf8(show.stdout).unwrap();
        assert!(toml_text.contains("residual_dipole_a_m2") && toml_text.contains("[integrator]"));
        // What `show` prints runs as a file.
        let dir = temp_dir(name);
        let file = dir.join("s.toml");
        std::fs::write(&file, &toml_text).unwrap();
        let again = sail(&["scenario", "show", file.to_str().unwrap()]);
        assert_eq!(String::from_utf8(again.stdout).unwrap(), toml_text);
    }
}

#[test]
fn run_json_has_every_metric_and_exits_zero_when_saturated() {
    let out = sail(&["run", "paper-model-a", "--days", "2.5", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "scenario",
        "days",
        "steps",
        "status",
        "saturated",
        "saturation_time_h",
        "wheel_speed_max_abs_rad_s",
        "wheel_speed_final_rad_s",
        "offloads",
        "sun_mode_fraction",
        "pointing_error_max_rad",
        "slew_time_max_min",
        "rcd_torque_max_nm",
        "wheel_z_rate_rad_s_per_day",
        "wheel_z_saturation_days",
        "disturbance_torque_max_nm",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["saturated"], true);
    assert_eq!(v["days"], 2.5);
    assert_eq!(v["steps"], 7200);
    assert!(v["slew_time_max_min"].is_null());
    assert!(v["pointing_error_max_rad"]["total"].as_f64().unwrap() > 0.0);
}

#[test]
fn run_summary_is_readable_and_set_changes_the_run() {
    let out = sail(&[
        "run",
        "paper-model-b",
        "--days",
        "1",
        "--set",
        "integrator.step_s=10",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("8640 steps") && text.contains("offloads"),
        "{text}"
    );
}

#[test]
fn bad_overrides_are_one_clear_message() {
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["run", "paper-model-b", "--set", "spacecraft.mass=5"],
            &["unknown scenario path", "spacecraft.mass_kg"],
        ),
        (
            &["run", "paper-model-b", "--set", "spacecraft.mass_kg=-1"],
            &["spacecraft.mass_kg", "> 0"],
        ),
        (
            &["run", "paper-model-b", "--set", "spacecraft.mass_kg=heavy"],
            &["wrong type", "a number"],
        ),
        (
            &[
                "run",
                "paper-model-b",
                "--set",
                "rcd.on_optics.specular=0.9",
            ],
            &["rcd.on_optics", "sum to 1"],
        ),
        (
            &["run", "no-such-preset"],
            &["neither a preset", "paper-model-b"],
        ),
    ];
    for (args, expected) in cases {
        let out = sail(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let message = stderr(&out);
        for e in expected {
            assert!(message.contains(e), "{args:?}: {message}");
        }
        assert_eq!(message.trim().lines().count(), 1, "{message}");
    }
}

#[test]
fn a_malformed_scenario_file_names_the_file_and_field() {
    let dir = temp_dir("malformed");
    let file = dir.join("bad.toml");
    let show = sail(&["scenario", "show", "paper-model-b"]);
    let text = String::from_utf8(show.stdout)
        .unwrap()
        .replace("mass_kg = 4.93", "mass_kg = \"heavy\"");
    std::fs::write(&file, text).unwrap();
    let out = sail(&["run", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    assert!(
        message.contains("bad.toml") && message.contains("mass_kg"),
        "{message}"
    );
}

#[test]
fn timeseries_has_one_row_per_control_step_with_the_named_columns() {
    let dir = temp_dir("series");
    let csv = dir.join("b.csv");
    let out = sail(&[
        "run",
        "paper-model-b",
        "--days",
        "0.5",
        "--timeseries",
        csv.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for column in [
        "t_s",
        "wheel_speed_x_rad_s",
        "mode",
        "rcd_on_1",
        "rcd_on_4",
        "pointing_error_z_rad",
        "lvlh_angle_x_rad",
        "torque_srp_x_nm",
        "torque_drag_y_nm",
        "torque_magnetic_z_nm",
        "torque_gravity_gradient_x_nm",
        "torque_rcd_y_nm",
    ] {
        assert!(header.contains(&column), "missing {column}");
    }
    assert_eq!(lines.count(), 1441);
    // The same as Parquet.
    let parquet = dir.join("b.parquet");
    let out = sail(&[
        "run",
        "paper-model-b",
        "--days",
        "0.5",
        "--timeseries",
        parquet.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let table = sail_table::read_parquet(&parquet).unwrap();
    assert_eq!(table.rows(), 1441);
    for column in &header {
        assert!(table.column(column).is_some(), "parquet lacks {column}");
    }
    let bad = sail(&[
        "run",
        "paper-model-b",
        "--days",
        "0.1",
        "--timeseries",
        "/no/such/folder/x.csv",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(stderr(&bad).contains("does not exist"));
}
