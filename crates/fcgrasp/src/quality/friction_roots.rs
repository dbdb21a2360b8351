//! Where equilibrium can begin as the friction grows: the roots in `mu` of the cone wrenches' triple products.
//!
//! Each primitive wrench of a contact is `N + mu T` or `N - mu T` (its normal and
//! tangent wrenches), affine in `mu`, so the triple product of any three of them is a
//! cubic in `mu`. The wrench hull moves continuously with `mu`, and the origin can
//! only enter it where it meets the hull's boundary: on a facet or an edge, whose
//! wrenches are then coplanar with the origin, i.e. a root of some triple product
//! where it changes sign. [`required_friction_by_roots`] binary-searches the sorted
//! roots with the equilibrium test instead of bisecting `mu` itself: about `log2`
//! of the number of roots tests instead of about 45.

use nalgebra::Vector3;

/// Newton steps (each kept inside its bracket, else a bisection) before a root is
/// taken as found; far more than a simple root of a cubic needs.
const ROOT_STEPS: usize = 100;

/// The cubic `c[0] + c[1] x + c[2] x^2 + c[3] x^3` and its derivative at `x`.
#[inline(always)]
fn cubic_at(c: &[f64; 4], x: f64) -> (f64, f64) {
    let value = ((c[3] * x + c[2]) * x + c[1]) * x + c[0];
    let slope = (3.0 * c[3] * x + 2.0 * c[2]) * x + c[1];
    (value, slope)
}

/// The roots of `a x^2 + b x + c` (real, any order), without the cancellation of
/// the textbook formula.
fn quadratic_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return [(b != 0.0).then(|| -c / b), None];
    }
    let discriminant = b * b - 4.0 * a * c;
    if !(discriminant >= 0.0) {
        return [None, None];
    }
    let q = -0.5 * (b + b.signum() * discriminant.sqrt());
    if q == 0.0 {
        return [Some(0.0), None];
    }
    [Some(q / a), Some(c / q)]
}

/// Every root in `[low, high]` of the cubic `c` where it changes sign (or is exactly
/// 0 at a piece's end), pushed to `out`: the cubic is monotone between the roots of
/// its derivative, and each piece whose ends differ in sign holds one root, found by
/// Newton's method kept inside the piece.
fn sign_changes(c: [f64; 4], low: f64, high: f64, out: &mut Vec<f64>) {
    let size = c.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(size > 0.0 && c.iter().all(|x| x.is_finite())) {
        return;
    }
    let c = c.map(|x| x / size);
    let mut ends = [low, high, high, high];
    let mut count = 1;
    for x in quadratic_roots(3.0 * c[3], 2.0 * c[2], c[1])
        .into_iter()
        .flatten()
    {
        if x > low && x < high {
            ends[count] = x;
            count += 1;
        }
    }
    ends[count] = high;
    ends[1..count].sort_unstable_by(f64::total_cmp);
    for piece in ends[..=count].windows(2) {
        let (mut a, mut b) = (piece[0], piece[1]);
        let (mut fa, fb) = (cubic_at(&c, a).0, cubic_at(&c, b).0);
        if fa == 0.0 {
            out.push(a);
            continue;
        }
        if fb == 0.0 {
            out.push(b);
            continue;
        }
        if fa.signum() == fb.signum() {
            continue;
        }
        let mut x = 0.5 * (a + b);
        for _ in 0..ROOT_STEPS {
            let (fx, slope) = cubic_at(&c, x);
            if fx == 0.0 {
                break;
            }
            if fx.signum() == fa.signum() {
                (a, fa) = (x, fx);
            } else {
                b = x;
            }
            let newton = x - fx / slope;
            let next = if newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
            if next == x || b - a <= 4.0 * f64::EPSILON * b.abs() {
                x = next;
                break;
            }
            x = next;
        }
        out.push(x);
    }
}

/// The triple product of three wrenches.
#[inline(always)]
fn det(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    a.cross(b).dot(c)
}

