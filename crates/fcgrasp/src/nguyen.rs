//! Nguyen's construction of a frictionless 4-finger force-closure grasp on four edges.
//!
//! The paper's six steps, in the conventions of docs/conventions.md:
//!
//! 1. Pair edges `e1, e2` against `e3, e4` so that the sectors `C12` and `C34` are
//!    non-null. The paper (after Nguyen) defines `C12` as the smallest sector between
//!    `-n1` and `-n2`, with Nguyen's **outward** normals `n_i`; a frictionless finger
//!    pushes along the inward normal, so with the **inward** normals of docs/conventions.md `n_i` the
//!    sector is the cone spanned by `n1` and `n2` (the directions in which the two
//!    fingers can push together). It is null when `n1` and `n2` are parallel (the
//!    lines of action never meet, or coincide).
//! 2. The sectors counter-overlap: `C = C12 ∩ -C34` has a non-empty interior.
//! 3. `Π12` is the parallelogram where the bands perpendicular to `e1` and `e2` (the
//!    points whose foot on the edge's line lies inside the edge) intersect: the locus
//!    of the point `P12` where the lines of action of fingers 1 and 2 meet. Likewise
//!    `Π34`. It always exists once step 1 passes.
//! 4. Pick `P12 ∈ Π12` and `P34 ∈ Π34` such that the line `P12 P34` has its
//!    direction in `C` (either sense: the two combined forces act along that line in
//!    opposite senses).
//! 5. Back-project `P12` along `n1`, `n2` onto `e1`, `e2` (the feet of the
//!    perpendiculars), `P34` onto `e3`, `e4`.
//! 6. The four contacts are force closure; this module confirms it with the exact
//!    test ([`closure::is_force_closure`] at `mu = 0`) and reports failure otherwise.
//!
//! **The most robust choice in step 4.** Write `depth` for the smallest of six
//! margins, each 1 at the ideal and 0 where the construction breaks down:
//!
//! * the angular position of the direction `P12 → P34` inside `C` (1 on the
//!   bisector, 0 on either bounding ray, where one finger force vanishes; relative to
//!   the half-width of `C`);
//! * for each contact, `1 - |2 t - 1|` (1 at the edge midpoint, 0 at a vertex: the
//!   paper's grasping margin turned round);
//! * the separation `|P34 - P12|` relative to the largest separation the
//!   construction allows (at 0 all four lines of action meet in one point and the
//!   grasp cannot resist torque).
//!
//! The construction picks the `P12`, `P34` that maximise `depth`. At depth `a` the
//! admissible points form the shrunk parallelograms `Π(a)` (every `t` in
//! `[a/2, 1 - a/2]`) and the shrunk sector `C(a)`; feasibility is monotone in `a`,
//! so `a` is found by bisection (40 steps), each testing whether the Minkowski
//! difference `Π34(a) - Π12(a)` meets `C(a)` or `-C(a)` with positive area at a
//! point far enough from the origin. `Δ = P34 - P12` is the farthest such point, and
//! `P12` the centroid of `Π12(a') ∩ (Π34(a') - Δ)` at a depth `a'` one part in a
//! million below the optimum (so that every margin is strictly positive).
//!
//! Worked example (the unit square, bottom and right against top and left): both
//! parallelograms are the square itself, `C` is the quarter `[90°, 180°]`, the
//! largest separation is `√2` (corner to corner along the bisector), and the depth is
//! `1/2`: `P12 = (3/4, 1/4)`, `P34 = (1/4, 3/4)`, contacts `(3/4, 0)`, `(1, 1/4)`,
//! `(1/4, 1)`, `(0, 3/4)` with equal forces (a pinwheel).

use crate::closure;
use crate::error::{short, Error, Result};
use crate::geometry::points::{area_centroid, clip_half_plane, convex_hull, signed_area};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::grasp::wrench::primitive_wrenches;
use nalgebra::{Matrix3, Point2, Vector2};
use std::f64::consts::{PI, TAU};

/// Sines (and angular widths, in radians) below this count as zero: parallel normals
/// in step 1, an empty overlap in step 2.
pub const SECTOR_TOLERANCE: f64 = 1e-12;
/// Intersections in step 4 smaller than this fraction of `rho^2` count as empty.
pub const AREA_TOLERANCE: f64 = 1e-14;
/// Bisection steps on the depth.
const DEPTH_STEPS: usize = 40;

