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
//!    test ([`closure::is_force_closure`](crate::closure::is_force_closure) at `mu = 0`) and reports failure otherwise.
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
//! so the largest feasible `a` is found to `2^-40` by a safeguarded root search (the
//! ITP method: interpolation where the margin is smooth, never more than four steps
//! beyond bisection; about a dozen tests on the gallery's shapes). Each test asks
//! whether the Minkowski difference `Π34(a) - Π12(a)` (the difference at depth 0
//! shrunk by `1 - a` about the difference of the centres) reaches into `C(a)` or
//! `-C(a)` by more than [`WIDTH_TOLERANCE`] `* rho` at a point far enough from the
//! origin; the search interpolates the smaller of those two margins. `Δ = P34 - P12` is the farthest such point, and
//! `P12` the centroid of `Π12(a') ∩ (Π34(a') - Δ)` at a depth `a'` one part in a
//! million below the optimum (so that every margin is strictly positive).
//!
//! Worked example (the unit square, bottom and right against top and left): both
//! parallelograms are the square itself, `C` is the quarter `[90°, 180°]`, the
//! largest separation is `√2` (corner to corner along the bisector), and the depth is
//! `1/2`: `P12 = (3/4, 1/4)`, `P34 = (1/4, 3/4)`, contacts `(3/4, 0)`, `(1, 1/4)`,
//! `(1/4, 1)`, `(0, 3/4)` with equal forces (a pinwheel).

mod construct;
mod sector;
mod small;

use crate::error::{Error, Result};
use crate::geometry::Polygon;
pub use construct::{construct, NguyenGrasp, WIDTH_TOLERANCE};
pub use sector::{Sector, SECTOR_TOLERANCE};

/// Checks that `edges` are four distinct edge indices of `polygon`.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `edges`.
///
/// # Example
/// ```
/// use fcgrasp::{nguyen::check_edges, Error, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// assert_eq!(check_edges(&square, &[0, 2, 1, 3]).unwrap(), [0, 2, 1, 3]);
/// for bad in [&[0, 1, 2][..], &[0, 1, 2, 4], &[0, 1, 1, 2]] {
///     let err = check_edges(&square, bad).unwrap_err();
///     assert!(matches!(err, Error::InvalidArgument { name: "edges", .. }), "{bad:?}");
/// }
/// ```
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

/// The three ways to pair four edges, as orders `[e1, e2, e3, e4]`.
///
/// # Example
/// ```
/// use fcgrasp::nguyen::pairings;
/// let orders = pairings([10, 11, 12, 13]);
/// // Edge 10 with each of the others in turn, against the remaining two.
/// assert_eq!(orders, [[10, 11, 12, 13], [10, 12, 11, 13], [10, 13, 11, 12]]);
/// for mut order in orders {
///     order.sort();
///     assert_eq!(order, [10, 11, 12, 13]);
/// }
/// ```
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
    use crate::closure;
    use crate::geometry::points::signed_area;
    use crate::grasp::wrench::primitive_wrenches;
    use crate::test_support::rectangle as rect;
    use nalgebra::Point2;
    use std::f64::consts::{PI, TAU};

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
