//! The run loop: coupled orbit and attitude (Eqs. 1–3), the controllers once per control
//! period with the inputs held in between, and an [`Observer`] told when the run begins,
//! at every control step and event, and when it ends.

use crate::attitude::{self, AttitudeQuaternion};
use crate::control::{Avionics, ControlStep, Mode};
use crate::environment::{EnvironmentModel, EnvironmentTables};
use crate::integrator::Stepper;
use crate::orbit;
use crate::plant::{Evaluation, Held, Kinematics, Plant, StateVector, Torques};
use crate::scenario::{Fidelity, Scenario};
use crate::validate::{validate, ScenarioError};
use nalgebra::Vector3;
use sail_env::gravity::GM_EARTH_M3_S2;
use sail_env::{EnvError, Epoch};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A body rate past which the state is taken as numerically broken, rad/s.
const MAX_BODY_RATE_RAD_S: f64 = 10.0;

/// What the run looks like at one control step (after the controllers have acted).
#[derive(Clone, Debug)]
pub struct StepSample<'a> {
    /// Seconds since the epoch.
    pub t_s: f64,
    /// Position, GCRF, m.
    pub r_gcrf_m: Vector3<f64>,
    /// Velocity, GCRF, m/s.
    pub v_gcrf_m_s: Vector3<f64>,
    /// Attitude quaternion, ICRF → body.
    pub q_icrf_to_body: AttitudeQuaternion,
    /// Body rate, body axes, rad/s.
    pub omega_body_rad_s: Vector3<f64>,
    /// Wheel speeds after this step's update (Eq. 21's ω_f, reached at the end of the
    /// period), rad/s.
    pub wheel_speed_rad_s: Vector3<f64>,
    /// Angular momentum of body and wheels about the centre of mass at `t_s`,
    /// Iω + h_w, body axes, N m s.
    pub angular_momentum_body_nms: Vector3<f64>,
    /// Pointing mode.
    pub mode: Mode,
    /// Which RCDs are ON.
    pub rcd_on: &'a [bool],
    /// Error angles e of Eq. 30 (convention 6), rad.
    pub pointing_error_rad: Vector3<f64>,
    /// Rotation angle of the error, rad.
    pub error_angle_rad: f64,
    /// Torques at this instant.
    pub torques: Torques,
    /// Which wheels are pinned.
    pub saturated: [bool; 3],
    /// Sun direction from the spacecraft, body axes (unit).
    pub sun_dir_body: Vector3<f64>,
    /// Combined shadow fraction (1 = full Sun).
    pub shadow_fraction: f64,
}

impl StepSample<'_> {
    /// ZYX angles of the body relative to RSW (about x, y, z), rad: the paper's Figs. 6
    /// and 9. Computed on demand: the metrics do not need them.
    pub fn lvlh_angles_rad(&self) -> Vector3<f64> {
        let c_body = attitude::dcm_icrf_to_body(&self.q_icrf_to_body.normalize());
        let rsw = attitude::dcm_icrf_to_rsw(&self.r_gcrf_m, &self.v_gcrf_m_s);
        attitude::zyx_angles(&(c_body * rsw.transpose()))
    }

    /// The Sun angle φ between the lit face's normal and the Sun, rad.
    pub fn sun_angle_rad(&self) -> f64 {
        self.sun_dir_body.z.abs().clamp(0.0, 1.0).acos()
    }
}

/// Things that happen between steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// The mode logic switched.
    ModeChange {
        /// When, s.
        t_s: f64,
        /// The new mode.
        mode: Mode,
    },
    /// A wheel reached its speed limit for the first time.
    WheelSaturated {
        /// When, s.
        t_s: f64,
        /// 0 = x, 1 = y, 2 = z.
        axis: usize,
    },
}

/// What an observer learns when a run begins.
#[derive(Clone, Copy, Debug)]
pub struct RunStart<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// Control period, s.
    pub control_period_s: f64,
    /// Control steps the run will take if nothing fails (the step at t = 0 not counted).
    pub steps: usize,
}

