//! The tables of the `fast` path (docs/model.md, section 5.2), shared by the runs of a
//! study: precession-nutation, Sun and Moon, what a slow node's time alone decides,
//! density on the orbit's nominal circle and the magnetic field on a sphere.

use crate::scenario::{Scenario, SpaceWeatherSource};
use nalgebra::{Matrix3, Vector3};
use sail_env::frames::{catmull_rom_weights, PrecessionNutationTable};
use sail_env::{atmosphere, ephemeris, gravity, magnetic, EnvError, Epoch, Geodetic, SpaceWeather};
use std::f64::consts::{PI, TAU};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// Spacing of the times at which [`EnvironmentTables::prepare`] looks ahead, seconds.
const PREPARE_STEP_S: f64 = 60.0;

/// At most this many shared slow-node times (24 MB; 182 days at the default 120 s): a
/// finer step or a longer span computes them in each run instead.
const MAX_NODE_TIMES: usize = 1 << 17;
/// Sun and Moon node spacing, seconds.
const EPHEMERIS_STEP_S: f64 = 3_600.0;
/// Precession-nutation node spacing, seconds.
const PRECESSION_STEP_S: f64 = 86_400.0;
/// Density rows in time, seconds.
const DENSITY_ROW_S: f64 = 7_200.0;
/// Density rows per UTC day, midnight to midnight.
const ROWS_PER_DAY: usize = 13;
/// Density nodes around the nominal circle, in argument of latitude.
const LATITUDE_ARGUMENT_NODES: usize = 24;
/// Magnetic grid spacing in latitude and longitude, degrees.
const GRID_STEP_DEG: f64 = 7.5;
/// Days served by one magnetic grid (evaluated at the middle day's date).
const GRID_BLOCK_DAYS: f64 = 8.0;
/// The density and field tables serve positions within this distance of the nominal
/// circle (radially, and for density across the plane too), m.
pub const FIELD_TABLE_REACH_M: f64 = 50e3;
const DAY_S: f64 = 86_400.0;

/// Lagrange weights of the four nodes 0, 1, 2, 3 at `x` (cubic, error O(h⁴); most
/// accurate for x in [1, 2]).
fn lagrange_weights(x: f64) -> [f64; 4] {
    cubic_weights([x, x - 1.0, x - 2.0, x - 3.0])
}

/// The cubic Lagrange weights of four equally spaced nodes, given the distances
/// `[a, b, c, d]` from the point to each node in units of their spacing.
pub(super) fn cubic_weights([a, b, c, d]: [f64; 4]) -> [f64; 4] {
    [
        -b * c * d / 6.0,
        a * c * d / 2.0,
        -a * b * d / 2.0,
        a * b * c / 6.0,
    ]
}

/// Seconds from `epoch` back to the start of its UTC day (≤ 0).
pub(super) fn utc_day_start_s(epoch: &Epoch) -> f64 {
    (epoch.mjd_utc().floor() - epoch.mjd_utc()) * DAY_S
}

/// The UTC day of `t_s` seconds into a run, counted from the run's first day, whose
/// midnight is `day_start_s` (from [`utc_day_start_s`]): the day whose space weather
/// the density model uses.
pub(super) fn utc_day(day_start_s: f64, t_s: f64) -> f64 {
    ((t_s - day_start_s) / DAY_S).floor()
}

/// A table entry, built once by whichever thread claims it first: a run claims what it
/// needs and waits if another thread is building it; the preparing thread skips what is
/// claimed, so that the two threads build different entries.
struct Entry<T> {
    claimed: AtomicBool,
    value: OnceLock<T>,
}

impl<T> Entry<T> {
    fn new() -> Self {
        Self {
            claimed: AtomicBool::new(false),
            value: OnceLock::new(),
        }
    }

    /// The value, built here unless another thread is building it. A built value is
    /// read without writing anything, so the threads of a study share it untouched.
    fn get_or_build(&self, build: impl FnOnce() -> T) -> &T {
        if let Some(value) = self.value.get() {
            return value;
        }
        self.claimed.store(true, Ordering::Relaxed);
        self.value.get_or_init(build)
    }

    /// Builds the value unless some thread has claimed it.
    fn build_unclaimed(&self, build: impl FnOnce() -> T) {
        // Read first: an entry passed again is not written again (the run reads its line).
        if !self.claimed.load(Ordering::Relaxed) && !self.claimed.swap(true, Ordering::Relaxed) {
            self.value.get_or_init(build);
        }
    }
}

