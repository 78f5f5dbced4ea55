//! Dual-cone (umbra/penumbra) shadow: the fraction of the solar disk a satellite sees
//! past the Earth and the Moon (the eclipse factor that scales the SRP of Eqs. 5–8).

use nalgebra::Vector3;
use std::f64::consts::PI;

/// Solar radius, metres (IAU nominal 6.957e8 m, rounded as in Montenbruck & Gill).
pub const SUN_RADIUS_M: f64 = 6.96e8;
/// Earth radius used for the shadow cone (a sphere of the WGS-84 equatorial radius).
pub const EARTH_SHADOW_RADIUS_M: f64 = 6_378_137.0;
/// Moon's mean radius, metres.
pub const MOON_RADIUS_M: f64 = 1_737_400.0;

/// The fraction of the Sun's disk not hidden by one spherical occulting body, seen from
/// the satellite: 1 in full Sun, 0 in the umbra, between in the penumbra (or annular).
///
/// Montenbruck & Gill, *Satellite Orbits* §3.4.2: with `a` and `b` the apparent radii of
/// the Sun and the body and `c` their apparent separation, the hidden part is the area
/// where two disks of radii `a` and `b`, `c` apart, overlap.
#[inline]
pub fn visible_fraction(
    r_sat_m: &Vector3<f64>,
    r_sun_m: &Vector3<f64>,
    r_body_m: &Vector3<f64>,
    body_radius_m: f64,
) -> f64 {
    let to_sun = r_sun_m - r_sat_m;
    let to_body = r_body_m - r_sat_m;
    let body_distance_sq = to_body.norm_squared();
    if body_distance_sq <= body_radius_m * body_radius_m {
        // Inside the body: no light at all.
        return 0.0;
    }
    // The body more than 90° from the Sun cannot reach the solar disk, unless the
    // satellite is so close to it that its disk spans nearly a hemisphere.
    if to_sun.dot(&to_body) <= 0.0 && body_distance_sq > (1.01 * body_radius_m).powi(2) {
        return 1.0;
    }
    let (sun_distance, body_distance) = (to_sun.norm(), body_distance_sq.sqrt());
    // Apart by more than the sum of the radii, cos c < cos(a + b): full Sun, decided
    // without the inverse functions below.
    let (sin_a, sin_b) = (
        (SUN_RADIUS_M / sun_distance).min(1.0),
        body_radius_m / body_distance,
    );
    let cos_c = (to_sun.dot(&to_body) / (sun_distance * body_distance)).clamp(-1.0, 1.0);
    let cos_sum = (1.0 - sin_a * sin_a).sqrt() * (1.0 - sin_b * sin_b).sqrt() - sin_a * sin_b;
    if cos_c < cos_sum {
        return 1.0;
    }
    let (a, b, c) = (sin_a.asin(), sin_b.asin(), cos_c.acos());
    // A body farther than the Sun cannot shade it.
    if a + b <= c || body_distance >= sun_distance {
        1.0
    } else if c <= b - a {
        0.0
    } else if c <= a - b {
        1.0 - (b * b) / (a * a)
    } else {
        let x = (c * c + a * a - b * b) / (2.0 * c);
        let y = (a * a - x * x).max(0.0).sqrt();
        let hidden = a * a * (x / a).clamp(-1.0, 1.0).acos()
            + b * b * ((c - x) / b).clamp(-1.0, 1.0).acos()
            - c * y;
        (1.0 - hidden / (PI * a * a)).clamp(0.0, 1.0)
    }
}

/// The shadow fractions from the Earth and the Moon, and their product (the one the SRP
/// is scaled by; 1 = full Sun).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowFraction {
    /// Fraction of the disk visible past the Earth.
    pub earth: f64,
    /// Fraction of the disk visible past the Moon.
    pub moon: f64,
}

impl ShadowFraction {
    /// Both fractions for a satellite, Sun and Moon in one geocentric frame (metres).
    #[inline]
    pub fn new(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>, r_moon_m: &Vector3<f64>) -> Self {
        Self {
            moon: visible_fraction(r_sat_m, r_sun_m, r_moon_m, MOON_RADIUS_M),
            ..Self::earth_only(r_sat_m, r_sun_m)
        }
    }

    /// The Earth's fraction, with the Moon's 1: for a satellite that
    /// [`moon_cannot_shade`] puts out of the Moon's reach.
    #[inline]
    pub fn earth_only(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>) -> Self {
        Self {
            earth: visible_fraction(r_sat_m, r_sun_m, &Vector3::zeros(), EARTH_SHADOW_RADIUS_M),
            moon: 1.0,
        }
    }

    /// The combined fraction: the Earth's times the Moon's.
    #[inline]
    pub fn total(&self) -> f64 {
        self.earth * self.moon
    }
}

