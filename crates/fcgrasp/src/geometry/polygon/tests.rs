//! Tests of the polygon: its properties, perimeter coordinates, locating contacts, and its construction on one thread and on two.
#![allow(clippy::unwrap_used)]
use super::*;

/// A regular `n`-gon of radius 10 centred at the origin, its vertex 0 at (10, 0).
fn regular(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect()
}

/// Faults put into a small polygon (checked on one thread) and a large one (on
/// two): each time the first fault in the documented order is the one reported,
/// whichever half of the checks finds it; a large valid polygon equals the one
/// built on one thread.
#[test]
fn the_first_fault_is_reported_on_one_thread_and_on_two() {
    let message = |v: &[[f64; 2]]| match Polygon::new(v) {
        Err(Error::InvalidPolygon(m)) => m,
        other => panic!(
            "expected an invalid polygon, got {:?}",
            other.map(|p| p.n_edges())
        ),
    };
    for n in [40, 2 * beside::SWEEP_BESIDE_THE_BUILD] {
        let base = regular(n);
        // Vertex 5 pulled across the polygon: edges 4, 5 cross far edges.
        let mut crossing = base.clone();
        crossing[5] = [-12.0, 0.5];
        assert!(message(&crossing).contains("intersect"), "{n}");
        // ... with a zero-length edge before it in the order: that is reported.
        let mut with_zero = crossing.clone();
        with_zero[n / 2 + 3] = with_zero[n / 2 + 2];
        let m = message(&with_zero);
        assert!(
            m.contains(&format!("edge {} has zero length", n / 2 + 2)),
            "{n}: {m}"
        );
        // ... with a repeated vertex (not consecutive): that is reported.
        let mut with_repeat = crossing.clone();
        with_repeat[n / 2 + 4] = with_repeat[n / 2];
        let m = message(&with_repeat);
        assert!(m.contains("are the same point"), "{n}: {m}");
        // ... and an edge (nearly) zero besides: the repeated vertex comes first
        // (the sweep's half names the earlier fault).
        let mut repeat_and_short = with_repeat.clone();
        let [x, y] = repeat_and_short[n / 2 + 9];
        repeat_and_short[n / 2 + 10] = [x + 1e-14, y];
        let m = message(&repeat_and_short);
        assert!(m.contains("are the same point"), "{n}: {m}");
        let mut short_only = base.clone();
        short_only[n / 2 + 10] = [x + 1e-14, y];
        assert!(message(&short_only).contains("(nearly) zero length"), "{n}");
        // ... with an edge (nearly) zero against the extent: that is reported.
        let mut with_short = crossing.clone();
        with_short[n / 2 + 3] = [with_short[n / 2 + 2][0] + 1e-14, with_short[n / 2 + 2][1]];
        let m = message(&with_short);
        assert!(m.contains("(nearly) zero length"), "{n}: {m}");
        // Valid: the same polygon as the one-thread build of the same checks.
        let polygon = Polygon::new(&base).unwrap();
        let one_thread = validate::simple_polygon(&base).unwrap();
        assert_eq!(polygon.vertices, one_thread.points);
        assert_eq!(polygon.signed_area, 0.5 * one_thread.twice_area);
        let area = 0.5 * n as f64 * 100.0 * (std::f64::consts::TAU / n as f64).sin();
        assert!((polygon.area() - area).abs() < 1e-9 * area, "{n}");
        assert!(polygon.centroid().coords.norm() < 1e-12, "{n}");
        assert_eq!(polygon.cumulative.len(), n + 1);
    }
}

/// Large polygons built inside a pool of one thread and from many pool tasks at
/// once (on the calling thread), and from several threads outside any pool at once
/// (sharing the helper, which each may claim back): each the polygon built on one
/// thread (its vertices, area, centroid, rho, perimeter), and the faults the same.
#[test]
fn large_polygons_are_the_same_from_any_thread() {
    use rayon::prelude::*;
    let n = 3 * beside::SWEEP_BESIDE_THE_BUILD;
    let base = regular(n);
    let valid = validate::simple_polygon(&base).unwrap();
    let same = |polygon: &Polygon| {
        assert_eq!(polygon.vertices, valid.points);
        assert_eq!(polygon.signed_area, 0.5 * valid.twice_area);
        assert_eq!(polygon.cumulative.len(), n + 1);
        assert!(polygon.is_convex() && polygon.is_ccw());
    };
    let reference = Polygon::new(&base).unwrap();
    same(&reference);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let inside = one.install(|| Polygon::new(&base)).unwrap();
    same(&inside);
    assert_eq!(
        (inside.centroid(), inside.rho()),
        (reference.centroid(), reference.rho())
    );
    let many: Vec<Polygon> = (0..24)
        .into_par_iter()
        .map(|_| Polygon::new(&base).unwrap())
        .collect();
    let outside: Vec<Polygon> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| scope.spawn(|| Polygon::new(&base).unwrap()))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for polygon in many.iter().chain(&outside) {
        same(polygon);
        assert_eq!(polygon.perimeter(), reference.perimeter());
        assert_eq!(polygon.centroid(), reference.centroid());
    }
    let mut crossing = base.clone();
    crossing[7] = [-12.0, 0.5];
    let expected = match Polygon::new(&crossing) {
        Err(Error::InvalidPolygon(m)) => m,
        _ => panic!("the crossing polygon is invalid"),
    };
    assert!(expected.contains("intersect"), "{expected}");
    let fault = |v: &[[f64; 2]]| match Polygon::new(v) {
        Err(Error::InvalidPolygon(m)) => m,
        _ => String::new(),
    };
    let mut faults: Vec<String> = (0..8).into_par_iter().map(|_| fault(&crossing)).collect();
    faults.push(one.install(|| fault(&crossing)));
    faults.extend(std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4).map(|_| scope.spawn(|| fault(&crossing))).collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap())
            .collect::<Vec<String>>()
    }));
    assert!(faults.iter().all(|m| *m == expected), "{faults:?}");
}

