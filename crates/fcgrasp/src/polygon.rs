//! A validated simple polygon with its mass properties, boundary coordinates and projection.

use crate::error::{short, Error, Result};
use nalgebra::{Point2, Vector2};
use parry2d_f64::query::PointQueryWithLocation;
use parry2d_f64::shape::{Polyline, SegmentPointLocation};

/// Largest admissible coordinate magnitude (the centroid sums cubes of coordinates).
pub const MAX_COORDINATE: f64 = 1e100;
/// Up to this many edges `project` scans them; above, it uses parry's polyline tree.
pub const DIRECT_PROJECTION_LIMIT: usize = 16;
/// Smallest admissible polygon extent (squares of lengths must not underflow).
pub const MIN_SIZE: f64 = 1e-150;

/// A simple polygon (no self-intersections), in the caller's vertex order.
///
/// Edge `i` joins `vertices[i]` and `vertices[(i + 1) % n]`. Either orientation is
/// accepted; normals always point into the polygon.
#[derive(Debug, Clone)]
pub struct Polygon {
    vertices: Vec<Point2<f64>>,
    /// Arc length from vertex 0 to vertex i (len n + 1; the last entry is the perimeter).
    cumulative: Vec<f64>,
    signed_area: f64,
    centroid: Point2<f64>,
    rho: f64,
    convex: bool,
    boundary: Polyline,
    /// Per edge: start vertex, edge vector, unit direction, unit inward normal, length.
    edges: Vec<EdgeFrame>,
    inverse_perimeter: f64,
    /// The edges laid out for `project`'s scan (`None` with many edges, or with an
    /// edge whose square underflows: then parry's tree is used).
    scan: Option<Box<EdgeScan>>,
}

/// The edges in structure-of-arrays form for the projection scan.
///
/// Each edge is kept as its line in the frame of the centroid: unit direction `tau`,
/// unit normal `n`, and the offsets `tau . (start - c)`, `n . (start - c)`. For a
/// point `q = p - c`, with `u = tau . q - tau . (start - c)` (position along the
/// edge's line) and `v = n . q - n . (start - c)` (distance from it), the squared
/// distance to the segment is `v^2 + e^2` with `e = max(-u, u - length, 0)` (how
/// far `u` overshoots the segment). That is a handful of multiplications per edge,
/// with no division and no data-dependent branch, so the scan over the edges
/// compiles to straight-line vector arithmetic.
///
/// The columns have [`DIRECT_PROJECTION_LIMIT`] slots; the unused ones hold an edge at
/// infinite distance. The scan covers the first `M` slots, `M` the edge count rounded
/// up to even and known at compile time, so that its loops are unrolled and
/// vectorised two edges at a time.
#[derive(Debug, Clone)]
struct EdgeScan {
    edges: usize,
    direction_x: [f64; DIRECT_PROJECTION_LIMIT],
    direction_y: [f64; DIRECT_PROJECTION_LIMIT],
    normal_x: [f64; DIRECT_PROJECTION_LIMIT],
    normal_y: [f64; DIRECT_PROJECTION_LIMIT],
    along: [f64; DIRECT_PROJECTION_LIMIT],
    across: [f64; DIRECT_PROJECTION_LIMIT],
    length: [f64; DIRECT_PROJECTION_LIMIT],
}

/// `max(a, b)` without `f64::max`'s NaN handling (the scan's values are never NaN).
#[inline(always)]
fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

impl EdgeScan {
    /// The scan of `edges`, or `None` when there are more than
    /// [`DIRECT_PROJECTION_LIMIT`] of them.
    fn of(edges: &[EdgeFrame], centroid: Point2<f64>) -> Option<Box<EdgeScan>> {
        if edges.len() > DIRECT_PROJECTION_LIMIT {
            return None;
        }
        // Padding: zero direction and normal and `across = -inf`, so that v = inf.
        let column = |value: &dyn Fn(&EdgeFrame) -> f64, pad: f64| {
            std::array::from_fn(|i| edges.get(i).map_or(pad, value))
        };
        Some(Box::new(EdgeScan {
            edges: edges.len(),
            direction_x: column(&|f| f.direction.x, 0.0),
            direction_y: column(&|f| f.direction.y, 0.0),
            normal_x: column(&|f| f.normal.x, 0.0),
            normal_y: column(&|f| f.normal.y, 0.0),
            along: column(&|f| f.direction.dot(&(f.start - centroid)), 0.0),
            across: column(&|f| f.normal.dot(&(f.start - centroid)), f64::NEG_INFINITY),
            length: column(&|f| f.length2.sqrt(), 0.0),
        }))
    }

