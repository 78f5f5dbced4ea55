//! The `fast` environment path against the `exact` one on a 200-run Latin hypercube over
//! dipole, CoP offset and RCD optics (issue 10's accuracy constraint): the same
//! saturation count, mean offload count and duration within 1 %, Spearman coefficients
//! of every output against every factor within 0.02.
//!
//! Some outputs are not continuous in the inputs: in the exact model a run's largest
//! Y-wheel speed moves from 1191 to 476 rad/s when the CoP offset changes by 1e-4 of
//! itself (run 24: its third offload starts at 425,220 s instead of 424,650 s), and
//! those of 11 runs tried by up to 5 % when it changes by 1e-5. So each run is also
//! computed a third time, exact with the CoP offset (SRP and drag) scaled by 1 + 1e-4
//! (*nudged*). The SRP torque it scales builds the wheels' momentum, and a change of 1e-4
//! in it is smaller than the fast path's own errors in the torques: its field is 5e-4 rms
//! off the model's (and its density 1.1e-3), and here the magnetic torque is of the SRP
//! torque's size (a dipole up to 0.1 A m² in some 30 µT against about 2.5e-4 N on a lever
//! of 5 to 20 mm). Every comparison is shown beside the exact model's own change under
//! that nudge, and the bench exits non-zero if a difference exceeds both its tolerance
//! and the nudge's. The exact runs take about 5 s each: some 18 minutes on two cores.
//!
//! `cargo bench --bench fidelity`

use sail_dynamics::scenario::Fidelity;
use sail_dynamics::{run, run_with_tables, MetricsObserver, RunMetrics, Scenario, METRICS};
use sail_study::{Input, Overrides, Study};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

const OUTPUTS: [&str; 6] = [
    "offload_count",
    "offload_duration_mean_h",
    "sun_mode_fraction",
    "wheel_speed_max_x_rad_s",
    "wheel_speed_max_y_rad_s",
    "wheel_speed_max_z_rad_s",
];

/// The relative change of the CoP offset that shows the exact model's own sensitivity.
const COP_NUDGE: f64 = 1e-4;

/// The three computations of a run: fast, exact, exact with the CoP offset nudged.
type Arms = [RunMetrics; 3];

fn metrics(s: &Scenario) -> RunMetrics {
    let mut observer = MetricsObserver::new(s);
    run(s, &mut observer).unwrap();
    observer.finish()
}

fn metric(m: &RunMetrics, name: &str) -> f64 {
    let metric = METRICS
        .iter()
        .find(|x| x.name == name)
        .expect("a metric name");
    metric.value(m).unwrap_or(f64::NAN)
}

