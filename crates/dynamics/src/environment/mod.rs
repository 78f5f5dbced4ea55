//! The environment along a run, at either fidelity (docs/model.md, section 5.2).
//!
//! `exact` evaluates every model at every integrator stage: the full nutation series,
//! the Sun and Moon series, EGM2008 to the scenario's degree, NRLMSISE-00 and WMM.
//!
//! `fast` keeps the physics and changes only when slow quantities are computed:
//! - the precession-nutation matrix `Q(t)` from daily nodes, cubic (1e-9 rad), with the
//!   Earth rotation angle exact; the Sun and Moon from hourly nodes, cubic;
//! - the Earth's field is point mass + J2 at every stage, with the rest of EGM2008
//!   evaluated at the slow nodes;
//! - density and magnetic field at the slow nodes, read from tables shared by the runs
//!   of a study ([`tables`]): density on the orbit's nominal circle (rows every 2 h, 24
//!   nodes around it, corrected for the run's radial offset), the field on a 7.5° grid
//!   of the sphere of that radius (scaled by r⁻³); a position more than
//!   [`FIELD_TABLE_REACH_M`] from the circle is evaluated directly;
//! - every slow quantity (the pole, the Sun and Moon and their pull too) is interpolated
//!   between slow nodes `slow_update_s` apart, placed where a two-body prediction puts
//!   the spacecraft: by the cubic through the segment's two nodes and the two before
//!   (the line, then the quadratic, in the first two segments); with historical space
//!   weather, density only through the nodes of the same UTC day, so that it jumps at
//!   midnight as the model's does.

mod tables;

pub use tables::{EnvironmentTables, FIELD_TABLE_REACH_M};

use crate::scenario::{Fidelity, Scenario, SpaceWeatherSource};
use nalgebra::{Matrix3, Vector3};
use sail_env::frames::{self, EARTH_ROTATION_RATE_RAD_S};
use sail_env::{
    atmosphere, ephemeris, gravity, magnetic, shadow, EarthGravity, EnvError, Epoch, Geodetic,
    SpaceWeather,
};
use std::sync::Arc;

/// What the environment gives the equations of motion at one instant.
pub struct Conditions {
    /// The Earth's pole (the ITRF z axis) in GCRF.
    pub pole_gcrf: Vector3<f64>,
    /// Earth gravity plus, if on, the Sun and Moon, GCRF, m/s².
    pub gravity_gcrf_m_s2: Vector3<f64>,
    /// Geocentric Sun, GCRF, m.
    pub sun_gcrf_m: Vector3<f64>,
    /// Geocentric Moon, GCRF, m.
    pub moon_gcrf_m: Vector3<f64>,
    /// Atmospheric density, kg/m³.
    pub density_kg_m3: f64,
    /// Magnetic field, GCRF, T (zero when the field is off).
    pub b_gcrf_t: Vector3<f64>,
    /// Whether the Moon may hide part of the Sun (false: the shadow is the Earth's alone).
    pub moon_may_shade: bool,
}

/// The slow quantities at one node.
#[derive(Clone, Copy, Debug)]
struct SlowNode {
    t_s: f64,
    density_kg_m3: f64,
    b_gcrf_t: Vector3<f64>,
    /// Gravity beyond point mass + J2 (the rest of EGM2008, the Sun and Moon), GCRF, m/s².
    gravity_beyond_j2_gcrf: Vector3<f64>,
    /// The Earth's pole, GCRF.
    pole_gcrf: Vector3<f64>,
    /// Geocentric Sun and Moon, GCRF, m.
    sun_gcrf_m: Vector3<f64>,
    moon_gcrf_m: Vector3<f64>,
}

impl SlowNode {
    /// `Σ wᵢ·nodesᵢ` at `t_s`, quantity by quantity.
    fn weighted(nodes: &[SlowNode; 4], w: &[f64; 4], t_s: f64) -> SlowNode {
        let sum = |f: fn(&SlowNode) -> Vector3<f64>| {
            f(&nodes[0]) * w[0] + f(&nodes[1]) * w[1] + f(&nodes[2]) * w[2] + f(&nodes[3]) * w[3]
        };
        SlowNode {
            t_s,
            density_kg_m3: (0..4).map(|i| nodes[i].density_kg_m3 * w[i]).sum(),
            b_gcrf_t: sum(|n| n.b_gcrf_t),
            gravity_beyond_j2_gcrf: sum(|n| n.gravity_beyond_j2_gcrf),
            pole_gcrf: sum(|n| n.pole_gcrf),
            sun_gcrf_m: sum(|n| n.sun_gcrf_m),
            moon_gcrf_m: sum(|n| n.moon_gcrf_m),
        }
    }
}

