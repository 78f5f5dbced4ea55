//! The paper-reproduction report: the runs of Boughton & Yang §4, their tables beside
//! the paper's numbers, and the figures like its Figs. 6–12.

use crate::observers::{CaseStats, WheelTrace};
use crate::plot::{self, Panel, Series, AXIS_COLOURS, PALETTE};
use crate::ReportError;
use plotters::style::RGBColor;
use sail_dynamics::{
    paths, run, MetricsObserver, Observer, RunReport, Scenario, StepSample, TimeSeries,
};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod markdown;

/// The folder, inside the output folder, that holds the figures.
pub const FIGURE_DIR: &str = "paper-reproduction";
/// The markdown file's name.
const MARKDOWN: &str = "paper-reproduction.md";
/// Figure size, pixels: one panel.
const WIDE: (u32, u32) = (1000, 500);
/// The wheel traces keep a sample this often, s (the paper's 30 s step).
const TRACE_EVERY_S: f64 = 30.0;
/// The timestep cases of §4.4.1, s (30 s is the preset).
pub(crate) const STEPS_S: [u32; 4] = [1, 10, 60, 120];

/// The numbers the paper states in §4 (text, not read off the figures).
pub(crate) mod paper {
    /// §4.2: "saturation of reaction wheel X occurs just before 48 hours".
    pub const MODEL_A_X_SATURATION_H: f64 = 48.0;
    /// §4.2: maximum rotation angle error about X, Y, Z, rad.
    pub const MODEL_A_POINTING_RAD: [f64; 3] = [1.27e-3, 4.38e-4, 6.16e-5];
    /// §4.2: "combined maximum total pointing error", rad.
    pub const MODEL_A_POINTING_TOTAL_RAD: f64 = 3.85e-3;
    /// §4.2: SRP disturbance torque "up to nearly 1.2e-6 Nm in the X axis".
    pub const MODEL_A_SRP_X_NM: f64 = 1.2e-6;
    /// §4.3: "momentum offloading occurred four times".
    pub const MODEL_B_OFFLOADS: usize = 4;
    /// §4.3: Sun pointing lasted between 4 h 58 min and 5 h 22 min.
    pub const MODEL_B_WINDOW_H: [f64; 2] = [4.0 + 58.0 / 60.0, 5.0 + 22.0 / 60.0];
    /// §4.3: "running for 11.86% of the total simulated time".
    pub const MODEL_B_SUN_SHARE: f64 = 0.1186;
    /// §4.3: "rotation was conducted within 11 minutes to within 10°".
    pub const MODEL_B_SLEW_MIN: f64 = 11.0;
    /// §4.3: Y drag torque in Sun pointing "up to 1.2e-6 Nm".
    pub const MODEL_B_DRAG_Y_SUN_NM: f64 = 1.2e-6;
    /// §4.3: "A torque of up to 7.4e-6 Nm is produced from the RCDs".
    pub const MODEL_B_RCD_NM: f64 = 7.4e-6;
    /// §4.3: Z saturation "more than 50 days from extrapolation".
    pub const MODEL_B_Z_DAYS: f64 = 50.0;
    /// §4.4.2: Z saturation "after four days" with ‖M‖ = 0.2 A m².
    pub const DIPOLE_Z_DAYS: f64 = 4.0;
    /// §4.4.3: SRP torque in Sun pointing "up to 5.5e-6 Nm" with a 2.42 cm CoP offset.
    pub const COP_SRP_SUN_NM: f64 = 5.5e-6;
    /// §4.4.4: RCD torques "up to 4.7e-6 Nm" with the weaker ON optics.
    pub const OPTICS_RCD_NM: f64 = 4.7e-6;
    /// §4.4.4: "momentum offloading time is increased (~10 hours)".
    pub const OPTICS_WINDOW_H: f64 = 10.0;
}

/// One run of the report: a preset and `--set`-style overrides.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Short identifier, used in file names and the run list.
    pub id: String,
    /// The preset it starts from.
    pub preset: String,
    /// `(path, value)` overrides, in the text `sail run --set` takes.
    pub overrides: Vec<(String, String)>,
}

impl Case {
    fn new(id: &str, preset: &str, overrides: &[(&str, &str)]) -> Self {
        Self {
            id: id.to_string(),
            preset: preset.to_string(),
            overrides: overrides
                .iter()
                .map(|(p, v)| (p.to_string(), v.to_string()))
                .collect(),
        }
    }