/// A sector of directions: the angles `start ..= start + width`, `0 < width < pi`.
#[derive(Debug, Clone, Copy, PartialEq)]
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
    fn shrunk(&self, alpha: f64) -> Sector {
        Sector {
            start: self.start + 0.5 * alpha * self.width,
            width: (1.0 - alpha) * self.width,
        }
    }
}

/// The band coordinates of one pair of edges: `t_i(x) = ((x - a_i) . tau_i) / l_i`.
#[derive(Debug, Clone, Copy)]
struct Pair {
    start: [Point2<f64>; 2],
    tangent: [Vector2<f64>; 2],
    length: [f64; 2],
}

impl Pair {
    fn new(polygon: &Polygon, e: [usize; 2]) -> Pair {
        Pair {
            start: e.map(|i| polygon.edge(i).0),
            tangent: e.map(|i| polygon.edge_direction(i)),
            length: e.map(|i| polygon.edge_length(i)),
        }
    }

    fn t(&self, x: &Point2<f64>, i: usize) -> f64 {
        (x - self.start[i]).dot(&self.tangent[i]) / self.length[i]
    }

    /// The point with band coordinates `(t1, t2)`.
    fn point(&self, t1: f64, t2: f64) -> Point2<f64> {
        // Solve y . tau_1 = t1 l1 and y . tau_2 = t2 l2 - (a1 - a2) . tau_2 for
        // y = x - a1 (relative to a1, to avoid cancellation far from the origin).
        let (u, v) = (self.tangent[0], self.tangent[1]);
        let r1 = t1 * self.length[0];
        let r2 = t2 * self.length[1] - (self.start[0] - self.start[1]).dot(&v);
        let det = u.perp(&v);
        self.start[0] + Vector2::new(r1 * v.y - u.y * r2, u.x * r2 - v.x * r1) / det
    }

