//! The `Polygon` type: a validated simple polygon, its mass properties (area, centroid, rho) and perimeter coordinates.

use super::beside;
use super::points::{area_centroid, orient};
use super::project::{Boundary, BoundaryProjection, EdgeFrame, DIRECT_PROJECTION_LIMIT};
use super::validate;
use crate::error::{short, Error, Result};
use nalgebra::{Point2, Vector2};
use std::sync::OnceLock;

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
    /// The edges' frames and the projection index.
    pub(super) boundary: Boundary,
    inverse_perimeter: f64,
    /// For a polygon with holes, where each ring's vertices (and edges) end in
    /// `vertices`: the exterior first, then the holes in order. Empty without holes.
    ring_ends: Vec<usize>,
    /// Where [`Polygon::locate`] starts its count on a polygon of many edges, built on
    /// its first call there ([`slice_starts`]).
    slice_starts: OnceLock<Vec<u32>>,
}

/// [`Polygon::locate`] cuts `[0, 1)` into this many slices per edge.
const SLICES_PER_EDGE: usize = 2;

/// For each of the `SLICES_PER_EDGE n` equal slices of perimeter coordinates, how many
/// of the vertices' arc lengths `cumulative[1..=n]` lie below every arc that
/// [`Polygon::locate`] computes for a coordinate in the slice: those at most the
/// slice's start, lowered by `1e-12` of it (far beyond the rounding of `s *
/// slices` and `s * perimeter`, a few units in the last place).
fn slice_starts(cumulative: &[f64]) -> Vec<u32> {
    let n = cumulative.len() - 1;
    let slices = SLICES_PER_EDGE * n;
    let perimeter = cumulative[n];
    let mut count = 0;
    (0..slices)
        .map(|slice| {
            let below = slice as f64 / slices as f64 * perimeter * (1.0 - 1e-12);
            while count < n && cumulative[count + 1] <= below {
                count += 1;
            }
            count as u32
        })
        .collect()
}

/// The parameter along an edge whose arc starts at `start` and runs `length` of the
/// point at arc length `arc` (clamped to the edge), given `inverse_length = 1.0 /
/// length`: `(arc - start) * inverse_length` (a product, not the quotient: where many
/// points are placed on an edge, its inverse is computed once). The formula of
/// [`Polygon::locate`].
#[inline(always)]
pub(crate) fn parameter_on_arc(arc: f64, start: f64, inverse_length: f64) -> f64 {
    ((arc - start) * inverse_length).clamp(0.0, 1.0)
}