/// What a slow node needs that depends on its time alone, the same for every run of a
/// study: the GCRF → ITRF rotation, the Sun and Moon, and the nominal orbit's plane.
#[derive(Clone, Copy, Debug)]
pub(super) struct NodeTime {
    pub(super) gcrf_to_itrf: Matrix3<f64>,
    /// Geocentric Sun and Moon, GCRF, m.
    pub(super) sun_moon: (Vector3<f64>, Vector3<f64>),
    /// The nominal orbit's node and normal ([`DensityTable::plane`]).
    plane: (Vector3<f64>, Vector3<f64>),
}

/// What the density and field tables depend on besides the epoch.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct FieldKey {
    semi_major_axis_m: f64,
    inclination_deg: f64,
    raan_deg: f64,
    space_weather: SpaceWeatherSource,
    magnetic_field: bool,
}

impl FieldKey {
    pub(super) fn of(s: &Scenario) -> Self {
        Self {
            semi_major_axis_m: s.orbit.semi_major_axis_m,
            inclination_deg: s.orbit.inclination_deg,
            raan_deg: s.orbit.raan_deg,
            space_weather: s.environment.space_weather.clone(),
            magnetic_field: s.environment.magnetic_field,
        }
    }
}

/// The tables for one epoch, span and orbit. Runs of one study that start at the same
/// epoch share them; each precession and Sun/Moon node, density row and field point is
/// built when a run first needs it (or ahead of it, by [`EnvironmentTables::prepare`]).
pub struct EnvironmentTables {
    pub(super) epoch: Epoch,
    span_s: f64,
    pub(super) key: FieldKey,
    pub(super) precession: PrecessionNutationTable,
    /// (Sun, Moon) from −1 h, hourly, each computed on first use (a week's 195 nodes
    /// took a millisecond before a run could start).
    ephemeris: Vec<Entry<(Vector3<f64>, Vector3<f64>)>>,
    /// [`NodeTime`]s of the slow nodes `k · slow_step_s`, each computed on first use.
    slow_step_s: f64,
    node_times: Vec<Entry<NodeTime>>,
    pub(super) density: DensityTable,
    pub(super) magnetic: Option<MagneticGrids>,
}

impl std::fmt::Debug for EnvironmentTables {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EnvironmentTables")
            .field("epoch", &self.epoch)
            .field("span_s", &self.span_s)
            .finish_non_exhaustive()
    }
}

impl EnvironmentTables {
    /// Tables for runs of `scenario`'s epoch, orbit and environment over `span_s` seconds.
    pub fn new(scenario: &Scenario, span_s: f64) -> Self {
        let epoch = Epoch::from_utc_str(&scenario.epoch_utc).expect("a validated scenario");
        let count = (span_s / EPHEMERIS_STEP_S).ceil() as usize + 3;
        let key = FieldKey::of(scenario);
        let slow_step_s = scenario.environment.slow_update_s;
        let node_times = ((span_s / slow_step_s).ceil() as usize).saturating_add(2);
        let node_times = if node_times <= MAX_NODE_TIMES {
            node_times
        } else {
            0
        };
        Self {
            epoch,
            span_s,
            precession: PrecessionNutationTable::new(epoch, span_s, PRECESSION_STEP_S),
            ephemeris: (0..count).map(|_| Entry::new()).collect(),
            slow_step_s,
            node_times: (0..node_times).map(|_| Entry::new()).collect(),
            density: DensityTable::new(scenario, epoch, span_s),
            magnetic: key
                .magnetic_field
                .then(|| MagneticGrids::new(epoch, scenario.orbit.semi_major_axis_m, span_s)),
            key,
        }
    }

    /// Tables for one run of `scenario`.
    pub fn for_run(scenario: &Scenario) -> Self {
        Self::new(scenario, scenario.environment_span_s())
    }

    /// Whether these tables serve a run of `scenario` over `span_s` seconds.
    pub fn covers(&self, scenario: &Scenario, span_s: f64) -> bool {
        let epoch = Epoch::from_utc_str(&scenario.epoch_utc).ok();
        epoch == Some(self.epoch) && span_s <= self.span_s && self.key == FieldKey::of(scenario)
    }

