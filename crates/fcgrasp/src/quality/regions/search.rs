//! The searches for the critical values of contact regions: among the roots of the corners' triple products, or by bisection.

use nalgebra::Vector3;

/// Bisection steps at most (each halves a bracket of doubles; 1100 reach any
/// double's resolution from any start).
const MAX_BISECTIONS: usize = 1100;

/// The largest `x` in `[good, bad]` with `holds(x)`, given `holds(good)` and not
/// `holds(bad)`, for `holds` monotone (true then false): `(certified, critical)`,
/// the last `x` where it held and the first where it failed, adjacent to the
/// resolution of doubles.
pub(super) fn bisect(
    mut good: f64,
    mut bad: f64,
    mut holds: impl FnMut(f64) -> bool,
) -> (f64, f64) {
    for _ in 0..MAX_BISECTIONS {
        let mid = good + (bad - good) / 2.0;
        if !(mid > good && mid < bad) {
            break;
        }
        if holds(mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    (good, bad)
}

/// Up to this many wrenches (4 fingers with friction) the critical values are found
/// from the roots of the triple products ([`search_roots`]); above it by bisection
/// alone (the triples grow as the cube of the wrenches).
pub(super) const ROOT_SEARCH_LIMIT: usize = 8;

/// A root of the triple products is confirmed by testing this fraction of itself
/// either side of it: a tenth of [`REGION_BACKOFF`](super::REGION_BACKOFF), far enough from the root that
/// the sign tests are clear of their rounding guard (and so fast).
const ROOT_CONFIRMATION: f64 = 1e-7;

/// Appends the roots in `(x0, x1)` of the triple products `(w_a x w_b) . w_c` of
/// wrenches that are affine in `x` between `w0` (at `x0`) and `w1` (at `x1`).
///
/// Only the torques move (the forces stay on their edges), and a triple product is
/// linear in the three torques, so it is affine in `x` and has at most one root,
/// where its values at the two ends change sign.
pub(super) fn push_triple_roots(
    w0: &[Vector3<f64>],
    w1: &[Vector3<f64>],
    x0: f64,
    x1: f64,
    out: &mut Vec<f64>,
) {
    let m = w0.len().min(w1.len());
    for a in 0..m {
        for b in a + 1..m {
            let (c0, c1) = (w0[a].cross(&w0[b]), w1[a].cross(&w1[b]));
            for c in b + 1..m {
                let (d0, d1) = (c0.dot(&w0[c]), c1.dot(&w1[c]));
                if (d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0) {
                    out.push(x0 + (x1 - x0) * (d0 / (d0 - d1)));
                }
            }
        }
    }
}

/// The largest `x` in `[0, full]` with `holds(x)`, as [`bisect`], given every value
/// where `holds` may change (the roots of the triple products, whose signs decide
/// force closure) in `candidates`. Between two neighbouring candidates `holds` is
/// constant, so a binary search over the gaps' midpoints finds the candidate where it
/// turns false; the tests [`ROOT_CONFIRMATION`] of `offset + root` either side of it
/// confirm it (`offset + x` is the distance from the nominal contact that the
/// back-off is measured in), and where they do not (a root the tolerance of the test
/// moves, or rounding) the bracket of the two midpoints is bisected.
pub(super) fn search_roots(
    full: f64,
    offset: f64,
    candidates: &mut Vec<f64>,
    mut holds: impl FnMut(f64) -> bool,
) -> (f64, f64) {
    candidates.retain(|&c| c > 0.0 && c < full);
    candidates.sort_unstable_by(f64::total_cmp);
    candidates.dedup();
    let n = candidates.len();
    // The points 0, the candidates, full; gap `j` lies between points `j` and `j + 1`.
    let point = |j: usize| match j {
        0 => 0.0,
        j if j <= n => candidates[j - 1],
        _ => full,
    };
    let middle = |j: usize| point(j) + (point(j + 1) - point(j)) / 2.0;
    // Gaps below `lo` hold, gaps from `hi` on fail (gap n + 1 stands for `full`).
    let (mut lo, mut hi) = (0usize, n + 1);
    while lo < hi {
        let j = lo + (hi - lo) / 2;
        if holds(middle(j)) {
            lo = j + 1;
        } else {
            hi = j;
        }
    }
    let good = if lo == 0 { 0.0 } else { middle(lo - 1) };
    let bad = if lo > n { full } else { middle(lo) };
    if (1..=n).contains(&lo) {
        let root = candidates[lo - 1];
        let step = ROOT_CONFIRMATION * (offset + root);
        let (below, above) = ((root - step).max(0.0), root + step);
        if (below == 0.0 || holds(below)) && !holds(above) {
            // The test turns false within (below, above]: at the root, exactly.
            return (below, root);
        }
    }
    bisect(good, bad, holds)
}
