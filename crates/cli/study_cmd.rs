//! `sail study`: check, run, rerun and merge studies.

use anyhow::{anyhow, bail, Context, Result};
use clap::{Args, Subcommand};
use sail_study::runner::{self, Progress, RunOptions};
use sail_study::{locate, Overrides, Study};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// `sail study` subcommands.
#[derive(Subcommand, Debug)]
pub enum StudyCommand {
    /// Validate a study file without running it.
    Check {
        /// A study name (studies/NAME.toml) or a file.
        study: String,
        /// Override the number of runs.
        #[arg(long)]
        runs: Option<usize>,
        /// Override the days per run.
        #[arg(long)]
        days: Option<f64>,
    },
    /// Run a study (or one shard of it) into an output folder.
    Run(StudyRunArgs),
    /// Recompute one run of a finished study folder and print its metrics as JSON.
    Rerun {
        /// The study's output folder.
        dir: PathBuf,
        /// The run index.
        #[arg(long)]
        run: usize,
    },
    /// Combine shard folders of one study into one folder.
    Merge {
        /// The shard folders.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// The merged folder (may be one of the inputs).
        #[arg(long)]
        out: PathBuf,
    },
}

/// Arguments of `sail study run`.
#[derive(Args, Debug)]
#[command(after_help = "\
Examples:
  sail study run paper-dipole                       (studies/paper-dipole.toml → results/paper-dipole)
  sail study run paper-global --threads 2 --out /scratch/global
  sail study run paper-global --shard 3/8           (one of eight machines; then `sail study merge`)
  sail study run paper-global --resume              (after a kill: runs exactly what is missing)
  sail study run paper-model-b --runs 20 --days 1   (a quick trial)")]
pub struct StudyRunArgs {
    /// A study name (studies/NAME.toml) or a study file.
    study: String,
    /// Output folder (default: results/NAME).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Run shard K of N (1-based), e.g. 2/8; each machine of a job array runs one.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Run only the runs missing from the output folder.
    #[arg(long)]
    resume: bool,
    /// Override the number of runs.
    #[arg(long)]
    runs: Option<usize>,
    /// Override the days per run.
    #[arg(long)]
    days: Option<f64>,
}

fn load(study: &str, runs: Option<usize>, days: Option<f64>) -> Result<Study> {
    let path = locate(study)?;
    Ok(Study::load(&path, &Overrides { runs, days })?)
}

/// Runs `sail study`.
pub fn run(command: &StudyCommand) -> Result<()> {
    match command {
        StudyCommand::Check { study, runs, days } => {
            let s = load(study, *runs, *days)?;
            println!(
                "{}: ok — {} runs of {} days, {} parameter column(s): {}",
                s.source.display(),
                s.runs(),
                s.base.duration_days,
                s.parameter_columns().len(),
                s.parameter_columns().join(", ")
            );
            Ok(())
        }
        StudyCommand::Run(args) => run_study(args),
        StudyCommand::Rerun { dir, run } => {
            let study = load(
                dir.join("study.toml").to_str().unwrap_or_default(),
                None,
                None,
            )?;
            if *run >= study.runs() {
                bail!("--run {run}: the study has runs 0..{}", study.runs());
            }
            let row = runner::run_one(&study, *run, None);
            let mut value = match &row.report {
                Some(report) => serde_json::to_value(report)?,
                None => serde_json::json!({}),
            };
            value["run_index"] = serde_json::json!(row.run_index);
            value["seed"] = serde_json::json!(row.seed);
            value["status"] = serde_json::json!(row.status);
            value["message"] = serde_json::json!(row.message);
            let parameters: serde_json::Map<String, serde_json::Value> = study
                .parameter_columns()
                .into_iter()
                .zip(row.parameters)
                .map(|(k, v)| (k, serde_json::json!(v)))
                .collect();
            value["parameters"] = serde_json::Value::Object(parameters);
            println!("{}", serde_json::to_string_pretty(&value)?);
            Ok(())
        }
        StudyCommand::Merge { dirs, out } => {
            let manifest = runner::merge(dirs, out)?;
            println!(
                "{}: {} of {} runs{} ({})",
                out.display(),
                manifest.runs_present,
                manifest.runs,
                if manifest.complete {
                    ", complete"
                } else {
                    ", INCOMPLETE"
                },
                status_line(&manifest.status_counts)
            );
            Ok(())
        }
    }
}

