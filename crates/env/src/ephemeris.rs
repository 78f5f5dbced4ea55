//! Analytic Sun and Moon positions in GCRF (used for Eq. 1's third-body terms, the SRP
//! direction of Eqs. 6–8 and the shadow model).

use crate::time::Epoch;
use nalgebra::{Matrix3, Vector3};

/// Metres in one kilometre.
const M_PER_KM: f64 = 1e3;
/// Radians per arcsecond.
const RAD_PER_ARCSEC: f64 = std::f64::consts::PI / 648_000.0;

/// Geocentric position of the Sun in GCRF, metres.
///
/// This is the **apparent** direction without nutation: satkit's low-precision solar
/// theory (Meeus ch. 25 plus the largest VSOP87D terms, referred to the mean equinox of
/// date and precessed to GCRF) includes the annual aberration, which puts it 20.5″
/// (1e-4 rad) behind the geometric direction along the ecliptic. Against JPL DE440 the
/// longitude is within 3.6″ and the distance within 1600 km.
pub fn sun_position_gcrf(epoch: &Epoch) -> Vector3<f64> {
    let p = satkit::lpephem::sun::pos_gcrf(epoch.instant());
    Vector3::new(p[0], p[1], p[2])
}

/// Geocentric position of the Moon in GCRF, metres.
///
/// Meeus, *Astronomical Algorithms* (2nd ed.), ch. 47: the truncated ELP-2000/82 series
/// (Tables 47.A and 47.B), good to about 10″ in longitude, 4″ in latitude and a few km
/// in distance. The result is the geometric position referred to the mean ecliptic and
/// equinox of date; it is turned to the mean equator of date with the IAU 2006 mean
/// obliquity and precessed to GCRF with satkit's IAU 2006 precession.
pub fn moon_position_gcrf(epoch: &Epoch) -> Vector3<f64> {
    let t = epoch.julian_centuries_tdb();
    let (longitude_rad, latitude_rad, distance_m) = moon_ecliptic_of_date(t);
    let (sin_lat, cos_lat) = latitude_rad.sin_cos();
    let (sin_lon, cos_lon) = longitude_rad.sin_cos();
    let ecliptic = Vector3::new(cos_lat * cos_lon, cos_lat * sin_lon, sin_lat) * distance_m;
    let obliquity_rad = mean_obliquity_rad(t);
    let (sin_eps, cos_eps) = obliquity_rad.sin_cos();
    let ecliptic_to_equator = Matrix3::new(
        1.0, 0.0, 0.0, //
        0.0, cos_eps, -sin_eps, //
        0.0, sin_eps, cos_eps,
    );
    let mean_of_date = ecliptic_to_equator * ecliptic;
    let q = satkit::frametransform::qmod2gcrf(epoch.instant());
    let p = q * satkit::Vector3::from_array([mean_of_date.x, mean_of_date.y, mean_of_date.z]);
    Vector3::new(p[0], p[1], p[2])
}

/// IAU 2006 mean obliquity of the ecliptic, radians, at `t` Julian centuries (TT≈TDB).
fn mean_obliquity_rad(t: f64) -> f64 {
    let arcsec =
        84_381.406 + t * (-46.836_769 + t * (-0.000_183_1 + t * (0.002_003_40 + t * (-5.76e-7))));
    arcsec * RAD_PER_ARCSEC
}

/// One row of Meeus Table 47.A: multiples of D, M, M′, F, then Σl (1e-6 deg) and
/// Σr (1e-3 km).
type LongitudeDistanceTerm = (i8, i8, i8, i8, i32, i32);
/// One row of Meeus Table 47.B: multiples of D, M, M′, F, then Σb (1e-6 deg).
type LatitudeTerm = (i8, i8, i8, i8, i32);

