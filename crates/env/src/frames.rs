//! Reference frames: GCRF ↔ ITRF by IAU 2006/2000A without Earth-orientation data, and
//! WGS-84 geodetic coordinates.
//!
//! The rotation follows IERS Conventions 2010, Eq. 5.1, `[GCRS] = Q(t) R(t) W(t) [ITRS]`,
//! with the polar-motion matrix `W = I` and UT1 = UTC (no EOP, docs/model.md, convention 15):
//! `Q` is the IAU 2006/2000A precession-nutation matrix in the CIO-based form (the series
//! of [`crate::cip`], without the dX/dY corrections) and `R = R3(−ERA)`.

use crate::time::Epoch;
use crate::EnvError;
use nalgebra::{Matrix3, Vector3};
use satkit::Quaternion;
use std::f64::consts::{PI, TAU};
use std::sync::OnceLock;

/// WGS-84 semi-major axis, metres.
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// WGS-84 first eccentricity squared.
pub const WGS84_E2: f64 = WGS84_F * (2.0 - WGS84_F);
/// Earth's sidereal rotation rate (IERS), rad/s.
pub const EARTH_ROTATION_RATE_RAD_S: f64 = 7.292_115_146_706_979e-5;

/// A WGS-84 geodetic position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geodetic {
    /// Geodetic latitude, radians, in [−π/2, π/2].
    pub latitude_rad: f64,
    /// Longitude, radians east, in (−π, π].
    pub longitude_rad: f64,
    /// Height above the ellipsoid, metres.
    pub altitude_m: f64,
}

impl Geodetic {
    /// A geodetic position from degrees and metres.
    pub fn from_degrees(latitude_deg: f64, longitude_deg: f64, altitude_m: f64) -> Self {
        Self {
            latitude_rad: latitude_deg.to_radians(),
            longitude_rad: wrap_pi(longitude_deg.to_radians()),
            altitude_m,
        }
    }

    /// Latitude in degrees.
    pub fn latitude_deg(&self) -> f64 {
        self.latitude_rad.to_degrees()
    }

    /// Longitude in degrees, in (−180, 180].
    pub fn longitude_deg(&self) -> f64 {
        self.longitude_rad.to_degrees()
    }

    /// The Earth-fixed (ITRF) Cartesian position, metres.
    pub fn to_itrf(&self) -> Vector3<f64> {
        let (sin_lat, cos_lat) = self.latitude_rad.sin_cos();
        let (sin_lon, cos_lon) = self.longitude_rad.sin_cos();
        let prime_vertical_m = WGS84_A_M / (1.0 - WGS84_E2 * sin_lat * sin_lat).sqrt();
        let horizontal_m = (prime_vertical_m + self.altitude_m) * cos_lat;
        Vector3::new(
            horizontal_m * cos_lon,
            horizontal_m * sin_lon,
            (prime_vertical_m * (1.0 - WGS84_E2) + self.altitude_m) * sin_lat,
        )
    }

    /// The geodetic position of an Earth-fixed (ITRF) point.
    ///
    /// Bowring's iteration on the parametric latitude; converges to well below a
    /// millimetre in three steps anywhere outside the Earth's core.
    pub fn from_itrf(r_itrf_m: &Vector3<f64>) -> Self {
        let (x, y, z) = (r_itrf_m.x, r_itrf_m.y, r_itrf_m.z);
        let horizontal_m = x.hypot(y);
        let longitude_rad = if horizontal_m == 0.0 { 0.0 } else { y.atan2(x) };
        let b = WGS84_A_M * (1.0 - WGS84_F);
        let ep2 = WGS84_E2 / (1.0 - WGS84_E2);
        let mut latitude_rad = z.atan2(horizontal_m * (1.0 - WGS84_E2));
        for _ in 0..6 {
            let beta = ((1.0 - WGS84_F) * latitude_rad.tan()).atan();
            let (sin_b, cos_b) = beta.sin_cos();
            let next = (z + ep2 * b * sin_b.powi(3))
                .atan2(horizontal_m - WGS84_E2 * WGS84_A_M * cos_b.powi(3));
            let converged = (next - latitude_rad).abs() < 1e-15;
            latitude_rad = next;
            if converged {
                break;
            }
        }
        let (sin_lat, cos_lat) = latitude_rad.sin_cos();
        let prime_vertical_m = WGS84_A_M / (1.0 - WGS84_E2 * sin_lat * sin_lat).sqrt();
        // Of the two expressions for the height, take the better-conditioned one.
        let altitude_m = if cos_lat.abs() > 0.7 {
            horizontal_m / cos_lat - prime_vertical_m
        } else {
            z / sin_lat - prime_vertical_m * (1.0 - WGS84_E2)
        };
        Self {
            latitude_rad,
            longitude_rad,
            altitude_m,
        }
    }

