//! The output folder of a study: `study.toml`, `manifest.json`, `runs/part-*.parquet`,
//! `offloads/part-*.parquet` and `timeseries/run-*.parquet`.
//!
//! Every file is written to a temporary name and renamed, so a killed study leaves no half
//! file. A part holds one chunk of consecutive runs; chunks are numbered across the whole
//! study, so shards write disjoint parts and merging is a union of files.

use sail_dynamics::RunReport;
use sail_table::{ColumnData, Table};
use std::path::{Path, PathBuf};

/// One finished (or failed) run.
#[derive(Clone, Debug)]
pub struct RunRow {
    /// Run index.
    pub run_index: usize,
    /// Its seed.
    pub seed: u64,
    /// `completed`, `failed`, `rejected` or `panicked`.
    pub status: String,
    /// Why, when not completed.
    pub message: Option<String>,
    /// Wall-clock time of the run, ms (the one column that is not deterministic).
    pub wall_ms: f64,
    /// Parameter values read back from the scenario.
    pub parameters: Vec<f64>,
    /// The metrics, if the simulation ran.
    pub report: Option<RunReport>,
}

/// Metric columns: (name, how to read it from a report).
pub type MetricColumn = (&'static str, fn(&RunReport) -> Option<f64>);

fn offload_durations(r: &RunReport) -> impl Iterator<Item = f64> + '_ {
    r.offloads
        .iter()
        .filter_map(|o| o.end_h.map(|e| e - o.start_h))
}

/// Every metric of `sail run --json`, flattened, units in the names.
pub const METRIC_COLUMNS: [MetricColumn; 31] = [
    ("days", |r| Some(r.days)),
    ("steps", |r| Some(r.steps as f64)),
    ("saturation_time_x_h", |r| r.saturation_time_h.x),
    ("saturation_time_y_h", |r| r.saturation_time_h.y),
    ("saturation_time_z_h", |r| r.saturation_time_h.z),
    ("wheel_speed_max_abs_x_rad_s", |r| {
        Some(r.wheel_speed_max_abs_rad_s.x)
    }),
    ("wheel_speed_max_abs_y_rad_s", |r| {
        Some(r.wheel_speed_max_abs_rad_s.y)
    }),
    ("wheel_speed_max_abs_z_rad_s", |r| {
        Some(r.wheel_speed_max_abs_rad_s.z)
    }),
    ("wheel_speed_final_x_rad_s", |r| {
        Some(r.wheel_speed_final_rad_s.x)
    }),
    ("wheel_speed_final_y_rad_s", |r| {
        Some(r.wheel_speed_final_rad_s.y)
    }),
    ("wheel_speed_final_z_rad_s", |r| {
        Some(r.wheel_speed_final_rad_s.z)
    }),
    ("offload_count", |r| Some(r.offloads.len() as f64)),
    ("offload_duration_mean_h", |r| {
        let d: Vec<f64> = offload_durations(r).collect();
        (!d.is_empty()).then(|| d.iter().sum::<f64>() / d.len() as f64)
    }),
    ("offload_duration_max_h", |r| {
        offload_durations(r).reduce(f64::max)
    }),
    ("sun_mode_fraction", |r| Some(r.sun_mode_fraction)),
    ("pointing_error_max_x_rad", |r| r.pointing_error_max_rad.x),
    ("pointing_error_max_y_rad", |r| r.pointing_error_max_rad.y),
    ("pointing_error_max_z_rad", |r| r.pointing_error_max_rad.z),
    ("pointing_error_max_total_rad", |r| {
        r.pointing_error_max_rad.total
    }),
    ("slew_time_max_min", |r| r.slew_time_max_min),
    ("rcd_torque_max_x_nm", |r| Some(r.rcd_torque_max_nm.x)),
    ("rcd_torque_max_y_nm", |r| Some(r.rcd_torque_max_nm.y)),
    ("rcd_torque_max_z_nm", |r| Some(r.rcd_torque_max_nm.z)),
    ("wheel_z_rate_rad_s_per_day", |r| {
        Some(r.wheel_z_rate_rad_s_per_day)
    }),
    ("wheel_z_saturation_days", |r| r.wheel_z_saturation_days),
    ("disturbance_torque_max_x_nm", |r| {
        Some(r.disturbance_torque_max_nm.x)
    }),
    ("disturbance_torque_max_y_nm", |r| {
        Some(r.disturbance_torque_max_nm.y)
    }),
    ("disturbance_torque_max_z_nm", |r| {
        Some(r.disturbance_torque_max_nm.z)
    }),
    ("first_saturation_time_h", |r| {
        [
            r.saturation_time_h.x,
            r.saturation_time_h.y,
            r.saturation_time_h.z,
        ]
        .into_iter()
        .flatten()
        .reduce(f64::min)
    }),
    ("wheel_speed_max_xy_rad_s", |r| {
        Some(
            r.wheel_speed_max_abs_rad_s
                .x
                .max(r.wheel_speed_max_abs_rad_s.y),
        )
    }),
    ("offload_open_at_end", |r| {
        Some(f64::from(u8::from(
            r.offloads.last().is_some_and(|o| o.end_h.is_none()),
        )))
    }),
];

