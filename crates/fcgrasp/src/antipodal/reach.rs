//! Whether the jaws can reach every grasp of a piece of a region (a sound,
//! conservative certificate).
//!
//! A closing jaw comes in along the line `ab` from outside: the pad at `a` sweeps
//! `{a - s u + w u_perp : s >= 0, |w| <= jaw_width / 2}`, `u = (b - a) / |b - a|`,
//! and the grasp is reachable when no edge of the part other than the contact's own
//! (a neighbour without the vertex it shares with it) meets that band; likewise at
//! `b`. Opening jaws start between the contacts and sweep the segment `ab` widened
//! by the pad, which no edge other than the two contact edges may meet. For a
//! convex piece of a region, the contacts `a` run over a segment `A` of edge `i`
//! and the directions `a - b` over an angle `U` (spanned by the piece's vertices),
//! so every band lies in `A ⊕ cone(U)` widened by the half-width: the piece is
//! reachable when every other edge keeps farther than the half-width from that
//! convex set (the same exact segment-against-box clip as the finger approach of
//! [`crate::approach`], here against a convex hull).
//!
//! The converse, [`blocked`], certifies that **no** grasp of a piece is reachable:
//! one edge `p q` crosses the line jaw's path (the band of width 0, inside every
//! band) of every grasp of it. The path from `a` along `-(b - a)` crosses `p q` iff
//! `p` and `q` lie strictly on opposite sides of the line `a b` (the signs of
//! `cross(b - a, p - a)`, bilinear in `(t_i, t_j)`) and the path meets the line `p q`
//! ahead (the signs of `cross(q - p, a - p)` and `cross(q - p, b - a)`, affine). An
//! affine or bilinear function keeps one strict sign over a box iff it does at the
//! box's corners, so these signs at the corners of the piece's bounding box certify
//! the whole piece, exactly.

use super::plane::Pt;
use crate::geometry::Polygon;

fn cross(a: Pt, b: Pt) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn sub(a: Pt, b: Pt) -> Pt {
    [a[0] - b[0], a[1] - b[1]]
}