/// The roots in `(0, high]` of every triple product of the cone wrenches
/// `N_i +- mu T_i` (`pairs` holds each contact's `(N_i, T_i)`), sorted, without
/// repeats.
pub(super) fn friction_roots(pairs: &[(Vector3<f64>, Vector3<f64>)], high: f64) -> Vec<f64> {
    // Each cone edge as (N, sign * T).
    let edges: Vec<(Vector3<f64>, Vector3<f64>)> =
        pairs.iter().flat_map(|&(n, t)| [(n, t), (n, -t)]).collect();
    let mut roots = Vec::new();
    for a in 0..edges.len() {
        for b in a + 1..edges.len() {
            for c in b + 1..edges.len() {
                let ((na, ta), (nb, tb), (nc, tc)) = (&edges[a], &edges[b], &edges[c]);
                let coefficients = [
                    det(na, nb, nc),
                    det(ta, nb, nc) + det(na, tb, nc) + det(na, nb, tc),
                    det(ta, tb, nc) + det(ta, nb, tc) + det(na, tb, tc),
                    det(ta, tb, tc),
                ];
                sign_changes(coefficients, 0.0, high, &mut roots);
            }
        }
    }
    roots.retain(|&x| x > 0.0 && x <= high);
    roots.sort_unstable_by(f64::total_cmp);
    roots.dedup();
    roots
}

/// The least `mu` in `(0, high]` at which `holds`, searched among `roots` (sorted):
/// the first root at which it holds, confirmed by its failing `1e-7` (relative, or
/// `1e-10` absolute where that is more) below that root; `None` when it does not fail there (the test is not sharp at
/// the root, or no root is where it starts: the caller bisects). `holds` is
/// monotone in `mu` and false at 0.
///
/// Equilibrium begins exactly at a root, and the equilibrium test, within its
/// tolerance, a little below it; the root is reported.
pub(super) fn required_friction_by_roots(
    roots: &[f64],
    high: f64,
    holds: &mut impl FnMut(f64) -> bool,
) -> Option<f64> {
    let (mut lo, mut hi) = (0usize, roots.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        if holds(roots[mid]) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let root = *roots.get(lo)?;
    let below = (root - (SHARPNESS * root).max(SHARPNESS_ABSOLUTE)).max(0.0);
    (root <= high && !holds(below)).then_some(root)
}

/// How far below a root (relative) the equilibrium test must fail for the root to
/// be taken as the least friction.
const SHARPNESS: f64 = 1e-7;

/// The same, absolute: the test's tolerance (a distance of `1e-12` of the wrenches)
/// lets it hold about that far below the root in `mu` itself, which at tiny friction
/// is more than [`SHARPNESS`] of it.
const SHARPNESS_ABSOLUTE: f64 = 1e-10;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_changes_of_cubics_with_known_roots() {
        // (x - 1)(x - 2)(x - 3), a double root that does not change sign, a cubic
        // that is a line, and roots at very different scales.
        let mut out = Vec::new();
        sign_changes([-6.0, 11.0, -6.0, 1.0], 0.0, 10.0, &mut out);
        assert_eq!(out.len(), 3);
        for (x, want) in out.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - want).abs() < 1e-14, "{out:?}");
        }
        out.clear();
        // (x - 1)^2 (x - 5): 5 changes sign; rounding may show the double root as
        // two close ones (harmless: they are only candidates).
        sign_changes([-5.0, 11.0, -7.0, 1.0], 0.0, 10.0, &mut out);
        let (near_five, near_one): (Vec<f64>, Vec<f64>) = out.iter().partition(|&&x| x > 3.0);
        assert!(
            near_five.len() == 1 && (near_five[0] - 5.0).abs() < 1e-13,
            "{out:?}"
        );
        assert!(near_one.iter().all(|x| (x - 1.0).abs() < 1e-7), "{out:?}");
        out.clear();
        sign_changes([-3.0, 2.0, 0.0, 0.0], 0.0, 10.0, &mut out);
        assert!(out.len() == 1 && (out[0] - 1.5).abs() < 1e-15, "{out:?}");
        out.clear();
        // (x - 1e-4)(x - 1)(x - 1e5), outside (0, 10] the last.
        let (r1, r2, r3) = (1e-4, 1.0, 1e5);
        let c = [
            -r1 * r2 * r3,
            r1 * r2 + r1 * r3 + r2 * r3,
            -(r1 + r2 + r3),
            1.0,
        ];
        sign_changes(c, 0.0, 10.0, &mut out);
        assert_eq!(out.len(), 2, "{out:?}");
        assert!(
            (out[0] / r1 - 1.0).abs() < 1e-12 && (out[1] - r2).abs() < 1e-12,
            "{out:?}"
        );
        out.clear();
        sign_changes([0.0; 4], 0.0, 10.0, &mut out);
        assert!(out.is_empty());
    }
}