/// Receives a run as it happens.
pub trait Observer {
    /// Called once, before the first step.
    fn begin(&mut self, _start: &RunStart) {}
    /// Called at every control step, including one at the end of the run.
    fn step(&mut self, sample: &StepSample);
    /// Called for every event, before the step it happens at.
    fn event(&mut self, _event: &Event) {}
    /// Called once, when the run has ended (completed or failed).
    fn finish(&mut self, _summary: &RunSummary) {}
}

/// An observer lent to a run.
impl<T: Observer + ?Sized> Observer for &mut T {
    fn begin(&mut self, start: &RunStart) {
        (**self).begin(start);
    }
    fn step(&mut self, sample: &StepSample) {
        (**self).step(sample);
    }
    fn event(&mut self, event: &Event) {
        (**self).event(event);
    }
    fn finish(&mut self, summary: &RunSummary) {
        (**self).finish(summary);
    }
}

/// Any number of observers fed by one run, in order.
impl<T: Observer> Observer for Vec<T> {
    fn begin(&mut self, start: &RunStart) {
        self.iter_mut().for_each(|o| o.begin(start));
    }
    fn step(&mut self, sample: &StepSample) {
        self.iter_mut().for_each(|o| o.step(sample));
    }
    fn event(&mut self, event: &Event) {
        self.iter_mut().for_each(|o| o.event(event));
    }
    fn finish(&mut self, summary: &RunSummary) {
        self.iter_mut().for_each(|o| o.finish(summary));
    }
}

/// Two observers fed by one run.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn begin(&mut self, start: &RunStart) {
        self.0.begin(start);
        self.1.begin(start);
    }
    fn step(&mut self, sample: &StepSample) {
        self.0.step(sample);
        self.1.step(sample);
    }
    fn event(&mut self, event: &Event) {
        self.0.event(event);
        self.1.event(event);
    }
    fn finish(&mut self, summary: &RunSummary) {
        self.0.finish(summary);
        self.1.finish(summary);
    }
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunStatus {
    /// It ran its whole length (saturated or tumbling is still a result).
    Completed,
    /// A numerical failure ended it early.
    Failed,
}

impl RunStatus {
    /// `completed` or `failed`.
    pub fn as_str(self) -> &'static str {
        match self {
            RunStatus::Completed => "completed",
            RunStatus::Failed => "failed",
        }
    }
}

/// Why a run ended early.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Failure {
    /// An environment model could not answer (e.g. a date outside its data).
    #[error("environment at t = {t_s} s: {error}")]
    Environment {
        /// When, s.
        t_s: f64,
        /// What the model said.
        error: EnvError,
    },
    /// The state became NaN or infinite.
    #[error("the state became non-finite at t = {t_s} s")]
    NonFinite {
        /// When, s.
        t_s: f64,
    },
    /// The body spins faster than any physical case here.
    #[error("body rate {rate_rad_s:.3} rad/s exceeds {MAX_BODY_RATE_RAD_S} rad/s at t = {t_s} s")]
    BodyRate {
        /// When, s.
        t_s: f64,
        /// The rate, rad/s.
        rate_rad_s: f64,
    },
    /// The orbit reached the Earth's surface.
    #[error("the spacecraft hit the Earth at t = {t_s} s")]
    HitEarth {
        /// When, s.
        t_s: f64,
    },
    /// The adaptive integrator could not meet its tolerance.
    #[error("the adaptive integrator's step collapsed at t = {t_s} s")]
    IntegratorCollapsed {
        /// When, s.
        t_s: f64,
    },
}

/// The end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSummary {
    /// How it ended.
    pub status: RunStatus,
    /// Why it failed, if it did.
    pub failure: Option<Failure>,
    /// Control steps taken.
    pub steps: usize,
    /// Seconds simulated.
    pub t_end_s: f64,
}

impl RunSummary {
    /// Why it failed, as a sentence.
    pub fn message(&self) -> Option<String> {
        self.failure.as_ref().map(ToString::to_string)
    }
}

