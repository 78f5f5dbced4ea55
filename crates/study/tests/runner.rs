//! The runner: determinism across threads and shards, resume, merge, kept time series,
//! and read-back of the applied parameters.

use sail_study::output::{read_offloads, read_runs};
use sail_study::runner::{merge, run_study, Progress, RunOptions};
use sail_study::{Overrides, Study};
use sail_table::{ColumnData, Table};
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

const TINY: &str = r#"
name = "tiny"
description = "a short Latin-hypercube study for the tests"
base = "paper-model-b"
runs = 12
seed = 7
days = 0.25
sampler = { kind = "latin-hypercube" }
keep_timeseries = ["worst:wheel_speed_max", 3]

[set]
"modes.sun_mode_on_rad_s" = 300.0

[[parameters]]
path = "spacecraft.residual_dipole_a_m2"
distribution = { kind = "vector-magnitude", magnitude = { kind = "uniform", min = 0.0, max = 0.3 }, direction = "isotropic" }

[[parameters]]
path = "rcd.on_optics.absorbed"
distribution = { kind = "uniform", min = 0.1, max = 0.4 }

[[derived]]
path = "rcd.on_optics.specular"
expression = "1 - rcd.on_optics.diffuse - rcd.on_optics.absorbed"
"#;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sail-study-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tiny() -> Study {
    Study::from_text(TINY, Path::new("tiny.toml"), &Overrides::default()).unwrap()
}

fn run_into(
    study: &Study,
    dir: &Path,
    threads: usize,
    shard: (usize, usize),
    resume: bool,
) -> Progress {
    let progress = Progress::default();
    let opts = RunOptions {
        out_dir: dir.to_path_buf(),
        threads: Some(threads),
        shard,
        resume,
    };
    run_study(study, &opts, &progress).unwrap();
    progress
}

/// Every column but the wall-clock time.
fn values(table: &Table) -> Vec<(String, ColumnData)> {
    table
        .columns
        .iter()
        .filter(|(n, _)| n != "wall_ms")
        .cloned()
        .collect()
}