/// The convex hull of a few points, counter-clockwise (Andrew's monotone chain).
fn hull(mut points: Vec<Pt>) -> Vec<Pt> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let mut lower: Vec<Pt> = Vec::new();
    for &p in &points {
        while lower.len() >= 2
            && cross(
                sub(lower[lower.len() - 1], lower[lower.len() - 2]),
                sub(p, lower[lower.len() - 2]),
            ) <= 0.0
        {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<Pt> = Vec::new();
    for &p in points.iter().rev() {
        while upper.len() >= 2
            && cross(
                sub(upper[upper.len() - 1], upper[upper.len() - 2]),
                sub(p, upper[upper.len() - 2]),
            ) <= 0.0
        {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Whether the segments `p1 p2` and `q1 q2` meet (touching counts). Collinear
/// segments meet only where their projections on the common line overlap (the
/// sign test alone would count every pair on one line, such as two edges of a part
/// along one straight side, as crossing).
fn segments_cross(p1: Pt, p2: Pt, q1: Pt, q2: Pt) -> bool {
    let d1 = cross(sub(p2, p1), sub(q1, p1));
    let d2 = cross(sub(p2, p1), sub(q2, p1));
    let d3 = cross(sub(q2, q1), sub(p1, q1));
    let d4 = cross(sub(q2, q1), sub(p2, q1));
    if d1 == 0.0 && d2 == 0.0 {
        let e = sub(p2, p1);
        let along = |x: Pt| {
            let r = sub(x, p1);
            r[0] * e[0] + r[1] * e[1]
        };
        let (a, b) = (along(q1), along(q2));
        return a.min(b) <= e[0] * e[0] + e[1] * e[1] && a.max(b) >= 0.0;
    }
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

fn point_segment(p: Pt, a: Pt, b: Pt) -> f64 {
    super::plane::segment_distance(p, a, b, [1.0, 1.0])
}

/// Whether the segment `p q` comes within `r` of the convex hull `h` (a point, a
/// segment or a counter-clockwise polygon).
fn near_hull(p: Pt, q: Pt, h: &[Pt], r: f64) -> bool {
    let m = h.len();
    if m >= 3 {
        let inside = |x: Pt| (0..m).all(|k| cross(sub(h[(k + 1) % m], h[k]), sub(x, h[k])) >= 0.0);
        if inside(p) || inside(q) {
            return true;
        }
    }
    for k in 0..m {
        let (a, b) = (h[k], h[(k + 1) % m]);
        if segments_cross(p, q, a, b) {
            return true;
        }
        let d = point_segment(p, a, b)
            .min(point_segment(q, a, b))
            .min(point_segment(a, p, q))
            .min(point_segment(b, p, q));
        if d <= r {
            return true;
        }
    }
    false
}

/// The edges that may block the jaws: all but `own`, a neighbour of one of them
/// trimmed at the vertex it shares with it.
fn obstacles(polygon: &Polygon, own: &[usize]) -> Vec<(Pt, Pt)> {
    let n = polygon.n_edges();
    (0..n)
        .filter(|k| !own.contains(k))
        .map(|k| {
            let (a, b) = polygon.edge(k);
            let (mut a, mut b) = ([a.x, a.y], [b.x, b.y]);
            let e = sub(b, a);
            if own.contains(&polygon.previous_edge(k)) {
                a = [a[0] + 1e-7 * e[0], a[1] + 1e-7 * e[1]];
            }
            if own.contains(&polygon.next_vertex(k)) {
                b = [b[0] - 1e-7 * e[0], b[1] - 1e-7 * e[1]];
            }
            (a, b)
        })
        .collect()
}

/// Whether every grasp of the convex `piece` (in `(t_i, t_j)` of edges `i`, `j`)
/// is reachable by jaws `jaw_width` wide closing (`close`) or opening on it.
///
/// # Example
/// ```
/// use fcgrasp::{antipodal::reach::reachable, Polygon};
/// // A U: prongs x in [0, 1] and [2, 3] above y = 1, the slot between them.
/// let u = Polygon::new(&[[0., 0.], [3., 0.], [3., 3.], [2., 3.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap();
/// // Squeezing the outer walls x = 3 (edge 1) and x = 0 (edge 7) at heights 1.2 to 1.8:
/// // each jaw comes in from outside, where nothing is in its way.
/// let outer = [[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]];
/// assert!(reachable(&u, [1, 7], true, &outer, 0.0));
/// // Squeezing the right prong, x = 3 (edge 1) and x = 2 (edge 3), near y = 2: the jaw
/// // at x = 2 comes in from the left, and the left prong's wall x = 1 is in its way.
/// let prong = [[0.6, 0.4], [0.7, 0.4], [0.7, 0.6], [0.6, 0.6]];
/// assert!(!reachable(&u, [1, 3], true, &prong, 0.0));
/// ```
pub fn reachable(
    polygon: &Polygon,
    edges: [usize; 2],
    close: bool,
    piece: &[Pt],
    jaw_width: f64,
) -> bool {
    let at = |e: usize, t: f64| {
        let p = polygon.point_on_edge(e, t);
        [p.x, p.y]
    };
    let a: Vec<Pt> = piece.iter().map(|t| at(edges[0], t[0])).collect();
    let b: Vec<Pt> = piece.iter().map(|t| at(edges[1], t[1])).collect();
    let r = 0.5 * jaw_width;
    let v = polygon.vertices();
    let (lo, hi) = v.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p.x), lo[1].min(p.y)],
                [hi[0].max(p.x), hi[1].max(p.y)],
            )
        },
    );
    let size = (hi[0] - lo[0]).hypot(hi[1] - lo[1]) + 2.0 * r;
    if !close {
        let mut points = a.clone();
        points.extend(&b);
        let h = hull(points);
        return obstacles(polygon, &edges)
            .iter()
            .all(|&(p, q)| !near_hull(p, q, &h, r));
    }
    // The directions d = b - a at the piece's vertices, within an angle below pi.
    let ds: Vec<Pt> = a.iter().zip(&b).map(|(&p, &q)| sub(q, p)).collect();
    let mut axis = [0.0, 0.0];
    for d in &ds {
        let len = d[0].hypot(d[1]);
        if !(len > 1e-12 * size) {
            return false;
        }
        axis = [axis[0] + d[0] / len, axis[1] + d[1] / len];
    }
    let angles: Vec<f64> = ds
        .iter()
        .map(|&d| cross(axis, d).atan2(axis[0] * d[0] + axis[1] * d[1]))
        .collect();
    let (first, last) = angles
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
            (l.min(x), h.max(x))
        });
    let spread = last - first;
    if !(spread < std::f64::consts::PI - 0.01) {
        return false;
    }
    let base = axis[1].atan2(axis[0]);
    let reach = 4.0 * size / (0.5 * spread).cos().max(1e-3);
    let ray = |angle: f64| {
        let (s, c) = (base + angle).sin_cos();
        [reach * c, reach * s]
    };
    let (u1, u2) = (ray(first), ray(last));
    // The jaw at a comes along -d, the one at b along +d.
    for (side, points, sign) in [(0usize, &a, -1.0), (1usize, &b, 1.0)] {
        let mut swept = Vec::with_capacity(3 * points.len());
        for &p in points.iter() {
            swept.push(p);
            swept.push([p[0] + sign * u1[0], p[1] + sign * u1[1]]);
            swept.push([p[0] + sign * u2[0], p[1] + sign * u2[1]]);
        }
        let h = hull(swept);
        if obstacles(polygon, &[edges[side]])
            .iter()
            .any(|&(p, q)| near_hull(p, q, &h, r))
        {
            return false;
        }
    }
    true
}

