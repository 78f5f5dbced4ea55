//! # sail-env: the environment a solar sail flies through
//!
//! Pure models, no I/O, no mutable global state (only lazily decoded constant tables,
//! compiled in from `data/`):
//!
//! | module | model | paper |
//! |---|---|---|
//! | [`time`] | UTC, TT, TDB, UT1 (= UTC, no EOP) | §2.1 |
//! | [`frames`] | GCRF ↔ ITRF by IAU 2006/2000A without EOP; WGS-84 geodetic; NED | Eq. 16 |
//! | [`cip`] | the CIP's X, Y and the CIO locator s (IAU 2006/2000A series) | Eq. 16 |
//! | [`gravity`] | EGM2008 to degree/order 2..70; Sun and Moon point masses | Eq. 1 |
//! | [`ephemeris`] | analytic Sun (apparent) and Moon (Meeus ch. 47) in GCRF | Eqs. 1, 6–8 |
//! | [`shadow`] | dual-cone shadow of the Earth and the Moon | §3.3.1 |
//! | [`atmosphere`] | NRLMSISE-00 with anomalous oxygen | Eq. 10 |
//! | [`space_weather`] | the historical daily drivers of NRLMSISE-00 | Eq. 10 |
//! | [`magnetic`] | WMM2020 / WMM2025 | Eqs. 15–17 |
//!
//! Each model is a plain function of an [`Epoch`] and a position. [`evaluate`] runs all of
//! them at one point, which is what `sail env` prints; the simulator calls the models
//! one by one and caches what changes slowly.
//!
//! ```
//! use sail_env::{evaluate, Epoch, Geodetic, Position, Query};
//!
//! let epoch = Epoch::from_utc_str("2024-07-11T02:00:00Z").unwrap();
//! let point = Position::Geodetic(Geodetic::from_degrees(10.0, 20.0, 700e3));
//! let sample = evaluate(&Query::new(epoch, point)).unwrap();
//! assert!(sample.density_kg_m3 > 1e-15 && sample.density_kg_m3 < 1e-12);
//! assert!(sample.b_ned_t.norm() > 1e-5 && sample.b_ned_t.norm() < 6e-5);
//! ```

pub mod atmosphere;
pub mod cip;
pub mod ephemeris;
mod error;
pub mod frames;
pub mod gravity;
mod harmonics;
pub mod magnetic;
pub mod shadow;
pub mod space_weather;
pub mod time;

pub use atmosphere::SpaceWeather;
pub use error::EnvError;
pub use frames::Geodetic;
pub use gravity::EarthGravity;
pub use shadow::ShadowFraction;
pub use time::Epoch;

use nalgebra::{Matrix3, Vector3};

/// Decodes the embedded tables and runs each model once at a fixed time and place,
/// discarding the answers, so that a second thread can pay their first-use costs
/// (decoding, page faults: about 0.2 ms) while the main thread parses its command line
/// and scenario. The models keep no state but those constant tables, so no result depends
/// on whether or when this ran.
pub fn warm_up() {
    let epoch = Epoch::from_mjd_utc(60_500.0);
    let position = Geodetic::from_degrees(0.0, 0.0, 700e3);
    let _ = cip::abridged();
    let _ = EarthGravity::default().acceleration_itrf(&position.to_itrf());
    if let Ok(space_weather) = SpaceWeather::historical(&epoch) {
        let _ = atmosphere::density_and_log_gradient(&epoch, &position, &space_weather);
    }
    let _ = magnetic::field_ned_t_on_date(&epoch, &position);
    let _ = (
        ephemeris::sun_position_gcrf(&epoch),
        ephemeris::moon_position_gcrf(&epoch),
    );
}

/// Where a query is, in any of the three ways the CLI accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Position {
    /// Geocentric celestial (GCRF) Cartesian position, metres.
    Gcrf(Vector3<f64>),
    /// Earth-fixed (ITRF) Cartesian position, metres.
    Itrf(Vector3<f64>),
    /// WGS-84 geodetic position.
    Geodetic(Geodetic),
}

/// One question to all the environment models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// When.
    pub epoch: Epoch,
    /// Where.
    pub position: Position,
    /// Space-weather drivers to use; `None` looks up the historical record.
    pub space_weather: Option<SpaceWeather>,
    /// EGM2008 degree and order.
    pub gravity_degree: usize,
}