/// The runs table of a chunk.
pub fn runs_table(rows: &[RunRow], parameter_columns: &[String]) -> Table {
    let mut t = Table::default();
    t.push(
        "run_index",
        ColumnData::U64(rows.iter().map(|r| r.run_index as u64).collect()),
    );
    t.push(
        "seed",
        ColumnData::U64(rows.iter().map(|r| r.seed).collect()),
    );
    t.push(
        "status",
        ColumnData::Str(rows.iter().map(|r| Some(r.status.clone())).collect()),
    );
    t.push(
        "message",
        ColumnData::Str(rows.iter().map(|r| r.message.clone()).collect()),
    );
    t.push(
        "wall_ms",
        ColumnData::F64(rows.iter().map(|r| Some(r.wall_ms)).collect()),
    );
    for (k, name) in parameter_columns.iter().enumerate() {
        t.push(
            name,
            ColumnData::F64(
                rows.iter()
                    .map(|r| r.parameters.get(k).copied().filter(|v| !v.is_nan()))
                    .collect(),
            ),
        );
    }
    t.push(
        "saturated",
        ColumnData::Bool(
            rows.iter()
                .map(|r| r.report.as_ref().map(|x| x.saturated))
                .collect(),
        ),
    );
    for (name, read) in METRIC_COLUMNS {
        t.push(
            name,
            ColumnData::F64(
                rows.iter()
                    .map(|r| r.report.as_ref().and_then(read))
                    .collect(),
            ),
        );
    }
    t
}

/// The offload windows of a chunk, one row each.
pub fn offloads_table(rows: &[RunRow]) -> Table {
    let (mut run, mut index, mut start, mut end, mut duration) =
        (vec![], vec![], vec![], vec![], vec![]);
    for r in rows {
        for (k, o) in r.report.iter().flat_map(|x| x.offloads.iter()).enumerate() {
            run.push(r.run_index as u64);
            index.push(k as u64);
            start.push(Some(o.start_h));
            end.push(o.end_h);
            duration.push(o.end_h.map(|e| e - o.start_h));
        }
    }
    let mut t = Table::default();
    t.push("run_index", ColumnData::U64(run));
    t.push("offload_index", ColumnData::U64(index));
    t.push("start_h", ColumnData::F64(start));
    t.push("end_h", ColumnData::F64(end));
    t.push("duration_h", ColumnData::F64(duration));
    t
}

/// A run's time series as a table (every column a number).
pub fn timeseries_table(series: &sail_dynamics::TimeSeries) -> Table {
    let mut table = Table::default();
    for (name, values) in series.names.iter().zip(&series.columns) {
        table.push(
            name,
            ColumnData::F64(values.iter().copied().map(Some).collect()),
        );
    }
    table
}

/// `runs/part-CHUNK.parquet`.
pub fn runs_part(dir: &Path, chunk: usize) -> PathBuf {
    dir.join("runs").join(format!("part-{chunk:06}.parquet"))
}

/// `offloads/part-CHUNK.parquet`.
pub fn offloads_part(dir: &Path, chunk: usize) -> PathBuf {
    dir.join("offloads")
        .join(format!("part-{chunk:06}.parquet"))
}

/// `timeseries/run-INDEX.parquet`.
pub fn timeseries_file(dir: &Path, run: usize) -> PathBuf {
    dir.join("timeseries").join(format!("run-{run:06}.parquet"))
}

/// The chunks that have a complete runs part in `dir`.
pub fn finished_chunks(dir: &Path) -> Vec<usize> {
    let mut chunks: Vec<usize> = std::fs::read_dir(dir.join("runs"))
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_prefix("part-")?
                .strip_suffix(".parquet")?
                .parse()
                .ok()
        })
        .collect();
    chunks.sort_unstable();
    chunks
}

/// Every run of a folder, sorted by run index.
pub fn read_runs(dir: &Path) -> Result<Table, String> {
    read_all(dir, "runs")
}

/// Every offload window of a folder, sorted by run index.
pub fn read_offloads(dir: &Path) -> Result<Table, String> {
    read_all(dir, "offloads")
}

fn read_all(dir: &Path, sub: &str) -> Result<Table, String> {
    let mut table = Table::default();
    for chunk in finished_chunks(dir) {
        let path = dir.join(sub).join(format!("part-{chunk:06}.parquet"));
        let part = sail_table::read_parquet(&path).map_err(|e| e.to_string())?;
        table
            .append(part)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    if let Some(ColumnData::U64(index)) = table.column("run_index") {
        let mut order: Vec<usize> = (0..index.len()).collect();
        order.sort_by_key(|&i| index[i]);
        table = table.take(&order);
    }
    Ok(table)
}

/// Writes `text` to `path` through a temporary file and a rename.
pub fn write_atomic(path: &Path, text: &str) -> std::io::Result<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = PathBuf::from(temporary);
    std::fs::write(&temporary, text)?;
    std::fs::rename(&temporary, path)
}

/// UTC now, RFC 3339, whole seconds.
pub fn now_utc() -> String {
    let unix = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, secs) = ((unix / 86_400) as i64, unix % 86_400);
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}
