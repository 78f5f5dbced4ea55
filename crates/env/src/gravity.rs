//! Gravity: the Earth's EGM2008 spherical-harmonic field and the Sun and Moon as point
//! masses (the paper's Eq. 1, `a_centralbody` and `a_thirdbody`).

use crate::EnvError;
use nalgebra::Vector3;
use satkit::earthgravity::Gravity;

/// EGM2008 gravitational parameter, m³/s² (the model's own).
pub const GM_EARTH_M3_S2: f64 = 3.986_004_415e14;
/// EGM2008 reference radius, metres.
pub const EGM2008_RADIUS_M: f64 = 6_378_136.3;
/// Sun's gravitational parameter (DE421/IAU 2009), m³/s².
pub const GM_SUN_M3_S2: f64 = 1.327_124_400_18e20;
/// Moon's gravitational parameter (DE421), m³/s².
pub const GM_MOON_M3_S2: f64 = 4.902_800_066e12;
/// EGM2008's fully normalised C̄20 (tide-free), as in the embedded coefficient file.
pub const EGM2008_C20: f64 = -4.841_651_437_908_15e-4;
/// Smallest spherical-harmonic degree accepted (degree 2 brings in J2).
pub const MIN_GRAVITY_DEGREE: usize = 2;
/// Largest degree: the EGM2008 table embedded in satkit goes to 70.
pub const MAX_GRAVITY_DEGREE: usize = 70;
/// The default degree and order (docs/model.md, convention 16: EGM2008 degree and order 8).
pub const DEFAULT_GRAVITY_DEGREE: usize = 8;

/// The Earth's gravity field to a chosen degree and order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EarthGravity {
    degree: usize,
    order: usize,
}

impl EarthGravity {
    /// EGM2008 truncated at `degree` (order = degree), `2..=70`.
    pub fn new(degree: usize) -> Result<Self, EnvError> {
        Self::with_order(degree, degree)
    }

    /// EGM2008 truncated at `degree` and `order` (`order ≤ degree`; order 0 keeps only
    /// the zonal terms).
    pub fn with_order(degree: usize, order: usize) -> Result<Self, EnvError> {
        if !(MIN_GRAVITY_DEGREE..=MAX_GRAVITY_DEGREE).contains(&degree) {
            return Err(EnvError::GravityDegree {
                degree,
                min: MIN_GRAVITY_DEGREE,
                max: MAX_GRAVITY_DEGREE,
            });
        }
        Ok(Self {
            degree,
            order: order.min(degree),
        })
    }

    /// The degree in use.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The order in use.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Gravitational acceleration (central term included) in ITRF, m/s², at an ITRF
    /// position in metres. Montenbruck & Gill Eq. 3.33 with the EGM2008 coefficients
    /// embedded in satkit (tide-free C20, as the ICGEM file gives it), computed as satkit
    /// computes it, bit for bit (see the `harmonics` module).
    pub fn acceleration_itrf(&self, r_itrf_m: &Vector3<f64>) -> Vector3<f64> {
        crate::harmonics::acceleration_itrf(self.degree, self.order, r_itrf_m)
    }
}

/// Point mass plus J2 (J2 = −√5·C̄20 of EGM2008) in ITRF, m/s²: the part of the field
/// that changes fastest along an orbit, cheap enough to evaluate at every stage while
/// the higher harmonics are held (see the simulator's `fast` fidelity).
#[inline]
pub fn point_mass_j2_acceleration_itrf(r_itrf_m: &Vector3<f64>) -> Vector3<f64> {
    let j2 = -(5.0_f64).sqrt() * EGM2008_C20;
    let r2 = r_itrf_m.norm_squared();
    let r = r2.sqrt();
    let mu_r3 = GM_EARTH_M3_S2 / (r2 * r);
    let k = 1.5 * j2 * (EGM2008_RADIUS_M * EGM2008_RADIUS_M) / r2;
    let z2 = 5.0 * r_itrf_m.z * r_itrf_m.z / r2;
    Vector3::new(
        -mu_r3 * r_itrf_m.x * (1.0 + k * (1.0 - z2)),
        -mu_r3 * r_itrf_m.y * (1.0 + k * (1.0 - z2)),
        -mu_r3 * r_itrf_m.z * (1.0 + k * (3.0 - z2)),
    )
}

/// Point mass plus J2 in GCRF, m/s², with the Earth's pole `pole_gcrf` (a unit vector):
/// the same field as [`point_mass_j2_acceleration_itrf`], which depends on the ITRF
/// position only through its component along the pole, so no rotation about the pole
/// (the Earth rotation angle) is needed.
#[inline]
pub fn point_mass_j2_acceleration_gcrf(
    r_gcrf_m: &Vector3<f64>,
    pole_gcrf: &Vector3<f64>,
) -> Vector3<f64> {
    let j2 = -(5.0_f64).sqrt() * EGM2008_C20;
    let inverse_r2 = 1.0 / r_gcrf_m.norm_squared();
    let mu_r3 = GM_EARTH_M3_S2 * inverse_r2 * inverse_r2.sqrt();
    let k = 1.5 * j2 * (EGM2008_RADIUS_M * EGM2008_RADIUS_M) * inverse_r2;
    let z = r_gcrf_m.dot(pole_gcrf);
    let z2 = 5.0 * z * z * inverse_r2;
    -mu_r3 * (r_gcrf_m * (1.0 + k * (1.0 - z2)) + pole_gcrf * (2.0 * k * z))
}

