//! Equilibrium, force closure and the Ferrari–Canny epsilon of a set of primitive wrenches.
//!
//! All functions take the primitive wrenches `W` (the columns of the 3 x m wrench
//! matrix) and decide where the origin lies relative to `conv(W)`:
//!
//! * **force closure**: the origin is in the interior of `conv(W)` ([`is_force_closure`]);
//! * **equilibrium**: the origin is in `conv(W)` ([`is_equilibrium`]);
//! * **epsilon**: the radius of the largest origin-centred ball inside `conv(W)`
//!   ([`epsilon`]), and its signed extension ([`signed_epsilon`]), which is minus
//!   the distance from the origin to `conv(W)` when the origin is outside.
//!
//! Tolerances are relative to the largest wrench norm, so every answer is
//! invariant under the uniform scalings that the wrench frame already removes.

mod fields;
mod inradius;
mod min_norm;
mod pivot;
mod plane;
mod signs;
mod three_signs;

use inradius::{inradius_by_hull, inradius_by_triples, is_facet_within_tolerance};
use min_norm::max_norm;
pub use min_norm::{hull_distance, min_norm_point, MinNormPoint};
use nalgebra::Vector3;
#[cfg(test)]
use plane::plane_test_by_pairs;
pub use plane::PLANE_TOLERANCE;
use plane::{plane_test_by_pairs_with, separation_bound, with_norms, PlaneTest};

/// Relative distance from the origin to `conv(W)` under which equilibrium holds.
pub const EQUILIBRIUM_TOLERANCE: f64 = 1e-12;
/// Up to this many wrenches epsilon enumerates candidate facets directly; above it
/// uses parry's 3D convex hull.
pub const DIRECT_FACET_LIMIT: usize = 12;

/// Whether the origin lies in the interior of `conv(W)`, i.e. `W` positively spans R^3.
///
/// `W` fails to positively span R^3 exactly when it has rank < 3 or some plane through
/// the origin has all of `W` on one closed side; such a plane can always be turned to
/// contain two independent wrenches, so the test tries the planes spanned by pairs.
///
/// # Example
/// ```
/// use fcgrasp::closure::is_force_closure;
/// use nalgebra::Vector3;
/// let octahedron: Vec<_> = [
///     [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
///     [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0],
/// ].iter().map(|v| Vector3::from(*v)).collect();
/// assert!(is_force_closure(&octahedron));
/// assert!(!is_force_closure(&octahedron[..5]));
/// ```
pub fn is_force_closure(w: &[Vector3<f64>]) -> bool {
    matches!(plane_test(w), PlaneTest::ForceClosure)
}

/// The pair-plane test behind [`is_force_closure`], with its witness. Inlined: the
/// sign test of a few wrenches is most calls' whole work.
#[inline(always)]
fn plane_test(w: &[Vector3<f64>]) -> PlaneTest {
    if w.len() < 4 {
        return PlaneTest::Flat;
    }
    match signs::plane_test_by_signs(w) {
        Some(test) => test,
        None => plane_test_tolerant(w),
    }
}

/// [`plane_test`] where the sign test cannot decide: by three-way signs for up to 8
/// wrenches when their products are clear or certainly 0, by pivots for more when
/// they are clear, else by the tolerant pair loop.
#[inline(never)]
fn plane_test_tolerant(w: &[Vector3<f64>]) -> PlaneTest {
    if let Some(test) = three_signs::plane_test_by_three_signs(w) {
        return test;
    }
    with_norms(w, |norms| {
        let by_pivots = (w.len() > signs::SMALL_SET)
            .then(|| pivot::plane_test_by_pivots(w, norms))
            .flatten();
        by_pivots.unwrap_or_else(|| plane_test_by_pairs_with(w, norms))
    })
}

/// Relative distance from the origin to `conv(W)` beyond which a separating plane's
/// witness is trusted without computing the distance (1000 times the equilibrium
/// tolerance, far above rounding).
const SEPARATION_CERTIFICATE: f64 = 1e3 * EQUILIBRIUM_TOLERANCE;