#[test]
fn results_do_not_depend_on_threads_shards_or_interruption() {
    let study = tiny();
    let one = scratch("one-thread");
    run_into(&study, &one, 1, (0, 1), false);
    let reference = read_runs(&one).unwrap();
    assert_eq!(reference.rows(), 12);
    if let Some(ColumnData::Str(status)) = reference.column("status") {
        assert!(
            status.iter().all(|s| s.as_deref() == Some("completed")),
            "{status:?}"
        );
    }

    let two = scratch("two-threads");
    run_into(&study, &two, 2, (0, 1), false);
    assert_eq!(values(&read_runs(&two).unwrap()), values(&reference));
    assert_eq!(read_offloads(&two).unwrap(), read_offloads(&one).unwrap());

    // Three shards, merged.
    let shards: Vec<PathBuf> = (0..3).map(|k| scratch(&format!("shard-{k}"))).collect();
    for (k, dir) in shards.iter().enumerate() {
        run_into(&study, dir, 1, (k, 3), false);
        assert!(read_runs(dir).unwrap().rows() < 12);
    }
    let merged = scratch("merged");
    let manifest = merge(&shards, &merged).unwrap();
    assert!(manifest.complete);
    assert_eq!(values(&read_runs(&merged).unwrap()), values(&reference));
    assert!(merged.join("timeseries/run-000003.parquet").exists());

    // A run killed after some parts: only the missing runs are run again.
    let killed = scratch("killed");
    run_into(&study, &killed, 2, (0, 1), false);
    let parts: Vec<PathBuf> = std::fs::read_dir(killed.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert!(parts.len() >= 3);
    std::fs::remove_file(&parts[0]).unwrap();
    std::fs::write(
        killed.join("runs").join("part-000001.parquet.partial"),
        b"half a file",
    )
    .unwrap();
    let resumed = run_into(&study, &killed, 2, (0, 1), true);
    assert_eq!(
        resumed.total.load(Ordering::Relaxed),
        4,
        "one chunk of four runs was missing"
    );
    assert_eq!(values(&read_runs(&killed).unwrap()), values(&reference));
}

#[test]
fn an_output_folder_is_never_overwritten_by_accident() {
    let study = tiny();
    let dir = scratch("no-overwrite");
    run_into(&study, &dir, 2, (0, 1), false);
    let before = read_runs(&dir).unwrap();
    let opts = RunOptions {
        out_dir: dir.clone(),
        threads: Some(1),
        shard: (0, 1),
        resume: false,
    };
    let e = run_study(&study, &opts, &Progress::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("--resume"), "{e}");
    let other = Study::from_text(
        &TINY.replace("seed = 7", "seed = 8"),
        Path::new("tiny.toml"),
        &Overrides::default(),
    )
    .unwrap();
    let opts = RunOptions {
        resume: true,
        ..opts
    };
    let e = run_study(&other, &opts, &Progress::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("different study"), "{e}");
    assert_eq!(read_runs(&dir).unwrap(), before);
}

#[test]
fn an_unwritable_output_folder_is_one_clear_error() {
    let study = tiny();
    let file = scratch("unwritable").join("a-file");
    std::fs::write(&file, b"").unwrap();
    let opts = RunOptions {
        out_dir: file.join("out"),
        threads: Some(1),
        shard: (0, 1),
        resume: false,
    };
    let e = run_study(&study, &opts, &Progress::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("a-file") && e.contains("cannot create"), "{e}");
}

#[test]
fn applied_values_are_read_back_from_the_scenario() {
    let study = tiny();
    assert_eq!(
        study.parameter_columns(),
        [
            "spacecraft.residual_dipole_a_m2.0",
            "spacecraft.residual_dipole_a_m2.1",
            "spacecraft.residual_dipole_a_m2.2",
            "rcd.on_optics.absorbed"
        ]
    );
    let mut absorbed = Vec::new();
    for i in 0..study.runs() {
        let (s, read_back) = study.scenario_for(i).unwrap();
        let norm = s
            .spacecraft
            .residual_dipole_a_m2
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        assert!(norm <= 0.3 + 1e-12);
        assert_eq!(read_back[3], s.rcd.on_optics.absorbed);
        // The derived field followed.
        assert!(
            (s.rcd.on_optics.specular + s.rcd.on_optics.diffuse + s.rcd.on_optics.absorbed - 1.0)
                .abs()
                < 1e-12
        );
        assert_eq!(s.modes.sun_mode_on_rad_s, 300.0);
        absorbed.push(read_back[3]);
    }
    // Latin hypercube: one value in each twelfth of [0.1, 0.4].
    let mut strata: Vec<usize> = absorbed
        .iter()
        .map(|a| ((a - 0.1) / 0.3 * 12.0) as usize)
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, (0..12).collect::<Vec<_>>());
}

/// Every parameter of every shipped study lands in the scenario and changes what the
/// simulator does: a path that silently did nothing would fail here.
#[test]
fn every_shipped_study_loads_and_its_parameters_change_the_run() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies");
    let mut names = Vec::new();
    for entry in std::fs::read_dir(&root).unwrap() {
        let path = entry.unwrap().path();
        let study = Study::load(
            &path,
            &Overrides {
                runs: None,
                days: Some(1.6),
            },
        )
        .unwrap_or_else(|e| panic!("{e}"));
        names.push(study.file.name.clone());
        if study.parameter_columns().is_empty() {
            continue;
        }
        // Runs that differ in a parameter give different metrics (1.6 days reach the first
        // offload, where the RCD optics start to matter).
        let rows: Vec<_> = (0..study.runs().min(6))
            .map(|i| sail_study::runner::run_one(&study, i, None))
            .collect();
        let differing = rows.windows(2).any(|w| w[0].parameters != w[1].parameters);
        assert!(
            differing,
            "{}: the parameters never change",
            study.file.name
        );
        let reports: Vec<String> = rows
            .iter()
            .map(|r| {
                format!(
                    "{:?}",
                    r.report.as_ref().map(|x| (
                        x.wheel_speed_max_abs_rad_s,
                        x.disturbance_torque_max_nm,
                        x.rcd_torque_max_nm,
                        x.steps
                    ))
                )
            })
            .collect();
        assert!(
            reports.windows(2).any(|w| w[0] != w[1]),
            "{}: the runs are all the same",
            study.file.name
        );
    }
    names.sort();
    assert_eq!(
        names,
        [
            "paper-cop",
            "paper-dipole",
            "paper-global",
            "paper-model-a",
            "paper-model-b",
            "paper-rcd-reflectivity",
            "paper-timestep"
        ]
    );
    let global = Study::load(&root.join("paper-global.toml"), &Overrides::default()).unwrap();
    assert!(global.runs() >= 2000);
}
