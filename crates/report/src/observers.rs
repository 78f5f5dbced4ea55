//! Observers the report adds to [`sail_dynamics::MetricsObserver`]: the figures the paper
//! quotes but the run metrics do not hold (torques by mode, slews by criterion, pointing
//! once settled), and a light trace of the wheels for runs whose full
//! [`sail_dynamics::TimeSeries`] would be too big (the 1 s timestep of §4.4.1).

use nalgebra::Vector3;
use sail_dynamics::attitude::dcm_icrf_to_body;
use sail_dynamics::control::Mode;
use sail_dynamics::{Event, Observer, StepSample};

/// The run metrics count pointing from this long after a mode switch (MODEL.md), s.
pub const SETTLE_AFTER_SWITCH_S: f64 = 20.0 * 60.0;
/// The report's "held" pointing counts from this long after a switch, s.
pub const HELD_AFTER_SWITCH_S: f64 = 60.0 * 60.0;
/// A slew is over below this angle (§4.3: "within 10° of the target"), rad.
const SLEW_DONE_RAD: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// One mode switch and how long the slew after it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slew {
    /// Time of the switch, s.
    pub start_s: f64,
    /// The mode switched to.
    pub to: Mode,
    /// Until the error rotation angle (2·acos|q0|) is below 10° (the run metric), s.
    pub rotation_s: Option<f64>,
    /// Until every XYZ error angle |e_i| is below 10° (an axis-by-axis reading of the
    /// paper's Fig. 9), s.
    pub per_axis_s: Option<f64>,
    /// Largest |e_i| from the switch until the rotation criterion is met, rad.
    pub max_error_rad: [f64; 3],
}

/// Per-axis maxima of one quantity, split by pointing mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ByMode {
    /// Earth mode.
    pub earth: [f64; 3],
    /// Sun mode.
    pub sun: [f64; 3],
}

impl ByMode {
    fn raise(&mut self, mode: Mode, v: &Vector3<f64>) {
        for (s, x) in self.of_mut(mode).iter_mut().zip(v.iter()) {
            *s = s.max(x.abs());
        }
    }

    fn of_mut(&mut self, mode: Mode) -> &mut [f64; 3] {
        match mode {
            Mode::Earth => &mut self.earth,
            Mode::Sun => &mut self.sun,
        }
    }
}

/// A range of values seen, `None` until the first.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Range(pub Option<(f64, f64)>);

impl Range {
    pub(crate) fn add(&mut self, v: f64) {
        self.0 = Some(self.0.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))));
    }
}

/// The Earth's rotation rate, rad/s, for the flow of a co-rotating atmosphere (§3.3.2).
/// About the GCRF z axis: precession since J2000 moves the true pole by ~0.1°, which is
/// immaterial for the incidence angle this estimates.
const EARTH_RATE_RAD_S: f64 = 7.292_115_146_706_979e-5;

/// Statistics of one run beyond [`sail_dynamics::RunMetrics`].
///
/// The torque maxima count settled steps only (at least 20 minutes after a mode switch,
/// as the pointing metric does) and stop at the first wheel saturation, so that they
/// describe the attitude the paper's Figs. 8 and 11 discuss, not a slew or a tumble.
#[derive(Clone, Debug, Default)]
pub struct CaseStats {
    /// Eq. 13 SRP torque.
    pub srp: ByMode,
    /// Eq. 14 drag torque.
    pub drag: ByMode,
    /// Eq. 15 magnetic torque.
    pub magnetic: ByMode,
    /// SRP + drag + magnetic (Figs. 8 and 11).
    pub disturbance: ByMode,
    /// Eq. 32 RCD torque (Fig. 12).
    pub rcd: ByMode,
    /// Sun angle φ between the sail normal and the Sun line in settled Earth mode, rad.
    pub sun_angle_earth_rad: Range,
    /// The same in settled Sun mode, rad.
    pub sun_angle_sun_rad: Range,
    /// Largest angle between the flow (velocity relative to a co-rotating atmosphere)
    /// and the sail plane, settled Earth mode, rad.
    pub flow_incidence_earth_max_rad: f64,
    /// The same in settled Sun mode, rad.
    pub flow_incidence_sun_max_rad: f64,
    /// Largest |wheel speed| before the first saturation, rad/s.
    pub wheel_max_before_saturation_rad_s: [f64; 3],
    /// Largest |e_i| in Earth mode at least an hour after a switch, before saturation, rad.
    pub pointing_held_max_rad: [Option<f64>; 3],
    /// Largest ‖e‖ over the same steps, rad.
    pub pointing_held_max_total_rad: Option<f64>,
    /// Every mode switch and its slew.
    pub slews: Vec<Slew>,
    last_switch_s: Option<f64>,
    saturated: bool,
}

fn raise_option(slot: &mut Option<f64>, value: f64) {
    if slot.is_none_or(|v| value > v) {
        *slot = Some(value);
    }
}

impl CaseStats {
    /// The longest slew by each criterion, s: (rotation angle, per axis).
    pub fn longest_slews_s(&self) -> (Option<f64>, Option<f64>) {
        let max = |f: fn(&Slew) -> Option<f64>| {
            self.slews
                .iter()
                .filter_map(f)
                .fold(None, |m: Option<f64>, v| Some(m.map_or(v, |m| m.max(v))))
        };
        (max(|s| s.rotation_s), max(|s| s.per_axis_s))
    }
}