#[rustfmt::skip]
const TABLE_47A: [LongitudeDistanceTerm; 60] = [
    (0, 0, 1, 0, 6_288_774, -20_905_355), (2, 0, -1, 0, 1_274_027, -3_699_111),
    (2, 0, 0, 0, 658_314, -2_955_968), (0, 0, 2, 0, 213_618, -569_925),
    (0, 1, 0, 0, -185_116, 48_888), (0, 0, 0, 2, -114_332, -3_149),
    (2, 0, -2, 0, 58_793, 246_158), (2, -1, -1, 0, 57_066, -152_138),
    (2, 0, 1, 0, 53_322, -170_733), (2, -1, 0, 0, 45_758, -204_586),
    (0, 1, -1, 0, -40_923, -129_620), (1, 0, 0, 0, -34_720, 108_743),
    (0, 1, 1, 0, -30_383, 104_755), (2, 0, 0, -2, 15_327, 10_321),
    (0, 0, 1, 2, -12_528, 0), (0, 0, 1, -2, 10_980, 79_661),
    (4, 0, -1, 0, 10_675, -34_782), (0, 0, 3, 0, 10_034, -23_210),
    (4, 0, -2, 0, 8_548, -21_636), (2, 1, -1, 0, -7_888, 24_208),
    (2, 1, 0, 0, -6_766, 30_824), (1, 0, -1, 0, -5_163, -8_379),
    (1, 1, 0, 0, 4_987, -16_675), (2, -1, 1, 0, 4_036, -12_831),
    (2, 0, 2, 0, 3_994, -10_445), (4, 0, 0, 0, 3_861, -11_650),
    (2, 0, -3, 0, 3_665, 14_403), (0, 1, -2, 0, -2_689, -7_003),
    (2, 0, -1, 2, -2_602, 0), (2, -1, -2, 0, 2_390, 10_056),
    (1, 0, 1, 0, -2_348, 6_322), (2, -2, 0, 0, 2_236, -9_884),
    (0, 1, 2, 0, -2_120, 5_751), (0, 2, 0, 0, -2_069, 0),
    (2, -2, -1, 0, 2_048, -4_950), (2, 0, 1, -2, -1_773, 4_130),
    (2, 0, 0, 2, -1_595, 0), (4, -1, -1, 0, 1_215, -3_958),
    (0, 0, 2, 2, -1_110, 0), (3, 0, -1, 0, -892, 3_258),
    (2, 1, 1, 0, -810, 2_616), (4, -1, -2, 0, 759, -1_897),
    (0, 2, -1, 0, -713, -2_117), (2, 2, -1, 0, -700, 2_354),
    (2, 1, -2, 0, 691, 0), (2, -1, 0, -2, 596, 0),
    (4, 0, 1, 0, 549, -1_423), (0, 0, 4, 0, 537, -1_117),
    (4, -1, 0, 0, 520, -1_571), (1, 0, -2, 0, -487, -1_739),
    (2, 1, 0, -2, -399, 0), (0, 0, 2, -2, -381, -4_421),
    (1, 1, 1, 0, 351, 0), (3, 0, -2, 0, -340, 0),
    (4, 0, -3, 0, 330, 0), (2, -1, 2, 0, 327, 0),
    (0, 2, 1, 0, -323, 1_165), (1, 1, -1, 0, 299, 0),
    (2, 0, 3, 0, 294, 0), (2, 0, -1, -2, 0, 8_752),
];

#[rustfmt::skip]
const TABLE_47B: [LatitudeTerm; 60] = [
    (0, 0, 0, 1, 5_128_122), (0, 0, 1, 1, 280_602), (0, 0, 1, -1, 277_693),
    (2, 0, 0, -1, 173_237), (2, 0, -1, 1, 55_413), (2, 0, -1, -1, 46_271),
    (2, 0, 0, 1, 32_573), (0, 0, 2, 1, 17_198), (2, 0, 1, -1, 9_266),
    (0, 0, 2, -1, 8_822), (2, -1, 0, -1, 8_216), (2, 0, -2, -1, 4_324),
    (2, 0, 1, 1, 4_200), (2, 1, 0, -1, -3_359), (2, -1, -1, 1, 2_463),
    (2, -1, 0, 1, 2_211), (2, -1, -1, -1, 2_065), (0, 1, -1, -1, -1_870),
    (4, 0, -1, -1, 1_828), (0, 1, 0, 1, -1_794), (0, 0, 0, 3, -1_749),
    (0, 1, -1, 1, -1_565), (1, 0, 0, 1, -1_491), (0, 1, 1, 1, -1_475),
    (0, 1, 1, -1, -1_410), (0, 1, 0, -1, -1_344), (1, 0, 0, -1, -1_335),
    (0, 0, 3, 1, 1_107), (4, 0, 0, -1, 1_021), (4, 0, -1, 1, 833),
    (0, 0, 1, -3, 777), (4, 0, -2, 1, 671), (2, 0, 0, -3, 607),
    (2, 0, 2, -1, 596), (2, -1, 1, -1, 491), (2, 0, -2, 1, -451),
    (0, 0, 3, -1, 439), (2, 0, 2, 1, 422), (2, 0, -3, -1, 421),
    (2, 1, -1, 1, -366), (2, 1, 0, 1, -351), (4, 0, 0, 1, 331),
    (2, -1, 1, 1, 315), (2, -2, 0, -1, 302), (0, 0, 1, 3, -283),
    (2, 1, 1, -1, -229), (1, 1, 0, -1, 223), (1, 1, 0, 1, 223),
    (0, 1, -2, -1, -220), (2, 1, -1, -1, -220), (1, 0, 1, 1, -185),
    (2, -1, -2, -1, 181), (0, 1, 2, 1, -177), (4, 0, -2, -1, 176),
    (4, -1, -1, -1, 166), (1, 0, 1, -1, -164), (4, 0, 1, -1, 132),
    (1, 0, -1, -1, -119), (4, -1, 0, -1, 115), (2, -2, 0, 1, 107),
];