/// The margin by which the Moon must clear the Sun's disk at a segment's nodes for the
/// segment to skip the Moon's shadow, rad, besides how far the two can close in on each
/// other inside it.
const MOON_SHADE_MARGIN_RAD: f64 = 0.01;

/// A bound on how fast the geocentric Sun and Moon close in on each other, rad/s: the
/// Moon moves at most 3.0e-6 rad/s (at perigee), the Sun 2e-7.
const SUN_MOON_CLOSING_RATE_RAD_S: f64 = 4e-6;

/// Lagrange weights at `x` of nodes at x = −2, −1, 0, 1 (the last `count` of them):
/// the line through the last two, the quadratic through three, the cubic through four.
fn equally_spaced_weights(count: usize, x: f64) -> [f64; 4] {
    match count {
        2 => [0.0, 0.0, 1.0 - x, x],
        3 => [0.0, 0.5 * x * (x - 1.0), 1.0 - x * x, 0.5 * x * (x + 1.0)],
        _ => tables::cubic_weights([x + 2.0, x + 1.0, x, x - 1.0]),
    }
}

/// Lagrange weights at `t` of nodes at any distinct `times`.
fn lagrange_weights(times: &[f64], t: f64) -> Vec<f64> {
    times
        .iter()
        .enumerate()
        .map(|(i, ti)| {
            times
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .map(|(_, tj)| (t - tj) / (ti - tj))
                .product()
        })
        .collect()
}

/// The slow nodes up to the current segment's end, `slow_update_s` apart: up to two
/// before the segment, then its start and its end (the last `count` of `nodes`).
#[derive(Clone, Copy, Debug)]
struct SlowSegment {
    nodes: [SlowNode; 4],
    count: usize,
    /// With historical space weather the density jumps at each UTC midnight, as the
    /// drivers change: `Some(seconds from the run's start back to its UTC midnight)`.
    density_day_start_s: Option<f64>,
    /// Whether the nodes in use fall on two UTC days (and density must not be
    /// interpolated across the midnight between them).
    nodes_span_midnight: bool,
    /// Whether the Moon can hide none of the Sun anywhere in the segment
    /// ([`EnvironmentModel::moon_out_of_reach`]).
    moon_clear: bool,
}

impl SlowSegment {
    fn new(empty: SlowNode, density_day_start_s: Option<f64>) -> Self {
        Self {
            nodes: [empty; 4],
            count: 0,
            density_day_start_s,
            nodes_span_midnight: false,
            moon_clear: false,
        }
    }

    fn start(&self) -> &SlowNode {
        &self.nodes[2]
    }

    fn end(&self) -> &SlowNode {
        &self.nodes[3]
    }

    /// Starts the next segment at the old end (or, first, at `start`), ending at `end`.
    fn advance(&mut self, start: Option<SlowNode>, end: SlowNode) {
        self.nodes.rotate_left(1);
        if let Some(start) = start {
            self.nodes[2] = start;
            self.count = 1;
        }
        self.nodes[3] = end;
        self.count = (self.count + 1).min(4);
        let first = &self.nodes[4 - self.count];
        self.nodes_span_midnight =
            self.density_day_start_s.is_some() && self.utc_day(first.t_s) != self.utc_day(end.t_s);
    }

    /// The UTC day (counted from the run's first) of `t_s`, with historical space weather.
    fn utc_day(&self, t_s: f64) -> f64 {
        self.density_day_start_s
            .map_or(0.0, |start| tables::utc_day(start, t_s))
    }

    /// The slow quantities at `t_s` inside the segment: the cubic through the segment's
    /// nodes and the two before it (its error a fourth order in the segment's length;
    /// the line and the quadratic in the first two segments). Density is interpolated
    /// through the nodes of `t_s`'s UTC day only, so that it jumps at midnight as the
    /// model's does.
    fn at(&self, t_s: f64) -> SlowNode {
        let (start, end) = (self.start().t_s, self.end().t_s);
        let t_s = t_s.clamp(start, end);
        let x = (t_s - start) / (end - start);
        // Nodes not yet filled (the first two segments) carry zero weight.
        let mut node = SlowNode::weighted(&self.nodes, &equally_spaced_weights(self.count, x), t_s);
        let nodes = &self.nodes[4 - self.count..];
        if self.nodes_span_midnight {
            let day = |t: f64| self.utc_day(t);
            let same_day: Vec<&SlowNode> =
                nodes.iter().filter(|n| day(n.t_s) == day(t_s)).collect();
            let times: Vec<f64> = same_day.iter().map(|n| n.t_s).collect();
            let w = lagrange_weights(&times, t_s);
            node.density_kg_m3 = same_day
                .iter()
                .zip(w)
                .map(|(n, w)| n.density_kg_m3 * w)
                .sum();
        }
        node
    }
}

