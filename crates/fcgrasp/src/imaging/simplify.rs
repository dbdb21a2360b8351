//! Topology-preserving simplification of a part's borders: breakpoints within a tolerance, re-split wherever a simplified edge would cross, touch or enclose another.
//!
//! Each border (a simple closed curve through pixel centres, see
//! [`regions`](super::regions)) is first simplified on its own
//! ([`breakpoints`](super::fit::breakpoints)). The simplified rings are then checked
//! together: two edges that cross, touch or fold back onto each other, or a hole
//! whose first vertex falls outside the outer ring or inside another hole, mark the
//! edges at fault, and each marked edge is split at its border pixel farthest from
//! its chord (the Douglas–Peucker split). Splitting only adds breakpoints, so every
//! border pixel stays within the tolerance; and since at worst every border pixel is
//! a breakpoint (the borders themselves are simple and disjoint), the loop ends with
//! rings that are simple, disjoint and properly nested.

use super::fit::{breakpoints, segment_distance};
use imageproc::point::Point;

/// A closed border: its pixels and their coordinates.
pub(super) struct Border<'a> {
    /// The traced pixels.
    pub(super) pixels: &'a [Point<i32>],
    /// Their pixel-centre coordinates (y up).
    pub(super) points: &'a [[f64; 2]],
}

/// `> 0` when `a b c` turn left.
fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn on_segment(a: [f64; 2], b: [f64; 2], q: [f64; 2]) -> bool {
    q[0] >= a[0].min(b[0])
        && q[0] <= a[0].max(b[0])
        && q[1] >= a[1].min(b[1])
        && q[1] <= a[1].max(b[1])
}

/// Whether the closed segments `a b` and `c d` have a point in common.
fn touch(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    if ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
        && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
    {
        return true;
    }
    (o1 == 0.0 && on_segment(a, b, c))
        || (o2 == 0.0 && on_segment(a, b, d))
        || (o3 == 0.0 && on_segment(c, d, a))
        || (o4 == 0.0 && on_segment(c, d, b))
}

/// Winding number of the closed polyline `ring` around `q` (`q` not on it).
fn winding(ring: impl Iterator<Item = [f64; 2]> + Clone, q: [f64; 2]) -> i32 {
    let mut w = 0;
    let mut it = ring.clone();
    let Some(first) = it.next() else { return 0 };
    let mut prev = first;
    for p in it.chain(std::iter::once(first)) {
        if prev[1] <= q[1] {
            if p[1] > q[1] && orient(prev, p, q) > 0.0 {
                w += 1;
            }
        } else if p[1] <= q[1] && orient(prev, p, q) < 0.0 {
            w -= 1;
        }
        prev = p;
    }
    w
}

/// The edges (ring, edge) at fault in the rings `rings[0]` (outer) and `rings[1..]`
/// (holes): edges that cross, touch or fold back, and, for a hole whose first vertex
/// is outside the outer ring or inside another hole, the hole itself (as
/// `(ring, usize::MAX)`, "wrongly nested", paired with the ring it should be
/// inside of or outside of).
pub(super) fn faults(rings: &[Vec<[f64; 2]>]) -> Vec<(usize, usize)> {
    struct Edge {
        ring: usize,
        index: usize,
        a: [f64; 2],
        b: [f64; 2],
        lo: f64,
        hi: f64,
    }
    let mut edges: Vec<Edge> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let m = ring.len();
        for k in 0..m {
            let (a, b) = (ring[k], ring[(k + 1) % m]);
            edges.push(Edge {
                ring: r,
                index: k,
                a,
                b,
                lo: a[0].min(b[0]),
                hi: a[0].max(b[0]),
            });
        }
    }
    edges.sort_by(|x, y| x.lo.total_cmp(&y.lo));
    let mut bad = Vec::new();
    for i in 0..edges.len() {
        let e = &edges[i];
        let (ylo, yhi) = (e.a[1].min(e.b[1]), e.a[1].max(e.b[1]));
        for f in &edges[i + 1..] {
            if f.lo > e.hi {
                break;
            }
            if f.a[1].max(f.b[1]) < ylo || f.a[1].min(f.b[1]) > yhi {
                continue;
            }
            let faulty = if e.ring == f.ring {
                let m = rings[e.ring].len();
                let next = |k: usize| (k + 1) % m;
                if m == 3 || next(e.index) == f.index || next(f.index) == e.index {
                    // Adjacent: they share a vertex; a fault only if they fold back.
                    let (first, second) = if next(e.index) == f.index {
                        (e, f)
                    } else {
                        (f, e)
                    };
                    let (p, q, r) = (first.a, first.b, second.b);
                    let dot = (q[0] - p[0]) * (r[0] - q[0]) + (q[1] - p[1]) * (r[1] - q[1]);
                    orient(p, q, r) == 0.0 && dot < 0.0
                } else {
                    touch(e.a, e.b, f.a, f.b)
                }
            } else {
                touch(e.a, e.b, f.a, f.b)
            };
            if faulty {
                bad.push((e.ring, e.index));
                bad.push((f.ring, f.index));
            }
        }
    }
    if bad.is_empty() {
        for h in 1..rings.len() {
            let q = rings[h][0];
            if winding(rings[0].iter().copied(), q) == 0 {
                bad.push((h, usize::MAX));
                bad.push((0, usize::MAX));
            }
            for (g, other) in rings.iter().enumerate().skip(1) {
                if g != h && winding(other.iter().copied(), q) != 0 {
                    bad.push((h, usize::MAX));
                    bad.push((g, usize::MAX));
                }
            }
        }
    }
    bad.sort_unstable();
    bad.dedup();
    bad
}

