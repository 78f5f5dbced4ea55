//! The plant: the equations of motion of the sail (Eqs. 1–3) with every force and torque
//! (Eqs. 4–18, 24, 32), for inputs held over a control period.

use crate::attitude::{self, AttitudeQuaternion};
use crate::environment::{Conditions, EnvironmentModel};
use crate::forces;
use crate::integrator::State;
use crate::scenario::{Optics, Scenario};
use nalgebra::{Matrix3, Quaternion, Vector3};
use sail_env::gravity::GM_EARTH_M3_S2;
use sail_env::{EnvError, ShadowFraction};

/// One astronomical unit, m (for the optional Sun-distance scaling of the SRP).
const ASTRONOMICAL_UNIT_M: f64 = 1.495_978_707e11;

/// The state vector: r (3, GCRF, m), v (3, GCRF, m/s), q (4, ICRF → body, scalar first),
/// ω (3, body, rad/s).
pub type StateVector = State<13>;

/// The state unpacked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    /// Position, GCRF, m.
    pub r_gcrf_m: Vector3<f64>,
    /// Velocity, GCRF, m/s.
    pub v_gcrf_m_s: Vector3<f64>,
    /// Attitude, ICRF → body.
    pub q_icrf_to_body: AttitudeQuaternion,
    /// Body rate, body axes, rad/s.
    pub omega_body_rad_s: Vector3<f64>,
}

impl Kinematics {
    /// Packs the state vector.
    pub fn pack(&self) -> StateVector {
        let mut y = StateVector::zeros();
        y.fixed_rows_mut::<3>(0).copy_from(&self.r_gcrf_m);
        y.fixed_rows_mut::<3>(3).copy_from(&self.v_gcrf_m_s);
        let q = &self.q_icrf_to_body;
        y[6] = q.w;
        y[7] = q.i;
        y[8] = q.j;
        y[9] = q.k;
        y.fixed_rows_mut::<3>(10).copy_from(&self.omega_body_rad_s);
        y
    }

    /// Unpacks the state vector.
    pub fn unpack(y: &StateVector) -> Self {
        Self {
            r_gcrf_m: y.fixed_rows::<3>(0).into_owned(),
            v_gcrf_m_s: y.fixed_rows::<3>(3).into_owned(),
            q_icrf_to_body: Quaternion::new(y[6], y[7], y[8], y[9]),
            omega_body_rad_s: y.fixed_rows::<3>(10).into_owned(),
        }
    }
}

/// Torques on the spacecraft at one instant, body axes, N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Torques {
    /// Eq. 13.
    pub srp: Vector3<f64>,
    /// Eq. 14.
    pub drag: Vector3<f64>,
    /// Eq. 15, with B in body axes by Eqs. 16–17.
    pub magnetic: Vector3<f64>,
    /// Eq. 18.
    pub gravity_gradient: Vector3<f64>,
    /// Eq. 32, all RCDs.
    pub rcd: Vector3<f64>,
    /// Eqs. 19 and 24, the wheels on the body.
    pub wheels: Vector3<f64>,
}

impl Torques {
    /// SRP + drag + magnetic: τ_b of Eq. 4 without τ_GG, the disturbance of the paper's
    /// Figs. 8 and 11.
    pub fn disturbance(&self) -> Vector3<f64> {
        self.srp + self.drag + self.magnetic
    }

    /// Every torque of Eq. 3: M_b (wheels, Eqs. 19 and 24; RCDs, Eq. 32) plus τ_b of Eq. 4
    /// (SRP, drag, magnetic, gravity gradient).
    pub fn total(&self) -> Vector3<f64> {
        self.disturbance() + self.gravity_gradient + self.rcd + self.wheels
    }
}

/// What the controllers hold constant over one control period.
#[derive(Clone, Debug)]
pub struct Held {
    /// The wheels' torque on the body (Eq. 24), N m.
    pub wheel_torque_nm: Vector3<f64>,
    /// The wheels' momentum h_w at the start of the period, body axes, N m s; it ramps
    /// by −`wheel_torque_nm`·(t − `period_start_s`) inside the period.
    pub wheel_momentum_start_nms: Vector3<f64>,
    /// When the period started, s.
    pub period_start_s: f64,
    /// Which RCDs are ON.
    pub rcd_on: Vec<bool>,
}

impl Held {
    /// Inputs at rest for `devices` RCDs.
    pub fn new(devices: usize) -> Self {
        Self {
            wheel_torque_nm: Vector3::zeros(),
            wheel_momentum_start_nms: Vector3::zeros(),
            period_start_s: 0.0,
            rcd_on: vec![false; devices],
        }
    }

    /// The wheel momentum at `t_s` inside the period, N m s (Eq. 20 with the constant
    /// torque of Eq. 24: ḣ_w = −τ_SC).
    pub fn wheel_momentum_nms(&self, t_s: f64) -> Vector3<f64> {
        self.wheel_momentum_start_nms - self.wheel_torque_nm * (t_s - self.period_start_s)
    }
}

