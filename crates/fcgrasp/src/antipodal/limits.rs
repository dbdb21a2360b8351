//! The opening limits `min_opening <= |b - a| <= max_opening` on a convex region.
//!
//! On an edge pair, `d = b - a = c0 - t_i e_i + t_j e_j` is an affine map `M` of
//! `(t_i, t_j)`. In the plane of `d` the limits are an annulus centred at `d = 0`,
//! and the region `M(P)` is a convex polygon that does not hold `d = 0` inside
//! (the two edges do not cross), so each ray from `d = 0` meets it in one segment
//! `[r_in(φ), r_out(φ)]`. The limited region is
//! `{ max(r_in, min) <= r <= min(r_out, max) }`. Between consecutive breakpoints
//! (the polygon's vertices and the points where its edges cross a circle) each
//! bound is one line or one circle, and the exact area is a sum of triangles and
//! circular sectors. The reported polygon follows the lines exactly and replaces
//! each arc by a polyline that stays inside the region: chords of the `max` circle
//! (inside the disc) and tangents of the `min` circle (outside it), on slices of
//! equal angle, halved until the polygon holds at least `1 - AREA_LOSS` of the
//! exact area. A ray meets every reported component in one segment (it is
//! star-shaped from `d = 0`); where `min` cuts a region in two, each part is
//! reported on its own. Parallel edges (`M` singular) make the limits a band
//! `|d · tau| <= sqrt(max^2 - h^2)` of straight lines, clipped exactly.

use super::plane::{self, Pt};

/// The largest share of a limited region's area that the reported polygon may miss.
pub const AREA_LOSS: f64 = 1e-3;

/// `d(t) = c0 + t_i u + t_j v` with `u = -e_i`, `v = e_j`.
#[derive(Debug, Clone, Copy)]
pub struct Map {
    /// `v_j - v_i`.
    pub c0: Pt,
    /// `-e_i`.
    pub u: Pt,
    /// `e_j`.
    pub v: Pt,
}

fn cross(a: Pt, b: Pt) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn dot(a: Pt, b: Pt) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn norm(a: Pt) -> f64 {
    a[0].hypot(a[1])
}

impl Map {
    /// `d` at `t`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::antipodal::limits::Map;
    /// // The unit square's bottom edge 0, (0, 0) -> (1, 0), and top edge 2, (1, 1) -> (0, 1):
    /// // a = (t_i, 0), b = (1 - t_j, 1), so d = b - a = (1 - t_i - t_j, 1).
    /// let map = Map { c0: [1.0, 1.0], u: [-1.0, 0.0], v: [-1.0, 0.0] };
    /// assert_eq!(map.d([0.0, 0.0]), [1.0, 1.0]);
    /// assert_eq!(map.d([0.25, 0.5]), [0.25, 1.0]);
    /// ```
    pub fn d(&self, t: Pt) -> Pt {
        [
            self.c0[0] + t[0] * self.u[0] + t[1] * self.v[0],
            self.c0[1] + t[0] * self.u[1] + t[1] * self.v[1],
        ]
    }
    fn det(&self) -> f64 {
        cross(self.u, self.v)
    }
    fn t_of(&self, d: Pt) -> Pt {
        let det = self.det();
        let r = [d[0] - self.c0[0], d[1] - self.c0[1]];
        [cross(r, self.v) / det, cross(self.u, r) / det]
    }
}

#[derive(Debug, Clone, Copy)]
enum Bound {
    Origin,
    Line(Pt, Pt),
    Circle(f64, bool),
}

fn direction(reference: f64, angle: f64) -> Pt {
    let (s, c) = (reference + angle).sin_cos();
    [c, s]
}

