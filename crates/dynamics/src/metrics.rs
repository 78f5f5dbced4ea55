//! Run metrics (MODEL.md, "Run metrics, defined"), gathered by an [`Observer`] in constant
//! memory (the offload list grows with the number of offloads, not of steps).

use crate::control::Mode;
use crate::scenario::Scenario;
use crate::simulation::{Event, Observer, StepSample};

/// Pointing errors count from this long after a mode switch, s.
const SETTLE_AFTER_SWITCH_S: f64 = 20.0 * 60.0;
/// A slew ends when the error rotation is below this, rad.
const SLEW_DONE_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// A Sun-mode window: from the switch into Sun mode to the switch back.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffloadWindow {
    /// Start, s.
    pub start_s: f64,
    /// End, s; `None` if still open at the end of the run.
    pub end_s: Option<f64>,
}

/// The metrics of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunMetrics {
    /// First time each wheel reached its limit, s.
    pub saturation_time_s: [Option<f64>; 3],
    /// Largest |wheel speed|, rad/s.
    pub wheel_speed_max_abs_rad_s: [f64; 3],
    /// Wheel speeds at the end, rad/s.
    pub wheel_speed_final_rad_s: [f64; 3],
    /// Sun-mode windows.
    pub offloads: Vec<OffloadWindow>,
    /// Share of the run spent in Sun mode.
    pub sun_mode_fraction: f64,
    /// Largest |e_i| over settled Earth-mode steps before any saturation, rad.
    pub pointing_error_max_rad: [Option<f64>; 3],
    /// Largest ‖e‖ over the same steps, rad.
    pub pointing_error_max_total_rad: Option<f64>,
    /// Longest slew (mode switch to error rotation < 10°), s.
    pub slew_time_max_s: Option<f64>,
    /// Largest |τ_RCD,i|, N m.
    pub rcd_torque_max_nm: [f64; 3],
    /// Least-squares slope of ω_z over the run, rad/s per day.
    pub wheel_z_rate_rad_s_per_day: f64,
    /// Days until the Z wheel saturates, extrapolated; `None` if the drift takes it down.
    pub wheel_z_saturation_days: Option<f64>,
    /// Largest |τ_SRP + τ_drag + τ_M| per axis, N m.
    pub disturbance_torque_max_nm: [f64; 3],
    /// Steps observed.
    pub steps: usize,
}

/// Gathers [`RunMetrics`] from a run.
#[derive(Clone, Debug)]
pub struct MetricsObserver {
    speed_limit_rad_s: f64,
    m: RunMetrics,
    last_switch_s: Option<f64>,
    slew_started_s: Option<f64>,
    any_saturated: bool,
    sun_steps: usize,
    first_t_s: Option<f64>,
    last_t_s: f64,
    last_mode: Mode,
    // Running sums for the least-squares slope of ω_z against t (days).
    n: f64,
    sum_t: f64,
    sum_w: f64,
    sum_tt: f64,
    sum_tw: f64,
}

impl MetricsObserver {
    /// For a run of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        Self {
            speed_limit_rad_s: scenario.wheels.speed_limit_rad_s,
            m: RunMetrics {
                saturation_time_s: [None; 3],
                wheel_speed_max_abs_rad_s: [0.0; 3],
                wheel_speed_final_rad_s: [0.0; 3],
                offloads: Vec::new(),
                sun_mode_fraction: 0.0,
                pointing_error_max_rad: [None; 3],
                pointing_error_max_total_rad: None,
                slew_time_max_s: None,
                rcd_torque_max_nm: [0.0; 3],
                wheel_z_rate_rad_s_per_day: 0.0,
                wheel_z_saturation_days: None,
                disturbance_torque_max_nm: [0.0; 3],
                steps: 0,
            },
            last_switch_s: None,
            slew_started_s: None,
            any_saturated: false,
            sun_steps: 0,
            first_t_s: None,
            last_t_s: 0.0,
            last_mode: Mode::Earth,
            n: 0.0,
            sum_t: 0.0,
            sum_w: 0.0,
            sum_tt: 0.0,
            sum_tw: 0.0,
        }
    }

    /// The metrics, once the run is over.
    pub fn finish(mut self) -> RunMetrics {
        let elapsed_s = self.last_t_s - self.first_t_s.unwrap_or(0.0);
        // The last sample closes the run; the mode of each earlier step holds for a period.
        let intervals = self.m.steps.saturating_sub(1).max(1);
        self.m.sun_mode_fraction = self.sun_steps as f64 / intervals as f64;
        let denominator = self.n * self.sum_tt - self.sum_t * self.sum_t;
        let slope = if self.n > 1.0 && denominator != 0.0 {
            (self.n * self.sum_tw - self.sum_t * self.sum_w) / denominator
        } else {
            0.0
        };
        self.m.wheel_z_rate_rad_s_per_day = slope;
        let w_end = self.m.wheel_speed_final_rad_s[2];
        self.m.wheel_z_saturation_days = match self.m.saturation_time_s[2] {
            Some(t) => Some(t / 86_400.0),
            None if slope != 0.0 && (slope.signum() == w_end.signum() || w_end == 0.0) => {
                Some(elapsed_s / 86_400.0 + (self.speed_limit_rad_s - w_end.abs()) / slope.abs())
            }
            None => None,
        };
        self.m
    }
}

