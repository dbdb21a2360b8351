//! Whether any two edges of a closed polyline touch, in O(n log n): a Shamos–Hoey sweep with exact predicates.
//!
//! The sweep visits the edges' end points in lexicographic order (x, then y: a sweep
//! line turned by an infinitesimal angle, so vertical edges need no special case) and
//! keeps the edges that cross the line ordered from bottom to top. Two edges that
//! share a point other than the vertex joining consecutive edges are neighbours in
//! that order at some event no later than the leftmost such point (Shamos and Hoey,
//! 1976), so only neighbours are ever tested, each with the exact test of
//! [`segments_touch`]. The order itself needs no sweep position: of two edges that
//! cross the sweep line together, the one whose left end comes first is the
//! reference, and the other lies above it when its left end (or, when that is on the
//! reference's line, its right end) is to the left of the reference directed
//! rightwards — an exact orientation sign, consistent for edges that do not cross.
//! The sweep stops at the first touching pair, before any crossing could make the
//! order inconsistent.

use super::points::orient;
use nalgebra::Point2;
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// Lexicographic order of points (x, then y); the coordinates are finite, and -0 equals 0.
fn lexicographic(a: &Point2<f64>, b: &Point2<f64>) -> Ordering {
    let by = |p: f64, q: f64| p.partial_cmp(&q).unwrap_or(Ordering::Equal);
    by(a.x, b.x).then(by(a.y, b.y))
}

/// An edge with its end points in sweep order.
#[derive(Clone, Copy, Debug)]
struct Swept {
    left: Point2<f64>,
    right: Point2<f64>,
    edge: usize,
}

impl Swept {
    /// Whether `self` lies below `other` on the sweep line they both cross, with
    /// `self` the reference (its left end comes first).
    fn below(&self, other: &Swept) -> Ordering {
        let mut side = orient(&self.left, &self.right, &other.left);
        if side == 0.0 {
            side = orient(&self.left, &self.right, &other.right);
        }
        if side > 0.0 {
            Ordering::Less
        } else if side < 0.0 {
            Ordering::Greater
        } else {
            self.edge.cmp(&other.edge)
        }
    }
}

impl PartialEq for Swept {
    fn eq(&self, other: &Self) -> bool {
        self.edge == other.edge
    }
}

impl Eq for Swept {}

impl PartialOrd for Swept {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Swept {
    fn cmp(&self, other: &Self) -> Ordering {
        if self.edge == other.edge {
            return Ordering::Equal;
        }
        match lexicographic(&self.left, &other.left).then(self.edge.cmp(&other.edge)) {
            Ordering::Greater => other.below(self).reverse(),
            _ => self.below(other),
        }
    }
}

/// Whether `q`, known to be collinear with segment `a b`, lies within its bounding box.
fn within_box(a: &Point2<f64>, b: &Point2<f64>, q: &Point2<f64>) -> bool {
    q.x >= a.x.min(b.x) && q.x <= a.x.max(b.x) && q.y >= a.y.min(b.y) && q.y <= a.y.max(b.y)
}

/// Exact test whether closed segments `a b` and `c d` share any point.
pub(super) fn segments_touch(
    a: &Point2<f64>,
    b: &Point2<f64>,
    c: &Point2<f64>,
    d: &Point2<f64>,
) -> bool {
    let d1 = orient(a, b, c);
    let d2 = orient(a, b, d);
    let d3 = orient(c, d, a);
    let d4 = orient(c, d, b);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && within_box(a, b, c))
        || (d2 == 0.0 && within_box(a, b, d))
        || (d3 == 0.0 && within_box(c, d, a))
        || (d4 == 0.0 && within_box(c, d, b))
}

