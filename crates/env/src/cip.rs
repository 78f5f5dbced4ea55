//! The IAU 2006/2000A position of the Celestial Intermediate Pole, X and Y, and the CIO
//! locator s (IERS Conventions 2010, §5.5.4, Eqs. 5.16 and Tables 5.2a, 5.2b, 5.2d),
//! from which [`crate::frames`] builds the precession-nutation matrix `Q(t)` (Eq. 5.10).
//!
//! The series are the ones satkit embeds, read once by `tests/embedded_tables.rs` into a
//! compact binary file (`data/iers-2010-tab5.2-xys.bin`) so that a process does not
//! inflate and parse 400 KB of text at start-up. The arithmetic is satkit's own
//! (`qcirs2gcrs_dxdy` without dX/dY, term by term in the same order), so Q(t) is the
//! same to the last bit; that test checks it at many epochs. Like satkit, the series
//! use the first 13 fundamental arguments and leave out the general precession in
//! longitude p_A of the table's last column (at most ~1e-13 rad before 2100).

use std::f64::consts::PI;
use std::sync::OnceLock;

const ARCSEC_TO_RAD: f64 = PI / 180.0 / 3600.0;

/// The number of fundamental arguments the series use (l, l', F, D, Ω and the eight
/// planetary longitudes).
pub const ARGUMENTS: usize = 13;
/// The multipliers stored per term (the 13 arguments and p_A).
pub const STORED_MULTIPLIERS: usize = 14;
/// Powers of t per series (j = 0..=5 in the tables' headers).
pub const POWERS: usize = 6;

/// One term `a_s sin(φ) + a_c cos(φ)`, φ = Σ multiplierᵢ · argumentᵢ, in µas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term {
    /// Coefficient of the sine, µas.
    pub sine_uas: f64,
    /// Coefficient of the cosine, µas.
    pub cosine_uas: f64,
    /// The integer multipliers of the fundamental arguments (the last, p_A, unused).
    pub multipliers: [i8; STORED_MULTIPLIERS],
}

/// One of the three series: its terms by power of t.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// `by_power[j]` multiplies tʲ.
    pub by_power: [Vec<Term>; POWERS],
}

impl Series {
    /// The non-polynomial part at `t_tt` centuries with the fundamental `arguments`, µas.
    fn sum(&self, t_tt: f64, arguments: &[f64; 14]) -> f64 {
        let mut total = 0.0_f64;
        let mut t_power = 1.0_f64;
        for terms in &self.by_power {
            for term in terms {
                // Zero multipliers are skipped: adding their +0 or −0 products leaves the
                // phase's bits as they are (it starts at +0 and never becomes −0).
                let mut phase = 0.0_f64;
                for (multiplier, argument) in term.multipliers[..ARGUMENTS].iter().zip(arguments) {
                    if *multiplier != 0 {
                        phase += f64::from(*multiplier) * argument;
                    }
                }
                let (sine, cosine) = phase.sin_cos();
                total += t_power * term.sine_uas.mul_add(sine, term.cosine_uas * cosine);
            }
            t_power *= t_tt;
        }
        total
    }
}

/// The three series, in the order of the data file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct XysSeries {
    /// Table 5.2a, X.
    pub x: Series,
    /// Table 5.2b, Y.
    pub y: Series,
    /// Table 5.2d, s + XY/2.
    pub s: Series,
}

/// Bytes per term in the data file: two little-endian f64 and 14 i8.
pub const TERM_BYTES: usize = 16 + STORED_MULTIPLIERS;

impl XysSeries {
    /// The data file's layout: for X, Y and s in turn, for each power j = 0..=5, a
    /// little-endian u32 count and that many terms of [`TERM_BYTES`] bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::new();
        for series in [&self.x, &self.y, &self.s] {
            for terms in &series.by_power {
                bytes.extend_from_slice(&(terms.len() as u32).to_le_bytes());
                for term in terms {
                    bytes.extend_from_slice(&term.sine_uas.to_le_bytes());
                    bytes.extend_from_slice(&term.cosine_uas.to_le_bytes());
                    bytes.extend(term.multipliers.iter().map(|m| *m as u8));
                }
            }
        }
        bytes
    }

    /// Reads the layout of [`XysSeries::to_bytes`]; `None` if the bytes do not hold it.
    pub fn from_bytes(bytes: &[u8]) -> Option<Self> {
        Self::from_bytes_abridged(bytes, 0.0)
    }

    /// [`XysSeries::from_bytes`] without the terms whose amplitude `√(a_s² + a_c²)` is
    /// below `min_amplitude_uas`.
    pub fn from_bytes_abridged(mut bytes: &[u8], min_amplitude_uas: f64) -> Option<Self> {
        let mut take = |n: usize| -> Option<&[u8]> {
            let (head, rest) = (bytes.get(..n)?, bytes.get(n..)?);
            bytes = rest;
            Some(head)
        };
        let mut read_series = || -> Option<Series> {
            let mut series = Series::default();
            for terms in &mut series.by_power {
                let count = u32::from_le_bytes(take(4)?.try_into().ok()?) as usize;
                for _ in 0..count {
                    let raw = take(TERM_BYTES)?;
                    let f64_at =
                        |at: usize| f64::from_le_bytes(raw[at..at + 8].try_into().unwrap());
                    let (sine_uas, cosine_uas) = (f64_at(0), f64_at(8));
                    let amplitude_sq = sine_uas * sine_uas + cosine_uas * cosine_uas;
                    if amplitude_sq >= min_amplitude_uas * min_amplitude_uas {
                        terms.push(Term {
                            sine_uas,
                            cosine_uas,
                            multipliers: std::array::from_fn(|i| raw[16 + i] as i8),
                        });
                    }
                }
            }
            Some(series)
        };
        let series = Self {
            x: read_series()?,
            y: read_series()?,
            s: read_series()?,
        };
        bytes.is_empty().then_some(series)
    }
}

