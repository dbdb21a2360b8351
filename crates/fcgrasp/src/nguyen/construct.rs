//! Nguyen's construction on one pairing of four edges: the deepest choice of `P12`, `P34` and the resulting grasp.

use super::sector::{in_cone, Pair, Sector};
use super::small::SmallPolygon;
use crate::closure;
use crate::error::short;
use crate::geometry::points::{area_centroid, clip_half_plane, signed_area};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::grasp::wrench::primitive_wrenches;
use crate::record::{self, field, Field, Kind, Value};
use nalgebra::{Matrix3, Point2, Vector2};

/// Intersections in step 4 smaller than this fraction of `rho^2` count as empty.
pub const AREA_TOLERANCE: f64 = 1e-14;
/// Bisection steps on the depth.
const DEPTH_STEPS: usize = 40;

/// Area centroid of a convex polygon (vertex mean when degenerate).
fn centroid(p: &[Point2<f64>]) -> Point2<f64> {
    let (a2, c) = area_centroid(p, p[0], 1.0);
    if a2.abs() > 0.0 {
        c
    } else {
        let sum = p.iter().fold(Vector2::zeros(), |s, q| s + q.coords);
        Point2::from(sum / p.len() as f64)
    }
}

crate::record! {
    /// The result of the construction on one pairing of four edges.
    #[derive(Debug, Clone, PartialEq)]
    pub struct NguyenGrasp {
        /// The step that failed (1 to 6) and why; `None` when the construction succeeded.
        pub failure: Option<(u8, String)>,
        /// The edges in construction order e1, e2, e3, e4: e1, e2 paired against e3, e4.
        pub edges: [usize; 4],
        /// The pairing ((e1, e2), (e3, e4)).
        pub pairing: [[usize; 2]; 2],
        /// The inward normals of e1 .. e4 (4, 2).
        pub normals: [Vector2<f64>; 4],
        /// Sector C12 (step 1), when the normals of e1, e2 are not parallel.
        pub sector12: Option<Sector>,
        /// Sector C34 (step 1), when the normals of e3, e4 are not parallel.
        pub sector34: Option<Sector>,
        /// The counter-overlap C = C12 ∩ -C34 (step 2).
        pub sector: Option<Sector>,
        /// Parallelogram Π12 (step 3), counter-clockwise (4, 2).
        pub parallelogram12: Option<[Point2<f64>; 4]>,
        /// Parallelogram Π34 (step 3), counter-clockwise (4, 2).
        pub parallelogram34: Option<[Point2<f64>; 4]>,
        /// The chosen P12 (step 4).
        pub p12: Option<Point2<f64>>,
        /// The chosen P34 (step 4).
        pub p34: Option<Point2<f64>>,
        /// The depth of the choice, 1 at the ideal and 0 where the construction breaks down (NaN when step 4 was not reached); higher is better.
        pub depth: f64,
        /// The contacts on e1 .. e4 (step 5).
        pub contacts: Option<Vec<Contact>>,
        /// Normal force magnitudes (4,), positive and summing to 1, that balance, when found.
        pub magnitudes: Option<[f64; 4]>,
        /// The exact frictionless test's verdict on the contacts (step 6).
        pub force_closure: bool,
        /// Ferrari–Canny epsilon of the contacts at mu = 0 (0 when not force closure); higher is better.
        pub epsilon: f64,
    }
}

/// A construction's failure shows as three columns: `ok`, `failed_step` and `reason`.
impl record::Column for Option<(u8, String)> {
    fn describe(_name: &'static str, _doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.extend([
            field(
                "ok",
                Kind::Bool,
                "Whether the construction succeeded: a verified force-closure grasp.",
                null_means,
            ),
            Field {
                optional: true,
                ..field(
                    "failed_step",
                    Kind::Count,
                    "The step that failed, 1 to 6 (None on success).",
                    null_means,
                )
            },
            Field {
                optional: true,
                ..field(
                    "reason",
                    Kind::Text,
                    "Why, naming the step and the edges (None on success).",
                    null_means,
                )
            },
        ]);
    }
    fn push(&self, out: &mut Vec<Value>) {
        match self {
            None => out.extend([Value::Bool(true), Value::Missing, Value::Missing]),
            Some((step, reason)) => out.extend([
                Value::Bool(false),
                Value::Count(usize::from(*step)),
                Value::Text(reason.clone()),
            ]),
        }
    }
}

