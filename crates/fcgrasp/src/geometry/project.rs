//! Projection onto a polygon's boundary: the edges' frames, the direct scan of a few edges and parry's polyline for many.

use nalgebra::{Point2, Vector2};
use parry2d_f64::query::PointQueryWithLocation;
use parry2d_f64::shape::{Polyline, SegmentPointLocation};
use std::sync::OnceLock;

/// Up to this many edges `project` scans them; above, it uses parry's polyline tree.
pub const DIRECT_PROJECTION_LIMIT: usize = 16;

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
pub(super) struct EdgeFrame {
    /// The edge's first vertex.
    pub(super) start: Point2<f64>,
    /// From the first vertex to the second.
    pub(super) delta: Vector2<f64>,
    /// The edge's length (`hypot`: it does not underflow for tiny edges); the
    /// polygon's perimeter coordinates add these up.
    pub(super) length: f64,
    inverse_length: f64,
    length2: f64,
    /// Unit direction `tau`.
    pub(super) direction: Vector2<f64>,
    /// Unit inward normal.
    pub(super) normal: Vector2<f64>,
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
    /// The frame of the edge from `start` to `end` of a ring that runs
    /// counter-clockwise around the material when `ccw` (the normal is then the
    /// direction turned left, else turned right).
    fn of(start: Point2<f64>, end: Point2<f64>, ccw: bool) -> EdgeFrame {
        let delta = end - start;
        // hypot does not underflow for tiny edges, unlike x^2 + y^2.
        let length = delta.x.hypot(delta.y);
        let direction = delta / length;
        // `+ 0.0` turns a negative zero into a positive one.
        let normal = if ccw {
            Vector2::new(-direction.y + 0.0, direction.x + 0.0)
        } else {
            Vector2::new(direction.y + 0.0, -direction.x + 0.0)
        };
        EdgeFrame {
            start,
            delta,
            length,
            inverse_length: 1.0 / length,
            length2: delta.norm_squared(),
            direction,
            normal,
        }
    }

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

/// The boundary's edges, indexed for projection and ray casts.
#[derive(Debug, Clone)]
pub(super) struct Boundary {
    /// Per edge: start vertex, edge vector, unit direction, unit inward normal, length.
    edges: Vec<EdgeFrame>,
    /// Where each ring's edges end, for a boundary of several rings (empty for one).
    ring_ends: Vec<usize>,
    /// parry's polyline of the boundary, in centred coordinates in units of rho, built
    /// on first use (most polygons never need it: few edges are scanned directly, and
    /// contacts given as edges and parameters need no projection); `None` inside when
    /// parry could not build it, and then every edge is searched.
    index: OnceLock<Option<Polyline>>,
    /// The edges laid out for `project`'s scan (`None` with many edges, or with an
    /// edge whose square underflows: then parry's tree is used).
    scan: Option<Box<EdgeScan>>,
    centroid: Point2<f64>,
    rho: f64,
}

impl Boundary {
    /// The boundary of the validated polygon `pts` (counter-clockwise when `ccw`) with
    /// area centroid `centroid` and torque scale `rho`.
    pub(super) fn new(pts: &[Point2<f64>], ccw: bool, centroid: Point2<f64>, rho: f64) -> Boundary {
        let n = pts.len();
        let edges: Vec<EdgeFrame> = (0..n)
            .map(|i| EdgeFrame::of(pts[i], pts[if i + 1 == n { 0 } else { i + 1 }], ccw))
            .collect();
        Boundary::of_edges(edges, Vec::new(), centroid, rho)
    }

    /// The boundary of several closed rings laid end to end in `pts`: ring `r` holds
    /// the vertices `ends[r - 1]..ends[r]` (from 0 for the first), and its normals are
    /// those of a counter-clockwise ring when `ccw[r]`.
    pub(super) fn of_rings(
        pts: &[Point2<f64>],
        ends: &[usize],
        ccw: &[bool],
        centroid: Point2<f64>,
        rho: f64,
    ) -> Boundary {
        let mut edges = Vec::with_capacity(pts.len());
        let mut start = 0;
        for (&end, &turn) in ends.iter().zip(ccw) {
            for i in start..end {
                let next = if i + 1 == end { start } else { i + 1 };
                edges.push(EdgeFrame::of(pts[i], pts[next], turn));
            }
            start = end;
        }
        Boundary::of_edges(edges, ends.to_vec(), centroid, rho)
    }

    /// The running sums of the edges' lengths, from 0: `n + 1` values, the last the
    /// perimeter.
    pub(super) fn cumulative_lengths(&self) -> Vec<f64> {
        let mut cumulative = Vec::with_capacity(self.edges.len() + 1);
        let mut total = 0.0;
        cumulative.push(total);
        for frame in &self.edges {
            total += frame.length;
            cumulative.push(total);
        }
        cumulative
    }

