//! `sail run`: one simulation, with a summary, JSON metrics, and optionally its time
//! series and its Rerun recording.

use crate::scenario_cmd;
use anyhow::{bail, Context, Result};
use clap::Args;
use sail_dynamics::{run, MetricsObserver, Observer, RunReport, TimeSeries};
use sail_report::table::count;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Arguments of `sail run`.
#[derive(Args, Debug)]
#[command(after_help = "\
Examples:
  sail run paper-model-a
  sail run paper-model-b --days 2 --json
  sail run paper-model-b --set spacecraft.residual_dipole_a_m2=[0.11547,0.11547,0.11547]
  sail run my-scenario.toml --timeseries run.csv
  sail run paper-model-b --days 7 --rrd week.rrd       (then: rerun week.rrd)

Paths for --set are the ones `sail scenario show NAME` prints; array elements take an
index (sail.cop_srp_m.0). Exit status 0 whenever the simulation ran, saturated or not.")]
pub struct RunArgs {
    /// A preset name (see `sail scenario list`) or a scenario TOML file.
    scenario: String,
    /// Length of the run in days (overrides the scenario's duration_days).
    #[arg(long, allow_negative_numbers = true)]
    days: Option<f64>,
    /// Override a scenario field: PATH=VALUE (repeatable).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    set: Vec<String>,
    /// Print the metrics as one JSON object instead of a summary.
    #[arg(long)]
    json: bool,
    /// Write one row per control step to FILE (.csv or .parquet).
    #[arg(long, value_name = "FILE")]
    timeseries: Option<String>,
    /// Write the run's Rerun recording to FILE.rrd (open it with `rerun FILE.rrd`).
    #[arg(long, value_name = "FILE.rrd")]
    rrd: Option<PathBuf>,
    /// Seconds of simulated time between recorded steps of --rrd (events and the last
    /// step are always kept).
    #[arg(long, value_name = "SECONDS", default_value_t = crate::rrd::DEFAULT_EVERY_S, requires = "rrd", allow_negative_numbers = true)]
    #[cfg_attr(not(feature = "rerun"), allow(dead_code))]
    every: f64,
}

/// Runs `sail run`.
pub fn run_command(args: &RunArgs) -> Result<()> {
    let mut scenario = scenario_cmd::load(&args.scenario)?;
    scenario_cmd::apply_overrides(&mut scenario, &args.set, args.days)?;
    if let Some(path) = &args.timeseries {
        check_timeseries_target(path)?;
    }
    #[cfg(not(feature = "rerun"))]
    if args.rrd.is_some() {
        return Err(crate::rrd::unsupported("--rrd"));
    }
    #[cfg(feature = "rerun")]
    let mut recorder = match &args.rrd {
        Some(path) => {
            crate::rrd::check_every(args.every)?;
            crate::rrd::check_target("--rrd", path)?;
            Some(crate::rrd::recorder(&scenario, args.every))
        }
        None => None,
    };
    let mut metrics = MetricsObserver::new(&scenario);
    let mut series = args.timeseries.as_ref().map(|_| TimeSeries::default());
    let started = std::time::Instant::now();
    let summary = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut metrics];
        if let Some(series) = series.as_mut() {
            observers.push(series);
        }
        #[cfg(feature = "rerun")]
        if let Some(recorder) = recorder.as_mut() {
            observers.push(recorder);
        }
        run(&scenario, &mut observers)?
    };
    let elapsed = started.elapsed();
    let report = RunReport::new(&scenario, &summary, metrics.finish());
    if let (Some(path), Some(series)) = (&args.timeseries, &series) {
        write_timeseries(path, series)?;
    }
    #[cfg(feature = "rerun")]
    let recording = match (recorder, &args.rrd) {
        (Some(recorder), Some(path)) => {
            let written =
                crate::rrd::write_single_run(recorder, path, &scenario, &report, &args.set)?;
            Some(format!(
                "recording: {} ({})",
                path.display(),
                crate::rrd::describe(&written, args.every)
            ))
        }
        _ => None,
    };
    #[cfg(not(feature = "rerun"))]
    let recording: Option<String> = None;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        // stdout holds the JSON alone.
        if let Some(line) = &recording {
            eprintln!("{line}");
        }
    } else {
        print_summary(&report, elapsed);
        if let Some(path) = &args.timeseries {
            println!(
                "time series: {path} ({} rows)",
                series.as_ref().map_or(0, TimeSeries::rows)
            );
        }
        if let Some(line) = &recording {
            println!("{line}");
        }
    }
    Ok(())
}

pub fn check_timeseries_target(path: &str) -> Result<()> {
    let extension = Path::new(path)
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("");
    if !matches!(extension, "csv" | "parquet") {
        bail!("--timeseries {path}: the file name must end in .csv or .parquet");
    }
    let parent = Path::new(path)
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !parent.is_dir() {
        bail!(
            "--timeseries {path}: the folder {} does not exist",
            parent.display()
        );
    }
    Ok(())
}

