//! The historical space weather of NRLMSISE-00 (the drivers of the paper's Eq. 10), one
//! entry per day the model can be evaluated on, read straight from a compact binary file
//! (`data/nrlmsise00-drivers-daily.bin`, 12 bytes a day).
//!
//! The values are those of the record `nrlmsise00` embeds (GFZ Potsdam, CC BY 4.0; see
//! `nrlmsise00::drivers::provenance`), as its `Drivers::at` gives them: the previous
//! day's observed F10.7, the 81-day centred F10.7A and the day's Ap. That crate decodes
//! its whole record and accumulates every day's average on first use (about 3 million
//! instructions, a fifth of a one-hour run's start-up); here a lookup reads 12 bytes.
//! `tests/embedded_tables.rs` makes the file from the crate's record and checks every
//! day against `Drivers::at`, bit for bit.

use std::sync::OnceLock;

/// The file's first 8 bytes.
pub const MAGIC: &[u8; 8] = b"SAILSWD1";
/// Bytes of header: the magic, the first day's MJD (i32) and the number of days (u32).
pub const HEADER_BYTES: usize = 16;
/// Bytes per day: F10.7 in tenths of a sfu (u16), Ap (u16), F10.7A (f64), little-endian.
pub const DAY_BYTES: usize = 12;

/// One day's drivers, as stored.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DailyDrivers {
    /// The previous day's observed F10.7, tenths of a sfu (the record's precision).
    pub f107_tenths: u16,
    /// The day's Ap.
    pub ap: u16,
    /// The 81-day average of F10.7 centred on the day, sfu.
    pub f107a: f64,
}

impl DailyDrivers {
    /// (F10.7, F10.7A, Ap) in sfu, sfu and Ap, as `nrlmsise00` computes them.
    pub fn values(&self) -> (f64, f64, f64) {
        (
            f64::from(self.f107_tenths) / 10.0,
            self.f107a,
            f64::from(self.ap),
        )
    }
}

/// The days of the record, from its first usable day on.
#[derive(Clone, Copy, Debug)]
pub struct DailyRecord<'a> {
    first_mjd: i64,
    days: &'a [u8],
}

impl<'a> DailyRecord<'a> {
    /// Reads the layout of [`DailyRecord::to_bytes`]; `None` if the bytes do not hold it.
    pub fn from_bytes(bytes: &'a [u8]) -> Option<Self> {
        let (header, days) = bytes.split_at_checked(HEADER_BYTES)?;
        let first_mjd = i32::from_le_bytes(header[8..12].try_into().ok()?);
        let count = u32::from_le_bytes(header[12..16].try_into().ok()?) as usize;
        (&header[..8] == MAGIC && days.len() == count * DAY_BYTES).then_some(Self {
            first_mjd: i64::from(first_mjd),
            days,
        })
    }

    /// The file's bytes for days from `first_mjd` on.
    pub fn to_bytes(first_mjd: i32, days: &[DailyDrivers]) -> Vec<u8> {
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&first_mjd.to_le_bytes());
        bytes.extend_from_slice(&(days.len() as u32).to_le_bytes());
        for day in days {
            bytes.extend_from_slice(&day.f107_tenths.to_le_bytes());
            bytes.extend_from_slice(&day.ap.to_le_bytes());
            bytes.extend_from_slice(&day.f107a.to_le_bytes());
        }
        bytes
    }

    /// The embedded record.
    pub fn embedded() -> &'static DailyRecord<'static> {
        static RECORD: OnceLock<DailyRecord<'static>> = OnceLock::new();
        RECORD.get_or_init(|| {
            DailyRecord::from_bytes(include_bytes!("../data/nrlmsise00-drivers-daily.bin"))
                .expect("the embedded space-weather file has its layout")
        })
    }

    /// The first MJD (a whole day) the record covers.
    pub fn first_day(&self) -> i64 {
        self.first_mjd
    }

    /// The last MJD (a whole day) the record covers.
    pub fn last_day(&self) -> i64 {
        self.first_mjd + (self.days.len() / DAY_BYTES) as i64 - 1
    }

    /// The drivers of the UTC day that `mjd_utc` falls in, or `None` outside the record.
    pub fn day(&self, mjd_utc: f64) -> Option<DailyDrivers> {
        let index = usize::try_from(mjd_utc.floor() as i64 - self.first_mjd).ok()?;
        let at = index.checked_mul(DAY_BYTES)?;
        let raw = self.days.get(at..at + DAY_BYTES)?;
        Some(DailyDrivers {
            f107_tenths: u16::from_le_bytes([raw[0], raw[1]]),
            ap: u16::from_le_bytes([raw[2], raw[3]]),
            f107a: f64::from_le_bytes(raw[4..12].try_into().unwrap()),
        })
    }
}
