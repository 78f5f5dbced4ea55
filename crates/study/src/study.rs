//! Study files: what to vary, how to sample it, and the resolved study that every run,
//! shard and rerun is computed from.

use crate::distributions::{Distribution, Sampled};
use crate::expr::Expr;
use crate::sampling::{Design, Sampler};
use sail_dynamics::paths::{self, Document, PathError};
use sail_dynamics::Scenario;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::{Spanned, Value};

/// A study that cannot be used, with where and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {field}: {message}")]
pub struct StudyError {
    /// The study file.
    pub file: String,
    /// Line of the offending field (1-based; 0 if the file could not be read).
    pub line: usize,
    /// The field, e.g. `parameters[2].distribution`.
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

/// One uncertain parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    /// Scenario path, as `sail scenario show` prints it.
    pub path: String,
    /// How it is distributed.
    pub distribution: Distribution,
    /// Other paths that receive the same value (e.g. `sail.cop_drag_m` with `sail.cop_srp_m`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub also: Vec<String>,
}

/// A field computed from others after sampling (e.g. the absorbed share).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Derived {
    /// Scenario path to write.
    pub path: String,
    /// Expression over scenario paths (see [`crate::expr`]).
    pub expression: String,
}

/// A run whose time series is kept: an index, or `worst:METRIC` / `best:METRIC`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum KeepSpec {
    /// A run index.
    Run(usize),
    /// `worst:METRIC` or `best:METRIC`.
    Pick(String),
}

/// A study file as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Name (also the default output folder).
    pub name: String,
    /// What question the study answers.
    #[serde(default)]
    pub description: String,
    /// A preset name or a scenario file (relative to the study file).
    pub base: String,
    /// Runs asked for (design samplers round it; see [`Sampler`]).
    pub runs: usize,
    /// The study seed; run i's seed is a hash of (seed, i).
    pub seed: u64,
    /// Days per run (default: the base scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub days: Option<f64>,
    /// How the parameters are sampled.
    pub sampler: Sampler,
    /// Fixed overrides applied to the base scenario before sampling: `"path" = value`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub set: BTreeMap<String, Value>,
    /// The uncertain parameters.
    #[serde(default)]
    pub parameters: Vec<Spanned<Parameter>>,
    /// Derived fields, computed in order after the parameters are applied.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub derived: Vec<Spanned<Derived>>,
    /// Runs whose time series are kept.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub keep_timeseries: Vec<KeepSpec>,
    /// The resolved base scenario (written into an output folder's `study.toml`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario: Option<Scenario>,
}

/// A parameter ready to apply.
#[derive(Clone, Debug)]
struct Factor {
    parameter: Parameter,
    dims: usize,
    offset: usize,
}

/// A validated study: the base scenario, the design, and how to build any run.
#[derive(Clone, Debug)]
pub struct Study {
    /// The file as read, with `runs`, `days` and the resolved `scenario` filled in.
    pub file: StudyFile,
    /// Where it came from.
    pub source: PathBuf,
    /// The base scenario (after `set` and `days`).
    pub base: Scenario,
    /// The sampling design.
    pub design: Design,
    factors: Vec<Factor>,
    derived: Vec<(String, Expr)>,
    tables: std::sync::OnceLock<std::sync::Arc<sail_dynamics::EnvironmentTables>>,
}

/// The metrics `keep_timeseries` may pick by.
pub const PICKABLE_SHORTHANDS: [&str; 1] = ["wheel_speed_max"];

fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line of `key = …` inside the table that starts at byte `table_start` (the table's
/// own line if the key is not written there).
fn line_of_field(text: &str, table_start: usize, key: &str) -> usize {
    let first = line_of(text, table_start);
    text.lines()
        .enumerate()
        .skip(first)
        .take_while(|(_, l)| !l.trim_start().starts_with('['))
        .find(|(_, l)| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map_or(first, |(i, _)| i + 1)
}

/// The line where a top-level `key = …` is written, or 1.
fn line_of_key(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map_or(1, |i| i + 1)
}

/// Finds `studies/NAME.toml` for a bare name, or takes a path.
pub fn locate(name_or_file: &str) -> Result<PathBuf, StudyError> {
    let direct = Path::new(name_or_file);
    if direct.is_file() {
        return Ok(direct.to_path_buf());
    }
    let named = Path::new("studies").join(format!("{name_or_file}.toml"));
    if named.is_file() {
        return Ok(named);
    }
    let known: Vec<String> = std::fs::read_dir("studies")
        .map(|d| {
            let mut names: Vec<String> = d
                .filter_map(|e| e.ok())
                .filter_map(|e| {
                    e.path()
                        .file_stem()
                        .map(|s| s.to_string_lossy().into_owned())
                })
                .collect();
            names.sort();
            names
        })
        .unwrap_or_default();
    Err(StudyError {
        file: name_or_file.to_string(),
        line: 0,
        field: "study".into(),
        message: format!(
            "no such file, and no studies/{name_or_file}.toml; the studies here are: {}",
            if known.is_empty() {
                "(none: run from the repository root)".to_string()
            } else {
                known.join(", ")
            }
        ),
    })
}

/// What the command line may change in a study.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    /// `--runs`.
    pub runs: Option<usize>,
    /// `--days`.
    pub days: Option<f64>,
}

impl Study {
    /// Reads and validates a study file.
    pub fn load(path: &Path, overrides: &Overrides) -> Result<Study, StudyError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| StudyError {
            file: file.clone(),
            line: 0,
            field: "study".into(),
            message: format!("cannot read: {e}"),
        })?;
        Self::from_text(&text, path, overrides)
    }

    /// Validates a study from its text; `path` names it in errors and anchors a relative
    /// `base`.
    pub fn from_text(text: &str, path: &Path, overrides: &Overrides) -> Result<Study, StudyError> {
        let file = path.display().to_string();
        let error = |line: usize, field: &str, message: String| StudyError {
            file: file.clone(),
            line,
            field: field.to_string(),
            message,
        };
        let mut study: StudyFile = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| line_of(text, s.start));
            let message = e
                .message()
                .trim()
                .replace("usize", "a whole number")
                .replace("u64", "a whole number");
            // The field: quoted in the message (unknown or missing fields), else the key
            // written on the offending line.
            let key_on_line = text
                .lines()
                .nth(line - 1)
                .and_then(|l| l.split_once('='))
                .map(|(k, _)| k.trim().trim_matches('"').to_string());
            let quoted = (message.starts_with("unknown field")
                || message.starts_with("missing field"))
            .then(|| message.split('`').nth(1).map(str::to_string))
            .flatten();
            let field = quoted.or(key_on_line).unwrap_or_else(|| "study".into());
            error(line, &field, message)
        })?;
        if let Some(runs) = overrides.runs {
            study.runs = runs;
        }
        if let Some(days) = overrides.days {
            study.days = Some(days);
        }
        if study.runs == 0 {
            return Err(error(
                line_of_key(text, "runs"),
                "runs",
                "must be at least 1".into(),
            ));
        }
        if let Some(days) = study.days {
            if !(days.is_finite() && days > 0.0) {
                return Err(error(
                    line_of_key(text, "days"),
                    "days",
                    format!("is {days}; it must be > 0"),
                ));
            }
        }

        // The base scenario: the resolved one if the file carries it, else the preset or file.
        let base_line = line_of_key(text, "base");
        let mut base = match &study.scenario {
            Some(s) => s.clone(),
            None => resolve_base(&study.base, path).map_err(|m| error(base_line, "base", m))?,
        };
        let set_line = text
            .lines()
            .position(|l| l.trim() == "[set]")
            .map_or(1, |i| i + 1);
        for (key, value) in &study.set {
            paths::set_unchecked(&mut base, key, value.clone())
                .map_err(|e| error(set_line, &format!("set.{key}"), path_message(&e)))?;
        }
        if let Some(days) = study.days {
            base.duration_days = days;
        }
        sail_dynamics::validate(&base)
            .map_err(|e| error(set_line, &format!("scenario {}", e.path), e.message))?;

        let mut factors = Vec::new();
        let mut offset = 0;
        let mut seen = std::collections::HashSet::new();
        for (k, spanned) in study.parameters.iter().enumerate() {
            let p = spanned.get_ref();
            let start = spanned.span().start;
            let (path_line, line) = (
                line_of_field(text, start, "path"),
                line_of_field(text, start, "distribution"),
            );
            let field = format!("parameters[{k}]");
            for target in std::iter::once(&p.path).chain(&p.also) {
                if !seen.insert(target.clone()) {
                    return Err(error(
                        path_line,
                        &format!("{field}.path"),
                        format!("{target} is varied twice"),
                    ));
                }
                let current = paths::get(&base, target)
                    .map_err(|e| error(path_line, &format!("{field}.path"), path_message(&e)))?;
                let is_vector =
                    matches!(&current, Value::Array(a) if a.len() == 3 && a.iter().all(is_number));
                match (p.distribution.is_vector(), is_vector, is_number(&current)) {
                    (true, true, _) | (false, _, true) => {}
                    (true, false, _) => return Err(error(line, &format!("{field}.distribution"), format!("a vector distribution needs a 3-vector path; {target} holds {current}"))),
                    (false, _, false) => return Err(error(line, &format!("{field}.distribution"), format!("{target} holds {current}, not a number; use a vector-magnitude or vector-components distribution for 3-vectors, or a path with an index such as {target}.0"))),
                }
            }
            p.distribution
                .validate()
                .map_err(|m| error(line, &format!("{field}.distribution"), m))?;
            let dims = p.distribution.dims();
            factors.push(Factor {
                parameter: p.clone(),
                dims,
                offset,
            });
            offset += dims;
        }
        let mut derived = Vec::new();
        for (k, spanned) in study.derived.iter().enumerate() {
            let d = spanned.get_ref();
            let start = spanned.span().start;
            let (path_line, line) = (
                line_of_field(text, start, "path"),
                line_of_field(text, start, "expression"),
            );
            let field = format!("derived[{k}]");
            let expr = Expr::parse(&d.expression)
                .map_err(|m| error(line, &format!("{field}.expression"), m))?;
            for read in expr.paths() {
                paths::get_f64(&base, read)
                    .map_err(|e| error(line, &format!("{field}.expression"), path_message(&e)))?;
            }
            paths::get_f64(&base, &d.path)
                .map_err(|e| error(path_line, &format!("{field}.path"), path_message(&e)))?;
            derived.push((d.path.clone(), expr));
        }
        let dims: Vec<usize> = factors.iter().map(|f| f.dims).collect();
        let design = Design::new(&study.sampler, &dims, study.runs, study.seed)
            .map_err(|m| error(line_of_key(text, "sampler"), "sampler", m))?;
        for (k, keep) in study.keep_timeseries.iter().enumerate() {
            let field = format!("keep_timeseries[{k}]");
            let line = line_of_key(text, "keep_timeseries");
            match keep {
                KeepSpec::Run(i) if *i >= design.runs() => {
                    return Err(error(
                        line,
                        &field,
                        format!(
                            "run {i} does not exist; the study has {} runs",
                            design.runs()
                        ),
                    ))
                }
                KeepSpec::Pick(spec) => {
                    let metric = spec
                        .strip_prefix("worst:")
                        .or_else(|| spec.strip_prefix("best:"));
                    let known = metric.is_some_and(|m| {
                        PICKABLE_SHORTHANDS.contains(&m)
                            || crate::output::METRIC_COLUMNS.iter().any(|(c, _)| *c == m)
                    });
                    if !known {
                        return Err(error(line, &field, format!("{spec:?}: expected a run index or worst:METRIC / best:METRIC with METRIC one of wheel_speed_max, {}", crate::output::METRIC_COLUMNS.iter().map(|(c, _)| *c).collect::<Vec<_>>().join(", "))));
                    }
                }
                KeepSpec::Run(_) => {}
            }
        }
        study.runs = design.runs();
        study.scenario = Some(base.clone());
        Ok(Study {
            file: study,
            source: path.to_path_buf(),
            base,
            design,
            factors,
            derived,
            tables: Default::default(),
        })
    }

    /// The `fast` path's environment tables for the base epoch, built once and shared by
    /// every run (a run they do not cover builds its own).
    pub fn environment_tables(&self) -> std::sync::Arc<sail_dynamics::EnvironmentTables> {
        self.tables
            .get_or_init(|| {
                let epoch = sail_env_epoch(&self.base.epoch_utc);
                let span_s = (self.base.duration_days + 1.0) * 86_400.0;
                std::sync::Arc::new(sail_dynamics::EnvironmentTables::new(epoch, span_s))
            })
            .clone()
    }

    /// Number of runs.
    pub fn runs(&self) -> usize {
        self.design.runs()
    }

    /// Names of the parameter columns: each varied path (vector paths as `.0`, `.1`, `.2`).
    pub fn parameter_columns(&self) -> Vec<String> {
        let mut names = Vec::new();
        for f in &self.factors {
            for target in std::iter::once(&f.parameter.path).chain(&f.parameter.also) {
                if f.parameter.distribution.is_vector() {
                    names.extend((0..3).map(|i| format!("{target}.{i}")));
                } else {
                    names.push(target.clone());
                }
            }
        }
        names
    }

    /// The scenario of run `index`, and the parameter values read back from it (in
    /// [`Study::parameter_columns`] order). An `Err` is a run that rejects its values.
    pub fn scenario_for(&self, index: usize) -> Result<(Scenario, Vec<f64>), (String, Vec<f64>)> {
        let point = self.design.point(index);
        let mut doc = Document::new(&self.base);
        for f in &self.factors {
            let u = &point[f.offset..f.offset + f.dims];
            if f.dims > 0 && u.iter().any(Option::is_none) {
                continue; // one-at-a-time: this factor stays at the base value
            }
            let u: Vec<f64> = u.iter().map(|x| x.unwrap_or(0.5)).collect();
            let value = match f
                .parameter
                .distribution
                .sample(&u, current_value(&doc, &f.parameter.path))
            {
                Sampled::Scalar(v) => Value::Float(v),
                Sampled::Vector(v) => Value::Array(v.iter().map(|x| Value::Float(*x)).collect()),
            };
            for target in std::iter::once(&f.parameter.path).chain(&f.parameter.also) {
                doc.set(target, value.clone());
            }
        }
        let mut failure = None;
        for (path, expr) in &self.derived {
            let lookup = |p: &str| doc.get_f64(p).ok_or_else(|| format!("{p} is not a number"));
            match expr.eval(&lookup) {
                Ok(v) => {
                    doc.set(path, Value::Float(v));
                }
                Err(m) => failure = failure.or(Some(format!("derived {path}: {m}"))),
            }
        }
        let scenario = match doc.into_scenario() {
            Ok(s) => s,
            Err(m) => {
                return Err((
                    format!("the sampled values do not fit the scenario: {m}"),
                    vec![f64::NAN; self.parameter_columns().len()],
                ))
            }
        };
        // Read back from the typed scenario, so a value that did not land shows.
        let applied = Document::new(&scenario);
        let read_back = self
            .parameter_columns()
            .iter()
            .map(|c| applied.get_f64(c).unwrap_or(f64::NAN))
            .collect();
        match failure.map_or_else(
            || sail_dynamics::validate(&scenario).map_err(|e| e.to_string()),
            Err,
        ) {
            Ok(()) => Ok((scenario, read_back)),
            Err(m) => Err((m, read_back)),
        }
    }

    /// The resolved study as TOML: what an output folder's `study.toml` holds and what
    /// `rerun` and `--resume` read back.
    pub fn resolved_toml(&self) -> String {
        toml::to_string_pretty(&self.file).expect("a study always serialises")
    }
}