/// Writes the series to a temporary name beside `path` and renames it into place.
pub fn write_timeseries(path: &str, series: &TimeSeries) -> Result<()> {
    if path.ends_with(".parquet") {
        return Ok(sail_table::write_parquet(
            Path::new(path),
            &sail_study::output::timeseries_table(series),
        )?);
    }
    let temporary = format!("{path}.partial");
    write_csv(&temporary, series).with_context(|| format!("cannot write {path}"))?;
    std::fs::rename(&temporary, path).with_context(|| format!("cannot write {path}"))?;
    Ok(())
}

fn write_csv(path: &str, series: &TimeSeries) -> Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(out, "{}", series.names.join(","))?;
    for row in 0..series.rows() {
        let line: Vec<String> = series
            .columns
            .iter()
            .map(|c| format!("{}", c[row]))
            .collect();
        writeln!(out, "{}", line.join(","))?;
    }
    out.flush()?;
    Ok(())
}

/// `7.59e-6`, or `0`.
fn sci(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else {
        format!("{v:.2e}")
    }
}

fn print_summary(r: &RunReport, elapsed: std::time::Duration) {
    let m = &r.metrics;
    let hours = |v: Option<f64>| v.map_or("none".to_string(), |s| format!("{:.2} h", s / 3600.0));
    println!(
        "scenario        {} ({:.2} days, {}, {}; {:.2} s wall)",
        r.scenario,
        m.t_end_s / 86_400.0,
        count(m.steps, "step"),
        r.status,
        elapsed.as_secs_f64()
    );
    if let Some(message) = &r.message {
        println!("failure         {message}");
    }
    let t = &m.saturation_time_s;
    println!(
        "saturation      x {}, y {}, z {}",
        hours(t[0]),
        hours(t[1]),
        hours(t[2])
    );
    let (w, f) = (&m.wheel_speed_max_rad_s, &m.wheel_speed_final_rad_s);
    println!(
        "wheel max |ω|   x {:.0}, y {:.0}, z {:.0} rad/s over the whole run (limit {:.0}; final {:.0}, {:.0}, {:.0})",
        w[0], w[1], w[2], m.wheel_speed_limit_rad_s, f[0], f[1], f[2]
    );
    let e = |v: Option<f64>| v.map_or("-".to_string(), sci);
    let p = &m.pointing_error_settled_max_rad;
    println!(
        "pointing error  x {}, y {}, z {}, total {} rad (settled Earth mode: 20 min after a switch, before any saturation)",
        e(p[0]),
        e(p[1]),
        e(p[2]),
        e(m.pointing_error_settled_max_total_rad)
    );
    let tumbling = if m.first_saturation_time_s().is_some() && m.error_angle_max_rad > 1.0 {
        " (attitude lost after the saturation)"
    } else {
        ""
    };
    println!(
        "                largest error rotation over the whole run, any mode: {} rad{tumbling}",
        sci(m.error_angle_max_rad)
    );
    println!(
        "offloads        {} (Sun mode {:.2} % of the time)",
        m.offloads.len(),
        100.0 * m.sun_mode_fraction
    );
    for (k, o) in m.offloads.iter().enumerate() {
        let (start, length) = (o.start_s / 3600.0, o.duration_s / 3600.0);
        match o.end_s {
            Some(end) => println!(
                "  {:>2}. {start:7.2} h → {:7.2} h ({length:.2} h)",
                k + 1,
                end / 3600.0
            ),
            None => println!(
                "  {:>2}. {start:7.2} h → open at the end ({length:.2} h so far)",
                k + 1
            ),
        }
    }
    println!(
        "longest slew    {}",
        m.slew_time_max_s
            .map_or("none".into(), |s| format!("{:.1} min", s / 60.0))
    );
    let t = &m.rcd_torque_max_nm;
    println!(
        "RCD torque max  x {}, y {}, z {} N m; ON x {:.2} h, y {:.2} h",
        sci(t[0]),
        sci(t[1]),
        sci(t[2]),
        m.rcd_on_time_s[0] / 3600.0,
        m.rcd_on_time_s[1] / 3600.0
    );
    let d = &m.disturbance_torque_max_nm;
    println!(
        "disturbance max x {}, y {}, z {} N m (SRP + drag + magnetic)",
        sci(d[0]),
        sci(d[1]),
        sci(d[2])
    );
    let secular = |i: usize| {
        m.disturbance_momentum_secular_nms_per_day[i].map_or("-".into(), |v| format!("{v:+.2e}"))
    };
    let cyclic =
        |i: usize| m.disturbance_momentum_cyclic_nms[i].map_or("-".into(), |v| format!("{v:.1e}"));
    println!(
        "momentum        secular x {}, y {}, z {} N m s/day; cyclic ±{}, ±{}, ±{} N m s (before any saturation)",
        secular(0), secular(1), secular(2), cyclic(0), cyclic(1), cyclic(2)
    );
    let z_end = match (m.wheel_z_saturation_days, m.wheel_z_saturation_extrapolated) {
        (Some(d), false) => format!("saturated on day {d:.2}"),
        (Some(d), true) => format!("extrapolated to saturate on day {d:.1}"),
        (None, _) => "drifting away from its limit".into(),
    };
    println!(
        "Z wheel         {:+.1} rad/s per day over the whole run; {z_end}",
        m.wheel_z_rate_rad_s_per_day
    );
}