    fn of_edges(
        edges: Vec<EdgeFrame>,
        ring_ends: Vec<usize>,
        centroid: Point2<f64>,
        rho: f64,
    ) -> Boundary {
        // The scan needs edges whose squares do not underflow (`EdgeScan::of` checks
        // their number).
        let scannable = edges.iter().all(|f: &EdgeFrame| f.length2 > 1e-290);
        Boundary {
            scan: if scannable {
                EdgeScan::of(&edges, centroid)
            } else {
                None
            },
            edges,
            ring_ends,
            index: OnceLock::new(),
            centroid,
            rho,
        }
    }

    /// The frame of edge `i` (taken modulo the number of edges).
    #[inline]
    pub(super) fn frame(&self, i: usize) -> &EdgeFrame {
        let n = self.edges.len();
        &self.edges[if i < n { i } else { i % n }]
    }

    /// See [`Polygon::project`](super::Polygon::project).
    pub(super) fn project(&self, p: Point2<f64>) -> BoundaryProjection {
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
                point: self.edges[0].start,
                distance: length(p - self.centroid),
            },
        }
    }

    /// [`Boundary::project`] for a point that must be within `limit` of the boundary:
    /// the projection, or `Err` with the distance when it is farther. Only a point near
    /// the limit pays for the square root.
    pub(super) fn project_within(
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

    /// parry's polyline of the boundary, built on first use. The index is built on
    /// centred coordinates in units of rho, where every coordinate is at most 1 in
    /// magnitude whatever the caller's scale.
    fn index(&self) -> Option<&Polyline> {
        self.index
            .get_or_init(|| {
                let n = self.edges.len();
                let indices = if self.ring_ends.is_empty() {
                    (0..n as u32).map(|i| [i, (i + 1) % n as u32]).collect()
                } else {
                    let mut indices = Vec::with_capacity(n);
                    let mut start = 0;
                    for &end in &self.ring_ends {
                        for i in start..end {
                            let next = if i + 1 == end { start } else { i + 1 };
                            indices.push([i as u32, next as u32]);
                        }
                        start = end;
                    }
                    indices
                };
                let unit: Vec<Point2<f64>> = self
                    .edges
                    .iter()
                    .map(|f| Point2::from((f.start - self.centroid) / self.rho))
                    .collect();
                std::panic::catch_unwind(move || Polyline::new(unit, Some(indices))).ok()
            })
            .as_ref()
    }

    /// The edge nearest `p` by a search of every edge (the lowest index on a tie), and
    /// its parameter: the fallback when parry's index could not be built.
    fn nearest_by_search(&self, p: Point2<f64>) -> (usize, f64) {
        let mut best = (0, 0.0, f64::INFINITY);
        for (edge, f) in self.edges.iter().enumerate() {
            let t = f.parameter(p - f.start);
            let distance = length(p - (f.start + f.delta * t));
            if distance < best.2 {
                best = (edge, t, distance);
            }
        }
        (best.0, best.1)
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
        } else if let Some(index) = self.index() {
            let local = Point2::from(offset / self.rho);
            let (_, (segment, location)) =
                index.project_local_point_and_get_location(&local, false);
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
        } else {
            self.nearest_by_search(p)
        };
        let f = self.frame(edge);
        Some((edge, t, f.start + f.delta * t))
    }

    /// See [`Polygon::cast_ray`](super::Polygon::cast_ray).
    pub(super) fn cast_ray(
        &self,
        origin: Point2<f64>,
        direction: Vector2<f64>,
        max_distance: f64,
    ) -> Option<f64> {
        use parry2d_f64::query::{Ray, RayCast};
        use parry2d_f64::shape::Segment;
        // The index lives in centred coordinates in units of rho.
        let local = Point2::from((origin - self.centroid) / self.rho);
        let ray = Ray::new(local, direction);
        let max_toi = max_distance / self.rho;
        let toi = match self.index() {
            Some(index) => index.cast_local_ray(&ray, max_toi, false),
            None => self
                .edges
                .iter()
                .filter_map(|f| {
                    let a = Point2::from((f.start - self.centroid) / self.rho);
                    Segment::new(a, a + f.delta / self.rho).cast_local_ray(&ray, max_toi, false)
                })
                .min_by(f64::total_cmp),
        };
        toi.map(|toi| toi * self.rho)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::Polygon;
    use super::*;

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
                assert!(polygon.boundary.scan.is_some(), "{n} edges are scanned");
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
}