    /// Builds the Sun and Moon nodes, density rows and field grid points that a run on the
    /// nominal orbit looks up, in the order it looks them up (every minute of its span),
    /// until done or `stop` is set: what a second thread does while a single run goes.
    /// Entries a run has claimed are left to it, so each is built once; the entries of one
    /// time are taken in the order opposite to the run's, so that from the first node on
    /// the two threads build different ones.
    pub fn prepare(&self, stop: &AtomicBool) {
        let steps = (self.span_s / PREPARE_STEP_S).ceil() as usize;
        for k in 0..=steps {
            let t_s = k as f64 * PREPARE_STEP_S;
            let (first, _) = self.ephemeris_nodes_around(t_s);
            for node in (first..first + 4).rev() {
                self.ephemeris[node].build_unclaimed(|| self.ephemeris_node(node));
            }
            // The next slow node, and any others within a prepare step after it.
            let next_node = (t_s / self.slow_step_s).ceil() as usize;
            let ahead = next_node..=next_node + (PREPARE_STEP_S / self.slow_step_s) as usize;
            for index in ahead.rev().filter(|&i| i < self.node_times.len()) {
                let at_s = index as f64 * self.slow_step_s;
                self.node_times[index].build_unclaimed(|| self.computed_node_time(at_s));
            }
            let plane = self.density.plane(t_s);
            let u = self.density.nominal_latitude_argument(t_s);
            let r_gcrf_m = self.density.on_circle(&plane, u);
            let rows = self.density.rows_around(t_s, &r_gcrf_m, &plane.1);
            for index in rows.into_iter().flat_map(|(rows, _)| rows).rev() {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                self.density.build_unclaimed(index, &self.precession);
            }
            let Some(grids) = &self.magnetic else {
                continue;
            };
            let r_itrf_m = self.precession.gcrf_to_itrf_at(t_s) * r_gcrf_m;
            for (index, _) in grids.stencil(t_s, &r_itrf_m).into_iter().flatten().rev() {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                grids.build_unclaimed(index);
            }
        }
    }

    /// The first of the four Sun and Moon nodes around `t_s` and their weights.
    fn ephemeris_nodes_around(&self, t_s: f64) -> (usize, [f64; 4]) {
        let n = self.ephemeris.len();
        let position = (t_s / EPHEMERIS_STEP_S + 1.0).clamp(1.0, (n - 2) as f64);
        let k = (position.floor() as usize).min(n - 3);
        (k - 1, catmull_rom_weights(position - k as f64))
    }

    /// Sun and Moon node `k` (at (k − 1) hours), GCRF, m.
    fn ephemeris_node(&self, k: usize) -> (Vector3<f64>, Vector3<f64>) {
        let e = self.epoch.plus_seconds((k as f64 - 1.0) * EPHEMERIS_STEP_S);
        (
            ephemeris::sun_position_gcrf(&e),
            ephemeris::moon_position_gcrf(&e),
        )
    }

    /// Geocentric Sun and Moon at `t_s`, GCRF, m (cubic between hourly nodes).
    fn sun_moon(&self, t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (first, w) = self.ephemeris_nodes_around(t_s);
        let p: [_; 4] = std::array::from_fn(|i| {
            *self.ephemeris[first + i].get_or_build(|| self.ephemeris_node(first + i))
        });
        let sun = p[0].0 * w[0] + p[1].0 * w[1] + p[2].0 * w[2] + p[3].0 * w[3];
        let moon = p[0].1 * w[0] + p[1].1 * w[1] + p[2].1 * w[2] + p[3].1 * w[3];
        (sun, moon)
    }

    /// The [`NodeTime`] of `t_s`: shared if `t_s` is a slow node of the tables' step
    /// (`k · slow_step_s` exactly), else computed.
    pub(super) fn node_time(&self, t_s: f64) -> NodeTime {
        let index = (t_s / self.slow_step_s).round();
        if index >= 0.0
            && index * self.slow_step_s == t_s
            && (index as usize) < self.node_times.len()
        {
            *self.node_times[index as usize].get_or_build(|| self.computed_node_time(t_s))
        } else {
            self.computed_node_time(t_s)
        }
    }

    fn computed_node_time(&self, t_s: f64) -> NodeTime {
        NodeTime {
            gcrf_to_itrf: self.precession.gcrf_to_itrf_at(t_s),
            sun_moon: self.sun_moon(t_s),
            plane: self.density.plane(t_s),
        }
    }