    /// The edge nearest to the point at `offset` from the centroid (the lowest index
    /// among equally near ones, up to rounding); the caller computes the parameter.
    fn nearest(&self, offset: Vector2<f64>) -> usize {
        match self.edges {
            0..=4 => self.nearest_among::<4>(offset),
            5..=6 => self.nearest_among::<6>(offset),
            7..=8 => self.nearest_among::<8>(offset),
            9..=10 => self.nearest_among::<10>(offset),
            11..=12 => self.nearest_among::<12>(offset),
            13..=14 => self.nearest_among::<14>(offset),
            _ => self.nearest_among::<DIRECT_PROJECTION_LIMIT>(offset),
        }
    }

    #[inline(always)]
    fn nearest_among<const M: usize>(&self, offset: Vector2<f64>) -> usize {
        let mut squared = [0.0; M];
        for (i, d2) in squared.iter_mut().enumerate() {
            let u = self.direction_x[i] * offset.x + self.direction_y[i] * offset.y - self.along[i];
            let v = self.normal_x[i] * offset.x + self.normal_y[i] * offset.y - self.across[i];
            let overshoot = larger(larger(-u, u - self.length[i]), 0.0);
            *d2 = v * v + overshoot * overshoot;
        }
        // Argmin by a tournament of adjacent pairs: branch-free (which edge wins is
        // unpredictable) and log2(M) selections deep instead of M. On a tie the left
        // entry, which holds the lower indices, wins.
        let mut index: [usize; M] = std::array::from_fn(|i| i);
        let mut count = M;
        while count > 1 {
            let half = count / 2;
            for j in 0..half {
                let (left, right) = (2 * j, 2 * j + 1);
                let take_right = squared[right] < squared[left];
                squared[j] = if take_right {
                    squared[right]
                } else {
                    squared[left]
                };
                index[j] = if take_right {
                    index[right]
                } else {
                    index[left]
                };
            }
            if count % 2 == 1 {
                squared[half] = squared[count - 1];
                index[half] = index[count - 1];
            }
            count = half + count % 2;
        }
        index[0]
    }
}

/// The precomputed frame of one edge.
#[derive(Debug, Clone, Copy, PartialEq)]
struct EdgeFrame {
    start: Point2<f64>,
    delta: Vector2<f64>,
    inverse_length: f64,
    length2: f64,
    direction: Vector2<f64>,
    normal: Vector2<f64>,
}

/// `|v|`, by the plain square root when its square cannot overflow or underflow
/// (several times faster than `hypot`), else by `hypot`.
fn length(v: Vector2<f64>) -> f64 {
    let big = v.x.abs().max(v.y.abs());
    if big < 1e150 && big > 1e-150 {
        v.norm()
    } else if v.x == 0.0 && v.y == 0.0 {
        // A point exactly on the boundary: common, and hypot is slow. (Not `big`,
        // which `max` makes 0 for a NaN component.)
        0.0
    } else {
        v.x.hypot(v.y)
    }
}

impl EdgeFrame {
    /// The clamped parameter of the point `start + rel` projected on the edge: the
    /// exact quotient `rel . delta / |delta|^2` (so a midpoint gives exactly 0.5)
    /// unless `|delta|^2` underflows.
    fn parameter(&self, rel: Vector2<f64>) -> f64 {
        let t = if self.length2 > 1e-290 {
            rel.dot(&self.delta) / self.length2
        } else {
            rel.dot(&self.direction) * self.inverse_length
        };
        t.clamp(0.0, 1.0)
    }
}

/// Where a point of the plane projects onto the polygon's boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryProjection {
    /// The edge holding the projected point.
    pub edge: usize,
    /// The parameter along that edge, in `[0, 1]`.
    pub t: f64,
    /// The projected point.
    pub point: Point2<f64>,
    /// Distance from the query point to the boundary.
    pub distance: f64,
}

