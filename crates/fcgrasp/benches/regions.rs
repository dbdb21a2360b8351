//! Criterion benchmarks of the independent contact regions and the robust quality.
//!
//! Setting: 3 fingers, `mu = 0.3`, a regular 10-gon of circumradius 1; the contact
//! regions of 64 fixed force-closure grasps (cycled, one per iteration), and the robust
//! quality of one grasp with 10^4 samples (position sigma 1 % of the perimeter,
//! `mu_sigma = 0.1`) on rayon's pool; and the uniform regions of a batch of 2,048 of
//! those grasps on rayon's pool.
//!
//! Run with `cargo bench -p fcgrasp --bench regions`; figures in `benches/README.md`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use fcgrasp::closure::is_force_closure;
use fcgrasp::quality::{contact_regions, robust_quality, RegionMode};
use fcgrasp::{primitive_wrenches, Contact, Polygon};
use rayon::prelude::*;

const MU: f64 = 0.3;

fn decagon() -> Polygon {
    let v: Vec<[f64; 2]> = (0..10)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 10.0;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&v).expect("a regular polygon is valid")
}

/// 64 force-closure 3-finger grasps from a fixed xorshift stream.
fn grasps(p: &Polygon) -> Vec<Vec<Contact>> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = Vec::new();
    while out.len() < 64 {
        let cs: Vec<Contact> = (0..3)
            .filter_map(|_| Contact::at_perimeter(p, next()).ok())
            .collect();
        if cs.len() == 3 && is_force_closure(&primitive_wrenches(p, &cs, MU)) {
            out.push(cs);
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let p = decagon();
    let set = grasps(&p);
    let mut group = c.benchmark_group("regions");
    group.measurement_time(Duration::from_secs(5));
    for (name, mode) in [
        ("uniform", RegionMode::Uniform),
        ("maximal", RegionMode::Maximal),
    ] {
        let mut i = 0;
        group.bench_function(format!("contact_regions_3_fingers_{name}"), |b| {
            b.iter(|| {
                i = (i + 1) % set.len();
                black_box(contact_regions(&p, &set[i], MU, mode, None).expect("valid"))
            })
        });
    }
    // A batch of 2,048 grasps (the 64 cycled) on rayon's pool, as the batched
    // Python call runs it: the time is per batch.
    let batch: Vec<&Vec<Contact>> = set.iter().cycle().take(2048).collect();
    group.bench_function("contact_regions_3_fingers_uniform_batch_2048", |b| {
        b.iter(|| {
            let out: Vec<_> = batch
                .par_iter()
                .map(|cs| contact_regions(&p, cs, MU, RegionMode::Uniform, None).expect("valid"))
                .collect();
            black_box(out)
        })
    });
    let sigma = 0.01 * p.perimeter();
    group.bench_function("robust_quality_3_fingers_10k_samples", |b| {
        b.iter(|| {
            black_box(robust_quality(&p, &set[0], MU, sigma, 0.1, 10_000, 1, None).expect("valid"))
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
