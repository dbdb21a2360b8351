//! The validation of a simple polygon's vertex list, in named steps, each naming the vertex or edges at fault.

use super::points::{orient, twice_signed_area};
use super::sweep::first_touching_pair;
use crate::error::{short, Error, Result};
use nalgebra::Point2;

/// Largest admissible coordinate magnitude (the centroid sums cubes of coordinates).
pub const MAX_COORDINATE: f64 = 1e100;
/// Smallest admissible polygon extent (squares of lengths must not underflow).
pub const MIN_SIZE: f64 = 1e-150;

/// A vertex list that passed every check.
pub(super) struct Valid {
    /// The vertices, without a closing duplicate.
    pub(super) points: Vec<Point2<f64>>,
    /// The lower corner of their bounding box.
    pub(super) lower: Point2<f64>,
    /// The length of their bounding box's diagonal.
    pub(super) diagonal: f64,
    /// Twice the signed area.
    pub(super) twice_area: f64,
}

/// What [`frame`] finds out about the vertices: the size and area of [`Valid`].
pub(super) struct Frame {
    pub(super) lower: Point2<f64>,
    pub(super) diagonal: f64,
    pub(super) twice_area: f64,
}

/// The checks after the vertices are read, in the order their faults are reported.
/// They fall into two halves that need nothing from each other, [`frame`] and
/// [`crossings`], so that a large polygon runs them side by side; of their faults
/// the one of the earlier stage is reported, which is the first fault in this
/// order whichever half finds it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Stage {
    /// No zero-length edge ([`frame`]).
    ZeroLength,
    /// No repeated vertex ([`crossings`]).
    Repeated,
    /// An extent of at least [`MIN_SIZE`], no edge (nearly) zero against it, not every
    /// vertex collinear ([`frame`]).
    Extent,
    /// No edges that fold back, cross or touch ([`crossings`]).
    Crossing,
    /// An area that is not (nearly) zero ([`frame`]).
    Area,
    /// Whatever is built from the vertices once they pass (the polygon's own checks).
    Built,
}

/// A result whose fault carries its [`Stage`].
pub(super) type Staged<T> = std::result::Result<T, (Stage, Error)>;

/// Tags `result`'s fault with `stage`.
pub(super) fn at<T>(stage: Stage, result: Result<T>) -> Staged<T> {
    result.map_err(|error| (stage, error))
}

/// `built` when both halves passed, else the fault of the earlier stage.
pub(super) fn first_fault<T>(crossings: Staged<()>, built: Staged<T>) -> Result<T> {
    match (crossings, built) {
        (Ok(()), Ok(value)) => Ok(value),
        (Err((_, error)), Ok(_)) | (Ok(()), Err((_, error))) => Err(error),
        (Err((first, a)), Err((second, b))) => Err(if first < second { a } else { b }),
    }
}

fn bad<T>(message: String) -> Result<T> {
    Err(Error::InvalidPolygon(message))
}

/// Checks that `vertices` describe a simple polygon with positive area, in this order
/// (the first fault found is reported): finite coordinates, coordinates within
/// [`MAX_COORDINATE`], at least 3 vertices once a closing duplicate is dropped, then
/// the stages of [`Stage`]: no zero-length edge, no repeated vertex, an extent of at
/// least [`MIN_SIZE`], no edge (nearly) zero against that extent, not every vertex
/// collinear, no edges that fold back, cross or touch, and an area that is not
/// (nearly) zero.
pub(super) fn simple_polygon(vertices: &[[f64; 2]]) -> Result<Valid> {
    let points = vertex_points(vertices)?;
    let crossed = crossings(&points);
    let Frame {
        lower,
        diagonal,
        twice_area,
    } = first_fault(crossed, frame(&points))?;
    Ok(Valid {
        points,
        lower,
        diagonal,
        twice_area,
    })
}

