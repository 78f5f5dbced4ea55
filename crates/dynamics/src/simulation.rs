//! The run loop: coupled orbit and attitude (Eqs. 1–3), controllers at the control period
//! with zero-order hold, and an [`Observer`] told about every control step and event.

use crate::attitude::{self, AttitudeQuaternion};
use crate::control::{self, Mode, PdController, RcdLatch, ReactionWheels};
use crate::environment::{EnvironmentModel, EnvironmentTables};
use crate::forces;
use crate::integrator::{self, State};
use crate::orbit;
use crate::scenario::{Method, Optics, Scenario};
use crate::validate::{validate, ScenarioError};
use nalgebra::{Matrix3, Quaternion, Vector3};
use sail_env::gravity::GM_EARTH_M3_S2;
use sail_env::{EnvError, Epoch, ShadowFraction};
use std::sync::Arc;

/// One astronomical unit, m (for the optional Sun-distance scaling of the SRP).
const ASTRONOMICAL_UNIT_M: f64 = 1.495_978_707e11;
/// A body rate past which the state is taken as numerically broken, rad/s.
const MAX_BODY_RATE_RAD_S: f64 = 10.0;

/// Torques on the spacecraft at one instant, body axes, N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Torques {
    /// Eq. 13.
    pub srp: Vector3<f64>,
    /// Eq. 14.
    pub drag: Vector3<f64>,
    /// Eq. 15.
    pub magnetic: Vector3<f64>,
    /// Eq. 18.
    pub gravity_gradient: Vector3<f64>,
    /// Eq. 32, all RCDs.
    pub rcd: Vector3<f64>,
    /// Eq. 24, the wheels on the body.
    pub wheels: Vector3<f64>,
}

impl Torques {
    /// SRP + drag + magnetic: the disturbance of the paper's Figs. 8 and 11.
    pub fn disturbance(&self) -> Vector3<f64> {
        self.srp + self.drag + self.magnetic
    }
}

/// What the run looks like at one control step (after the controller has acted).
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
    /// Wheel speeds after this step's update, rad/s.
    pub wheel_speed_rad_s: Vector3<f64>,
    /// Pointing mode.
    pub mode: Mode,
    /// Which RCDs are ON.
    pub rcd_on: &'a [bool],
    /// Error angles e (convention 6), rad.
    pub pointing_error_rad: Vector3<f64>,
    /// Rotation angle of the error, rad.
    pub error_angle_rad: f64,
    /// ZYX angles of the body relative to RSW, rad (about x, y, z).
    pub lvlh_angles_rad: Vector3<f64>,
    /// Torques at this instant.
    pub torques: Torques,
    /// Which wheels are pinned.
    pub saturated: [bool; 3],
    /// Sun direction from the spacecraft, body axes (unit).
    pub sun_dir_body: Vector3<f64>,
    /// Combined shadow fraction (1 = full Sun).
    pub shadow_fraction: f64,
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

/// Receives each control step and event of a run.
pub trait Observer {
    /// Called at every control step, including one at the end of the run.
    fn step(&mut self, sample: &StepSample);
    /// Called for every event, before the step it happens at.
    fn event(&mut self, _event: &Event) {}
}

/// Several observers fed by one run.
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn step(&mut self, sample: &StepSample) {
        self.0.step(sample);
        self.1.step(sample);
    }
    fn event(&mut self, event: &Event) {
        self.0.event(event);
        self.1.event(event);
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

/// The end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSummary {
    /// How it ended.
    pub status: RunStatus,
    /// Why it failed, if it did.
    pub message: Option<String>,
    /// Control steps taken.
    pub steps: usize,
    /// Seconds simulated.
    pub t_end_s: f64,
}

/// What stays constant over one control period.
struct Held {
    gravity_residual_itrf: Option<Vector3<f64>>,
    wheel_torque_nm: Vector3<f64>,
    wheel_momentum_nms: Vector3<f64>,
    rcd_on: Vec<bool>,
}

/// The constant parts of the model, derived from the scenario once.
struct Plant<'a> {
    s: &'a Scenario,
    inertia: Matrix3<f64>,
    inertia_inv: Matrix3<f64>,
    dipole: Vector3<f64>,
    cop_srp: Vector3<f64>,
    cop_drag: Vector3<f64>,
    base_sail_area_m2: f64,
    rcd_axes: Vec<usize>,
    /// A_j d_j of each device, m³, and their sum.
    rcd_area_moments: Vec<Vector3<f64>>,
    rcd_area_moment: Vector3<f64>,
    /// Σ A_j, m².
    rcd_area_m2: f64,
}