#[test]
fn unit_square_properties() {
    let sq = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    assert_eq!(sq.area(), 1.0);
    assert_eq!(sq.perimeter(), 4.0);
    assert_eq!(sq.centroid(), Point2::new(0.5, 0.5));
    assert!((sq.rho() - 0.5f64.sqrt()).abs() < 1e-15);
    assert!(sq.is_convex() && sq.is_ccw());
}

#[test]
fn clockwise_input_has_inward_normals() {
    let sq = Polygon::new(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
    assert!(!sq.is_ccw());
    // Edge 0 runs up the left side; inward is +x.
    assert_eq!(sq.inward_normal(0), Vector2::new(1.0, 0.0));
}

#[test]
fn centroid_of_l_shape_is_area_weighted() {
    // Two unit squares side by side plus one on top of the left: area 3.
    let l = Polygon::new(&[[0., 0.], [2., 0.], [2., 1.], [1., 1.], [1., 2.], [0., 2.]]).unwrap();
    assert_eq!(l.area(), 3.0);
    let c = l.centroid();
    // Squares centred at (0.5,0.5), (1.5,0.5), (0.5,1.5).
    assert!((c.x - 2.5 / 3.0).abs() < 1e-15 && (c.y - 2.5 / 3.0).abs() < 1e-15);
    assert!(!l.is_convex());
}

#[test]
fn perimeter_coordinates_round_trip() {
    let p = Polygon::new(&[[0., 0.], [3., 0.], [3., 1.], [0., 1.]]).unwrap();
    for &s in &[0.0, 0.1, 0.374, 0.5, 0.62, 0.99] {
        let (e, t) = p.locate(s);
        assert!((p.perimeter_coordinate(e, t) - s).abs() < 1e-15);
    }
    assert_eq!(p.locate(0.5), (2, 0.0));
    assert_eq!(p.point_at(0.125), Point2::new(1.0, 0.0));
}

/// The edge of `s` by definition: the number of vertex arc lengths not above
/// `s * perimeter`, at most `n - 1`.
fn edge_by_count(p: &Polygon, s: f64) -> usize {
    let arc = s * p.perimeter();
    let n = p.n_edges();
    p.cumulative[1..=n]
        .iter()
        .filter(|&&c| c <= arc)
        .count()
        .min(n - 1)
}

#[test]
fn locate_on_many_edges_counts_as_the_definition_does() {
    use crate::test_support::Lcg;
    // Star-shaped polygons of 40 to 3,000 edges of very uneven lengths (the
    // slices then hold many vertices or none), so the table's count is used.
    let mut lcg = Lcg::new(5);
    let mut next = move || (lcg.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let mut tested = 0;
    for &n in &[40usize, 333, 3000] {
        let mut angles: Vec<f64> = (0..n).map(|_| next().powi(4)).collect();
        angles.sort_by(f64::total_cmp);
        angles.dedup();
        let v: Vec<[f64; 2]> = angles
            .iter()
            .map(|&a| {
                let (r, a) = (1.0 + next(), a * std::f64::consts::TAU);
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let Ok(p) = Polygon::new(&v) else { continue };
        tested += 1;
        let n = p.n_edges();
        assert!(n > 2 * DIRECT_PROJECTION_LIMIT);
        // Random coordinates, every vertex's own coordinate and its neighbours
        // in floating point, and the ends.
        let mut samples: Vec<f64> = (0..2000).map(|_| next()).collect();
        for i in 0..n {
            let s = p.cumulative[i] / p.perimeter();
            samples.extend([s, s.next_down(), s.next_up()]);
        }
        samples.extend([0.0, 1.0f64.next_down(), 1.0, -1e-17, 5.5]);
        for s in samples {
            let (edge, t) = p.locate(s);
            let wrapped = if (0.0..1.0).contains(&s) {
                s
            } else {
                s.rem_euclid(1.0)
            };
            assert_eq!(edge, edge_by_count(&p, wrapped), "n = {n}, s = {s}");
            assert!((0.0..=1.0).contains(&t));
        }
        assert_eq!(p.locate(f64::NAN).0, 0);
    }
    assert_eq!(tested, 3);
}

#[test]
fn centroid_of_tiny_and_huge_polygons_scales_with_them() {
    for scale in [1e-140, 1e-110, 1e90] {
        let v = [[0., 0.], [2. * scale, 0.], [2. * scale, scale], [0., scale]];
        let c = Polygon::new(&v).unwrap().centroid();
        assert!(
            (c.x / scale - 1.0).abs() < 1e-12 && (c.y / scale - 0.5).abs() < 1e-12,
            "{scale}: {c}"
        );
    }
}