/// The environment of one run.
pub struct EnvironmentModel {
    epoch: Epoch,
    fidelity: Fidelity,
    gravity: EarthGravity,
    third_body: bool,
    magnetic_field: bool,
    fixed_space_weather: Option<SpaceWeather>,
    slow_update_s: f64,
    tables: Option<Arc<EnvironmentTables>>,
    slow: SlowSegment,
    space_weather_day: std::cell::Cell<Option<(f64, SpaceWeather)>>,
}

impl EnvironmentModel {
    /// Prepares the environment for a run of `s` from its epoch, with the `fast` path's
    /// tables if given and suitable (else built here).
    pub fn new(
        s: &Scenario,
        epoch: Epoch,
        tables: Option<Arc<EnvironmentTables>>,
    ) -> Result<Self, EnvError> {
        let env = &s.environment;
        let fixed_space_weather = match &env.space_weather {
            SpaceWeatherSource::Fixed { f107, f107a, ap } => {
                Some(SpaceWeather::new(*f107, *f107a, *ap)?)
            }
            SpaceWeatherSource::Historical(_) => None,
        };
        let tables = match env.fidelity {
            Fidelity::Exact => None,
            Fidelity::Fast => Some(match tables {
                Some(t) if t.covers(s, s.environment_span_s()) => t,
                _ => Arc::new(EnvironmentTables::for_run(s)),
            }),
        };
        let empty = SlowNode {
            t_s: 0.0,
            density_kg_m3: 0.0,
            b_gcrf_t: Vector3::zeros(),
            gravity_beyond_j2_gcrf: Vector3::zeros(),
            pole_gcrf: Vector3::zeros(),
            sun_gcrf_m: Vector3::zeros(),
            moon_gcrf_m: Vector3::zeros(),
        };
        Ok(Self {
            epoch,
            fidelity: env.fidelity,
            gravity: EarthGravity::new(env.gravity_degree)?,
            third_body: env.third_body,
            magnetic_field: env.magnetic_field,
            fixed_space_weather,
            slow_update_s: env.slow_update_s,
            tables,
            slow: SlowSegment::new(
                empty,
                fixed_space_weather
                    .is_none()
                    .then(|| tables::utc_day_start_s(&epoch)),
            ),
            space_weather_day: std::cell::Cell::new(None),
        })
    }

    /// The epoch `t_s` seconds into the run.
    pub fn epoch_at(&self, t_s: f64) -> Epoch {
        self.epoch.plus_seconds(t_s)
    }

    /// Geocentric Sun and Moon from the analytic theories (the `exact` path), GCRF, m.
    fn sun_moon(&self, t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
        let e = self.epoch_at(t_s);
        (
            ephemeris::sun_position_gcrf(&e),
            ephemeris::moon_position_gcrf(&e),
        )
    }

    /// Velocity of the co-rotating atmosphere at `r_gcrf_m` (Eq. 12), GCRF, m/s: the
    /// Earth's sidereal rate about its pole (polar motion neglected).
    pub fn atmosphere_velocity(
        &self,
        r_gcrf_m: &Vector3<f64>,
        pole_gcrf: &Vector3<f64>,
    ) -> Vector3<f64> {
        (pole_gcrf * EARTH_ROTATION_RATE_RAD_S).cross(r_gcrf_m)
    }

    /// Density and GCRF magnetic field computed by the models at one time and place (the
    /// magnetic field at the time of day in `exact` fidelity, at the date in `fast`).
    fn density_and_field_at(
        &self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        m: &Matrix3<f64>,
    ) -> Result<(f64, Vector3<f64>), EnvError> {
        let epoch = self.epoch_at(t_s);
        let geodetic = Geodetic::from_itrf(&(m * r_gcrf_m));
        let space_weather = match self.fixed_space_weather {
            Some(sw) => sw,
            None => self.historical_space_weather(&epoch)?,
        };
        let density = atmosphere::density_kg_m3(&epoch, &geodetic, &space_weather);
        if !self.magnetic_field {
            return Ok((density, Vector3::zeros()));
        }
        let b_ned = match self.fidelity {
            Fidelity::Exact => magnetic::field_ned_t(&epoch, &geodetic)?,
            Fidelity::Fast => magnetic::field_ned_t_on_date(&epoch, &geodetic)?,
        };
        Ok((density, m.transpose() * (geodetic.ned_to_itrf() * b_ned)))
    }

