//! The pair-plane test of force closure with the tolerances, and the separation bound of its witness plane.

use nalgebra::Vector3;

/// Relative tolerance under which a wrench counts as lying on a plane through the
/// origin. A grasp is force closure only if the origin is interior by more than this.
pub const PLANE_TOLERANCE: f64 = 1e-12;

/// A bound, relative to the magnitudes of the products, on the rounding of a side
/// `(a x b) . x` (a few units in the last place, with a wide margin).
const ROUNDING: f64 = 1e-14;

/// The cross product of the absolute values: `|(a x b)_k|` and its rounding are at
/// most `abs_cross(a, b)_k` and a few units in its last place.
fn abs_cross(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let (a, b) = (a.abs(), b.abs());
    Vector3::new(
        a.y * b.z + a.z * b.y,
        a.z * b.x + a.x * b.z,
        a.x * b.y + a.y * b.x,
    )
}

/// The plane through the wrenches `a`, `b`, `c`: its normal (not normalised) as the
/// cross product of two edges, the offset `h = normal . base` and the two edges.
///
/// The edges are the two that meet opposite the longest: in a thin triple (the cone
/// edges of two opposed contacts at tiny friction, `|b - a| ~ mu`, `c ~ -a`) the
/// cross product of the two long edges cancels to `~mu` from terms of size 1 and
/// loses its direction, while a short edge times a long one keeps it.
#[inline(always)]
pub(super) fn facet_plane(
    a: Vector3<f64>,
    b: Vector3<f64>,
    c: Vector3<f64>,
) -> (Vector3<f64>, f64, Vector3<f64>, Vector3<f64>) {
    let (ab, bc, ca) = (
        (b - a).norm_squared(),
        (c - b).norm_squared(),
        (a - c).norm_squared(),
    );
    // The same plane (and the same orientation of its normal) from each base.
    let (base, e1, e2) = if bc >= ab && bc >= ca {
        (a, b - a, c - a)
    } else if ca >= ab {
        (b, c - b, a - b)
    } else {
        (c, a - c, b - c)
    };
    let normal = e1.cross(&e2);
    (normal, normal.dot(&base), e1, e2)
}

/// What the pair-plane test found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum PlaneTest {
    /// Every independent pair's plane has wrenches strictly on both sides.
    ForceClosure,
    /// The plane of `pair` has every wrench on its `side` (`1.0` or `-1.0` times the
    /// normal `w_i x w_j`), some strictly: a witness that is not force closure.
    Separated { pair: (usize, usize), side: f64 },
    /// Not force closure for another reason: fewer than 4 wrenches, no independent
    /// pair, or a plane with every wrench on it.
    Flat,
}

/// The pair-plane test of at least 4 wrenches by trying the plane of each pair in turn,
/// with the tolerances.
pub(super) fn plane_test_by_pairs(w: &[Vector3<f64>]) -> PlaneTest {
    with_norms(w, |norms| plane_test_by_pairs_with(w, norms))
}

/// `f` of the wrenches' norms, kept on the stack for up to 32 wrenches.
#[inline(always)]
pub(super) fn with_norms<R>(w: &[Vector3<f64>], f: impl FnOnce(&[f64]) -> R) -> R {
    let mut stack = [0.0f64; 32];
    if w.len() <= stack.len() {
        for (slot, x) in stack.iter_mut().zip(w) {
            *slot = x.norm();
        }
        f(&stack[..w.len()])
    } else {
        f(&w.iter().map(|x| x.norm()).collect::<Vec<_>>())
    }
}

/// [`plane_test_by_pairs`] given the wrenches' norms.
pub(super) fn plane_test_by_pairs_with(w: &[Vector3<f64>], norms: &[f64]) -> PlaneTest {
    let m = w.len();
    if !norms.iter().all(|x| x.is_finite()) {
        // A wrench that is not finite proves nothing (an infinite one would count
        // every plane as having wrenches on both sides).
        return PlaneTest::Flat;
    }
    let scale = norms.iter().copied().fold(0.0, f64::max);
    if !(scale > 1e-20 && scale < 1e20) && scale > 0.0 && scale.is_finite() {
        // Far from 1 the tolerances (products of norms) over- or underflow; the
        // test is invariant under scaling, so test the wrenches scaled to norm 1.
        let unit: Vec<_> = w.iter().map(|x| x / scale).collect();
        return plane_test_by_pairs(&unit);
    }
    let mut independent_pair = false;
    for i in 0..m {
        for j in (i + 1)..m {
            match pair_plane(w, norms, i, j) {
                PairPlane::Dependent => {}
                PairPlane::BothSides => independent_pair = true,
                PairPlane::OneSide(test) => return test,
            }
        }
    }
    if independent_pair {
        PlaneTest::ForceClosure
    } else {
        PlaneTest::Flat
    }
}

/// What the plane of one pair of wrenches shows.
pub(super) enum PairPlane {
    /// The pair is (within tolerance) dependent: it spans no plane.
    Dependent,
    /// Wrenches lie strictly on both sides of the plane.
    BothSides,
    /// No wrench is strictly on one side: the pair-plane test's answer.
    OneSide(PlaneTest),
}

