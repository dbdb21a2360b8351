//! Required friction: the two-finger cone rule, the bisection on the equilibrium test and the equilibrium forces.

use super::friction_roots::{friction_roots, required_friction_by_roots};
use super::simplex;
use crate::closure::{self, is_equilibrium};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::grasp::wrench::{
    cone_edges, cones_per_contact, normal_and_tangent_wrenches, WrenchFrame,
};
use nalgebra::{Vector2, Vector3};

/// A grasp that needs more friction than this is reported as needing infinite friction.
pub const MAX_REQUIRED_FRICTION: f64 = 1e6;

/// Primitive wrenches of the contacts' cones at friction `mu`, scaled by `1 / max(1, mu)`
/// (a positive scaling, which keeps membership of the origin and bounds the numbers).
fn cone_wrenches(pairs: &[(Vector3<f64>, Vector3<f64>)], mu: f64, out: &mut Vec<Vector3<f64>>) {
    out.clear();
    let scale = 1.0 / mu.max(1.0);
    for (n, t) in pairs {
        // At mu = 0 the scale is 1: `n * 1.0` is `n`.
        cone_edges(*n, *t, mu, |w| out.push(w * scale));
    }
}
/// The least friction coefficient at which the contacts admit an equilibrium, and the
/// equilibrium forces there (normal components summing to 1).
///
/// For two contacts, from the two-finger cone rule (docs/conventions.md §3: both forces lie on the
/// line through the contacts, so each contact needs the friction `tan` of the angle
/// between its normal and that line), which is exact at any friction. With 3 to 5
/// contacts it is a root of one of the cone wrenches' triple products (each is a
/// cubic in `mu`, and equilibrium can only begin where one of them changes sign):
/// the first root, in increasing order, at which the equilibrium test holds, kept
/// where the test fails `1e-7` (relative; `1e-10` absolute where more) below it, so
/// exact to the root's rounding. Otherwise (more contacts, or a test not that sharp
/// at the root) a bisection on `mu` to a relative precision of about 1e-13 of the
/// equilibrium test. Above about 1e2 the cone wrenches become nearly coplanar and
/// the tolerant test is no longer monotone in `mu`: the bisection's answer can then
/// be off by about 1e-5 (relative) either way, and more at higher friction (a few
/// per cent at 1e5). `inf` and `None` beyond [`MAX_REQUIRED_FRICTION`].
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, quality::required_friction, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // Bottom at x = 0.25, top at x = 0.75: the line between them leans by atan(0.5).
/// let cs = contacts_at_points(&square, &[[0.25, 0.0], [0.75, 1.0]]).unwrap();
/// let (mu_star, forces) = required_friction(&square, &cs);
/// assert!((mu_star - 0.5).abs() < 1e-9);
/// assert!(forces.is_some());
/// ```
pub fn required_friction(
    polygon: &Polygon,
    contacts: &[Contact],
) -> (f64, Option<Vec<Vector2<f64>>>) {
    let frame = WrenchFrame::of(polygon);
    let pairs = normal_and_tangent_wrenches(&frame, contacts);
    let mut buf = Vec::with_capacity(2 * contacts.len());
    let mut holds = |mu: f64| {
        cone_wrenches(&pairs, mu, &mut buf);
        is_equilibrium(&buf)
    };
    if contacts.len() < 2 {
        return (f64::INFINITY, None);
    }
    let two_finger = if contacts.len() == 2 {
        two_finger_friction(&contacts[0], &contacts[1], polygon.rho())
    } else {
        None
    };
    let mu_star = if holds(0.0) {
        0.0
    } else if let Some(rule) = two_finger.filter(|&mu| mu > 0.0) {
        if !(rule <= MAX_REQUIRED_FRICTION) {
            return (f64::INFINITY, None);
        }
        // The rule is exact; the equilibrium test must agree at it (its tolerance
        // admits the rounding of the rule, or a hair above it).
        match [0.0, 1e-15, 1e-13, 1e-11]
            .iter()
            .map(|nudge| (rule * (1.0 + nudge)).min(MAX_REQUIRED_FRICTION))
            .find(|&mu| holds(mu))
        {
            Some(mu) => mu,
            None => bisect_required_friction(&mut holds),
        }
    } else {
        let roots = friction_roots(&pairs, MAX_REQUIRED_FRICTION);
        required_friction_by_roots(&roots, MAX_REQUIRED_FRICTION, &mut holds)
            .unwrap_or_else(|| bisect_required_friction(&mut holds))
    };
    if !mu_star.is_finite() {
        return (f64::INFINITY, None);
    }
    (mu_star, Some(equilibrium_forces(&pairs, contacts, mu_star)))
}