    /// The record's drivers for the UTC day of `epoch` (they change once a day), cached.
    fn historical_space_weather(&self, epoch: &Epoch) -> Result<SpaceWeather, EnvError> {
        let day = epoch.mjd_utc().floor();
        if let Some((cached_day, sw)) = self.space_weather_day.get() {
            if cached_day == day {
                return Ok(sw);
            }
        }
        let sw = SpaceWeather::historical(epoch)?;
        self.space_weather_day.set(Some((day, sw)));
        Ok(sw)
    }

    /// Every slow quantity computed by the models at `t_s` and `r_gcrf_m` (the `exact`
    /// path, every stage).
    fn exact_node(&self, t_s: f64, r_gcrf_m: &Vector3<f64>) -> Result<SlowNode, EnvError> {
        let m = frames::gcrf_to_itrf(&self.epoch_at(t_s));
        let density_and_field = self.density_and_field_at(t_s, r_gcrf_m, &m)?;
        Ok(self.node(t_s, r_gcrf_m, &m, density_and_field, self.sun_moon(t_s)))
    }

    /// The slow quantities at `t_s` and `r_gcrf_m` in `fast` fidelity: density and field
    /// from the tables where they reach, else from the models.
    fn slow_node(&self, t_s: f64, r_gcrf_m: &Vector3<f64>) -> Result<SlowNode, EnvError> {
        let tables = self.tables.as_ref().expect("fast fidelity has tables");
        let time = tables.node_time(t_s);
        let m = &time.gcrf_to_itrf;
        let density_and_field = match tables.density_and_field(t_s, r_gcrf_m, &time) {
            Some(found) => found?,
            None => self.density_and_field_at(t_s, r_gcrf_m, m)?,
        };
        Ok(self.node(t_s, r_gcrf_m, m, density_and_field, time.sun_moon))
    }

    /// A node from its density and field, Sun and Moon, and the GCRF → ITRF matrix `m`
    /// (which gives the pole and the gravity beyond J2).
    fn node(
        &self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        m: &Matrix3<f64>,
        (density_kg_m3, b_gcrf_t): (f64, Vector3<f64>),
        (sun_gcrf_m, moon_gcrf_m): (Vector3<f64>, Vector3<f64>),
    ) -> SlowNode {
        SlowNode {
            t_s,
            density_kg_m3,
            b_gcrf_t,
            gravity_beyond_j2_gcrf: self.gravity_beyond_j2(r_gcrf_m, m, &sun_gcrf_m, &moon_gcrf_m),
            pole_gcrf: m.row(2).transpose(),
            sun_gcrf_m,
            moon_gcrf_m,
        }
    }

    /// Gravity beyond point mass + J2 at `r_gcrf_m`, GCRF, m/s²: the rest of EGM2008 and,
    /// if on, the Sun and Moon (Montenbruck & Gill Eq. 3.37).
    fn gravity_beyond_j2(
        &self,
        r_gcrf_m: &Vector3<f64>,
        gcrf_to_itrf: &Matrix3<f64>,
        sun_gcrf_m: &Vector3<f64>,
        moon_gcrf_m: &Vector3<f64>,
    ) -> Vector3<f64> {
        let r_itrf_m = gcrf_to_itrf * r_gcrf_m;
        let earth_itrf = self.gravity.acceleration_itrf(&r_itrf_m)
            - gravity::point_mass_j2_acceleration_itrf(&r_itrf_m);
        let earth = gcrf_to_itrf.transpose() * earth_itrf;
        if self.third_body {
            earth + gravity::sun_moon_acceleration(r_gcrf_m, sun_gcrf_m, moon_gcrf_m)
        } else {
            earth
        }
    }

