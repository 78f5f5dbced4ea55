//! Running a study: chunks of runs in parallel (rayon), one Parquet part per chunk,
//! shards, resume, merge, and the kept time series.

use crate::output::{self, RunRow};
use crate::sampling::run_seed;
use crate::study::{KeepSpec, Study};
use sail_dynamics::{
    run_with_tables, EnvironmentTables, MetricsObserver, RunReport, Scenario, TimeSeries,
};
use sail_table::ColumnData;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// Why a study could not be run (a failed *run* is a result, not this).
#[derive(Debug, thiserror::Error)]
pub enum RunnerError {
    /// The output folder cannot be used.
    #[error("{path}: {message}")]
    Folder {
        /// The folder or file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A Parquet part could not be written or read.
    #[error("{0}")]
    Table(String),
    /// The thread pool could not be built.
    #[error("cannot start {threads} threads: {message}")]
    Threads {
        /// Threads asked for.
        threads: usize,
        /// Why not.
        message: String,
    },
}

fn folder_error(path: &Path, message: impl Into<String>) -> RunnerError {
    RunnerError::Folder {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// Live counts, for a progress display.
#[derive(Debug, Default)]
pub struct Progress {
    /// Runs this invocation will do.
    pub total: AtomicUsize,
    /// Runs done so far.
    pub done: AtomicUsize,
    /// Runs that did not complete (failed, rejected, panicked).
    pub failed: AtomicUsize,
}

/// How to run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Output folder.
    pub out_dir: PathBuf,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// This process runs shard `shard.0` of `shard.1` (0-based).
    pub shard: (usize, usize),
    /// Run only what is missing from `out_dir`.
    pub resume: bool,
}

/// `manifest.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// `sail` version that wrote it.
    pub version: String,
    /// Study name.
    pub study: String,
    /// Study seed.
    pub seed: u64,
    /// Runs in the whole study.
    pub runs: usize,
    /// Runs per part.
    pub chunk_runs: usize,
    /// Shard count of the split, and the shards this folder holds.
    pub shard_count: usize,
    /// Shards held here (0-based).
    pub shards: Vec<usize>,
    /// When the latest invocation started (UTC).
    pub started_utc: String,
    /// When it ended (UTC), `null` while running.
    pub ended_utc: Option<String>,
    /// Runs present in this folder.
    pub runs_present: usize,
    /// Counts by status of the runs present.
    pub status_counts: std::collections::BTreeMap<String, usize>,
    /// Whether every run of the study is present.
    pub complete: bool,
}

/// Runs per part file, fixed by the run count alone (so that resume and shards agree):
/// about eight parts a study, 4 to 250 runs each. Writing a part costs about as much as
/// a day of simulation, so parts are few; a kill loses at most the parts in progress.
pub fn chunk_runs(runs: usize) -> usize {
    runs.div_ceil(8).clamp(4, 250)
}

fn chunk_count(runs: usize) -> usize {
    runs.div_ceil(chunk_runs(runs))
}

/// Runs one run of the study (also what `sail study rerun` does), with an observer for
/// a time series if wanted.
pub fn run_one(study: &Study, index: usize, series: Option<&mut TimeSeries>) -> RunRow {
    let started = Instant::now();
    let seed = run_seed(study.file.seed, index as u64);
    let finish = |status: &str,
                  message: Option<String>,
                  parameters: Vec<f64>,
                  report: Option<RunReport>| RunRow {
        run_index: index,
        seed,
        status: status.to_string(),
        message,
        wall_ms: started.elapsed().as_secs_f64() * 1e3,
        parameters,
        report,
    };
    let (scenario, parameters) = match study.scenario_for(index) {
        Ok(x) => x,
        Err((message, parameters)) => return finish("rejected", Some(message), parameters, None),
    };
    let tables = study.environment_tables();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        simulate(&scenario, tables, series)
    }));
    match outcome {
        Ok(Ok(report)) => {
            let status = report.status.to_string();
            let message = report.message.clone();
            finish(&status, message, parameters, Some(report))
        }
        Ok(Err(message)) => finish("rejected", Some(message), parameters, None),
        Err(panic) => {
            let message = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "panic".into());
            finish("panicked", Some(message), parameters, None)
        }
    }
}