    /// The scenario: the preset with the overrides applied and validated.
    pub fn scenario(&self) -> Result<Scenario, ReportError> {
        let mut s = Scenario::preset(&self.preset).ok_or_else(|| ReportError::Scenario {
            case: self.id.clone(),
            source: paths::PathError::Unknown {
                path: self.preset.clone(),
                nearest: sail_dynamics::PRESET_NAMES
                    .iter()
                    .map(|n| n.to_string())
                    .collect(),
            },
        })?;
        for (path, value) in &self.overrides {
            paths::set(&mut s, path, paths::parse_value(value)).map_err(|source| {
                ReportError::Scenario {
                    case: self.id.clone(),
                    source,
                }
            })?;
        }
        Ok(s)
    }

    /// The `sail run` command that repeats this case alone.
    pub fn command(&self) -> String {
        let mut c = format!("sail run {}", self.preset);
        for (p, v) in &self.overrides {
            let needs_quotes = v.contains(['[', '{', ' ', '"']);
            if needs_quotes {
                write!(c, " --set '{p}={v}'").unwrap();
            } else {
                write!(c, " --set {p}={v}").unwrap();
            }
        }
        c
    }
}

/// A finished case.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// What was run.
    pub case: Case,
    /// The scenario as run.
    pub scenario: Scenario,
    /// The run metrics (`sail run --json`).
    pub report: RunReport,
    /// The report's own statistics.
    pub stats: CaseStats,
    /// Wheel speeds every 30 s.
    pub trace: WheelTrace,
    /// Every step, for the runs plotted like Figs. 6–12.
    pub series: Option<TimeSeries>,
}

/// An optional full time series.
struct MaybeSeries(Option<TimeSeries>);

impl Observer for MaybeSeries {
    fn step(&mut self, sample: &StepSample) {
        if let Some(s) = &mut self.0 {
            s.step(sample);
        }
    }
}

fn run_case(case: &Case, keep_series: bool) -> Result<CaseResult, ReportError> {
    let scenario = case.scenario()?;
    let mut observer = (
        (MetricsObserver::new(&scenario), CaseStats::default()),
        (
            WheelTrace::new(TRACE_EVERY_S),
            MaybeSeries(keep_series.then(TimeSeries::default)),
        ),
    );
    let summary = run(&scenario, &mut observer).map_err(|source| ReportError::Run {
        case: case.id.clone(),
        source,
    })?;
    let ((metrics, stats), (trace, series)) = observer;
    let report = RunReport::new(&scenario, &summary, &metrics.finish());
    Ok(CaseResult {
        case: case.clone(),
        scenario,
        report,
        stats,
        trace,
        series: series.0,
    })
}

/// What [`paper_reproduction`] wrote.
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// The markdown file.
    pub markdown: PathBuf,
    /// The PNG figures, in the order the markdown shows them.
    pub figures: Vec<PathBuf>,
    /// Simulations run.
    pub runs: usize,
}

const PRESETS: [&str; 2] = ["paper", "simulink-head"];
pub(crate) const DIPOLE: &str = "[0.11547,0.11547,0.11547]";
pub(crate) const COP: &str = "[0.017112,0.017112,-0.15]";
pub(crate) const ON_OPTICS: &str = "{ specular = 0.4, diffuse = 0.3, absorbed = 0.3 }";
/// The NRLMSISE-00 drivers many front ends default to (a moderate, quiet Sun).
pub(crate) const FIXED_SPACE_WEATHER: &str = "{ f107 = 150, f107a = 150, ap = 4 }";

/// Every run of the report, in order. The four preset runs come first.
fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    for preset in PRESETS {
        for model in ["a", "b"] {
            let name = format!("{preset}-model-{model}");
            v.push(Case::new(&name, &name, &[]));
        }
    }
    for model in ["a", "b"] {
        let preset = format!("paper-model-{model}");
        for step in STEPS_S {
            let value = step.to_string();
            v.push(Case::new(
                &format!("step-{step}s-{model}"),
                &preset,
                &[("integrator.step_s", value.as_str())],
            ));
        }
        v.push(Case::new(
            &format!("dopri45-{model}"),
            &preset,
            &[
                ("integrator.method", "dopri45"),
                ("integrator.step_s", "30"),
                ("environment.slow_update_s", "120"),
            ],
        ));
    }
    for model in ["a", "b"] {
        let preset = format!("paper-model-{model}");
        v.push(Case::new(
            &format!("dipole-{model}"),
            &preset,
            &[("spacecraft.residual_dipole_a_m2", DIPOLE)],
        ));
        v.push(Case::new(
            &format!("cop-{model}"),
            &preset,
            &[("sail.cop_srp_m", COP), ("sail.cop_drag_m", COP)],
        ));
    }
    v.push(Case::new(
        "rcd-optics-b",
        "paper-model-b",
        &[("rcd.on_optics", ON_OPTICS)],
    ));
    v.push(Case::new(
        "sun-target-b",
        "paper-model-b",
        &[("modes.sun_target", "sun")],
    ));
    v.push(Case::new(
        "space-weather-b",
        "paper-model-b",
        &[("environment.space_weather", FIXED_SPACE_WEATHER)],
    ));
    v
}