/// The vertices as points, once every coordinate is finite and within
/// [`MAX_COORDINATE`] and at least 3 are left without a closing duplicate.
pub(super) fn vertex_points(vertices: &[[f64; 2]]) -> Result<Vec<Point2<f64>>> {
    check_finite(vertices)?;
    check_magnitude(vertices)?;
    let points = without_closing_vertex(vertices);
    let n = points.len();
    if n < 3 {
        return bad(format!(
            "a polygon needs at least 3 distinct vertices, got {n}"
        ));
    }
    Ok(points)
}

/// The stages about edge lengths, extent and area ([`Stage::ZeroLength`],
/// [`Stage::Extent`], [`Stage::Area`]) of [`vertex_points`]' points. Points that pass
/// have edges no shorter than the limit and an area, so the polygon can be built
/// from them without a panic whether or not [`crossings`] passes (on points that fail
/// it, what the build gives is dropped for the crossing fault).
pub(super) fn frame(points: &[Point2<f64>]) -> Staged<Frame> {
    at(Stage::ZeroLength, check_zero_length_edges(points))?;
    let (lower, diagonal) = at(Stage::Extent, extent(points))?;
    at(Stage::Extent, check_short_edges(points, diagonal))?;
    if all_collinear(points) {
        return at(Stage::Extent, zero_area(points.len()));
    }
    let twice_area = twice_signed_area(points);
    if twice_area.abs() <= 1e-12 * diagonal * diagonal {
        return at(Stage::Area, zero_area(points.len()));
    }
    Ok(Frame {
        lower,
        diagonal,
        twice_area,
    })
}

/// The stages about how edges meet ([`Stage::Repeated`], [`Stage::Crossing`]) of
/// [`vertex_points`]' points: distinct vertices, then no edges that fold back, cross
/// or touch (the sweep, which needs the vertices distinct).
pub(super) fn crossings(points: &[Point2<f64>]) -> Staged<()> {
    at(Stage::Repeated, check_repeated_vertices(points))?;
    at(Stage::Crossing, check_simple(points))
}

/// The error of a polygon of `n` vertices that encloses no area.
fn zero_area<T>(n: usize) -> Result<T> {
    bad(format!(
        "the polygon has zero area: its {n} vertices are (nearly) collinear"
    ))
}

/// Every coordinate is a finite number.
fn check_finite(vertices: &[[f64; 2]]) -> Result<()> {
    for (i, v) in vertices.iter().enumerate() {
        if !v[0].is_finite() || !v[1].is_finite() {
            return bad(format!(
                "vertex {i} is ({}, {}); coordinates must be finite numbers",
                v[0], v[1]
            ));
        }
    }
    Ok(())
}

/// Every coordinate is within [`MAX_COORDINATE`].
fn check_magnitude(vertices: &[[f64; 2]]) -> Result<()> {
    for (i, v) in vertices.iter().enumerate() {
        if v[0].abs() > MAX_COORDINATE || v[1].abs() > MAX_COORDINATE {
            return bad(format!(
                "vertex {i} is ({}, {}); coordinates must lie within +-{MAX_COORDINATE:e} so that areas and torques do not overflow",
                short(v[0]),
                short(v[1])
            ));
        }
    }
    Ok(())
}

/// The vertices as points, without a closing vertex equal to the first one.
fn without_closing_vertex(vertices: &[[f64; 2]]) -> Vec<Point2<f64>> {
    let mut pts: Vec<Point2<f64>> = vertices.iter().map(|v| Point2::new(v[0], v[1])).collect();
    if pts.len() >= 2 && pts[pts.len() - 1] == pts[0] {
        pts.pop();
    }
    pts
}

/// No two consecutive vertices are equal.
fn check_zero_length_edges(pts: &[Point2<f64>]) -> Result<()> {
    let n = pts.len();
    for i in 0..n {
        let j = if i + 1 == n { 0 } else { i + 1 };
        if pts[i] == pts[j] {
            return bad(format!(
                "edge {i} has zero length: vertex {i} and vertex {j} are both ({}, {})",
                pts[i].x, pts[i].y
            ));
        }
    }
    Ok(())
}

