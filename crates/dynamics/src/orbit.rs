//! Two-body helpers: the initial state from Keplerian elements, and a short Kepler
//! prediction used to place the slow environment updates ahead of the spacecraft.

use crate::scenario::Orbit;
use nalgebra::Vector3;

/// Position and velocity (m, m/s) from osculating Keplerian elements.
pub fn state_from_elements(o: &Orbit, gm_m3_s2: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (a, e) = (o.semi_major_axis_m, o.eccentricity);
    let (i, raan, argp, nu) = (
        o.inclination_deg.to_radians(),
        o.raan_deg.to_radians(),
        o.arg_periapsis_deg.to_radians(),
        o.true_anomaly_deg.to_radians(),
    );
    let p = a * (1.0 - e * e);
    let r = p / (1.0 + e * nu.cos());
    let r_pf = Vector3::new(r * nu.cos(), r * nu.sin(), 0.0);
    let v_pf = Vector3::new(-nu.sin(), e + nu.cos(), 0.0) * (gm_m3_s2 / p).sqrt();
    let rotation = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), raan)
        * nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), i)
        * nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), argp);
    (rotation * r_pf, rotation * v_pf)
}

/// Mean motion of an orbit, rad/s.
pub fn mean_motion_rad_s(semi_major_axis_m: f64, gm_m3_s2: f64) -> f64 {
    (gm_m3_s2 / semi_major_axis_m.powi(3)).sqrt()
}

/// The osculating semi-major axis of (r, v) by vis-viva, m, or `None` if the orbit is not
/// an ellipse.
pub fn semi_major_axis_m(r: &Vector3<f64>, v: &Vector3<f64>, gm_m3_s2: f64) -> Option<f64> {
    let a = 1.0 / (2.0 / r.norm() - v.norm_squared() / gm_m3_s2);
    (a > 0.0).then_some(a)
}

/// Two-body position `dt_s` after (r0, v0), by the f and g functions in the eccentric
/// anomaly change (valid for ellipses of any eccentricity, circular included).
pub fn kepler_position(
    r0: &Vector3<f64>,
    v0: &Vector3<f64>,
    dt_s: f64,
    gm_m3_s2: f64,
) -> Vector3<f64> {
    let Some(a) = semi_major_axis_m(r0, v0, gm_m3_s2) else {
        return r0 + v0 * dt_s;
    };
    let r0_norm = r0.norm();
    let n = (gm_m3_s2 / (a * a * a)).sqrt();
    let sigma = r0.dot(v0) / (gm_m3_s2 * a).sqrt(); // e sin E0
    let c = 1.0 - r0_norm / a; // e cos E0
    let mean = n * dt_s;
    let mut de = mean;
    for _ in 0..20 {
        let (s, co) = de.sin_cos();
        let f = de - c * s + sigma * (1.0 - co) - mean;
        let df = 1.0 - c * co + sigma * s;
        let delta = f / df;
        de -= delta;
        if delta.abs() < 1e-14 {
            break;
        }
    }
    let f = 1.0 - a / r0_norm * (1.0 - de.cos());
    let g = dt_s + (de.sin() - de) / n;
    r0 * f + v0 * g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prediction_of_a_full_period_returns_to_the_start() {
        let gm = 3.986004415e14;
        let o = Orbit {
            semi_major_axis_m: 7_078_140.0,
            eccentricity: 0.05,
            inclination_deg: 98.0,
            raan_deg: 22.0,
            arg_periapsis_deg: 30.0,
            true_anomaly_deg: 10.0,
        };
        let (r, v) = state_from_elements(&o, gm);
        let period = std::f64::consts::TAU / mean_motion_rad_s(o.semi_major_axis_m, gm);
        assert!((kepler_position(&r, &v, period, gm) - r).norm() < 1e-3);
        // Against a fine RK4 of the two-body problem over 300 s.
        let (mut y_r, mut y_v) = (r, v);
        let h = 0.1;
        let acc = |p: &Vector3<f64>| -p * (gm / p.norm().powi(3));
        for _ in 0..3000 {
            let (k1r, k1v) = (y_v, acc(&y_r));
            let (k2r, k2v) = (y_v + k1v * (h / 2.0), acc(&(y_r + k1r * (h / 2.0))));
            let (k3r, k3v) = (y_v + k2v * (h / 2.0), acc(&(y_r + k2r * (h / 2.0))));
            let (k4r, k4v) = (y_v + k3v * h, acc(&(y_r + k3r * h)));
            y_r += (k1r + k2r * 2.0 + k3r * 2.0 + k4r) * (h / 6.0);
            y_v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        }
        assert!((kepler_position(&r, &v, 300.0, gm) - y_r).norm() < 1e-4);
    }
}
