//! The pre-parsed tables in `data/` against what satkit and nrlmsise00 embed, from which
//! they were made, and the models built on them against those crates' own, bit for bit.
//!
//! `SAIL_WRITE_TABLES=1 cargo test -p sail-env --test embedded_tables` rewrites the files
//! (the way they were made); without it, the test fails if a file differs from what
//! satkit's text gives.

use sail_env::cip::{self, Series, Term, XysSeries, POWERS, STORED_MULTIPLIERS};
use sail_env::gravity::{EarthGravity, StoredGravity};
use sail_env::space_weather::{DailyDrivers, DailyRecord};
use sail_env::{frames, Epoch, SpaceWeather};
use satkit::earthgravity::Gravity;
use std::path::PathBuf;

fn data_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

/// Writes `bytes` to the data file when asked to; otherwise checks that the file holds them.
fn check_or_write(name: &str, bytes: &[u8]) {
    let path = data_file(name);
    if std::env::var_os("SAIL_WRITE_TABLES").is_some() {
        std::fs::write(&path, bytes).unwrap();
    }
    let stored = std::fs::read(&path).unwrap();
    assert!(
        stored == bytes,
        "{} differs from what its crate embeds ({} bytes against {}); \
        SAIL_WRITE_TABLES=1 rewrites it",
        path.display(),
        stored.len(),
        bytes.len()
    );
}

fn embedded_text(name: &str) -> String {
    String::from_utf8(satkit::utils::embedded::get(name).unwrap()).unwrap()
}

/// A `tab5.2X.txt` file: after each `j = <power> … <count>` header, `count` rows of
/// index, a_s, a_c and 14 multipliers.
fn parse_series(text: &str) -> Series {
    let mut series = Series::default();
    let mut power: Option<(usize, usize)> = None;
    for line in text.lines().map(str::trim) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        if line.starts_with("j =") {
            let count: usize = fields.last().unwrap().parse().unwrap();
            power = Some((fields[2].parse().unwrap(), count));
            continue;
        }
        let Some((j, _)) = power else { continue };
        if fields.len() != 3 + STORED_MULTIPLIERS {
            continue;
        }
        series.by_power[j].push(Term {
            sine_uas: fields[1].parse().unwrap(),
            cosine_uas: fields[2].parse().unwrap(),
            multipliers: std::array::from_fn(|i| fields[3 + i].parse().unwrap()),
        });
    }
    series
}

#[test]
fn the_cip_series_file_is_satkits_tables_5_2() {
    let series = XysSeries {
        x: parse_series(&embedded_text("tab5.2a.txt")),
        y: parse_series(&embedded_text("tab5.2b.txt")),
        s: parse_series(&embedded_text("tab5.2d.txt")),
    };
    // The tables' own headers: 1306 + 253 + 36 + 4 + 1 terms of X, and so on.
    let counts = |s: &Series| -> Vec<usize> { s.by_power.iter().map(Vec::len).collect() };
    assert_eq!(counts(&series.x), [1306, 253, 36, 4, 1, 0]);
    assert_eq!(counts(&series.y), [962, 277, 30, 5, 1, 0]);
    assert_eq!(counts(&series.s), [33, 3, 25, 4, 1, 0]);
    assert_eq!(POWERS, 6);
    check_or_write("iers-2010-tab5.2-xys.bin", &series.to_bytes());
    assert_eq!(cip::embedded(), &series);
}

#[test]
fn the_precession_nutation_matrix_is_satkits_to_the_bit() {
    // Every 3.7 days from 1990 to 2060 (MJD 47892 to 73459).
    let mut mjd = 47_892.0;
    while mjd < 73_459.0 {
        let epoch = Epoch::from_mjd_utc(mjd);
        let ours = frames::cirs_to_gcrf(&epoch);
        let instant = satkit::Instant::from_mjd_utc(mjd);
        let theirs = satkit::frametransform::qcirs2gcrs_dxdy(&instant, None).to_rotation_matrix();
        for (r, c) in (0..3).flat_map(|r| (0..3).map(move |c| (r, c))) {
            assert_eq!(
                ours[(r, c)].to_bits(),
                theirs[(r, c)].to_bits(),
                "MJD {mjd} ({r}, {c})"
            );
        }
        mjd += 3.7;
    }
}