impl Query {
    /// A query with the historical space weather and the default gravity degree (8).
    pub fn new(epoch: Epoch, position: Position) -> Self {
        Self {
            epoch,
            position,
            space_weather: None,
            gravity_degree: gravity::DEFAULT_GRAVITY_DEGREE,
        }
    }
}

/// Everything the environment models say at one time and place.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// When.
    pub epoch: Epoch,
    /// Position in GCRF, metres.
    pub r_gcrf_m: Vector3<f64>,
    /// Position in ITRF, metres.
    pub r_itrf_m: Vector3<f64>,
    /// WGS-84 geodetic position.
    pub geodetic: Geodetic,
    /// `r_itrf = gcrf_to_itrf · r_gcrf`.
    pub gcrf_to_itrf: Matrix3<f64>,
    /// The Earth's gravity (EGM2008) in GCRF, m/s².
    pub gravity_gcrf_m_s2: Vector3<f64>,
    /// Sun plus Moon point-mass acceleration (with the indirect term) in GCRF, m/s².
    pub third_body_gcrf_m_s2: Vector3<f64>,
    /// Geocentric Sun position (apparent), GCRF, metres.
    pub sun_gcrf_m: Vector3<f64>,
    /// Geocentric Moon position, GCRF, metres.
    pub moon_gcrf_m: Vector3<f64>,
    /// Shadow fractions (Earth, Moon).
    pub shadow: ShadowFraction,
    /// NRLMSISE-00 mass density, kg/m³.
    pub density_kg_m3: f64,
    /// The drivers the density was computed with.
    pub space_weather: SpaceWeather,
    /// Magnetic field, local NED, tesla.
    pub b_ned_t: Vector3<f64>,
    /// Magnetic field, GCRF, tesla.
    pub b_gcrf_t: Vector3<f64>,
}

/// Evaluates every environment model at one time and place (the full, exact path: the
/// complete nutation series, no caching).
pub fn evaluate(query: &Query) -> Result<Sample, EnvError> {
    let epoch = query.epoch;
    let earth_gravity = EarthGravity::new(query.gravity_degree)?;
    let gcrf_to_itrf = frames::gcrf_to_itrf(&epoch);
    let (r_gcrf_m, r_itrf_m) = match query.position {
        Position::Gcrf(r) => {
            frames::check_finite(&r, "the GCRF position")?;
            (r, gcrf_to_itrf * r)
        }
        Position::Itrf(r) => {
            frames::check_finite(&r, "the ITRF position")?;
            (gcrf_to_itrf.transpose() * r, r)
        }
        Position::Geodetic(g) => {
            let r = g.to_itrf();
            frames::check_finite(&r, "the geodetic position")?;
            (gcrf_to_itrf.transpose() * r, r)
        }
    };
    let geodetic = match query.position {
        Position::Geodetic(g) => g,
        _ => Geodetic::from_itrf(&r_itrf_m),
    };
    if geodetic.altitude_m < 0.0 {
        return Err(EnvError::InsideEarth {
            altitude_m: geodetic.altitude_m,
        });
    }
    let space_weather = match query.space_weather {
        Some(sw) => sw,
        None => SpaceWeather::historical(&epoch)?,
    };
    let sun_gcrf_m = ephemeris::sun_position_gcrf(&epoch);
    let moon_gcrf_m = ephemeris::moon_position_gcrf(&epoch);
    let b_ned_t = magnetic::field_ned_t(&epoch, &geodetic)?;
    let b_itrf_t = geodetic.ned_to_itrf() * b_ned_t;
    Ok(Sample {
        epoch,
        r_gcrf_m,
        r_itrf_m,
        geodetic,
        gcrf_to_itrf,
        gravity_gcrf_m_s2: gcrf_to_itrf.transpose() * earth_gravity.acceleration_itrf(&r_itrf_m),
        third_body_gcrf_m_s2: gravity::sun_moon_acceleration(&r_gcrf_m, &sun_gcrf_m, &moon_gcrf_m),
        sun_gcrf_m,
        moon_gcrf_m,
        shadow: ShadowFraction::new(&r_gcrf_m, &sun_gcrf_m, &moon_gcrf_m),
        density_kg_m3: atmosphere::density_kg_m3(&epoch, &geodetic, &space_weather),
        space_weather,
        b_ned_t,
        b_gcrf_t: gcrf_to_itrf.transpose() * b_itrf_t,
    })
}
