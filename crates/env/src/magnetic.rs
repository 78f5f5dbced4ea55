//! The World Magnetic Model (the field `B` of the paper's Eqs. 15–17): WMM2020 for dates
//! in 2020–2024 and WMM2025 from 2025 (to 2029), as the `world_magnetic_model` crate
//! selects them.

use crate::frames::Geodetic;
use crate::time::Epoch;
use crate::EnvError;
use nalgebra::Vector3;
use world_magnetic_model::time::{Date, Month};
use world_magnetic_model::uom::si::angle::radian;
use world_magnetic_model::uom::si::f32::{Angle, Length};
use world_magnetic_model::uom::si::length::meter;
use world_magnetic_model::uom::si::magnetic_flux_density::nanotesla;
use world_magnetic_model::GeomagneticField;

/// The main field in the local North-East-Down frame, tesla.
///
/// The crate evaluates at whole dates; the WMM is linear in time within one model, so
/// the field at the time of day is interpolated between the two midnights that bracket
/// it (extrapolated from the day before on 31 December 2024, so that WMM2025 never
/// leaks into a 2024 date). The crate computes in `f32`, about 0.01 nT here.
pub fn field_ned_t(epoch: &Epoch, position: &Geodetic) -> Result<Vector3<f64>, EnvError> {
    let mjd = epoch.mjd_utc();
    let day = mjd.floor();
    let fraction = mjd - day;
    let model_of = |d: f64| if year_of(d) < 2025 { 2020 } else { 2025 };
    let refuse = |reason: String| EnvError::Magnetic {
        utc: epoch.utc_string(),
        altitude_m: position.altitude_m,
        reason,
    };
    let at = |d: f64| -> Result<Vector3<f64>, EnvError> {
        let (y, m, dd, ..) = Epoch::from_mjd_utc(d).utc_calendar();
        let month = Month::try_from(m as u8).map_err(|e| refuse(e.to_string()))?;
        let date =
            Date::from_calendar_date(y, month, dd as u8).map_err(|e| refuse(e.to_string()))?;
        let field = GeomagneticField::new(
            Length::new::<meter>(position.altitude_m as f32),
            Angle::new::<radian>(position.latitude_rad as f32),
            Angle::new::<radian>(position.longitude_rad as f32),
            date,
        )
        .map_err(|e| refuse(e.to_string()))?;
        Ok(Vector3::new(
            f64::from(field.x().get::<nanotesla>()),
            f64::from(field.y().get::<nanotesla>()),
            f64::from(field.z().get::<nanotesla>()),
        ) * 1e-9)
    };
    let here = at(day)?;
    if fraction == 0.0 {
        return Ok(here);
    }
    let field = if model_of(day + 1.0) == model_of(day) {
        here + (at(day + 1.0)? - here) * fraction
    } else {
        here + (here - at(day - 1.0)?) * fraction
    };
    Ok(field)
}

/// The main field at the date of `epoch` (its 00:00 UTC), local NED, tesla: one model
/// evaluation instead of two. The secular variation is below 0.3 nT a day, so this is
/// what the simulator's `fast` fidelity uses.
pub fn field_ned_t_on_date(epoch: &Epoch, position: &Geodetic) -> Result<Vector3<f64>, EnvError> {
    field_ned_t(&Epoch::from_mjd_utc(epoch.mjd_utc().floor()), position)
}

/// The field in ITRF, tesla: `C_NED→ECEF · B_NED` (Eq. 16, first factor).
pub fn field_itrf_t(epoch: &Epoch, position: &Geodetic) -> Result<Vector3<f64>, EnvError> {
    Ok(position.ned_to_itrf() * field_ned_t(epoch, position)?)
}

fn year_of(mjd_day: f64) -> i32 {
    Epoch::from_mjd_utc(mjd_day).utc_calendar().0
}
