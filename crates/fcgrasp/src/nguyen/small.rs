//! Step 4's polygons without allocation: the Minkowski difference of two parallelograms and its clipping to a cone, on fixed-size arrays.
//!
//! The search on the depth clips these polygons a dozen to forty times per pairing,
//! so they live on the stack. Each function computes exactly what its general
//! counterpart in [`crate::geometry::points`] computes, step for step
//! ([`convex_hull`](crate::geometry::points::convex_hull) and
//! [`clip_half_plane`](crate::geometry::points::clip_half_plane)), so the results are
//! the same to the bit.

use nalgebra::{Point2, Vector2};

/// Room for the polygons of step 4: the hull of 16 points has at most 16 vertices,
/// and a clip of `n` vertices keeps `k` of them and adds one point per sign change of
/// the constraint around the cycle, at most `min(2k, 2(n - k))`, so at most `4n / 3`
/// in all: 21 after the first clip of a cone, 28 after the second.
const CAPACITY: usize = 28;

/// Batcher's odd-even merge sort of 16 elements: 63 compare-exchanges.
const SORT_16: [[usize; 2]; 63] = {
    let n = 16;
    let mut out = [[0; 2]; 63];
    let mut count = 0;
    let mut p = 1;
    while p < n {
        let mut k = p;
        while k >= 1 {
            let mut j = k % p;
            while j + k < n {
                let mut i = 0;
                while i < k && i + j + k < n {
                    if (i + j) / (2 * p) == (i + j + k) / (2 * p) {
                        out[count] = [i + j, i + j + k];
                        count += 1;
                    }
                    i += 1;
                }
                j += 2 * k;
            }
            k /= 2;
        }
        p *= 2;
    }
    assert!(count == 63);
    out
};

/// A key whose unsigned order is `f64::total_cmp` of `x`, then of `y`.
fn order_key(p: &Point2<f64>) -> u128 {
    let key = |v: f64| {
        let bits = v.to_bits() as i64;
        // As `f64::total_cmp`: negative values' magnitudes flipped, then the sign bit
        // moved to the top of the unsigned order.
        ((bits ^ (((bits >> 63) as u64) >> 1) as i64) as u64) ^ (1 << 63)
    };
    (u128::from(key(p.x)) << 64) | u128::from(key(p.y))
}

/// A polygon of at most [`CAPACITY`] vertices.
#[derive(Clone, Copy)]
pub(super) struct SmallPolygon {
    points: [Point2<f64>; CAPACITY],
    len: usize,
}

impl SmallPolygon {
    fn new() -> Self {
        SmallPolygon {
            points: [Point2::origin(); CAPACITY],
            len: 0,
        }
    }

    fn push(&mut self, p: Point2<f64>) {
        self.points[self.len] = p;
        self.len += 1;
    }

    /// The vertices.
    pub(super) fn as_slice(&self) -> &[Point2<f64>] {
        &self.points[..self.len]
    }

    /// The convex hull of `q - p` over every `q` of `b` and `p` of `a`: as
    /// `convex_hull` of those 16 points (sorted by x then y, duplicates dropped,
    /// Andrew's monotone chain without collinear points).
    pub(super) fn difference_hull(a: &[Point2<f64>; 4], b: &[Point2<f64>; 4]) -> Self {
        let mut pts = [Point2::origin(); 16];
        for (i, q) in b.iter().enumerate() {
            for (j, p) in a.iter().enumerate() {
                pts[4 * i + j] = Point2::from(q - p);
            }
        }
        // Sorted by x, then y, in `f64::total_cmp`'s order: the order is total, so any
        // sort gives the same sequence; a sorting network on 128-bit keys (about a
        // third faster here than an insertion sort on the points).
        let mut keyed = pts.map(|p| (order_key(&p), p));
        for [i, j] in SORT_16 {
            if keyed[i].0 > keyed[j].0 {
                keyed.swap(i, j);
            }
        }
        let pts = keyed.map(|(_, p)| p);
        let mut unique = [Point2::origin(); 16];
        let mut n = 0;
        for p in pts {
            if n == 0 || unique[n - 1] != p {
                unique[n] = p;
                n += 1;
            }
        }
        let mut out = SmallPolygon::new();
        if n < 3 {
            for p in &unique[..n] {
                out.push(*p);
            }
            return out;
        }
        // The general function's test for dropping the chain's last point.
        let drops_last = |chain: &[Point2<f64>], p: &Point2<f64>| {
            let (a, b) = (chain[chain.len() - 2], chain[chain.len() - 1]);
            (b - a).perp(&(p - a)) <= 0.0
        };
        let mut lower = [Point2::origin(); 16];
        let mut lower_len = 0;
        for p in &unique[..n] {
            while lower_len >= 2 && drops_last(&lower[..lower_len], p) {
                lower_len -= 1;
            }
            lower[lower_len] = *p;
            lower_len += 1;
        }
        let mut upper = [Point2::origin(); 16];
        let mut upper_len = 0;
        for p in unique[..n].iter().rev() {
            while upper_len >= 2 && drops_last(&upper[..upper_len], p) {
                upper_len -= 1;
            }
            upper[upper_len] = *p;
            upper_len += 1;
        }
        for p in &lower[..lower_len - 1] {
            out.push(*p);
        }
        for p in &upper[..upper_len - 1] {
            out.push(*p);
        }
        out
    }