/// Runs the simulations of the paper's §4 and writes `out_dir/paper-reproduction.md`
/// with its figures in `out_dir/paper-reproduction/`.
///
/// For both presets: Model A (§4.2, Figs. 6–8) and Model B (§4.3, Figs. 9–12); on the
/// `paper` preset, the sensitivity cases of §4.4.1 (timestep 1, 10, 30, 60, 120 s and
/// an adaptive reference), §4.4.2 (residual dipole 0.2 A m²), §4.4.3 (CoP offset
/// 2.42 cm) and §4.4.4 (RCD ON optics 0.4/0.3/0.3), true Sun pointing (MODEL.md
/// convention 4) and fixed atmosphere drivers (to test the drag of §4.3). `progress`
/// hears one line per run and per file.
pub fn paper_reproduction(
    out_dir: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Reproduction, ReportError> {
    let figure_dir = out_dir.join(FIGURE_DIR);
    std::fs::create_dir_all(&figure_dir).map_err(|source| ReportError::Io {
        path: figure_dir.display().to_string(),
        source,
    })?;
    let cases = cases();
    let mut results = Vec::with_capacity(cases.len());
    for (k, case) in cases.iter().enumerate() {
        let started = std::time::Instant::now();
        let keep_series = k < 4;
        let r = run_case(case, keep_series)?;
        progress(&format!(
            "run {:>2}/{}: {:<22} {} after {:.2} days, {} offloads ({:.1} s)",
            k + 1,
            cases.len(),
            case.id,
            r.report.status,
            r.report.days,
            r.report.offloads.len(),
            started.elapsed().as_secs_f64()
        ));
        results.push(r);
    }
    let all = Results(results);
    let mut figures = Vec::new();
    let mut draw =
        |name: &str, f: &dyn Fn(&Path) -> Result<(), ReportError>| -> Result<String, ReportError> {
            let path = figure_dir.join(name);
            f(&path)?;
            progress(&format!("wrote {}", path.display()));
            figures.push(path);
            Ok(format!("{FIGURE_DIR}/{name}"))
        };
    let mut links = Figures::default();
    for preset in PRESETS {
        for model in ["a", "b"] {
            let id = format!("{preset}-model-{model}");
            let r = all.get(&id);
            let kinds: &[Kind] = if model == "a" {
                &[Kind::Lvlh, Kind::Wheels, Kind::Disturbance]
            } else {
                &[Kind::Lvlh, Kind::Wheels, Kind::Disturbance, Kind::Rcd]
            };
            for kind in kinds {
                let link = draw(&format!("{id}-{}.png", kind.slug()), &|p| {
                    figure_of_run(p, r, *kind)
                })?;
                links.by_run.push((id.clone(), *kind, link));
            }
        }
    }
    links.timestep = draw("timestep-wheels-model-b.png", &|p| timestep_figure(p, &all))?;
    links.sensitivity = draw("sensitivity-wheels-model-b.png", &|p| {
        sensitivity_figure(p, &all)
    })?;
    let markdown = out_dir.join(MARKDOWN);
    let text = markdown::write(&all, &links);
    std::fs::write(&markdown, text).map_err(|source| ReportError::Io {
        path: markdown.display().to_string(),
        source,
    })?;
    progress(&format!("wrote {}", markdown.display()));
    Ok(Reproduction {
        markdown,
        figures,
        runs: all.0.len(),
    })
}

/// Every finished case, in run order.
pub(crate) struct Results(pub(crate) Vec<CaseResult>);

impl Results {
    pub(crate) fn get(&self, id: &str) -> &CaseResult {
        self.0
            .iter()
            .find(|r| r.case.id == id)
            .unwrap_or_else(|| panic!("the report runs case {id}"))
    }
}

/// What a per-run figure shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    /// Figs. 6 and 9.
    Lvlh,
    /// Figs. 7 and 10.
    Wheels,
    /// Figs. 8 and 11.
    Disturbance,
    /// Fig. 12.
    Rcd,
}