impl Bound {
    /// The bound's point at `angle` on a slice `width` wide (a tangent point of the
    /// `min` circle lies at `R / cos(width / 2)`, a chord point of `max` at `R`).
    fn point(&self, reference: f64, angle: f64, width: f64) -> Pt {
        let u = direction(reference, angle);
        let r = match *self {
            Bound::Origin => 0.0,
            Bound::Line(p, e) => cross(p, e) / cross(u, e),
            Bound::Circle(radius, true) => radius * (1.0 + 1e-12) / (0.5 * width).cos(),
            Bound::Circle(radius, false) => radius * (1.0 - 1e-12),
        };
        [r * u[0], r * u[1]]
    }
    /// The exact area between `d = 0` and the bound over `[a, b]`.
    fn sector(&self, reference: f64, a: f64, b: f64) -> f64 {
        match *self {
            Bound::Origin => 0.0,
            Bound::Line(..) => {
                let (p, q) = (self.point(reference, a, 0.0), self.point(reference, b, 0.0));
                0.5 * cross(p, q).abs()
            }
            Bound::Circle(radius, _) => 0.5 * radius * radius * (b - a),
        }
    }
}

/// The region `ring` (convex, in `(t_i, t_j)`) within the opening limits: `None`
/// when the limits do not cut it, else its parts (possibly none).
///
/// # Example
/// ```
/// use fcgrasp::antipodal::{limits::{limit, Map}, plane::area};
/// // The unit square's bottom and top edges: d = (1 - t_i - t_j, 1), so over the whole
/// // square of parameters the opening |d| runs from 1 to sqrt(2).
/// let map = Map { c0: [1.0, 1.0], u: [-1.0, 0.0], v: [-1.0, 0.0] };
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert!(limit(&square, &map, 0.0, 2.0).is_none()); // no cut
/// assert_eq!(limit(&square, &map, 0.0, 0.5), Some(vec![])); // nothing left
/// // |d| <= sqrt(1.25) keeps |1 - t_i - t_j| <= 0.5: the square less two corners of 1/8.
/// let parts = limit(&square, &map, 0.0, 1.25f64.sqrt()).unwrap();
/// assert_eq!(parts.len(), 1);
/// assert!((area(&parts[0]) - 0.75).abs() < 1e-9);
/// ```
pub fn limit(ring: &[Pt], map: &Map, min: f64, max: f64) -> Option<Vec<Vec<Pt>>> {
    let ds: Vec<Pt> = ring.iter().map(|&t| map.d(t)).collect();
    let n = ds.len();
    let far = ds.iter().map(|&d| norm(d)).fold(0.0, f64::max);
    let near = (0..n)
        .map(|k| plane::segment_distance([0.0, 0.0], ds[k], ds[(k + 1) % n], [1.0, 1.0]))
        .fold(f64::INFINITY, f64::min);
    if max >= far && min <= near {
        return None;
    }
    if max <= near || min >= far {
        return Some(Vec::new());
    }
    if map.det().abs() <= 1e-9 * norm(map.u) * norm(map.v) {
        return Some(band(ring, map, min, max));
    }
    Some(polar(&ds, map, min, max))
}

