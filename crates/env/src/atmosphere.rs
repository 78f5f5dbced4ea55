//! NRLMSISE-00 atmosphere (the density ρ of the paper's Eq. 10) and the space-weather
//! drivers it needs.

use crate::frames::Geodetic;
use crate::space_weather::DailyRecord;
use crate::time::Epoch;
use crate::EnvError;
use nrlmsise00::{Input, MagneticActivity, Model};

/// The drivers of NRLMSISE-00 as the paper's set-up uses them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpaceWeather {
    /// Observed F10.7 solar flux of the previous day, sfu.
    pub f107: f64,
    /// 81-day average of F10.7 centred on the day, sfu.
    pub f107a: f64,
    /// Daily planetary Ap index.
    pub ap: f64,
}

impl SpaceWeather {
    /// Checks user-given drivers: F10.7 and F10.7A in 0 < F ≤ 1000 sfu, Ap in 0..=400.
    pub fn new(f107: f64, f107a: f64, ap: f64) -> Result<Self, EnvError> {
        let flux_ok = |v: f64| v.is_finite() && v > 0.0 && v <= 1000.0;
        if !flux_ok(f107) {
            return Err(EnvError::SpaceWeatherValue {
                field: "f107",
                value: f107,
                allowed: "a number of sfu in (0, 1000]",
            });
        }
        if !flux_ok(f107a) {
            return Err(EnvError::SpaceWeatherValue {
                field: "f107a",
                value: f107a,
                allowed: "a number of sfu in (0, 1000]",
            });
        }
        if !(ap.is_finite() && (0.0..=400.0).contains(&ap)) {
            return Err(EnvError::SpaceWeatherValue {
                field: "ap",
                value: ap,
                allowed: "a daily Ap in [0, 400]",
            });
        }
        Ok(Self { f107, f107a, ap })
    }

    /// The historical drivers for the date of `epoch` from the record embedded in
    /// `nrlmsise00` (GFZ Potsdam's), read from [`crate::space_weather`]: the previous
    /// day's observed F10.7, the 81-day centred F10.7A and the day's Ap. A date outside
    /// the record (which includes the 40 days before its end, where the centred average
    /// cannot be formed) is an error, never a silent default.
    pub fn historical(epoch: &Epoch) -> Result<Self, EnvError> {
        let record = DailyRecord::embedded();
        let day = record
            .day(epoch.mjd_utc())
            .ok_or_else(|| EnvError::SpaceWeatherOutOfRange {
                utc: epoch.utc_string(),
                first: mjd_day_to_date(record.first_day()),
                last: mjd_day_to_date(record.last_day()),
            })?;
        let (f107, f107a, ap) = day.values();
        Ok(Self { f107, f107a, ap })
    }
}

/// `YYYY-MM-DD` of an integer Modified Julian Day.
fn mjd_day_to_date(mjd: i64) -> String {
    let epoch = Epoch::from_mjd_utc(mjd as f64);
    let (y, m, d, ..) = epoch.utc_calendar();
    format!("{y:04}-{m:02}-{d:02}")
}

/// NRLMSISE-00 total mass density including anomalous oxygen (`gtd7d`), kg/m³, with the
/// daily Ap alone (the reference's switch 9 = 1) and every other switch on.
pub fn density_kg_m3(epoch: &Epoch, position: &Geodetic, space_weather: &SpaceWeather) -> f64 {
    let mjd = epoch.mjd_utc();
    let seconds_of_day = nrlmsise00::drivers::seconds_of_day(mjd);
    let input = Input::consistent(
        nrlmsise00::drivers::day_of_year(mjd),
        seconds_of_day,
        position.altitude_m / 1e3,
        position.latitude_deg(),
        position.longitude_deg(),
        space_weather.f107a,
        space_weather.f107,
        MagneticActivity::Daily {
            ap: space_weather.ap,
        },
    );
    model().gtd7d(&input).total_mass
}

/// [`density_kg_m3`] and the logarithmic altitude gradient d(ln ρ)/dh, 1/m, from one
/// evaluation of the model in dual numbers (forward-mode differentiation in altitude).
pub fn density_and_log_gradient(
    epoch: &Epoch,
    position: &Geodetic,
    space_weather: &SpaceWeather,
) -> (f64, f64) {
    use num_dual::Dual64;
    let mjd = epoch.mjd_utc();
    let lift = Dual64::from;
    let input = Input::consistent(
        nrlmsise00::drivers::day_of_year(mjd),
        lift(nrlmsise00::drivers::seconds_of_day(mjd)),
        Dual64::new(position.altitude_m / 1e3, 1.0),
        lift(position.latitude_deg()),
        lift(position.longitude_deg()),
        lift(space_weather.f107a),
        lift(space_weather.f107),
        MagneticActivity::Daily {
            ap: lift(space_weather.ap),
        },
    );
    let rho = model().gtd7d(&input).total_mass;
    let value = rho.re;
    (value, rho.eps / value / 1e3)
}

fn model() -> &'static Model {
    static MODEL: std::sync::OnceLock<Model> = std::sync::OnceLock::new();
    MODEL.get_or_init(Model::new)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dual_gradient_is_the_finite_difference_of_the_density() {
        let epoch = Epoch::from_utc_str("2024-07-11T02:00:00Z").unwrap();
        let sw = SpaceWeather::new(150.0, 150.0, 4.0).unwrap();
        for (lat, lon, h) in [
            (10.0, 20.0, 700e3),
            (-60.0, 170.0, 400e3),
            (85.0, -30.0, 800e3),
        ] {
            let at =
                |dh: f64| density_kg_m3(&epoch, &Geodetic::from_degrees(lat, lon, h + dh), &sw);
            let (rho, gradient) =
                density_and_log_gradient(&epoch, &Geodetic::from_degrees(lat, lon, h), &sw);
            // The dual evaluation's value agrees to rounding (num-dual's operations are
            // not all the plain ones bit for bit).
            assert!((rho - at(0.0)).abs() < 1e-12 * rho);
            let difference = (at(10.0).ln() - at(-10.0).ln()) / 20.0;
            assert!(
                (gradient - difference).abs() < 1e-6 * difference.abs(),
                "{gradient} {difference}"
            );
            // About −1/H with a scale height of tens of km.
            assert!(gradient < -1e-5 && gradient > -1e-4, "{gradient}");
        }
    }
}
