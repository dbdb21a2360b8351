//! Convex and star-shaped polygons in the plane of the two contact parameters:
//! half-plane clipping, areas, chords and distances.

/// A point of the `(t_i, t_j)` plane (or of the plane of `d = b - a`).
pub type Pt = [f64; 2];

/// Twice the signed area of a closed ring (counter-clockwise positive).
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::twice_area;
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(twice_area(&square), 2.0);
/// let clockwise = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]];
/// assert_eq!(twice_area(&clockwise), -2.0);
/// ```
pub fn twice_area(ring: &[Pt]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| {
            let (p, q) = (ring[k], ring[(k + 1) % n]);
            p[0] * q[1] - p[1] * q[0]
        })
        .sum()
}

/// Area of a closed ring (absolute).
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::area;
/// // A right triangle with legs 2 and 1, either way round.
/// assert_eq!(area(&[[0.0, 0.0], [2.0, 0.0], [0.0, 1.0]]), 1.0);
/// assert_eq!(area(&[[0.0, 0.0], [0.0, 1.0], [2.0, 0.0]]), 1.0);
/// ```
pub fn area(ring: &[Pt]) -> f64 {
    0.5 * twice_area(ring).abs()
}

/// Keeps the part of the convex `ring` where `a x + b y + c >= 0`
/// (Sutherland–Hodgman, one half-plane), writing it to `out`.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::clip_into;
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let mut half = Vec::new();
/// clip_into(&square, -1.0, 0.0, 0.5, &mut half); // x <= 0.5
/// assert_eq!(half, [[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [0.0, 1.0]]);
/// ```
pub fn clip_into(ring: &[Pt], a: f64, b: f64, c: f64, out: &mut Vec<Pt>) {
    out.clear();
    let n = ring.len();
    for k in 0..n {
        let p = ring[k];
        let q = ring[(k + 1) % n];
        let fp = a * p[0] + b * p[1] + c;
        let fq = a * q[0] + b * q[1] + c;
        if fp >= 0.0 {
            out.push(p);
        }
        if (fp >= 0.0) != (fq >= 0.0) {
            let u = fp / (fp - fq);
            out.push([p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1])]);
        }
    }
}

/// [`clip_into`] in place, through `scratch`.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::{area, clip};
/// let mut ring = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let mut scratch = Vec::new();
/// clip(&mut ring, -1.0, -1.0, 1.5, &mut scratch); // x + y <= 1.5 cuts off the corner (1, 1)
/// assert_eq!(ring, [[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 1.0]]);
/// assert_eq!(area(&ring), 0.875);
/// ```
pub fn clip(ring: &mut Vec<Pt>, a: f64, b: f64, c: f64, scratch: &mut Vec<Pt>) {
    clip_into(ring, a, b, c, scratch);
    std::mem::swap(ring, scratch);
}

/// Drops consecutive points closer than `tolerance` (and a last point equal to the first).
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::dedup;
/// let mut ring = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1e-12], [0.0, 1.0], [0.0, 0.0]];
/// let mut exact = ring.clone();
/// dedup(&mut exact, 0.0); // only the closing copy of the first point goes
/// assert_eq!(exact, [[0.0, 0.0], [1.0, 0.0], [1.0, 1e-12], [0.0, 1.0]]);
/// dedup(&mut ring, 1e-9); // and the point 1e-12 from its predecessor
/// assert_eq!(ring, [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
/// ```
pub fn dedup(ring: &mut Vec<Pt>, tolerance: f64) {
    ring.dedup_by(|q, p| (q[0] - p[0]).abs() <= tolerance && (q[1] - p[1]).abs() <= tolerance);
    while ring.len() > 1 {
        let (p, q) = (ring[0], ring[ring.len() - 1]);
        if (q[0] - p[0]).abs() <= tolerance && (q[1] - p[1]).abs() <= tolerance {
            ring.pop();
        } else {
            break;
        }
    }
}

/// The chord of `ring` on the line `f(p) = a x + b y + c = 0`: the first and last
/// point where the boundary meets it, along the line's direction `(-b, a)`.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::chord;
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// // The line y = 0.25, run along (-b, a) = (-1, 0): from x = 1 to x = 0.
/// assert_eq!(chord(&square, 0.0, 1.0, -0.25), Some(([1.0, 0.25], [0.0, 0.25])));
/// assert_eq!(chord(&square, 0.0, 1.0, -2.0), None); // y = 2 misses the square
/// ```
pub fn chord(ring: &[Pt], a: f64, b: f64, c: f64) -> Option<(Pt, Pt)> {
    let n = ring.len();
    let dir = [-b, a];
    let mut lo: Option<(f64, Pt)> = None;
    let mut hi: Option<(f64, Pt)> = None;
    let mut take = |p: Pt| {
        let s = p[0] * dir[0] + p[1] * dir[1];
        if lo.is_none_or(|(v, _)| s < v) {
            lo = Some((s, p));
        }
        if hi.is_none_or(|(v, _)| s > v) {
            hi = Some((s, p));
        }
    };
    for k in 0..n {
        let p = ring[k];
        let q = ring[(k + 1) % n];
        let fp = a * p[0] + b * p[1] + c;
        let fq = a * q[0] + b * q[1] + c;
        if fp == 0.0 {
            take(p);
        }
        if (fp > 0.0 && fq < 0.0) || (fp < 0.0 && fq > 0.0) {
            let u = fp / (fp - fq);
            take([p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1])]);
        }
    }
    Some((lo?.1, hi?.1))
}