/// Parallel edges: `|d|^2 = h^2 + w^2` with `w = d · tau` affine and `h` nearly
/// constant; bounding `h` over the region keeps every kept point within the limits.
fn band(ring: &[Pt], map: &Map, min: f64, max: f64) -> Vec<Vec<Pt>> {
    let len = norm(map.v);
    let tau = [map.v[0] / len, map.v[1] / len];
    let hs: Vec<f64> = ring.iter().map(|&t| cross(tau, map.d(t))).collect();
    let h_max = hs.iter().fold(0.0f64, |m, h| m.max(h.abs()));
    let h_min = if hs.iter().any(|&h| h > 0.0) && hs.iter().any(|&h| h < 0.0) {
        0.0
    } else {
        hs.iter().fold(f64::INFINITY, |m, h| m.min(h.abs()))
    };
    // w(t) = w0 + t_i wu + t_j wv.
    let (w0, wu, wv) = (dot(map.c0, tau), dot(map.u, tau), dot(map.v, tau));
    let mut base = ring.to_vec();
    let mut scratch = Vec::new();
    if max.is_finite() {
        if max <= h_max {
            return Vec::new();
        }
        let w = (max * max - h_max * h_max).sqrt() * (1.0 - 1e-12);
        plane::clip(&mut base, -wu, -wv, w - w0, &mut scratch);
        plane::clip(&mut base, wu, wv, w0 + w, &mut scratch);
    }
    let mut parts = vec![base];
    if min > h_min {
        let w = (min * min - h_min * h_min).sqrt() * (1.0 + 1e-12);
        let mut above = parts[0].clone();
        plane::clip(&mut above, wu, wv, w0 - w, &mut scratch);
        let mut below = parts[0].clone();
        plane::clip(&mut below, -wu, -wv, -w0 - w, &mut scratch);
        parts = vec![above, below];
    }
    parts.retain(|p| p.len() >= 3 && plane::area(p) > 0.0);
    parts
}

struct Slice {
    start: f64,
    end: f64,
    low: Bound,
    high: Bound,
    circle: bool,
}

fn polar(ds: &[Pt], map: &Map, min: f64, max: f64) -> Vec<Vec<Pt>> {
    let n = ds.len();
    let centre = ds.iter().fold([0.0, 0.0], |s, d| {
        [s[0] + d[0] / n as f64, s[1] + d[1] / n as f64]
    });
    let reference = centre[1].atan2(centre[0]);
    let axis = direction(reference, 0.0);
    let angle = |d: Pt| cross(axis, d).atan2(dot(axis, d));
    let scale = ds.iter().map(|&d| norm(d)).fold(0.0, f64::max);
    let tiny = 1e-12 * scale;
    let mut breaks: Vec<f64> = ds
        .iter()
        .filter(|&&d| norm(d) > tiny)
        .map(|&d| angle(d))
        .collect();
    for k in 0..n {
        let (p, q) = (ds[k], ds[(k + 1) % n]);
        let e = [q[0] - p[0], q[1] - p[1]];
        for radius in [min, max] {
            if !(radius > 0.0 && radius.is_finite()) {
                continue;
            }
            // |p + s e|^2 = radius^2.
            let (a, b, c) = (dot(e, e), 2.0 * dot(p, e), dot(p, p) - radius * radius);
            let disc = b * b - 4.0 * a * c;
            if a > 0.0 && disc >= 0.0 {
                for s in [
                    (-b - disc.sqrt()) / (2.0 * a),
                    (-b + disc.sqrt()) / (2.0 * a),
                ] {
                    if s > 0.0 && s < 1.0 {
                        breaks.push(angle([p[0] + s * e[0], p[1] + s * e[1]]));
                    }
                }
            }
        }
    }
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|b, a| (*b - *a).abs() <= 1e-15);
    let mut slices: Vec<Option<Slice>> = Vec::new();
    let mut exact = 0.0;
    for w in breaks.windows(2) {
        let (start, end) = (w[0], w[1]);
        let u = direction(reference, 0.5 * (start + end));
        let mut hits: Vec<(f64, usize)> = Vec::new();
        for k in 0..n {
            let (p, q) = (ds[k], ds[(k + 1) % n]);
            let e = [q[0] - p[0], q[1] - p[1]];
            let den = cross(u, e);
            if den == 0.0 {
                continue;
            }
            let s = -cross(u, p) / den;
            if (-1e-12..=1.0 + 1e-12).contains(&s) {
                let r = dot(u, [p[0] + s * e[0], p[1] + s * e[1]]);
                if r >= -tiny {
                    hits.push((r.max(0.0), k));
                }
            }
        }
        let (Some(&(r_in, k_in)), Some(&(r_out, k_out))) = (
            hits.iter().min_by(|a, b| a.0.total_cmp(&b.0)),
            hits.iter().max_by(|a, b| a.0.total_cmp(&b.0)),
        ) else {
            slices.push(None);
            continue;
        };
        let edge = |k: usize| {
            let (p, q) = (ds[k], ds[(k + 1) % n]);
            Bound::Line(p, [q[0] - p[0], q[1] - p[1]])
        };
        let inner = if r_in <= tiny || hits.len() < 2 {
            Bound::Origin
        } else {
            edge(k_in)
        };
        let (low, low_r) = if min > r_in {
            (Bound::Circle(min, true), min)
        } else {
            (inner, r_in)
        };
        let (high, high_r) = if max < r_out {
            (Bound::Circle(max, false), max)
        } else {
            (edge(k_out), r_out)
        };
        if low_r >= high_r {
            slices.push(None);
            continue;
        }
        exact += high.sector(reference, start, end) - low.sector(reference, start, end);
        let circle = matches!(low, Bound::Circle(..)) || matches!(high, Bound::Circle(..));
        slices.push(Some(Slice {
            start,
            end,
            low,
            high,
            circle,
        }));
    }
    let mut step = 0.05;
    loop {
        let (parts, kept) = build(&slices, reference, step);
        if kept >= (1.0 - AREA_LOSS) * exact || step < 1e-6 {
            return parts
                .into_iter()
                .map(|ring_d| {
                    let mut t: Vec<Pt> = ring_d.iter().map(|&d| map.t_of(d)).collect();
                    plane::dedup(&mut t, 1e-15);
                    t
                })
                .filter(|t| t.len() >= 3 && plane::area(t) > 0.0)
                .collect();
        }
        step *= 0.5;
    }
}