fn orient(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Whether `q`, known to be collinear with segment `a b`, lies within its bounding box.
fn within_box(a: &Point2<f64>, b: &Point2<f64>, q: &Point2<f64>) -> bool {
    q.x >= a.x.min(b.x) && q.x <= a.x.max(b.x) && q.y >= a.y.min(b.y) && q.y <= a.y.max(b.y)
}

/// Exact test whether closed segments `a b` and `c d` share any point.
fn segments_touch(a: &Point2<f64>, b: &Point2<f64>, c: &Point2<f64>, d: &Point2<f64>) -> bool {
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

impl Polygon {
    /// Validates `vertices` and builds the polygon.
    ///
    /// A closing vertex equal to the first one is dropped. Collinear consecutive edges
    /// are allowed.
    ///
    /// # Errors
    /// [`Error::InvalidPolygon`] naming the vertex or edges at fault for: a
    /// non-finite coordinate or one beyond [`MAX_COORDINATE`], an extent below
    /// [`MIN_SIZE`], fewer than 3 vertices, a zero-length edge, a repeated
    /// vertex, (nearly) collinear vertices enclosing no area, or two edges that cross,
    /// touch or overlap.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::Polygon;
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
    /// assert_eq!(square.area(), 4.0);
    /// assert!(Polygon::new(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).is_err());
    /// ```
    pub fn new(vertices: &[[f64; 2]]) -> Result<Polygon> {
        let bad = |msg: String| Err(Error::InvalidPolygon(msg));
        for (i, v) in vertices.iter().enumerate() {
            if !v[0].is_finite() || !v[1].is_finite() {
                return bad(format!(
                    "vertex {i} is ({}, {}); coordinates must be finite numbers",
                    v[0], v[1]
                ));
            }
        }
        for (i, v) in vertices.iter().enumerate() {
            if v[0].abs() > MAX_COORDINATE || v[1].abs() > MAX_COORDINATE {
                return bad(format!(
                    "vertex {i} is ({}, {}); coordinates must lie within +-{MAX_COORDINATE:e} so that areas and torques do not overflow",
                    short(v[0]),
                    short(v[1])
                ));
            }
        }
        let mut pts: Vec<Point2<f64>> = vertices.iter().map(|v| Point2::new(v[0], v[1])).collect();
        if pts.len() >= 2 && pts[pts.len() - 1] == pts[0] {
            pts.pop();
        }
        let n = pts.len();
        if n < 3 {
            return bad(format!(
                "a polygon needs at least 3 distinct vertices, got {n}"
            ));
        }
        for i in 0..n {
            let j = (i + 1) % n;
            if pts[i] == pts[j] {
                return bad(format!(
                    "edge {i} has zero length: vertex {i} and vertex {j} are both ({}, {})",
                    pts[i].x, pts[i].y
                ));
            }
        }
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
        let mut lo = pts[0];
        let mut hi = pts[0];
        for p in &pts {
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
        for i in 0..n {
            let delta = pts[(i + 1) % n] - pts[i];
            let length = delta.x.hypot(delta.y);
            if length < 1e-14 * diagonal {
                return bad(format!(
                    "edge {i} has (nearly) zero length: {} against a polygon {} across",
                    short(length),
                    short(diagonal)
                ));
            }
        }
        let twice_area = Self::twice_signed_area(&pts);
        let far = (1..n)
            .max_by(|&a, &b| {
                (pts[a] - pts[0])
                    .norm_squared()
                    .partial_cmp(&(pts[b] - pts[0]).norm_squared())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
            .unwrap_or(1);
        let all_collinear = (1..n).all(|i| orient(&pts[0], &pts[far], &pts[i]) == 0.0);
        let zero_area = || {
            bad(format!(
                "the polygon has zero area: its {n} vertices are (nearly) collinear"
            ))
        };
        if all_collinear {
            return zero_area();
        }
        Self::check_simple(&pts)?;
        if twice_area.abs() <= 1e-12 * diagonal * diagonal {
            return zero_area();
        }
        let ccw = twice_area > 0.0;
        let signed_area = 0.5 * twice_area;
        // A power of two near the size: scaling by it is exact.
        let unit = 2f64.powi(diagonal.log2().round() as i32);
        let centroid = Self::area_centroid(&pts, lo, unit);
        let rho = pts
            .iter()
            .map(|p| (p - centroid).norm())
            .fold(0.0, f64::max);
        if !(rho.is_finite() && rho > 0.0 && centroid.x.is_finite() && centroid.y.is_finite()) {
            return bad(format!(
                "the polygon's centroid or size is not representable (centroid ({}, {}), rho {}); rescale the coordinates",
                short(centroid.x),
                short(centroid.y),
                short(rho)
            ));
        }
        let mut cumulative = Vec::with_capacity(n + 1);
        cumulative.push(0.0);
        for i in 0..n {
            let delta = pts[(i + 1) % n] - pts[i];
            let len = delta.x.hypot(delta.y);
            cumulative.push(cumulative[i] + len);
        }
        let convex = (0..n).all(|i| {
            let o = orient(&pts[i], &pts[(i + 1) % n], &pts[(i + 2) % n]);
            if ccw {
                o >= 0.0
            } else {
                o <= 0.0
            }
        });
        // The projection index is built on centred coordinates in units of rho, where
        // every coordinate is at most 1 in magnitude whatever the caller's scale.
        let indices = (0..n as u32).map(|i| [i, (i + 1) % n as u32]).collect();
        let unit: Vec<Point2<f64>> = pts
            .iter()
            .map(|p| Point2::from((p - centroid) / rho))
            .collect();
        let boundary = std::panic::catch_unwind(move || Polyline::new(unit, Some(indices))).map_err(|_| {
            Error::InvalidPolygon(
                "the boundary could not be indexed for projection; the coordinates are too extreme".into(),
            )
        })?;
        let edges: Vec<EdgeFrame> = (0..n)
            .map(|i| {
                let delta = pts[(i + 1) % n] - pts[i];
                // hypot does not underflow for tiny edges, unlike x^2 + y^2.
                let direction = delta / delta.x.hypot(delta.y);
                // `+ 0.0` turns a negative zero into a positive one.
                let normal = if ccw {
                    Vector2::new(-direction.y + 0.0, direction.x + 0.0)
                } else {
                    Vector2::new(direction.y + 0.0, -direction.x + 0.0)
                };
                EdgeFrame {
                    start: pts[i],
                    delta,
                    inverse_length: 1.0 / delta.x.hypot(delta.y),
                    length2: delta.norm_squared(),
                    direction,
                    normal,
                }
            })
            .collect();
        let inverse_perimeter = 1.0 / cumulative[n];
        // The scan needs edges whose squares do not underflow (`EdgeScan::of` checks
        // their number).
        let scannable = edges.iter().all(|f: &EdgeFrame| f.length2 > 1e-290);
        Ok(Polygon {
            vertices: pts,
            cumulative,
            signed_area,
            centroid,
            rho,
            convex,
            boundary,
            scan: if scannable {
                EdgeScan::of(&edges, centroid)
            } else {
                None
            },
            edges,
            inverse_perimeter,
        })
    }

    fn twice_signed_area(pts: &[Point2<f64>]) -> f64 {
        let n = pts.len();
        let o = pts[0];
        (1..n - 1)
            .map(|i| (pts[i] - o).perp(&(pts[i + 1] - o)))
            .sum()
    }

    /// Area centroid, computed relative to `origin` (against cancellation far from
    /// zero) and in units of `scale` (its sums are cubic in the size: they would
    /// underflow for tiny polygons and overflow for huge ones).
    fn area_centroid(pts: &[Point2<f64>], origin: Point2<f64>, scale: f64) -> Point2<f64> {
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
        origin + Vector2::new(cx / (3.0 * a2), cy / (3.0 * a2)) * scale
    }

    /// Rejects touching or crossing edges with a sweep over the edges' x-extents.
    fn check_simple(pts: &[Point2<f64>]) -> Result<()> {
        let n = pts.len();
        for i in 0..n {
            let (a, b, c) = (&pts[i], &pts[(i + 1) % n], &pts[(i + 2) % n]);
            if orient(a, b, c) == 0.0 && (b - a).dot(&(c - b)) < 0.0 {
                let j = (i + 1) % n;
                return Err(Error::InvalidPolygon(format!(
                    "edges {i} and {j} overlap: the boundary folds back on itself at vertex {j}"
                )));
            }
        }
        let edge = |i: usize| (&pts[i], &pts[(i + 1) % n]);
        let mut order: Vec<usize> = (0..n).collect();
        let min_x = |i: usize| pts[i].x.min(pts[(i + 1) % n].x);
        let max_x = |i: usize| pts[i].x.max(pts[(i + 1) % n].x);
        order.sort_by(|&a, &b| {
            min_x(a)
                .partial_cmp(&min_x(b))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let mut active: Vec<usize> = Vec::new();
        for &i in &order {
            let x = min_x(i);
            active.retain(|&j| max_x(j) >= x);
            let (a, b) = edge(i);
            for &j in &active {
                let adjacent = (i + 1) % n == j || (j + 1) % n == i;
                if adjacent {
                    continue;
                }
                let (c, d) = edge(j);
                if segments_touch(a, b, c, d) {
                    let (e1, e2) = (i.min(j), i.max(j));
                    return Err(Error::InvalidPolygon(format!(
                        "edges {e1} and {e2} intersect; the polygon must be simple (no crossing or touching edges)"
                    )));
                }
            }
            active.push(i);
        }
        Ok(())
    }

    /// The vertices, without a closing duplicate.
    pub fn vertices(&self) -> &[Point2<f64>] {
        &self.vertices
    }
    /// Number of edges (equal to the number of vertices).
    pub fn n_edges(&self) -> usize {
        self.vertices.len()
    }
    /// Enclosed area (positive).
    pub fn area(&self) -> f64 {
        self.signed_area.abs()
    }
    /// Whether the vertices run counter-clockwise.
    pub fn is_ccw(&self) -> bool {
        self.signed_area > 0.0
    }
    /// Whether every interior angle is at most 180 degrees.
    pub fn is_convex(&self) -> bool {
        self.convex
    }
    /// Area centroid `c`.
    pub fn centroid(&self) -> Point2<f64> {
        self.centroid
    }
    /// Torque scale `rho = max_i |v_i - c|`.
    pub fn rho(&self) -> f64 {
        self.rho
    }
    /// Total boundary length.
    pub fn perimeter(&self) -> f64 {
        self.cumulative[self.vertices.len()]
    }
    fn frame(&self, i: usize) -> &EdgeFrame {
        let n = self.edges.len();
        &self.edges[if i < n { i } else { i % n }]
    }
    /// Endpoints of edge `i` (taken modulo the number of edges).
    pub fn edge(&self, i: usize) -> (Point2<f64>, Point2<f64>) {
        let f = self.frame(i);
        (f.start, f.start + f.delta)
    }
    /// Length of edge `i`.
    pub fn edge_length(&self, i: usize) -> f64 {
        let i = i % self.n_edges();
        self.cumulative[i + 1] - self.cumulative[i]
    }
    /// Unit direction `tau` of edge `i`, from its first to its second vertex.
    pub fn edge_direction(&self, i: usize) -> Vector2<f64> {
        self.frame(i).direction
    }
    /// Unit normal of edge `i` pointing into the polygon.
    ///
    /// # Example
    /// ```
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(square.inward_normal(0), nalgebra::Vector2::new(0.0, 1.0));
    /// ```
    pub fn inward_normal(&self, i: usize) -> Vector2<f64> {
        self.frame(i).normal
    }
    /// The point at parameter `t` of edge `i`: `v[i] + t (v[i+1] - v[i])`.
    pub fn point_on_edge(&self, i: usize, t: f64) -> Point2<f64> {
        let f = self.frame(i);
        f.start + f.delta * t
    }
    /// Perimeter coordinate `s in [0, 1)` of parameter `t` on edge `i`.
    ///
    /// # Example
    /// ```
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(square.perimeter_coordinate(1, 0.5), 0.375);
    /// ```
    pub fn perimeter_coordinate(&self, i: usize, t: f64) -> f64 {
        let n = self.n_edges();
        let i = if i < n { i } else { i % n };
        let start = self.cumulative[i];
        let s = (start + t * (self.cumulative[i + 1] - start)) * self.inverse_perimeter;
        if (0.0..1.0).contains(&s) {
            s
        } else {
            s.rem_euclid(1.0)
        }
    }
    /// Edge index and parameter of perimeter coordinate `s` (wrapped into `[0, 1)`).
    ///
    /// # Example
    /// ```
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(square.locate(1.125), (0, 0.5));
    /// ```
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let n = self.n_edges();
        let s = if (0.0..1.0).contains(&s) {
            s
        } else {
            s.rem_euclid(1.0)
        };
        let arc = s * self.perimeter();
        // First vertex whose arc length exceeds `arc`, minus one. The arc lengths are
        // sorted, so that is the number not exceeding `arc`: counted without branches
        // for a few edges (where a binary search's branches are unpredictable).
        let ends = &self.cumulative[1..=n];
        let upper = if n <= 2 * DIRECT_PROJECTION_LIMIT {
            ends.iter().map(|&c| usize::from(c <= arc)).sum()
        } else {
            ends.partition_point(|&c| c <= arc)
        };
        let edge = upper.min(n - 1);
        let len = self.cumulative[edge + 1] - self.cumulative[edge];
        let t = ((arc - self.cumulative[edge]) / len).clamp(0.0, 1.0);
        (edge, t)
    }
    /// The boundary point at perimeter coordinate `s`.
    pub fn point_at(&self, s: f64) -> Point2<f64> {
        let (edge, t) = self.locate(s);
        self.point_on_edge(edge, t)
    }
    /// Projects `p` onto the boundary (parry's polyline projection; a direct scan for
    /// polygons of at most [`DIRECT_PROJECTION_LIMIT`] edges). A point more than
    /// `1e100 rho` away (or not finite) gets its distance to the centroid and vertex 0.
    ///
    /// # Example
    /// ```
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let proj = square.project(nalgebra::Point2::new(0.25, -0.5));
    /// assert_eq!((proj.edge, proj.t, proj.distance), (0, 0.25, 0.5));
    /// ```
    pub fn project(&self, p: Point2<f64>) -> BoundaryProjection {
        match self.nearest_boundary_point(p) {
            Some((edge, t, point)) => BoundaryProjection {
                edge,
                t,
                point,
                distance: length(p - point),
            },
            // So far away (or not finite) that squared distances would overflow inside
            // the projection: every boundary point is at distance far +- rho.
            None => BoundaryProjection {
                edge: 0,
                t: 0.0,
                point: self.vertices[0],
                distance: length(p - self.centroid),
            },
        }
    }

    /// [`Polygon::project`] for a point that must be within `limit` of the boundary:
    /// the projection, or `Err` with the distance when it is farther. Only a point near
    /// the limit pays for the square root.
    pub(crate) fn project_within(
        &self,
        p: Point2<f64>,
        limit: f64,
    ) -> std::result::Result<(usize, f64, Point2<f64>), f64> {
        let Some((edge, t, point)) = self.nearest_boundary_point(p) else {
            return Err(self.project(p).distance);
        };
        // false for NaN, and when limit^2 underflows: then the exact comparison.
        if (p - point).norm_squared() < limit * limit {
            return Ok((edge, t, point));
        }
        let distance = length(p - point);
        if distance > limit {
            Err(distance)
        } else {
            Ok((edge, t, point))
        }
    }

    /// The edge, parameter and point of the boundary nearest `p`; `None` for a point
    /// more than `1e100 rho` from the centroid (or not finite).
    #[inline]
    fn nearest_boundary_point(&self, p: Point2<f64>) -> Option<(usize, f64, Point2<f64>)> {
        let offset = p - self.centroid;
        let limit = 1e100 * self.rho;
        if !(offset.x.abs() <= limit && offset.y.abs() <= limit) {
            return None;
        }
        let (edge, t) = if let Some(scan) = &self.scan {
            // A few edges: a scan is faster than descending parry's tree.
            let edge = scan.nearest(offset);
            let f = self.frame(edge);
            (edge, f.parameter(p - f.start))
        } else {
            let local = Point2::from(offset / self.rho);
            let (_, (segment, location)) = self
                .boundary
                .project_local_point_and_get_location(&local, false);
            // parry picks the edge; the parameter is recomputed in the caller's
            // coordinates, so that e.g. an exact midpoint gives t = 0.5 exactly.
            let edge = segment as usize;
            let f = self.frame(edge);
            let t = match location {
                SegmentPointLocation::OnVertex(0) => 0.0,
                SegmentPointLocation::OnVertex(_) => 1.0,
                SegmentPointLocation::OnEdge(_) => f.parameter(p - f.start),
            };
            (edge, t)
        };
        let f = self.frame(edge);
        Some((edge, t, f.start + f.delta * t))
    }

    /// Distance along the unit direction `direction` from `origin` to the first point
    /// of the boundary within `max_distance` (parry's polyline ray cast), or `None`.
    ///
    /// # Example
    /// ```
    /// use nalgebra::{Point2, Vector2};
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let hit = square.cast_ray(Point2::new(0.5, -1.0), Vector2::new(0.0, 1.0), 10.0);
    /// assert_eq!(hit, Some(1.0));
    /// assert_eq!(square.cast_ray(Point2::new(0.5, -1.0), Vector2::new(0.0, -1.0), 10.0), None);
    /// ```
    pub fn cast_ray(
        &self,
        origin: Point2<f64>,
        direction: Vector2<f64>,
        max_distance: f64,
    ) -> Option<f64> {
        use parry2d_f64::query::{Ray, RayCast};
        // The index lives in centred coordinates in units of rho (see `new`).
        let local = Point2::from((origin - self.centroid) / self.rho);
        self.boundary
            .cast_local_ray(&Ray::new(local, direction), max_distance / self.rho, false)
            .map(|toi| toi * self.rho)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn message(result: Result<Polygon>) -> String {
        match result {
            Err(Error::InvalidPolygon(m)) => m,
            other => panic!("expected an invalid polygon, got {other:?}"),
        }
    }

    #[test]
    fn unit_square_properties() {
        let sq = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        assert_eq!(sq.area(), 1.0);
        assert_eq!(sq.perimeter(), 4.0);
        assert_eq!(sq.centroid(), Point2::new(0.5, 0.5));
        assert!((sq.rho() - 0.5f64.sqrt()).abs() < 1e-15);
        assert!(sq.is_convex() && sq.is_ccw());
    }

    #[test]
    fn clockwise_input_has_inward_normals() {
        let sq = Polygon::new(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
        assert!(!sq.is_ccw());
        // Edge 0 runs up the left side; inward is +x.
        assert_eq!(sq.inward_normal(0), Vector2::new(1.0, 0.0));
    }

    #[test]
    fn centroid_of_l_shape_is_area_weighted() {
        // Two unit squares side by side plus one on top of the left: area 3.
        let l =
            Polygon::new(&[[0., 0.], [2., 0.], [2., 1.], [1., 1.], [1., 2.], [0., 2.]]).unwrap();
        assert_eq!(l.area(), 3.0);
        let c = l.centroid();
        // Squares centred at (0.5,0.5), (1.5,0.5), (0.5,1.5).
        assert!((c.x - 2.5 / 3.0).abs() < 1e-15 && (c.y - 2.5 / 3.0).abs() < 1e-15);
        assert!(!l.is_convex());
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
    fn perimeter_coordinates_round_trip() {
        let p = Polygon::new(&[[0., 0.], [3., 0.], [3., 1.], [0., 1.]]).unwrap();
        for &s in &[0.0, 0.1, 0.374, 0.5, 0.62, 0.99] {
            let (e, t) = p.locate(s);
            assert!((p.perimeter_coordinate(e, t) - s).abs() < 1e-15);
        }
        assert_eq!(p.locate(0.5), (2, 0.0));
        assert_eq!(p.point_at(0.125), Point2::new(1.0, 0.0));
    }

    #[test]
    fn projection_finds_edge_and_parameter() {
        let p = Polygon::new(&[[0., 0.], [4., 0.], [4., 2.], [0., 2.]]).unwrap();
        let proj = p.project(Point2::new(5.0, 1.5));
        assert_eq!(proj.edge, 1);
        assert!((proj.t - 0.75).abs() < 1e-15);
        assert!((proj.distance - 1.0).abs() < 1e-15);
    }

    /// Distance from `p` to edge `i`, the textbook way (clamped projection).
    fn distance_to_edge(polygon: &Polygon, i: usize, p: Point2<f64>) -> f64 {
        let (a, b) = polygon.edge(i);
        let d = b - a;
        let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        (p - (a + d * t)).norm()
    }

    #[test]
    fn edge_scan_finds_the_nearest_edge_of_star_polygons_with_3_to_16_edges() {
        // Deterministic star-shaped polygons around (3, -2) and points around them;
        // the scan must pick an edge whose textbook distance is the least.
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in 3..=DIRECT_PROJECTION_LIMIT {
            for _ in 0..20 {
                let v: Vec<[f64; 2]> = (0..n)
                    .map(|i| {
                        let angle = std::f64::consts::TAU * (i as f64 + 0.8 * uniform()) / n as f64;
                        let radius = 0.3 + uniform();
                        [3.0 + radius * angle.cos(), -2.0 + radius * angle.sin()]
                    })
                    .collect();
                let polygon = Polygon::new(&v).unwrap();
                assert!(polygon.scan.is_some(), "{n} edges are scanned");
                for k in 0..200 {
                    let p = if k % 2 == 0 {
                        Point2::new(
                            3.0 + 3.0 * (uniform() - 0.5),
                            -2.0 + 3.0 * (uniform() - 0.5),
                        )
                    } else {
                        polygon.point_at(uniform())
                    };
                    let got = polygon.project(p);
                    let best = (0..n)
                        .map(|i| distance_to_edge(&polygon, i, p))
                        .fold(f64::INFINITY, f64::min);
                    let mine = distance_to_edge(&polygon, got.edge, p);
                    assert!(
                        mine <= best + 1e-12,
                        "{n} edges, {p}: edge {} at {mine}, best {best}",
                        got.edge
                    );
                    assert!(
                        (got.distance - best).abs() <= 1e-12,
                        "{n} edges, {p}: {} vs {best}",
                        got.distance
                    );
                }
            }
        }
    }

    #[test]
    fn edge_scan_prefers_the_lower_edge_on_an_exact_tie() {
        // A vertex is equally near both of its edges: the scan reports the lower one,
        // as a scan in index order would.
        let square = Polygon::new(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]).unwrap();
        assert_eq!(square.project(Point2::new(1.0, 0.0)).edge, 0);
        assert_eq!(square.project(Point2::new(2.0, 2.0)).edge, 1);
        assert_eq!(square.project(Point2::new(0.0, 0.0)).edge, 0);
        assert_eq!(square.project(Point2::new(-1.0, -1.0)).edge, 0);
    }

    #[test]
    fn tiny_and_huge_scales_are_valid() {
        for scale in [1e-9, 1e9] {
            let p = Polygon::new(&[[0., 0.], [scale, 0.], [scale, scale], [0., scale]]).unwrap();
            assert!((p.area() / (scale * scale) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn centroid_of_tiny_and_huge_polygons_scales_issue_1_1() {
        for scale in [1e-140, 1e-110, 1e90] {
            let v = [[0., 0.], [2. * scale, 0.], [2. * scale, scale], [0., scale]];
            let c = Polygon::new(&v).unwrap().centroid();
            assert!(
                (c.x / scale - 1.0).abs() < 1e-12 && (c.y / scale - 0.5).abs() < 1e-12,
                "{scale}: {c}"
            );
        }
    }

    #[test]
    fn project_within_agrees_with_project_at_every_scale() {
        // Squared distances against the squared limit, also where the square is
        // subnormal (the smallest polygons, 1e-149 across: limit^2 ~ 1e-311).
        for scale in [1e-149, 1e-140, 1e-9, 1.0, 1e9, 1e90] {
            let p = Polygon::new(&[[0., 0.], [scale, 0.], [scale, scale], [0., scale]]).unwrap();
            let limit = 1e-6 * p.rho();
            for (x, y) in [
                (0.3, 0.0),
                (0.3, -0.4e-6),
                (0.7, 1.0 + 2e-6),
                (1.0 + 1e-3, 0.5),
            ] {
                let q = Point2::new(x * scale, y * scale);
                let proj = p.project(q);
                match p.project_within(q, limit) {
                    Ok((edge, t, point)) => {
                        assert!(proj.distance <= limit, "{scale} ({x}, {y})");
                        assert_eq!((edge, t, point), (proj.edge, proj.t, proj.point));
                    }
                    Err(distance) => {
                        assert!(proj.distance > limit, "{scale} ({x}, {y})");
                        assert_eq!(distance, proj.distance);
                    }
                }
            }
            // Which of the four are accepted does not depend on the scale.
            let accepted = [(0.3, 0.0), (0.3, -0.4e-6)].map(|(x, y)| {
                p.project_within(Point2::new(x * scale, y * scale), limit)
                    .is_ok()
            });
            assert_eq!(accepted, [true, true], "{scale}");
        }
    }

    #[test]
    fn sliver_is_valid() {
        let p = Polygon::new(&[[0., 0.], [1e6, 0.], [1e6, 1.], [0., 1.]]).unwrap();
        assert_eq!(p.area(), 1e6);
    }
}