    /// Density, kg/m³, and magnetic field, GCRF, T, at `t_s` and `r_gcrf_m`, or `None`
    /// where the position is beyond the tables' reach (the caller evaluates directly).
    pub(super) fn density_and_field(
        &self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        time: &NodeTime,
    ) -> Option<Result<(f64, Vector3<f64>), EnvError>> {
        let gcrf_to_itrf = &time.gcrf_to_itrf;
        let density = match self
            .density
            .lookup(t_s, r_gcrf_m, &time.plane, &self.precession)?
        {
            Ok(density) => density,
            Err(e) => return Some(Err(e)),
        };
        let Some(grids) = &self.magnetic else {
            return Some(Ok((density, Vector3::zeros())));
        };
        match grids.lookup(t_s, &(gcrf_to_itrf * r_gcrf_m))? {
            Ok(b_itrf) => Some(Ok((density, gcrf_to_itrf.transpose() * b_itrf))),
            Err(e) => Some(Err(e)),
        }
    }
}

/// One density row: ln ρ and d(ln ρ)/dh (1/m) around the nominal circle, each as the 24
/// coefficients of its trigonometric interpolant in the argument of latitude u, in
/// [`fourier_basis`] order.
type DensityRow = [[f64; LATITUDE_ARGUMENT_NODES]; 2];

/// Density on the orbit's nominal circle (radius a, the inclination, the node precessing
/// at the J2 rate): for each UTC day, rows every 2 h from midnight to midnight with that
/// day's space weather (so the density jumps at midnight as the model's does), 24 nodes
/// around the circle, interpolated by a cubic in time within the day and
/// trigonometrically in u, corrected for the run's radial offset with the tabulated
/// altitude gradient.
pub(super) struct DensityTable {
    epoch: Epoch,
    radius_m: f64,
    space_weather: SpaceWeatherSource,
    /// Seconds from the epoch back to the start of its UTC day (≤ 0).
    day_start_s: f64,
    /// (sin i, cos i) of the nominal inclination.
    sin_cos_inclination: (f64, f64),
    raan0_rad: f64,
    raan_rate_rad_s: f64,
    /// The nominal argument of latitude at the epoch, rad, and its secular rate (two-body
    /// and J2), rad/s: where [`EnvironmentTables::prepare`] expects the run.
    latitude_argument0_rad: f64,
    latitude_argument_rate_rad_s: f64,
    /// Day d's row k at `d * ROWS_PER_DAY + k`, each built on first use.
    rows: Vec<Entry<Result<DensityRow, EnvError>>>,
}

impl DensityTable {
    fn new(s: &Scenario, epoch: Epoch, span_s: f64) -> Self {
        let a = s.orbit.semi_major_axis_m;
        let i = s.orbit.inclination_deg.to_radians();
        let n = (gravity::GM_EARTH_M3_S2 / (a * a * a)).sqrt();
        // The node's secular J2 drift, −(3/2) n J2 (R/a)² cos i.
        let j2 = -(5.0_f64).sqrt() * gravity::EGM2008_C20;
        let ratio = gravity::EGM2008_RADIUS_M / a;
        let day_start_s = utc_day_start_s(&epoch);
        let days = ((span_s - day_start_s) / DAY_S).floor() as usize + 1;
        let (sin_i, cos_i) = i.sin_cos();
        Self {
            epoch,
            radius_m: a,
            space_weather: s.environment.space_weather.clone(),
            day_start_s,
            sin_cos_inclination: (sin_i, cos_i),
            raan0_rad: s.orbit.raan_deg.to_radians(),
            raan_rate_rad_s: -1.5 * n * j2 * ratio * ratio * cos_i,
            latitude_argument0_rad: (s.orbit.arg_periapsis_deg + s.orbit.true_anomaly_deg)
                .to_radians(),
            // ω̇ + Ṁ of a circular orbit: n [1 + (3/4) J2 (R/a)² (8 cos² i − 2)].
            latitude_argument_rate_rad_s: n
                * (1.0 + 0.75 * j2 * ratio * ratio * (8.0 * cos_i * cos_i - 2.0)),
            rows: (0..days * ROWS_PER_DAY).map(|_| Entry::new()).collect(),
        }
    }

