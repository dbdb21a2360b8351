//! Polygons with holes: the validation of an exterior ring and hole rings (each simple, the holes strictly inside the exterior and apart), and their mass properties.
//!
//! The rings are kept in the caller's order, laid end to end: the exterior's vertices,
//! then hole 0's, hole 1's, ... Edge `i` starts at vertex `i` and ends at the next
//! vertex of its ring, so edge indices and perimeter coordinates run over the exterior
//! first and then over each hole (docs/conventions.md §10). Each ring keeps its own
//! orientation; its normals are chosen per ring so that every normal points into the
//! material (away from a hole's inside).

use super::points::area_centroid;
use super::polygon::checked_rho;
use super::sweep::{first_touching_pair_of_rings, segments_touch};
use super::validate::{self, Valid};
use super::Polygon;
use crate::error::{short, Error, Result};
use nalgebra::Point2;
use std::cmp::Ordering;

/// The name of ring `r` in messages: the exterior, or hole `r - 1`.
fn ring_name(r: usize) -> String {
    if r == 0 {
        "the exterior".to_string()
    } else {
        format!("hole {}", r - 1)
    }
}

/// `error`, said of ring `r`.
fn in_ring(error: Error, r: usize) -> Error {
    match error {
        Error::InvalidPolygon(message) => {
            Error::InvalidPolygon(format!("{}: {message}", ring_name(r)))
        }
        other => other,
    }
}

/// Whether `p`, which lies on no edge of the closed ring `ring`, is inside it (the
/// crossing number of a ray towards +x, with exact orientations).
fn strictly_inside(ring: &[Point2<f64>], p: &Point2<f64>) -> bool {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (&ring[i], &ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            // The edge crosses the ray's line; it crosses the ray when `p` is to the
            // left of the edge directed upwards.
            let side = super::points::orient(a, b, p);
            if (b.y > a.y) == (side > 0.0) {
                inside = !inside;
            }
        }
    }
    inside
}

/// An edge of one of the rings, for the sweep.
struct RingEdge {
    ring: usize,
    /// The edge's index within its ring.
    local: usize,
    a: Point2<f64>,
    b: Point2<f64>,
}

/// The first pair of edges of different rings that share a point, as
/// `(ring, local edge)` pairs, in the order of their extents' lower ends along the
/// swept axis; `None` when the rings are pairwise disjoint. Each ring must be simple
/// already. The sweep tests every pair of edges of different rings whose extents
/// overlap along both axes: O(n log n) plus those pairs.
fn first_touching_rings(rings: &[Valid]) -> Option<((usize, usize), (usize, usize))> {
    let mut edges: Vec<RingEdge> = Vec::new();
    for (ring, valid) in rings.iter().enumerate() {
        let pts = &valid.points;
        let n = pts.len();
        edges.extend((0..n).map(|local| RingEdge {
            ring,
            local,
            a: pts[local],
            b: pts[(local + 1) % n],
        }));
    }
    // Sweep along the axis the edges extend less along (a comb of long horizontal
    // teeth is swept along y, where few edges overlap): turning the points by a right
    // angle, (x, y) -> (y, -x), is exact and keeps every orientation.
    let (along_x, along_y) = edges.iter().fold((0.0, 0.0), |(x, y), e| {
        (x + (e.b.x - e.a.x).abs(), y + (e.b.y - e.a.y).abs())
    });
    if along_y < along_x {
        for e in &mut edges {
            e.a = Point2::new(e.a.y, -e.a.x);
            e.b = Point2::new(e.b.y, -e.b.x);
        }
    }
    let min_x = |e: &RingEdge| e.a.x.min(e.b.x);
    edges.sort_by(|p, q| min_x(p).partial_cmp(&min_x(q)).unwrap_or(Ordering::Equal));
    // Beyond this much work on the active list (edges that overlap a lot, such as
    // interleaved slanted combs), the Shamos–Hoey sweep over all rings decides in
    // O(n log n).
    let mut budget = 32 * edges.len() + 4096;
    let mut active: Vec<usize> = Vec::new();
    for i in 0..edges.len() {
        let e = &edges[i];
        let x = min_x(e);
        let work = active.len();
        if work > budget {
            return touching_rings_by_sweep(rings);
        }
        budget -= work;
        active.retain(|&j| edges[j].a.x.max(edges[j].b.x) >= x);
        let (low, high) = (e.a.y.min(e.b.y), e.a.y.max(e.b.y));
        for &j in &active {
            let f = &edges[j];
            if f.ring == e.ring || f.a.y.max(f.b.y) < low || f.a.y.min(f.b.y) > high {
                continue;
            }
            if segments_touch(&e.a, &e.b, &f.a, &f.b) {
                let (first, second) = ((f.ring, f.local), (e.ring, e.local));
                return Some((first.min(second), first.max(second)));
            }
        }
        active.push(i);
    }
    None
}

