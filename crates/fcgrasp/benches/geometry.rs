//! Benchmarks of polygon construction (validation, mass properties, projection index) on regular polygons, combs and spirals of 1,000 to 10,000 vertices.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use fcgrasp::Polygon;
use std::f64::consts::TAU;
use std::hint::black_box;

/// The regular `n`-gon inscribed in the unit circle.
fn regular(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect()
}

/// A comb of `n` vertices whose long teeth all cross one vertical line: the worst
/// case of a sweep over x-extents.
fn comb(n: usize) -> Vec<[f64; 2]> {
    let teeth = (n - 2) / 4;
    let mut v = vec![[0.0, 0.0]];
    for k in 0..teeth {
        let y = 2.0 * k as f64;
        v.extend([[100.0, y], [100.0, y + 1.0], [1.0, y + 1.0], [1.0, y + 2.0]]);
    }
    v.push([0.0, 2.0 * teeth as f64]);
    v
}

/// A two-armed spiral strip of `n` vertices: the outer arm in, the inner arm back out.
fn spiral(n: usize) -> Vec<[f64; 2]> {
    let half = n / 2;
    let turns = 10.0;
    let arm = |i: usize, offset: f64| {
        let a = TAU * turns * i as f64 / half as f64;
        let r = 1.0 + a + offset;
        [r * a.cos(), r * a.sin()]
    };
    let mut v: Vec<[f64; 2]> = (0..half).map(|i| arm(i, 0.0)).collect();
    v.extend((0..half).rev().map(|i| arm(i, 2.0)));
    v
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("polygon_new");
    for n in [1_000usize, 10_000] {
        for (name, vertices) in [
            ("regular", regular(n)),
            ("comb", comb(n)),
            ("spiral", spiral(n)),
        ] {
            assert!(Polygon::new(&vertices).is_ok(), "{name} {n} is simple");
            group.throughput(Throughput::Elements(vertices.len() as u64));
            group.bench_with_input(BenchmarkId::new(name, n), &vertices, |b, v| {
                b.iter(|| Polygon::new(black_box(v)))
            });
        }
    }
    group.finish();
}

criterion_group!(geometry, benches);
criterion_main!(geometry);
