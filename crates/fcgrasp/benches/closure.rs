//! Criterion benchmarks of the per-grasp kernels: force closure, epsilon, the wrench
//! computation, boundary projection and the full analysis.
//!
//! Setting: 3 fingers, `mu = 0.3`, a fixed regular 10-gon of circumradius 1, and a
//! fixed set of 64 random grasps (random perimeter coordinates, seeded xorshift; no
//! `rand` dependency). Each timed iteration evaluates the *next* grasp of the set
//! (cycling), so the reported time is the time per test, averaged over a mix of
//! force-closure and non-force-closure grasps in a fixed order. The `fc` and `not_fc`
//! variants cycle over one kind only; the `4096` variants cycle over a set too large
//! for the branch predictor to learn (the first 64 grasps are the same), which is the
//! situation of a batch or of a GA population.
//!
//! Run with `cargo bench -p fcgrasp --bench closure` (about a minute); the targets and
//! the measured numbers are in `benches/README.md`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use fcgrasp::batch::{evaluate, evaluate_placed, Placements};
use fcgrasp::closure::{epsilon, is_equilibrium, is_force_closure, signed_epsilon};
use fcgrasp::grasp::contacts_at_points;
use fcgrasp::grasp::{push_primitive_wrenches, WrenchFrame};
use fcgrasp::quality::required_friction;
use fcgrasp::{analyze, primitive_wrenches, Contact, Polygon, QualitySettings};
use nalgebra::Vector3;

const MU: f64 = 0.3;
const FINGERS: usize = 3;
const GRASPS: usize = 64;
/// A second, larger set: 64 grasps cycled in a fixed order are few enough for the
/// branch predictor to learn the data-dependent early exits, 4096 are not.
const MANY_GRASPS: usize = 4096;

/// xorshift64*: a few lines of deterministic randomness, good enough for test data.
struct XorShift(u64);

impl XorShift {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        bits as f64 / (1u64 << 53) as f64
    }
}

/// One random grasp: its contacts, their points and its primitive wrenches.
struct Grasp {
    contacts: Vec<Contact>,
    points: Vec<[f64; 2]>,
    wrenches: Vec<Vector3<f64>>,
    force_closure: bool,
}

struct Fixture {
    polygon: Polygon,
    grasps: Vec<Grasp>,
}

fn regular_polygon(n: usize) -> Polygon {
    let vertices: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&vertices).expect("a regular polygon is valid")
}

fn fixture(count: usize) -> Fixture {
    let polygon = regular_polygon(10);
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    let mut grasps = Vec::with_capacity(count);
    while grasps.len() < count {
        // A perimeter coordinate on a vertex has no normal: draw again (never happens
        // in practice with 53-bit draws, but the bench must not panic on it).
        let contacts: Option<Vec<Contact>> = (0..FINGERS)
            .map(|_| Contact::at_perimeter(&polygon, rng.next_f64()).ok())
            .collect();
        let Some(contacts) = contacts else { continue };
        let points = contacts.iter().map(|c| [c.point.x, c.point.y]).collect();
        let wrenches = primitive_wrenches(&polygon, &contacts, MU);
        let force_closure = is_force_closure(&wrenches);
        grasps.push(Grasp {
            contacts,
            points,
            wrenches,
            force_closure,
        });
    }
    Fixture { polygon, grasps }
}

/// Times `f` on the grasps of `set`, one grasp per iteration, cycling through them.
fn cycle<T>(c: &mut Criterion, name: &str, set: &[&Grasp], mut f: impl FnMut(&Grasp) -> T) {
    assert!(!set.is_empty(), "{name}: empty grasp set");
    c.bench_function(name, |b| {
        let mut i = 0;
        b.iter(|| {
            let g = set[i];
            i = if i + 1 == set.len() { 0 } else { i + 1 };
            f(black_box(g))
        })
    });
}