/// Distance from `p` to the segment `a b`, with the axes scaled by `scale`.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::segment_distance;
/// let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
/// assert_eq!(segment_distance([0.5, 1.0], a, b, [1.0, 1.0]), 1.0);
/// assert_eq!(segment_distance([0.5, 1.0], a, b, [1.0, 2.0]), 2.0); // y counts double
/// assert_eq!(segment_distance([4.0, 4.0], a, b, [1.0, 1.0]), 5.0); // to the end (1, 0)
/// ```
pub fn segment_distance(p: Pt, a: Pt, b: Pt, scale: Pt) -> f64 {
    let (px, py) = (p[0] * scale[0], p[1] * scale[1]);
    let (ax, ay) = (a[0] * scale[0], a[1] * scale[1]);
    let (bx, by) = (b[0] * scale[0], b[1] * scale[1]);
    let (ex, ey) = (bx - ax, by - ay);
    let len2 = ex * ex + ey * ey;
    let u = if len2 > 0.0 {
        (((px - ax) * ex + (py - ay) * ey) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (px - ax - u * ex, py - ay - u * ey);
    (dx * dx + dy * dy).sqrt()
}

/// Distance from `p` (inside `ring`) to the ring's border, axes scaled by `scale`.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::border_distance;
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(border_distance(&square, [0.25, 0.5], [1.0, 1.0]), 0.25); // to x = 0
/// // x stretched 4 times: the sides x = 0 and x = 1 are 1 and 3 away, y = 0 and y = 1 0.5.
/// assert_eq!(border_distance(&square, [0.25, 0.5], [4.0, 1.0]), 0.5);
/// ```
pub fn border_distance(ring: &[Pt], p: Pt, scale: Pt) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| segment_distance(p, ring[k], ring[(k + 1) % n], scale))
        .fold(f64::INFINITY, f64::min)
}

/// Whether the closed `ring` is convex (counter-clockwise or clockwise).
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::is_convex;
/// assert!(is_convex(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]));
/// assert!(is_convex(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])); // clockwise
/// // A square with a notch cut from the top down to its centre.
/// assert!(!is_convex(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 1.0], [0.0, 2.0]]));
/// ```
pub fn is_convex(ring: &[Pt]) -> bool {
    let n = ring.len();
    let (mut pos, mut neg) = (false, false);
    for k in 0..n {
        let (a, b, c) = (ring[k], ring[(k + 1) % n], ring[(k + 2) % n]);
        let z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
        pos |= z > 0.0;
        neg |= z < 0.0;
    }
    !(pos && neg)
}

/// The point of the segment `p q` farthest from the border of `ring` (which holds
/// the segment), and that distance; the middle of the ties. Exact for a convex
/// ring (the distance is the least of the distances to the edges' lines, each
/// linear along the segment); a golden-section search otherwise.
///
/// # Example
/// ```
/// use fcgrasp::antipodal::plane::widest_on_segment;
/// // A 4 x 1 rectangle and its mid-line y = 0.5: the distance to the border is
/// // min(x, 4 - x, 0.5), 0.5 for every x in [0.5, 3.5], whose middle is x = 2.
/// let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0]];
/// let (p, margin) = widest_on_segment(&rect, [0.0, 0.5], [4.0, 0.5], [1.0, 1.0]);
/// assert!((p[0] - 2.0).abs() < 1e-12 && (p[1] - 0.5).abs() < 1e-12);
/// assert!((margin - 0.5).abs() < 1e-12);
/// ```
pub fn widest_on_segment(ring: &[Pt], p: Pt, q: Pt, scale: Pt) -> (Pt, f64) {
    if is_convex(ring) && ring.len() <= 64 {
        return widest_in_convex(ring, p, q, scale);
    }
    widest_by_search(ring, p, q, scale)
}