    /// The rotation from the local North-East-Down frame to ITRF (the columns are the
    /// N, E, D unit vectors in ITRF): the `C_NED→ECEF` of the paper's Eq. 16.
    pub fn ned_to_itrf(&self) -> Matrix3<f64> {
        let (sin_lat, cos_lat) = self.latitude_rad.sin_cos();
        let (sin_lon, cos_lon) = self.longitude_rad.sin_cos();
        Matrix3::new(
            -sin_lat * cos_lon,
            -sin_lon,
            -cos_lat * cos_lon,
            -sin_lat * sin_lon,
            cos_lon,
            -cos_lat * sin_lon,
            cos_lat,
            0.0,
            -sin_lat,
        )
    }
}

/// Wraps an angle into (−π, π].
pub fn wrap_pi(angle_rad: f64) -> f64 {
    let wrapped = (angle_rad + PI).rem_euclid(TAU) - PI;
    if wrapped == -PI {
        PI
    } else {
        wrapped
    }
}

/// The rate of the Earth Rotation Angle, rad per UT1 day (IERS Conventions 2010, Eq. 5.15).
const ERA_RATE_RAD_PER_DAY: f64 = TAU * 1.002_737_811_911_354_5;

/// The Earth Rotation Angle (IERS Conventions 2010, Eq. 5.15), radians in [0, 2π),
/// from a UT1 Modified Julian Date.
pub fn earth_rotation_angle_rad(mjd_ut1: f64) -> f64 {
    let days_since_j2000 = mjd_ut1 - 51_544.5;
    // The day fraction is taken from the MJD so the large integer part does not eat the
    // precision: JD = MJD + 2400000.5, so frac(JD) = frac(MJD) + 0.5.
    let fraction = mjd_ut1.rem_euclid(1.0) + 0.5;
    TAU * (0.779_057_273_264_0 + fraction + 0.002_737_811_911_354_48 * days_since_j2000)
        .rem_euclid(1.0)
}

/// The IAU 2006/2000A precession-nutation matrix `Q(t)`, which takes CIRS vectors to
/// GCRS, without celestial-pole offsets (no EOP). This is the expensive part of the
/// rotation (the full nutation series, ~90 µs); it changes by less than 1e-9 rad a
/// minute, so callers that need it often tabulate it (see [`PrecessionNutationTable`]).
pub fn cirs_to_gcrf(epoch: &Epoch) -> Matrix3<f64> {
    cirs_to_gcrf_from(crate::cip::embedded(), epoch)
}

/// [`cirs_to_gcrf`] from the given series of X, Y and s.
fn cirs_to_gcrf_from(series: &crate::cip::XysSeries, epoch: &Epoch) -> Matrix3<f64> {
    let (x, y, s) = crate::cip::x_y_s(series, epoch.julian_centuries_tt());
    // IERS Conventions 2010, Eqs. 5.6–5.7 and 5.10: Q = R3(−E) R2(−d) R3(E) R3(s), with
    // E and d the CIP's spherical angles (satkit's quaternion form, as its qcirs2gcrs).
    let e = f64::atan2(y, x);
    let d = f64::asin(f64::sqrt(x.mul_add(x, y * y)));
    let q = Quaternion::rotz(e) * Quaternion::roty(d) * Quaternion::rotz(-(e + s));
    let m = q.to_rotation_matrix();
    Matrix3::from_fn(|row, col| m[(row, col)])
}

/// `R3(ERA)`: the rotation from CIRS to TIRS (= ITRF without polar motion).
pub fn cirs_to_itrf(epoch: &Epoch) -> Matrix3<f64> {
    r3(earth_rotation_angle_rad(epoch.mjd_ut1()))
}

/// The frame rotation R3(θ) about z.
fn r3(angle_rad: f64) -> Matrix3<f64> {
    let (sin_a, cos_a) = angle_rad.sin_cos();
    Matrix3::new(cos_a, sin_a, 0.0, -sin_a, cos_a, 0.0, 0.0, 0.0, 1.0)
}

/// The rotation from GCRF to ITRF, IAU 2006/2000A without EOP: `r_itrf = M · r_gcrf`.
pub fn gcrf_to_itrf(epoch: &Epoch) -> Matrix3<f64> {
    cirs_to_itrf(epoch) * cirs_to_gcrf(epoch).transpose()
}