/// Whether the Moon cannot hide any of the Sun from anywhere within `radius_m` of the
/// Earth's centre (Sun and Moon geocentric, m): their geocentric separation exceeds the
/// largest apparent radii of the two disks, plus the largest parallax of each (seen from
/// up to `radius_m` off the centre, a body at distance d moves by at most asin(radius/d)),
/// plus `margin_rad`. [`visible_fraction`] then says 1 for the Moon, so a caller that
/// knows this for a stretch of orbit can skip it ([`ShadowFraction::earth_only`]).
///
/// Decided without inverse functions, on the safe side: asin x ≤ x/√(1 − x²), and the
/// separation exceeds a sum T when its cosine is below 1 − T²/2 (≤ cos T).
pub fn moon_cannot_shade(
    r_sun_m: &Vector3<f64>,
    r_moon_m: &Vector3<f64>,
    radius_m: f64,
    margin_rad: f64,
) -> bool {
    let (sun, moon) = (r_sun_m.norm(), r_moon_m.norm());
    if radius_m >= 0.5 * moon {
        return false;
    }
    let asin_bound = |x: f64| x / (1.0 - x * x).sqrt();
    let reach_rad = asin_bound(radius_m / moon)
        + asin_bound(radius_m / sun)
        + asin_bound(SUN_RADIUS_M / (sun - radius_m))
        + asin_bound(MOON_RADIUS_M / (moon - radius_m))
        + margin_rad;
    reach_rad < 1.0 && r_sun_m.dot(r_moon_m) < (1.0 - 0.5 * reach_rad * reach_rad) * sun * moon
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where `moon_cannot_shade` says so, the Moon shades nothing from anywhere in reach
    /// (`visible_fraction` says 1 at 2,000 points on 7 shells of the ball, at every
    /// separation cleared); it says so from the separation the geometry allows on (to
    /// 2e-5 rad), not before, and not at an eclipse.
    #[test]
    fn moon_cannot_shade_is_never_wrong() {
        let sun = Vector3::new(1.496e11, 0.0, 0.0);
        let moon_distance = 3.63e8; // perigee: the largest disk and parallax
        let reach_m = 7.2e6;
        let moon_at =
            |separation: f64| Vector3::new(separation.cos(), separation.sin(), 0.0) * moon_distance;
        let cleared = |separations: &mut dyn Iterator<Item = f64>| -> Vec<f64> {
            separations
                .filter(|&separation| moon_cannot_shade(&sun, &moon_at(separation), reach_m, 0.0))
                .collect()
        };
        let coarse = cleared(&mut (0..=200).map(|k| k as f64 * 1e-3));
        for &separation in &coarse {
            for j in 0..2_000 {
                let (u, v) = (j as f64 * 0.7311, j as f64 * 1.917);
                let sat = Vector3::new(u.cos() * v.sin(), u.sin() * v.sin(), v.cos())
                    * (reach_m * (j % 7 + 1) as f64 / 7.0);
                let moon_fraction =
                    visible_fraction(&sat, &sun, &moon_at(separation), MOON_RADIUS_M);
                assert_eq!(
                    moon_fraction, 1.0,
                    "separation {separation}, satellite {sat}"
                );
            }
        }
        // By hand: disks asin(6.96e8 / (1.496e11 − 7.2e6)) + asin(1.7374e6 / (3.63e8 −
        // 7.2e6)) = 0.0095357, parallaxes asin(7.2e6 / 3.63e8) + asin(7.2e6 / 1.496e11) =
        // 0.0198841: 0.0294199 rad (0.0294226 with the bound on asin), so the
        // separations 0.030 to 0.200 are cleared, and on a 1e-5 grid the first is 0.02943.
        assert_eq!(coarse.len(), 171);
        let fine = cleared(&mut (0..=100).map(|k| 0.029 + k as f64 * 1e-5));
        assert!(
            (fine[0] - 0.02943).abs() < 5e-6,
            "first cleared at {}",
            fine[0]
        );
        // The margin adds to the reach; a reach beyond half the Moon's distance clears
        // nothing; an eclipse is never cleared.
        assert!(!moon_cannot_shade(&sun, &moon_at(0.035), reach_m, 0.01));
        assert!(moon_cannot_shade(&sun, &moon_at(0.040), reach_m, 0.01));
        assert!(!moon_cannot_shade(
            &sun,
            &moon_at(1.0),
            0.5 * moon_distance,
            0.0
        ));
        assert!(!moon_cannot_shade(&sun, &moon_at(0.0), reach_m, 0.0));
        // From the edge of the reach, just below the separation where clearing begins,
        // the Moon does shade part of the disk: the bound is not loose by much.
        let separation: f64 = 0.0294 - 0.0005;
        let sat = Vector3::new(-separation.sin(), separation.cos(), 0.0) * reach_m;
        assert!(visible_fraction(&sat, &sun, &moon_at(separation), MOON_RADIUS_M) < 1.0);
    }
}