impl Kind {
    fn slug(self) -> &'static str {
        match self {
            Kind::Lvlh => "lvlh-angles",
            Kind::Wheels => "wheel-speeds",
            Kind::Disturbance => "disturbance-torques",
            Kind::Rcd => "rcd-torques",
        }
    }

    /// The paper's figure for Model A (`false`) or B (`true`).
    pub(crate) fn paper_figure(self, model_b: bool) -> u32 {
        match (self, model_b) {
            (Kind::Lvlh, false) => 6,
            (Kind::Wheels, false) => 7,
            (Kind::Disturbance, false) => 8,
            (Kind::Lvlh, true) => 9,
            (Kind::Wheels, true) => 10,
            (Kind::Disturbance, true) => 11,
            (Kind::Rcd, _) => 12,
        }
    }

    pub(crate) fn describe(self) -> &'static str {
        match self {
            Kind::Lvlh => "LVLH to body rotation angles (ZYX order)",
            Kind::Wheels => "reaction wheel speeds",
            Kind::Disturbance => "disturbance torques (SRP + drag + magnetic, no gravity gradient)",
            Kind::Rcd => "RCD torques",
        }
    }
}

/// The relative links of the figures, for the markdown.
#[derive(Default)]
pub(crate) struct Figures {
    by_run: Vec<(String, Kind, String)>,
    pub(crate) timestep: String,
    pub(crate) sensitivity: String,
}

impl Figures {
    pub(crate) fn of(&self, id: &str, kind: Kind) -> &str {
        self.by_run
            .iter()
            .find(|(i, k, _)| i == id && *k == kind)
            .map(|(_, _, l)| l.as_str())
            .unwrap_or("")
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];
pub(crate) const AXIS_NAMES: [&str; 3] = ["X", "Y", "Z"];

pub(crate) fn column<'a>(series: &'a TimeSeries, name: &str) -> &'a [f64] {
    series
        .column(name)
        .unwrap_or_else(|| panic!("the time series has a column {name}"))
}

/// One of Figs. 6–12 for a run with a full time series. Model A's disturbance figure has
/// a second panel zoomed on the level before saturation, which the tumble dwarfs.
fn figure_of_run(path: &Path, r: &CaseResult, kind: Kind) -> Result<(), ReportError> {
    let ts = r
        .series
        .as_ref()
        .expect("preset runs keep their time series");
    let t_h: Vec<f64> = column(ts, "t_s").iter().map(|t| t / 3600.0).collect();
    let micro = |v: f64| v * 1e6;
    let values = |i: usize| -> Vec<f64> {
        let a = AXES[i];
        match kind {
            Kind::Lvlh => column(ts, &format!("lvlh_angle_{a}_rad")).to_vec(),
            Kind::Wheels => column(ts, &format!("wheel_speed_{a}_rad_s")).to_vec(),
            Kind::Disturbance => {
                let srp = column(ts, &format!("torque_srp_{a}_nm"));
                let drag = column(ts, &format!("torque_drag_{a}_nm"));
                let mag = column(ts, &format!("torque_magnetic_{a}_nm"));
                (0..srp.len())
                    .map(|k| micro(srp[k] + drag[k] + mag[k]))
                    .collect()
            }
            Kind::Rcd => column(ts, &format!("torque_rcd_{a}_nm"))
                .iter()
                .map(|v| micro(*v))
                .collect(),
        }
    };
    let (y_desc, what) = match kind {
        Kind::Lvlh => ("angle (rad)", "axis"),
        Kind::Wheels => ("wheel speed (rad/s)", "wheel"),
        Kind::Disturbance | Kind::Rcd => ("torque (µN m)", "axis"),
    };
    let series = || -> Vec<Series> {
        (0..3)
            .map(|i| {
                Series::new(
                    format!("{} {what}", AXIS_NAMES[i]),
                    &t_h,
                    values(i),
                    AXIS_COLOURS[i],
                )
            })
            .collect()
    };
    let model_b = r.scenario.is_model_b();
    let model = if model_b { "B" } else { "A" };
    let mut panels = vec![Panel {
        title: format!(
            "{}: Model {model} {} (cf. paper Fig. {})",
            r.case.preset,
            kind.describe(),
            kind.paper_figure(model_b)
        ),
        y_desc: y_desc.to_string(),
        series: series(),
        y_range: None,
    }];
    let saturated = r.report.saturated;
    if kind == Kind::Disturbance && saturated {
        let level = micro(r.stats.disturbance.earth.into_iter().fold(0.0, f64::max));
        panels.push(Panel {
            title: "the same, zoomed on the level before the first saturation (off-scale values clipped)"
                .into(),
            y_desc: y_desc.to_string(),
            series: series(),
            y_range: Some((-1.3 * level, 1.3 * level)),
        });
    }
    let size = if panels.len() > 1 { (1000, 850) } else { WIDE };
    plot::time_chart(path, size, r.scenario.duration_days * 24.0, 0.1, &panels)
}