/// Runs a scenario to its end (or to a numerical failure), telling `observer` about each
/// control step. An invalid scenario is an error; a saturated or tumbling spacecraft is a
/// result.
///
/// In `fast` fidelity a second thread builds the environment tables ahead of the run
/// while it goes (the run builds what it reaches first itself). That thread is not
/// waited for: told to stop when the run ends, it finishes the table entry it is on.
pub fn run(s: &Scenario, observer: &mut impl Observer) -> Result<RunSummary, ScenarioError> {
    if s.environment.fidelity == Fidelity::Exact || validate(s).is_err() {
        return run_with_tables(s, None, observer);
    }
    let tables = Arc::new(EnvironmentTables::for_run(s));
    let stop = Arc::new(AtomicBool::new(false));
    let (helper_tables, helper_stop) = (Arc::clone(&tables), Arc::clone(&stop));
    std::thread::spawn(move || helper_tables.prepare(&helper_stop));
    let summary = run_with_tables(s, Some(tables), observer);
    stop.store(true, Ordering::Relaxed);
    summary
}

/// [`run`], with the `fast` path's environment tables supplied: runs of a study that
/// share an epoch share them (tables that do not cover the run are not used).
pub fn run_with_tables(
    s: &Scenario,
    tables: Option<Arc<EnvironmentTables>>,
    observer: &mut impl Observer,
) -> Result<RunSummary, ScenarioError> {
    validate(s)?;
    let mut run = Run::new(s, tables)?;
    observer.begin(&RunStart {
        scenario: s,
        control_period_s: run.period_s,
        steps: run.steps,
    });
    let outcome = run.simulate(observer);
    let summary = match outcome {
        Ok(()) => RunSummary {
            status: RunStatus::Completed,
            failure: None,
            steps: run.steps,
            t_end_s: run.steps as f64 * run.period_s,
        },
        Err(failure) => RunSummary {
            status: RunStatus::Failed,
            failure: Some(failure),
            steps: run.step,
            t_end_s: run.step as f64 * run.period_s,
        },
    };
    observer.finish(&summary);
    Ok(summary)
}

/// Convention 5: on the initial orbit, Earth pointing, co-rotating with LVLH.
fn initial_state(s: &Scenario) -> Kinematics {
    let (r, v) = orbit::state_from_elements(&s.orbit, GM_EARTH_M3_S2);
    let n = orbit::mean_motion_rad_s(s.orbit.semi_major_axis_m, GM_EARTH_M3_S2);
    Kinematics {
        r_gcrf_m: r,
        v_gcrf_m_s: v,
        q_icrf_to_body: attitude::quaternion_from_dcm(&attitude::earth_pointing_target(&r, &v)),
        omega_body_rad_s: Vector3::new(0.0, -n, 0.0),
    }
}

/// The adaptive integrator's absolute tolerances on r, v, q and ω.
fn absolute_tolerance() -> StateVector {
    let mut a = StateVector::zeros();
    a.fixed_rows_mut::<3>(0).fill(1e-4);
    a.fixed_rows_mut::<3>(3).fill(1e-7);
    a.fixed_rows_mut::<4>(6).fill(1e-11);
    a.fixed_rows_mut::<3>(10).fill(1e-13);
    a
}

/// One run in progress.
struct Run<'a> {
    plant: Plant<'a>,
    env: EnvironmentModel,
    avionics: Avionics,
    held: Held,
    stepper: Stepper<13>,
    period_s: f64,
    steps: usize,
    /// The control step being worked on.
    step: usize,
}

impl<'a> Run<'a> {
    fn new(s: &'a Scenario, tables: Option<Arc<EnvironmentTables>>) -> Result<Self, ScenarioError> {
        let epoch = Epoch::from_utc_str(&s.epoch_utc).expect("validated");
        let period_s = s.control_period_s();
        let steps = s.control_steps();
        let env = EnvironmentModel::new(s, epoch, tables).map_err(|e| ScenarioError {
            path: "environment".into(),
            message: e.to_string(),
        })?;
        Ok(Self {
            plant: Plant::new(s),
            env,
            avionics: Avionics::new(),
            held: Held::new(s.rcd.devices.len()),
            stepper: Stepper::new(&s.integrator, period_s, absolute_tolerance()),
            period_s,
            steps,
            step: 0,
        })
    }