/// No vertex appears twice.
///
/// A hash table of the points answers whether any point repeats (one probe or two a
/// vertex); only then are the vertices sorted, to name the first repeated point in
/// (x, y) order and its two lowest indices.
fn check_repeated_vertices(pts: &[Point2<f64>]) -> Result<()> {
    if !any_repeated(pts) {
        return Ok(());
    }
    let n = pts.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| {
        (pts[a].x, pts[a].y)
            .partial_cmp(&(pts[b].x, pts[b].y))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    for w in order.windows(2) {
        if pts[w[0]] == pts[w[1]] {
            let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
            return bad(format!(
                "vertex {a} and vertex {b} are the same point ({}, {}); each vertex must appear once",
                pts[a].x, pts[a].y
            ));
        }
    }
    Ok(())
}

/// Whether two of `pts` are equal (`-0` equals `0`): every pair for a few points, else
/// an open-addressing hash table of the vertex indices.
fn any_repeated(pts: &[Point2<f64>]) -> bool {
    if pts.len() <= 16 {
        return pts.iter().enumerate().any(|(i, p)| pts[..i].contains(p));
    }
    // `+ 0.0` turns -0 into 0, so that equal points have equal bits.
    let bits = |p: &Point2<f64>| ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits());
    let size = (2 * pts.len()).next_power_of_two();
    let mask = size - 1;
    let mut table = vec![u32::MAX; size];
    for (i, p) in pts.iter().enumerate() {
        let (x, y) = bits(p);
        let mixed = (x.rotate_left(29) ^ y).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        // A second round: the first leaves the high bits blind to the low ones' carries
        // when coordinates are small integers (their low mantissa bits all zero).
        let hash = (mixed ^ (mixed >> 32)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let mut at = (hash >> 40) as usize & mask;
        loop {
            let other = table[at];
            if other == u32::MAX {
                table[at] = i as u32;
                break;
            }
            if bits(&pts[other as usize]) == (x, y) {
                return true;
            }
            at = (at + 1) & mask;
        }
    }
    false
}

/// The lower corner and the diagonal of the bounding box, which must be at least
/// [`MIN_SIZE`].
fn extent(pts: &[Point2<f64>]) -> Result<(Point2<f64>, f64)> {
    let mut lo = pts[0];
    let mut hi = pts[0];
    for p in pts {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let diagonal = (hi - lo).norm();
    if diagonal < MIN_SIZE {
        return bad(format!(
            "the polygon is {} across; it must be at least {MIN_SIZE:e} so that lengths and normals do not underflow",
            short(diagonal)
        ));
    }
    Ok((lo, diagonal))
}

/// No edge is shorter than `1e-14` of the polygon's extent.
fn check_short_edges(pts: &[Point2<f64>], diagonal: f64) -> Result<()> {
    let n = pts.len();
    let shortest = 1e-14 * diagonal;
    // An edge whose squared length clearly exceeds the square of the limit is long
    // enough whatever the rounding (the square is normal: not for polygons below
    // about 1e-140 across, which take the exact `hypot` for every edge).
    let clearly_long = shortest * shortest * (1.0 + 1e-6);
    let squares_are_exact_enough = clearly_long > f64::MIN_POSITIVE * 1e20;
    for i in 0..n {
        let delta = pts[if i + 1 == n { 0 } else { i + 1 }] - pts[i];
        if squares_are_exact_enough && delta.norm_squared() > clearly_long {
            continue;
        }
        let length = delta.x.hypot(delta.y);
        if length < shortest {
            return bad(format!(
                "edge {i} has (nearly) zero length: {} against a polygon {} across",
                short(length),
                short(diagonal)
            ));
        }
    }
    Ok(())
}

/// Whether every vertex lies exactly on the line through vertex 0 and the vertex
/// farthest from it.
fn all_collinear(pts: &[Point2<f64>]) -> bool {
    let n = pts.len();
    let far = (1..n)
        .max_by(|&a, &b| {
            (pts[a] - pts[0])
                .norm_squared()
                .partial_cmp(&(pts[b] - pts[0]).norm_squared())
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(1);
    (1..n).all(|i| orient(&pts[0], &pts[far], &pts[i]) == 0.0)
}

/// Rejects edges that fold back at a vertex, then touching or crossing edges with a
/// Shamos–Hoey sweep (`sweep.rs`), O(n log n).
fn check_simple(pts: &[Point2<f64>]) -> Result<()> {
    let n = pts.len();
    let wrap = |i: usize| if i >= n { i - n } else { i };
    for i in 0..n {
        let j = wrap(i + 1);
        let (a, b, c) = (&pts[i], &pts[j], &pts[wrap(i + 2)]);
        if (b - a).dot(&(c - b)) < 0.0 && orient(a, b, c) == 0.0 {
            return Err(Error::InvalidPolygon(format!(
                "edges {i} and {j} overlap: the boundary folds back on itself at vertex {j}"
            )));
        }
    }
    if let Some((e1, e2)) = first_touching_pair(pts) {
        return Err(Error::InvalidPolygon(format!(
            "edges {e1} and {e2} intersect; the polygon must be simple (no crossing or touching edges)"
        )));
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::Polygon;
    use super::*;

    fn message(result: Result<Polygon>) -> String {
        match result {
            Err(Error::InvalidPolygon(m)) => m,
            other => panic!("expected an invalid polygon, got {other:?}"),
        }
    }

    #[test]
    fn closing_vertex_is_dropped() {
        let p = Polygon::new(&[[0., 0.], [1., 0.], [0., 1.], [0., 0.]]).unwrap();
        assert_eq!(p.n_edges(), 3);
    }

    #[test]
    fn collinear_consecutive_edges_are_valid() {
        let p = Polygon::new(&[[0., 0.], [1., 0.], [2., 0.], [2., 1.], [0., 1.]]).unwrap();
        assert_eq!(p.area(), 2.0);
        assert!(p.is_convex());
    }

    #[test]
    fn invalid_polygons_name_the_fault() {
        assert!(message(Polygon::new(&[[0., 0.], [1., 0.]])).contains("at least 3"));
        assert!(message(Polygon::new(&[[0., 0.], [f64::NAN, 0.], [0., 1.]])).contains("vertex 1"));
        assert!(
            message(Polygon::new(&[[0., 0.], [1., 0.], [1., 0.], [0., 1.]]))
                .contains("edge 1 has zero length")
        );
        let repeated = message(Polygon::new(&[
            [0., 0.],
            [2., 0.],
            [1., 1.],
            [2., 2.],
            [0., 2.],
            [1., 1.],
        ]));
        assert!(repeated.contains("vertex 2 and vertex 5"), "{repeated}");
        assert!(message(Polygon::new(&[[0., 0.], [1., 1.], [3., 3.]])).contains("zero area"));
        let bowtie = message(Polygon::new(&[[0., 0.], [1., 1.], [1., 0.], [0., 1.]]));
        assert!(bowtie.contains("edges 0 and 2 intersect"), "{bowtie}");
        let spike = message(Polygon::new(&[
            [0., 0.],
            [4., 0.],
            [4., 4.],
            [2., 4.],
            [2., -1.],
            [0., 4.],
        ]));
        assert!(spike.contains("intersect"), "{spike}");
        let fold = message(Polygon::new(&[[0., 0.], [2., 0.], [1., 0.], [1., 1.]]));
        assert!(fold.contains("fold"), "{fold}");
    }

    #[test]
    fn touching_vertex_is_rejected() {
        // Vertex 3 touches edge 0 at its midpoint.
        let msg = message(Polygon::new(&[
            [0., 0.],
            [2., 0.],
            [2., 2.],
            [1., 0.],
            [0., 2.],
        ]));
        assert!(msg.contains("intersect"), "{msg}");
    }

    #[test]
    fn tiny_and_huge_scales_are_valid() {
        for scale in [1e-9, 1e9] {
            let p = Polygon::new(&[[0., 0.], [scale, 0.], [scale, scale], [0., scale]]).unwrap();
            assert!((p.area() / (scale * scale) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn sliver_is_valid() {
        let p = Polygon::new(&[[0., 0.], [1e6, 0.], [1e6, 1.], [0., 1.]]).unwrap();
        assert_eq!(p.area(), 1e6);
    }
}