/// Equilibrium of wrenches that the pair-plane test found not force closure.
#[inline(never)]
fn equilibrium_after(w: &[Vector3<f64>], test: PlaneTest) -> bool {
    let scale = max_norm(w);
    if let PlaneTest::Separated { pair, side } = test {
        if separation_bound(w, pair, side) > SEPARATION_CERTIFICATE * scale {
            return false;
        }
    }
    hull_distance(w) <= EQUILIBRIUM_TOLERANCE * scale
}

/// Force closure and equilibrium together (the paper's two static measures), sharing
/// the work: `(is_force_closure(w), is_equilibrium(w))`.
///
/// # Example
/// ```
/// use fcgrasp::closure::closure_and_equilibrium;
/// use nalgebra::Vector3;
/// let pair = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(-1.0, 0.0, 0.0)];
/// assert_eq!(closure_and_equilibrium(&pair), (false, true));
/// ```
#[inline]
pub fn closure_and_equilibrium(w: &[Vector3<f64>]) -> (bool, bool) {
    if w.is_empty() {
        return (false, false);
    }
    match plane_test(w) {
        PlaneTest::ForceClosure => (true, true),
        test => (false, equilibrium_after(w, test)),
    }
}

/// Whether the origin lies in `conv(W)` (some admissible forces balance).
///
/// # Example
/// ```
/// use fcgrasp::closure::is_equilibrium;
/// use nalgebra::Vector3;
/// let pair = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(-1.0, 0.0, 0.0)];
/// assert!(is_equilibrium(&pair));
/// assert!(!is_equilibrium(&pair[..1]));
/// ```
pub fn is_equilibrium(w: &[Vector3<f64>]) -> bool {
    closure_and_equilibrium(w).1
}

/// Ferrari–Canny epsilon (L1): radius of the largest origin-centred ball in `conv(W)`,
/// 0 when the grasp is not force closure. Positive exactly when [`is_force_closure`]:
/// a force-closure set whose inradius the facet search cannot resolve (wrenches of
/// wildly different sizes) gets `f64::MIN_POSITIVE`.
///
/// # Example
/// ```
/// use fcgrasp::closure::epsilon;
/// use nalgebra::Vector3;
/// let octahedron: Vec<_> = [
///     [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
///     [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0],
/// ].iter().map(|v| Vector3::from(*v)).collect();
/// assert!((epsilon(&octahedron) - 1.0 / 3f64.sqrt()).abs() < 1e-12);
/// ```
pub fn epsilon(w: &[Vector3<f64>]) -> f64 {
    let tolerant_facet =
        |normal, h, eij, eik, scale| is_facet_within_tolerance(w, normal, h, eij, eik, scale);
    if let Some(r) = signs::epsilon_by_signs(w, tolerant_facet) {
        return r;
    }
    if !is_force_closure(w) {
        return 0.0;
    }
    let scale = max_norm(w);
    if w.len() > DIRECT_FACET_LIMIT {
        if let Some(r) = inradius_by_hull(w, scale) {
            if r > 0.0 {
                return r;
            }
        }
    }
    let r = inradius_by_triples(w, scale);
    if r > 0.0 && r.is_finite() {
        return r;
    }
    // Force closure, but the facet search cannot resolve the inradius: wrenches of
    // wildly different sizes (say 1 and 1e100), where the facet tolerance, relative
    // to the largest, swallows the small ones. Report the clearly marginal answer
    // that keeps `epsilon > 0` exactly when the grasp is force closure.
    f64::MIN_POSITIVE
}

