//! The `sail run` processes that `benches/process.rs` times and `benches/instructions.rs`
//! counts: a 7-day `paper-model-b` run, a 1-hour one (the fixed cost) and a 7-day
//! `physical-model-b` run.

/// (what, arguments of `sail`).
pub const PROCESSES: [(&str, &[&str]); 3] = [
    ("sail run paper-model-b (7 days)", &["run", "paper-model-b"]),
    (
        "sail run paper-model-b --days 0.0416667 (1 h)",
        &["run", "paper-model-b", "--days", "0.0416667"],
    ),
    (
        "sail run physical-model-b (7 days)",
        &["run", "physical-model-b"],
    ),
];
