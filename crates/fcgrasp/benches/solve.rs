//! Criterion benchmark of `solve` (3 fingers, population 100, 100 generations) on
//! regular polygons of 4, 10, 100 and 1000 edges, and of how its time grows with
//! fingers, population and generations.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fcgrasp::synth::GaConfig;
use fcgrasp::{solve, Control, Polygon, SolveSettings};
use std::hint::black_box;
use std::time::Duration;

fn regular(n: usize) -> Polygon {
    let v: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&v).expect("a regular polygon is valid")
}

fn options(fingers: usize, population: usize, generations: usize) -> SolveSettings {
    SolveSettings {
        fingers,
        ga: GaConfig {
            population,
            generations,
            seed: 1,
            ..GaConfig::default()
        },
        ..SolveSettings::default()
    }
}

fn bench_edges(c: &mut Criterion) {
    let mut group = c.benchmark_group("solve_edges");
    for n in [4, 10, 100, 1000] {
        let polygon = regular(n);
        let opts = options(3, 100, 100);
        group.bench_with_input(BenchmarkId::from_parameter(n), &polygon, |b, p| {
            b.iter(|| solve(black_box(p), &opts, &Control::default()).expect("valid options"))
        });
    }
    group.finish();
}

fn bench_scaling(c: &mut Criterion) {
    let polygon = regular(10);
    let mut group = c.benchmark_group("solve_10gon");
    for fingers in [2, 3, 4, 6, 8] {
        let opts = options(fingers, 100, 100);
        group.bench_with_input(BenchmarkId::new("fingers", fingers), &opts, |b, o| {
            b.iter(|| solve(black_box(&polygon), o, &Control::default()).expect("valid options"))
        });
    }
    for population in [50, 200] {
        let opts = options(3, population, 100);
        group.bench_with_input(BenchmarkId::new("population", population), &opts, |b, o| {
            b.iter(|| solve(black_box(&polygon), o, &Control::default()).expect("valid options"))
        });
    }
    for generations in [50, 200] {
        let opts = options(3, 100, generations);
        group.bench_with_input(
            BenchmarkId::new("generations", generations),
            &opts,
            |b, o| {
                b.iter(|| {
                    solve(black_box(&polygon), o, &Control::default()).expect("valid options")
                })
            },
        );
    }
    group.finish();
}

/// The cost of the spacing and edge-margin limits and of the alternatives' archive,
/// on a 10-gon with the default 3 fingers.
fn bench_limits(c: &mut Criterion) {
    let polygon = regular(10);
    let mut group = c.benchmark_group("solve_limits");
    let off = SolveSettings {
        min_spacing: Some(0.0),
        edge_margin: Some(0.0),
        ..options(3, 100, 100)
    };
    let alternatives = SolveSettings {
        alternatives: 5,
        ..options(3, 100, 100)
    };
    for (name, opts) in [
        ("off", off),
        ("default", options(3, 100, 100)),
        ("alternatives_5", alternatives),
    ] {
        group.bench_with_input(BenchmarkId::from_parameter(name), &opts, |b, o| {
            b.iter(|| solve(black_box(&polygon), o, &Control::default()).expect("valid options"))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_millis(500));
    targets = bench_edges, bench_scaling, bench_limits
}
criterion_main!(benches);
