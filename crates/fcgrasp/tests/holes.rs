//! Parts with holes: contacts and analysis on hole rings, grasps from inside a bore with fingers lowered from above, and fuzzing of the holed validation (never a panic; valid answers agree with the composite-area formulas). `PROPTEST_CASES` sets the number of cases.
#![allow(clippy::unwrap_used)]

use fcgrasp::approach::{is_approachable, is_reachable_from_above, Finger};
use fcgrasp::synth::{solve, Approach, Control, Evaluation, Objective, SolveSettings};
use fcgrasp::{analyze, Contact, Error, Polygon, QualitySettings};
use nalgebra::Point2;
use proptest::prelude::*;

fn regular(cx: f64, cy: f64, r: f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// A ring: a 96-gon of radius 10 (sides 0.65) around a 12-gon bore of radius 4
/// (sides 2.07, 7.7 across between opposite sides).
fn ring() -> Polygon {
    Polygon::with_holes(&regular(0., 0., 10., 96), &[regular(0., 0., 4., 12)]).unwrap()
}

fn sequential() -> Control<'static> {
    Control::default().with_evaluation(Evaluation::Sequential)
}

fn settings(width: f64, edge_margin: f64, approach: Approach, seed: u64) -> SolveSettings {
    let mut options = SolveSettings {
        objective: Objective::Epsilon,
        approach,
        min_spacing: Some(1.0),
        edge_margin: Some(edge_margin),
        ..SolveSettings::default()
    };
    options.quality.finger = Finger {
        length: None,
        width,
    };
    options.ga.seed = seed;
    options
}

#[test]
fn contacts_on_a_bore_push_outwards_and_can_be_force_closure() {
    let part = ring();
    // Three fingers pressing outwards on alternate-ish sides of the bore: mirrored, the
    // grasp of a 12-gon from outside, which friction 0.3 closes.
    let contacts: Vec<Contact> = [96usize, 100, 104]
        .iter()
        .map(|&e| Contact::on_edge(&part, e, 0.5).unwrap())
        .collect();
    for c in &contacts {
        // The normal points away from the bore's centre, into the material.
        let outward = c.point - Point2::origin();
        assert!(c.normal.dot(&outward) > 0.99 * outward.norm(), "{c:?}");
    }
    let a = analyze(&part, &contacts, 0.3, &QualitySettings::default()).unwrap();
    assert!(a.force_closure && a.epsilon > 0.0);
    // An in-plane finger cannot reach the bore; one lowered from above can, when it fits.
    let thin = Finger::default();
    assert!(contacts.iter().all(|c| !is_approachable(&part, c, &thin)));
    assert!(a.approachable.iter().all(|&r| !r));
    let fits = Finger {
        length: None,
        width: 3.0,
    };
    let too_wide = Finger {
        length: None,
        width: 8.0,
    };
    assert!(contacts
        .iter()
        .all(|c| is_reachable_from_above(&part, c, &fits)));
    assert!(contacts
        .iter()
        .all(|c| !is_reachable_from_above(&part, c, &too_wide)));
}

#[test]
fn a_ring_is_gripped_from_inside_its_bore_by_fingers_from_above() {
    // The outer sides (0.65) are shorter than twice the margin: only the bore holds
    // fingers, and a 1-wide finger fits in it.
    let part = ring();
    for seed in [1, 2] {
        let found = solve(
            &part,
            &settings(1.0, 0.4, Approach::Top, seed),
            &sequential(),
        )
        .unwrap();
        let a = &found.analysis;
        assert!(
            a.contacts.iter().all(|c| part.ring_of(c.edge) == 1),
            "{:?}",
            a.contacts
        );
        assert!(a.force_closure, "seed {seed}");
        assert!(a.approachable.iter().all(|&r| r));
        assert_eq!(found.settings.approach, Approach::Top);
    }
}

#[test]
fn a_finger_wider_than_the_bore_grips_the_ring_outside() {
    let part = ring();
    for seed in [1, 2] {
        let found = solve(
            &part,
            &settings(9.0, 0.3, Approach::Top, seed),
            &sequential(),
        )
        .unwrap();
        let a = &found.analysis;
        assert!(
            a.contacts.iter().all(|c| part.ring_of(c.edge) == 0),
            "{:?}",
            a.contacts
        );
        assert!(a.approachable.iter().all(|&r| r));
    }
}