fn simulate(
    s: &Scenario,
    tables: Arc<EnvironmentTables>,
    series: Option<&mut TimeSeries>,
) -> Result<RunReport, String> {
    let mut metrics = MetricsObserver::new(s);
    let summary = match series {
        Some(series) => {
            let mut both = (metrics, std::mem::take(series));
            let summary = run_with_tables(s, Some(tables), &mut both).map_err(|e| e.to_string())?;
            metrics = both.0;
            *series = both.1;
            summary
        }
        None => run_with_tables(s, Some(tables), &mut metrics).map_err(|e| e.to_string())?,
    };
    Ok(RunReport::new(s, &summary, &metrics.finish()))
}

/// Checks that `dir` can hold this study's results, and writes `study.toml`.
fn prepare_folder(study: &Study, opts: &RunOptions) -> Result<(), RunnerError> {
    let dir = &opts.out_dir;
    std::fs::create_dir_all(dir.join("runs"))
        .map_err(|e| folder_error(dir, format!("cannot create the output folder: {e}")))?;
    std::fs::create_dir_all(dir.join("offloads"))
        .map_err(|e| folder_error(dir, format!("cannot create the output folder: {e}")))?;
    let probe = dir.join(".write-test");
    std::fs::write(&probe, b"")
        .map_err(|e| folder_error(dir, format!("the output folder is not writable: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    let resolved = study.resolved_toml();
    let study_file = dir.join("study.toml");
    match std::fs::read_to_string(&study_file) {
        Ok(existing) if existing != resolved => {
            return Err(folder_error(&study_file, "this folder holds a different study (or the same one with other runs, days or seed); choose another --out"));
        }
        Ok(_) if !opts.resume && !output::finished_chunks(dir).is_empty() => {
            return Err(folder_error(dir, "already holds results of this study; add --resume to run only the missing runs, or choose another --out"));
        }
        Ok(_) => {}
        Err(_) => {
            if !output::finished_chunks(dir).is_empty() {
                return Err(folder_error(
                    dir,
                    "holds result parts but no study.toml; choose another --out",
                ));
            }
            output::write_atomic(&study_file, &resolved)
                .map_err(|e| folder_error(&study_file, e.to_string()))?;
        }
    }
    Ok(())
}

/// Runs (this shard of) a study into `opts.out_dir`, skipping chunks already there when
/// resuming; returns the manifest written at the end.
pub fn run_study(
    study: &Study,
    opts: &RunOptions,
    progress: &Progress,
) -> Result<Manifest, RunnerError> {
    let (shard, shard_count) = opts.shard;
    prepare_folder(study, opts)?;
    let started_utc = output::now_utc();
    let runs = study.runs();
    let per_chunk = chunk_runs(runs);
    let done: std::collections::HashSet<usize> =
        output::finished_chunks(&opts.out_dir).into_iter().collect();
    let todo: Vec<usize> = (0..chunk_count(runs))
        .filter(|c| c % shard_count == shard && !done.contains(c))
        .collect();
    let total: usize = todo
        .iter()
        .map(|&c| chunk_range(c, per_chunk, runs).len())
        .sum();
    progress.total.store(total, Ordering::Relaxed);
    write_manifest(study, opts, &started_utc, None)?;

    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.unwrap_or(0))
        .build()
        .map_err(|e| RunnerError::Threads {
            threads: opts.threads.unwrap_or(0),
            message: e.to_string(),
        })?;
    let columns = study.parameter_columns();
    let result: Result<(), RunnerError> = pool.install(|| {
        use rayon::prelude::*;
        todo.par_iter().try_for_each(|&chunk| {
            let rows: Vec<RunRow> = chunk_range(chunk, per_chunk, runs)
                .into_par_iter()
                .map(|i| {
                    let row = run_one(study, i, None);
                    if row.status != "completed" {
                        progress.failed.fetch_add(1, Ordering::Relaxed);
                    }
                    progress.done.fetch_add(1, Ordering::Relaxed);
                    row
                })
                .collect();
            // Offloads first: a runs part on disk means the whole chunk is there.
            sail_table::write_parquet(
                &output::offloads_part(&opts.out_dir, chunk),
                &output::offloads_table(&rows),
            )
            .map_err(|e| RunnerError::Table(e.to_string()))?;
            sail_table::write_parquet(
                &output::runs_part(&opts.out_dir, chunk),
                &output::runs_table(&rows, &columns),
            )
            .map_err(|e| RunnerError::Table(e.to_string()))
        })
    });
    result?;
    let manifest = write_manifest(study, opts, &started_utc, Some(output::now_utc()))?;
    if manifest.complete {
        keep_timeseries(study, &opts.out_dir)?;
    }
    Ok(manifest)
}

fn chunk_range(chunk: usize, per_chunk: usize, runs: usize) -> std::ops::Range<usize> {
    chunk * per_chunk..((chunk + 1) * per_chunk).min(runs)
}

/// Writes `manifest.json` from what the folder holds now.
fn write_manifest(
    study: &Study,
    opts: &RunOptions,
    started_utc: &str,
    ended_utc: Option<String>,
) -> Result<Manifest, RunnerError> {
    let dir = &opts.out_dir;
    let previous: Option<Manifest> = std::fs::read_to_string(dir.join("manifest.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    let mut shards: Vec<usize> = previous.map(|m| m.shards).unwrap_or_default();
    if !shards.contains(&opts.shard.0) {
        shards.push(opts.shard.0);
        shards.sort_unstable();
    }
    let manifest = summarise(
        study,
        dir,
        opts.shard.1,
        shards,
        started_utc.to_string(),
        ended_utc,
    )?;
    store_manifest(dir, &manifest)?;
    Ok(manifest)
}

/// Writes `manifest.json` into `dir`, atomically.
fn store_manifest(dir: &Path, manifest: &Manifest) -> Result<(), RunnerError> {
    let text = serde_json::to_string_pretty(manifest).expect("a manifest serialises");
    output::write_atomic(&dir.join("manifest.json"), &text)
        .map_err(|e| folder_error(dir, e.to_string()))
}

fn summarise(
    study: &Study,
    dir: &Path,
    shard_count: usize,
    shards: Vec<usize>,
    started_utc: String,
    ended_utc: Option<String>,
) -> Result<Manifest, RunnerError> {
    let table = output::read_runs(dir).map_err(RunnerError::Table)?;
    let mut status_counts = std::collections::BTreeMap::new();
    if let Some(ColumnData::Str(statuses)) = table.column("status") {
        for s in statuses.iter().flatten() {
            *status_counts.entry(s.clone()).or_insert(0) += 1;
        }
    }
    let runs_present = table.rows();
    Ok(Manifest {
        version: env!("CARGO_PKG_VERSION").to_string(),
        study: study.file.name.clone(),
        seed: study.file.seed,
        runs: study.runs(),
        chunk_runs: chunk_runs(study.runs()),
        shard_count,
        shards,
        started_utc,
        ended_utc,
        runs_present,
        status_counts,
        complete: runs_present == study.runs(),
    })
}

/// Reruns the runs named by `keep_timeseries` with a time series observer and writes
/// `timeseries/run-INDEX.parquet` for each.
pub fn keep_timeseries(study: &Study, dir: &Path) -> Result<Vec<usize>, RunnerError> {
    if study.file.keep_timeseries.is_empty() {
        return Ok(Vec::new());
    }
    let table = output::read_runs(dir).map_err(RunnerError::Table)?;
    let mut picked = Vec::new();
    for keep in &study.file.keep_timeseries {
        let index = match keep {
            KeepSpec::Run(i) => Some(*i),
            KeepSpec::Pick(spec) => pick(&table, spec),
        };
        if let Some(i) = index {
            if !picked.contains(&i) {
                picked.push(i);
            }
        }
    }
    std::fs::create_dir_all(dir.join("timeseries"))
        .map_err(|e| folder_error(dir, e.to_string()))?;
    for &i in &picked {
        let mut series = TimeSeries::default();
        run_one(study, i, Some(&mut series));
        sail_table::write_parquet(
            &output::timeseries_file(dir, i),
            &output::timeseries_table(&series),
        )
        .map_err(|e| RunnerError::Table(e.to_string()))?;
    }
    Ok(picked)
}

/// The run index with the worst (or best) value of a metric. Saturation times and days
/// to saturation are worst when smallest; everything else when largest.
fn pick(table: &sail_table::Table, spec: &str) -> Option<usize> {
    let (worst, metric) = match spec.split_once(':')? {
        ("worst", m) => (true, m),
        (_, m) => (false, m),
    };
    let column = if metric == "wheel_speed_max" {
        "wheel_speed_max_xy_rad_s"
    } else {
        metric
    };
    let smaller_is_worse = column.contains("saturation");
    let (Some(ColumnData::U64(index)), Some(ColumnData::F64(values))) =
        (table.column("run_index"), table.column(column))
    else {
        return None;
    };
    let want_max = worst != smaller_is_worse;
    index
        .iter()
        .zip(values)
        .filter_map(|(i, v)| v.map(|v| (*i as usize, v)))
        .max_by(|a, b| {
            if want_max {
                a.1.total_cmp(&b.1)
            } else {
                b.1.total_cmp(&a.1)
            }
            .then(b.0.cmp(&a.0))
        })
        .map(|(i, _)| i)
}

/// Combines shard folders into `out`: the same study in each, no chunk twice; then the
/// kept time series if the result is complete.
pub fn merge(inputs: &[PathBuf], out: &Path) -> Result<Manifest, RunnerError> {
    let Some(first) = inputs.first() else {
        return Err(folder_error(out, "give at least one folder to merge"));
    };
    let study_text = std::fs::read_to_string(first.join("study.toml"))
        .map_err(|e| folder_error(&first.join("study.toml"), e.to_string()))?;
    for dir in &inputs[1..] {
        let other = std::fs::read_to_string(dir.join("study.toml"))
            .map_err(|e| folder_error(&dir.join("study.toml"), e.to_string()))?;
        if other != study_text {
            return Err(folder_error(
                dir,
                format!("holds a different study from {}", first.display()),
            ));
        }
    }
    let study = Study::from_text(&study_text, &first.join("study.toml"), &Default::default())
        .map_err(|e| folder_error(first, e.to_string()))?;
    let mut owner: std::collections::BTreeMap<usize, &PathBuf> = std::collections::BTreeMap::new();
    for dir in inputs {
        for chunk in output::finished_chunks(dir) {
            if let Some(previous) = owner.insert(chunk, dir) {
                if previous != dir {
                    return Err(folder_error(
                        dir,
                        format!("part {chunk} is also in {}", previous.display()),
                    ));
                }
            }
        }
    }
    let opts = RunOptions {
        out_dir: out.to_path_buf(),
        threads: None,
        shard: (0, 1),
        resume: true,
    };
    prepare_folder(&study, &opts)?;
    let existing: std::collections::HashSet<usize> =
        output::finished_chunks(out).into_iter().collect();
    for (chunk, dir) in &owner {
        if existing.contains(chunk) || dir.as_path() == out {
            continue;
        }
        for (from, to) in [
            (
                output::offloads_part(dir, *chunk),
                output::offloads_part(out, *chunk),
            ),
            (
                output::runs_part(dir, *chunk),
                output::runs_part(out, *chunk),
            ),
        ] {
            copy_atomic(&from, &to)?;
        }
    }
    // The merged folder holds the union of the inputs' shards.
    let inputs_manifests: Vec<Manifest> = inputs
        .iter()
        .filter_map(|d| std::fs::read_to_string(d.join("manifest.json")).ok())
        .filter_map(|t| serde_json::from_str(&t).ok())
        .collect();
    let shard_count = inputs_manifests
        .iter()
        .map(|m| m.shard_count)
        .max()
        .unwrap_or(1);
    let mut shards: Vec<usize> = inputs_manifests
        .iter()
        .flat_map(|m| m.shards.iter().copied())
        .collect();
    shards.sort_unstable();
    shards.dedup();
    let started = inputs_manifests
        .iter()
        .map(|m| m.started_utc.clone())
        .min()
        .unwrap_or_else(output::now_utc);
    let manifest = summarise(
        &study,
        out,
        shard_count,
        shards,
        started,
        Some(output::now_utc()),
    )?;
    store_manifest(out, &manifest)?;
    if manifest.complete {
        keep_timeseries(&study, out)?;
    }
    Ok(manifest)
}

fn copy_atomic(from: &Path, to: &Path) -> Result<(), RunnerError> {
    let mut temporary = to.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = PathBuf::from(temporary);
    std::fs::copy(from, &temporary).map_err(|e| folder_error(from, format!("cannot copy: {e}")))?;
    std::fs::rename(&temporary, to).map_err(|e| folder_error(to, e.to_string()))
}