/// The equilibrium forces at the given friction `mu` that press every finger most
/// (`grip_forces` of docs/conventions.md §3): the same rule as the forces at the
/// required friction, the smallest finger's normal force maximised with normal
/// components summing to 1, but with every cone at `mu`. `None` without an
/// equilibrium at `mu` (and for a single finger). For a force-closure grasp every
/// finger then presses: the origin is interior to the wrench hull, so some
/// equilibrium has every weight positive.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, quality::grip_forces, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // Two fingers squeezing across and a third on the side: all three can press.
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0], [1.0, 0.5]]).unwrap();
/// let f = grip_forces(&square, &cs, 0.5).unwrap();
/// assert!(f.iter().zip(&cs).all(|(f, c)| f.dot(&c.normal) > 0.1));
/// assert!(grip_forces(&square, &cs[2..], 0.5).is_none());
/// ```
pub fn grip_forces(polygon: &Polygon, contacts: &[Contact], mu: f64) -> Option<Vec<Vector2<f64>>> {
    if contacts.len() < 2 || !(mu >= 0.0 && mu.is_finite()) {
        return None;
    }
    let frame = WrenchFrame::of(polygon);
    let pairs = normal_and_tangent_wrenches(&frame, contacts);
    let mut w = Vec::with_capacity(2 * contacts.len());
    cone_wrenches(&pairs, mu, &mut w);
    if !is_equilibrium(&w) {
        return None;
    }
    Some(equilibrium_forces(&pairs, contacts, mu))
}

/// The two-finger cone rule: the least friction at which contacts `a` and `b` hold
/// each other in equilibrium. The two forces are opposite and on the line through
/// the contacts (direction `d`); both have a positive normal component, squeezing or
/// spreading, exactly when `d . n_a` and `d . n_b` have opposite signs, and then each
/// contact needs `|d x n| / |d . n|`, the `tan` of the angle between its normal and
/// the line; otherwise no friction suffices (infinite). `None` for contacts less
/// than `1e-9 rho` apart, whose line is not determined.
fn two_finger_friction(a: &Contact, b: &Contact, rho: f64) -> Option<f64> {
    let d = b.point - a.point;
    if !(d.norm() > 1e-9 * rho) {
        return None;
    }
    let (along_a, along_b) = (d.dot(&a.normal), d.dot(&b.normal));
    if !(along_a * along_b < 0.0) {
        return Some(f64::INFINITY);
    }
    let need = |normal: Vector2<f64>, along: f64| d.perp(&normal).abs() / along.abs();
    Some(need(a.normal, along_a).max(need(b.normal, along_b)))
}

