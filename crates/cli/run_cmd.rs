//! `sail run`: one simulation, with a summary, JSON metrics and an optional time series.

use crate::scenario_cmd;
use anyhow::{bail, Context, Result};
use clap::Args;
use sail_dynamics::{run, MetricsObserver, RunReport, TimeSeries};
use std::io::Write;
use std::path::Path;

/// Arguments of `sail run`.
#[derive(Args, Debug)]
#[command(after_help = "\
Examples:
  sail run paper-model-a
  sail run paper-model-b --days 2 --json
  sail run paper-model-b --set spacecraft.residual_dipole_a_m2=[0.11547,0.11547,0.11547]
  sail run my-scenario.toml --timeseries run.csv

Paths for --set are the ones `sail scenario show NAME` prints; array elements take an
index (sail.cop_srp_m.0). Exit status 0 whenever the simulation ran, saturated or not.")]
pub struct RunArgs {
    /// A preset name (see `sail scenario list`) or a scenario TOML file.
    scenario: String,
    /// Length of the run in days (overrides the scenario).
    #[arg(long)]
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
}

/// Runs `sail run`.
pub fn run_command(args: &RunArgs) -> Result<()> {
    let mut scenario = scenario_cmd::load(&args.scenario)?;
    scenario_cmd::apply_overrides(&mut scenario, &args.set)?;
    if let Some(days) = args.days {
        sail_dynamics::paths::set(&mut scenario, "duration_days", toml::Value::Float(days))
            .map_err(|e| anyhow::anyhow!("--days: {e}"))?;
    }
    if let Some(path) = &args.timeseries {
        check_timeseries_target(path)?;
    }
    let mut metrics = MetricsObserver::new(&scenario);
    let started = std::time::Instant::now();
    let (summary, series) = if args.timeseries.is_some() {
        let mut both = (metrics, TimeSeries::default());
        let summary = run(&scenario, &mut both)?;
        metrics = both.0;
        (summary, Some(both.1))
    } else {
        (run(&scenario, &mut metrics)?, None)
    };
    let elapsed = started.elapsed();
    let report = RunReport::new(&scenario, &summary, &metrics.finish());
    if let (Some(path), Some(series)) = (&args.timeseries, &series) {
        write_timeseries(path, series)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_summary(&report, elapsed);
        if let Some(path) = &args.timeseries {
            println!(
                "time series: {path} ({} rows)",
                series.as_ref().map_or(0, TimeSeries::rows)
            );
        }
    }
    Ok(())
}

fn check_timeseries_target(path: &str) -> Result<()> {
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
fn write_timeseries(path: &str, series: &TimeSeries) -> Result<()> {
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

fn print_summary(r: &RunReport, elapsed: std::time::Duration) {
    let opt =
        |v: Option<f64>, unit: &str| v.map_or("none".to_string(), |x| format!("{x:.2} {unit}"));
    println!(
        "scenario        {} ({:.2} days, {} steps, {}; {:.2} s wall)",
        r.scenario,
        r.days,
        r.steps,
        r.status,
        elapsed.as_secs_f64()
    );
    if let Some(m) = &r.message {
        println!("failure         {m}");
    }
    println!(
        "saturation      x {}, y {}, z {}",
        opt(r.saturation_time_h.x, "h"),
        opt(r.saturation_time_h.y, "h"),
        opt(r.saturation_time_h.z, "h")
    );
    let w = &r.wheel_speed_max_abs_rad_s;
    let f = &r.wheel_speed_final_rad_s;
    println!(
        "wheel max |ω|   x {:.0}, y {:.0}, z {:.0} rad/s (final {:.0}, {:.0}, {:.0})",
        w.x, w.y, w.z, f.x, f.y, f.z
    );
    let p = &r.pointing_error_max_rad;
    let e = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3e}"));
    println!(
        "pointing error  x {}, y {}, z {}, total {} rad",
        e(p.x),
        e(p.y),
        e(p.z),
        e(p.total)
    );
    println!(
        "offloads        {} (Sun mode {:.2} % of the time)",
        r.offloads.len(),
        100.0 * r.sun_mode_fraction
    );
    for (k, o) in r.offloads.iter().enumerate() {
        match o.end_h {
            Some(end) => println!(
                "  {:>2}. {:7.2} h → {:7.2} h ({:.2} h)",
                k + 1,
                o.start_h,
                end,
                end - o.start_h
            ),
            None => println!("  {:>2}. {:7.2} h → (open at the end)", k + 1, o.start_h),
        }
    }
    println!("longest slew    {}", opt(r.slew_time_max_min, "min"));
    let t = &r.rcd_torque_max_nm;
    println!(
        "RCD torque max  x {:.2e}, y {:.2e}, z {:.2e} N m",
        t.x, t.y, t.z
    );
    let d = &r.disturbance_torque_max_nm;
    println!(
        "disturbance max x {:.2e}, y {:.2e}, z {:.2e} N m (SRP + drag + magnetic)",
        d.x, d.y, d.z
    );
    println!(
        "Z-wheel drift   {:.1} rad/s per day; saturation in {}",
        r.wheel_z_rate_rad_s_per_day,
        opt(r.wheel_z_saturation_days, "days")
    );
}