fn sail_env_epoch(utc: &str) -> sail_dynamics::Epoch {
    sail_dynamics::Epoch::from_utc_str(utc).expect("the base scenario is validated")
}

fn is_number(v: &Value) -> bool {
    matches!(v, Value::Float(_) | Value::Integer(_))
}

fn current_value(doc: &Document, path: &str) -> Sampled {
    match doc.get(path) {
        Some(Value::Array(a)) if a.len() == 3 => {
            let c = |i: usize| {
                a[i].as_float()
                    .or_else(|| a[i].as_integer().map(|x| x as f64))
                    .unwrap_or(0.0)
            };
            Sampled::Vector([c(0), c(1), c(2)])
        }
        _ => Sampled::Scalar(doc.get_f64(path).unwrap_or(0.0)),
    }
}

fn path_message(e: &PathError) -> String {
    e.to_string()
}

fn resolve_base(base: &str, study_path: &Path) -> Result<Scenario, String> {
    if let Some(s) = Scenario::preset(base) {
        return Ok(s);
    }
    let file = study_path.parent().unwrap_or(Path::new(".")).join(base);
    let text = std::fs::read_to_string(&file).map_err(|_| {
        format!(
            "{base:?} is neither a preset ({}) nor a scenario file next to the study",
            sail_dynamics::PRESET_NAMES.join(", ")
        )
    })?;
    let s = Scenario::from_toml_str(&text)
        .map_err(|e| format!("{}: {}", file.display(), e.message()))?;
    sail_dynamics::validate(&s).map_err(|e| format!("{}: {e}", file.display()))?;
    Ok(s)
}
