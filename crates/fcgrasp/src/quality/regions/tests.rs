//! Tests of the independent contact regions.

#![allow(clippy::unwrap_used)]

use super::*;
use crate::grasp::contact::contacts_at_points;
use crate::test_support::{rectangle, regular, Lcg};

fn regions(p: &Polygon, points: &[[f64; 2]], mu: f64, mode: RegionMode) -> ContactRegions {
    let cs = contacts_at_points(p, points).unwrap();
    contact_regions(p, &cs, mu, mode, None).unwrap()
}

/// `k` contacts on random edges of `p`, each at `t = 0.5 +- spread` (uniform).
fn random_contacts(p: &Polygon, k: usize, spread: f64, lcg: &mut Lcg) -> Vec<Contact> {
    let n = p.n_edges();
    (0..k)
        .map(|_| {
            let e = (lcg.next_u64() % n as u64) as usize;
            Contact::on_edge(p, e, 0.5 + spread * lcg.signed()).unwrap()
        })
        .collect()
}

/// Edge parameters `t` as arc lengths along each contact's edge.
fn arc_lengths(t: &[f64], grasp: &Grasp) -> Vec<f64> {
    t.iter()
        .zip(&grasp.slots)
        .map(|(t, s)| t * s.length)
        .collect()
}

/// The corner of the box `[low, high]` whose bit `i` picks `high[i]`.
fn box_corner(low: &[f64], high: &[f64], corner: usize) -> Vec<f64> {
    (0..low.len())
        .map(|i| {
            if corner >> i & 1 == 1 {
                high[i]
            } else {
                low[i]
            }
        })
        .collect()
}

#[test]
fn two_opposite_fingers_on_a_square_by_hand() {
    // Bottom finger at x = a, top at x = b, edges of the unit square (CCW: the
    // bottom's tau is +x, the top's -x). Force closure iff |b - a| < mu. Moving
    // each by its own arc length within r: the worst choices are a - r, b + r
    // (both sliding the same way round) and a + r, b - r, so the radius is
    // (mu - |b - a|) / 2.
    let sq = rectangle(1.0, 1.0);
    for (a, b, mu) in [(0.5, 0.5, 0.3), (0.4, 0.5, 0.3), (0.5, 0.45, 0.5)] {
        let r = regions(&sq, &[[a, 0.0], [b, 1.0]], mu, RegionMode::Uniform);
        let expected = (mu - f64::abs(b - a)) / 2.0;
        assert!(r.force_closure && !r.saturated);
        assert!(
            (r.radius - expected).abs() < 1e-5 * expected,
            "{a} {b} {mu}: {} vs {expected}",
            r.radius
        );
    }
}

#[test]
fn whole_edges_saturate() {
    // Equilateral triangle, midpoints, high friction: any point of each edge.
    let tri = regular(3);
    let v = tri.vertices().to_vec();
    let mids: Vec<[f64; 2]> = (0..3)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % 3]);
            [(a.x + b.x) / 2.0, (a.y + b.y) / 2.0]
        })
        .collect();
    let r = regions(&tri, &mids, 5.0, RegionMode::Uniform);
    assert!(r.saturated);
    let half = tri.edge_length(0) * (0.5 - REGION_VERTEX_MARGIN);
    assert!((r.radius - half).abs() < 1e-12);
    assert!(r
        .t_low
        .iter()
        .all(|&t| (t - REGION_VERTEX_MARGIN).abs() < 1e-15));
}

#[test]
fn not_force_closure_gives_empty_regions() {
    let sq = rectangle(1.0, 1.0);
    let r = regions(&sq, &[[0.1, 0.0], [0.9, 1.0]], 0.3, RegionMode::Maximal);
    assert!(!r.force_closure && r.radius == 0.0);
    assert!(r.t_low.iter().all(|t| t.is_nan()) && r.lengths == vec![0.0, 0.0]);
}