/// Meeus ch. 47: (longitude, latitude, distance) of the Moon referred to the mean
/// ecliptic and equinox of date, radians and metres, at `t` Julian centuries of TDB.
fn moon_ecliptic_of_date(t: f64) -> (f64, f64, f64) {
    let deg = |d: f64| d.rem_euclid(360.0).to_radians();
    let poly = |c: [f64; 5]| c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
    // Eqs. 47.1–47.6.
    let mean_longitude = deg(poly([
        218.316_447_7,
        481_267.881_234_21,
        -0.001_578_6,
        1.0 / 538_841.0,
        -1.0 / 65_194_000.0,
    ]));
    let elongation = deg(poly([
        297.850_192_1,
        445_267.111_403_4,
        -0.001_881_9,
        1.0 / 545_868.0,
        -1.0 / 113_065_000.0,
    ]));
    let sun_anomaly = deg(poly([
        357.529_109_2,
        35_999.050_290_9,
        -0.000_153_6,
        1.0 / 24_490_000.0,
        0.0,
    ]));
    let moon_anomaly = deg(poly([
        134.963_396_4,
        477_198.867_505_5,
        0.008_741_4,
        1.0 / 69_699.0,
        -1.0 / 14_712_000.0,
    ]));
    let argument_of_latitude = deg(poly([
        93.272_095_0,
        483_202.017_523_3,
        -0.003_653_9,
        -1.0 / 3_526_000.0,
        1.0 / 863_310_000.0,
    ]));
    let eccentricity_factor = 1.0 - t * (0.002_516 + t * 0.000_007_4);
    let a1 = deg(119.75 + 131.849 * t);
    let a2 = deg(53.09 + 479_264.29 * t);
    let a3 = deg(313.45 + 481_266.484 * t);

    let argument = |d: i8, m: i8, mp: i8, f: i8| {
        f64::from(d) * elongation
            + f64::from(m) * sun_anomaly
            + f64::from(mp) * moon_anomaly
            + f64::from(f) * argument_of_latitude
    };
    let e_power = |m: i8| eccentricity_factor.powi(i32::from(m.unsigned_abs()));

    let (mut sum_l, mut sum_r) = (0.0, 0.0);
    for &(d, m, mp, f, l, r) in &TABLE_47A {
        let (sin_arg, cos_arg) = argument(d, m, mp, f).sin_cos();
        sum_l += f64::from(l) * e_power(m) * sin_arg;
        sum_r += f64::from(r) * e_power(m) * cos_arg;
    }
    let mut sum_b: f64 = TABLE_47B
        .iter()
        .map(|&(d, m, mp, f, b)| f64::from(b) * e_power(m) * argument(d, m, mp, f).sin())
        .sum();
    // The additive terms for Venus (A1), Jupiter (A2) and the flattening of the Earth.
    sum_l += 3958.0 * a1.sin()
        + 1962.0 * (mean_longitude - argument_of_latitude).sin()
        + 318.0 * a2.sin();
    sum_b += -2235.0 * mean_longitude.sin()
        + 382.0 * a3.sin()
        + 175.0 * (a1 - argument_of_latitude).sin()
        + 175.0 * (a1 + argument_of_latitude).sin()
        + 127.0 * (mean_longitude - moon_anomaly).sin()
        - 115.0 * (mean_longitude + moon_anomaly).sin();

    let longitude_rad = mean_longitude + (sum_l * 1e-6).to_radians();
    let latitude_rad = (sum_b * 1e-6).to_radians();
    let distance_m = (385_000.56 + sum_r * 1e-3) * M_PER_KM;
    (longitude_rad, latitude_rad, distance_m)
}
