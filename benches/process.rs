//! `sail run` as a whole process (start-up, tables, parsing, output), the way a user
//! meets it (issue 10): a 7-day `paper-model-b` run and a 1-hour one (the fixed cost).
//! Prints the best and the median wall time of 20 processes each.
//!
//! `cargo bench --bench process`

#[path = "common/processes.rs"]
mod processes;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn wall_times(args: &[&str], count: usize) -> Vec<Duration> {
    let mut times: Vec<Duration> = (0..count)
        .map(|_| {
            let started = Instant::now();
            let status = Command::new(env!("CARGO_BIN_EXE_sail"))
                .args(args)
                .stdout(Stdio::null())
                .status()
                .unwrap();
            assert!(status.success(), "sail {args:?} failed");
            started.elapsed()
        })
        .collect();
    times.sort();
    times
}

fn main() {
    println!("{:<44} {:>9} {:>9}", "process", "best", "median");
    for (what, args) in processes::PROCESSES {
        let times = wall_times(args, 20);
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        println!(
            "{what:<44} {:>6.1} ms {:>6.1} ms",
            ms(times[0]),
            ms(times[times.len() / 2])
        );
    }
}