/// The equations of motion evaluated at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    /// dy/dt.
    pub rate: StateVector,
    /// The torques.
    pub torques: Torques,
    /// Unit vector from the spacecraft to the Sun, body axes.
    pub sun_dir_body: Vector3<f64>,
    /// Combined shadow fraction (1 = full Sun).
    pub shadow_fraction: f64,
}

/// The constant parts of the model, derived from the scenario once.
pub struct Plant<'a> {
    /// The scenario.
    pub s: &'a Scenario,
    /// Inertia tensor, body axes, kg m².
    pub inertia: Matrix3<f64>,
    inertia_inv: Matrix3<f64>,
    dipole: Vector3<f64>,
    cop_srp: Vector3<f64>,
    cop_drag: Vector3<f64>,
    base_sail_area_m2: f64,
    /// The body axis (0 = x, 1 = y) each RCD serves.
    pub rcd_axes: Vec<usize>,
    /// A_j d_j of each device, m³.
    pub rcd_area_moments: Vec<Vector3<f64>>,
    rcd_area_moment: Vector3<f64>,
    rcd_area_m2: f64,
}

impl<'a> Plant<'a> {
    /// The plant of a validated scenario.
    pub fn new(s: &'a Scenario) -> Self {
        let inertia = Matrix3::from_fn(|r, c| s.spacecraft.inertia_kg_m2[r][c]);
        let rcd_area_m2: f64 = s.rcd.devices.iter().map(|d| d.area_m2).sum();
        let rcd_area_moments: Vec<Vector3<f64>> = s
            .rcd
            .devices
            .iter()
            .map(|d| Vector3::from(d.centre_m) * d.area_m2)
            .collect();
        Self {
            s,
            inertia,
            inertia_inv: inertia.try_inverse().expect("validated: positive definite"),
            dipole: Vector3::from(s.spacecraft.residual_dipole_a_m2),
            cop_srp: Vector3::from(s.sail.cop_srp_m),
            cop_drag: Vector3::from(s.sail.cop_drag_m),
            base_sail_area_m2: if s.rcd.enabled && s.rcd.part_of_sail {
                s.sail.area_m2 - rcd_area_m2
            } else {
                s.sail.area_m2
            },
            rcd_axes: s
                .rcd
                .devices
                .iter()
                .map(|d| crate::control::device_axis(&Vector3::from(d.centre_m)))
                .collect(),
            rcd_area_moment: rcd_area_moments.iter().sum(),
            rcd_area_moments,
            rcd_area_m2,
        }
    }

    /// P_srp of Eq. 9, Pa, optionally scaled by the Sun distance.
    pub fn solar_pressure_pa(&self, sun_distance_m: f64) -> f64 {
        let sail = &self.s.sail;
        let p = sail.solar_flux_w_m2 / sail.speed_of_light_m_s;
        if sail.scale_with_sun_distance {
            p * (ASTRONOMICAL_UNIT_M / sun_distance_m).powi(2)
        } else {
            p
        }
    }

    /// The RCD force per m² in a given state that enters the torque (Eq. 32).
    fn rcd_force_per_m2(
        &self,
        sun_dir_body: &Vector3<f64>,
        optics: &Optics,
        pressure_pa: f64,
    ) -> Vector3<f64> {
        forces::rcd_force(
            sun_dir_body,
            optics,
            pressure_pa,
            self.s.rcd.full_force_vector,
        )
    }

    /// Each device's ON-minus-OFF torque at this geometry (what switching it ON adds), N m.
    pub fn rcd_switch_torques(
        &self,
        sun_dir_body: &Vector3<f64>,
        pressure_pa: f64,
        out: &mut Vec<Vector3<f64>>,
    ) {
        let rcd = &self.s.rcd;
        let switch = self.rcd_force_per_m2(sun_dir_body, &rcd.on_optics, pressure_pa)
            - self.rcd_force_per_m2(sun_dir_body, &rcd.off_optics, pressure_pa);
        out.clear();
        out.extend(self.rcd_area_moments.iter().map(|m| m.cross(&switch)));
    }

    /// The RCDs' torque (Eq. 32, convention 11) and, when they are part of the sail, their
    /// force on the orbit, body axes. Forces are linear in the area, so with f the force
    /// per m² the torque is (Σ A_j d_j) × f_OFF + Σ_ON A_j d_j × (f_ON − f_OFF).
    fn rcd_torque_and_force(
        &self,
        sun_dir_body: &Vector3<f64>,
        pressure_pa: f64,
        shadow: f64,
        rcd_on: &[bool],
    ) -> (Vector3<f64>, Vector3<f64>) {
        let rcd = &self.s.rcd;
        if !rcd.enabled {
            return (Vector3::zeros(), Vector3::zeros());
        }
        let pressure_pa = pressure_pa * if rcd.part_of_sail { shadow } else { 1.0 };
        let f_on = self.rcd_force_per_m2(sun_dir_body, &rcd.on_optics, pressure_pa);
        let f_off = self.rcd_force_per_m2(sun_dir_body, &rcd.off_optics, pressure_pa);
        let mut torque = self.rcd_area_moment.cross(&f_off);
        for (moment, _) in self
            .rcd_area_moments
            .iter()
            .zip(rcd_on)
            .filter(|(_, on)| **on)
        {
            torque += moment.cross(&(f_on - f_off));
        }
        if !rcd.part_of_sail {
            return (torque, Vector3::zeros());
        }
        let full = |optics: &Optics| forces::srp_force(sun_dir_body, optics, pressure_pa);
        let (g_on, g_off) = (full(&rcd.on_optics), full(&rcd.off_optics));
        let on_area: f64 = rcd
            .devices
            .iter()
            .zip(rcd_on)
            .filter(|(_, on)| **on)
            .map(|(d, _)| d.area_m2)
            .sum();
        (torque, g_off * self.rcd_area_m2 + (g_on - g_off) * on_area)
    }

