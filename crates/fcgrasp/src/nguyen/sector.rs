//! The sectors of directions of Nguyen's steps 1 and 2, and the band coordinates of a pair of edges (step 3).

use super::small::SmallPolygon;
use crate::geometry::points::signed_area;
use crate::geometry::Polygon;
use crate::record::{self, field, Field, Kind, Value};
use nalgebra::{Point2, Vector2};
use std::f64::consts::{PI, TAU};

/// Sines (and angular widths, in radians) below this count as zero: parallel normals
/// in step 1, an empty overlap in step 2.
pub const SECTOR_TOLERANCE: f64 = 1e-12;

/// A sector of directions: the angles `start ..= start + width`, `0 < width < pi`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sector {
    /// Angle of the first bounding ray, in `(-pi, pi]`.
    pub start: f64,
    /// Angular width in radians, in `(0, pi)`.
    pub width: f64,
}

fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI {
        a - TAU
    } else {
        a
    }
}

fn unit(angle: f64) -> Vector2<f64> {
    Vector2::new(angle.cos(), angle.sin())
}

impl Sector {
    /// The cone spanned by two unit vectors, `None` when they are (nearly) parallel.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::nguyen::Sector;
    /// use nalgebra::Vector2;
    /// let s = Sector::between(Vector2::new(0.0, 1.0), Vector2::new(1.0, 0.0)).unwrap();
    /// assert_eq!((s.start, s.width), (0.0, std::f64::consts::FRAC_PI_2));
    /// assert!(Sector::between(Vector2::new(0.0, 1.0), Vector2::new(0.0, -1.0)).is_none());
    /// ```
    pub fn between(a: Vector2<f64>, b: Vector2<f64>) -> Option<Sector> {
        let cross = a.perp(&b);
        if cross.abs() <= SECTOR_TOLERANCE {
            return None;
        }
        let width = cross.abs().atan2(a.dot(&b));
        let first = if cross > 0.0 { a } else { b };
        Some(Sector {
            start: first.y.atan2(first.x),
            width,
        })
    }

    /// Angle of the second bounding ray (`start + width`, not wrapped).
    pub fn end(&self) -> f64 {
        self.start + self.width
    }

    /// Unit vectors of the two bounding rays, counter-clockwise.
    pub fn directions(&self) -> [Vector2<f64>; 2] {
        [unit(self.start), unit(self.end())]
    }

    /// The opposite sector `-S`.
    pub fn negated(&self) -> Sector {
        Sector {
            start: wrap(self.start + PI),
            width: self.width,
        }
    }

    /// The common part of two sectors, `None` when it has no interior.
    pub fn intersect(&self, other: &Sector) -> Option<Sector> {
        // Both are shorter than pi, so they share at most one arc.
        let phi = (other.start - self.start).rem_euclid(TAU);
        let (lo, hi) = if phi < self.width {
            (phi, self.width.min(phi + other.width))
        } else if phi + other.width > TAU {
            (0.0, self.width.min(phi + other.width - TAU))
        } else {
            return None;
        };
        (hi - lo > SECTOR_TOLERANCE).then(|| Sector {
            start: wrap(self.start + lo),
            width: hi - lo,
        })
    }

    /// The sector shrunk symmetrically to `(1 - alpha)` of its width.
    pub(super) fn shrunk(&self, alpha: f64) -> Sector {
        Sector {
            start: self.start + 0.5 * alpha * self.width,
            width: (1.0 - alpha) * self.width,
        }
    }
}

/// The band coordinates of one pair of edges: `t_i(x) = ((x - a_i) . tau_i) / l_i`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Pair {
    start: [Point2<f64>; 2],
    tangent: [Vector2<f64>; 2],
    length: [f64; 2],
}

impl Pair {
    pub(super) fn new(polygon: &Polygon, e: [usize; 2]) -> Pair {
        Pair {
            start: e.map(|i| polygon.edge(i).0),
            tangent: e.map(|i| polygon.edge_direction(i)),
            length: e.map(|i| polygon.edge_length(i)),
        }
    }

    pub(super) fn t(&self, x: &Point2<f64>, i: usize) -> f64 {
        (x - self.start[i]).dot(&self.tangent[i]) / self.length[i]
    }

    /// The point with band coordinates `(t1, t2)`.
    pub(super) fn point(&self, t1: f64, t2: f64) -> Point2<f64> {
        // Solve y . tau_1 = t1 l1 and y . tau_2 = t2 l2 - (a1 - a2) . tau_2 for
        // y = x - a1 (relative to a1, to avoid cancellation far from the origin).
        let (u, v) = (self.tangent[0], self.tangent[1]);
        let r1 = t1 * self.length[0];
        let r2 = t2 * self.length[1] - (self.start[0] - self.start[1]).dot(&v);
        let det = u.perp(&v);
        self.start[0] + Vector2::new(r1 * v.y - u.y * r2, u.x * r2 - v.x * r1) / det
    }