    /// The parallelogram where every band coordinate lies in `[a/2, 1 - a/2]`, counter-clockwise.
    fn parallelogram(&self, depth: f64) -> [Point2<f64>; 4] {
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
    fn constraints(&self, depth: f64, shift: Vector2<f64>) -> [(Vector2<f64>, f64); 4] {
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

/// The part of `region` inside the cone `S` (`negate`: inside `-S`).
fn in_cone(region: &[Point2<f64>], sector: &Sector, negate: bool) -> Vec<Point2<f64>> {
    let [mut lo, mut hi] = sector.directions();
    if negate {
        lo = -lo;
        hi = -hi;
    }
    // cross(lo, x) >= 0 and cross(x, hi) >= 0.
    let k = clip_half_plane(region, Vector2::new(-lo.y, lo.x), 0.0);
    if k.len() < 3 {
        return k;
    }
    clip_half_plane(&k, Vector2::new(hi.y, -hi.x), 0.0)
}

/// The result of the construction on one pairing of four edges.
#[derive(Debug, Clone, PartialEq)]
pub struct NguyenGrasp {
    /// The edges in construction order: `e1, e2` paired against `e3, e4`.
    pub edges: [usize; 4],
    /// Sector `C12` (step 1), when the normals of `e1, e2` are not parallel.
    pub sector12: Option<Sector>,
    /// Sector `C34` (step 1).
    pub sector34: Option<Sector>,
    /// The counter-overlap `C = C12 ∩ -C34` (step 2).
    pub sector: Option<Sector>,
    /// Parallelogram `Π12` (step 3), counter-clockwise.
    pub parallelogram12: Option<[Point2<f64>; 4]>,
    /// Parallelogram `Π34` (step 3).
    pub parallelogram34: Option<[Point2<f64>; 4]>,
    /// The chosen `P12` (step 4).
    pub p12: Option<Point2<f64>>,
    /// The chosen `P34` (step 4).
    pub p34: Option<Point2<f64>>,
    /// The depth of the choice (see the module docs), NaN when step 4 was not reached.
    pub depth: f64,
    /// The contacts on `e1 .. e4` (step 5).
    pub contacts: Option<Vec<Contact>>,
    /// Normal force magnitudes (positive, summing to 1) that balance, when found.
    pub magnitudes: Option<[f64; 4]>,
    /// The exact frictionless test's verdict on the contacts (step 6).
    pub force_closure: bool,
    /// Ferrari–Canny epsilon of the contacts at `mu = 0` (0 when not force closure).
    pub epsilon: f64,
    /// The step that failed (1 to 6) and why; `None` when the construction succeeded.
    pub failure: Option<(u8, String)>,
}

impl NguyenGrasp {
    /// Whether the construction succeeded (a verified force-closure grasp).
    pub fn ok(&self) -> bool {
        self.failure.is_none()
    }

    fn empty(edges: [usize; 4]) -> NguyenGrasp {
        NguyenGrasp {
            edges,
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

/// Checks that `edges` are four distinct edge indices of `polygon`.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `edges`.
pub fn check_edges(polygon: &Polygon, edges: &[usize]) -> Result<[usize; 4]> {
    let n = polygon.n_edges();
    if edges.len() != 4 {
        return Err(Error::argument(
            "edges",
            format!(
                "must be 4 distinct edge indices, got {} indices",
                edges.len()
            ),
        ));
    }
    for (i, &e) in edges.iter().enumerate() {
        if e >= n {
            return Err(Error::argument(
                "edges",
                format!(
                    "edge index {e} (entry {i}) does not exist; the polygon has {n} edges (0..{})",
                    n - 1
                ),
            ));
        }
        if let Some(j) = edges[..i].iter().position(|&f| f == e) {
            return Err(Error::argument(
                "edges",
                format!("must be 4 distinct edge indices; entries {j} and {i} are both edge {e}"),
            ));
        }
    }
    Ok([edges[0], edges[1], edges[2], edges[3]])
}

/// Runs the six steps on `e1, e2` paired against `e3, e4` (the order of `edges`).
///
/// The edges must be valid and distinct (see [`check_edges`]); failures of the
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
    let mut g = NguyenGrasp::empty(edges);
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
    // The candidates for `Δ = P34 - P12` at a depth: `(Π34(a) - Π12(a)) ∩ ±C(a)`, with
    // the norm of their farthest vertex.
    let candidates = |depth: f64| -> Option<(f64, Vec<Point2<f64>>)> {
        let a = pair12.parallelogram(depth);
        let b = pair34.parallelogram(depth);
        let diff = convex_hull(
            b.iter()
                .flat_map(|q| a.iter().map(move |p| Point2::from(q - p)))
                .collect(),
        );
        let cone = c.shrunk(depth);
        // `C` first; `-C` only when it reaches clearly farther (ties go to `C`).
        let mut best: Option<(f64, Vec<Point2<f64>>)> = None;
        for negate in [false, true] {
            let k = in_cone(&diff, &cone, negate);
            if signed_area(&k) <= AREA_TOLERANCE * rho2 {
                continue;
            }
            let far = k.iter().map(|v| v.coords.norm()).fold(0.0, f64::max);
            if best.as_ref().is_none_or(|(b, _)| far > b * (1.0 + 1e-9)) {
                best = Some((far, k));
            }
        }
        best
    };
    let Some((reach, _)) = candidates(0.0) else {
        return g.fail(
            4,
            "no line with its direction in C = C12 ∩ -C34 joins a point of Π12 to a point of Π34"
                .to_string(),
        );
    };
    let feasible = |depth: f64| candidates(depth).filter(|(far, _)| *far > depth * reach);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..DEPTH_STEPS {
        let mid = 0.5 * (lo + hi);
        if feasible(mid).is_some() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // The farthest candidate at the final depth, then a slightly smaller depth so that
    // it lies strictly inside every constraint.
    let delta = match feasible(lo) {
        Some((_, k)) => k
            .iter()
            .max_by(|x, y| x.coords.norm().total_cmp(&y.coords.norm()))
            .map_or(Vector2::zeros(), |v| v.coords),
        None => Vector2::zeros(),
    };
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

/// The three ways to pair four edges, as orders `[e1, e2, e3, e4]`.
pub fn pairings(edges: [usize; 4]) -> [[usize; 4]; 3] {
    let [a, b, c, d] = edges;
    [[a, b, c, d], [a, c, b, d], [a, d, b, c]]
}

/// The construction on four edges: tries the three pairings and returns the deepest
/// success, or, when all fail, the attempt that got furthest with a reason listing
/// every pairing's failure.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `edges` unless they are 4 distinct edge indices.
///
/// # Example
/// ```
/// use fcgrasp::{nguyen::nguyen_grasp, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let g = nguyen_grasp(&square, &[0, 2, 1, 3]).unwrap();
/// assert!(g.ok());
/// assert_eq!(g.edges, [0, 1, 2, 3]);
/// ```
pub fn nguyen_grasp(polygon: &Polygon, edges: &[usize]) -> Result<NguyenGrasp> {
    let edges = check_edges(polygon, edges)?;
    let attempts: Vec<NguyenGrasp> = pairings(edges)
        .iter()
        .map(|&e| construct(polygon, e))
        .collect();
    let mut best: Option<&NguyenGrasp> = None;
    for g in attempts.iter().filter(|g| g.ok()) {
        if best.is_none_or(|b| g.depth > b.depth) {
            best = Some(g);
        }
    }
    if let Some(best) = best {
        return Ok(best.clone());
    }
    let reasons: Vec<String> = attempts
        .iter()
        .map(|g| {
            let e = g.edges;
            let why = g.failure.as_ref().map_or("", |f| f.1.as_str());
            format!("({}, {} | {}, {}) {why}", e[0], e[1], e[2], e[3])
        })
        .collect();
    let furthest = attempts
        .iter()
        .enumerate()
        .max_by_key(|(i, g)| (g.failure.as_ref().map_or(0, |f| f.0), std::cmp::Reverse(*i)))
        .map_or(0, |(i, _)| i);
    let mut out = attempts[furthest].clone();
    let step = out.failure.as_ref().map_or(0, |f| f.0);
    out.failure = Some((
        step,
        format!(
            "no pairing of edges {:?} admits the construction: {}",
            edges,
            reasons.join("; ")
        ),
    ));
    Ok(out)
}

/// Every edge quadruple and pairing that admits the construction, each verified
/// force closure by the exact frictionless test, in order of the quadruples
/// `(i < j < k < l)` and then of [`pairings`]; at most `limit`.
///
/// Without a limit the quadruples are constructed in parallel (rayon); the order
/// and the results do not depend on the number of threads.
///
/// # Example
/// ```
/// use fcgrasp::{nguyen::nguyen_grasps, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let all = nguyen_grasps(&square, None);
/// // Only pairings of adjacent edges have non-null sectors: (0, 1 | 2, 3) and (0, 3 | 1, 2).
/// assert_eq!(all.len(), 2);
/// assert!(all.iter().all(|g| g.force_closure));
/// ```
pub fn nguyen_grasps(polygon: &Polygon, limit: Option<usize>) -> Vec<NguyenGrasp> {
    use rayon::prelude::*;
    let n = polygon.n_edges();
    let mut quads = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for l in k + 1..n {
                    quads.push([i, j, k, l]);
                }
            }
        }
    }
    let successes = |q: &[usize; 4]| -> Vec<NguyenGrasp> {
        pairings(*q)
            .iter()
            .map(|&e| construct(polygon, e))
            .filter(|g| g.ok())
            .collect()
    };
    match limit {
        Some(limit) => {
            let mut out = Vec::new();
            for q in &quads {
                if out.len() >= limit {
                    break;
                }
                out.extend(successes(q));
            }
            out.truncate(limit);
            out
        }
        None => quads.par_iter().flat_map_iter(successes).collect(),
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    use crate::test_support::rectangle as rect;

    #[test]
    fn sectors_of_a_square_by_hand() {
        let sq = rect(1.0, 1.0);
        let g = construct(&sq, [0, 1, 2, 3]);
        // Inward normals: bottom (0, 1), right (-1, 0), top (0, -1), left (1, 0).
        // C12 = cone((0, 1), (-1, 0)) = angles [pi/2, pi]; C34 = [-pi/2, 0]; -C34 = C12.
        let c12 = g.sector12.unwrap();
        assert!((c12.start - PI / 2.0).abs() < 1e-15 && (c12.width - PI / 2.0).abs() < 1e-15);
        let c = g.sector.unwrap();
        assert!((c.start - PI / 2.0).abs() < 1e-12 && (c.width - PI / 2.0).abs() < 1e-12);
        // Π12: x in [0, 1] (bottom's band) and y in [0, 1] (right's band): the square.
        let p = g.parallelogram12.unwrap();
        assert!((signed_area(&p) - 1.0).abs() < 1e-15);
        assert!(g.ok(), "{:?}", g.failure);
    }

    #[test]
    fn square_construction_is_the_pinwheel_derived_by_hand() {
        // Π12 = Π34 = the unit square, C = [90°, 180°]. At depth a the difference
        // Π34(a) - Π12(a) is the square [-(1 - a), 1 - a]^2, whose farthest point in
        // C(a) is the corner (-(1 - a), 1 - a) on the bisector, at √2 (1 - a); the
        // largest separation (a = 0) is √2, so the separation margin is 1 - a. That
        // corner needs P12 = (1 - a/2, a/2) and P34 = (a/2, 1 - a/2): contact margins
        // exactly a; the angular margin is 1. Depth: 1 - a = a, a = 1/2.
        let sq = rect(1.0, 1.0);
        let g = construct(&sq, [0, 1, 2, 3]);
        assert!((g.depth - 0.5).abs() < 1e-5, "{}", g.depth);
        let p12 = g.p12.unwrap();
        let p34 = g.p34.unwrap();
        assert!((p12 - Point2::new(0.75, 0.25)).norm() < 1e-5, "{p12}");
        assert!((p34 - Point2::new(0.25, 0.75)).norm() < 1e-5, "{p34}");
        let expected = [[0.75, 0.0], [1.0, 0.25], [0.25, 1.0], [0.0, 0.75]];
        for (c, e) in g.contacts.as_ref().unwrap().iter().zip(expected) {
            assert!((c.point - Point2::new(e[0], e[1])).norm() < 1e-5, "{c:?}");
        }
        // By symmetry (quarter turn about the centre) the four forces are equal.
        for v in g.magnitudes.unwrap() {
            assert!((v - 0.25).abs() < 1e-5);
        }
        assert!(g.force_closure && g.epsilon > 0.0);
    }

    #[test]
    fn opposite_pairs_fail_at_step_one_and_name_the_edges() {
        let g = construct(&rect(2.0, 1.0), [0, 2, 1, 3]);
        let (step, reason) = g.failure.unwrap();
        assert_eq!(step, 1);
        assert!(reason.contains("edges 0 and 2"), "{reason}");
    }

    #[test]
    fn same_side_pairs_fail_at_step_two() {
        // Hexagon edges 0, 1 face down-left; pairing them against 2, 3 (which face up):
        // a regular hexagon with vertex 0 at angle 0; inward normals point to the
        // centre from each edge midpoint (angles 30 + 60 i degrees, plus pi).
        let v: Vec<[f64; 2]> = (0..6)
            .map(|i| {
                let a = TAU * i as f64 / 6.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let hex = Polygon::new(&v).unwrap();
        // Inward normals at angles 210, 270, 330, 30, 90, 150 degrees for edges 0..5.
        // C12 (edges 0, 1) = [210, 270]; C34 (edges 3, 4) = [30, 90], -C34 = [210, 270]:
        // they overlap. C34 (edges 2, 5) = cone(330, 150) is null (opposite).
        // Edges 0, 1 against 2, 3: C34 = [330, 390], -C34 = [150, 210]: touches only at 210.
        let g = construct(&hex, [0, 1, 2, 3]);
        assert_eq!(g.failure.as_ref().unwrap().0, 2, "{:?}", g.failure);
        let g = construct(&hex, [0, 1, 3, 4]);
        assert!(g.ok(), "{:?}", g.failure);
    }

    #[test]
    fn invalid_edges_are_named() {
        let sq = rect(1.0, 1.0);
        let msg = nguyen_grasp(&sq, &[0, 1, 1, 2]).unwrap_err().to_string();
        assert!(
            msg.contains("`edges`") && msg.contains("entries 1 and 2 are both edge 1"),
            "{msg}"
        );
        let msg = nguyen_grasp(&sq, &[0, 1, 2, 4]).unwrap_err().to_string();
        assert!(msg.contains("edge index 4"), "{msg}");
        assert!(nguyen_grasp(&sq, &[0, 1, 2]).is_err());
    }

    #[test]
    fn every_grasp_of_random_convex_polygons_is_force_closure() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(3);
        for _ in 0..30 {
            let n = rng.random_range(4..9);
            let mut angles: Vec<f64> = (0..n).map(|_| rng.random::<f64>() * TAU).collect();
            angles.sort_by(f64::total_cmp);
            let v: Vec<[f64; 2]> = angles.iter().map(|a| [2.0 * a.cos(), a.sin()]).collect();
            let Ok(p) = Polygon::new(&v) else { continue };
            for g in nguyen_grasps(&p, None) {
                let w = primitive_wrenches(&p, g.contacts.as_ref().unwrap(), 0.0);
                assert!(closure::is_force_closure(&w));
                assert!(g.depth > 0.0 && g.depth < 1.0);
                assert!(g.magnitudes.is_some());
            }
        }
    }
}
