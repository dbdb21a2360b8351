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

/// Exact test whether closed segments `a b` and `c d` share any point (the same
/// whichever way round either segment is given).
#[inline]
pub(super) fn segments_touch(
    a: &Point2<f64>,
    b: &Point2<f64>,
    c: &Point2<f64>,
    d: &Point2<f64>,
) -> bool {
    // Disjoint bounding boxes: no common point (exact; most neighbours of a sweep).
    // The four comparisons without a branch each: which of them fails varies from
    // one pair to the next, the outcome seldom.
    let apart_x = (a.x.max(b.x) < c.x.min(d.x)) | (c.x.max(d.x) < a.x.min(b.x));
    let apart_y = (a.y.max(b.y) < c.y.min(d.y)) | (c.y.max(d.y) < a.y.min(b.y));
    if apart_x | apart_y {
        return false;
    }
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
/// Most polygons are decided by the sweep over monotone chains ([`chain_sweep`]),
/// `O(n log c)` for at most `c` chains crossing the sweep line at once (2 for a convex
/// polygon, a few per turn of a spiral, 2 or 3 for a comb swept across its teeth);
/// when so many cross at once that keeping them in order would cost more than
/// [`chain_limit`], the edge-by-edge Shamos–Hoey sweep ([`shamos_hoey`]) takes
/// over, `O(n log n)` whatever the shape. Both are exact and give the same verdict.
///
/// Both sweeps run along x or along y, whichever the boundary turns back along fewer
/// times (a comb whose teeth run along x is swept along y, where it has 2 chains); sweeping along y is sweeping the points turned by a right angle,
/// `(x, y) -> (y, -x)`, which is exact and keeps every orientation.
pub(super) fn first_touching_pair(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
    if pts.len() <= FEW_EDGES {
        return every_pair(pts);
    }
    let turned: Vec<Point2<f64>>;
    let (along_x, along_y) = reversals(pts);
    let pts = if along_y < along_x {
        turned = pts.iter().map(|p| Point2::new(p.y, -p.x)).collect();
        &turned[..]
    } else {
        pts
    };
    match chain_sweep(pts, chain_limit(pts.len())) {
        Ok(pair) => pair,
        Err(()) => shamos_hoey(pts),
    }
}

/// Polygons of at most this many edges test every pair of edges: fewer than 120
/// tests, most rejected by their bounding boxes, and nothing to allocate.
const FEW_EDGES: usize = 16;

/// The first touching pair in the order `(0, 2), (0, 3), ..., (1, 3), ...`.
fn every_pair(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
    let n = pts.len();
    let next = |e: usize| if e + 1 == n { 0 } else { e + 1 };
    for i in 0..n {
        for j in i + 2..n {
            if next(j) == i {
                continue;
            }
            if segments_touch(&pts[i], &pts[next(i)], &pts[j], &pts[next(j)]) {
                return Some((i, j));
            }
        }
    }
    None
}

/// The most status entries [`chain_sweep`] may shift for `n` vertices before it hands
/// over: `O(n)`, so that the whole check stays `O(n log n)`.
fn chain_limit(n: usize) -> usize {
    32 * n + 4096
}

/// Whether edge `e` of `pts` runs up in sweep order (its first vertex comes first).
#[inline]
fn runs_up(pts: &[Point2<f64>], e: usize) -> bool {
    let n = pts.len();
    lexicographic(&pts[e], &pts[if e + 1 == n { 0 } else { e + 1 }]) == Ordering::Less
}

/// An edge in the event queue of [`chain_sweep`], ordered by its right end `(x, y)`
/// (the event where its chain moves on): the smallest first in a max-heap.
struct Pending {
    x: f64,
    y: f64,
    edge: usize,
}

impl Pending {
    fn new(right: &Point2<f64>, edge: usize) -> Pending {
        Pending {
            x: right.x,
            y: right.y,
            edge,
        }
    }
}

/// Whether `(ax, ay)` comes before `(bx, by)` in sweep order (finite coordinates).
#[inline]
fn before(ax: f64, ay: f64, bx: f64, by: f64) -> bool {
    ax < bx || (ax == bx && ay < by)
}

impl PartialEq for Pending {
    fn eq(&self, other: &Self) -> bool {
        self.edge == other.edge
    }
}

impl Eq for Pending {}

impl PartialOrd for Pending {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Pending {
    fn cmp(&self, other: &Self) -> Ordering {
        if before(self.x, self.y, other.x, other.y) {
            Ordering::Greater
        } else if before(other.x, other.y, self.x, self.y) {
            Ordering::Less
        } else {
            other.edge.cmp(&self.edge)
        }
    }
}

/// The Shamos–Hoey sweep over x-monotone chains (`Err` once its insertions and
/// removals have shifted more than `max_shifts` status entries).
///
/// The boundary splits into chains, maximal runs of edges that all run up (or all
/// down) in sweep order; a chain crosses the sweep line once, so the status holds
/// chains, each at its current edge, in a vector ordered from bottom to top. The
/// events are the vertices in sweep order, merged from the chains (each already
/// sorted) with a heap of the current edges' right ends: a chain starts at a local
/// minimum (two chains: inserted, each tested against its new neighbours), moves on
/// at an interior vertex (its new edge takes the old one's place and is tested against
/// both neighbours: the pairs an edge-by-edge sweep tests there) and ends at a local
/// maximum (removed, its two neighbours tested against each other). The comparisons
/// and the touching test are those of the edge-by-edge sweep ([`shamos_hoey`]), so the
/// verdict is the same; a vertex costs a heap step and one or two touching tests,
/// `O(log c)` for at most `c` chains at once, and an insertion or removal shifts the
/// entries above it.
fn chain_sweep(pts: &[Point2<f64>], max_shifts: usize) -> Result<Option<(usize, usize)>, ()> {
    let n = pts.len();
    let up: Vec<bool> = (0..n).map(|e| runs_up(pts, e)).collect();
    let previous = |e: usize| if e == 0 { n - 1 } else { e - 1 };
    let next = |e: usize| if e + 1 == n { 0 } else { e + 1 };
    // Two chains start at each local minimum: the edge into it runs down, the edge out up.
    let mut minima: Vec<usize> = (0..n).filter(|&v| !up[previous(v)] && up[v]).collect();
    let mut shifts = 0usize;
    minima.sort_unstable_by(|&a, &b| lexicographic(&pts[a], &pts[b]));
    let swept = |e: usize| {
        let (a, b) = (pts[e], pts[next(e)]);
        if up[e] {
            Swept {
                left: a,
                right: b,
                edge: e,
            }
        } else {
            Swept {
                left: b,
                right: a,
                edge: e,
            }
        }
    };
    let right_end = |e: usize| if up[e] { &pts[next(e)] } else { &pts[e] };
    let touching = |i: usize, j: usize| -> Option<(usize, usize)> {
        if i == j || next(i) == j || next(j) == i {
            return None;
        }
        // The test does not depend on the order of either edge's ends.
        segments_touch(&pts[i], &pts[next(i)], &pts[j], &pts[next(j)]).then(|| (i.min(j), i.max(j)))
    };
    // The current edges of the chains crossing the sweep line, bottom to top, and each
    // current edge's place in it.
    let mut status: Vec<usize> = Vec::with_capacity(2 * minima.len());
    let mut slot: Vec<usize> = vec![0; n];
    let mut queue: std::collections::BinaryHeap<Pending> =
        std::collections::BinaryHeap::with_capacity(2 * minima.len());
    let mut minima = minima.into_iter().peekable();
    loop {
        let start = match (minima.peek(), queue.peek()) {
            (Some(&v), Some(top)) => before(pts[v].x, pts[v].y, top.x, top.y),
            (Some(_), None) => true,
            (None, Some(_)) => false,
            (None, None) => return Ok(None),
        };
        if start {
            let Some(v) = minima.next() else {
                return Ok(None);
            };
            for edge in [previous(v), v] {
                let s = swept(edge);
                let at = status.partition_point(|&other| swept(other) < s);
                for neighbour in [at.checked_sub(1), Some(at)] {
                    if let Some(&other) = neighbour.and_then(|k| status.get(k)) {
                        if let Some(pair) = touching(edge, other) {
                            return Ok(Some(pair));
                        }
                    }
                }
                shifts += status.len() - at;
                if shifts > max_shifts {
                    return Err(());
                }
                status.insert(at, edge);
                for (k, &e) in status.iter().enumerate().skip(at) {
                    slot[e] = k;
                }
                queue.push(Pending::new(right_end(edge), edge));
            }
            continue;
        }
        let Some(mut top) = queue.peek_mut() else {
            return Ok(None);
        };
        let edge = top.edge;
        let at = slot[edge];
        // The chain goes on along the other edge at its right end, if that runs the same way.
        let following = if up[edge] { next(edge) } else { previous(edge) };
        if up[following] == up[edge] {
            // The queue's top moves on to the new edge's right end (one sift down).
            *top = Pending::new(right_end(following), following);
            drop(top);
            status[at] = following;
            slot[following] = at;
            for neighbour in [at.checked_sub(1), Some(at + 1)] {
                if let Some(&other) = neighbour.and_then(|k| status.get(k)) {
                    if let Some(pair) = touching(following, other) {
                        return Ok(Some(pair));
                    }
                }
            }
        } else {
            std::collections::binary_heap::PeekMut::pop(top);
            shifts += status.len() - at;
            if shifts > max_shifts {
                return Err(());
            }
            status.remove(at);
            for (k, &e) in status.iter().enumerate().skip(at) {
                slot[e] = k;
            }
            if at > 0 {
                if let Some(&above) = status.get(at) {
                    if let Some(pair) = touching(status[at - 1], above) {
                        return Ok(Some(pair));
                    }
                }
            }
        }
    }
}

/// How many times the closed polyline `pts` turns back along x, and along y (one pass
/// for both).
fn reversals(pts: &[Point2<f64>]) -> (usize, usize) {
    let n = pts.len();
    let (mut last_x, mut last_y) = (0.0f64, 0.0f64);
    let (mut count_x, mut count_y) = (0, 0);
    let wrap = |i: usize| if i >= n { i - n } else { i };
    for i in 0..=n {
        let (from, to) = (pts[wrap(i)], pts[wrap(i + 1)]);
        let (step_x, step_y) = (to.x - from.x, to.y - from.y);
        if step_x != 0.0 {
            count_x += usize::from(step_x * last_x < 0.0 && i < n);
            last_x = step_x;
        }
        if step_y != 0.0 {
            count_y += usize::from(step_y * last_y < 0.0 && i < n);
            last_y = step_y;
        }
    }
    (count_x, count_y)
}

/// The Shamos–Hoey sweep: O(n log n).
fn shamos_hoey(pts: &[Point2<f64>]) -> Option<(usize, usize)> {
    shamos_hoey_rings(pts, &[pts.len()])
}

/// The first pair of edges `(i, j)`, `i < j`, of several closed rings laid end to end
/// in `pts` (ring `r` holds the vertices `ends[r - 1]..ends[r]`, from 0 for the first;
/// edge `i` runs from vertex `i` to the next vertex of its ring) that share a point,
/// ignoring the vertex joining consecutive edges of a ring; `None` when there is none.
/// The edge-by-edge Shamos–Hoey sweep, O(n log n) whatever the rings' shapes. Each
/// ring's vertices must be distinct, and consecutive edges that fold back must have
/// been rejected before; a point shared by two rings is reported as its two edges.
pub(super) fn first_touching_pair_of_rings(
    pts: &[Point2<f64>],
    ends: &[usize],
) -> Option<(usize, usize)> {
    shamos_hoey_rings(pts, ends)
}

/// [`first_touching_pair_of_rings`]'s sweep.
fn shamos_hoey_rings(pts: &[Point2<f64>], ends: &[usize]) -> Option<(usize, usize)> {
    let n = pts.len();
    // The next and previous vertex of each vertex round its ring.
    let mut next = vec![0; n];
    let mut prev = vec![0; n];
    let mut start = 0;
    for &end in ends {
        for v in start..end {
            next[v] = if v + 1 == end { start } else { v + 1 };
            prev[v] = if v == start { end - 1 } else { v - 1 };
        }
        start = end;
    }
    let swept: Vec<Swept> = (0..n)
        .map(|edge| {
            let (a, b) = (pts[edge], pts[next[edge]]);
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
    // One event per vertex: the edges that start there enter the status, then those
    // that end there leave it. Vertices are distinct within a ring; a point shared by
    // two rings is where their edges touch.
    let mut vertices: Vec<usize> = (0..n).collect();
    vertices.sort_unstable_by(|&a, &b| lexicographic(&pts[a], &pts[b]));
    if let Some(pair) = vertices
        .windows(2)
        .find(|w| lexicographic(&pts[w[0]], &pts[w[1]]) == Ordering::Equal)
    {
        return Some((pair[0].min(pair[1]), pair[0].max(pair[1])));
    }
    let consecutive = |i: usize, j: usize| next[i] == j || next[j] == i;
    let touching = |i: usize, j: usize| -> Option<(usize, usize)> {
        if i == j || consecutive(i, j) {
            return None;
        }
        let (a, b) = (&swept[i], &swept[j]);
        segments_touch(&a.left, &a.right, &b.left, &b.right).then(|| (i.min(j), i.max(j)))
    };
    let mut status: BTreeSet<Swept> = BTreeSet::new();
    for &v in &vertices {
        let incident = [prev[v], v];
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
        assert_eq!(every_pair(v), expected, "{v:?}");
        let chains = chain_sweep(v, usize::MAX).unwrap();
        assert_eq!(chain_sweep(v, 0).unwrap_or(chains), chains);
        assert_eq!(chains.is_some(), expected.is_some(), "{v:?}: {chains:?}");
        if let Some((i, j)) = chains {
            assert!(segments_touch(
                &v[i],
                &v[(i + 1) % n],
                &v[j],
                &v[(j + 1) % n]
            ));
        }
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

    /// A comb of `teeth` teeth along x (its teeth all cross one vertical line).
    fn comb(teeth: usize) -> Vec<Point2<f64>> {
        let mut v = vec![[0.0, 0.0]];
        for k in 0..teeth {
            let y = 2.0 * k as f64;
            v.extend([[10.0, y], [10.0, y + 1.0], [1.0, y + 1.0], [1.0, y + 2.0]]);
        }
        v.push([0.0, 2.0 * teeth as f64]);
        points(&v)
    }

    /// A two-armed spiral strip of `2 half` vertices and `turns` turns: the outer arm
    /// in, the inner arm back out (about `4 turns` chains along either axis).
    fn spiral(half: usize, turns: f64) -> Vec<Point2<f64>> {
        let arm = |i: usize, offset: f64| {
            let a = std::f64::consts::TAU * turns * i as f64 / half as f64;
            let r = 1.0 + a + offset;
            Point2::new(r * a.cos(), r * a.sin())
        };
        let mut v: Vec<Point2<f64>> = (0..half).map(|i| arm(i, 0.0)).collect();
        v.extend((0..half).rev().map(|i| arm(i, 2.0)));
        v
    }

    /// Combs and spirals of several sizes, simple and with one vertex moved so that
    /// edges cross (onto another arm, into another tooth) or touch (onto another
    /// vertex's edge): every sweep agrees with every pair.
    #[test]
    fn combs_and_spirals_agree_with_every_pair() {
        let mut cases: Vec<Vec<Point2<f64>>> = Vec::new();
        for teeth in [1usize, 3, 40, 250] {
            cases.push(comb(teeth));
            cases.push(comb(teeth).iter().map(|p| Point2::new(p.y, p.x)).collect());
        }
        for (half, turns) in [(40usize, 1.5), (200, 3.0), (1000, 10.0)] {
            cases.push(spiral(half, turns));
        }
        let mut rng = Lcg::new(23);
        let simple = cases.clone();
        for v in &simple {
            let n = v.len();
            // A vertex moved onto the middle of a far edge (touching) or across it.
            for _ in 0..6 {
                let k = ((rng.signed() + 1.0) * 0.5 * n as f64) as usize % n;
                let e = (k + n / 2) % n;
                let mid = Point2::from((v[e].coords + v[(e + 1) % n].coords) * 0.5);
                let mut touched = v.clone();
                touched[k] = mid;
                cases.push(touched);
                let mut crossed = v.clone();
                crossed[k] = mid + (mid - v[k]) * 0.01;
                cases.push(crossed);
            }
        }
        let (mut yes, mut no) = (0, 0);
        for v in &cases {
            match check_against_every_pair(v) {
                Some(true) => yes += 1,
                Some(false) => no += 1,
                None => {}
            }
        }
        assert!(yes >= simple.len() && no > 40, "{yes} simple, {no} not");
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