/// The state vector: r (3), v (3), q (4, scalar first), ω (3).
type StateVector = State<13>;

fn pack(
    r: &Vector3<f64>,
    v: &Vector3<f64>,
    q: &AttitudeQuaternion,
    w: &Vector3<f64>,
) -> StateVector {
    let mut y = StateVector::zeros();
    y.fixed_rows_mut::<3>(0).copy_from(r);
    y.fixed_rows_mut::<3>(3).copy_from(v);
    y[6] = q.w;
    y[7] = q.i;
    y[8] = q.j;
    y[9] = q.k;
    y.fixed_rows_mut::<3>(10).copy_from(w);
    y
}

fn unpack(y: &StateVector) -> (Vector3<f64>, Vector3<f64>, AttitudeQuaternion, Vector3<f64>) {
    (
        y.fixed_rows::<3>(0).into_owned(),
        y.fixed_rows::<3>(3).into_owned(),
        Quaternion::new(y[6], y[7], y[8], y[9]),
        y.fixed_rows::<3>(10).into_owned(),
    )
}

impl Plant<'_> {
    fn solar_pressure_pa(&self, sun_distance_m: f64) -> f64 {
        let sail = &self.s.sail;
        let p = sail.solar_flux_w_m2 / sail.speed_of_light_m_s;
        if sail.scale_with_sun_distance {
            p * (ASTRONOMICAL_UNIT_M / sun_distance_m).powi(2)
        } else {
            p
        }
    }

    /// The equations of motion at (t, y): the state derivative, and the torques.
    fn derivative(
        &self,
        env: &EnvironmentModel,
        t_s: f64,
        y: &StateVector,
        held: &Held,
    ) -> Result<(StateVector, Torques, Vector3<f64>, f64), EnvError> {
        let (r, v, q, w) = unpack(y);
        let q_unit = q.normalize();
        let c = attitude::dcm_icrf_to_body(&q_unit);
        let cond = env.conditions(t_s, &r)?;
        let m = &cond.gcrf_to_itrf;
        let gravity = env.gravity_gcrf(
            &r,
            m,
            held.gravity_residual_itrf.as_ref(),
            &cond.sun_gcrf_m,
            &cond.moon_gcrf_m,
        );

        // SRP (Eqs. 5–9), shadowed by the Earth and the Moon.
        let to_sun = cond.sun_gcrf_m - r;
        let sun_distance = to_sun.norm();
        let sun_dir_body = c * (to_sun / sun_distance);
        let shadow = ShadowFraction::new(&r, &cond.sun_gcrf_m, &cond.moon_gcrf_m).total();
        let pressure = self.solar_pressure_pa(sun_distance);
        let f_srp = forces::srp_force(
            &sun_dir_body,
            &self.s.sail.optics,
            pressure * self.base_sail_area_m2 * shadow,
        );

        // Drag (Eqs. 10–12).
        let v_rel_body = c * (v - env.atmosphere_velocity(&r, m));
        let f_drag = forces::drag_force(
            &v_rel_body,
            cond.density_kg_m3,
            self.s.sail.drag_coefficient,
            self.s.sail.area_m2,
        );

        // RCDs (Eq. 32, convention 11). Forces are linear in the area, so with f the force
        // per m² the sum over devices is (Σ A_j d_j) × f_OFF + Σ_ON A_j d_j × (f_ON − f_OFF).
        let rcd = &self.s.rcd;
        let mut rcd_torque = Vector3::zeros();
        let mut rcd_orbit_force = Vector3::zeros();
        if rcd.enabled {
            let pressure_per_m2 = pressure * if rcd.part_of_sail { shadow } else { 1.0 };
            let force_per_m2 = |optics: &Optics| {
                forces::rcd_force(
                    &sun_dir_body,
                    optics,
                    pressure_per_m2,
                    rcd.full_force_vector,
                )
            };
            let (f_on, f_off) = (force_per_m2(&rcd.on_optics), force_per_m2(&rcd.off_optics));
            rcd_torque = self.rcd_area_moment.cross(&f_off);
            for (j, moment) in self.rcd_area_moments.iter().enumerate() {
                if held.rcd_on[j] {
                    rcd_torque += moment.cross(&(f_on - f_off));
                }
            }
            if rcd.part_of_sail {
                let full_per_m2 =
                    |optics: &Optics| forces::srp_force(&sun_dir_body, optics, pressure_per_m2);
                let (g_on, g_off) = (full_per_m2(&rcd.on_optics), full_per_m2(&rcd.off_optics));
                let on_area: f64 = rcd
                    .devices
                    .iter()
                    .zip(&held.rcd_on)
                    .filter(|(_, on)| **on)
                    .map(|(d, _)| d.area_m2)
                    .sum();
                rcd_orbit_force = g_off * self.rcd_area_m2 + (g_on - g_off) * on_area;
            }
        }

        let r_body = c * r;
        let torques = Torques {
            srp: self.cop_srp.cross(&f_srp),
            drag: self.cop_drag.cross(&f_drag),
            magnetic: self.dipole.cross(&(c * cond.b_gcrf_t)),
            gravity_gradient: forces::gravity_gradient_torque(
                &r_body,
                &self.inertia,
                GM_EARTH_M3_S2,
            ),
            rcd: rcd_torque,
            wheels: held.wheel_torque_nm,
        };
        let total = torques.srp
            + torques.drag
            + torques.magnetic
            + torques.gravity_gradient
            + torques.rcd
            + torques.wheels;
        // Eq. 3, with the wheel momentum in the gyroscopic term if asked for.
        let angular_momentum = self.inertia * w + held.wheel_momentum_nms;
        let w_dot = self.inertia_inv * (total - w.cross(&angular_momentum));
        let q_dot = attitude::quaternion_rate(&q, &w);
        // Eqs. 1–2.
        let a = c.transpose() * (f_srp + f_drag + rcd_orbit_force) / self.s.spacecraft.mass_kg
            + gravity;

        let mut dy = StateVector::zeros();
        dy.fixed_rows_mut::<3>(0).copy_from(&v);
        dy.fixed_rows_mut::<3>(3).copy_from(&a);
        dy[6] = q_dot.w;
        dy[7] = q_dot.i;
        dy[8] = q_dot.j;
        dy[9] = q_dot.k;
        dy.fixed_rows_mut::<3>(10).copy_from(&w_dot);
        Ok((dy, torques, sun_dir_body, shadow))
    }
}