/// The plane of the wrenches `i < j`, with the tolerances: which sides the other
/// wrenches lie on (`norms` holds every wrench's norm).
#[inline(always)]
pub(super) fn pair_plane(w: &[Vector3<f64>], norms: &[f64], i: usize, j: usize) -> PairPlane {
    let Some(sides) = PairSides::of(w, norms, i, j) else {
        return PairPlane::Dependent;
    };
    let (mut above, mut below) = (false, false);
    for (l, (x, &xn)) in w.iter().zip(norms).enumerate() {
        if l == i || l == j {
            continue;
        }
        match sides.side(x, xn) {
            1 => above = true,
            -1 => below = true,
            _ => {}
        }
        if above && below {
            return PairPlane::BothSides;
        }
    }
    PairPlane::OneSide(match (above, below) {
        (true, _) => PlaneTest::Separated {
            pair: (i, j),
            side: 1.0,
        },
        (_, true) => PlaneTest::Separated {
            pair: (i, j),
            side: -1.0,
        },
        _ => PlaneTest::Flat,
    })
}

/// The plane of an independent pair of wrenches `i < j` with its tolerances: which
/// side of it a wrench lies on.
pub(super) struct PairSides {
    /// `w_i x w_j`, computed as `w_i x (w_j -+ w_i)`.
    normal: Vector3<f64>,
    /// `PLANE_TOLERANCE |normal|`.
    plane: f64,
    /// What bounds the rounding of a side, by component of the wrench.
    rounding: Vector3<f64>,
}

impl PairSides {
    /// The plane of `w_i, w_j` (`norms` holds every wrench's norm), or `None` when
    /// the pair is (within tolerance) dependent and spans no plane.
    #[inline(always)]
    pub(super) fn of(w: &[Vector3<f64>], norms: &[f64], i: usize, j: usize) -> Option<PairSides> {
        // `w_i x (w_j -+ w_i)` is `w_i x w_j`, but for a nearly parallel or nearly
        // opposite pair (the two edges of one friction cone at tiny mu, or of two
        // opposed contacts) the difference or sum is exact or nearly so, and the
        // products carry rounding of the size of `d` itself rather than of
        // `|w_i| |w_j|`.
        let delta = if w[i].dot(&w[j]) >= 0.0 {
            w[j] - w[i]
        } else {
            w[j] + w[i]
        };
        let normal = w[i].cross(&delta);
        let scale_ij = PLANE_TOLERANCE * norms[i] * norms[j];
        if normal.norm_squared() <= scale_ij * scale_ij {
            return None;
        }
        // A wrench is on the plane when it is within PLANE_TOLERANCE of its norm
        // of it, or when the side's rounding (bounded by the products' magnitudes,
        // `abs_cross`) could hide its sign. Relative to `|d|`, not `|w_i| |w_j|`:
        // otherwise the whole cone of a contact at mu = 1e-7 (|d| ~ mu) counted
        // as flat and a grasp with epsilon ~ mu as not force closure.
        Some(PairSides {
            normal,
            plane: PLANE_TOLERANCE * normal.norm(),
            rounding: ROUNDING * abs_cross(&w[i], &delta),
        })
    }

    /// The side of wrench `x` (of norm `xn`): `1` above the plane (along `w_i x
    /// w_j`), `-1` below, `0` on it within the tolerances.
    #[inline(always)]
    pub(super) fn side(&self, x: &Vector3<f64>, xn: f64) -> i8 {
        let side = self.normal.dot(x);
        let tol = self.plane * xn + self.rounding.dot(&x.abs());
        if side > tol {
            1
        } else if side < -tol {
            -1
        } else {
            0
        }
    }
}

/// A lower bound on the distance from the origin to `conv(W)`, from the witness of
/// the pair-plane test (0 when it proves nothing).
///
/// Every wrench lies on the closed `side` of the plane of `w_i, w_j` through the
/// origin, with `w_i`, `w_j` on it. Tilting the plane's unit normal `n` towards the
/// in-plane bisector `b` of `w_i`, `w_j` gives `y = n + e b`, for which
/// `y . w >= 0` for every wrench once `e` is small; then
/// `min_l y . w_l / |y|` bounds the distance of every point of `conv(W)` from below.
pub(super) fn separation_bound(w: &[Vector3<f64>], (i, j): (usize, usize), side: f64) -> f64 {
    let d = w[i].cross(&w[j]) * side;
    let normal = d / d.norm();
    let mut bisector = w[i] / w[i].norm() + w[j] / w[j].norm();
    bisector -= normal * normal.dot(&bisector);
    let length = bisector.norm();
    if !(length > 1e-6) {
        // w_i, w_j (nearly) opposite: the origin may be on their segment.
        return 0.0;
    }
    bisector /= length;
    let mut tilt = 1.0f64;
    for (l, x) in w.iter().enumerate() {
        let along = bisector.dot(x);
        if l != i && l != j && along < 0.0 {
            tilt = tilt.min(normal.dot(x) / (-2.0 * along));
        }
    }
    if !(tilt > 0.0) {
        return 0.0;
    }
    // A NaN (from a non-finite wrench) proves nothing: `min` would skip it.
    let lowest = w
        .iter()
        .map(|x| normal.dot(x) + tilt * bisector.dot(x))
        .fold(f64::INFINITY, |low, side| {
            if side < low || side.is_nan() {
                side
            } else {
                low
            }
        });
    if !(lowest > 0.0) {
        return 0.0;
    }
    lowest / (1.0 + tilt * tilt).sqrt()
}
