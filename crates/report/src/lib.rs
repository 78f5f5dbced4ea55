//! # sail-report: reports of the sail simulator
//!
//! [`paper_reproduction`] writes `paper-reproduction.md` and its PNG figures: every
//! number of Boughton & Yang §4 (Model A §4.2, Model B §4.3, the sensitivity cases of
//! §4.4.1–4.4.4) beside ours, for both presets (`paper` and `simulink-head`, MODEL.md),
//! with a reason wherever they differ, and plots like the paper's Figs. 6–12.
//!
//! Data flow: a [`Case`] (a preset plus `--set`-style overrides, applied with
//! [`sail_dynamics::paths::set`]) is run once through [`sail_dynamics::run`] with
//! [`sail_dynamics::MetricsObserver`], this crate's [`CaseStats`] (torques by mode,
//! slews, held pointing) and either a full [`sail_dynamics::TimeSeries`] (the four preset
//! runs, for Figs. 6–12) or a light [`WheelTrace`]; the results feed the tables and the
//! charts ([`plot`]). Nothing here depends on the wall clock, so the same code writes
//! the same report.
//!
//! ```no_run
//! let out = std::path::Path::new("reports");
//! let written = sail_report::paper_reproduction(out, &mut |line| eprintln!("{line}")).unwrap();
//! println!("{} ({} figures)", written.markdown.display(), written.figures.len());
//! ```

mod observers;
pub mod plot;
mod reproduction;

pub use observers::{ByMode, CaseStats, Range, Slew, WheelTrace};
pub use reproduction::{paper_reproduction, Case, CaseResult, Reproduction, FIGURE_DIR};

/// Why a report could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A case's override does not fit the scenario.
    #[error("case {case}: {source}")]
    Scenario {
        /// The case.
        case: String,
        /// What was wrong.
        source: sail_dynamics::paths::PathError,
    },
    /// The simulator refused the scenario.
    #[error("case {case}: {source}")]
    Run {
        /// The case.
        case: String,
        /// What was wrong.
        source: sail_dynamics::ScenarioError,
    },
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// A chart could not be drawn.
    #[error("cannot draw {path}: {message}")]
    Plot {
        /// The PNG file.
        path: String,
        /// What plotters said.
        message: String,
    },
}