    /// The polygon shrunk (or grown) by `factor` about `centre`: `centre + factor (p - centre)`.
    pub(super) fn scaled(&self, centre: Vector2<f64>, factor: f64) -> Self {
        let mut out = SmallPolygon::new();
        for p in self.as_slice() {
            out.push(Point2::from(centre + (p.coords - centre) * factor));
        }
        out
    }

    /// The part where `c . x + d >= 0`: as `clip_half_plane`.
    pub(super) fn clip(&self, c: Vector2<f64>, d: f64) -> Self {
        let poly = self.as_slice();
        let n = poly.len();
        let mut out = SmallPolygon::new();
        for i in 0..n {
            let (p, q) = (poly[i], poly[if i + 1 < n { i + 1 } else { 0 }]);
            let (gp, gq) = (c.dot(&p.coords) + d, c.dot(&q.coords) + d);
            if gp >= 0.0 {
                out.push(p);
            }
            if (gp >= 0.0) != (gq >= 0.0) {
                let s = gp / (gp - gq);
                out.push(p + (q - p) * s);
            }
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::geometry::points::{clip_half_plane, convex_hull};
    use crate::test_support::Lcg;

    fn parallelogram(lcg: &mut Lcg, grid: bool) -> [Point2<f64>; 4] {
        let mut next = || {
            let u = (lcg.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            if grid {
                (u * 4.0).floor()
            } else {
                2.0 * u - 1.0
            }
        };
        let (o, u, v) = (
            Point2::new(next(), next()),
            Vector2::new(next(), next()),
            Vector2::new(next(), next()),
        );
        [o, o + u, o + u + v, o + v]
    }

    #[test]
    fn the_network_sorts_and_the_keys_order_as_total_cmp() {
        let mut lcg = Lcg::new(3);
        let values = [
            -1.5,
            -0.0,
            0.0,
            1e-300,
            -1e-300,
            2.0,
            f64::INFINITY,
            -f64::INFINITY,
        ];
        for _ in 0..500 {
            let mut pts = [Point2::origin(); 16];
            for p in pts.iter_mut() {
                let mut pick = || values[(lcg.next_u64() >> 40) as usize % values.len()];
                *p = Point2::new(pick(), pick());
            }
            let mut keyed = pts.map(|p| (order_key(&p), p));
            for [i, j] in SORT_16 {
                if keyed[i].0 > keyed[j].0 {
                    keyed.swap(i, j);
                }
            }
            let mut expected = pts.to_vec();
            expected.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
            let got: Vec<_> = keyed.iter().map(|k| k.1).collect();
            assert!(got
                .iter()
                .zip(&expected)
                .all(|(a, b)| a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits()));
        }
    }

    #[test]
    fn hulls_and_clips_match_the_general_functions_to_the_bit() {
        let mut lcg = Lcg::new(7);
        for round in 0..2000 {
            // Small integers give duplicates and collinear points.
            let grid = round % 2 == 0;
            let (a, b) = (parallelogram(&mut lcg, grid), parallelogram(&mut lcg, grid));
            let all: Vec<Point2<f64>> = b
                .iter()
                .flat_map(|q| a.iter().map(move |p| Point2::from(q - p)))
                .collect();
            let general = convex_hull(all);
            let small = SmallPolygon::difference_hull(&a, &b);
            assert_eq!(small.as_slice(), &general[..], "round {round}");
            let c = Vector2::new(a[0].x - 0.25, b[1].y + 0.5);
            let d = a[2].y;
            let clipped = small.clip(c, d);
            assert_eq!(clipped.as_slice(), &clip_half_plane(&general, c, d)[..]);
            let twice = clipped.clip(-c, d * 0.5);
            assert_eq!(
                twice.as_slice(),
                &clip_half_plane(&clip_half_plane(&general, c, d), -c, d * 0.5)[..]
            );
        }
    }
}