impl Observer for CaseStats {
    fn event(&mut self, event: &Event) {
        match *event {
            Event::ModeChange { t_s, mode } => {
                self.last_switch_s = Some(t_s);
                self.slews.push(Slew {
                    start_s: t_s,
                    to: mode,
                    rotation_s: None,
                    per_axis_s: None,
                    max_error_rad: [0.0; 3],
                });
            }
            Event::WheelSaturated { .. } => self.saturated = true,
        }
    }

    fn step(&mut self, s: &StepSample) {
        let t = s.t_s;
        let e = s.pointing_error_rad;
        if let Some(slew) = self.slews.last_mut() {
            if slew.rotation_s.is_none() {
                for (m, x) in slew.max_error_rad.iter_mut().zip(e.iter()) {
                    *m = m.max(x.abs());
                }
            }
            if slew.rotation_s.is_none() && s.error_angle_rad < SLEW_DONE_RAD {
                slew.rotation_s = Some(t - slew.start_s);
            }
            if slew.per_axis_s.is_none() && e.iter().all(|x| x.abs() < SLEW_DONE_RAD) {
                slew.per_axis_s = Some(t - slew.start_s);
            }
        }
        if self.saturated || s.saturated.iter().any(|&x| x) {
            self.saturated = true;
            return;
        }
        for (slot, w) in self
            .wheel_max_before_saturation_rad_s
            .iter_mut()
            .zip(s.wheel_speed_rad_s.iter())
        {
            *slot = slot.max(w.abs());
        }
        let since_switch = self.last_switch_s.map_or(f64::INFINITY, |w| t - w);
        if since_switch < SETTLE_AFTER_SWITCH_S {
            return;
        }
        let torques = &s.torques;
        self.srp.raise(s.mode, &torques.srp);
        self.drag.raise(s.mode, &torques.drag);
        self.magnetic.raise(s.mode, &torques.magnetic);
        self.disturbance.raise(s.mode, &torques.disturbance());
        self.rcd.raise(s.mode, &torques.rcd);
        let omega_earth = Vector3::new(0.0, 0.0, EARTH_RATE_RAD_S);
        let v_rel = s.v_gcrf_m_s - omega_earth.cross(&s.r_gcrf_m);
        let v_body = dcm_icrf_to_body(&s.q_icrf_to_body) * v_rel;
        let incidence = (v_body.z.abs() / v_body.norm()).asin();
        let sun_angle = s.sun_dir_body.z.abs().min(1.0).acos();
        match s.mode {
            Mode::Earth => {
                self.flow_incidence_earth_max_rad =
                    self.flow_incidence_earth_max_rad.max(incidence);
                self.sun_angle_earth_rad.add(sun_angle);
            }
            Mode::Sun => {
                self.flow_incidence_sun_max_rad = self.flow_incidence_sun_max_rad.max(incidence);
                self.sun_angle_sun_rad.add(sun_angle);
            }
        }
        if s.mode == Mode::Earth && since_switch >= HELD_AFTER_SWITCH_S {
            for (slot, x) in self.pointing_held_max_rad.iter_mut().zip(e.iter()) {
                raise_option(slot, x.abs());
            }
            raise_option(&mut self.pointing_held_max_total_rad, e.norm());
        }
    }
}

/// A light record of a run for plots: time and wheel speeds, kept at most every
/// `every_s` seconds of simulated time (every step when the step is longer).
#[derive(Clone, Debug)]
pub struct WheelTrace {
    every_s: f64,
    next_s: f64,
    /// Time, h.
    pub t_h: Vec<f64>,
    /// Wheel speeds per axis, rad/s.
    pub wheel_rad_s: [Vec<f64>; 3],
    /// Distance from the Earth's centre, m.
    pub radius_m: Vec<f64>,
}

impl WheelTrace {
    /// A trace sampled every `every_s` seconds.
    pub fn new(every_s: f64) -> Self {
        Self {
            every_s,
            next_s: f64::NEG_INFINITY,
            t_h: Vec::new(),
            wheel_rad_s: Default::default(),
            radius_m: Vec::new(),
        }
    }

    /// Mean orbit radius over the first and the last `span_h` hours of the trace, m.
    pub fn mean_radius_first_last_m(&self, span_h: f64) -> Option<(f64, f64)> {
        let (&t0, &t1) = (self.t_h.first()?, self.t_h.last()?);
        let mean = |keep: &dyn Fn(f64) -> bool| {
            let (sum, n) = self
                .t_h
                .iter()
                .zip(&self.radius_m)
                .filter(|(t, _)| keep(**t))
                .fold((0.0, 0usize), |(s, n), (_, r)| (s + r, n + 1));
            (n > 0).then(|| sum / n as f64)
        };
        Some((mean(&|t| t <= t0 + span_h)?, mean(&|t| t >= t1 - span_h)?))
    }
}

impl Observer for WheelTrace {
    fn step(&mut self, s: &StepSample) {
        // A little slack so that a sample on the grid is not lost to rounding.
        if s.t_s + 1e-6 < self.next_s {
            return;
        }
        self.next_s = s.t_s + self.every_s;
        self.t_h.push(s.t_s / 3600.0);
        for (column, w) in self.wheel_rad_s.iter_mut().zip(s.wheel_speed_rad_s.iter()) {
            column.push(*w);
        }
        self.radius_m.push(s.r_gcrf_m.norm());
    }
}