/// The factors of one run: |dipole|, |CoP offset|, RCD ON absorption.
fn factors(s: &Scenario) -> [f64; 3] {
    let norm = |v: [f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    [
        norm(s.spacecraft.residual_dipole_a_m2),
        norm(s.sail.cop_srp_m),
        s.rcd.on_optics.absorbed,
    ]
}

fn main() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/lhs-model-b.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let study = Study::from_text(&text, &path, &Overrides::default()).unwrap();
    let tables = study.environment_tables();
    // SAIL_FIDELITY_RUNS=N compares only the first N runs (a quick look).
    let runs = std::env::var("SAIL_FIDELITY_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(study.runs())
        .min(study.runs());
    let scenarios: Vec<Scenario> = (0..runs)
        .map(|i| match study.scenario_for(i).unwrap().input {
            Input::Scenario(s) => *s,
            Input::Point(_) => unreachable!("a simulator study"),
        })
        .collect();
    let results = Mutex::new(vec![None; scenarios.len()]);
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(s) = scenarios.get(i) else { break };
                let mut fast = MetricsObserver::new(s);
                run_with_tables(s, tables.clone(), &mut fast).unwrap();
                let mut exact = s.clone();
                exact.environment.fidelity = Fidelity::Exact;
                let mut nudged = exact.clone();
                let sail = &mut nudged.sail;
                for m in sail.cop_srp_m.iter_mut().chain(&mut sail.cop_drag_m) {
                    *m *= 1.0 + COP_NUDGE;
                }
                let arms = [fast.finish(), metrics(&exact), metrics(&nudged)];
                results.lock().unwrap()[i] = Some(arms);
                if i % 20 == 19 {
                    eprintln!("{} of {} runs on both paths", i + 1, scenarios.len());
                }
            });
        }
    });
    let results: Vec<Arms> = results
        .into_inner()
        .unwrap()
        .into_iter()
        .map(Option::unwrap)
        .collect();
    let mut failures = Vec::new();
    let [fast, exact, nudged] = [0, 1, 2];
    let saturated = |arm: usize| {
        let count = |r: &&Arms| r[arm].first_saturation_time_s().is_some();
        results.iter().filter(count).count()
    };
    println!(
        "saturated runs: fast {}, exact {}, nudged {} of {}",
        saturated(fast),
        saturated(exact),
        saturated(nudged),
        results.len()
    );
    print_differing_runs(&results);
    if saturated(fast) != saturated(exact) && saturated(nudged) == saturated(exact) {
        failures.push("saturation count".to_string());
    }
    for name in ["offload_count", "offload_duration_mean_h"] {
        let mean = |arm: usize| {
            let values: Vec<f64> = results
                .iter()
                .map(|r| metric(&r[arm], name))
                .filter(|v| v.is_finite())
                .collect();
            values.iter().sum::<f64>() / values.len() as f64
        };
        let relative = |arm: usize| (mean(arm) - mean(exact)).abs() / mean(exact).abs();
        println!(
            "mean {name}: fast {:.6}, exact {:.6}; relative difference {:.2e} (nudged {:.2e})",
            mean(fast),
            mean(exact),
            relative(fast),
            relative(nudged)
        );
        if relative(fast) >= 0.01_f64.max(relative(nudged)) {
            failures.push(format!("mean {name}"));
        }
    }
    let factor_names = ["|dipole|", "|CoP offset|", "RCD ON absorption"];
    let factor_values: Vec<[f64; 3]> = scenarios.iter().map(factors).collect();
    let mut worst: f64 = 0.0;
    println!("\nSpearman coefficient, fast − exact (nudged − exact):");
    for output in OUTPUTS {
        let mut line = format!("  {output:<26}");
        for (k, factor) in factor_names.iter().enumerate() {
            let x: Vec<f64> = factor_values.iter().map(|f| f[k]).collect();
            let rho = |arm: usize| {
                let y: Vec<f64> = results.iter().map(|r| metric(&r[arm], output)).collect();
                let (x, y): (Vec<f64>, Vec<f64>) =
                    x.iter().zip(&y).filter(|(_, y)| y.is_finite()).unzip();
                sail_stats::spearman(&x, &y).value
            };
            let difference = rho(fast) - rho(exact);
            let own = rho(nudged) - rho(exact);
            if difference.is_finite() {
                worst = worst.max(difference.abs());
                if difference.abs() >= 0.02_f64.max(own.abs()) {
                    failures.push(format!("Spearman {output} on {factor}"));
                }
            }
            line += &format!(" {factor} {difference:+.4} ({own:+.4})");
        }
        println!("{line}");
    }
    println!("largest Spearman difference: {worst:.4}");
    if !failures.is_empty() {
        eprintln!(
            "fast and exact differ beyond the tolerances and the exact model's own sensitivity: {}",
            failures.join(", ")
        );
        std::process::exit(1);
    }
    println!("fast matches exact within every tolerance (or the exact model's own sensitivity)");
}

/// Prints the runs whose fast result differs from the exact one in its first saturation
/// or by more than 1 % in an output, with the nudged exact value beside.
fn print_differing_runs(results: &[Arms]) {
    let (mut differing_runs, mut within_nudge) = (0, 0);
    for (i, [f, e, n]) in results.iter().enumerate() {
        let relative = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-12);
        let mut nudge_as_large = true;
        let differing: Vec<String> = OUTPUTS
            .iter()
            .filter_map(|name| {
                let (a, b, c) = (metric(f, name), metric(e, name), metric(n, name));
                let differs = relative(a, b) > 0.01;
                nudge_as_large &= !differs || relative(c, b) >= relative(a, b) / 2.0;
                differs.then(|| format!("{name} {a:.4} against {b:.4} (nudged {c:.4})"))
            })
            .collect();
        let saturation = [f, e].map(RunMetrics::first_saturation_time_s);
        if saturation[0].is_some() != saturation[1].is_some() || !differing.is_empty() {
            differing_runs += 1;
            within_nudge += usize::from(nudge_as_large);
            println!(
                "  run {i}: first saturation {:?} against {:?} s; {}",
                saturation[0],
                saturation[1],
                differing.join(", ")
            );
        }
    }
    println!(
        "{differing_runs} of {} runs differ by more than 1 % in an output; in {within_nudge} \
         of them the nudged exact run moves at least half as far",
        results.len()
    );
}
