//! End-to-end tests of `sail study`: check, run, a killed run resumed, rerun, merge.

use sail_study::output::read_runs;
use sail_table::{ColumnData, Table};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn sail(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sail"))
        .args(args)
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sail-study-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn study_file(dir: &Path, runs: usize, days: f64) -> String {
    let file = dir.join("s.toml");
    std::fs::write(
        &file,
        format!(
            r#"name = "cli"
base = "paper-model-b"
runs = {runs}
seed = 3
days = {days}
sampler = {{ kind = "sobol" }}

[[parameters]]
path = "sail.cop_srp_m"
also = ["sail.cop_drag_m"]
distribution = {{ kind = "vector-magnitude", magnitude = {{ kind = "uniform", min = 0.0, max = 0.04 }}, direction = "in-plane" }}
"#
        ),
    )
    .unwrap();
    file.to_str().unwrap().to_string()
}

fn without_wall_time(t: Table) -> Vec<(String, ColumnData)> {
    t.columns
        .into_iter()
        .filter(|(n, _)| n != "wall_ms")
        .collect()
}

#[test]
fn check_reports_the_design_and_bad_files_exit_2() {
    let dir = scratch("check");
    let file = study_file(&dir, 16, 0.1);
    let out = sail(&["study", "check", &file]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("16 runs"));
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        std::fs::read_to_string(&file)
            .unwrap()
            .replace("max = 0.04", "max = -0.04"),
    )
    .unwrap();
    let out = sail(&["study", "check", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    assert!(
        message.contains("bad.toml:11") && message.contains("parameters[0].distribution"),
        "{message}"
    );
    let missing = sail(&["study", "run", "no-such-study"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("studies/no-such-study.toml"),
        "{}",
        stderr(&missing)
    );
    let unwritable = sail(&[
        "study",
        "run",
        &file,
        "--out",
        "/proc/sail-cannot-write-here",
    ]);
    assert_eq!(unwritable.status.code(), Some(2));
    assert!(
        stderr(&unwritable).contains("/proc/sail-cannot-write-here"),
        "{}",
        stderr(&unwritable)
    );
}

#[test]
fn a_killed_study_resumes_to_the_same_table_and_reruns_match() {
    let dir = scratch("kill");
    let file = study_file(&dir, 64, 2.0);
    let whole = dir.join("whole");
    let out = sail(&[
        "study",
        "run",
        &file,
        "--out",
        whole.to_str().unwrap(),
        "--threads",
        "2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let reference = read_runs(&whole).unwrap();
    assert_eq!(reference.rows(), 64);

    let killed = dir.join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_sail"))
        .args([
            "study",
            "run",
            &file,
            "--out",
            killed.to_str().unwrap(),
            "--threads",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while !killed.join("runs/part-000000.parquet").exists()
        && started.elapsed() < Duration::from_secs(60)
    {
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let partial = read_runs(&killed).unwrap().rows();
    assert!(
        partial > 0 && partial < 64,
        "{partial} runs before the kill"
    );
    let out = sail(&["study", "run", &file, "--out", killed.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "a second run without --resume must refuse"
    );
    let out = sail(&[
        "study",
        "run",
        &file,
        "--out",
        killed.to_str().unwrap(),
        "--resume",
        "--threads",
        "2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        stderr(&out).contains(&format!("done: {} runs", 64 - partial)),
        "{}",
        stderr(&out)
    );
    assert_eq!(
        without_wall_time(read_runs(&killed).unwrap()),
        without_wall_time(reference.clone())
    );

    // Any run can be recomputed alone.
    let out = sail(&["study", "rerun", whole.to_str().unwrap(), "--run", "41"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let Some(ColumnData::F64(max_x)) = reference.column("wheel_speed_max_abs_x_rad_s") else {
        panic!()
    };
    assert_eq!(v["wheel_speed_max_abs_rad_s"]["x"].as_f64(), max_x[41]);
    assert_eq!(v["run_index"], 41);
}

#[test]
fn shards_merge_into_the_single_machine_table() {
    let dir = scratch("shards");
    let file = study_file(&dir, 16, 0.2);
    let whole = dir.join("whole");
    assert!(
        sail(&["study", "run", &file, "--out", whole.to_str().unwrap()])
            .status
            .success()
    );
    let mut shard_dirs = Vec::new();
    for k in 1..=3 {
        let d = dir.join(format!("shard{k}"));
        let out = sail(&[
            "study",
            "run",
            &file,
            "--out",
            d.to_str().unwrap(),
            "--shard",
            &format!("{k}/3"),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        shard_dirs.push(d.to_str().unwrap().to_string());
    }
    let merged = dir.join("merged");
    let mut args = vec!["study", "merge"];
    args.extend(shard_dirs.iter().map(String::as_str));
    args.extend(["--out", merged.to_str().unwrap()]);
    let out = sail(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("complete"));
    assert_eq!(
        without_wall_time(read_runs(&merged).unwrap()),
        without_wall_time(read_runs(&whole).unwrap())
    );
    let bad_shard = sail(&["study", "run", &file, "--shard", "4/3"]);
    assert_eq!(bad_shard.status.code(), Some(2));
}