impl NguyenGrasp {
    /// Whether the construction succeeded (a verified force-closure grasp).
    pub fn ok(&self) -> bool {
        self.failure.is_none()
    }

    fn empty(polygon: &Polygon, edges: [usize; 4]) -> NguyenGrasp {
        NguyenGrasp {
            edges,
            pairing: [[edges[0], edges[1]], [edges[2], edges[3]]],
            normals: edges.map(|e| polygon.inward_normal(e)),
            sector12: None,
            sector34: None,
            sector: None,
            parallelogram12: None,
            parallelogram34: None,
            p12: None,
            p34: None,
            depth: f64::NAN,
            contacts: None,
            magnitudes: None,
            force_closure: false,
            epsilon: 0.0,
            failure: None,
        }
    }

    fn fail(mut self, step: u8, reason: String) -> NguyenGrasp {
        self.failure = Some((step, format!("step {step}: {reason}")));
        self
    }
}

/// Runs the six steps on `e1, e2` paired against `e3, e4` (the order of `edges`).
///
/// The edges must be valid and distinct (see [`check_edges`](super::check_edges)); failures of the
/// construction itself are reported in [`NguyenGrasp::failure`], not as errors.
///
/// # Example
/// ```
/// use fcgrasp::{nguyen::construct, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // Bottom and right against top and left.
/// let g = construct(&square, [0, 1, 2, 3]);
/// assert!(g.ok() && g.force_closure);
/// // Bottom and top are parallel: sector C12 is null.
/// let g = construct(&square, [0, 2, 1, 3]);
/// assert_eq!(g.failure.unwrap().0, 1);
/// ```
pub fn construct(polygon: &Polygon, edges: [usize; 4]) -> NguyenGrasp {
    let mut g = NguyenGrasp::empty(polygon, edges);
    let n = edges.map(|e| polygon.inward_normal(e));
    // Step 1.
    g.sector12 = Sector::between(n[0], n[1]);
    g.sector34 = Sector::between(n[2], n[3]);
    let (Some(c12), Some(c34)) = (g.sector12, g.sector34) else {
        let (a, b) = if g.sector12.is_none() {
            (edges[0], edges[1])
        } else {
            (edges[2], edges[3])
        };
        let which = if g.sector12.is_none() { "C12" } else { "C34" };
        return g.fail(
            1,
            format!("sector {which} is null: the normals of edges {a} and {b} are parallel, so their lines of action never meet in one point"),
        );
    };
    // Step 2.
    g.sector = c12.intersect(&c34.negated());
    let Some(c) = g.sector else {
        return g.fail(
            2,
            "sectors C12 and C34 do not counter-overlap (C12 ∩ -C34 is empty)".to_string(),
        );
    };
    // Step 3.
    let pair12 = Pair::new(polygon, [edges[0], edges[1]]);
    let pair34 = Pair::new(polygon, [edges[2], edges[3]]);
    g.parallelogram12 = Some(pair12.parallelogram(0.0));
    g.parallelogram34 = Some(pair34.parallelogram(0.0));
    // Step 4.
    let rho2 = polygon.rho() * polygon.rho();
    // The candidates for `Δ = P34 - P12` at a depth: `(Π34(a) - Π12(a)) ∩ ±C(a)`,
    // with the norm of their farthest vertex and that vertex (the last of the
    // farthest). When `C` alone reaches farther than `enough`, `-C` is not tried:
    // whichever of the two is chosen then reaches farther than `enough`.
    let candidates = |depth: f64, enough: f64| -> Option<(f64, Vector2<f64>)> {
        let a = pair12.parallelogram(depth);
        let b = pair34.parallelogram(depth);
        let diff = SmallPolygon::difference_hull(&a, &b);
        let directions = c.shrunk(depth).directions();
        // `C` first; `-C` only when it reaches clearly farther (ties go to `C`).
        let mut best: Option<(f64, Vector2<f64>)> = None;
        for negate in [false, true] {
            let k = in_cone(&diff, directions, negate);
            let k = k.as_slice();
            if signed_area(k) <= AREA_TOLERANCE * rho2 {
                continue;
            }
            let far = k.iter().map(|v| v.coords.norm()).fold(0.0, f64::max);
            if best.as_ref().is_none_or(|(b, _)| far > b * (1.0 + 1e-9)) {
                let farthest = k
                    .iter()
                    .max_by(|x, y| x.coords.norm().total_cmp(&y.coords.norm()))
                    .map_or(Vector2::zeros(), |v| v.coords);
                best = Some((far, farthest));
            }
            if best.as_ref().is_some_and(|(b, _)| *b > enough) {
                break;
            }
        }
        best
    };
    let Some((reach, _)) = candidates(0.0, f64::INFINITY) else {
        return g.fail(
            4,
            "no line with its direction in C = C12 ∩ -C34 joins a point of Π12 to a point of Π34"
                .to_string(),
        );
    };
    let feasible =
        |depth: f64, enough: f64| candidates(depth, enough).filter(|(far, _)| *far > depth * reach);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..DEPTH_STEPS {
        let mid = 0.5 * (lo + hi);
        // Only whether it is feasible: `C` alone may settle it.
        if feasible(mid, mid * reach).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // The farthest candidate at the final depth, then a slightly smaller depth so that
    // it lies strictly inside every constraint.
    let delta = feasible(lo, f64::INFINITY).map_or(Vector2::zeros(), |(_, farthest)| farthest);
    let slack = lo * (1.0 - 1e-6);
    let mut s = pair12.parallelogram(slack).to_vec();
    for (cv, d) in pair34.constraints(slack, delta) {
        if s.len() < 3 {
            break;
        }
        s = clip_half_plane(&s, cv, d);
    }
    if s.is_empty() || delta == Vector2::zeros() {
        return g.fail(
            4,
            "the choice of P12 and P34 is numerically marginal (no point pair found)".to_string(),
        );
    }
    let p12 = centroid(&s);
    let p34 = p12 + delta;
    g.p12 = Some(p12);
    g.p34 = Some(p34);
    g.depth = slack;
    // Step 5.
    let t = [
        pair12.t(&p12, 0),
        pair12.t(&p12, 1),
        pair34.t(&p34, 0),
        pair34.t(&p34, 1),
    ];
    let mut contacts = Vec::with_capacity(4);
    for (e, ti) in edges.iter().zip(t) {
        match Contact::on_edge(polygon, *e, ti) {
            Ok(contact) => contacts.push(contact),
            Err(err) => {
                return g.fail(
                    5,
                    format!(
                        "the back-projected contact on edge {e} (t = {}) is unusable: {err}",
                        short(ti)
                    ),
                );
            }
        }
    }
    // Step 6.
    let w = primitive_wrenches(polygon, &contacts, 0.0);
    g.force_closure = closure::is_force_closure(&w);
    g.epsilon = if g.force_closure {
        closure::epsilon(&w)
    } else {
        0.0
    };
    // Null vector of the 3 x 4 wrench matrix from its signed 3 x 3 minors.
    let minor = |skip: usize| {
        let cols: Vec<_> = (0..4).filter(|&j| j != skip).map(|j| w[j]).collect();
        Matrix3::from_columns(&cols).determinant()
    };
    let x = [minor(0), -minor(1), minor(2), -minor(3)];
    let total: f64 = x.iter().sum();
    if total != 0.0 && x.iter().all(|v| v / total > 0.0) {
        g.magnitudes = Some(x.map(|v| v / total));
    }
    g.contacts = Some(contacts);
    if !g.force_closure {
        return g.fail(6, "the exact frictionless test does not confirm force closure (a numerically marginal construction)".to_string());
    }
    g
}