/// The series file's bytes.
const EMBEDDED_BYTES: &[u8] = include_bytes!("../data/iers-2010-tab5.2-xys.bin");

/// The embedded series, decoded once.
pub fn embedded() -> &'static XysSeries {
    static SERIES: OnceLock<XysSeries> = OnceLock::new();
    SERIES.get_or_init(|| {
        XysSeries::from_bytes(EMBEDDED_BYTES).expect("the embedded CIP series file has its layout")
    })
}

/// The smallest amplitude of the terms [`abridged`] keeps, µas.
pub const ABRIDGED_MIN_AMPLITUDE_UAS: f64 = 5.0;

/// The embedded series without the terms below [`ABRIDGED_MIN_AMPLITUDE_UAS`]: 587 of
/// the 2,941 terms, so a fifth of the cost. X, Y and s differ from the full series by
/// at most 7.4e-10 rad from 1990 to 2060 (`tests/embedded_tables.rs`; 5 mm at the
/// sail's orbit radius), within what the tables interpolating between daily nodes
/// resolve (1e-9 rad). The `exact` path keeps the full series.
pub fn abridged() -> &'static XysSeries {
    static SERIES: OnceLock<XysSeries> = OnceLock::new();
    SERIES.get_or_init(|| {
        XysSeries::from_bytes_abridged(EMBEDDED_BYTES, ABRIDGED_MIN_AMPLITUDE_UAS)
            .expect("the embedded CIP series file has its layout")
    })
}

/// The fundamental arguments at `t_tt` Julian centuries of TT since J2000, radians:
/// the lunisolar ones (Eq. 5.43) and the planetary ones (Eq. 5.44).
fn fundamental_arguments(t: f64) -> [f64; 14] {
    let lunisolar = |degrees: f64, c: [f64; 3], rate: f64| {
        ARCSEC_TO_RAD
            * 3600.0f64.mul_add(
                degrees,
                t * t.mul_add(t.mul_add(t.mul_add(c[0], c[1]), c[2]), rate),
            )
    };
    [
        // l, l', F, D, Ω.
        lunisolar(
            134.96340251,
            [-0.00024470, 0.051635, 31.8792],
            1717915923.2178,
        ),
        lunisolar(
            357.52910918,
            [-0.00001149, 0.000136, -0.5532],
            129596581.0481,
        ),
        lunisolar(
            93.27209062,
            [0.00000417, -0.001037, -12.7512],
            1739527262.8478,
        ),
        lunisolar(
            297.85019547,
            [-0.00003169, 0.006593, -6.37006],
            1602961601.2090,
        ),
        lunisolar(125.04455501, [-0.00005939, 0.007702, 7.4722], -6962890.5431),
        // L_Me … L_Ne.
        2608.7903141574f64.mul_add(t, 4.402608842),
        1021.3285546211f64.mul_add(t, 3.176146697),
        628.3075849991f64.mul_add(t, 1.753470314),
        334.0612426700f64.mul_add(t, 6.203480913),
        52.9690962641f64.mul_add(t, 0.599546497),
        21.3299104960f64.mul_add(t, 0.874016757),
        7.4781598567f64.mul_add(t, 5.481293872),
        3.8133035638f64.mul_add(t, 5.311886287),
        // p_A.
        t * t.mul_add(0.00000538691, 0.02438175),
    ]
}

/// X, Y (radians) and s (radians) at `t_tt` Julian centuries of TT since J2000, without
/// the celestial-pole offsets dX, dY, from `series` ([`embedded`] or [`abridged`]).
pub fn x_y_s(series: &XysSeries, t_tt: f64) -> (f64, f64, f64) {
    let t = t_tt;
    let arguments = fundamental_arguments(t);
    // Polynomial parts (Eq. 5.16, arcseconds; Table 5.2d, µas).
    let x0 = t.mul_add(
        t.mul_add(
            t.mul_add(
                t.mul_add(t.mul_add(0.0000059285, 0.000007578), -0.19861834),
                -0.4297829,
            ),
            2004.191898,
        ),
        -0.016617,
    );
    let y0 = t.mul_add(
        t.mul_add(
            t.mul_add(
                t.mul_add(t.mul_add(0.0000001358, 0.001112526), 0.00190059),
                -22.4072747,
            ),
            -0.025896,
        ),
        -0.006951,
    );
    let s0 = t.mul_add(
        t.mul_add(
            t.mul_add(t.mul_add(t.mul_add(15.62, 27.98), -72574.11), -122.68),
            3808.65,
        ),
        94.0,
    );
    let x = series.x.sum(t, &arguments).mul_add(1.0e-6, x0) * ARCSEC_TO_RAD;
    let y = series.y.sum(t, &arguments).mul_add(1.0e-6, y0) * ARCSEC_TO_RAD;
    let s = ((s0 + series.s.sum(t, &arguments)) * 1.0e-6).mul_add(ARCSEC_TO_RAD, -(x * y / 2.0));
    (x, y, s)
}