/// Whether no grasp of the convex `piece` (in `(t_i, t_j)` of edges `i`, `j`) is
/// reachable, certified (see the module docs): for closing jaws, some edge other
/// than a contact's own crosses the path of that contact's jaw for every grasp of
/// the piece (the ray from the contact away from the other one); for opening jaws,
/// some edge but the two contact edges crosses the segment `ab` of every grasp.
/// `false` means only "not certified".
///
/// # Example
/// ```
/// use fcgrasp::{antipodal::reach::blocked, Polygon};
/// // A U: prongs x in [0, 1] and [2, 3] above y = 1, the slot between them.
/// let u = Polygon::new(&[[0., 0.], [3., 0.], [3., 3.], [2., 3.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap();
/// // Squeezing the right prong, x = 3 (edge 1) and x = 2 (edge 3), near y = 2: the path
/// // of the jaw at x = 2, leftwards, crosses the left prong's wall x = 1 (edge 5).
/// let prong = [[0.6, 0.4], [0.7, 0.4], [0.7, 0.6], [0.6, 0.6]];
/// assert!(blocked(&u, [1, 3], true, &prong));
/// // Squeezing the outer walls x = 3 and x = 0 (edges 1 and 7) near y = 1.5: clear.
/// let outer = [[0.4, 0.4], [0.6, 0.4], [0.6, 0.6], [0.4, 0.6]];
/// assert!(!blocked(&u, [1, 7], true, &outer));
/// // Opening on them instead, from between: the segment ab crosses the slot's walls.
/// assert!(blocked(&u, [1, 7], false, &outer));
/// ```
pub fn blocked(polygon: &Polygon, edges: [usize; 2], close: bool, piece: &[Pt]) -> bool {
    if piece.is_empty() {
        return false;
    }
    let (lo, hi) = piece.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let at = |e: usize, t: f64| {
        let p = polygon.point_on_edge(e, t);
        [p.x, p.y]
    };
    // The contacts at the ends of the piece's parameter ranges, and the grasps at
    // the corners of its bounding box.
    let (a, b) = (
        [at(edges[0], lo[0]), at(edges[0], hi[0])],
        [at(edges[1], lo[1]), at(edges[1], hi[1])],
    );
    let corners = [(a[0], b[0]), (a[1], b[0]), (a[0], b[1]), (a[1], b[1])];
    // Strictly one sign at every point: affine and bilinear functions of the
    // parameters take their extremes over a box at its corners.
    let one_sign = |values: &mut dyn Iterator<Item = f64>| {
        let (mut positive, mut negative) = (true, true);
        for v in values {
            positive &= v > 0.0;
            negative &= v < 0.0;
        }
        if positive {
            1
        } else if negative {
            -1
        } else {
            0
        }
    };
    // p and q strictly on opposite sides of the line a b of every grasp.
    let splits = |p: Pt, q: Pt| {
        let side = |x: Pt| one_sign(&mut corners.iter().map(|&(a, b)| cross(sub(b, a), sub(x, a))));
        let (sp, sq) = (side(p), side(q));
        sp != 0 && sp == -sq
    };
    if close {
        // The jaw at a comes along -(b - a), the one at b along +(b - a).
        for (side, ends, sign) in [(0usize, a, -1.0), (1usize, b, 1.0)] {
            let crossed = obstacles(polygon, &[edges[side]]).iter().any(|&(p, q)| {
                let e = sub(q, p);
                // The path x(s) = origin + s direction meets the line p q at s > 0
                // iff cross(e, origin - p) and cross(e, direction) differ in sign.
                let at_origin = one_sign(&mut ends.iter().map(|&o| cross(e, sub(o, p))));
                let along = one_sign(&mut corners.iter().map(|&(a, b)| sign * cross(e, sub(b, a))));
                at_origin != 0 && at_origin == -along && splits(p, q)
            });
            if crossed {
                return true;
            }
        }
        false
    } else {
        obstacles(polygon, &edges).iter().any(|&(p, q)| {
            let e = sub(q, p);
            let sa = one_sign(&mut a.iter().map(|&x| cross(e, sub(x, p))));
            let sb = one_sign(&mut b.iter().map(|&x| cross(e, sub(x, p))));
            sa != 0 && sa == -sb && splits(p, q)
        })
    }
}
