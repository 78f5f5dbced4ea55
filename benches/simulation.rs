//! A 7-day Model B run at 30 s (the speed target: under 50 ms on one core), on
//! the default (`fast`) environment path and on the `exact` one.
//!
//! `cargo bench --bench simulation`

use criterion::{criterion_group, criterion_main, Criterion};
use sail_dynamics::scenario::Fidelity;
use sail_dynamics::{run, MetricsObserver, Scenario};
use std::hint::black_box;
use std::time::Duration;

fn one_run(s: &Scenario) -> usize {
    let mut metrics = MetricsObserver::new(s);
    run(s, &mut metrics).unwrap();
    metrics.finish().offloads.len()
}

fn simulation(c: &mut Criterion) {
    let model_b = Scenario::preset("paper-model-b").unwrap();
    let mut group = c.benchmark_group("paper-model-b 7 days at 30 s");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(10));
    group.bench_function("fast environment (default)", |b| {
        b.iter(|| one_run(black_box(&model_b)))
    });
    let mut exact = model_b.clone();
    exact.environment.fidelity = Fidelity::Exact;
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(60));
    group.bench_function("exact environment", |b| {
        b.iter(|| one_run(black_box(&exact)))
    });
    group.finish();
}

criterion_group!(benches, simulation);
criterion_main!(benches);
