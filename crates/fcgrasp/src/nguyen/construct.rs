//! Nguyen's construction on one pairing of four edges: the deepest choice of `P12`, `P34` and the resulting grasp.

use super::sector::{depth_in_cone, in_cone, Pair, Sector};
use super::small::SmallPolygon;
use crate::closure;
use crate::error::short;
use crate::geometry::points::{area_centroid, clip_half_plane};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::grasp::wrench::primitive_wrenches;
use crate::record::{self, field, Field, Kind, Value};
use nalgebra::{Matrix3, Point2, Vector2};

/// Intersections in step 4 reaching less than this fraction of `rho` into the cone
/// (thinner slivers) count as empty.
pub const WIDTH_TOLERANCE: f64 = 1e-12;
/// The depth search stops when the deepest feasible depth is known to within this (2^-40).
const DEPTH_TOLERANCE: f64 = 1.0 / (1u64 << 40) as f64;

/// The largest depth in `[0, 1]` found feasible, within [`DEPTH_TOLERANCE`] of the
/// boundary between the feasible depths (`margin(depth) > 0`) and the rest, given
/// `margin(0) = at_zero > 0` and `margin(1) = at_one <= 0`, feasibility being
/// monotone.
///
/// The ITP method (interpolate, truncate, project; Oliveira and Takahashi, 2020): each
/// step tries the false-position point of the bracket, nudged towards its middle and
/// kept within a radius of it that shrinks as bisection's would, so it never takes
/// more than four steps beyond bisection's 40, and where the margin is smooth near the
/// boundary it takes a handful. Only the margin's sign decides which end of the
/// bracket moves, so a margin that jumps costs steps, never the answer.
fn deepest_feasible(at_zero: f64, at_one: f64, mut margin: impl FnMut(f64) -> f64) -> f64 {
    // k1 = 0.2 / (b - a), k2 = 2 and n0 = 4 over the bracket [0, 1]: four steps of
    // slack over bisection let the early, poorly interpolated steps go unpunished.
    const K1: f64 = 0.2;
    const MOST_STEPS: i32 = 44;
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let (mut at_lo, mut at_hi) = (at_zero, at_one);
    if !(at_lo > 0.0 && at_hi <= 0.0) {
        // No bracket (not reached by the construction): nothing is known feasible.
        return 0.0;
    }
    for step in 0..MOST_STEPS {
        let width = hi - lo;
        if width <= DEPTH_TOLERANCE {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let radius = (0.5 * DEPTH_TOLERANCE * 2f64.powi(MOST_STEPS - step) - 0.5 * width).max(0.0);
        // At least a quarter of the tolerance: below it the margin no longer
        // resolves the depth, and a step that small would land on the same point.
        let nudge = (K1 * width * width).max(0.25 * DEPTH_TOLERANCE);
        let false_position = (at_hi * lo - at_lo * hi) / (at_hi - at_lo);
        let towards_mid = if mid >= false_position { 1.0 } else { -1.0 };
        let truncated = if nudge <= (mid - false_position).abs() {
            false_position + towards_mid * nudge
        } else {
            mid
        };
        let depth = if (truncated - mid).abs() <= radius {
            truncated
        } else {
            mid - towards_mid * radius
        };
        let value = margin(depth);
        if value > 0.0 {
            (lo, at_lo) = (depth, value);
        } else {
            (hi, at_hi) = (depth, value);
        }
    }
    lo
}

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
    let thin = WIDTH_TOLERANCE * polygon.rho();
    // At depth `a` both parallelograms shrink by `1 - a` about their centres (every band
    // coordinate in `[a/2, 1 - a/2]`), so the hull of `Π34(a) - Π12(a)` is the hull at
    // depth 0 shrunk by `1 - a` about the difference of the centres.
    let hull =
        SmallPolygon::difference_hull(&pair12.parallelogram(0.0), &pair34.parallelogram(0.0));
    let centre = pair34.point(0.5, 0.5) - pair12.point(0.5, 0.5);
    // The candidates for `Δ = P34 - P12` at a depth, `(Π34(a) - Π12(a)) ∩ ±C(a)`, the
    // senses `C` and `-C` in turn: how deep the difference reaches into the cone, the
    // norm of the farthest vertex of the intersection and that vertex (the last of the
    // farthest; the origin when the intersection is empty).
    let candidates = |depth: f64| -> [(f64, f64, Vector2<f64>); 2] {
        let diff = hull.scaled(centre, 1.0 - depth);
        let directions = c.shrunk(depth).directions();
        [false, true].map(|negate| {
            let width = depth_in_cone(&diff, directions, negate);
            if width <= 0.0 {
                return (width, 0.0, Vector2::zeros());
            }
            let k = in_cone(&diff, directions, negate);
            let k = k.as_slice();
            let farthest = k
                .iter()
                .max_by(|x, y| x.coords.norm().total_cmp(&y.coords.norm()))
                .map_or(Vector2::zeros(), |v| v.coords);
            (width, farthest.norm(), farthest)
        })
    };
    // The chosen candidate among those thicker than `thin` that reach farther than
    // `least`: `C` unless `-C` reaches clearly farther (ties go to `C`); its reach and
    // farthest vertex.
    let chosen = |depth: f64, least: f64| -> Option<(f64, Vector2<f64>)> {
        let mut best: Option<(f64, Vector2<f64>)> = None;
        for (width, far, farthest) in candidates(depth) {
            if width > thin
                && far > least
                && best.as_ref().is_none_or(|(b, _)| far > b * (1.0 + 1e-9))
            {
                best = Some((far, farthest));
            }
        }
        best
    };
    let Some((reach, _)) = chosen(0.0, 0.0) else {
        return g.fail(
            4,
            "no line with its direction in C = C12 ∩ -C34 joins a point of Π12 to a point of Π34"
                .to_string(),
        );
    };
    // A depth is feasible when a candidate thicker than `thin` reaches farther than
    // `depth * reach`. The margin is positive exactly then, and continuous where
    // feasibility changes (a sliver vanishing or the reach falling short), so that the
    // search can interpolate it.
    let margin = |depth: f64| {
        candidates(depth)
            .map(|(width, far, _)| {
                let thickness = width - thin;
                if width > 0.0 {
                    thickness.min(far - depth * reach)
                } else {
                    thickness
                }
            })
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let lo = deepest_feasible(margin(0.0), margin(1.0), margin);
    // The farthest candidate at the final depth, then a slightly smaller depth so that
    // it lies strictly inside every constraint.
    let delta = chosen(lo, lo * reach).map_or(Vector2::zeros(), |(_, farthest)| farthest);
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::regular;

    type Margin = Box<dyn Fn(f64) -> f64>;

    /// Runs the search on `margin`, counting its calls.
    fn search(margin: impl Fn(f64) -> f64) -> (f64, usize) {
        let mut calls = 0;
        let lo = deepest_feasible(margin(0.0), margin(1.0), |d| {
            calls += 1;
            margin(d)
        });
        (lo, calls)
    }

    #[test]
    fn the_depth_search_brackets_the_boundary_within_the_tolerance() {
        for root in [1e-6, 0.013, 0.3, 0.5, 0.77, 0.999_999] {
            // Smooth (linear, curved), and jumping at the boundary.
            let cases: [(&str, Margin); 3] = [
                ("linear", Box::new(move |d| root - d)),
                (
                    "curved",
                    Box::new(move |d: f64| (root - d) * (1.0 + 5.0 * d * d) + (root - d).powi(3)),
                ),
                ("jump", Box::new(move |d| if d < root { 0.4 } else { -2.0 })),
            ];
            for (name, margin) in cases {
                let (lo, calls) = search(&margin);
                assert!(margin(lo) > 0.0, "{name} {root}: {lo} must be feasible");
                assert!(
                    root - lo <= DEPTH_TOLERANCE,
                    "{name} {root}: {lo} is short of {root}"
                );
                assert!(calls <= 44, "{name} {root}: {calls} steps");
                if name != "jump" {
                    // Interpolation: far fewer steps than bisection's 40.
                    assert!(calls <= 12, "{name} {root}: {calls} steps");
                }
            }
        }
    }

    #[test]
    fn the_depth_in_a_cone_is_the_largest_distance_to_the_nearer_ray_line() {
        let mut lcg = crate::test_support::Lcg::new(11);
        for _ in 0..300 {
            let pts: Vec<Point2<f64>> = (0..4)
                .map(|_| Point2::new(2.0 * lcg.signed(), 2.0 * lcg.signed()))
                .collect();
            let hull = crate::geometry::points::convex_hull(pts);
            if hull.len() < 3 {
                continue;
            }
            let region = SmallPolygon::difference_hull(
                &[Point2::origin(); 4],
                &[hull[0], hull[1], hull[2], hull[hull.len() - 1]],
            );
            let start = std::f64::consts::PI * lcg.signed();
            let width = 0.1 + 1.4 * (lcg.signed() + 1.0);
            let cone = Sector { start, width };
            for negate in [false, true] {
                let got = depth_in_cone(&region, cone.directions(), negate);
                // Independently: the best of a fine sample of the region (convex
                // combinations of its vertices).
                let [mut lo, mut hi] = cone.directions();
                if negate {
                    (lo, hi) = (-lo, -hi);
                }
                let vertices = region.as_slice();
                let mut sampled = f64::NEG_INFINITY;
                for i in 0..vertices.len() {
                    let (p, q) = (vertices[i], vertices[(i + 1) % vertices.len()]);
                    for k in 0..=400 {
                        let x = p + (q - p) * (k as f64 / 400.0);
                        sampled = sampled.max(lo.perp(&x.coords).min(x.coords.perp(&hi)));
                    }
                }
                assert!(got >= sampled - 1e-12, "{got} < sampled {sampled}");
                assert!(got <= sampled + 0.02, "{got} > sampled {sampled}");
                // Positive exactly when the region meets the open cone with an interior.
                let inside = in_cone(&region, [lo, hi], false);
                let area = crate::geometry::points::signed_area(inside.as_slice());
                if got > 1e-9 {
                    assert!(area > 0.0);
                } else if got < -1e-9 {
                    assert!(area <= 1e-12);
                }
            }
        }
    }

    #[test]
    fn the_shrunk_difference_is_the_difference_of_the_shrunk_parallelograms() {
        let polygon = regular(9);
        for edges in [[0, 2, 4, 7], [1, 3, 5, 8], [0, 3, 5, 6]] {
            let (p12, p34) = (
                Pair::new(&polygon, [edges[0], edges[1]]),
                Pair::new(&polygon, [edges[2], edges[3]]),
            );
            let hull =
                SmallPolygon::difference_hull(&p12.parallelogram(0.0), &p34.parallelogram(0.0));
            let centre = p34.point(0.5, 0.5) - p12.point(0.5, 0.5);
            for depth in [0.1, 0.5, 0.9] {
                let direct = SmallPolygon::difference_hull(
                    &p12.parallelogram(depth),
                    &p34.parallelogram(depth),
                );
                let scaled = hull.scaled(centre, 1.0 - depth);
                assert_eq!(direct.as_slice().len(), scaled.as_slice().len());
                for (a, b) in direct.as_slice().iter().zip(scaled.as_slice()) {
                    assert!((a - b).norm() < 1e-12, "{a} vs {b}");
                }
            }
        }
    }
}