/// The timestep cases of §4.4.1 and the adaptive reference: (case id, label).
pub(crate) fn timestep_ids(model: &str) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = Vec::new();
    for step in STEPS_S {
        if step == 60 {
            v.push((format!("paper-model-{model}"), "30 s (preset)".into()));
        }
        v.push((format!("step-{step}s-{model}"), format!("{step} s")));
    }
    v.push((format!("dopri45-{model}"), "adaptive (dopri45)".into()));
    v
}

/// §4.4.1: Model B's three wheels against the timestep. The failed 120 s run goes first
/// (underneath); the adaptive reference is drawn as black circles, since its line would
/// hide under the 30 s one.
fn timestep_figure(path: &Path, all: &Results) -> Result<(), ReportError> {
    let mut ids = timestep_ids("b");
    // Drawing order: 120 s, adaptive, 60, 10, 1, 30 s on top.
    let rank = |id: &str| match id {
        "step-120s-b" => 0,
        "dopri45-b" => 6,
        "step-60s-b" => 2,
        "step-10s-b" => 3,
        "step-1s-b" => 4,
        _ => 5,
    };
    ids.sort_by_key(|(id, _)| rank(id));
    let colour = |id: &str| match id {
        "step-120s-b" => RGBColor(190, 170, 200),
        "dopri45-b" => RGBColor(0, 0, 0),
        "step-60s-b" => PALETTE[3],
        "step-10s-b" => PALETTE[1],
        "step-1s-b" => PALETTE[0],
        _ => PALETTE[2],
    };
    let panels: Vec<Panel> = (0..3)
        .map(|axis| Panel {
            title: format!(
                "paper: Model B wheel {} against the timestep (§4.4.1)",
                AXIS_NAMES[axis]
            ),
            y_desc: "wheel speed (rad/s)".into(),
            series: ids
                .iter()
                .map(|(id, label)| {
                    let r = all.get(id);
                    let label = if r.report.status == "completed" {
                        label.clone()
                    } else {
                        format!("{label} (failed at {:.1} d)", r.report.days)
                    };
                    let mut s = Series::new(
                        label,
                        &r.trace.t_h,
                        r.trace.wheel_rad_s[axis].clone(),
                        colour(id),
                    );
                    if id == "dopri45-b" {
                        // Every 40 samples of 30 s: a circle each 20 minutes.
                        s.markers_every = Some(40);
                    }
                    s
                })
                .collect(),
            y_range: None,
        })
        .collect();
    plot::time_chart(path, (1000, 1050), 7.0 * 24.0, 0.22, &panels)
}

/// The wheels of Model B in each sensitivity case of §4.4.2–4.4.4 and true Sun pointing.
fn sensitivity_figure(path: &Path, all: &Results) -> Result<(), ReportError> {
    let cases = [
        ("paper-model-b", "nominal"),
        ("dipole-b", "§4.4.2 residual dipole 0.2 A m²"),
        ("cop-b", "§4.4.3 CoP offset 2.42 cm"),
        ("rcd-optics-b", "§4.4.4 RCD ON optics 0.4/0.3/0.3"),
        ("sun-target-b", "true Sun pointing"),
    ];
    let panels: Vec<Panel> = cases
        .iter()
        .map(|(id, what)| {
            let r = all.get(id);
            Panel {
                title: format!("paper: Model B, {what}"),
                y_desc: "wheel speed (rad/s)".into(),
                series: (0..3)
                    .map(|axis| {
                        Series::new(
                            format!("{} wheel", AXIS_NAMES[axis]),
                            &r.trace.t_h,
                            r.trace.wheel_rad_s[axis].clone(),
                            AXIS_COLOURS[axis],
                        )
                    })
                    .collect(),
                y_range: None,
            }
        })
        .collect();
    plot::time_chart(path, (1000, 1300), 7.0 * 24.0, 0.1, &panels)
}