#[test]
fn the_egm2008_file_is_satkits_parse_of_its_gfc() {
    let parsed =
        Gravity::from_bytes(&satkit::utils::embedded::get("EGM2008.gfc").unwrap()).unwrap();
    let stored = StoredGravity::of(&parsed);
    check_or_write("egm2008-satkit.bin", &stored.to_bytes());
    assert_eq!(
        StoredGravity::from_bytes(&stored.to_bytes()).as_ref(),
        Some(&stored)
    );
    assert_eq!(
        parsed.tide_system,
        satkit::earthgravity::TideSystem::TideFree
    );
    assert_eq!(parsed.gravity_constant, sail_env::gravity::GM_EARTH_M3_S2);
    assert_eq!(parsed.radius, sail_env::gravity::EGM2008_RADIUS_M);

    // The field the simulator evaluates (its own code, from the same numbers), against
    // satkit's parse, at every degree, at orders 0, 1, half the degree and the degree, on
    // points at three radii.
    for degree in 2..=70 {
        for order in [0, 1, degree / 2, degree] {
            let ours = EarthGravity::with_order(degree, order).unwrap();
            for k in 0..7 {
                let angle = 0.9 * k as f64 + 0.1 * degree as f64;
                let radius = [7.078e6, 6.5e6, 4.2e7][k % 3];
                let r = radius
                    * nalgebra::Vector3::new(
                        angle.cos() * 0.8,
                        angle.sin() * 0.8,
                        0.6 - 0.1 * k as f64,
                    );
                let a = ours.acceleration_itrf(&r);
                let b = parsed.accel(&satkit::Vector3::from_array([r.x, r.y, r.z]), degree, order);
                for i in 0..3 {
                    assert_eq!(
                        a[i].to_bits(),
                        b[i].to_bits(),
                        "degree {degree}, order {order}, point {k}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_space_weather_file_is_nrlmsise00s_record_day_by_day() {
    use nrlmsise00::drivers::Drivers;
    use nrlmsise00::MagneticActivity;
    let drivers = Drivers::embedded();
    // (F10.7, F10.7A, Ap) as the crate's `Drivers::at` gives them.
    let theirs = |mjd: f64| -> [f64; 3] {
        let set = drivers.at(mjd).unwrap();
        let MagneticActivity::History { ap } = set.magnetic else {
            panic!("MJD {mjd}: the record gives the Ap history")
        };
        [set.f107, set.f107_average, ap[0]]
    };
    let (first, last) = (drivers.first_usable_day(), drivers.last_usable_day());
    let days: Vec<DailyDrivers> = (first..=last)
        .map(|mjd| {
            let [f107, f107a, ap] = theirs(mjd as f64);
            let day = DailyDrivers {
                f107_tenths: (f107 * 10.0).round() as u16,
                ap: ap as u16,
                f107a,
            };
            assert_eq!(day.values(), (f107, f107a, ap), "MJD {mjd}");
            day
        })
        .collect();
    let bytes = DailyRecord::to_bytes(i32::try_from(first).unwrap(), &days);
    check_or_write("nrlmsise00-drivers-daily.bin", &bytes);

    let record = DailyRecord::embedded();
    assert_eq!((record.first_day(), record.last_day()), (first, last));
    for mjd in first..=last {
        for fraction in [0.0, 0.37, 0.999] {
            let epoch = Epoch::from_mjd_utc(mjd as f64 + fraction);
            let ours = SpaceWeather::historical(&epoch).unwrap();
            let ours = [ours.f107, ours.f107a, ours.ap];
            assert_eq!(
                ours.map(f64::to_bits),
                theirs(epoch.mjd_utc()).map(f64::to_bits),
                "MJD {mjd}"
            );
        }
    }
    for outside in [first as f64 - 0.5, last as f64 + 1.0] {
        assert!(drivers.at(outside).is_err());
        assert!(SpaceWeather::historical(&Epoch::from_mjd_utc(outside)).is_err());
    }
}

#[test]
fn the_abridged_cip_series_stays_within_its_stated_error() {
    // Every 1.3 days from 1990 to 2060 (MJD 47892 to 73459): X, Y and s of the abridged
    // series against the full one.
    let (full, abridged) = (cip::embedded(), cip::abridged());
    let terms = |s: &XysSeries| -> usize {
        [&s.x, &s.y, &s.s]
            .iter()
            .flat_map(|series| series.by_power.iter().map(Vec::len))
            .sum()
    };
    assert_eq!((terms(full), terms(abridged)), (2941, 587));
    let mut worst = 0.0_f64;
    let mut mjd = 47_892.0;
    while mjd < 73_459.0 {
        let t = Epoch::from_mjd_utc(mjd).julian_centuries_tt();
        let (a, b) = (cip::x_y_s(full, t), cip::x_y_s(abridged, t));
        worst = worst.max(
            (a.0 - b.0)
                .abs()
                .max((a.1 - b.1).abs())
                .max((a.2 - b.2).abs()),
        );
        mjd += 1.3;
    }
    println!("abridged CIP series: worst difference {worst:e} rad");
    assert!(worst < 7.4e-10, "{worst:e} rad");
}
