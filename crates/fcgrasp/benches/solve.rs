//! Criterion benchmark of `solve` (3 fingers, population 100, 100 generations) on
//! regular polygons of 4, 10, 100 and 1000 edges, and of how its time grows with
//! fingers, population and generations; `solve_one_thread` times the default run on
//! the two decagons (regular, and squashed to aspect 0.7) on one thread, with edges
//! 4 to 10,000 and fingers 2 to 16; `nguyen_grasps` the 32-gon.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fcgrasp::synth::{Evaluation, GaConfig};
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

/// The regular `n`-gon with its y coordinates scaled by `aspect`.
fn squashed(n: usize, aspect: f64) -> Polygon {
    let v: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), aspect * a.sin()]
        })
        .collect();
    Polygon::new(&v).expect("a squashed regular polygon is valid")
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

/// The default run on one thread (`Evaluation::Sequential`, as `threads=1` from
/// Python): the two decagons, then edges 4 to 10,000 and fingers 2 to 16.
fn bench_one_thread(c: &mut Criterion) {
    let one = Control::default().with_evaluation(Evaluation::Sequential);
    let mut group = c.benchmark_group("solve_one_thread");
    for (name, polygon) in [("decagon", regular(10)), ("decagon_0.7", squashed(10, 0.7))] {
        let opts = options(3, 100, 100);
        group.bench_with_input(BenchmarkId::from_parameter(name), &polygon, |b, p| {
            b.iter(|| solve(black_box(p), &opts, &one).expect("valid options"))
        });
    }
    for n in [4, 10, 100, 1000, 10_000] {
        let polygon = regular(n);
        let opts = options(3, 100, 100);
        group.bench_with_input(BenchmarkId::new("edges", n), &polygon, |b, p| {
            b.iter(|| solve(black_box(p), &opts, &one).expect("valid options"))
        });
    }
    let polygon = regular(10);
    for fingers in [2, 3, 4, 6, 8, 12, 16] {
        let opts = options(fingers, 100, 100);
        group.bench_with_input(BenchmarkId::new("fingers", fingers), &opts, |b, o| {
            b.iter(|| solve(black_box(&polygon), o, &one).expect("valid options"))
        });
    }
    group.finish();
}

/// Nguyen's construction on every edge quadruple of the regular 32-gon (35,960
/// quadruples, 107,880 pairings), on rayon's pool.
fn bench_nguyen(c: &mut Criterion) {
    let polygon = regular(32);
    let mut group = c.benchmark_group("nguyen_grasps");
    group.sample_size(10);
    group.bench_function("32", |b| {
        b.iter(|| fcgrasp::nguyen::nguyen_grasps(black_box(&polygon), None))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3)).warm_up_time(Duration::from_millis(500));
    targets = bench_edges, bench_scaling, bench_limits, bench_one_thread, bench_nguyen
}
criterion_main!(benches);
