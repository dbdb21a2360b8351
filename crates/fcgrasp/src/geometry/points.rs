//! Generic helpers on lists of points: orientation, area, centroid, half-plane clipping and convex hull.

use nalgebra::{Point2, Vector2};

/// The exact orientation of `a, b, c` (positive counter-clockwise, 0 when collinear).
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::orient;
/// use nalgebra::Point2;
/// let (a, b, c) = (Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.0, 1.0));
/// assert!(orient(&a, &b, &c) > 0.0); // a left turn
/// assert!(orient(&a, &c, &b) < 0.0); // a right turn
/// assert_eq!(orient(&a, &Point2::new(1.0, 1.0), &Point2::new(3.0, 3.0)), 0.0);
/// ```
pub fn orient(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Twice the signed area of the polygon `pts` (at least 3 points; positive
/// counter-clockwise), as a fan of triangles from `pts[0]`.
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::twice_signed_area;
/// use nalgebra::Point2;
/// // The right triangle with legs 2 and 1 has area 1.
/// let ccw = [Point2::new(0.0, 0.0), Point2::new(2.0, 0.0), Point2::new(0.0, 1.0)];
/// assert_eq!(twice_signed_area(&ccw), 2.0);
/// let cw = [ccw[0], ccw[2], ccw[1]];
/// assert_eq!(twice_signed_area(&cw), -2.0);
/// ```
pub fn twice_signed_area(pts: &[Point2<f64>]) -> f64 {
    let n = pts.len();
    let o = pts[0];
    (1..n - 1)
        .map(|i| (pts[i] - o).perp(&(pts[i + 1] - o)))
        .sum()
}

/// Signed area of a polygon (positive counter-clockwise; 0 for fewer than 3 points).
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::signed_area;
/// use nalgebra::Point2;
/// let cw = [Point2::new(0.0, 0.0), Point2::new(0.0, 2.0), Point2::new(1.0, 0.0)];
/// assert_eq!(signed_area(&cw), -1.0);
/// ```
pub fn signed_area(pts: &[Point2<f64>]) -> f64 {
    if pts.len() < 3 {
        return 0.0;
    }
    0.5 * twice_signed_area(pts)
}

/// Twice the signed area (in units of `scale` squared) and the area centroid of a
/// non-empty polygon, computed relative to `origin` (against cancellation far from
/// zero) and in units of `scale` (its sums are cubic in the size: they would
/// underflow for tiny polygons and overflow for huge ones). The centroid is not
/// finite when the area is 0.
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::area_centroid;
/// use nalgebra::Point2;
/// let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(|[x, y]| Point2::new(x, y));
/// assert_eq!(area_centroid(&square, square[0], 1.0), (8.0, Point2::new(1.0, 1.0)));
/// ```
pub fn area_centroid(pts: &[Point2<f64>], origin: Point2<f64>, scale: f64) -> (f64, Point2<f64>) {
    // Dividing by a power of two is multiplying by its inverse, exactly (both are the
    // same real number, rounded once); a product is several times cheaper.
    let inverse = 1.0 / scale;
    let power_of_two = scale.is_normal() && inverse.is_normal() && scale.to_bits() << 12 == 0;
    let in_units = |p: &Point2<f64>| {
        let d = p - origin;
        if power_of_two {
            d * inverse
        } else {
            d / scale
        }
    };
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let Some(first) = pts.first().map(in_units) else {
        return (0.0, Point2::new(f64::NAN, f64::NAN));
    };
    // The edges in order, from vertex 0 to 1 to the one from the last vertex to 0.
    let mut p = first;
    for q in pts[1..].iter().map(in_units).chain(std::iter::once(first)) {
        let cross = p.perp(&q);
        a2 += cross;
        cx += (p.x + q.x) * cross;
        cy += (p.y + q.y) * cross;
        p = q;
    }
    (
        a2,
        origin + Vector2::new(cx / (3.0 * a2), cy / (3.0 * a2)) * scale,
    )
}

/// Keeps the part of a convex polygon where `c . x + d >= 0`.
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::clip_half_plane;
/// use nalgebra::{Point2, Vector2};
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].map(|[x, y]| Point2::new(x, y));
/// // -x + 0.5 >= 0: the left half, cut where the bottom and top edges cross x = 0.5.
/// let left = clip_half_plane(&square, Vector2::new(-1.0, 0.0), 0.5);
/// let left: Vec<[f64; 2]> = left.iter().map(|p| [p.x, p.y]).collect();
/// assert_eq!(left, [[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [0.0, 1.0]]);
/// ```
pub fn clip_half_plane(poly: &[Point2<f64>], c: Vector2<f64>, d: f64) -> Vec<Point2<f64>> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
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

/// Convex hull (counter-clockwise, monotone chain, starting at the lowest-x point)
/// of a few points; collinear points are dropped.
///
/// # Example
/// ```
/// use fcgrasp::geometry::points::convex_hull;
/// use nalgebra::Point2;
/// // The unit square's corners (one twice), its centre and the midpoint of its bottom side.
/// let pts = [[0.5, 0.5], [1.0, 1.0], [0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
/// let hull = convex_hull(pts.iter().map(|&[x, y]| Point2::new(x, y)).collect());
/// let hull: Vec<[f64; 2]> = hull.iter().map(|p| [p.x, p.y]).collect();
/// assert_eq!(hull, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
/// ```
pub fn convex_hull(mut pts: Vec<Point2<f64>>) -> Vec<Point2<f64>> {
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut lower: Vec<Point2<f64>> = Vec::with_capacity(pts.len());
    for p in &pts {
        while lower.len() >= 2
            && (lower[lower.len() - 1] - lower[lower.len() - 2]).perp(&(p - lower[lower.len() - 2]))
                <= 0.0
        {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<Point2<f64>> = Vec::with_capacity(pts.len());
    for p in pts.iter().rev() {
        while upper.len() >= 2
            && (upper[upper.len() - 1] - upper[upper.len() - 2]).perp(&(p - upper[upper.len() - 2]))
                <= 0.0
        {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(v: &[[f64; 2]]) -> Vec<Point2<f64>> {
        v.iter().map(|&[x, y]| Point2::new(x, y)).collect()
    }

    /// The definition: each point divided by the scale, the edges in order.
    fn area_centroid_by_division(
        pts: &[Point2<f64>],
        origin: Point2<f64>,
        scale: f64,
    ) -> (f64, Point2<f64>) {
        let n = pts.len();
        let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let p = (pts[i] - origin) / scale;
            let q = (pts[(i + 1) % n] - origin) / scale;
            let cross = p.perp(&q);
            a2 += cross;
            cx += (p.x + q.x) * cross;
            cy += (p.y + q.y) * cross;
        }
        (
            a2,
            origin + Vector2::new(cx / (3.0 * a2), cy / (3.0 * a2)) * scale,
        )
    }

    /// Random star polygons at scales from 1e-120 to 1e90, in units of a power of two
    /// near their size and of other scales: the same bits as dividing each point.
    #[test]
    fn area_centroid_is_the_divided_sum_bit_for_bit() {
        let mut rng = crate::test_support::Lcg::new(5);
        for case in 0..400 {
            let size = 10f64.powi(-120 + (case % 22) * 10);
            let n = 3 + case as usize % 40;
            let pts: Vec<Point2<f64>> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * (k as f64 + 0.3 * rng.signed()) / n as f64;
                    let r = size * (1.0 + 0.5 * rng.signed());
                    Point2::new(3.0 * size + r * a.cos(), r * a.sin())
                })
                .collect();
            let origin = pts[case as usize % n];
            let unit = 2f64.powi(size.log2().round() as i32);
            for scale in [unit, 0.75 * unit, size, 1.0] {
                let (a2, c) = area_centroid(&pts, origin, scale);
                let (b2, d) = area_centroid_by_division(&pts, origin, scale);
                assert_eq!(a2.to_bits(), b2.to_bits(), "{case} {scale}");
                assert_eq!(
                    (c.x.to_bits(), c.y.to_bits()),
                    (d.x.to_bits(), d.y.to_bits())
                );
            }
        }
    }

    #[test]
    fn clipping_a_square_by_a_diagonal_leaves_a_triangle() {
        let square = points(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]);
        // x + y <= 1.
        let half = clip_half_plane(&square, Vector2::new(-1.0, -1.0), 1.0);
        assert_eq!(signed_area(&half), 0.5);
    }

    #[test]
    fn hull_drops_interior_and_collinear_points() {
        let hull = convex_hull(points(&[
            [0., 0.],
            [2., 0.],
            [1., 0.],
            [1., 1.],
            [2., 2.],
            [0., 2.],
        ]));
        assert_eq!(hull, points(&[[0., 0.], [2., 0.], [2., 2.], [0., 2.]]));
    }
}