    /// The nominal orbit's node vector and plane normal at `t_s`, GCRF.
    fn plane(&self, t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (sin_o, cos_o) = (self.raan0_rad + self.raan_rate_rad_s * t_s).sin_cos();
        let (sin_i, cos_i) = self.sin_cos_inclination;
        (
            Vector3::new(cos_o, sin_o, 0.0),
            Vector3::new(sin_i * sin_o, -sin_i * cos_o, cos_i),
        )
    }

    /// The point at argument of latitude `u` (rad) on the nominal circle of node and
    /// normal `plane` ([`DensityTable::plane`]), GCRF, m.
    fn on_circle(&self, (node, normal): &(Vector3<f64>, Vector3<f64>), u: f64) -> Vector3<f64> {
        let (sin_u, cos_u) = u.sin_cos();
        (node * cos_u + normal.cross(node) * sin_u) * self.radius_m
    }

    /// Where the nominal orbit puts the spacecraft at `t_s`: its argument of latitude, rad.
    fn nominal_latitude_argument(&self, t_s: f64) -> f64 {
        self.latitude_argument0_rad + self.latitude_argument_rate_rad_s * t_s
    }

    /// Row `index` (day `index / 13`, 2-hour step `index % 13` of it), built on first use:
    /// the model at the 24 nodes with that day's space weather, as trigonometric
    /// coefficients.
    fn row(
        &self,
        index: usize,
        precession: &PrecessionNutationTable,
    ) -> &Result<DensityRow, EnvError> {
        self.rows[index].get_or_build(|| self.built_row(index, precession))
    }

    /// Builds row `index` unless a thread has claimed it.
    fn build_unclaimed(&self, index: usize, precession: &PrecessionNutationTable) {
        self.rows[index].build_unclaimed(|| self.built_row(index, precession));
    }

    fn built_row(
        &self,
        index: usize,
        precession: &PrecessionNutationTable,
    ) -> Result<DensityRow, EnvError> {
        let day_t0 = self.day_start_s + (index / ROWS_PER_DAY) as f64 * DAY_S;
        let space_weather = match &self.space_weather {
            SpaceWeatherSource::Fixed { f107, f107a, ap } => SpaceWeather::new(*f107, *f107a, *ap)?,
            SpaceWeatherSource::Historical(_) => {
                SpaceWeather::historical(&self.epoch.plus_seconds(day_t0 + 0.5 * DAY_S))?
            }
        };
        let t_s = day_t0 + (index % ROWS_PER_DAY) as f64 * DENSITY_ROW_S;
        Ok(self.sampled_row(t_s, &space_weather, precession))
    }

    fn sampled_row(
        &self,
        t_s: f64,
        space_weather: &SpaceWeather,
        precession: &PrecessionNutationTable,
    ) -> DensityRow {
        let epoch = self.epoch.plus_seconds(t_s);
        let plane = self.plane(t_s);
        let m = precession.gcrf_to_itrf_at(t_s);
        let mut log_density = [0.0; LATITUDE_ARGUMENT_NODES];
        let mut log_gradient = [0.0; LATITUDE_ARGUMENT_NODES];
        for (j, (ln_rho, gradient)) in log_density.iter_mut().zip(&mut log_gradient).enumerate() {
            let r = self.on_circle(&plane, TAU * j as f64 / LATITUDE_ARGUMENT_NODES as f64);
            let position = Geodetic::from_itrf(&(m * r));
            let (rho, d_ln_rho) =
                atmosphere::density_and_log_gradient(&epoch, &position, space_weather);
            (*ln_rho, *gradient) = (rho.ln(), d_ln_rho);
        }
        [log_density, log_gradient].map(|s| fourier_coefficients(&s))
    }

    /// The four rows that serve `t_s` and `r_gcrf_m` (those of its UTC day around the
    /// time, the middle interval where there is one) and the time in row steps from the
    /// first, or `None` beyond the table's reach; `normal` is the plane's at `t_s`
    /// ([`DensityTable::plane`]).
    fn rows_around(
        &self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        normal: &Vector3<f64>,
    ) -> Option<([usize; 4], f64)> {
        let dh = r_gcrf_m.norm() - self.radius_m;
        if r_gcrf_m.dot(normal).abs() > FIELD_TABLE_REACH_M || dh.abs() > FIELD_TABLE_REACH_M {
            return None;
        }
        let since_day = t_s - self.day_start_s;
        let d = utc_day(self.day_start_s, t_s).max(0.0) as usize;
        if (d + 1) * ROWS_PER_DAY > self.rows.len() {
            return None;
        }
        let x = (since_day - d as f64 * DAY_S) / DENSITY_ROW_S;
        let first = (x.floor() - 1.0).clamp(0.0, (ROWS_PER_DAY - 4) as f64);
        let rows = std::array::from_fn(|i| d * ROWS_PER_DAY + first as usize + i);
        Some((rows, x - first))
    }