/// Signed epsilon: [`epsilon`] when force closure, else minus the distance from the
/// origin to `conv(W)` (0 when the origin lies on its boundary).
///
/// # Example
/// ```
/// use fcgrasp::closure::signed_epsilon;
/// use nalgebra::Vector3;
/// let one_side = [Vector3::new(1.0, 0.0, 0.0), Vector3::new(2.0, 1.0, 0.0)];
/// assert!((signed_epsilon(&one_side) + 1.0).abs() < 1e-12);
/// ```
pub fn signed_epsilon(w: &[Vector3<f64>]) -> f64 {
    if w.is_empty() {
        return f64::NEG_INFINITY;
    }
    // epsilon > 0 exactly when force closure.
    let inradius = epsilon(w);
    if inradius > 0.0 {
        return inradius;
    }
    let distance = hull_distance(w);
    if distance <= EQUILIBRIUM_TOLERANCE * max_norm(w) {
        0.0
    } else {
        -distance
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::inradius::{inradius_by_every_triple, inradius_by_orientations};
    use super::*;
    use crate::test_support::{brute_force_distance, octahedron, signed_uniform, v, wrench_cloud};

    #[test]
    fn flat_set_is_not_force_closure_but_is_equilibrium() {
        let flat = [v(1., 0., 0.), v(-1., 0., 0.), v(0., 1., 0.), v(0., -1., 0.)];
        assert!(!is_force_closure(&flat));
        assert!(is_equilibrium(&flat));
        assert_eq!(epsilon(&flat), 0.0);
        assert_eq!(signed_epsilon(&flat), 0.0);
    }

    #[test]
    fn tetrahedron_around_origin_is_force_closure() {
        let tet = [
            v(1., 1., 1.),
            v(1., -1., -1.),
            v(-1., 1., -1.),
            v(-1., -1., 1.),
        ];
        assert!(is_force_closure(&tet));
        // Regular tetrahedron with circumradius sqrt 3 has inradius sqrt(3)/3.
        assert!((epsilon(&tet) - 3f64.sqrt() / 3.0).abs() < 1e-12);
    }

    #[test]
    fn shifted_tetrahedron_has_negative_signed_epsilon() {
        let shift = v(0., 0., 2.0);
        let tet: Vec<_> = [
            v(1., 1., 1.),
            v(1., -1., -1.),
            v(-1., 1., -1.),
            v(-1., -1., 1.),
        ]
        .iter()
        .map(|p| p + shift)
        .collect();
        assert!(!is_force_closure(&tet));
        assert!(!is_equilibrium(&tet));
        // Nearest points: the bottom edge z = 1 from (1,-1) to (-1,1)... at (0,0,1).
        assert!((signed_epsilon(&tet) + 1.0).abs() < 1e-12);
    }

    #[test]
    fn origin_on_a_facet_is_equilibrium_only() {
        let pts = [
            v(1., 0., 0.),
            v(-1., 1., 0.),
            v(-1., -1., 0.),
            v(0., 0., 1.),
        ];
        assert!(!is_force_closure(&pts));
        assert!(is_equilibrium(&pts));
        let nearest = min_norm_point(&pts);
        assert!(nearest.distance < 1e-15);
        let total: f64 = nearest.weights.iter().sum();
        assert!((total - 1.0).abs() < 1e-12 && nearest.weights[3].abs() < 1e-12);
    }

    #[test]
    fn coincident_wrenches_do_not_break_anything() {
        let mut pts = octahedron();
        pts.extend(octahedron());
        pts.push(v(1e-300, 0., 0.));
        assert!(is_force_closure(&pts));
        assert!((epsilon(&pts) - 1.0 / 3f64.sqrt()).abs() < 1e-12);
        let single = [v(0., 0., 0.)];
        assert!(!is_force_closure(&single));
        assert!(min_norm_point(&single).distance == 0.0);
    }

    #[test]
    fn separation_bound_is_a_lower_bound_of_the_brute_force_distance() {
        // Clouds on one side of the origin, some touching it: whenever the plane
        // test has a witness, its bound never exceeds the true distance, and the
        // shortcut gives the same equilibrium answer as the distance alone.
        let mut next = signed_uniform(7u64);
        let mut certified = 0;
        for case in 0..3000 {
            let m = 4 + case % 9;
            let shift = v(next(), next(), next()) * [0.0, 0.3, 1.0, 2.0][case % 4];
            let flat = if case % 5 == 0 { 1e-7 } else { 1.0 };
            let pts: Vec<_> = (0..m)
                .map(|_| v(next(), next(), next() * flat) + shift)
                .collect();
            let test = plane_test(&pts);
            let expected = brute_force_distance(&pts);
            if let PlaneTest::Separated { pair, side } = test {
                let bound = separation_bound(&pts, pair, side);
                assert!(
                    bound <= expected * (1.0 + 1e-9) + 1e-15,
                    "case {case}: {bound} > {expected}"
                );
                if bound > SEPARATION_CERTIFICATE * max_norm(&pts) {
                    certified += 1;
                }
            }
            let by_distance = test == PlaneTest::ForceClosure
                || hull_distance(&pts) <= EQUILIBRIUM_TOLERANCE * max_norm(&pts);
            assert_eq!(is_equilibrium(&pts), by_distance, "case {case}");
        }
        // The shortcut must actually be taken on clouds clearly off the origin.
        assert!(certified > 1000, "only {certified} certified");
    }

    #[test]
    fn orientation_signs_agree_with_every_triple() {
        // Random clouds around the origin (force closure or not, some squashed flat,
        // some with 4 exactly coplanar wrenches, some at large scales): both
        // enumerations give the same inradius.
        let mut next = signed_uniform(11u64);
        let (mut closed, mut coplanar_closed) = (0, 0);
        for case in 0..6000 {
            let pts = wrench_cloud(case, &mut next);
            if !is_force_closure(&pts) {
                continue;
            }
            closed += 1;
            coplanar_closed += usize::from(case % 4 == 1);
            let s = max_norm(&pts);
            let (a, b) = (
                inradius_by_orientations(&pts, s),
                inradius_by_every_triple(&pts, s),
            );
            assert!((a - b).abs() <= 1e-12 * s, "case {case}: {a} vs {b}");
            // epsilon's one-pass path, on the wrenches as they are.
            let e = epsilon(&pts);
            assert!((e - b).abs() <= 1e-12 * s, "case {case}: {e} vs {b}");
        }
        assert!(closed > 800, "only {closed} force-closure clouds");
        assert!(
            coplanar_closed > 100,
            "only {coplanar_closed} with a coplanar four"
        );
    }

    #[test]
    fn answers_do_not_change_with_extreme_scales() {
        // Scaling by a power of two is exact (short of subnormals), and every test is
        // scale invariant: force closure and epsilon at 2^-300 .. 2^300, where the
        // sign tests hand over to the tolerant searches, are those at scale 1.
        let mut next = signed_uniform(13u64);
        let mut closed = 0;
        for case in 0..3000 {
            let pts = wrench_cloud(case, &mut next);
            let (closure, eps) = (is_force_closure(&pts), epsilon(&pts));
            closed += usize::from(closure);
            for power in [-300, -80, 80, 300] {
                let factor = 2f64.powi(power);
                let scaled: Vec<_> = pts.iter().map(|x| x * factor).collect();
                assert_eq!(is_force_closure(&scaled), closure, "case {case}, 2^{power}");
                let e = epsilon(&scaled) / factor;
                assert!(
                    (e - eps).abs() <= 1e-12 * max_norm(&pts),
                    "case {case}, 2^{power}"
                );
            }
            // Subnormal: no exactness to compare with, but epsilon > 0 iff closure.
            let tiny: Vec<_> = pts.iter().map(|x| x * 2f64.powi(-1060)).collect();
            assert_eq!(epsilon(&tiny) > 0.0, is_force_closure(&tiny), "case {case}");
        }
        assert!(closed > 400, "only {closed} force-closure clouds");
    }

    /// A separating plane's witness is valid: the plane of `w_i, w_j` (`i < j`) has
    /// every wrench on its `side`, some strictly, within the pair loop's tolerances,
    /// relative to the plane's normal (a tiny wrench makes a tiny normal) and its
    /// rounding, which grows with `|w_i| |w_j -+ w_i|`.
    fn assert_witness(pts: &[Vector3<f64>], (i, j): (usize, usize), side: f64, case: usize) {
        assert!(i < j && j < pts.len(), "case {case}");
        let normal = pts[i].cross(&pts[j]) * side;
        let rounding = 1e-11 * pts[i].norm() * (pts[i].norm() + pts[j].norm());
        let on_plane = |x: &Vector3<f64>| (1e-12 * normal.norm() + rounding) * x.norm();
        assert!(
            pts.iter().all(|x| normal.dot(x) >= -on_plane(x)),
            "case {case}"
        );
        assert!(
            pts.iter()
                .any(|x| normal.dot(x) > 1e-12 * normal.norm() * x.norm()),
            "case {case}"
        );
    }

    /// `plane_test` decides force closure as the tolerant pair loop does, its witness
    /// plane is valid, and it says flat only where the pair loop does; counts the
    /// force-closure and the separated sets.
    pub(super) fn assert_agrees_with_pairs(
        pts: &[Vector3<f64>],
        case: usize,
        closed: &mut usize,
        separated: &mut usize,
    ) {
        let (fast, by_pairs) = (plane_test(pts), plane_test_by_pairs(pts));
        assert_eq!(
            fast == PlaneTest::ForceClosure,
            by_pairs == PlaneTest::ForceClosure,
            "case {case}: {fast:?} vs {by_pairs:?}"
        );
        match fast {
            PlaneTest::ForceClosure => *closed += 1,
            PlaneTest::Separated { pair, side } => {
                *separated += 1;
                assert_witness(pts, pair, side, case);
            }
            PlaneTest::Flat => assert_eq!(by_pairs, PlaneTest::Flat, "case {case}"),
        }
    }

    #[test]
    fn sign_test_agrees_with_the_pair_planes() {
        // The branch-free sign test (or its fallback) decides as the tolerant
        // pair-plane loop does, and its witness plane has every wrench on its side.
        let mut next = signed_uniform(12u64);
        let (mut closed, mut separated) = (0, 0);
        for case in 0..6000 {
            let pts = wrench_cloud(case, &mut next);
            assert_agrees_with_pairs(&pts, case, &mut closed, &mut separated);
        }
        assert!(
            closed > 800 && separated > 2000,
            "{closed} closed, {separated} separated"
        );
    }

    #[test]
    fn pivot_test_agrees_with_the_pair_planes_on_many_wrenches() {
        // 9 to 24 wrenches: random clouds (around the origin or shifted off it, some
        // squashed flat, some with a wrench repeated or on the plane of two others,
        // some at extreme scales) and the primitive wrenches of 5 to 12 fingers on
        // regular polygons (random points, and the symmetric grasp of every edge's
        // midpoint) from mu = 0 to 0.8: the pivot test decides as the pair loop
        // does, and decides most of them itself.
        use crate::grasp::contact::Contact;
        use crate::grasp::wrench::primitive_wrenches;
        use crate::test_support::regular;
        let mut next = signed_uniform(17u64);
        let (mut closed, mut separated, mut grasps) = (0, 0, 0);
        let (mut ordinary, mut by_pivots) = (0, 0);
        for case in 0..8000 {
            // Neither extreme in scale, nor flat, nor with a tiny or short wrench, nor
            // symmetric, nor at tiny friction.
            let is_ordinary = if case % 2 == 0 {
                (case / 2) % 4 != 3 && case % 10 != 0 && case % 8 != 6 && case % 8 != 0
            } else {
                (case / 2) % 4 != 0 && (case / 8) % 6 >= 3
            };
            let pts: Vec<_> = if case % 2 == 0 {
                let m = 9 + case % 16;
                let shift = v(next(), next(), next()) * [0.0, 1.0, 1.5, 3.0][(case / 2) % 4];
                let flat = if case % 10 == 0 { 1e-9 } else { 1.0 };
                let scale = [1.0, 1e-7, 1e7, 1e-25][(case / 2) % 4];
                let mut pts: Vec<_> = (0..m)
                    .map(|_| (v(next(), next(), next() * flat) + shift) * scale)
                    .collect();
                if case % 6 == 2 {
                    pts[5] = pts[1];
                }
                if case % 14 == 4 {
                    pts[7] = pts[2] * next().abs() + pts[3] * next().abs();
                }
                // A wrench far shorter than the others, and a short copy of one (the
                // pair loop's rounding then exceeds its dependence threshold).
                if case % 8 == 6 {
                    pts.push(v(1e-15, -2e-15, 3e-15) * scale);
                }
                if case % 8 == 0 {
                    pts[6] = pts[2] * 3.5e-5;
                }
                pts
            } else {
                grasps += 1;
                let k = 5 + (case / 2) % 8;
                let n = [k, k + 1, 2 * k, 17][(case / 2) % 4];
                let polygon = regular(n);
                let mu = [0.0, 1e-9, 1e-4, 0.05, 0.3, 0.8][(case / 8) % 6];
                let contacts: Vec<_> = (0..k)
                    .map(|f| {
                        let (edge, t) = if (case / 2) % 4 == 0 {
                            (f * n / k, 0.5)
                        } else {
                            (
                                (next().abs() * n as f64) as usize % n,
                                0.05 + 0.9 * next().abs(),
                            )
                        };
                        Contact::on_edge(&polygon, edge, t).unwrap()
                    })
                    .collect();
                primitive_wrenches(&polygon, &contacts, mu)
            };
            assert_agrees_with_pairs(&pts, case, &mut closed, &mut separated);
            if is_ordinary {
                ordinary += 1;
                let decided = with_norms(&pts, |n| pivot::plane_test_by_pivots(&pts, n));
                by_pivots += usize::from(decided.is_some());
            }
        }
        assert!(
            closed > 2000 && separated > 2000 && grasps == 4000,
            "{closed} closed, {separated} separated"
        );
        assert!(
            by_pivots * 100 >= ordinary * 98,
            "the pivot test decided only {by_pivots} of {ordinary}"
        );
    }

    #[test]
    fn a_wrench_whose_norm_underflows_goes_by_the_pair_loop_found_by_review() {
        // A wrench of norm 1e-160 along `e` (its squares underflow, and so would its
        // unit vector), one of norm 1e19 within 1e-9 of it, and eight more of norm
        // 1e19 around them, tilted 1e-6 alternately off the plane of `e` and `p`: their
        // tetrahedra hold a ball, but the pair loop's rounding for the plane of the
        // first two is of the large wrench's size and finds that plane flat. The pivot
        // test and the ball must hand the grasp to the pair loop.
        let e = Vector3::new(1.0, 1.0, 1.0).normalize();
        let p = Vector3::new(1.0, -1.0, 0.0).normalize();
        let q = e.cross(&p);
        let (a, h) = (1e19, 1e13);
        let around = |degrees: f64, tilt: f64| {
            let t = degrees.to_radians();
            (e * t.cos() + p * t.sin()) * a + q * tilt
        };
        let mut w = vec![e * 1e-160, (e + p * 1e-9) * 1e19];
        w.extend((0..8).map(|k| around(20.0 + 45.0 * k as f64, if k % 2 == 0 { h } else { -h })));
        let pairs = plane_test_by_pairs(&w);
        assert_eq!(
            pairs,
            PlaneTest::Flat,
            "the case needs the pair loop's flat plane"
        );
        assert_eq!(plane_test(&w), pairs);
        assert!(!is_force_closure(&w));
    }

    #[test]
    fn a_tiny_wrench_beside_a_closed_set_goes_by_the_pair_loop_found_by_review() {
        // Force closure (epsilon 0.267) without the tiny ninth wrench; with it the
        // pair loop finds the plane of the tiny wrench and a large one flat (its
        // rounding, of the large one's size, exceeds the dependence threshold of the
        // tiny one's), and the pivot test must not say otherwise.
        let mut w: Vec<_> = [
            [-0.5, 1.0, -1.5],
            [-0.25, -1.5, -1.5],
            [-1.75, -1.5, 1.5],
            [1.75, -1.0, 1.25],
            [-1.75, -1.5, 0.75],
            [1.0, 1.0, -0.25],
            [1.25, -1.25, 1.5],
            [-0.5, 1.25, -1.75],
        ]
        .iter()
        .map(|x| Vector3::from(*x))
        .collect();
        assert!(is_force_closure(&w));
        w.push(v(1e-15, -2e-15, 3e-15));
        assert_eq!(
            plane_test(&w) == PlaneTest::ForceClosure,
            plane_test_by_pairs(&w) == PlaneTest::ForceClosure
        );
    }

    #[test]
    fn a_wrench_that_is_not_finite_is_never_force_closure() {
        // Beside a force-closure set of 6 to 15 wrenches (the sign test, the pivot
        // test and the pair loop), a NaN or infinite wrench anywhere.
        let mut next = signed_uniform(23u64);
        for case in 0..300 {
            let mut pts = octahedron();
            pts.extend((0..case % 10).map(|_| v(next(), next(), next())));
            assert!(is_force_closure(&pts), "case {case}");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for at in [0, pts.len() / 2, pts.len()] {
                    let mut with = pts.clone();
                    with.insert(at, v(bad, 0.0, 0.0));
                    assert!(!is_force_closure(&with), "case {case}: {bad} at {at}");
                    assert_eq!(epsilon(&with), 0.0, "case {case}: {bad} at {at}");
                }
            }
        }
    }

    #[test]
    fn tiny_friction_is_decided_relative_to_the_cones_not_absolutely() {
        // The unit square pinched at (0.5, 0) and (0.5, 1) is force closure for every
        // mu > 0 with epsilon = mu / sqrt(3); the triple products of a cone's two edges
        // are ~mu^2, which an absolute 1e-12 |w|^3 tolerance took for 0 below 1e-6.
        // The equilateral triangle's midpoints (torques of the normals not 0) and an
        // off-centre opposed pair on a rotated rectangle likewise: epsilon is linear
        // in mu for small mu, so epsilon(mu) / mu is that at mu = 1e-3.
        use crate::grasp::contact::contacts_at_points;
        use crate::grasp::wrench::primitive_wrenches;
        use crate::test_support::rectangle;
        use crate::Polygon;
        let h = 3f64.sqrt() / 2.0;
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        let rot = |x: f64, y: f64| [c * x - s * y + 5.0, s * x + c * y - 2.0];
        let cases: [(Polygon, Vec<[f64; 2]>); 3] = [
            (rectangle(1.0, 1.0), vec![[0.5, 0.0], [0.5, 1.0]]),
            (
                Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap(),
                vec![[0.5, 0.0], [0.75, h / 2.0], [0.25, h / 2.0]],
            ),
            (
                Polygon::new(&[rot(0., 0.), rot(3., 0.), rot(3., 1.), rot(0., 1.)]).unwrap(),
                vec![rot(0.7, 0.0), rot(0.7, 1.0)],
            ),
        ];
        for (polygon, points) in &cases {
            let cs = contacts_at_points(polygon, points).unwrap();
            let reference = epsilon(&primitive_wrenches(polygon, &cs, 1e-3)) / 1e-3;
            for mu in [1e-6, 1e-7, 1e-9, 1e-10] {
                let w = primitive_wrenches(polygon, &cs, mu);
                assert!(is_force_closure(&w), "{points:?} at mu = {mu}");
                let e = epsilon(&w) / mu;
                assert!(
                    (e / reference - 1.0).abs() < 1e-3,
                    "{points:?} at {mu}: {e} vs {reference}"
                );
            }
            // And never at mu = 0.
            assert!(!is_force_closure(&primitive_wrenches(polygon, &cs, 0.0)));
        }
        let (square, pinch) = (&cases[0].0, &cases[0].1);
        let w = primitive_wrenches(square, &contacts_at_points(square, pinch).unwrap(), 1e-9);
        assert!((epsilon(&w) - 1e-9 / 3f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn small_wrenches_beside_a_huge_one_keep_epsilon_positive_found_by_fuzzing() {
        // Force closure by the pair-plane test; a small triple beside a wrench 2e6
        // times larger used to be taken for a facet through the origin (epsilon 0).
        let w: Vec<_> = [
            [0.0, -1.0676880082475604, 0.0],
            [0.311139485510348, 0.0, 3.11139485510348e-14],
            [0.0, 0.0, -2451151.007690664],
            [0.0, 1.1516484402595586, 0.8604437861868874],
            [-0.8410158461069502, 0.0, -8.410158461069502e-14],
        ]
        .iter()
        .map(|x| Vector3::from(*x))
        .collect();
        assert!(is_force_closure(&w));
        let eps = epsilon(&w);
        // Positive, and at most the hull's extent along +x (the largest x is w1's
        // 0.311...: a ball of radius r around the origin reaches x = r).
        assert!(eps > 0.0 && eps <= 0.311139485510348, "{eps}");
    }
}