impl Polygon {
    /// Validates `vertices` and builds the polygon.
    ///
    /// A closing vertex equal to the first one is dropped. Collinear consecutive edges
    /// are allowed. A polygon of 1,000 vertices or more, built outside a rayon pool on
    /// a machine of several cores, sweeps its edges on the calling thread while a
    /// helper thread, if it starts in time, checks and builds the rest (the same
    /// polygon, the same first fault).
    ///
    /// # Errors
    /// [`Error::InvalidPolygon`] naming the vertex or edges at fault for: a
    /// non-finite coordinate or one beyond [`MAX_COORDINATE`](super::MAX_COORDINATE), an extent below
    /// [`MIN_SIZE`](super::MIN_SIZE), fewer than 3 vertices, a zero-length edge, a repeated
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
        let points = validate::vertex_points(vertices)?;
        let helper = if points.len() < beside::SWEEP_BESIDE_THE_BUILD {
            None
        } else {
            beside::build_helper()
        };
        let (points, crossed, built) = match helper {
            Some(helper) => beside::sweep_beside_the_build(points, helper),
            None => {
                let crossed = validate::crossings(&points);
                if crossed.is_err() {
                    // No build for vertices that fail the sweep: the frame alone
                    // says whether a fault of its own comes first.
                    validate::first_fault(crossed, validate::frame(&points).map(|_| ()))?;
                }
                let built = Polygon::frame_and_build(&points);
                (points, Ok(()), built)
            }
        };
        let mut polygon = validate::first_fault(crossed, built)?;
        polygon.vertices = points;
        Ok(polygon)
    }

    /// The half of the checks that is not the sweep ([`validate::frame`]), then
    /// everything of the polygon but its vertices ([`Polygon::without_vertices`]).
    pub(super) fn frame_and_build(points: &[Point2<f64>]) -> validate::Staged<Polygon> {
        let frame = validate::frame(points)?;
        validate::at(
            validate::Stage::Built,
            Polygon::without_vertices(points, &frame),
        )
    }

    /// Everything of the polygon of `pts` but the vertices themselves (left empty,
    /// for [`Polygon::new`] to move in): its mass properties, edge frames and
    /// perimeter coordinates, from points that passed [`validate::frame`] (without a
    /// panic whether or not they pass [`validate::crossings`]; on points that fail it,
    /// the result, or the error, is dropped for the crossing fault).
    fn without_vertices(pts: &[Point2<f64>], frame: &validate::Frame) -> Result<Polygon> {
        let validate::Frame {
            lower: lo,
            diagonal,
            twice_area,
        } = *frame;
        let n = pts.len();
        let ccw = twice_area > 0.0;
        let signed_area = 0.5 * twice_area;
        // A power of two near the size: scaling by it is exact.
        let unit = 2f64.powi(diagonal.log2().round() as i32);
        let (_, centroid) = area_centroid(pts, lo, unit);
        let rho = checked_rho(pts, centroid)?;
        let wrap = |i: usize| if i >= n { i - n } else { i };
        let convex = (0..n).all(|i| {
            let o = orient(&pts[i], &pts[wrap(i + 1)], &pts[wrap(i + 2)]);
            if ccw {
                o >= 0.0
            } else {
                o <= 0.0
            }
        });
        let boundary = Boundary::new(pts, ccw, centroid, rho);
        let cumulative = boundary.cumulative_lengths();
        let inverse_perimeter = 1.0 / cumulative[n];
        Ok(Polygon {
            vertices: Vec::new(),
            cumulative,
            signed_area,
            centroid,
            rho,
            convex,
            boundary,
            inverse_perimeter,
            ring_ends: Vec::new(),
            slice_starts: OnceLock::new(),
        })
    }

    /// A polygon of several validated rings laid end to end in `pts` (see
    /// `rings.rs`): ring `r` ends at `ring_ends[r]` and runs counter-clockwise around
    /// the material when `ccw[r]` (for a hole: when it runs clockwise).
    pub(super) fn from_rings(
        pts: Vec<Point2<f64>>,
        ring_ends: Vec<usize>,
        ccw: &[bool],
        area: f64,
        centroid: Point2<f64>,
        rho: f64,
    ) -> Polygon {
        let n = pts.len();
        let boundary = Boundary::of_rings(&pts, &ring_ends, ccw, centroid, rho);
        let cumulative = boundary.cumulative_lengths();
        let inverse_perimeter = 1.0 / cumulative[n];
        Polygon {
            vertices: pts,
            cumulative,
            signed_area: if ccw[0] { area } else { -area },
            centroid,
            rho,
            convex: false,
            boundary,
            inverse_perimeter,
            ring_ends,
            slice_starts: OnceLock::new(),
        }
    }

    /// The number of holes.
    pub fn n_holes(&self) -> usize {
        self.ring_ends.len().saturating_sub(1)
    }
    /// The exterior ring's vertices (every vertex, without holes).
    pub fn exterior(&self) -> &[Point2<f64>] {
        match self.ring_ends.first() {
            Some(&end) => &self.vertices[..end],
            None => &self.vertices,
        }
    }
    /// The vertices of hole `k` (`k < n_holes()`), in the caller's order.
    ///
    /// # Panics
    /// When `k >= n_holes()`.
    pub fn hole(&self, k: usize) -> &[Point2<f64>] {
        &self.vertices[self.ring_ends[k]..self.ring_ends[k + 1]]
    }
    /// The ring holding edge (and vertex) `i`: 0 for the exterior, `k + 1` for hole `k`.
    pub fn ring_of(&self, i: usize) -> usize {
        if self.ring_ends.is_empty() {
            0
        } else {
            self.ring_ends.partition_point(|&end| end <= i)
        }
    }
    /// The edges (and vertices) of ring `r`: 0 the exterior, `k + 1` hole `k`.
    pub fn ring_edges(&self, r: usize) -> std::ops::Range<usize> {
        if self.ring_ends.is_empty() {
            0..self.vertices.len()
        } else {
            let start = if r == 0 { 0 } else { self.ring_ends[r - 1] };
            start..self.ring_ends[r]
        }
    }
    /// The arc length along the boundary at which ring `r` starts (the perimeter
    /// coordinate times the perimeter) and the ring's length.
    pub fn ring_arc(&self, r: usize) -> (f64, f64) {
        let edges = self.ring_edges(r);
        let start = self.cumulative[edges.start];
        (start, self.cumulative[edges.end] - start)
    }
    /// The shorter arc length along the boundary between the points at perimeter
    /// coordinates `s_a` on edge `edge_a` and `s_b` on edge `edge_b`: the way round
    /// their ring, or infinite when they lie on different rings.
    pub fn arc_between_points(&self, edge_a: usize, s_a: f64, edge_b: usize, s_b: f64) -> f64 {
        let ring = self.ring_of(edge_a);
        if ring != self.ring_of(edge_b) {
            return f64::INFINITY;
        }
        let length = self.ring_arc(ring).1;
        let d = ((s_a - s_b) * self.perimeter()).abs().rem_euclid(length);
        d.min(length - d)
    }
    /// The vertex at the end of edge `i` (`i + 1`, or the first vertex of its ring).
    #[inline]
    pub fn next_vertex(&self, i: usize) -> usize {
        let n = self.vertices.len();
        if self.ring_ends.is_empty() {
            (i + 1) % n
        } else {
            let ring = self.ring_edges(self.ring_of(i % n));
            if i % n + 1 == ring.end {
                ring.start
            } else {
                i % n + 1
            }
        }
    }
    /// The edge that ends at vertex `v` (`v - 1`, or the last edge of its ring).
    #[inline]
    pub fn previous_edge(&self, v: usize) -> usize {
        let n = self.vertices.len();
        if self.ring_ends.is_empty() {
            (v % n + n - 1) % n
        } else {
            let ring = self.ring_edges(self.ring_of(v % n));
            if v % n == ring.start {
                ring.end - 1
            } else {
                v % n - 1
            }
        }
    }

    /// The vertices, without a closing duplicate: with holes, the exterior's and then
    /// each hole's (so that edge `i` starts at vertex `i`).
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
    /// Whether the (exterior's) vertices run counter-clockwise.
    pub fn is_ccw(&self) -> bool {
        self.signed_area > 0.0
    }
    /// Whether every interior angle is at most 180 degrees (never with holes).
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
    #[inline]
    fn frame(&self, i: usize) -> &EdgeFrame {
        self.boundary.frame(i)
    }
    /// Endpoints of edge `i` (taken modulo the number of edges).
    pub fn edge(&self, i: usize) -> (Point2<f64>, Point2<f64>) {
        let f = self.frame(i);
        (f.start, f.start + f.delta)
    }
    /// Length of edge `i`.
    pub fn edge_length(&self, i: usize) -> f64 {
        let n = self.n_edges();
        let i = if i < n { i } else { i % n };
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
        let (start, delta) = self.edge_start_and_delta(i);
        start + delta * t
    }
    /// The first vertex of edge `i` and the step `v[i+1] - v[i]` to its second, as
    /// [`Polygon::point_on_edge`] uses them.
    #[inline]
    pub(crate) fn edge_start_and_delta(&self, i: usize) -> (Point2<f64>, Vector2<f64>) {
        let f = self.frame(i);
        (f.start, f.delta)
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
        let (start, length) = self.edge_arc(i);
        self.coordinate_on_arc(start, length, t)
    }
    /// Where edge `i` (`< n`) starts along the boundary, as an arc length from vertex
    /// 0, and its length: the terms of [`Polygon::perimeter_coordinate`].
    #[inline]
    pub(crate) fn edge_arc(&self, i: usize) -> (f64, f64) {
        let start = self.cumulative[i];
        (start, self.cumulative[i + 1] - start)
    }
    /// The perimeter coordinate at parameter `t` of an edge whose arc ([`Polygon::edge_arc`])
    /// starts at `start` and runs `length`: the formula of [`Polygon::perimeter_coordinate`].
    #[inline(always)]
    pub(crate) fn coordinate_on_arc(&self, start: f64, length: f64, t: f64) -> f64 {
        let s = (start + t * length) * self.inverse_perimeter;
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
    #[inline(always)]
    pub fn locate(&self, s: f64) -> (usize, f64) {
        let (edge, arc) = self.edge_at(s);
        let (start, _) = self.edge_arc(edge);
        (
            edge,
            parameter_on_arc(arc, start, self.inverse_arc_length(edge)),
        )
    }
    /// `1 / length` of edge `i`'s arc ([`Polygon::edge_arc`]): what
    /// [`parameter_on_arc`] multiplies by, here and wherever it is kept per edge.
    #[inline(always)]
    pub(crate) fn inverse_arc_length(&self, i: usize) -> f64 {
        1.0 / self.edge_arc(i).1
    }
    /// The edge of perimeter coordinate `s` (wrapped into `[0, 1)`) and the arc
    /// length `s` stands for: the first half of [`Polygon::locate`], whose parameter
    /// is [`parameter_on_arc`] of that arc on the edge's [`Polygon::edge_arc`] (with
    /// [`Polygon::inverse_arc_length`]).
    #[inline(always)]
    pub(crate) fn edge_at(&self, s: f64) -> (usize, f64) {
        let n = self.n_edges();
        let s = if (0.0..1.0).contains(&s) {
            s
        } else {
            s.rem_euclid(1.0)
        };
        let arc = s * self.perimeter();
        // First vertex whose arc length exceeds `arc`, minus one. The arc lengths are
        // sorted, so that is the number not exceeding `arc`: counted without branches
        // for a few edges, else from a table (`count_by_slices`, where a binary
        // search's branches are unpredictable). A NaN `s` counts none.
        let upper = if n <= 2 * DIRECT_PROJECTION_LIMIT {
            self.cumulative[1..=n]
                .iter()
                .map(|&c| usize::from(c <= arc))
                .sum()
        } else {
            self.count_by_slices(s, arc)
        };
        (upper.min(n - 1), arc)
    }
    /// The number of vertex arc lengths `cumulative[1..=n]` not exceeding `arc`
    /// (`s * perimeter` for the coordinate `s` in `[0, 1]`), counted from the number
    /// below the start of `s`'s slice ([`slice_starts`]): usually within two steps,
    /// taken without branches, then one at a time.
    #[inline(never)]
    fn count_by_slices(&self, s: f64, arc: f64) -> usize {
        let n = self.n_edges();
        let cumulative = &self.cumulative;
        let starts = self.slice_starts.get_or_init(|| slice_starts(cumulative));
        let slice = ((s * starts.len() as f64) as usize).min(starts.len() - 1);
        let mut upper = starts[slice] as usize;
        // Past `n` only when `arc` is the perimeter: the edge is `n - 1` either way.
        upper += usize::from(cumulative[(upper + 1).min(n)] <= arc);
        upper += usize::from(cumulative[(upper + 1).min(n)] <= arc);
        while upper < n && cumulative[upper + 1] <= arc {
            upper += 1;
        }
        upper
    }
    /// The boundary point at perimeter coordinate `s` (wrapped into `[0, 1)`).
    ///
    /// # Example
    /// ```
    /// use nalgebra::Point2;
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(square.point_at(0.375), Point2::new(1.0, 0.5));
    /// assert_eq!(square.point_at(1.125), Point2::new(0.5, 0.0));
    /// ```
    pub fn point_at(&self, s: f64) -> Point2<f64> {
        let (edge, t) = self.locate(s);
        self.point_on_edge(edge, t)
    }

    /// Projects `p` onto the boundary (parry's polyline projection; a direct scan for
    /// polygons of at most [`DIRECT_PROJECTION_LIMIT`](super::DIRECT_PROJECTION_LIMIT) edges). A point more than
    /// `1e100 rho` away (or not finite) gets its distance to the centroid and vertex 0.
    ///
    /// # Example
    /// ```
    /// let square = fcgrasp::Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let proj = square.project(nalgebra::Point2::new(0.25, -0.5));
    /// assert_eq!((proj.edge, proj.t, proj.distance), (0, 0.25, 0.5));
    /// ```
    #[inline]
    pub fn project(&self, p: Point2<f64>) -> BoundaryProjection {
        self.boundary.project(p)
    }

    /// [`Polygon::project`] for a point that must be within `limit` of the boundary:
    /// the projection, or `Err` with the distance when it is farther. Only a point near
    /// the limit pays for the square root.
    #[inline]
    pub(crate) fn project_within(
        &self,
        p: Point2<f64>,
        limit: f64,
    ) -> std::result::Result<(usize, f64, Point2<f64>), f64> {
        self.boundary.project_within(p, limit)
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
        self.boundary.cast_ray(origin, direction, max_distance)
    }
}

