//! `sail report`: reports made from simulations, for now the paper reproduction
//! (Boughton & Yang §4, Figs. 6–12).

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// Arguments of `sail report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    #[command(subcommand)]
    report: Report,
}

/// The reports.
#[derive(Subcommand, Debug)]
enum Report {
    /// Reproduce the paper's section 4 (Models A and B on both presets, the sensitivity
    /// cases of 4.4.1–4.4.4, true Sun pointing): writes DIR/paper-reproduction.md and its
    /// PNG figures in DIR/paper-reproduction/.
    #[command(after_help = "\
Example:
  sail report paper --out reports

Runs about twenty week-long simulations (a few seconds in a release build) and prints one
progress line per run and per file to stderr. The output has no timestamps: running it
again rewrites the same files.")]
    Paper {
        /// Output folder (created if missing).
        #[arg(long, value_name = "DIR", default_value = "reports")]
        out: PathBuf,
    },
}

/// Runs `sail report`.
pub fn run(args: &ReportArgs) -> Result<()> {
    match &args.report {
        Report::Paper { out } => {
            let started = std::time::Instant::now();
            let written =
                sail_report::paper_reproduction(out, &mut |line| eprintln!("sail report: {line}"))
                    .with_context(|| format!("cannot write the report into {}", out.display()))?;
            eprintln!(
                "sail report: {} runs, {} figures, {} in {:.1} s",
                written.runs,
                written.figures.len(),
                written.markdown.display(),
                started.elapsed().as_secs_f64()
            );
            Ok(())
        }
    }
}