    /// In `fast` fidelity, starts a new slow segment at `t_s` (a node): its end value is
    /// computed where a two-body prediction from (r, v) puts the spacecraft a segment
    /// later. The first call also computes the start value at `r`.
    pub fn advance_slow(
        &mut self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        v_gcrf_m_s: &Vector3<f64>,
    ) -> Result<(), EnvError> {
        if self.fidelity == Fidelity::Exact {
            return Ok(());
        }
        let start = if t_s == 0.0 {
            Some(self.slow_node(0.0, r_gcrf_m)?)
        } else {
            None
        };
        let r_end = crate::orbit::kepler_position(
            r_gcrf_m,
            v_gcrf_m_s,
            self.slow_update_s,
            gravity::GM_EARTH_M3_S2,
        );
        let end = self.slow_node(t_s + self.slow_update_s, &r_end)?;
        self.slow.advance(start, end);
        self.slow.moon_clear = self.moon_out_of_reach(r_gcrf_m, v_gcrf_m_s);
        Ok(())
    }

    /// Whether the Moon can hide none of the Sun anywhere in the current segment, for a
    /// spacecraft at (r, v) at its start: out of reach at both its nodes
    /// ([`shadow::moon_cannot_shade`]) from anywhere within 2.2 osculating semi-major axes
    /// of the Earth's centre (no point of the orbit is beyond 2a), by a margin that covers
    /// how far the Sun and Moon close in on each other inside the segment.
    fn moon_out_of_reach(&self, r_gcrf_m: &Vector3<f64>, v_gcrf_m_s: &Vector3<f64>) -> bool {
        let gm = gravity::GM_EARTH_M3_S2;
        let Some(semi_major_axis_m) = crate::orbit::semi_major_axis_m(r_gcrf_m, v_gcrf_m_s, gm)
        else {
            return false;
        };
        let margin_rad = MOON_SHADE_MARGIN_RAD + SUN_MOON_CLOSING_RATE_RAD_S * self.slow_update_s;
        [self.slow.start(), self.slow.end()].iter().all(|n| {
            shadow::moon_cannot_shade(
                &n.sun_gcrf_m,
                &n.moon_gcrf_m,
                2.2 * semi_major_axis_m,
                margin_rad,
            )
        })
    }

    /// Whether control step `step_index` starts a slow segment.
    pub fn is_slow_node(&self, step_index: usize, control_period_s: f64) -> bool {
        let per_node = (self.slow_update_s / control_period_s).round() as usize;
        step_index % per_node.max(1) == 0
    }