/// Runs a scenario to its end (or to a numerical failure), telling `observer` about each
/// control step. An invalid scenario is an error; a saturated or tumbling spacecraft is a
/// result.
pub fn run(s: &Scenario, observer: &mut impl Observer) -> Result<RunSummary, ScenarioError> {
    run_with_tables(s, None, observer)
}

/// [`run`], with the `fast` path's environment tables supplied: runs of a study that
/// share an epoch share them (tables that do not cover the run are not used).
pub fn run_with_tables(
    s: &Scenario,
    tables: Option<Arc<EnvironmentTables>>,
    observer: &mut impl Observer,
) -> Result<RunSummary, ScenarioError> {
    validate(s)?;
    let epoch = Epoch::from_utc_str(&s.epoch_utc).expect("validated");
    let period_s = s.control_period_s();
    let steps = (s.duration_days * 86_400.0 / period_s).round() as usize;
    let span_s = steps as f64 * period_s;
    let env_error = |e: EnvError| ScenarioError {
        path: "environment".into(),
        message: e.to_string(),
    };
    let mut env = EnvironmentModel::new(s, epoch, span_s, tables).map_err(env_error)?;

    let inertia = Matrix3::from_fn(|r, c| s.spacecraft.inertia_kg_m2[r][c]);
    let rcd_centres: Vec<Vector3<f64>> = s
        .rcd
        .devices
        .iter()
        .map(|d| Vector3::from(d.centre_m))
        .collect();
    let rcd_area: f64 = s.rcd.devices.iter().map(|d| d.area_m2).sum();
    let rcd_area_moments: Vec<Vector3<f64>> = s
        .rcd
        .devices
        .iter()
        .zip(&rcd_centres)
        .map(|(d, c)| c * d.area_m2)
        .collect();
    let plant = Plant {
        s,
        inertia,
        inertia_inv: inertia.try_inverse().expect("validated: positive definite"),
        dipole: Vector3::from(s.spacecraft.residual_dipole_a_m2),
        cop_srp: Vector3::from(s.sail.cop_srp_m),
        cop_drag: Vector3::from(s.sail.cop_drag_m),
        base_sail_area_m2: if s.rcd.enabled && s.rcd.part_of_sail {
            s.sail.area_m2 - rcd_area
        } else {
            s.sail.area_m2
        },
        rcd_axes: rcd_centres.iter().map(control::device_axis).collect(),
        rcd_area_moment: rcd_area_moments.iter().sum(),
        rcd_area_moments,
        rcd_area_m2: rcd_area,
    };

    // Convention 5: Earth pointing, co-rotating with LVLH, wheels at rest.
    let (r0, v0) = orbit::state_from_elements(&s.orbit, GM_EARTH_M3_S2);
    let c0 = attitude::earth_pointing_target(&r0, &v0);
    let n = orbit::mean_motion_rad_s(s.orbit.semi_major_axis_m, GM_EARTH_M3_S2);
    let mut y = pack(
        &r0,
        &v0,
        &attitude::quaternion_from_dcm(&c0),
        &Vector3::new(0.0, -n, 0.0),
    );

    let mut wheels = ReactionWheels::new();
    let mut pd = PdController::new();
    let mut latch = RcdLatch::default();
    let mut mode = Mode::Earth;
    let mut saturated_seen = [false; 3];
    let mut held = Held {
        gravity_residual_itrf: None,
        wheel_torque_nm: Vector3::zeros(),
        wheel_momentum_nms: Vector3::zeros(),
        rcd_on: vec![false; s.rcd.devices.len()],
    };
    let absolute_tolerance = {
        let mut a = StateVector::zeros();
        a.fixed_rows_mut::<3>(0).fill(1e-4);
        a.fixed_rows_mut::<3>(3).fill(1e-7);
        a.fixed_rows_mut::<4>(6).fill(1e-11);
        a.fixed_rows_mut::<3>(10).fill(1e-13);
        a
    };
    let substeps = match s.integrator.method {
        Method::Dopri45 => 1,
        _ => (period_s / s.integrator.step_s).round().max(1.0) as usize,
    };
    let h = period_s / substeps as f64;
    let fail = |k: usize, message: String| RunSummary {
        status: RunStatus::Failed,
        message: Some(message),
        steps: k,
        t_end_s: k as f64 * period_s,
    };

    for k in 0..=steps {
        let t = k as f64 * period_s;
        let (r, v, q, w) = unpack(&y);
        if env.is_slow_node(k, period_s) {
            if let Err(e) = env.advance_slow(t, &r, &v) {
                return Ok(fail(k, format!("environment at t = {t} s: {e}")));
            }
        }
        held.gravity_residual_itrf = env.gravity_residual_itrf(&r, &env.gcrf_to_itrf(t));
        // Mode logic on the previous step's wheel speeds (convention 9).
        let new_mode = control::next_mode(&s.modes, mode, &wheels.speed_rad_s);
        if new_mode != mode {
            mode = new_mode;
            observer.event(&Event::ModeChange { t_s: t, mode });
        }
        let c_body = attitude::dcm_icrf_to_body(&q.normalize());
        let (sun, _) = env.sun_moon(t);
        let sun_dir = (sun - r).normalize();
        let c_target = match mode {
            Mode::Earth => attitude::earth_pointing_target(&r, &v),
            Mode::Sun => attitude::sun_mode_target(s.modes.sun_target, &r, &v, &sun_dir),
        };
        let (error, error_angle) = attitude::error_angles(&c_target, &c_body);
        let command = pd
            .command(
                &s.controller.gain_schedule,
                &error,
                period_s,
                s.controller.pd_torque_limit_nm,
            )
            .map(|t| t.clamp(-s.wheels.torque_limit_nm, s.wheels.torque_limit_nm));
        held.wheel_torque_nm = wheels.apply(&s.wheels, &command, period_s);
        held.wheel_momentum_nms = if s.wheels.gyroscopic_coupling {
            wheels.speed_rad_s * s.wheels.inertia_kg_m2
        } else {
            Vector3::zeros()
        };
        let saturated = wheels.saturated(&s.wheels);
        for axis in 0..3 {
            if saturated[axis] && !saturated_seen[axis] {
                saturated_seen[axis] = true;
                observer.event(&Event::WheelSaturated { t_s: t, axis });
            }
        }

        // RCD logic on the current wheel speeds (convention 10).
        let sun_dir_body = c_body * sun_dir;
        held.rcd_on.iter_mut().for_each(|on| *on = false);
        if s.rcd.enabled {
            latch.update(&s.rcd, &wheels.speed_rad_s);
            let (_, cos_phi) = forces::lit_normal(&sun_dir_body);
            if mode == Mode::Sun && cos_phi.acos() < s.rcd.sun_angle_gate_rad {
                // Each device's ON-minus-OFF torque at this geometry.
                let pressure = plant.solar_pressure_pa((sun - r).norm());
                let per_m2 = |optics| {
                    forces::rcd_force(&sun_dir_body, optics, pressure, s.rcd.full_force_vector)
                };
                let switch = per_m2(&s.rcd.on_optics) - per_m2(&s.rcd.off_optics);
                let delta: Vec<Vector3<f64>> = plant
                    .rcd_area_moments
                    .iter()
                    .map(|m| m.cross(&switch))
                    .collect();
                control::rcd_states(&latch, &plant.rcd_axes, &delta, &mut held.rcd_on);
            }
        }

        let f = |t: f64, y: &StateVector| -> Result<StateVector, EnvError> {
            plant.derivative(&env, t, y, &held).map(|d| d.0)
        };
        let (k1, torques, sun_dir_body_now, shadow) = match plant.derivative(&env, t, &y, &held) {
            Ok(d) => d,
            Err(e) => return Ok(fail(k, format!("environment at t = {t} s: {e}"))),
        };
        let rsw = attitude::dcm_icrf_to_rsw(&r, &v);
        observer.step(&StepSample {
            t_s: t,
            r_gcrf_m: r,
            v_gcrf_m_s: v,
            q_icrf_to_body: q,
            omega_body_rad_s: w,
            wheel_speed_rad_s: wheels.speed_rad_s,
            mode,
            rcd_on: &held.rcd_on,
            pointing_error_rad: error,
            error_angle_rad: error_angle,
            lvlh_angles_rad: attitude::zyx_angles(&(c_body * rsw.transpose())),
            torques,
            saturated,
            sun_dir_body: sun_dir_body_now,
            shadow_fraction: shadow,
        });
        if k == steps {
            break;
        }

        // Integrate over the control period with the held inputs.
        let mut env_failure: Option<EnvError> = None;
        let mut g = |t: f64, y: &StateVector| -> StateVector {
            f(t, y).unwrap_or_else(|e| {
                env_failure.get_or_insert(e);
                StateVector::repeat(f64::NAN)
            })
        };
        let next = match s.integrator.method {
            Method::Ode3 | Method::Rk4 => {
                let mut y_sub = y;
                let mut k_sub = k1;
                for sub in 0..substeps {
                    let t_sub = t + sub as f64 * h;
                    if sub > 0 {
                        k_sub = g(t_sub, &y_sub);
                    }
                    y_sub = if s.integrator.method == Method::Ode3 {
                        integrator::ode3_step(&mut g, t_sub, &y_sub, &k_sub, h)
                    } else {
                        integrator::rk4_step(&mut g, t_sub, &y_sub, &k_sub, h)
                    };
                }
                Some(y_sub)
            }
            Method::Dopri45 => integrator::dopri45(
                &mut g,
                t,
                t + period_s,
                &y,
                &k1,
                s.integrator.relative_tolerance,
                &absolute_tolerance,
            )
            .map(|(y, _)| y),
        };
        if let Some(e) = env_failure {
            return Ok(fail(k, format!("environment at t = {t} s: {e}")));
        }
        let Some(mut next) = next else {
            return Ok(fail(
                k,
                format!("the adaptive integrator's step collapsed at t = {t} s"),
            ));
        };
        // Keep the quaternion on the unit sphere.
        let qn = next.fixed_rows::<4>(6).normalize();
        next.fixed_rows_mut::<4>(6).copy_from(&qn);
        let (r_next, _, _, w_next) = unpack(&next);
        if !next.iter().all(|x| x.is_finite()) {
            return Ok(fail(
                k + 1,
                format!("the state became non-finite at t = {} s", t + period_s),
            ));
        }
        if w_next.norm() > MAX_BODY_RATE_RAD_S {
            return Ok(fail(
                k + 1,
                format!(
                    "body rate {:.3} rad/s exceeds {MAX_BODY_RATE_RAD_S} rad/s at t = {} s",
                    w_next.norm(),
                    t + period_s
                ),
            ));
        }
        if r_next.norm() < sail_env::frames::WGS84_A_M {
            return Ok(fail(
                k + 1,
                format!("the spacecraft hit the Earth at t = {} s", t + period_s),
            ));
        }
        y = next;
    }
    Ok(RunSummary {
        status: RunStatus::Completed,
        message: None,
        steps,
        t_end_s: span_s,
    })
}