fn raise(slot: &mut f64, value: f64) {
    if value > *slot {
        *slot = value;
    }
}

fn raise_option(slot: &mut Option<f64>, value: f64) {
    if slot.is_none_or(|v| value > v) {
        *slot = Some(value);
    }
}

impl Observer for MetricsObserver {
    fn event(&mut self, event: &Event) {
        match *event {
            Event::ModeChange { t_s, mode } => {
                self.last_switch_s = Some(t_s);
                self.slew_started_s = Some(t_s);
                match mode {
                    Mode::Sun => self.m.offloads.push(OffloadWindow {
                        start_s: t_s,
                        end_s: None,
                    }),
                    Mode::Earth => {
                        if let Some(window) = self.m.offloads.last_mut() {
                            window.end_s = Some(t_s);
                        }
                    }
                }
            }
            Event::WheelSaturated { t_s, axis } => {
                self.m.saturation_time_s[axis].get_or_insert(t_s);
                self.any_saturated = true;
            }
        }
    }

    fn step(&mut self, s: &StepSample) {
        let t = s.t_s;
        self.first_t_s.get_or_insert(t);
        if self.m.steps > 0 && self.last_mode == Mode::Sun {
            self.sun_steps += 1;
        }
        self.last_mode = s.mode;
        self.last_t_s = t;
        self.m.steps += 1;
        for axis in 0..3 {
            raise(
                &mut self.m.wheel_speed_max_abs_rad_s[axis],
                s.wheel_speed_rad_s[axis].abs(),
            );
            raise(
                &mut self.m.rcd_torque_max_nm[axis],
                s.torques.rcd[axis].abs(),
            );
            raise(
                &mut self.m.disturbance_torque_max_nm[axis],
                s.torques.disturbance()[axis].abs(),
            );
        }
        self.m.wheel_speed_final_rad_s = s.wheel_speed_rad_s.into();
        if let Some(start) = self.slew_started_s {
            if s.error_angle_rad < SLEW_DONE_RAD {
                raise_option(&mut self.m.slew_time_max_s, t - start);
                self.slew_started_s = None;
            }
        }
        let settled = self
            .last_switch_s
            .is_none_or(|switch| t - switch >= SETTLE_AFTER_SWITCH_S);
        if s.mode == Mode::Earth
            && settled
            && !self.any_saturated
            && !s.saturated.iter().any(|&x| x)
        {
            for axis in 0..3 {
                raise_option(
                    &mut self.m.pointing_error_max_rad[axis],
                    s.pointing_error_rad[axis].abs(),
                );
            }
            raise_option(
                &mut self.m.pointing_error_max_total_rad,
                s.pointing_error_rad.norm(),
            );
        }
        let days = t / 86_400.0;
        let w = s.wheel_speed_rad_s.z;
        self.n += 1.0;
        self.sum_t += days;
        self.sum_w += w;
        self.sum_tt += days * days;
        self.sum_tw += days * w;
    }
}

