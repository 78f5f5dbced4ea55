//! `sail`: Monte Carlo sensitivity analysis of solar-sail attitude control.
//!
//! A thin command line over the library crates; each subcommand lives in its own module.

mod env_cmd;
mod report_cmd;
mod rrd;
mod run_cmd;
mod scenario_cmd;
mod shard;
mod study_cmd;
mod view_cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Solar-sail attitude control: environment models, simulations and studies.
#[derive(Parser)]
#[command(name = "sail", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print what every environment model returns at one time and place, as JSON.
    Env(env_cmd::EnvArgs),
    /// List or show the scenario presets.
    #[command(subcommand)]
    Scenario(scenario_cmd::ScenarioCommand),
    /// Run one simulation (Model A or B) and report its metrics.
    Run(run_cmd::RunArgs),
    /// List, check, run, rerun, merge and follow studies: many sampled runs in parallel,
    /// to Parquet.
    #[command(subcommand)]
    Study(study_cmd::StudyCommand),
    /// Write the report of a study folder: findings, tables and figures.
    Report(report_cmd::ReportArgs),
    /// Recompute runs of a study folder (one, or the worst by a metric) and write their
    /// Rerun recordings (.rrd), checked against the stored metrics.
    View(view_cmd::ViewArgs),
}

fn main() -> ExitCode {
    restore_default_sigpipe();
    // The models' first-use costs, paid on another core while this one parses (if the
    // system grants no thread, the first use pays them as before).
    let _ = std::thread::Builder::new()
        .name("warm-up".into())
        .spawn(sail_env::warm_up);
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Env(args) => env_cmd::run(&args),
        Command::Scenario(command) => scenario_cmd::run(&command),
        Command::Run(args) => run_cmd::run_command(&args),
        Command::Study(command) => study_cmd::run(&command),
        Command::Report(args) => report_cmd::run(&args),
        Command::View(args) => view_cmd::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("sail: {error:#}");
            ExitCode::from(2)
        }
    }
}

/// Lets the process end quietly, as Unix tools do, when the reader of its output goes away
/// (`sail study list | head`): Rust ignores SIGPIPE, and `println!` would then panic.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first in `main`, before any other thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