/// The first pair of edges `(i, j)`, `i < j`, of the closed polyline `pts` (edge `i`
/// from vertex `i` to vertex `i + 1`) that share a point, ignoring the vertex that
/// joins consecutive edges; `None` when there is none. The vertices must be distinct
/// (so that no two events share a point), and consecutive edges that overlap (fold
/// back) must have been rejected before: they are not tested.
///
/// Most polygons are decided by a sweep over the edges' x-extents, which tests every
/// pair of edges whose x-extents overlap: a handful per edge for a convex or gently
/// concave boundary. When the pairs exceed a few per edge (combs, spirals: up to n²/4
/// of them) it hands over to the Shamos–Hoey sweep, which is O(n log n) whatever the
/// shape. Both tests are exact; the first reports the same pair as any exhaustive
/// search in the order of the extents' left ends.
///
/// Both sweeps run along x or along y, whichever the boundary turns back along fewer
/// times (a comb whose teeth run along x is swept along y, where its edges' extents
/// barely overlap); sweeping along y is sweeping the points turned by a right angle,
/// `(x, y) -> (y, -x)`, which is exact and keeps every orientation.
pub(super) fn first_touching_pair(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
    let turned: Vec<Point2<f64>>;
    let pts = if reversals(pts, |p| p.y) < reversals(pts, |p| p.x) {
        turned = pts.iter().map(|p| Point2::new(p.y, -p.x)).collect();
        &turned[..]
    } else {
        pts
    };
    let budget = 4 * pts.len() + 64;
    match extent_sweep(pts, budget) {
        Ok(pair) => pair,
        Err(()) => shamos_hoey(pts),
    }
}

/// How many times the closed polyline `pts` turns back along the coordinate `axis`.
fn reversals(pts: &[Point2<f64>], axis: impl Fn(&Point2<f64>) -> f64) -> usize {
    let n = pts.len();
    let mut last = 0.0f64;
    let mut count = 0;
    for i in 0..=n {
        let step = axis(&pts[(i + 1) % n]) - axis(&pts[i % n]);
        if step != 0.0 {
            if step * last < 0.0 && i < n {
                count += 1;
            }
            last = step;
        }
    }
    count
}

/// The sweep over x-extents, giving up (`Err`) after `budget` pair tests.
fn extent_sweep(pts: &[Point2<f64>], budget: usize) -> Result<Option<(usize, usize)>, ()> {
    let n = pts.len();
    let min_x = |i: usize| pts[i].x.min(pts[(i + 1) % n].x);
    let max_x = |i: usize| pts[i].x.max(pts[(i + 1) % n].x);
    let mut order: Vec<(f64, usize)> = (0..n).map(|i| (min_x(i), i)).collect();
    order.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap_or(Ordering::Equal));
    let mut active: Vec<usize> = Vec::new();
    let mut work = 0usize;
    for &(x, i) in &order {
        work += active.len();
        if work > budget {
            return Err(());
        }
        active.retain(|&j| max_x(j) >= x);
        let (a, b) = (&pts[i], &pts[(i + 1) % n]);
        for &j in &active {
            if (i + 1) % n == j || (j + 1) % n == i {
                continue;
            }
            if segments_touch(a, b, &pts[j], &pts[(j + 1) % n]) {
                return Ok(Some((i.min(j), i.max(j))));
            }
        }
        active.push(i);
    }
    Ok(None)
}