/// [`first_touching_rings`] by the Shamos–Hoey sweep over every ring's edges: each
/// ring is simple already, so any touching pair it finds joins two rings.
fn touching_rings_by_sweep(rings: &[Valid]) -> Option<((usize, usize), (usize, usize))> {
    let mut pts = Vec::with_capacity(rings.iter().map(|r| r.points.len()).sum());
    let mut ends = Vec::with_capacity(rings.len());
    for ring in rings {
        pts.extend_from_slice(&ring.points);
        ends.push(pts.len());
    }
    let locate = |edge: usize| {
        let ring = ends.partition_point(|&end| end <= edge);
        let start = if ring == 0 { 0 } else { ends[ring - 1] };
        (ring, edge - start)
    };
    first_touching_pair_of_rings(&pts, &ends).map(|(i, j)| (locate(i), locate(j)))
}

/// The lower and upper corners of the bounding box of `ring`.
fn bounding_box(ring: &[Point2<f64>]) -> (Point2<f64>, Point2<f64>) {
    let (mut lo, mut hi) = (ring[0], ring[0]);
    for q in ring {
        lo = lo.inf(q);
        hi = hi.sup(q);
    }
    (lo, hi)
}

/// The index in the polygon's edge numbering of edge `local` of ring `ring`.
fn global_edge(rings: &[Valid], ring: usize, local: usize) -> usize {
    rings[..ring].iter().map(|r| r.points.len()).sum::<usize>() + local
}

/// Checks that the holes (rings 1..) lie strictly inside the exterior (ring 0), apart
/// from it and from each other, none inside another.
fn check_arrangement(rings: &[Valid]) -> Result<()> {
    if let Some(((r1, e1), (r2, e2))) = first_touching_rings(rings) {
        let why = if r1 == 0 {
            format!(
                "{} must lie strictly inside the exterior, without touching it",
                ring_name(r2)
            )
        } else {
            "holes must be disjoint, without touching each other".to_string()
        };
        return Err(Error::InvalidPolygon(format!(
            "edge {e1} of {} and edge {e2} of {} intersect (edges {} and {} of the polygon); {why}",
            ring_name(r1),
            ring_name(r2),
            global_edge(rings, r1, e1),
            global_edge(rings, r2, e2),
        )));
    }
    // No two rings touch, so each ring lies wholly inside or outside each other one,
    // and one vertex decides.
    for r in 1..rings.len() {
        let p = &rings[r].points[0];
        if !strictly_inside(&rings[0].points, p) {
            return Err(Error::InvalidPolygon(format!(
                "{} lies outside the exterior (its vertex 0 is ({}, {})); a hole must lie strictly inside the exterior",
                ring_name(r),
                short(p.x),
                short(p.y)
            )));
        }
    }
    let boxes: Vec<(Point2<f64>, Point2<f64>)> =
        rings.iter().map(|r| bounding_box(&r.points)).collect();
    for (r, ring) in rings.iter().enumerate().skip(1) {
        let p = &ring.points[0];
        for (other, (around, (lo, hi))) in rings.iter().zip(&boxes).enumerate().skip(1) {
            let in_box = p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y;
            if other != r && in_box && strictly_inside(&around.points, p) {
                return Err(Error::InvalidPolygon(format!(
                    "{} lies inside {}; holes must not be nested",
                    ring_name(r),
                    ring_name(other)
                )));
            }
        }
    }
    Ok(())
}