/// [`required_friction`]'s bisection: the least `mu` at which `holds`, to about 1e-13
/// relative, or infinity beyond [`MAX_REQUIRED_FRICTION`] (`holds(0)` is false).
fn bisect_required_friction(holds: &mut impl FnMut(f64) -> bool) -> f64 {
    let mut hi = 1.0;
    while !holds(hi) {
        if hi >= MAX_REQUIRED_FRICTION {
            return f64::INFINITY;
        }
        hi = (hi * 2.0).min(MAX_REQUIRED_FRICTION);
    }
    let mut lo = if hi > 1.0 { hi / 2.0 } else { 0.0 };
    for _ in 0..200 {
        if hi - lo <= 1e-13 * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if holds(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The equilibrium forces at `mu` that press every finger most: among the weights
/// `lambda >= 0` of the primitive wrenches with `W lambda = 0` and normal components
/// summing to 1 (each cone edge has normal component 1), the one maximising the
/// smallest finger's normal force `lambda_2i + lambda_2i+1` (docs/conventions.md §3),
/// by [`simplex::minimize`]. When the linear program fails (an equilibrium only within
/// the tolerance), the weights of the point of `conv(W)` nearest the origin.
fn equilibrium_forces(
    pairs: &[(Vector3<f64>, Vector3<f64>)],
    contacts: &[Contact],
    mu: f64,
) -> Vec<Vector2<f64>> {
    let mut w = Vec::with_capacity(2 * pairs.len());
    cone_wrenches(pairs, mu, &mut w);
    let per_finger = cones_per_contact(mu);
    let weights =
        pressing_weights(&w, per_finger).unwrap_or_else(|| closure::min_norm_point(&w).weights);
    contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            if mu > 0.0 {
                let (a, b) = (weights[2 * i], weights[2 * i + 1]);
                c.normal * (a + b) + c.tangent * (mu * (a - b))
            } else {
                c.normal * weights[i]
            }
        })
        .collect()
}

/// The linear program of [`equilibrium_forces`]: variables `lambda` (one per wrench,
/// `per_finger` per finger), the smallest normal force `s` and one surplus per
/// finger; `None` when it fails or its answer does not balance to within 1e-9.
fn pressing_weights(w: &[Vector3<f64>], per_finger: usize) -> Option<Vec<f64>> {
    let (m, k) = (w.len(), w.len() / per_finger);
    let n = m + 1 + k;
    let mut a = Vec::with_capacity(4 + k);
    let mut b = Vec::with_capacity(4 + k);
    for axis in 0..3 {
        let mut row = vec![0.0; n];
        for (slot, x) in row.iter_mut().zip(w) {
            *slot = x[axis];
        }
        a.push(row);
        b.push(0.0);
    }
    let mut total = vec![0.0; n];
    total[..m].iter_mut().for_each(|x| *x = 1.0);
    a.push(total);
    b.push(1.0);
    for finger in 0..k {
        let mut row = vec![0.0; n];
        row[finger * per_finger..(finger + 1) * per_finger]
            .iter_mut()
            .for_each(|x| *x = 1.0);
        row[m] = -1.0;
        row[m + 1 + finger] = -1.0;
        a.push(row);
        b.push(0.0);
    }
    let mut c = vec![0.0; n];
    c[m] = -1.0;
    let x = simplex::minimize(&a, &b, &c)?;
    let mut weights = x[..m].to_vec();
    let sum: f64 = weights.iter().sum();
    if !(sum > 0.5) {
        return None;
    }
    weights.iter_mut().for_each(|x| *x /= sum);
    let residual = w
        .iter()
        .zip(&weights)
        .fold(Vector3::zeros(), |acc, (x, l)| acc + x * *l);
    (residual.norm() <= 1e-9).then_some(weights)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::grasp::contact::contacts_at_points;
    use crate::grasp::wrench::primitive_wrenches;

    #[test]
    fn required_friction_of_a_sliver_just_below_the_cap_is_finite() {
        // A 1e6 x 1 sliver; contacts at x = 1e5 (bottom) and 6.3e5 (top): the segment
        // leans by 5.3e5, the friction it needs.
        let p = Polygon::new(&[[0.0, 0.0], [1e6, 0.0], [1e6, 1.0], [0.0, 1.0]]).unwrap();
        let cs = contacts_at_points(&p, &[[1e5, 0.0], [6.3e5, 1.0]]).unwrap();
        // At such friction the cone wrenches are nearly coplanar and the equilibrium
        // test is only resolved to a few per cent of mu; here it stays above the true
        // value, and it must not give up at 2^19.
        let (mu, _) = required_friction(&p, &cs);
        assert!((5.3e5 * (1.0 - 1e-6)..1e6).contains(&mu), "{mu}");
    }

    #[test]
    fn two_fingers_at_high_friction_are_exact_wherever_the_polygon_is() {
        // A 1 x 1e-4 strip, contacts at x = 0.1 (bottom) and 0.9 (top): the segment
        // leans by 0.8 over 1e-4, so mu* = 8000 by hand. The bisection resolved such
        // grazing lines only to ~1e-6, and differently after a translation (found by
        // the Hypothesis invariance test); the two-finger rule is exact.
        let h = 1e-4;
        for (dx, dy) in [(0.0, 0.0), (0.0, 1.0), (3.0, -2.0), (-1e3, 7.0)] {
            let v = [[0.0, 0.0], [1.0, 0.0], [1.0, h], [0.0, h]].map(|[x, y]| [x + dx, y + dy]);
            let p = Polygon::new(&v).unwrap();
            let cs = contacts_at_points(&p, &[[0.1 + dx, dy], [0.9 + dx, h + dy]]).unwrap();
            let (mu, forces) = required_friction(&p, &cs);
            assert!(
                (mu / (0.8 / h) - 1.0).abs() < 1e-9,
                "shift ({dx}, {dy}): {mu}"
            );
            // And the equilibrium holds there: opposite forces along the segment.
            let f = forces.unwrap();
            assert!((f[0] + f[1]).norm() < 1e-9 * f[0].norm(), "{f:?}");
            let w = primitive_wrenches(&p, &cs, mu);
            assert!(is_equilibrium(&w));
        }
    }

    #[test]
    fn of_several_equilibria_the_one_pressing_every_finger_most_is_reported() {
        // Four frictionless fingers at the square's edge midpoints: every
        // lambda (a, b, a, b), a + b = 1/2, balances; the smallest normal force is
        // largest at 1/4 each (Wolfe's nearest point may leave a pair at 0).
        let sq = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let mids = [[0.5, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 0.5]];
        let cs = contacts_at_points(&sq, &mids).unwrap();
        let (mu, forces) = required_friction(&sq, &cs);
        assert_eq!(mu, 0.0);
        for (f, c) in forces.unwrap().iter().zip(&cs) {
            assert!((f.dot(&c.normal) - 0.25).abs() < 1e-12, "{f:?}");
        }
        // Two opposed fingers and a third whose normal nothing can balance: it
        // carries nothing, the pair 1/2 each.
        let cs = contacts_at_points(&sq, &[[0.5, 0.0], [0.5, 1.0], [1.0, 0.3]]).unwrap();
        let f = required_friction(&sq, &cs).1.unwrap();
        assert!(
            (f[0].y - 0.5).abs() < 1e-12 && (f[1].y + 0.5).abs() < 1e-12 && f[2].norm() < 1e-12
        );
    }

    #[test]
    fn the_least_friction_at_a_root_is_that_of_the_bisection() {
        // 3 to 5 fingers at random on a square, a rotated L and a regular 7-gon, and
        // symmetric grasps: the root search and the plain bisection on the
        // equilibrium test agree to 2e-7 (relative, the root's confirmation), and the
        // root search (not its fallback) decides most of them.
        use crate::test_support::{regular, signed_uniform};
        use crate::Contact;
        let (c, s) = (0.4f64.cos(), 0.4f64.sin());
        let rot = |x: f64, y: f64| [c * x - s * y + 3.0, s * x + c * y - 1.0];
        let l =
            [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)].map(|(x, y)| rot(x, y));
        let polygons = [
            Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap(),
            Polygon::new(&l).unwrap(),
            regular(7),
        ];
        let mut next = signed_uniform(29u64);
        let (mut finite, mut by_roots) = (0, 0);
        for case in 0..600 {
            let polygon = &polygons[case % 3];
            let n = polygon.n_edges();
            let k = 3 + case % 3;
            let cs: Vec<_> = (0..k)
                .map(|f| {
                    let (edge, t) = if case % 10 == 0 {
                        (f * n / k, 0.5)
                    } else {
                        (
                            (next().abs() * n as f64) as usize % n,
                            0.05 + 0.9 * next().abs(),
                        )
                    };
                    Contact::on_edge(polygon, edge, t).unwrap()
                })
                .collect();
            let frame = WrenchFrame::of(polygon);
            let pairs = normal_and_tangent_wrenches(&frame, &cs);
            let mut buf = Vec::new();
            let mut holds = |mu: f64| {
                cone_wrenches(&pairs, mu, &mut buf);
                is_equilibrium(&buf)
            };
            if holds(0.0) {
                continue;
            }
            let bisected = bisect_required_friction(&mut holds);
            let roots = friction_roots(&pairs, MAX_REQUIRED_FRICTION);
            let rooted = required_friction_by_roots(&roots, MAX_REQUIRED_FRICTION, &mut holds);
            let (mu, _) = required_friction(polygon, &cs);
            if bisected.is_finite() {
                finite += 1;
                by_roots += usize::from(rooted.is_some());
                // The root is where equilibrium begins exactly; the bisection finds
                // where the tolerant test starts to hold, a little below on these
                // parts (near-coplanar wrenches, at friction above about 1e2, can
                // put it either side).
                assert!(
                    (mu - bisected).abs() <= 2e-7 * bisected + 1e-10,
                    "case {case}: {mu} vs {bisected}"
                );
                // Never below where the test first holds.
                assert!(holds(mu), "case {case}");
            } else {
                assert_eq!(mu, f64::INFINITY, "case {case}");
            }
        }
        assert!(finite > 300, "only {finite} finite");
        assert!(
            by_roots * 100 >= finite * 95,
            "roots decided {by_roots} of {finite}"
        );
    }

    #[test]
    fn two_fingers_whose_line_leaves_a_contact_never_balance() {
        // Both contacts on the bottom edge of a square: the line between them is
        // tangent to both, so no friction below 90 degrees holds them.
        let sq = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let cs = contacts_at_points(&sq, &[[0.2, 0.0], [0.7, 0.0]]).unwrap();
        assert_eq!(required_friction(&sq, &cs), (f64::INFINITY, None));
    }

    #[test]
    fn nearly_parallel_pair_of_two_fingers_on_one_edge_does_not_hide_a_separating_plane() {
        // Two fingers on one edge of a rotated square at huge friction: all normal
        // parts point the same way, so no closure (found by the SciPy cross-check).
        let (c, s) = (0.5f64.cos(), 0.5f64.sin());
        let rot = |x: f64, y: f64| [c * x - s * y, s * x + c * y];
        let sq = Polygon::new(&[rot(0., 0.), rot(1., 0.), rot(1., 1.), rot(0., 1.)]).unwrap();
        let cs = contacts_at_points(&sq, &[rot(0.3, 0.), rot(0.6, 0.)]).unwrap();
        for mu in [0.3, 1e3, 524288.0] {
            let w = primitive_wrenches(&sq, &cs, mu);
            assert!(!closure::is_force_closure(&w), "mu = {mu}");
            assert_eq!(closure::epsilon(&w), 0.0);
        }
        assert_eq!(required_friction(&sq, &cs).0, f64::INFINITY);
    }
}
