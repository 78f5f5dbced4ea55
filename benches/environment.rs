//! One full environment evaluation, and each model alone.
//!
//! `cargo bench --bench environment`

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector3;
use sail_env::{
    atmosphere, ephemeris, evaluate, frames, gravity, magnetic, EarthGravity, Epoch, Geodetic,
    Position, Query, ShadowFraction, SpaceWeather,
};
use std::hint::black_box;

fn environment(c: &mut Criterion) {
    let epoch = Epoch::from_utc_str("2024-07-11T02:00:00Z").unwrap();
    let r_gcrf = Vector3::new(6_518_259.5, -2_479_492.8, 1_206_388.2);
    let r_itrf = frames::gcrf_to_itrf(&epoch) * r_gcrf;
    let geodetic = Geodetic::from_itrf(&r_itrf);
    let space_weather = SpaceWeather::new(213.6, 210.3, 6.0).unwrap();
    let sun = ephemeris::sun_position_gcrf(&epoch);
    let moon = ephemeris::moon_position_gcrf(&epoch);
    let table = frames::PrecessionNutationTable::new(epoch, 86_400.0, 3_600.0);

    let mut query = Query::new(epoch, Position::Gcrf(r_gcrf));
    query.space_weather = Some(space_weather);
    c.bench_function("evaluate (all models, exact frames)", |b| {
        b.iter(|| evaluate(black_box(&query)).unwrap())
    });
    c.bench_function("gcrf_to_itrf (IAU 2006/2000A series)", |b| {
        b.iter(|| frames::gcrf_to_itrf(black_box(&epoch)))
    });
    c.bench_function("gcrf_to_itrf (tabulated Q, exact ERA)", |b| {
        b.iter(|| table.gcrf_to_itrf_at(black_box(1234.5)))
    });
    c.bench_function("geodetic from ITRF", |b| {
        b.iter(|| Geodetic::from_itrf(black_box(&r_itrf)))
    });
    for degree in [8, 20] {
        let field = EarthGravity::new(degree).unwrap();
        c.bench_function(&format!("EGM2008 degree {degree}"), |b| {
            b.iter(|| field.acceleration_itrf(black_box(&r_itrf)))
        });
    }
    c.bench_function("third body (Sun + Moon)", |b| {
        b.iter(|| gravity::sun_moon_acceleration(black_box(&r_gcrf), &sun, &moon))
    });
    c.bench_function("Sun position", |b| {
        b.iter(|| ephemeris::sun_position_gcrf(black_box(&epoch)))
    });
    c.bench_function("Moon position (Meeus 47)", |b| {
        b.iter(|| ephemeris::moon_position_gcrf(black_box(&epoch)))
    });
    c.bench_function("shadow (Earth and Moon)", |b| {
        b.iter(|| ShadowFraction::new(black_box(&r_gcrf), &sun, &moon))
    });
    c.bench_function("NRLMSISE-00 gtd7d", |b| {
        b.iter(|| atmosphere::density_kg_m3(black_box(&epoch), &geodetic, &space_weather))
    });
    c.bench_function("space weather lookup", |b| {
        b.iter(|| SpaceWeather::historical(black_box(&epoch)).unwrap())
    });
    c.bench_function("WMM (two days, interpolated)", |b| {
        let later = epoch.plus_seconds(1800.0);
        b.iter(|| magnetic::field_ned_t(black_box(&later), &geodetic).unwrap())
    });
}

criterion_group!(benches, environment);
criterion_main!(benches);
