//! Benchmarks of polygon construction (validation, mass properties, edge frames) on regular polygons, combs and spirals of 1,000 to 10,000 vertices, on two threads and on one, and its growth with the number of edges (4 to 30,000).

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
    // From 1,000 vertices the sweep runs beside the build on a helper thread; on a
    // worker of a pool (here one of one thread) the two halves run one after the other.
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a pool of one thread");
    for (group_name, pool) in [
        ("polygon_new", None),
        ("polygon_new_one_thread", Some(&one_thread)),
    ] {
        let mut group = c.benchmark_group(group_name);
        for n in [1_000usize, 10_000] {
            for (name, vertices) in [
                ("regular", regular(n)),
                ("comb", comb(n)),
                ("spiral", spiral(n)),
            ] {
                assert!(Polygon::new(&vertices).is_ok(), "{name} {n} is simple");
                group.throughput(Throughput::Elements(vertices.len() as u64));
                group.bench_with_input(BenchmarkId::new(name, n), &vertices, |b, v| match pool {
                    None => b.iter(|| Polygon::new(black_box(v))),
                    Some(pool) => pool.install(|| b.iter(|| Polygon::new(black_box(v)))),
                });
            }
        }
        group.finish();
    }
    // How the cost grows with the number of edges (per vertex: the throughput).
    let mut growth = c.benchmark_group("polygon_new_growth");
    for n in [4usize, 10, 100, 1_000, 10_000] {
        let vertices = regular(n);
        growth.throughput(Throughput::Elements(n as u64));
        growth.bench_with_input(BenchmarkId::new("regular", n), &vertices, |b, v| {
            b.iter(|| Polygon::new(black_box(v)))
        });
    }
    for n in [100usize, 3_000, 30_000] {
        let vertices = spiral(n);
        growth.throughput(Throughput::Elements(n as u64));
        growth.bench_with_input(BenchmarkId::new("spiral", n), &vertices, |b, v| {
            b.iter(|| Polygon::new(black_box(v)))
        });
    }
    growth.finish();
}

criterion_group!(geometry, benches);
criterion_main!(geometry);