/// Per-axis values, as `{x, y, z}`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Axes<T> {
    /// Body x.
    pub x: T,
    /// Body y.
    pub y: T,
    /// Body z.
    pub z: T,
}

impl<T: Copy> Axes<T> {
    fn from_array(a: [T; 3]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            z: a[2],
        }
    }
}

/// Pointing errors per axis and in total, rad.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PointingErrors {
    /// |e_x| max.
    pub x: Option<f64>,
    /// |e_y| max.
    pub y: Option<f64>,
    /// |e_z| max.
    pub z: Option<f64>,
    /// ‖e‖ max.
    pub total: Option<f64>,
}

/// An offload window in hours.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct OffloadHours {
    /// Start, h.
    pub start_h: f64,
    /// End, h (`null` if still open).
    pub end_h: Option<f64>,
}

/// The result of a run in the units people read (`sail run --json`, and the study
/// tables' metric columns).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RunReport {
    /// Scenario name.
    pub scenario: String,
    /// Days simulated.
    pub days: f64,
    /// Control steps.
    pub steps: usize,
    /// `completed` or `failed`.
    pub status: &'static str,
    /// Why a run failed.
    pub message: Option<String>,
    /// Whether any wheel saturated.
    pub saturated: bool,
    /// First saturation time per wheel, h.
    pub saturation_time_h: Axes<Option<f64>>,
    /// Largest |wheel speed|, rad/s.
    pub wheel_speed_max_abs_rad_s: Axes<f64>,
    /// Final wheel speed, rad/s.
    pub wheel_speed_final_rad_s: Axes<f64>,
    /// Sun-mode windows.
    pub offloads: Vec<OffloadHours>,
    /// Share of time in Sun mode.
    pub sun_mode_fraction: f64,
    /// Largest pointing errors (settled Earth mode, before saturation), rad.
    pub pointing_error_max_rad: PointingErrors,
    /// Longest slew, minutes.
    pub slew_time_max_min: Option<f64>,
    /// Largest RCD torque per axis, N m.
    pub rcd_torque_max_nm: Axes<f64>,
    /// Z-wheel drift, rad/s per day.
    pub wheel_z_rate_rad_s_per_day: f64,
    /// Days to Z-wheel saturation (extrapolated).
    pub wheel_z_saturation_days: Option<f64>,
    /// Largest SRP + drag + magnetic torque per axis, N m.
    pub disturbance_torque_max_nm: Axes<f64>,
}

impl RunReport {
    /// The report of a finished run.
    pub fn new(scenario: &Scenario, summary: &crate::RunSummary, m: &RunMetrics) -> Self {
        let hours = |s: f64| s / 3600.0;
        Self {
            scenario: scenario.name.clone(),
            days: summary.t_end_s / 86_400.0,
            steps: summary.steps,
            status: summary.status.as_str(),
            message: summary.message.clone(),
            saturated: m.saturation_time_s.iter().any(Option::is_some),
            saturation_time_h: Axes::from_array(m.saturation_time_s.map(|t| t.map(hours))),
            wheel_speed_max_abs_rad_s: Axes::from_array(m.wheel_speed_max_abs_rad_s),
            wheel_speed_final_rad_s: Axes::from_array(m.wheel_speed_final_rad_s),
            offloads: m
                .offloads
                .iter()
                .map(|w| OffloadHours {
                    start_h: hours(w.start_s),
                    end_h: w.end_s.map(hours),
                })
                .collect(),
            sun_mode_fraction: m.sun_mode_fraction,
            pointing_error_max_rad: PointingErrors {
                x: m.pointing_error_max_rad[0],
                y: m.pointing_error_max_rad[1],
                z: m.pointing_error_max_rad[2],
                total: m.pointing_error_max_total_rad,
            },
            slew_time_max_min: m.slew_time_max_s.map(|s| s / 60.0),
            rcd_torque_max_nm: Axes::from_array(m.rcd_torque_max_nm),
            wheel_z_rate_rad_s_per_day: m.wheel_z_rate_rad_s_per_day,
            wheel_z_saturation_days: m.wheel_z_saturation_days,
            disturbance_torque_max_nm: Axes::from_array(m.disturbance_torque_max_nm),
        }
    }
}