/// The border pixel strictly between breakpoints `i` and `j` (cyclically) farthest
/// from their chord, if any.
fn farthest(points: &[[f64; 2]], i: usize, j: usize) -> Option<usize> {
    let n = points.len();
    let mut k = (i + 1) % n;
    let mut best: Option<(usize, f64)> = None;
    while k != j {
        let d = segment_distance(points[k], points[i], points[j]);
        if best.is_none_or(|(_, b)| d > b) {
            best = Some((k, d));
        }
        k = (k + 1) % n;
    }
    best.map(|(k, _)| k)
}

/// Breakpoints of every border (outer first, then holes), within `tolerance` and
/// with simple, disjoint, properly nested rings; `None` only if the borders
/// themselves are not (which [`regions`](super::regions) rules out).
///
/// With `fixed_outer`, the outer ring keeps those breakpoints and only the holes
/// are split; a hole that the fixed outer ring still cuts or leaves outside (it lies
/// within the tolerance of the outside) is dropped, as `None`.
pub(super) fn simplify(
    borders: &[Border<'_>],
    tolerance: f64,
    fixed_outer: Option<&[usize]>,
) -> Option<Vec<Option<Vec<usize>>>> {
    let mut breaks: Vec<Option<Vec<usize>>> = borders
        .iter()
        .enumerate()
        .map(|(r, b)| match fixed_outer {
            Some(outer) if r == 0 => Some(outer.to_vec()),
            _ => Some(breakpoints(b.pixels, b.points, tolerance)),
        })
        .collect();
    let ring_of = |breaks: &[Option<Vec<usize>>], r: usize| -> Vec<[f64; 2]> {
        breaks[r].as_ref().map_or_else(Vec::new, |br| {
            br.iter().map(|&i| borders[r].points[i]).collect()
        })
    };
    if fixed_outer.is_some() {
        let outer = ring_of(&breaks, 0);
        for (r, b) in breaks.iter_mut().enumerate().skip(1) {
            if winding(outer.iter().copied(), borders[r].points[0]) == 0 {
                *b = None;
            }
        }
    }
    loop {
        let active: Vec<usize> = (0..breaks.len()).filter(|&r| breaks[r].is_some()).collect();
        let rings: Vec<Vec<[f64; 2]>> = active.iter().map(|&r| ring_of(&breaks, r)).collect();
        let bad = faults(&rings);
        if bad.is_empty() {
            return Some(breaks);
        }
        let mut split: Vec<(usize, usize)> = Vec::new();
        let mut dropped = false;
        for &(a, k) in &bad {
            let r = active[a];
            if r == 0 && fixed_outer.is_some() {
                continue;
            }
            let points = borders[r].points;
            let Some(br) = breaks[r].as_ref() else {
                continue;
            };
            let m = br.len();
            let edges: Vec<usize> = if k == usize::MAX {
                // Wrongly nested: split the edges of ring `r` whose chord, closed by
                // its border stretch, winds around a vertex of the other rings at
                // fault (the chords that moved the ring across them).
                let probes: Vec<[f64; 2]> = bad
                    .iter()
                    .filter(|&&(g, e)| e == usize::MAX && g != a)
                    .map(|&(g, _)| rings[g][0])
                    .collect();
                (0..m)
                    .filter(|&e| {
                        let (i, j) = (br[e], br[(e + 1) % m]);
                        let n = points.len();
                        let len = (j + n - i) % n;
                        let stretch = (0..=len).map(|s| points[(i + s) % n]);
                        probes.iter().any(|&q| winding(stretch.clone(), q) != 0)
                    })
                    .collect()
            } else {
                vec![k]
            };
            let mut any = false;
            for e in edges {
                if let Some(p) = farthest(points, br[e], br[(e + 1) % m]) {
                    split.push((r, p));
                    any = true;
                }
            }
            if !any && fixed_outer.is_some() && r != 0 {
                breaks[r] = None;
                dropped = true;
            }
        }
        if split.is_empty() && !dropped {
            return None;
        }
        for (r, p) in split {
            if let Some(b) = breaks[r].as_mut() {
                b.push(p);
            }
        }
        for b in breaks.iter_mut().flatten() {
            // Breakpoints are kept in border order.
            b.sort_unstable();
            b.dedup();
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn crossing_and_touching_edges_are_faults() {
        let bowtie = vec![vec![[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]];
        assert!(!faults(&bowtie).is_empty());
        let square = vec![vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]];
        assert!(faults(&square).is_empty());
        let mut holed = square.clone();
        holed.push(vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]]);
        assert!(faults(&holed).is_empty());
        // A hole outside, a hole touching the outer ring, a hole inside a hole.
        let mut outside = square.clone();
        outside.push(vec![[5.0, 1.0], [6.0, 1.0], [6.0, 2.0]]);
        assert!(faults(&outside).contains(&(1, usize::MAX)));
        let mut touching = square.clone();
        touching.push(vec![[0.0, 1.0], [2.0, 1.0], [2.0, 2.0]]);
        assert!(!faults(&touching).is_empty());
        let mut nested = holed.clone();
        nested.push(vec![[1.5, 1.5], [2.5, 1.5], [2.5, 2.5]]);
        assert!(faults(&nested).contains(&(2, usize::MAX)));
        // Folding back on itself (a spike of zero width).
        let spike = vec![vec![[0.0, 0.0], [4.0, 0.0], [2.0, 0.0], [2.0, 3.0]]];
        assert!(!faults(&spike).is_empty());
    }

    #[test]
    fn winding_of_a_square() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(winding(sq.iter().copied(), [0.5, 0.5]), 1);
        assert_eq!(winding(sq.iter().rev().copied(), [0.5, 0.5]), -1);
        assert_eq!(winding(sq.iter().copied(), [1.5, 0.5]), 0);
    }
}