fn benches(c: &mut Criterion) {
    let fx = fixture(GRASPS);
    let large = fixture(MANY_GRASPS);
    let many: Vec<&Grasp> = large.grasps.iter().collect();
    let all: Vec<&Grasp> = fx.grasps.iter().collect();
    let fc: Vec<&Grasp> = fx.grasps.iter().filter(|g| g.force_closure).collect();
    let not_fc: Vec<&Grasp> = fx.grasps.iter().filter(|g| !g.force_closure).collect();
    println!(
        "fixture: regular 10-gon, {} random {}-finger grasps at mu = {}: {} force closure, {} not \
         ({} of {} in the large set)",
        all.len(),
        FINGERS,
        MU,
        fc.len(),
        not_fc.len(),
        many.iter().filter(|g| g.force_closure).count(),
        many.len()
    );

    cycle(c, "is_force_closure/mixed", &all, |g| {
        is_force_closure(&g.wrenches)
    });
    cycle(c, "is_force_closure/fc", &fc, |g| {
        is_force_closure(&g.wrenches)
    });
    cycle(c, "is_force_closure/not_fc", &not_fc, |g| {
        is_force_closure(&g.wrenches)
    });
    cycle(c, "is_force_closure/mixed_4096", &many, |g| {
        is_force_closure(&g.wrenches)
    });

    cycle(c, "epsilon/mixed", &all, |g| epsilon(&g.wrenches));
    cycle(c, "epsilon/fc", &fc, |g| epsilon(&g.wrenches));
    cycle(c, "epsilon/not_fc", &not_fc, |g| epsilon(&g.wrenches));
    cycle(c, "epsilon/mixed_4096", &many, |g| epsilon(&g.wrenches));

    // Not in the targets, but they explain `analyze`: both fall back to Wolfe's
    // min-norm point when the grasp is not force closure.
    cycle(c, "signed_epsilon/mixed", &all, |g| {
        signed_epsilon(&g.wrenches)
    });
    cycle(c, "is_equilibrium/mixed", &all, |g| {
        is_equilibrium(&g.wrenches)
    });

    let frame = WrenchFrame::of(&fx.polygon);
    let mut out: Vec<Vector3<f64>> = Vec::with_capacity(2 * FINGERS);
    cycle(c, "push_primitive_wrenches", &all, |g| {
        out.clear();
        push_primitive_wrenches(&frame, &g.contacts, MU, &mut out);
        out.len()
    });

    cycle(c, "contacts_at_points", &all, |g| {
        contacts_at_points(&fx.polygon, &g.points).expect("points lie on the boundary")
    });
    cycle(c, "contacts_at_points/4096", &many, |g| {
        contacts_at_points(&large.polygon, &g.points).expect("points lie on the boundary")
    });

    // The whole batch path on one thread, as `fcgrasp.is_force_closure(P, contacts)`
    // runs it per grasp: project the points, build the wrenches, test. Reported per
    // batch of 4,096 grasps (divide by 4,096 for the time per grasp).
    let points: Vec<[f64; 2]> = many.iter().flat_map(|g| g.points.iter().copied()).collect();
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let mut group = c.benchmark_group("batch_4096_one_thread");
    group.throughput(Throughput::Elements(MANY_GRASPS as u64));
    group.bench_function("is_force_closure", |b| {
        b.iter(|| {
            one_thread.install(|| {
                evaluate(&large.polygon, black_box(&points), FINGERS, MU, |w| {
                    is_force_closure(w)
                })
            })
        })
    });
    group.bench_function("epsilon", |b| {
        b.iter(|| {
            one_thread.install(|| {
                evaluate(&large.polygon, black_box(&points), FINGERS, MU, |w| {
                    epsilon(w)
                })
            })
        })
    });
    // The same grasps without projection: as perimeter coordinates and as (edge, t).
    let s: Vec<f64> = many
        .iter()
        .flat_map(|g| g.contacts.iter().map(|c| c.s))
        .collect();
    let edges: Vec<usize> = many
        .iter()
        .flat_map(|g| g.contacts.iter().map(|c| c.edge))
        .collect();
    let t: Vec<f64> = many
        .iter()
        .flat_map(|g| g.contacts.iter().map(|c| c.t))
        .collect();
    for (name, placements) in [
        ("is_force_closure_at_s", Placements::Perimeter(&s)),
        (
            "is_force_closure_on_edges",
            Placements::Edges {
                edges: &edges,
                t: &t,
            },
        ),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                one_thread.install(|| {
                    evaluate_placed(&large.polygon, black_box(placements), FINGERS, MU, |w| {
                        is_force_closure(w)
                    })
                })
            })
        });
    }
    group.finish();

    cycle(c, "required_friction/mixed", &all, |g| {
        required_friction(&fx.polygon, &g.contacts)
    });

    let options = QualitySettings::default();
    for (label, grasp) in [("fc", fc.first()), ("not_fc", not_fc.first())] {
        let Some(grasp) = grasp else { continue };
        c.bench_function(&format!("analyze/{label}"), |b| {
            b.iter(|| analyze(&fx.polygon, black_box(&grasp.contacts), MU, &options))
        });
    }
}

criterion_group! {
    name = closure;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(50);
    targets = benches
}
criterion_main!(closure);