    /// The parallelogram where every band coordinate lies in `[a/2, 1 - a/2]`, counter-clockwise.
    pub(super) fn parallelogram(&self, depth: f64) -> [Point2<f64>; 4] {
        let (lo, hi) = (0.5 * depth, 1.0 - 0.5 * depth);
        let mut p = [
            self.point(lo, lo),
            self.point(hi, lo),
            self.point(hi, hi),
            self.point(lo, hi),
        ];
        if signed_area(&p) < 0.0 {
            p.reverse();
        }
        p
    }

    /// Half-plane constraints `g(x) >= 0` of the shrunk parallelogram, shifted by `shift`
    /// (constraints on `x + shift`).
    pub(super) fn constraints(&self, depth: f64, shift: Vector2<f64>) -> [(Vector2<f64>, f64); 4] {
        // g(x) = c . x + d >= 0.
        let mut out = [(Vector2::zeros(), 0.0); 4];
        for i in 0..2 {
            let tau = self.tangent[i] / self.length[i];
            let base = -(self.start[i].coords - shift).dot(&tau);
            out[2 * i] = (tau, base - 0.5 * depth);
            out[2 * i + 1] = (-tau, -base + 1.0 - 0.5 * depth);
        }
        out
    }
}

/// The part of `region` inside the cone with bounding `directions` (as
/// [`Sector::directions`] gives them; `negate`: inside the opposite cone).
pub(super) fn in_cone(
    region: &SmallPolygon,
    directions: [Vector2<f64>; 2],
    negate: bool,
) -> SmallPolygon {
    let [to_lo, to_hi] = cone_sides(directions, negate);
    let k = region.clip(to_lo, 0.0);
    if k.as_slice().len() < 3 {
        return k;
    }
    k.clip(to_hi, 0.0)
}

/// The cone with bounding `directions` (`negate`: the opposite cone) as two linear
/// functions `c . x`, both at least 0 inside: `cross(lo, x)` and `cross(x, hi)`.
fn cone_sides(directions: [Vector2<f64>; 2], negate: bool) -> [Vector2<f64>; 2] {
    let [mut lo, mut hi] = directions;
    if negate {
        lo = -lo;
        hi = -hi;
    }
    [Vector2::new(-lo.y, lo.x), Vector2::new(hi.y, -hi.x)]
}

/// How deep `region` reaches into the cone with bounding `directions` (unit vectors,
/// as for [`in_cone`]): the largest, over the points of the convex `region`, of the
/// distance to the nearer bounding line, `min(cross(lo, x), cross(x, hi))`; negative
/// (minus the gap) when the region lies outside the cone.
///
/// The function is concave and linear on each side of the line where the two
/// distances are equal, so its maximum lies at a vertex or where an edge crosses that
/// line.
pub(super) fn depth_in_cone(
    region: &SmallPolygon,
    directions: [Vector2<f64>; 2],
    negate: bool,
) -> f64 {
    let [to_lo, to_hi] = cone_sides(directions, negate);
    let poly = region.as_slice();
    let n = poly.len();
    let mut deepest = f64::NEG_INFINITY;
    for i in 0..n {
        let (p, q) = (
            poly[i].coords,
            poly[if i + 1 < n { i + 1 } else { 0 }].coords,
        );
        let (lo_p, hi_p) = (to_lo.dot(&p), to_hi.dot(&p));
        deepest = deepest.max(lo_p.min(hi_p));
        let (lo_q, hi_q) = (to_lo.dot(&q), to_hi.dot(&q));
        let (h_p, h_q) = (lo_p - hi_p, lo_q - hi_q);
        if (h_p > 0.0) != (h_q > 0.0) && h_p != h_q {
            let s = h_p / (h_p - h_q);
            deepest = deepest.max(lo_p + (lo_q - lo_p) * s);
        }
    }
    deepest
}

/// The column beside a sector's angle interval that holds its bounding directions.
fn directions_column(name: &'static str) -> &'static str {
    match name {
        "sector12" => "sector12_directions",
        "sector34" => "sector34_directions",
        "sector" => "sector_directions",
        _ => "directions",
    }
}

/// A sector shows as two columns: its angle interval `[start, end]` in radians
/// (counter-clockwise), and `<name>_directions`, its two bounding unit vectors.
impl record::Column for Option<Sector> {
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.extend([
            Field {
                optional: true,
                ..field(name, Kind::Floats, doc, null_means)
            },
            Field {
                optional: true,
                ..field(
                    directions_column(name),
                    Kind::Points,
                    "The sector's two bounding unit vectors (2, 2).",
                    null_means,
                )
            },
        ]);
    }
    fn push(&self, out: &mut Vec<Value>) {
        match self {
            None => out.extend([Value::Missing, Value::Missing]),
            Some(s) => out.extend([
                Value::Floats(vec![s.start, s.end()]),
                Value::Points(s.directions().iter().map(|d| [d.x, d.y]).collect()),
            ]),
        }
    }
}