/// The search over the triple products' roots finds the critical radius that
/// plain bisection on the box test finds, on random grasps of 2 to 4 fingers
/// (convex and non-convex parts, with clipping at the edges' ends).
#[test]
fn root_search_matches_bisection() {
    let mut lcg = Lcg::new(17);
    let l_shape = Polygon::new(&[
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ])
    .unwrap();
    let mut compared = 0;
    for case in 0..600 {
        let p = if case % 3 == 0 {
            l_shape.clone()
        } else {
            regular(3 + case % 7)
        };
        let k = 2 + case % 3;
        let cs = random_contacts(&p, k, 0.49, &mut lcg);
        let mu = [0.0, 0.1, 0.3, 0.8][case % 4];
        let r = contact_regions(&p, &cs, mu, RegionMode::Uniform, None).unwrap();
        if !r.force_closure || r.saturated {
            continue;
        }
        compared += 1;
        let grasp = Grasp::new(&p, &cs, mu);
        let full = grasp
            .slots
            .iter()
            .map(|s| (s.nominal - s.lowest).max(s.highest - s.nominal))
            .fold(0.0, f64::max);
        let (mut low, mut high, mut buffer) = (vec![0.0; k], vec![0.0; k], Vec::new());
        let (_, critical) = bisect(0.0, full, |x| {
            grasp.uniform_box(x, &mut low, &mut high);
            box_is_force_closure(&grasp, &low, &high, &mut buffer)
        });
        let expected = critical * (1.0 - REGION_BACKOFF);
        assert!(
            (r.radius - expected).abs() <= 1e-8 * expected,
            "case {case}: {} vs {expected}",
            r.radius
        );
    }
    assert!(compared > 150, "only {compared}");
}

/// Random corners and points inside the box are force closure; growing the
/// radius by 1% breaks a corner; maximal regions contain the uniform ones and
/// no end can move out by 1% of its distance.
#[test]
fn boxes_hold_inside_and_fail_just_outside() {
    let mut lcg = Lcg::new(5);
    let mut checked = 0;
    for case in 0..300 {
        let p = regular(3 + case % 6);
        let k = 2 + case % 4;
        let cs = random_contacts(&p, k, 0.45, &mut lcg);
        let mu = 0.2 + 0.5 * (lcg.signed() + 1.0);
        let r = contact_regions(&p, &cs, mu, RegionMode::Uniform, None).unwrap();
        if !r.force_closure || r.saturated {
            continue;
        }
        checked += 1;
        let grasp = Grasp::new(&p, &cs, mu);
        let mut buffer = Vec::new();
        let low = arc_lengths(&r.t_low, &grasp);
        let high = arc_lengths(&r.t_high, &grasp);
        // Every corner of the box, and random points inside it.
        for corner in 0..(1usize << k) {
            let u = box_corner(&low, &high, corner);
            assert!(
                grasp.closure_at(&u, &mut buffer),
                "case {case} corner {corner}"
            );
        }
        for _ in 0..20 {
            let u: Vec<f64> = (0..k)
                .map(|i| low[i] + (high[i] - low[i]) * (lcg.signed() + 1.0) / 2.0)
                .collect();
            assert!(grasp.closure_at(&u, &mut buffer), "case {case}");
        }
        let (mut lo2, mut hi2) = (low.clone(), high.clone());
        grasp.uniform_box(r.radius * 1.01, &mut lo2, &mut hi2);
        let broken = (0..(1usize << k))
            .any(|corner| !grasp.closure_at(&box_corner(&lo2, &hi2, corner), &mut buffer));
        assert!(broken, "case {case}");
        let m = contact_regions(&p, &cs, mu, RegionMode::Maximal, None).unwrap();
        for i in 0..k {
            assert!(m.t_low[i] <= r.t_low[i] && m.t_high[i] >= r.t_high[i]);
        }
        let mlow = arc_lengths(&m.t_low, &grasp);
        let mhigh = arc_lengths(&m.t_high, &grasp);
        assert!(box_is_force_closure(&grasp, &mlow, &mhigh, &mut buffer));
        for i in 0..k {
            let s = grasp.slots[i];
            let mut l2 = mlow.clone();
            l2[i] = (s.nominal - (s.nominal - mlow[i]) * 1.01).max(s.lowest);
            let mut h2 = mhigh.clone();
            h2[i] = (s.nominal + (mhigh[i] - s.nominal) * 1.01).min(s.highest);
            if l2[i] > s.lowest {
                assert!(!grasp.closure_at(&l2, &mut buffer), "case {case} low {i}");
            }
            if h2[i] < s.highest {
                assert!(!grasp.closure_at(&h2, &mut buffer), "case {case} high {i}");
            }
        }
    }
    assert!(checked > 60, "only {checked}");
}