/// The components of the limited region, on slices at most `step` wide where a
/// circle bounds it, and the area they hold.
fn build(slices: &[Option<Slice>], reference: f64, step: f64) -> (Vec<Vec<Pt>>, f64) {
    let mut parts = Vec::new();
    let mut far_chain: Vec<Pt> = Vec::new();
    let mut near_chain: Vec<Pt> = Vec::new();
    let mut last: Option<(f64, f64, f64)> = None; // (angle, near r, far r) of the open end
    let mut kept = 0.0;
    let flush = |far: &mut Vec<Pt>, near: &mut Vec<Pt>, parts: &mut Vec<Vec<Pt>>| {
        if !far.is_empty() {
            let mut ring = std::mem::take(far);
            ring.extend(near.drain(..).rev());
            plane::dedup(&mut ring, 0.0);
            if ring.len() >= 3 {
                parts.push(ring);
            }
        }
        near.clear();
    };
    for slice in slices {
        let Some(s) = slice else {
            flush(&mut far_chain, &mut near_chain, &mut parts);
            last = None;
            continue;
        };
        let pieces = if s.circle {
            ((s.end - s.start) / step).ceil().max(1.0) as usize
        } else {
            1
        };
        let width = (s.end - s.start) / pieces as f64;
        for k in 0..pieces {
            let a = s.start + k as f64 * width;
            let b = if k + 1 == pieces {
                s.end
            } else {
                s.start + (k + 1) as f64 * width
            };
            let (na, fa) = (
                s.low.point(reference, a, width),
                s.high.point(reference, a, width),
            );
            let (nb, fb) = (
                s.low.point(reference, b, width),
                s.high.point(reference, b, width),
            );
            let pinched_a = norm(na) >= norm(fa);
            let pinched_b = norm(nb) >= norm(fb);
            if pinched_a && pinched_b {
                flush(&mut far_chain, &mut near_chain, &mut parts);
                last = None;
                continue;
            }
            let crossing = || {
                // Where the segment na-nb meets fa-fb.
                let e = [nb[0] - na[0], nb[1] - na[1]];
                let g = [fb[0] - fa[0], fb[1] - fa[1]];
                let den = cross(e, g);
                let s = if den == 0.0 {
                    0.5
                } else {
                    (cross([fa[0] - na[0], fa[1] - na[1]], g) / den).clamp(0.0, 1.0)
                };
                [na[0] + s * e[0], na[1] + s * e[1]]
            };
            let joins = match last {
                Some((angle, near_r, far_r)) => {
                    !pinched_a && angle == a && norm(na).max(near_r) < norm(fa).min(far_r)
                }
                None => false,
            };
            if !joins {
                flush(&mut far_chain, &mut near_chain, &mut parts);
            }
            let (ua, ub) = if pinched_a {
                let x = crossing();
                ((x, x), (nb, fb))
            } else if pinched_b {
                let x = crossing();
                ((na, fa), (x, x))
            } else {
                ((na, fa), (nb, fb))
            };
            far_chain.push(ua.1);
            far_chain.push(ub.1);
            near_chain.push(ua.0);
            near_chain.push(ub.0);
            kept += plane::area(&[ua.0, ua.1, ub.1, ub.0]);
            last = if pinched_b {
                None
            } else {
                Some((b, norm(nb), norm(fb)))
            };
            if pinched_b {
                flush(&mut far_chain, &mut near_chain, &mut parts);
            }
        }
    }
    flush(&mut far_chain, &mut near_chain, &mut parts);
    (parts, kept)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Edges x = 0 (t_i is y) and y = 0 (t_j is x), both of length 1, meeting at the
    /// origin: d = (t_j, -t_i) up to sign, so |d| <= 1 is a quarter disc of area pi / 4.
    fn corner() -> Map {
        Map {
            c0: [0.0, 0.0],
            u: [0.0, -1.0],
            v: [1.0, 0.0],
        }
    }

    #[test]
    fn a_quarter_disc_loses_at_most_the_allowed_share() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let parts = limit(&square, &corner(), 0.0, 1.0).unwrap_or_default();
        assert_eq!(parts.len(), 1);
        let a = plane::area(&parts[0]);
        let exact = std::f64::consts::FRAC_PI_4;
        assert!(a <= exact && a >= (1.0 - AREA_LOSS) * exact, "{a}");
        assert!(parts[0].iter().all(|&t| t[0].hypot(t[1]) <= 1.0));
    }

    #[test]
    fn a_min_opening_keeps_what_lies_outside_the_circle() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let parts = limit(&square, &corner(), 0.5, f64::INFINITY).unwrap_or_default();
        assert_eq!(parts.len(), 1);
        let a = plane::area(&parts[0]);
        let exact = 1.0 - std::f64::consts::PI * 0.25 / 4.0;
        assert!(a <= exact && a >= (1.0 - AREA_LOSS) * exact, "{a}");
        assert!(parts[0].iter().all(|&t| t[0].hypot(t[1]) >= 0.5));
    }

    #[test]
    fn parallel_edges_give_an_exact_band() {
        // Bottom y = 0 (x = t_i) and top y = 1 (x = 1 - t_j): d = (1 - t_j - t_i, 1).
        let map = Map {
            c0: [1.0, 1.0],
            u: [-1.0, 0.0],
            v: [-1.0, 0.0],
        };
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        // |1 - t_i - t_j| <= 1 holds on the whole square: the limit does not cut it.
        assert!(limit(&square, &map, 0.0, 2f64.sqrt()).is_none());
        let parts = limit(&square, &map, 0.0, 1.25f64.sqrt()).unwrap_or_default();
        // |1 - t_i - t_j| <= 0.5: a band of area 1 - 2 * (1/8) = 0.75.
        assert!((plane::area(&parts[0]) - 0.75).abs() < 1e-9);
        let parts = limit(&square, &map, 1.25f64.sqrt(), f64::INFINITY).unwrap_or_default();
        assert_eq!(parts.len(), 2);
        let total: f64 = parts.iter().map(|p| plane::area(p)).sum();
        assert!((total - 0.25).abs() < 1e-9);
    }
}
