//! Instructions executed by `sail run` (issue 10), counted by valgrind's callgrind: a
//! figure that, unlike wall time on a shared virtual machine, does not drift between
//! sessions, so a change's cost can be compared with a number quoted earlier. Prints the
//! count for a 1-hour run (the fixed cost of a process) and for 7-day runs; says so and
//! counts nothing where valgrind is not installed.
//!
//! `cargo bench --bench instructions`

#[path = "common/processes.rs"]
mod processes;

use std::process::{Command, Stdio};

/// The instructions callgrind counts for one `sail` process with `args`.
fn instructions(args: &[&str]) -> u64 {
    let out = std::env::temp_dir().join(format!("sail-callgrind-{}.out", std::process::id()));
    let output = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", out.display()))
        .arg(env!("CARGO_BIN_EXE_sail"))
        .args(args)
        .stdout(Stdio::null())
        .output()
        .expect("valgrind runs");
    let _ = std::fs::remove_file(&out);
    assert!(
        output.status.success(),
        "valgrind sail {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    // callgrind's summary line on stderr: "==PID== Collected : N".
    let stderr = String::from_utf8_lossy(&output.stderr);
    stderr
        .lines()
        .find_map(|line| line.split("Collected :").nth(1))
        .and_then(|n| n.trim().parse().ok())
        .expect("callgrind reports the instructions it collected")
}

fn main() {
    let found = Command::new("valgrind")
        .arg("--version")
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !found {
        println!("valgrind is not installed: nothing counted (apt install valgrind)");
        return;
    }
    println!("{:<48} {:>14}", "process", "instructions");
    for (what, args) in processes::PROCESSES {
        println!("{what:<48} {:>12.1} M", instructions(args) as f64 / 1e6);
    }
}