    /// Density at `t_s` and `r_gcrf_m`, kg/m³, or `None` beyond the table's reach;
    /// `(node, normal)` is the plane at `t_s` ([`DensityTable::plane`]).
    fn lookup(
        &self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        (node, normal): &(Vector3<f64>, Vector3<f64>),
        precession: &PrecessionNutationTable,
    ) -> Option<Result<f64, EnvError>> {
        let (rows, x) = self.rows_around(t_s, r_gcrf_m, normal)?;
        let dh = r_gcrf_m.norm() - self.radius_m;
        let basis = fourier_basis(r_gcrf_m.dot(&normal.cross(node)).atan2(r_gcrf_m.dot(node)));
        let (mut ln_rho, mut gradient) = (0.0, 0.0);
        for (row, w) in rows.into_iter().zip(lagrange_weights(x)) {
            let [ln_rho_row, gradient_row] = match self.row(row, precession) {
                Ok(row) => row,
                Err(e) => return Some(Err(e.clone())),
            };
            ln_rho += w * dot(ln_rho_row, &basis);
            gradient += w * dot(gradient_row, &basis);
        }
        // The run's altitude differs from the node's by its radial offset (the geodetic
        // heights of two points on one radius differ by their distance).
        Some(Ok((ln_rho + gradient * dh).exp()))
    }
}