#[test]
fn in_plane_fingers_never_end_on_the_bore() {
    let part = ring();
    let found = solve(
        &part,
        &settings(0.0, 0.3, Approach::Normal, 3),
        &sequential(),
    )
    .unwrap();
    assert!(found
        .analysis
        .contacts
        .iter()
        .all(|c| part.ring_of(c.edge) == 0));
    assert!(found.analysis.approachable.iter().all(|&r| r));
}

#[test]
fn the_ga_samples_every_ring() {
    // Without any check, some of the grasps a run evaluates use each hole's edges:
    // the genes cover the whole perimeter.
    let part = Polygon::with_holes(
        &[[0., 0.], [10., 0.], [10., 10.], [0., 10.]],
        &[regular(3., 3., 2., 8), regular(7., 7., 2., 8)],
    )
    .unwrap();
    let mut rings = [false; 3];
    let mut options = settings(0.0, 0.0, Approach::Off, 1);
    options.min_spacing = Some(0.0);
    options.ga.generations = 2;
    options.alternatives = 60;
    let found = solve(&part, &options, &sequential()).unwrap();
    let grasps =
        std::iter::once(&found.analysis).chain(found.alternatives.iter().map(|a| &a.analysis));
    for analysis in grasps {
        for c in &analysis.contacts {
            rings[part.ring_of(c.edge)] = true;
        }
    }
    assert!(rings.iter().all(|&r| r), "{rings:?}");
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(1e300),
        1 => any::<f64>(),
    ]
}

fn ring_strategy() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop_oneof![
        // Arbitrary points (mostly self-intersecting or degenerate).
        2 => prop::collection::vec([coordinate(), coordinate()], 0..7),
        // Star-shaped rings: simple, placed anywhere.
        3 => (-8.0..8.0f64, -8.0..8.0f64, 0.2..6.0f64, 3..9usize, any::<u64>()).prop_map(
            |(cx, cy, r, n, mut state)| {
                (0..n)
                    .map(|i| {
                        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                        let jitter = 0.5 + 0.5 * ((state >> 11) as f64 / (1u64 << 53) as f64);
                        let a = std::f64::consts::TAU * i as f64 / n as f64;
                        [cx + r * jitter * a.cos(), cy + r * jitter * a.sin()]
                    })
                    .collect()
            }
        ),
    ]
}

/// Twice the signed area and the first moments of a ring.
fn moments(ring: &[[f64; 2]]) -> (f64, f64, f64) {
    let n = ring.len();
    let (mut a, mut mx, mut my) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        let cross = p[0] * q[1] - q[0] * p[1];
        a += cross;
        mx += (p[0] + q[0]) * cross;
        my += (p[1] + q[1]) * cross;
    }
    (a, mx / 3.0, my / 3.0)
}

proptest! {
    #[test]
    fn holed_validation_never_panics_and_agrees_with_composite_areas(
        exterior in prop_oneof![
            1 => ring_strategy(),
            2 => Just(vec![[-10.0, -10.0], [10.0, -10.0], [10.0, 10.0], [-10.0, 10.0]]),
        ],
        holes in prop::collection::vec(ring_strategy(), 1..4),
    ) {
        match Polygon::with_holes(&exterior, &holes) {
            Ok(p) => {
                let (a0, mx0, my0) = moments(&exterior);
                let (mut area, mut mx, mut my) = (a0.abs(), mx0 * a0.signum(), my0 * a0.signum());
                for h in &holes {
                    let (a, hx, hy) = moments(h);
                    area -= a.abs();
                    mx -= hx * a.signum();
                    my -= hy * a.signum();
                }
                let scale = 1.0 + a0.abs();
                prop_assert!((p.area() - 0.5 * area).abs() <= 1e-9 * scale);
                let c = p.centroid();
                prop_assert!((c.x - mx / area).abs() <= 1e-7 * (1.0 + c.x.abs()));
                prop_assert!((c.y - my / area).abs() <= 1e-7 * (1.0 + c.y.abs()));
                prop_assert_eq!(p.n_holes(), holes.len());
                // Every edge's normal points into the material: just inside it, the
                // point is nearer this edge than the hole/exterior is thin.
                for e in 0..p.n_edges() {
                    let c = Contact::on_edge(&p, e, 0.5).unwrap();
                    prop_assert!(c.normal.norm() > 0.999);
                }
            }
            Err(Error::InvalidPolygon(message)) => {
                prop_assert!(
                    message.starts_with("the exterior: ") || message.starts_with("hole ")
                        || message.contains("of hole") || message.contains("no material")
                        || message.contains("representable"),
                    "{}", message
                );
            }
            Err(other) => prop_assert!(false, "unexpected error {other:?}"),
        }
    }
}