/// The Shamos–Hoey sweep: O(n log n).
fn shamos_hoey(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
    let n = pts.len();
    let swept: Vec<Swept> = (0..n)
        .map(|edge| {
            let (a, b) = (pts[edge], pts[(edge + 1) % n]);
            if lexicographic(&a, &b) == Ordering::Greater {
                Swept {
                    left: b,
                    right: a,
                    edge,
                }
            } else {
                Swept {
                    left: a,
                    right: b,
                    edge,
                }
            }
        })
        .collect();
    // One event per vertex (the vertices are distinct): the edges that start there
    // enter the status, then those that end there leave it.
    let mut vertices: Vec<usize> = (0..n).collect();
    vertices.sort_unstable_by(|&a, &b| lexicographic(&pts[a], &pts[b]));
    let consecutive = |i: usize, j: usize| (i + 1) % n == j || (j + 1) % n == i;
    let touching = |i: usize, j: usize| -> Option<(usize, usize)> {
        if i == j || consecutive(i, j) {
            return None;
        }
        let (a, b) = (&swept[i], &swept[j]);
        segments_touch(&a.left, &a.right, &b.left, &b.right).then(|| (i.min(j), i.max(j)))
    };
    let mut status: BTreeSet<Swept> = BTreeSet::new();
    for &v in &vertices {
        let incident = [(v + n - 1) % n, v];
        let starts = |e: usize| swept[e].left == pts[v];
        for edge in incident.into_iter().filter(|&e| starts(e)) {
            let s = swept[edge];
            let below = status.range(..s).next_back().map(|b| b.edge);
            let above = status
                .range((std::ops::Bound::Excluded(s), std::ops::Bound::Unbounded))
                .next()
                .map(|a| a.edge);
            for neighbour in [below, above].into_iter().flatten() {
                if let Some(pair) = touching(edge, neighbour) {
                    return Some(pair);
                }
            }
            status.insert(s);
        }
        for edge in incident.into_iter().filter(|&e| !starts(e)) {
            let s = swept[edge];
            let below = status.range(..s).next_back().map(|b| b.edge);
            let above = status
                .range((std::ops::Bound::Excluded(s), std::ops::Bound::Unbounded))
                .next()
                .map(|a| a.edge);
            status.remove(&s);
            if let (Some(b), Some(a)) = (below, above) {
                if let Some(pair) = touching(b, a) {
                    return Some(pair);
                }
            }
        }
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::Lcg;

    /// Every pair of edges, the reference the sweep must agree with.
    fn brute_force(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
        let n = pts.len();
        for i in 0..n {
            for j in i + 1..n {
                if (i + 1) % n == j || (j + 1) % n == i {
                    continue;
                }
                if segments_touch(&pts[i], &pts[(i + 1) % n], &pts[j], &pts[(j + 1) % n]) {
                    return Some((i, j));
                }
            }
        }
        None
    }

    /// Checks both sweeps against [`brute_force`] on a closed polyline the validation
    /// would hand to the sweep (at least 3 distinct vertices, no fold-back; `None`
    /// otherwise): the same verdict, and a named pair that does touch. Returns whether
    /// the polyline is simple.
    fn check_against_every_pair(v: &[Point2<f64>]) -> Option<bool> {
        let n = v.len();
        let folds = (0..n).any(|i| {
            let (a, b, c) = (&v[i], &v[(i + 1) % n], &v[(i + 2) % n]);
            orient(a, b, c) == 0.0 && (b - a).dot(&(c - b)) < 0.0
        });
        let repeated = (0..n).any(|i| v[..i].contains(&v[i]));
        if n < 3 || folds || repeated {
            return None;
        }
        let expected = brute_force(v);
        assert_eq!(shamos_hoey(v).is_some(), expected.is_some(), "{v:?}");
        let got = first_touching_pair(v);
        assert_eq!(
            got.is_some(),
            expected.is_some(),
            "{v:?}: {got:?} vs {expected:?}"
        );
        if let Some((i, j)) = got {
            assert!(segments_touch(
                &v[i],
                &v[(i + 1) % n],
                &v[j],
                &v[(j + 1) % n]
            ));
        }
        Some(got.is_none())
    }

    fn points(v: &[[f64; 2]]) -> Vec<Point2<f64>> {
        v.iter().map(|p| Point2::new(p[0], p[1])).collect()
    }

    #[test]
    fn hand_made_cases() {
        let square = points(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]);
        assert_eq!(first_touching_pair(&square), None);
        let bowtie = points(&[[0., 0.], [1., 1.], [1., 0.], [0., 1.]]);
        assert_eq!(first_touching_pair(&bowtie), Some((0, 2)));
        // Vertex 3 touches edge 0 at its midpoint.
        let touch = points(&[[0., 0.], [2., 0.], [2., 2.], [1., 0.], [0., 2.]]);
        assert!(first_touching_pair(&touch).is_some());
        // A vertical edge touched by a vertex from the side.
        let vertical = points(&[
            [0., 0.],
            [0., 2.],
            [-1., 2.],
            [-1., 1.],
            [0., 1.5],
            [-2., 3.],
            [-2., -1.],
        ]);
        assert_eq!(
            first_touching_pair(&vertical).is_some(),
            brute_force(&vertical).is_some()
        );
    }

    /// A horizontal comb: every tooth's edges cross the sweep line at once.
    #[test]
    fn combs_are_simple() {
        for teeth in [1usize, 2, 10, 500] {
            let mut v = vec![[0.0, 0.0]];
            for k in 0..teeth {
                let y = 2.0 * k as f64;
                v.extend([[10.0, y], [10.0, y + 1.0], [1.0, y + 1.0], [1.0, y + 2.0]]);
            }
            v.push([0.0, 2.0 * teeth as f64]);
            assert_eq!(first_touching_pair(&points(&v)), None, "{teeth} teeth");
            assert_eq!(shamos_hoey(&points(&v)), None, "{teeth} teeth");
        }
    }

    /// Random vertex lists on a small integer grid (many collinear, touching and
    /// vertical edges): the sweep finds a touching pair exactly when one exists, and the
    /// pair it names does touch.
    #[test]
    fn agrees_with_every_pair_on_degenerate_grids() {
        let mut rng = Lcg::new(7);
        let mut simple = 0;
        for case in 0..20_000 {
            let n = 3 + (case % 9);
            let grid = 2.0 + (case % 5) as f64;
            let mut v: Vec<Point2<f64>> = Vec::with_capacity(n);
            while v.len() < n {
                let p = Point2::new(
                    ((rng.signed() + 1.0) * 0.5 * grid).floor(),
                    ((rng.signed() + 1.0) * 0.5 * grid).floor(),
                );
                // Consecutive vertices distinct, no fold-back (rejected before the sweep).
                if v.last() == Some(&p) {
                    continue;
                }
                v.push(p);
            }
            if v[0] == v[n - 1] {
                continue;
            }
            if check_against_every_pair(&v) == Some(true) {
                simple += 1;
            }
        }
        assert!(
            simple > 1000,
            "too few simple cases ({simple}) to mean anything"
        );
    }

    /// Star-shaped polygons of 20 to 200 vertices with random radii, rounded to a
    /// coarse grid so that some edges touch, cross or run vertical.
    #[test]
    fn agrees_with_every_pair_on_rounded_stars() {
        let mut rng = Lcg::new(11);
        let (mut simple, mut not_simple) = (0, 0);
        for case in 0..600 {
            let n = 20 + case % 181;
            let grid = [8.0, 20.0, 60.0][case % 3];
            let mut v: Vec<Point2<f64>> = Vec::new();
            for k in 0..n {
                let angle = std::f64::consts::TAU * (k as f64 + 0.4 * rng.signed()) / n as f64;
                let radius = grid * (0.55 + 0.45 * rng.signed());
                let p = Point2::new(
                    (radius * angle.cos()).round(),
                    (radius * angle.sin()).round(),
                );
                if v.last() != Some(&p) {
                    v.push(p);
                }
            }
            while v.len() > 3 && v[0] == v[v.len() - 1] {
                v.pop();
            }
            match check_against_every_pair(&v) {
                Some(true) => simple += 1,
                Some(false) => not_simple += 1,
                None => {}
            }
        }
        assert!(
            simple > 50 && not_simple > 20,
            "{simple} simple, {not_simple} not"
        );
    }
}