/// The precession-nutation matrix tabulated on a regular grid and interpolated.
///
/// `Q(t)` is precession (linear) plus nutation, whose shortest significant periods are
/// 5.6 and 13.7 days, so entry-wise cubic (Catmull–Rom) interpolation between nodes a day
/// apart stays within 1e-9 rad of the series (6 hours apart: 1e-10 rad). The nodes are
/// computed from the abridged series ([`crate::cip::abridged`], a fifth of the cost,
/// within 7.4e-10 rad of the full one), each when first needed (a process that runs a
/// day does not compute a week's). The Earth-rotation factor is always evaluated
/// exactly; when no leap second falls inside the table, UT1 (= UTC) is counted from the
/// start without calendar arithmetic.
#[derive(Clone, Debug)]
pub struct PrecessionNutationTable {
    start: Epoch,
    start_era_rad: f64,
    leap_free: bool,
    step_s: f64,
    /// Node i at (i − 1)·`step_s`.
    nodes: Vec<OnceLock<Matrix3<f64>>>,
}

impl PrecessionNutationTable {
    /// Tabulates `Q(t)` from `start` over `span_s` seconds every `step_s` seconds, with one
    /// node more on each side so that the cubic has its four nodes everywhere.
    pub fn new(start: Epoch, span_s: f64, step_s: f64) -> Self {
        let count = (span_s / step_s).ceil().max(1.0) as usize + 1;
        let end = start.plus_seconds((count - 1) as f64 * step_s);
        let utc_span_s = (end.mjd_utc() - start.mjd_utc()) * crate::time::SECONDS_PER_DAY;
        Self {
            start,
            start_era_rad: earth_rotation_angle_rad(start.mjd_ut1()),
            leap_free: (utc_span_s - end.seconds_since(&start)).abs() < 1e-3,
            step_s,
            nodes: (0..count + 2).map(|_| OnceLock::new()).collect(),
        }
    }

    /// Node `i` (at (i − 1)·step), computed on first use.
    fn node(&self, i: usize) -> &Matrix3<f64> {
        self.nodes[i].get_or_init(|| {
            let at = self.start.plus_seconds((i as f64 - 1.0) * self.step_s);
            cirs_to_gcrf_from(crate::cip::abridged(), &at)
        })
    }

    /// `Q` at `seconds` after the table start (clamped to the tabulated span).
    #[inline]
    pub fn cirs_to_gcrf_at(&self, seconds: f64) -> Matrix3<f64> {
        // Node i of `nodes` is at (i − 1)·step; the span is nodes 1 ..= n − 2.
        let n = self.nodes.len();
        let position = (seconds / self.step_s).clamp(0.0, (n - 3) as f64);
        let k = (position.floor() as usize).min(n - 4);
        let [w0, w1, w2, w3] = catmull_rom_weights(position - k as f64);
        let p: [&Matrix3<f64>; 4] = std::array::from_fn(|i| self.node(k + i));
        p[0] * w0 + p[1] * w1 + p[2] * w2 + p[3] * w3
    }

    /// The GCRF → ITRF rotation at `seconds` after the table start.
    #[inline]
    pub fn gcrf_to_itrf_at(&self, seconds: f64) -> Matrix3<f64> {
        // ERA is linear in UT1 (Eq. 5.15), so without a leap second it advances from its
        // start value at the rate of Eq. 5.15 and no calendar arithmetic is needed.
        let era = if self.leap_free {
            self.start_era_rad + ERA_RATE_RAD_PER_DAY * (seconds / crate::time::SECONDS_PER_DAY)
        } else {
            earth_rotation_angle_rad(self.start.plus_seconds(seconds).mjd_ut1())
        };
        r3(era) * self.cirs_to_gcrf_at(seconds).transpose()
    }
}

/// The weights of the Catmull–Rom cubic through four equally spaced nodes
/// `p₋₁, p₀, p₁, p₂` at fraction `x ∈ [0, 1]` between `p₀` and `p₁`: exact for quadratics,
/// continuous in value and slope across intervals.
pub fn catmull_rom_weights(x: f64) -> [f64; 4] {
    let (x2, x3) = (x * x, x * x * x);
    [
        0.5 * (-x3 + 2.0 * x2 - x),
        0.5 * (3.0 * x3 - 5.0 * x2 + 2.0),
        0.5 * (-3.0 * x3 + 4.0 * x2 + x),
        0.5 * (x3 - x2),
    ]
}

/// Checks that a vector is finite, naming it in the error.
pub(crate) fn check_finite(v: &Vector3<f64>, what: &'static str) -> Result<(), EnvError> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(EnvError::NotFinite { what })
    }
}