crate::record! {
    /// What a result carries of its polygon, so that it can be drawn and read on its
    /// own: the vertices, the centroid and `rho`.
    #[derive(Debug, Clone, PartialEq)]
    pub struct PolygonFrame {
        /// The polygon's vertices (n, 2), in the caller's order (the exterior's, for a polygon with holes).
        pub vertices: Vec<[f64; 2]>,
        /// The polygon's area centroid c (the torque origin of the wrenches).
        pub centroid: [f64; 2],
        /// rho = the largest distance from c to a vertex (the torque scale of the wrenches).
        pub rho: f64,
        /// The polygon's holes, each ring (m, 2) in the caller's order; none for a polygon without holes.
        pub holes: Vec<Vec<[f64; 2]>>,
    }
}

impl PolygonFrame {
    /// The frame of `polygon`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Polygon, PolygonFrame};
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
    /// let frame = PolygonFrame::of(&square);
    /// assert_eq!((frame.centroid, frame.rho), ([1.0, 1.0], 2f64.sqrt()));
    /// ```
    pub fn of(polygon: &Polygon) -> PolygonFrame {
        let c = polygon.centroid();
        PolygonFrame {
            vertices: polygon.exterior().iter().map(|p| [p.x, p.y]).collect(),
            centroid: [c.x, c.y],
            rho: polygon.rho(),
            holes: (0..polygon.n_holes())
                .map(|k| polygon.hole(k).iter().map(|p| [p.x, p.y]).collect())
                .collect(),
        }
    }
}

/// `rho`, the largest distance from `centroid` to the `vertices`, or the error that
/// names a centroid or size that is not representable.
pub(super) fn checked_rho(vertices: &[Point2<f64>], centroid: Point2<f64>) -> Result<f64> {
    let rho = vertices
        .iter()
        .map(|p| (p - centroid).norm())
        .fold(0.0, f64::max);
    if !(rho.is_finite() && rho > 0.0 && centroid.x.is_finite() && centroid.y.is_finite()) {
        return Err(Error::InvalidPolygon(format!(
            "the polygon's centroid or size is not representable (centroid ({}, {}), rho {}); rescale the coordinates",
            short(centroid.x),
            short(centroid.y),
            short(rho)
        )));
    }
    Ok(rho)
}

#[cfg(test)]
mod tests;