    /// The equations of motion at (t, y) with the held inputs: Eqs. 1–2 for the orbit,
    /// Eq. 3 (with the wheel momentum if `wheels.gyroscopic_coupling`) and the quaternion
    /// kinematics for the attitude.
    pub fn evaluate(
        &self,
        env: &EnvironmentModel,
        t_s: f64,
        y: &StateVector,
        held: &Held,
    ) -> Result<Evaluation, EnvError> {
        let cond = env.conditions(t_s, &y.fixed_rows::<3>(0).into_owned())?;
        Ok(self.evaluate_in(env, &cond, t_s, y, held))
    }

    /// [`Plant::evaluate`] with the environment's conditions at (t, r) already known.
    pub fn evaluate_in(
        &self,
        env: &EnvironmentModel,
        cond: &Conditions,
        t_s: f64,
        y: &StateVector,
        held: &Held,
    ) -> Evaluation {
        let x = Kinematics::unpack(y);
        let (r, v, w) = (x.r_gcrf_m, x.v_gcrf_m_s, x.omega_body_rad_s);
        let c = attitude::dcm_icrf_to_body(&x.q_icrf_to_body.normalize());

        // SRP (Eqs. 5–9), shadowed by the Earth and the Moon.
        let to_sun = cond.sun_gcrf_m - r;
        let sun_distance = to_sun.norm();
        let sun_dir_body = c * (to_sun / sun_distance);
        let shadow = if cond.moon_may_shade {
            ShadowFraction::new(&r, &cond.sun_gcrf_m, &cond.moon_gcrf_m)
        } else {
            ShadowFraction::earth_only(&r, &cond.sun_gcrf_m)
        }
        .total();
        let pressure = self.solar_pressure_pa(sun_distance);
        let sail = &self.s.sail;
        let f_srp = forces::srp_force(
            &sun_dir_body,
            &sail.optics,
            pressure * self.base_sail_area_m2 * shadow,
        );
        // Drag (Eqs. 10–12).
        let v_rel_body = c * (v - env.atmosphere_velocity(&r, &cond.pole_gcrf));
        let f_drag = forces::drag_force(
            &v_rel_body,
            cond.density_kg_m3,
            sail.drag_coefficient,
            sail.area_m2,
        );
        // RCDs (Eq. 32).
        let (rcd_torque, rcd_force) =
            self.rcd_torque_and_force(&sun_dir_body, pressure, shadow, &held.rcd_on);

        let gravity_gradient = if self.s.environment.gravity_gradient {
            forces::gravity_gradient_torque(&(c * r), &self.inertia, GM_EARTH_M3_S2)
        } else {
            Vector3::zeros()
        };
        let torques = Torques {
            srp: self.cop_srp.cross(&f_srp),
            drag: self.cop_drag.cross(&f_drag),
            magnetic: self.dipole.cross(&(c * cond.b_gcrf_t)),
            gravity_gradient,
            rcd: rcd_torque,
            wheels: held.wheel_torque_nm,
        };
        // Eq. 3, with the wheel momentum in the gyroscopic term if asked for.
        let mut angular_momentum = self.inertia * w;
        if self.s.wheels.gyroscopic_coupling {
            angular_momentum += held.wheel_momentum_nms(t_s);
        }
        let w_dot = self.inertia_inv * (torques.total() - w.cross(&angular_momentum));
        let q_dot = attitude::quaternion_rate(&x.q_icrf_to_body, &w);
        // Eqs. 1–2.
        let a = c.transpose() * (f_srp + f_drag + rcd_force) / self.s.spacecraft.mass_kg
            + cond.gravity_gcrf_m_s2;

        let mut rate = StateVector::zeros();
        rate.fixed_rows_mut::<3>(0).copy_from(&v);
        rate.fixed_rows_mut::<3>(3).copy_from(&a);
        rate[6] = q_dot.w;
        rate[7] = q_dot.i;
        rate[8] = q_dot.j;
        rate[9] = q_dot.k;
        rate.fixed_rows_mut::<3>(10).copy_from(&w_dot);
        Evaluation {
            rate,
            torques,
            sun_dir_body,
            shadow_fraction: shadow,
        }
    }
}