/// The numbers of a satkit [`Gravity`] model, in the layout of `data/egm2008-satkit.bin`
/// (satkit's own parse of its embedded `EGM2008.gfc`, written by `tests/embedded_tables.rs`,
/// which checks it against that parse): little-endian u32 rows, columns and maximum degree
/// (of the source file), f64 GM (m³/s²) and reference radius (m), then the coefficient
/// matrix row by row as f64 (satkit's layout: C_nm at (n, m), S_nm at (m − 1, n),
/// unnormalised). The simulator reads the degree it needs straight from those bytes
/// (`harmonics`), never through satkit's loader, which prefers a file in a data directory
/// if one happens to exist and would make results depend on the machine.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredGravity {
    /// Rows and columns of the coefficient matrix.
    pub shape: (usize, usize),
    /// The source file's `max_degree` header.
    pub max_degree: usize,
    /// GM, m³/s².
    pub gravity_constant_m3_s2: f64,
    /// Reference radius, m.
    pub radius_m: f64,
    /// The coefficients, row-major.
    pub coefficients: Vec<f64>,
}

impl StoredGravity {
    /// The numbers of a parsed model.
    pub fn of(model: &Gravity) -> Self {
        let shape = (model.coeffs.nrows(), model.coeffs.ncols());
        Self {
            shape,
            max_degree: model.max_degree,
            gravity_constant_m3_s2: model.gravity_constant,
            radius_m: model.radius,
            coefficients: (0..shape.0)
                .flat_map(|r| (0..shape.1).map(move |c| model.coeffs[(r, c)]))
                .collect(),
        }
    }

    /// The data file's bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::new();
        for n in [self.shape.0, self.shape.1, self.max_degree] {
            bytes.extend_from_slice(&(n as u32).to_le_bytes());
        }
        for x in [self.gravity_constant_m3_s2, self.radius_m]
            .iter()
            .chain(&self.coefficients)
        {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
        bytes
    }

    /// Reads [`StoredGravity::to_bytes`]; `None` if the bytes do not hold that layout.
    pub fn from_bytes(bytes: &[u8]) -> Option<Self> {
        let u32_at = |i: usize| {
            Some(u32::from_le_bytes(bytes.get(4 * i..4 * i + 4)?.try_into().ok()?) as usize)
        };
        let (rows, columns, max_degree) = (u32_at(0)?, u32_at(1)?, u32_at(2)?);
        let mut numbers: Vec<f64> = bytes
            .get(12..)?
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
            .collect();
        if numbers.len() != 2 + rows * columns || bytes.len() != 12 + 8 * numbers.len() {
            return None;
        }
        let coefficients = numbers.split_off(2);
        Some(Self {
            shape: (rows, columns),
            max_degree,
            gravity_constant_m3_s2: numbers[0],
            radius_m: numbers[1],
            coefficients,
        })
    }
}

impl Default for EarthGravity {
    fn default() -> Self {
        Self {
            degree: DEFAULT_GRAVITY_DEGREE,
            order: DEFAULT_GRAVITY_DEGREE,
        }
    }
}

/// Point-mass third-body acceleration on a satellite in a geocentric frame, including
/// the indirect term (the body's pull on the Earth): `GM (d/|d|³ − s/|s|³)` with
/// `s` the body's geocentric position and `d = s − r` (Montenbruck & Gill Eq. 3.37).
pub fn third_body_acceleration(
    r_sat_m: &Vector3<f64>,
    r_body_m: &Vector3<f64>,
    gm_m3_s2: f64,
) -> Vector3<f64> {
    let d = r_body_m - r_sat_m;
    let d_norm = d.norm();
    let s_norm = r_body_m.norm();
    gm_m3_s2 * (d / (d_norm * d_norm * d_norm) - r_body_m / (s_norm * s_norm * s_norm))
}

/// Sun plus Moon point-mass acceleration in GCRF, m/s².
#[inline]
pub fn sun_moon_acceleration(
    r_sat_gcrf_m: &Vector3<f64>,
    sun_gcrf_m: &Vector3<f64>,
    moon_gcrf_m: &Vector3<f64>,
) -> Vector3<f64> {
    third_body_acceleration(r_sat_gcrf_m, sun_gcrf_m, GM_SUN_M3_S2)
        + third_body_acceleration(r_sat_gcrf_m, moon_gcrf_m, GM_MOON_M3_S2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j2_in_gcrf_with_the_pole_equals_j2_in_itrf() {
        // A frame rotated by 0.3 rad about x then 1.1 rad about z.
        let m = nalgebra::Rotation3::from_euler_angles(0.3, 0.0, 1.1).into_inner();
        let pole_gcrf = m.transpose() * Vector3::z();
        for r in [
            Vector3::new(7.0e6, 1.0e5, -2.0e5),
            Vector3::new(-1.0e6, 3.0e6, 6.2e6),
        ] {
            let itrf = m.transpose() * point_mass_j2_acceleration_itrf(&(m * r));
            let gcrf = point_mass_j2_acceleration_gcrf(&r, &pole_gcrf);
            assert!((itrf - gcrf).norm() < 1e-14 * itrf.norm(), "{itrf} {gcrf}");
        }
    }
}