    /// The loop: environment, controllers, observation, integration, checks.
    fn simulate(&mut self, observer: &mut impl Observer) -> Result<(), Failure> {
        let mut y = initial_state(self.plant.s).pack();
        for k in 0..=self.steps {
            self.step = k;
            let t = k as f64 * self.period_s;
            let x = Kinematics::unpack(&y);
            self.update_environment(k, t, &x)?;
            let conditions = self
                .env
                .conditions(t, &x.r_gcrf_m)
                .map_err(|error| Failure::Environment { t_s: t, error })?;
            let control =
                self.avionics
                    .step(&self.plant, t, &x, &conditions.sun_gcrf_m, &mut self.held);
            report_events(observer, t, &control);
            let now = self
                .plant
                .evaluate_in(&self.env, &conditions, t, &y, &self.held);
            observer.step(&self.sample(t, &x, &control, &now));
            if k < self.steps {
                y = self.integrate(t, &y, &now.rate)?;
            }
        }
        Ok(())
    }

    /// The slow environment updates of `fast` fidelity.
    fn update_environment(&mut self, k: usize, t: f64, x: &Kinematics) -> Result<(), Failure> {
        if self.env.is_slow_node(k, self.period_s) {
            self.env
                .advance_slow(t, &x.r_gcrf_m, &x.v_gcrf_m_s)
                .map_err(|error| Failure::Environment { t_s: t, error })?;
        }
        Ok(())
    }

    fn sample<'s>(
        &'s self,
        t: f64,
        x: &Kinematics,
        control: &ControlStep,
        now: &Evaluation,
    ) -> StepSample<'s> {
        let wheels = &self.avionics.wheels;
        StepSample {
            t_s: t,
            r_gcrf_m: x.r_gcrf_m,
            v_gcrf_m_s: x.v_gcrf_m_s,
            q_icrf_to_body: x.q_icrf_to_body,
            omega_body_rad_s: x.omega_body_rad_s,
            wheel_speed_rad_s: wheels.speed_rad_s,
            angular_momentum_body_nms: self.plant.inertia * x.omega_body_rad_s
                + self.held.wheel_momentum_start_nms,
            mode: self.avionics.mode,
            rcd_on: &self.held.rcd_on,
            pointing_error_rad: control.pointing_error_rad,
            error_angle_rad: control.error_angle_rad,
            torques: now.torques,
            saturated: wheels.saturated(&self.plant.s.wheels),
            sun_dir_body: now.sun_dir_body,
            shadow_fraction: now.shadow_fraction,
        }
    }

    /// The state one control period later, with the held inputs; checked for failures.
    fn integrate(&self, t: f64, y: &StateVector, k1: &StateVector) -> Result<StateVector, Failure> {
        let mut env_failure: Option<EnvError> = None;
        let mut f = |t: f64, y: &StateVector| match self.plant.evaluate(&self.env, t, y, &self.held)
        {
            Ok(e) => e.rate,
            Err(e) => {
                env_failure.get_or_insert(e);
                StateVector::repeat(f64::NAN)
            }
        };
        let next = self.stepper.advance(&mut f, t, self.period_s, y, k1);
        if let Some(error) = env_failure {
            return Err(Failure::Environment { t_s: t, error });
        }
        let mut next = next.ok_or(Failure::IntegratorCollapsed { t_s: t })?;
        // Keep the quaternion on the unit sphere.
        let q = next.fixed_rows::<4>(6).normalize();
        next.fixed_rows_mut::<4>(6).copy_from(&q);
        check_state(&next, t + self.period_s)?;
        Ok(next)
    }
}

fn report_events(observer: &mut impl Observer, t_s: f64, control: &ControlStep) {
    if let Some(mode) = control.mode_change {
        observer.event(&Event::ModeChange { t_s, mode });
    }
    for axis in (0..3).filter(|&axis| control.newly_saturated[axis]) {
        observer.event(&Event::WheelSaturated { t_s, axis });
    }
}

/// Numerical failures: a non-finite state, a runaway body rate, the Earth's surface.
fn check_state(y: &StateVector, t_s: f64) -> Result<(), Failure> {
    if !y.iter().all(|v| v.is_finite()) {
        return Err(Failure::NonFinite { t_s });
    }
    let x = Kinematics::unpack(y);
    let rate_rad_s = x.omega_body_rad_s.norm();
    if rate_rad_s > MAX_BODY_RATE_RAD_S {
        return Err(Failure::BodyRate { t_s, rate_rad_s });
    }
    if x.r_gcrf_m.norm() < sail_env::frames::WGS84_A_M {
        return Err(Failure::HitEarth { t_s });
    }
    Ok(())
}