fn widest_in_convex(ring: &[Pt], p: Pt, q: Pt, scale: Pt) -> (Pt, f64) {
    let n = ring.len();
    let sign = if twice_area(ring) >= 0.0 { 1.0 } else { -1.0 };
    let s = |x: Pt| [x[0] * scale[0], x[1] * scale[1]];
    let (ps, qs) = (s(p), s(q));
    // Signed distance to edge k's line at u: f0 + u f1.
    let mut lines: Vec<(f64, f64)> = Vec::with_capacity(n);
    for k in 0..n {
        let (a, b) = (s(ring[k]), s(ring[(k + 1) % n]));
        let e = [b[0] - a[0], b[1] - a[1]];
        let len = e[0].hypot(e[1]);
        if !(len > 0.0) {
            continue;
        }
        let at = |x: Pt| sign * (e[0] * (x[1] - a[1]) - e[1] * (x[0] - a[0])) / len;
        let (f0, f1) = (at(ps), at(qs));
        lines.push((f0, f1 - f0));
    }
    let g = |u: f64| {
        lines
            .iter()
            .fold(f64::INFINITY, |m, &(a, b)| m.min(a + b * u))
    };
    let mut candidates = vec![0.0, 1.0];
    for x in 0..lines.len() {
        for y in x + 1..lines.len() {
            let (a0, b0) = lines[x];
            let (a1, b1) = lines[y];
            if b0 != b1 {
                let u = (a1 - a0) / (b0 - b1);
                if (0.0..=1.0).contains(&u) {
                    candidates.push(u);
                }
            }
        }
    }
    // Each candidate's margin, evaluated once.
    let margins: Vec<(f64, f64)> = candidates.iter().map(|&u| (u, g(u))).collect();
    let best = margins
        .iter()
        .map(|&(_, m)| m)
        .fold(f64::NEG_INFINITY, f64::max);
    let level = best - 1e-9 * best.abs().max(1e-300);
    let (lo, hi) = margins
        .iter()
        .filter(|&&(_, m)| m >= level)
        .fold((1.0f64, 0.0f64), |(l, h), &(u, _)| (l.min(u), h.max(u)));
    let u = if lo <= hi { 0.5 * (lo + hi) } else { 0.5 };
    let at = [p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1])];
    (at, g(u).max(0.0))
}

fn widest_by_search(ring: &[Pt], p: Pt, q: Pt, scale: Pt) -> (Pt, f64) {
    let at = |u: f64| [p[0] + u * (q[0] - p[0]), p[1] + u * (q[1] - p[1])];
    let margin = |u: f64| border_distance(ring, at(u), scale);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (0.0f64, 1.0f64);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (margin(c), margin(d));
    for _ in 0..40 {
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = margin(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = margin(d);
        }
    }
    let u = 0.5 * (a + b);
    let best = margin(u);
    // Many points can tie (a band of constant width): take the middle of the ties.
    let level = best - 1e-9 * best.abs();
    let edge = |mut inside: f64, mut outside: f64| {
        if margin(outside) >= level {
            return outside;
        }
        for _ in 0..40 {
            let mid = 0.5 * (inside + outside);
            if margin(mid) >= level {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        inside
    };
    let u = 0.5 * (edge(u, 0.0) + edge(u, 1.0));
    (at(u), margin(u))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_a_square_by_a_diagonal_leaves_a_triangle() {
        let mut ring = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let mut scratch = Vec::new();
        clip(&mut ring, -1.0, 1.0, 0.0, &mut scratch); // y >= x
        assert!((area(&ring) - 0.5).abs() < 1e-15);
        let (p, q) = chord(&ring, 0.0, 1.0, -0.5).unwrap_or(([9.0; 2], [9.0; 2]));
        assert_eq!((p, q), ([0.5, 0.5], [0.0, 0.5]));
    }

    #[test]
    fn the_widest_point_of_a_square_diagonal_is_its_centre() {
        let ring = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let (p, m) = widest_on_segment(&ring, [0.0, 0.0], [1.0, 1.0], [1.0, 1.0]);
        assert!((p[0] - 0.5).abs() < 1e-6 && (m - 0.5).abs() < 1e-6);
        let (p, m) = widest_by_search(&ring, [0.0, 0.0], [1.0, 1.0], [1.0, 1.0]);
        assert!((p[0] - 0.5).abs() < 1e-6 && (m - 0.5).abs() < 1e-6);
    }

    #[test]
    fn ties_along_a_band_go_to_the_middle() {
        // A long strip 0.2 wide: the margin is 0.1 over most of its mid-line.
        let ring = [[0.0, 0.0], [4.0, 0.0], [4.0, 0.2], [0.0, 0.2]];
        let (p, m) = widest_on_segment(&ring, [0.0, 0.1], [4.0, 0.1], [1.0, 1.0]);
        assert!(
            (p[0] - 2.0).abs() < 1e-9 && (m - 0.1).abs() < 1e-12,
            "{p:?} {m}"
        );
    }
}