    /// Everything the equations of motion need at `t_s` and `r_gcrf_m`.
    pub fn conditions(&self, t_s: f64, r_gcrf_m: &Vector3<f64>) -> Result<Conditions, EnvError> {
        let (n, moon_may_shade) = match &self.tables {
            None => (self.exact_node(t_s, r_gcrf_m)?, true),
            Some(_) => (self.slow.at(t_s), !self.slow.moon_clear),
        };
        Ok(Conditions {
            pole_gcrf: n.pole_gcrf,
            gravity_gcrf_m_s2: gravity::point_mass_j2_acceleration_gcrf(r_gcrf_m, &n.pole_gcrf)
                + n.gravity_beyond_j2_gcrf,
            sun_gcrf_m: n.sun_gcrf_m,
            moon_gcrf_m: n.moon_gcrf_m,
            density_kg_m3: n.density_kg_m3,
            b_gcrf_t: n.b_gcrf_t,
            moon_may_shade,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::orbit::state_from_elements;

    /// One RK4 step of `h` seconds of point mass + J2 (the pole along GCRF z): the orbit
    /// the tests fly the environment along.
    fn rk4_point_mass_j2_step(r: &mut Vector3<f64>, v: &mut Vector3<f64>, h: f64) {
        let acceleration =
            |r: &Vector3<f64>| gravity::point_mass_j2_acceleration_gcrf(r, &Vector3::z());
        let k1 = (*v, acceleration(r));
        let k2 = (
            *v + k1.1 * (h / 2.0),
            acceleration(&(*r + k1.0 * (h / 2.0))),
        );
        let k3 = (
            *v + k2.1 * (h / 2.0),
            acceleration(&(*r + k2.0 * (h / 2.0))),
        );
        let k4 = (*v + k3.1 * h, acceleration(&(*r + k3.0 * h)));
        *r += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        *v += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
    }

    /// The `fast` conditions against the `exact` ones at the same times and places along a
    /// J2 orbit of `paper-model-b` (its seven days, across six UTC midnights), at every
    /// control step: what the tables and the interpolation between slow nodes change.
    #[test]
    fn fast_conditions_follow_the_models_between_slow_nodes() {
        let mut s = Scenario::preset("paper-model-b").unwrap();
        s.duration_days = 7.0;
        let epoch = Epoch::from_utc_str(&s.epoch_utc).unwrap();
        let mut fast = EnvironmentModel::new(&s, epoch, None).unwrap();
        s.environment.fidelity = Fidelity::Exact;
        let exact = EnvironmentModel::new(&s, epoch, None).unwrap();
        let (mut r, mut v) = state_from_elements(&s.orbit, gravity::GM_EARTH_M3_S2);
        let h = s.control_period_s();
        let (mut density, mut field) = ((0.0, 0.0_f64), (0.0, 0.0_f64));
        let steps = (s.duration_days * 86_400.0 / h) as usize;
        for k in 0..steps {
            let t = k as f64 * h;
            if fast.is_slow_node(k, h) {
                fast.advance_slow(t, &r, &v).unwrap();
            }
            let (a, b) = (
                fast.conditions(t, &r).unwrap(),
                exact.conditions(t, &r).unwrap(),
            );
            let errors = (
                (a.density_kg_m3 / b.density_kg_m3 - 1.0).abs(),
                (a.b_gcrf_t - b.b_gcrf_t).norm() / b.b_gcrf_t.norm(),
            );
            density.0 += errors.0 * errors.0 / steps as f64;
            field.0 += errors.1 * errors.1 / steps as f64;
            // The first two segments are a line and a quadratic (fewer nodes before them).
            if t >= 2.0 * s.environment.slow_update_s {
                density.1 = density.1.max(errors.0);
                field.1 = field.1.max(errors.1);
            }
            rk4_point_mass_j2_step(&mut r, &mut v, h);
        }
        let (density_rms, field_rms) = (density.0.sqrt(), field.0.sqrt());
        // Now 1.1e-3 rms and 1.3e-2 worst (density), 5.4e-4 and 2.5e-3 (field); with the
        // quadratic through three nodes and density interpolated across midnight they
        // were 1.2e-3 and 2.5e-2, 1.6e-3 and 5.8e-3.
        assert!(
            density_rms < 1.3e-3 && density.1 < 2e-2,
            "density {density_rms:e} rms, {:e} worst",
            density.1
        );
        assert!(
            field_rms < 7e-4 && field.1 < 5e-3,
            "field {field_rms:e} rms, {:e} worst",
            field.1
        );
    }

    /// Across the solar eclipse of 2024-04-08, on the presets' orbit: wherever the fast
    /// path leaves the Moon out of a segment (at every control step and half-way to the
    /// next), the Moon hides none of the Sun; and the day has segments of both kinds and
    /// steps in the Moon's penumbra, so the check is not empty.
    #[test]
    fn the_moon_is_left_out_only_where_it_cannot_shade() {
        let mut s = Scenario::preset("paper-model-b").unwrap();
        s.epoch_utc = "2024-04-08T06:00:00Z".into();
        s.duration_days = 1.0;
        let epoch = Epoch::from_utc_str(&s.epoch_utc).unwrap();
        let mut env = EnvironmentModel::new(&s, epoch, None).unwrap();
        let (mut r, mut v) = state_from_elements(&s.orbit, gravity::GM_EARTH_M3_S2);
        let h = s.control_period_s();
        let (mut left_out, mut kept, mut shaded) = (0, 0, 0);
        for k in 0..(86_400.0 / h) as usize {
            let t = k as f64 * h;
            if env.is_slow_node(k, h) {
                env.advance_slow(t, &r, &v).unwrap();
            }
            for (dt, position) in [(0.0, r), (0.5 * h, r + v * (0.5 * h))] {
                let c = env.conditions(t + dt, &position).unwrap();
                let moon = shadow::visible_fraction(
                    &position,
                    &c.sun_gcrf_m,
                    &c.moon_gcrf_m,
                    shadow::MOON_RADIUS_M,
                );
                if c.moon_may_shade {
                    kept += 1;
                    shaded += usize::from(moon < 1.0);
                } else {
                    left_out += 1;
                    assert_eq!(moon, 1.0, "t = {} s", t + dt);
                }
            }
            rk4_point_mass_j2_step(&mut r, &mut v, h);
        }
        println!("left out {left_out}, kept {kept}, in the Moon's penumbra {shaded}");
        assert!(
            left_out > 1_000 && kept > 100 && shaded > 0,
            "{left_out} {kept} {shaded}"
        );
    }
}
