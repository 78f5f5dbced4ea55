//! # sail-dynamics: the paper's Models A and B
//!
//! A coupled orbit and attitude simulator of a flat solar sail with three reaction wheels
//! (Model A) and four reflectivity control devices with Earth/Sun two-mode momentum
//! offloading (Model B), after Boughton & Yang §3, with the conventions of `MODEL.md`.
//!
//! - [`Scenario`] is the complete description of a run (plain serde data, TOML at the
//!   edges), with the presets `paper-model-a`, `paper-model-b`, `simulink-head-model-a`
//!   and `simulink-head-model-b`; [`validate`] checks it, [`paths`] reads and writes its
//!   fields by TOML path.
//! - [`run`] owns the loop: the environment ([`environment`]), forces and torques
//!   ([`forces`]), the controllers ([`control`]) at the control period with zero-order
//!   hold, and the integrators ([`integrator`]). It tells an [`Observer`] about every
//!   control step and [`Event`], so metrics ([`MetricsObserver`]), time series and
//!   trajectory logs share one loop.
//!
//! ```no_run
//! use sail_dynamics::{run, MetricsObserver, Scenario};
//!
//! let scenario = Scenario::preset("paper-model-b").unwrap();
//! let mut metrics = MetricsObserver::new(&scenario);
//! let summary = run(&scenario, &mut metrics).unwrap();
//! let m = metrics.finish();
//! println!("{:?}: {} offloads", summary.status, m.offloads.len());
//! ```

pub mod attitude;
pub mod control;
pub mod environment;
pub mod forces;
pub mod integrator;
pub mod metrics;
pub mod orbit;
pub mod paths;
pub mod scenario;
pub mod simulation;
pub mod timeseries;
pub mod validate;

pub use environment::EnvironmentTables;
pub use metrics::{MetricsObserver, OffloadWindow, RunMetrics, RunReport};
pub use sail_env::Epoch;
pub use scenario::{Scenario, PRESET_NAMES};
pub use simulation::{
    run, run_with_tables, Event, Observer, RunStatus, RunSummary, StepSample, Torques,
};
pub use timeseries::TimeSeries;
pub use validate::{validate, ScenarioError};