fn dot(a: &[f64; LATITUDE_ARGUMENT_NODES], b: &[f64; LATITUDE_ARGUMENT_NODES]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `[1, cos u … cos 12u, sin u … sin 11u]`, by the angle-addition recurrence.
fn fourier_basis(u: f64) -> [f64; LATITUDE_ARGUMENT_NODES] {
    const HALF: usize = LATITUDE_ARGUMENT_NODES / 2;
    let mut basis = [0.0; LATITUDE_ARGUMENT_NODES];
    let (sin_u, cos_u) = u.sin_cos();
    let (mut c, mut s) = (1.0, 0.0);
    basis[0] = 1.0;
    for k in 1..=HALF {
        (c, s) = (c * cos_u - s * sin_u, s * cos_u + c * sin_u);
        basis[k] = c;
        if k < HALF {
            basis[HALF + k] = s;
        }
    }
    basis
}

/// The coefficients, in [`fourier_basis`] order, of the trigonometric interpolant of
/// samples at u_j = 2πj/24 (a discrete Fourier transform).
fn fourier_coefficients(
    samples: &[f64; LATITUDE_ARGUMENT_NODES],
) -> [f64; LATITUDE_ARGUMENT_NODES] {
    const N: usize = LATITUDE_ARGUMENT_NODES;
    let mut coefficients = [0.0; N];
    for (j, f) in samples.iter().enumerate() {
        let basis = fourier_basis(TAU * j as f64 / N as f64);
        for (c, b) in coefficients.iter_mut().zip(basis) {
            *c += f * b;
        }
    }
    // The mean and the Nyquist cosine carry 1/N, the other harmonics 2/N.
    for (i, c) in coefficients.iter_mut().enumerate() {
        *c *= if i == 0 || i == N / 2 { 1.0 } else { 2.0 } / N as f64;
    }
    coefficients
}

/// Magnetic-field grids: B in ITRF on the sphere of the nominal radius, every 7.5° in
/// geocentric latitude and longitude, one grid per 8 days at its middle day's date (the
/// field on date changes by about 1e-5 a day), interpolated bicubically in latitude and
/// longitude and scaled by r⁻³ for the run's radius.
pub(super) struct MagneticGrids {
    epoch: Epoch,
    radius_m: f64,
    /// Grid b's point (row i, column j) at `(b * GRID_LATITUDES + i) * GRID_LONGITUDES + j`,
    /// ITRF, T, each evaluated on first use (the rare error boxed, so that the entries
    /// of a run's grid are 48 bytes, not 96: a one-hour process touches 14 fewer pages).
    points: Vec<Entry<Result<Vector3<f64>, Box<EnvError>>>>,
}

const GRID_LATITUDES: usize = (180.0 / GRID_STEP_DEG) as usize + 1;
const GRID_LONGITUDES: usize = (360.0 / GRID_STEP_DEG) as usize;

impl MagneticGrids {
    fn new(epoch: Epoch, radius_m: f64, span_s: f64) -> Self {
        let grids = (span_s / (GRID_BLOCK_DAYS * DAY_S)).floor() as usize + 1;
        Self {
            epoch,
            radius_m,
            points: (0..grids * GRID_LATITUDES * GRID_LONGITUDES)
                .map(|_| Entry::new())
                .collect(),
        }
    }

    /// The point of grid row `i` (from the south pole), column `j`, ITRF, m.
    fn node(&self, i: usize, j: usize) -> Vector3<f64> {
        let step = GRID_STEP_DEG.to_radians();
        let (sin_lat, cos_lat) = (-PI / 2.0 + i as f64 * step).sin_cos();
        let (sin_lon, cos_lon) = (j as f64 * step).sin_cos();
        Vector3::new(cos_lat * cos_lon, cos_lat * sin_lon, sin_lat) * self.radius_m
    }

    /// Point `index` of the grids (see [`MagneticGrids::points`]), evaluated on first use.
    fn point(&self, index: usize) -> &Result<Vector3<f64>, Box<EnvError>> {
        self.points[index].get_or_build(|| self.evaluated_point(index))
    }

    /// Evaluates point `index` unless a thread has claimed it.
    fn build_unclaimed(&self, index: usize) {
        self.points[index].build_unclaimed(|| self.evaluated_point(index));
    }

    fn evaluated_point(&self, index: usize) -> Result<Vector3<f64>, Box<EnvError>> {
        let per_grid = GRID_LATITUDES * GRID_LONGITUDES;
        let grid = index / per_grid;
        let (i, j) = (
            (index % per_grid) / GRID_LONGITUDES,
            index % GRID_LONGITUDES,
        );
        let date = self
            .epoch
            .plus_seconds((grid as f64 + 0.5) * GRID_BLOCK_DAYS * DAY_S);
        let position = Geodetic::from_itrf(&self.node(i, j));
        let b_ned = magnetic::field_ned_t_on_date(&date, &position).map_err(Box::new)?;
        Ok(position.ned_to_itrf() * b_ned)
    }

    /// The index of grid `grid`'s point at row `i` and column `j`, either of which may run
    /// past the grid: past a pole the row folds back and the longitude turns by 180°.
    fn index(grid: usize, i: isize, j: isize) -> usize {
        let last = GRID_LATITUDES as isize - 1;
        let (i, j) = if i < 0 {
            (-i, j + GRID_LONGITUDES as isize / 2)
        } else if i > last {
            (2 * last - i, j + GRID_LONGITUDES as isize / 2)
        } else {
            (i, j)
        };
        (grid * GRID_LATITUDES + i as usize) * GRID_LONGITUDES
            + j.rem_euclid(GRID_LONGITUDES as isize) as usize
    }

    /// The 16 points of the bicubic at `t_s` and `r_itrf_m` and their weights, or `None`
    /// beyond the radial reach.
    fn stencil(&self, t_s: f64, r_itrf_m: &Vector3<f64>) -> Option<[(usize, f64); 16]> {
        let radius = r_itrf_m.norm();
        if (radius - self.radius_m).abs() > FIELD_TABLE_REACH_M {
            return None;
        }
        let grids = self.points.len() / (GRID_LATITUDES * GRID_LONGITUDES);
        let grid = ((t_s / (GRID_BLOCK_DAYS * DAY_S)).floor().max(0.0) as usize).min(grids - 1);
        let step = GRID_STEP_DEG.to_radians();
        let x = ((r_itrf_m.z / radius).asin() + PI / 2.0) / step;
        let y = r_itrf_m.y.atan2(r_itrf_m.x).rem_euclid(TAU) / step;
        let (i0, j0) = (x.floor(), y.floor());
        let (wi, wj) = (
            lagrange_weights(x - i0 + 1.0),
            lagrange_weights(y - j0 + 1.0),
        );
        Some(std::array::from_fn(|k| {
            let (di, dj) = (k / 4, k % 4);
            let (i, j) = (i0 as isize + di as isize - 1, j0 as isize + dj as isize - 1);
            (Self::index(grid, i, j), wi[di] * wj[dj])
        }))
    }

    /// B at `t_s` and `r_itrf_m`, ITRF, T, or `None` beyond the radial reach.
    fn lookup(&self, t_s: f64, r_itrf_m: &Vector3<f64>) -> Option<Result<Vector3<f64>, EnvError>> {
        let mut b_itrf = Vector3::zeros();
        for (index, weight) in self.stencil(t_s, r_itrf_m)? {
            match self.point(index) {
                Ok(b) => b_itrf += b * weight,
                Err(e) => return Some(Err((**e).clone())),
            }
        }
        // The dipole's r⁻³.
        Some(Ok(b_itrf * (self.radius_m / r_itrf_m.norm()).powi(3)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tables against the models they tabulate, along two days of the paper's orbit
    /// with its radial and cross-track offsets of a few km.
    #[test]
    fn tables_match_the_models_along_the_orbit() {
        let s = Scenario::preset("paper-model-b").unwrap();
        let tables = EnvironmentTables::new(&s, 2.0 * DAY_S);
        let sw = SpaceWeather::historical(&tables.epoch).unwrap();
        let (mut density_sq, mut field_sq, mut worst) = (0.0, 0.0, (0.0_f64, 0.0_f64));
        let samples = 500;
        for q in 0..samples {
            let t = q as f64 * 337.0;
            let (node, normal) = tables.density.plane(t);
            let u = q as f64 * 0.731;
            let offset = 4e3 * (q as f64 * 0.37).sin();
            let r = (node * u.cos() + normal.cross(&node) * u.sin())
                * (s.orbit.semi_major_axis_m + offset)
                + normal * offset;
            let time = tables.node_time(t);
            let m = time.gcrf_to_itrf;
            let (density, b) = tables.density_and_field(t, &r, &time).unwrap().unwrap();
            let epoch = tables.epoch.plus_seconds(t);
            let position = Geodetic::from_itrf(&(m * r));
            let sw = SpaceWeather::historical(&epoch).unwrap_or(sw);
            let density_model = atmosphere::density_kg_m3(&epoch, &position, &sw);
            let b_model = m.transpose()
                * (position.ned_to_itrf()
                    * magnetic::field_ned_t_on_date(&epoch, &position).unwrap());
            let (e_density, e_field) = (
                density / density_model - 1.0,
                (b - b_model).norm() / b_model.norm(),
            );
            density_sq += e_density * e_density;
            field_sq += e_field * e_field;
            worst = (worst.0.max(e_density.abs()), worst.1.max(e_field.abs()));
        }
        let rms = (
            (density_sq / samples as f64).sqrt(),
            (field_sq / samples as f64).sqrt(),
        );
        assert!(
            rms.0 < 2e-3 && worst.0 < 1e-2,
            "density rms {:e} worst {:e}",
            rms.0,
            worst.0
        );
        assert!(
            rms.1 < 1e-3 && worst.1 < 5e-3,
            "field rms {:e} worst {:e}",
            rms.1,
            worst.1
        );
    }

    #[test]
    fn trigonometric_interpolation_reproduces_a_band_limited_function() {
        let f = |u: f64| 0.3 + (2.0 * u).cos() - 0.5 * (5.0 * u).sin() + 0.1 * (12.0 * u).cos();
        let samples: [f64; LATITUDE_ARGUMENT_NODES] =
            std::array::from_fn(|j| f(TAU * j as f64 / LATITUDE_ARGUMENT_NODES as f64));
        let c = fourier_coefficients(&samples);
        for u in [0.1, 1.0, 2.5, 4.0, 6.0] {
            assert!((dot(&c, &fourier_basis(u)) - f(u)).abs() < 1e-12);
        }
        // Cubic Lagrange weights reproduce a cubic.
        let cubic = |x: f64| 1.0 - 2.0 * x + 0.5 * x * x * x;
        let w = lagrange_weights(1.3);
        let value: f64 = (0..4).map(|i| w[i] * cubic(i as f64)).sum();
        assert!((value - cubic(1.3)).abs() < 1e-12);
    }
}
