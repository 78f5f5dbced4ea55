//! The one error type of the environment models.

/// Why an environment model could not answer.
///
/// Every variant names the offending value and what is allowed, so the CLI can print it
/// as the whole message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvError {
    /// A time string that is not RFC 3339 / ISO 8601 UTC.
    #[error("cannot read the time {text:?}: {reason}; expected UTC in RFC 3339 form such as 2024-07-11T02:00:00Z")]
    Time {
        /// The text as given.
        text: String,
        /// What the parser objected to.
        reason: String,
    },
    /// A spherical-harmonic degree outside what EGM2008 is embedded to.
    #[error("gravity degree {degree} is outside the allowed range {min}..={max}")]
    GravityDegree {
        /// The degree asked for.
        degree: usize,
        /// Smallest allowed degree.
        min: usize,
        /// Largest allowed degree (the embedded EGM2008 table).
        max: usize,
    },
    /// A position below the WGS-84 ellipsoid.
    #[error("the position is inside the Earth (geodetic altitude {altitude_m:.1} m; it must be at least 0 m)")]
    InsideEarth {
        /// Geodetic altitude of the position, metres.
        altitude_m: f64,
    },
    /// A position or value that is not a finite number.
    #[error("{what} is not a finite number")]
    NotFinite {
        /// Which input.
        what: &'static str,
    },
    /// A date the embedded space-weather record cannot serve.
    #[error("no space weather for {utc}: the embedded NRLMSISE-00 driver record covers {first} to {last} (give F10.7, F10.7A and Ap explicitly for other dates)")]
    SpaceWeatherOutOfRange {
        /// The UTC time asked for.
        utc: String,
        /// First usable date of the record.
        first: String,
        /// Last usable date of the record.
        last: String,
    },
    /// Space-weather values that the atmosphere model cannot use.
    #[error("space weather {field} = {value} is not allowed: {allowed}")]
    SpaceWeatherValue {
        /// Which driver.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// The World Magnetic Model refused the point.
    #[error("the World Magnetic Model cannot be evaluated at {utc}, altitude {altitude_m:.0} m: {reason}")]
    Magnetic {
        /// The UTC time asked for.
        utc: String,
        /// Geodetic altitude, metres.
        altitude_m: f64,
        /// The model's reason (dates 2020-01-01 to 2029-12-31, altitudes -1 km to 850 km).
        reason: String,
    },
}