fn parse_shard(text: &str) -> Result<(usize, usize)> {
    let parsed = text.split_once('/').and_then(|(k, n)| {
        Some((
            k.trim().parse::<usize>().ok()?,
            n.trim().parse::<usize>().ok()?,
        ))
    });
    match parsed {
        Some((k, n)) if n >= 1 && (1..=n).contains(&k) => Ok((k - 1, n)),
        _ => bail!("--shard {text:?}: expected K/N with 1 <= K <= N, e.g. 2/8"),
    }
}

fn status_line(counts: &std::collections::BTreeMap<String, usize>) -> String {
    counts
        .iter()
        .map(|(k, v)| format!("{v} {k}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn run_study(args: &StudyRunArgs) -> Result<()> {
    let study = load(&args.study, args.runs, args.days)?;
    let shard = args
        .shard
        .as_deref()
        .map(parse_shard)
        .transpose()?
        .unwrap_or((0, 1));
    if args.threads == Some(0) {
        bail!("--threads 0: give at least 1");
    }
    let out_dir = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("results").join(&study.file.name));
    let opts = RunOptions {
        out_dir: out_dir.clone(),
        threads: args.threads,
        shard,
        resume: args.resume,
    };
    let progress = Progress::default();
    eprintln!(
        "{}: {} runs of {} days ({}), shard {}/{}, into {}",
        study.file.name,
        study.runs(),
        study.base.duration_days,
        study.base.name,
        shard.0 + 1,
        shard.1,
        out_dir.display()
    );
    let started = Instant::now();
    let manifest = std::thread::scope(|scope| {
        let worker = scope.spawn(|| runner::run_study(&study, &opts, &progress));
        show_progress(&progress, started, || worker.is_finished());
        worker
            .join()
            .map_err(|_| anyhow!("the study runner panicked"))?
            .map_err(anyhow::Error::from)
    })
    .with_context(|| format!("study {}", study.file.name))?;
    let elapsed = started.elapsed().as_secs_f64();
    let done = progress.done.load(Ordering::Relaxed);
    eprintln!(
        "done: {done} runs in {elapsed:.1} s ({:.1} runs/s); folder holds {} of {} runs{} ({})",
        done as f64 / elapsed.max(1e-9),
        manifest.runs_present,
        manifest.runs,
        if manifest.complete { ", complete" } else { "" },
        status_line(&manifest.status_counts)
    );
    println!("{}", out_dir.display());
    Ok(())
}

/// Prints progress until `finished()`: a live line on a terminal, else a line every 10 s.
fn show_progress(progress: &Progress, started: Instant, finished: impl Fn() -> bool) {
    let terminal = std::io::stderr().is_terminal();
    let mut last_line = Instant::now();
    while !finished() {
        std::thread::sleep(Duration::from_millis(200));
        let (done, total, failed) = (
            progress.done.load(Ordering::Relaxed),
            progress.total.load(Ordering::Relaxed),
            progress.failed.load(Ordering::Relaxed),
        );
        let elapsed = started.elapsed().as_secs_f64();
        let rate = done as f64 / elapsed.max(1e-9);
        let eta = if done > 0 {
            format!("{:.0} s", (total.saturating_sub(done)) as f64 / rate)
        } else {
            "?".into()
        };
        let line = format!("{done}/{total} runs, {rate:.1} runs/s, ETA {eta}, {failed} failed");
        if terminal {
            eprint!("\r{line}   ");
        } else if last_line.elapsed() >= Duration::from_secs(10) {
            eprintln!("{line}");
            last_line = Instant::now();
        }
    }
    if terminal {
        eprintln!();
    }
}
