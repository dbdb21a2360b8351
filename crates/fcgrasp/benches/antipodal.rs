//! Every antipodal grasp region of regular polygons of 10, 100 and 1,000 edges.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fcgrasp::antipodal::{antipodal_grasps, AntipodalSettings};
use fcgrasp::Polygon;
use std::hint::black_box;

fn regular(n: usize) -> Polygon {
    let vertices: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&vertices).expect("a regular polygon is valid")
}

fn bench_antipodal(c: &mut Criterion) {
    let mut group = c.benchmark_group("antipodal_grasps");
    group.sample_size(10);
    for n in [10usize, 100, 1000] {
        let polygon = regular(n);
        let settings = AntipodalSettings::default();
        group.bench_with_input(BenchmarkId::new("regular", n), &polygon, |b, p| {
            b.iter(|| antipodal_grasps(black_box(p), &settings, None))
        });
        let limited = AntipodalSettings {
            max_opening: Some(1.99),
            ..AntipodalSettings::default()
        };
        group.bench_with_input(
            BenchmarkId::new("regular_max_opening", n),
            &polygon,
            |b, p| b.iter(|| antipodal_grasps(black_box(p), &limited, None)),
        );
    }
    group.finish();
}

criterion_group!(benches, bench_antipodal);
criterion_main!(benches);