impl Polygon {
    /// Validates an exterior ring and hole rings and builds the polygon with holes.
    ///
    /// Each ring is validated as [`Polygon::new`] validates a polygon (errors are
    /// prefixed with the ring: `the exterior: ...`, `hole 1: ...`, with vertex and
    /// edge indices within that ring), in either orientation; then every hole must lie
    /// strictly inside the exterior, the rings may not touch or cross (the error names
    /// both edges, within their rings and in the polygon's numbering), and no hole may
    /// lie inside another. Without holes this is [`Polygon::new`].
    ///
    /// The vertices are kept in the caller's order, exterior first: edge `i` starts
    /// at vertex `i` and ends at the next vertex of its ring. The area, centroid and
    /// `rho` are those of the material (the exterior's region less the holes).
    ///
    /// # Errors
    /// [`Error::InvalidPolygon`] naming the ring and the vertex or edges at fault.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::Polygon;
    /// let outer = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    /// let hole = vec![[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]];
    /// let washer = Polygon::with_holes(&outer, &[hole]).unwrap();
    /// assert_eq!((washer.area(), washer.n_edges(), washer.n_holes()), (12.0, 8, 1));
    /// assert_eq!(washer.inward_normal(4), nalgebra::Vector2::new(0.0, -1.0));
    /// let outside = vec![[5.0, 1.0], [6.0, 1.0], [6.0, 2.0]];
    /// assert!(Polygon::with_holes(&outer, &[outside]).is_err());
    /// ```
    pub fn with_holes(exterior: &[[f64; 2]], holes: &[Vec<[f64; 2]>]) -> Result<Polygon> {
        if holes.is_empty() {
            return Polygon::new(exterior);
        }
        let mut rings = Vec::with_capacity(holes.len() + 1);
        rings.push(validate::simple_polygon(exterior).map_err(|e| in_ring(e, 0))?);
        for (k, hole) in holes.iter().enumerate() {
            rings.push(validate::simple_polygon(hole).map_err(|e| in_ring(e, k + 1))?);
        }
        check_arrangement(&rings)?;
        let (lower, diagonal) = (rings[0].lower, rings[0].diagonal);
        // A power of two near the size: scaling by it is exact.
        let unit = 2f64.powi(diagonal.log2().round() as i32);
        // Twice the material's area and its first moments about `lower`, in units;
        // each ring's own area and centroid about its own lower corner, so that a
        // small hole far from the exterior's corner does not cancel to nothing.
        let (mut twice, mut moment) = (0.0, nalgebra::Vector2::zeros());
        for (r, ring) in rings.iter().enumerate() {
            let (a2, c) = area_centroid(&ring.points, ring.lower, unit);
            let weight = if r == 0 { a2.abs() } else { -a2.abs() };
            twice += weight;
            moment += (c - lower) / unit * weight;
        }
        let exterior_twice = area_centroid(&rings[0].points, lower, unit).0.abs();
        if !(twice > 1e-12 * exterior_twice) {
            return Err(Error::InvalidPolygon(format!(
                "the holes leave (nearly) no material: {} of the exterior's area",
                short(twice / exterior_twice)
            )));
        }
        let centroid = lower + moment / twice * unit;
        let area = 0.5
            * (rings[0].twice_area.abs()
                - rings[1..].iter().map(|r| r.twice_area.abs()).sum::<f64>());
        // The farthest point of the material from any point is a vertex of the
        // exterior's hull, so the exterior's vertices give rho.
        let rho = checked_rho(&rings[0].points, centroid)?;
        // The material is to the left of the exterior when it runs counter-clockwise,
        // and to the left of a hole when the hole runs clockwise.
        let ccw: Vec<bool> = rings
            .iter()
            .enumerate()
            .map(|(r, ring)| (ring.twice_area > 0.0) == (r == 0))
            .collect();
        let mut ring_ends = Vec::with_capacity(rings.len());
        let mut points = Vec::with_capacity(rings.iter().map(|r| r.points.len()).sum());
        for ring in rings {
            points.extend(ring.points);
            ring_ends.push(points.len());
        }
        Ok(Polygon::from_rings(
            points, ring_ends, &ccw, area, centroid, rho,
        ))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn square(x0: f64, y0: f64, side: f64) -> Vec<[f64; 2]> {
        vec![
            [x0, y0],
            [x0 + side, y0],
            [x0 + side, y0 + side],
            [x0, y0 + side],
        ]
    }

    /// Triangles scattered on a small grid (so that they often share points, edges
    /// and crossings exactly) inside a 10 x 10 exterior, as validated rings.
    fn scattered_rings(rng: &mut crate::test_support::Lcg, holes: usize) -> Vec<Valid> {
        let grid =
            |rng: &mut crate::test_support::Lcg| (5.0 + 4.0 * rng.signed()).round() * 0.5 + 2.5;
        let mut rings = vec![validate::simple_polygon(&square(0.0, 0.0, 10.0)).unwrap()];
        while rings.len() <= holes {
            let t = [
                [grid(rng), grid(rng)],
                [grid(rng), grid(rng)],
                [grid(rng), grid(rng)],
            ];
            if let Ok(valid) = validate::simple_polygon(&t) {
                rings.push(valid);
            }
        }
        rings
    }

    #[test]
    fn the_sweep_over_all_rings_agrees_with_the_extent_sweep() {
        let mut rng = crate::test_support::Lcg::new(7);
        let (mut touching, mut apart) = (0, 0);
        for case in 0..3000 {
            let rings = scattered_rings(&mut rng, 1 + case % 4);
            let by_extent = first_touching_rings(&rings);
            let by_sweep = touching_rings_by_sweep(&rings);
            assert_eq!(by_extent.is_some(), by_sweep.is_some(), "case {case}");
            if let Some(((r1, e1), (r2, e2))) = by_sweep {
                // The pair found joins two rings and really touches.
                assert_ne!(r1, r2, "case {case}");
                let edge = |r: usize, e: usize| {
                    let p = &rings[r].points;
                    (p[e], p[(e + 1) % p.len()])
                };
                let ((a, b), (c, d)) = (edge(r1, e1), edge(r2, e2));
                assert!(segments_touch(&a, &b, &c, &d), "case {case}");
                touching += 1;
            } else {
                apart += 1;
            }
        }
        assert!(touching > 300 && apart > 300, "{touching} {apart}");
    }

    #[test]
    fn interleaved_slanted_combs_are_checked_in_n_log_n() {
        // A hole shaped like a comb whose 20,000 teeth lean at 45 degrees inside a
        // slanted exterior: every tooth overlaps many others along both axes.
        let teeth = 20_000;
        let mut hole = Vec::with_capacity(2 * teeth + 2);
        for i in 0..teeth {
            let x = i as f64;
            hole.push([x, 1.0]);
            hole.push([x + 50.0, 51.0]);
            hole.push([x + 50.5, 51.0]);
            hole.push([x + 0.5, 1.0]);
        }
        let last = teeth as f64;
        hole.push([last, 0.5]);
        hole.push([0.0, 0.5]);
        let exterior = [
            [-1.0, -1.0],
            [last + 60.0, -1.0],
            [last + 60.0, 60.0],
            [-1.0, 60.0],
        ];
        let started = std::time::Instant::now();
        let p = Polygon::with_holes(&exterior, &[hole]);
        assert!(p.is_ok(), "{:?}", p.err());
        // Not a timing assertion on the result: a quadratic check would take minutes.
        assert!(started.elapsed().as_secs() < 60);
    }

    fn message(result: Result<Polygon>) -> String {
        match result {
            Err(Error::InvalidPolygon(m)) => m,
            other => panic!("expected an invalid polygon, got {other:?}"),
        }
    }

    #[test]
    fn a_centred_square_hole_takes_its_area_out() {
        let p = Polygon::with_holes(&square(0., 0., 4.), &[square(1., 1., 2.)]).unwrap();
        assert_eq!(p.area(), 12.0);
        assert_eq!(p.centroid(), Point2::new(2.0, 2.0));
        assert_eq!(p.rho(), 8f64.sqrt());
        assert_eq!(p.perimeter(), 24.0);
        assert!(!p.is_convex() && p.is_ccw());
        assert_eq!((p.n_edges(), p.n_holes(), p.exterior().len()), (8, 1, 4));
        assert_eq!(p.hole(0)[0], Point2::new(1.0, 1.0));
    }

    #[test]
    fn a_tiny_hole_far_from_the_corner_keeps_the_centroid_finite() {
        // A 1e-8 right triangle at (1, 1) in a 4 x 4 square: area 0.5e-16 out.
        let p = Polygon::with_holes(
            &[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
            &[vec![[1.0, 1.0], [1.0, 1.0 + 1e-8], [1.0 + 1e-8, 1.0]]],
        )
        .unwrap();
        let (c, a) = (p.centroid(), 0.5e-16);
        let expected = (2.0 * 16.0 - (1.0 + 1e-8 / 3.0) * a) / (16.0 - a);
        assert!((c.x - expected).abs() < 1e-14 && (c.y - expected).abs() < 1e-14);
        assert!((p.area() - 16.0).abs() < 1e-14);
    }

    #[test]
    fn an_off_centre_hole_moves_the_centroid_by_the_composite_area_formula() {
        // 16 * (2, 2) - 1 * (1.5, 1.5) over 15.
        let p = Polygon::with_holes(&square(0., 0., 4.), &[square(1., 1., 1.)]).unwrap();
        assert_eq!(p.area(), 15.0);
        let expected = (16.0 * 2.0 - 1.5) / 15.0;
        assert!((p.centroid().x - expected).abs() < 1e-14);
        assert!((p.centroid().y - expected).abs() < 1e-14);
        assert!((p.rho() - expected * 2f64.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn hole_normals_point_into_the_material_in_either_orientation() {
        let ccw_hole = square(1., 1., 2.);
        let mut cw_hole = ccw_hole.clone();
        cw_hole.reverse();
        let mut cw_outer = square(0., 0., 4.);
        cw_outer.reverse();
        for outer in [square(0., 0., 4.), cw_outer] {
            for hole in [ccw_hole.clone(), cw_hole.clone()] {
                let p = Polygon::with_holes(&outer, &[hole]).unwrap();
                for e in 0..p.n_edges() {
                    let mid = p.point_on_edge(e, 0.5);
                    let inside = mid + p.inward_normal(e) * 0.1;
                    // Material: within the outer square and outside the hole.
                    let in_outer =
                        inside.x > 0.0 && inside.x < 4.0 && inside.y > 0.0 && inside.y < 4.0;
                    let in_hole =
                        inside.x > 1.0 && inside.x < 3.0 && inside.y > 1.0 && inside.y < 3.0;
                    assert!(in_outer && !in_hole, "edge {e}: {inside}");
                }
            }
        }
    }

    #[test]
    fn perimeter_coordinates_run_over_the_exterior_then_each_hole() {
        let p = Polygon::with_holes(
            &square(0., 0., 10.),
            &[square(1., 1., 2.), square(5., 5., 3.)],
        )
        .unwrap();
        // 40 + 8 + 12 = 60.
        assert_eq!(p.perimeter(), 60.0);
        assert_eq!(p.perimeter_coordinate(4, 0.0), 40.0 / 60.0);
        assert_eq!(p.perimeter_coordinate(8, 0.0), 48.0 / 60.0);
        assert_eq!(p.locate(41.0 / 60.0), (4, 0.5));
        // The last edge of each ring closes it.
        assert_eq!(p.edge(7), (Point2::new(1.0, 3.0), Point2::new(1.0, 1.0)));
        assert_eq!(p.edge(11), (Point2::new(5.0, 8.0), Point2::new(5.0, 5.0)));
        assert_eq!(
            (p.next_vertex(7), p.next_vertex(3), p.next_vertex(5)),
            (4, 0, 6)
        );
        assert_eq!(
            (p.previous_edge(4), p.previous_edge(0), p.previous_edge(9)),
            (7, 3, 8)
        );
        assert_eq!((p.ring_of(3), p.ring_of(4), p.ring_of(11)), (0, 1, 2));
        // Projection and ray casts see the holes.
        let proj = p.project(Point2::new(2.0, 2.2));
        assert_eq!(proj.edge, 6);
        assert!((proj.distance - 0.8).abs() < 1e-15);
        let hit = p.cast_ray(Point2::new(2.0, 2.0), Vector2::new(1.0, 0.0), 100.0);
        assert!((hit.unwrap() - 1.0).abs() < 1e-14, "{hit:?}");
    }

    #[test]
    fn many_edges_project_through_the_index_onto_every_ring() {
        let circle = |cx: f64, cy: f64, r: f64, n: usize| -> Vec<[f64; 2]> {
            (0..n)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    [cx + r * a.cos(), cy + r * a.sin()]
                })
                .collect()
        };
        let p = Polygon::with_holes(&circle(0., 0., 10., 40), &[circle(0., 0., 3., 30)]).unwrap();
        let proj = p.project(Point2::new(2.0, 0.1));
        assert!(p.ring_of(proj.edge) == 1, "{proj:?}");
        let proj = p.project(Point2::new(8.0, 0.1));
        assert!(p.ring_of(proj.edge) == 0, "{proj:?}");
        assert!(
            p.cast_ray(Point2::new(0.0, 0.0), Vector2::new(0.0, 1.0), 100.0)
                .unwrap()
                < 3.0
        );
    }

    #[test]
    fn bad_holes_name_the_ring_and_the_edges() {
        let outer = square(0., 0., 4.);
        // Touching the exterior at a vertex of the hole on edge 0.
        let touching = vec![[2.0, 0.0], [3.0, 1.0], [1.0, 1.0]];
        let m = message(Polygon::with_holes(&outer, &[touching]));
        assert!(m.contains("edge 0 of the exterior and edge 0 of hole 0 intersect (edges 0 and 4 of the polygon)"), "{m}");
        assert!(m.contains("strictly inside"), "{m}");
        let crossing = square(3., 1., 2.);
        let m = message(Polygon::with_holes(&outer, &[crossing]));
        assert!(
            m.contains("of the exterior and edge") && m.contains("hole 0"),
            "{m}"
        );
        let m = message(Polygon::with_holes(&outer, &[square(5., 5., 1.)]));
        assert!(m.contains("hole 0 lies outside the exterior"), "{m}");
        let m = message(Polygon::with_holes(
            &outer,
            &[square(0.5, 0.5, 1.), square(1., 1., 1.)],
        ));
        assert!(
            m.contains("of hole 0 and edge") && m.contains("of hole 1 intersect"),
            "{m}"
        );
        assert!(m.contains("disjoint"), "{m}");
        let m = message(Polygon::with_holes(
            &outer,
            &[square(0.5, 0.5, 3.), square(1., 1., 1.)],
        ));
        assert!(m.contains("hole 1 lies inside hole 0"), "{m}");
        let bowtie = vec![[1., 1.], [2., 2.], [2., 1.], [1., 2.]];
        let m = message(Polygon::with_holes(&outer, &[square(2.5, 2.5, 1.), bowtie]));
        assert!(m.starts_with("hole 1: edges 0 and 2 intersect"), "{m}");
        let m = message(Polygon::with_holes(
            &outer,
            &[vec![[1., 1.], [2., 2.], [3., 3.]]],
        ));
        assert!(m.starts_with("hole 0:") && m.contains("zero area"), "{m}");
        let m = message(Polygon::with_holes(&outer, &[vec![[1., 1.], [2., 2.]]]));
        assert!(m.contains("hole 0: a polygon needs at least 3"), "{m}");
        let m = message(Polygon::with_holes(
            &[[0., 0.], [1., 1.], [1., 0.], [0., 1.]],
            &[square(0.4, 0.1, 0.1)],
        ));
        assert!(
            m.starts_with("the exterior: edges 0 and 2 intersect"),
            "{m}"
        );
        let m = message(Polygon::with_holes(
            &outer,
            &[vec![[1., 1.], [f64::NAN, 2.], [2., 1.]]],
        ));
        assert!(m.starts_with("hole 0: vertex 1"), "{m}");
    }

    #[test]
    fn a_comb_of_long_teeth_with_a_hole_in_its_spine_is_swept_along_its_teeth() {
        // 20,000 teeth 990 long: along x every tooth overlaps every other.
        let teeth = 20_000;
        let mut outer = vec![[0.0, 0.0]];
        for k in 0..teeth {
            let y = 2.0 * k as f64;
            outer.extend([[1000.0, y], [1000.0, y + 1.0]]);
            if k + 1 < teeth {
                outer.extend([[10.0, y + 1.0], [10.0, y + 2.0]]);
            }
        }
        outer.push([0.0, 2.0 * teeth as f64 - 1.0]);
        let top = 2.0 * teeth as f64 - 1.5;
        let hole = vec![[2.0, 0.5], [8.0, 0.5], [8.0, top], [2.0, top]];
        let p = Polygon::with_holes(&outer, &[hole]).unwrap();
        assert_eq!(p.n_holes(), 1);
        let crossing = vec![[12.0, 0.5], [20.0, 0.5], [20.0, 1.5], [12.0, 1.5]];
        let m = message(Polygon::with_holes(&outer, &[crossing]));
        assert!(m.contains("of the exterior and edge"), "{m}");
    }

    #[test]
    fn no_holes_is_the_plain_polygon() {
        let plain = Polygon::new(&square(0., 0., 4.)).unwrap();
        let same = Polygon::with_holes(&square(0., 0., 4.), &[]).unwrap();
        assert_eq!(
            (plain.area(), plain.centroid(), plain.rho()),
            (same.area(), same.centroid(), same.rho())
        );
        assert!(same.is_convex() && same.n_holes() == 0);
        assert_eq!(same.ring_edges(0), 0..4);
    }
}
