//! The pair-plane test of many wrenches (5 fingers and more) in `O(m^2)`, pivoting on each wrench in turn.
//!
//! A plane through the origin with every wrench on one closed side can be turned
//! about the origin until it holds two wrenches `w_i`, `w_j` (the pair-plane test of
//! [`super::is_force_closure`]). Every plane through `w_i` is a line through the
//! origin in the plane orthogonal to `w_i`, and the other wrenches, projected there
//! to `p_j`, lie on one side of it exactly when the plane separates. So for each
//! pivot `w_i` the question is whether the 2D vectors `p_j` lie in a closed
//! half-plane, which one pass over them usually answers: grow the narrowest cone
//! `[r, l]` that holds them (its angle below pi) until a vector falls in the
//! opposite cone, when `r`, `l` and it positively span the plane. Where the pass
//! cannot tell (a cone of angle near pi, as when several contacts share the pivot's
//! edge and their projections are opposite), the projections sorted by angle can:
//! they span when every gap between neighbours is below pi.
//!
//! Most force-closure grasps never reach the pivots: after the pairs' check below,
//! four wrenches whose tetrahedron holds a ball of radius [`BALL_CERTIFICATE`]
//! `max|w|` around the origin settle them (`holds_a_ball`; why the pair loop agrees is
//! at `holds_ball`).
//!
//! Only clear answers are taken; anything else goes to the tolerant pair loop
//! ([`super::plane::plane_test_by_pairs`]), so the answers are its answers:
//!
//! * **force closure** needs, at every pivot but the last (the pairs `i < j`), three
//!   projections `p_r, p_l, p_x` whose cross products `p_r x p_l`, `p_l x p_x`,
//!   `p_x x p_r` all exceed [`PIVOT_MARGIN`] `max|w|^2`, or sorted projections whose
//!   gaps are each below a right angle or have such a cross product (see
//!   `by_angles`). Their hull then holds a disc of radius `PIVOT_MARGIN max|w| / 2`
//!   around the origin, so every
//!   plane through `w_i` has wrenches at least that far on both sides. The pair
//!   loop's tolerance for the plane of `w_i, w_j` (its `1e-12` of the wrench's norm,
//!   and the rounding of the side, which grows as `|w_j -+ w_i| / |p_j|`) is at most
//!   about `1e-11 max|w|` per unit of `|w_i x w_j|` while the projection is at least
//!   [`PARALLEL_LIMIT`] times that difference. So every pair is checked first (one
//!   dot product each, `pairs_within_reach`): a shorter projection hands the grasp
//!   over, unless the pair loop's own test finds the pair dependent (it then skips
//!   the pair). The margin is over 1,000 times that tolerance, so the pair loop finds
//!   both sides of every plane too. A wrench that is not finite hands the grasp over.
//! * **not force closure** needs a pivot whose projections fit in a cone of angle
//!   below pi, and the pair loop's own check of the plane through the pivot and the
//!   cone's border (first `r`, then `l`) finding every wrench on one side with some
//!   strictly off it: that plane would stop the pair loop too (it may have stopped
//!   earlier, at another separating plane; the answer, not force closure, is the
//!   same).

use super::min_norm::enclosing_tetrahedron;
use super::plane::{pair_plane, PairPlane, PlaneTest, PLANE_TOLERANCE};
use nalgebra::{Vector2, Vector3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Cross products of projections (relative to `max|w|^2`) above which the pivot test
/// trusts their signs.
pub(super) const PIVOT_MARGIN: f64 = 1e-7;

/// The radius, relative to `max|w|`, of a ball around the origin inside the
/// tetrahedron of four of the wrenches that settles force closure before the pivots
/// (see `holds_ball`): over 60 times the pair loop's tolerance and rounding.
pub(super) const BALL_CERTIFICATE: f64 = 1e-9;

/// A projection `p_j` shorter than this times `|w_j -+ w_i|` (the difference of a
/// wrench and its pivot nearly parallel to the pivot) hands the grasp to the pair
/// loop, whose tolerance grows as `|w_j -+ w_i| / |p_j|`.
pub(super) const PARALLEL_LIMIT: f64 = 1e-3;

/// A wrench shorter than this hands the grasp to the pair loop (its norm's squares
/// would underflow).
const TINY: f64 = 1e-140;

/// Projections shorter than this times `max|w|` are left out of the angular order.
const LONG: f64 = 1e-3;

/// A projection shorter than this times `|w_j|` is parallel to its pivot as far as
/// the pair loop can tell (it skips pairs shorter than its 1e-12).
const DEPENDENT: f64 = 1e-13;

/// The 2D cross product `a x b`.
#[inline(always)]
fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// An orthonormal basis `(u, v)` of the plane orthogonal to the unit vector `e`,
/// with `(u, v, e)` right-handed.
#[inline(always)]
fn orthogonal_basis(e: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    // Cross with the axis along which `e` is shortest: the product is never short.
    let (ax, ay, az) = (e.x.abs(), e.y.abs(), e.z.abs());
    let axis = if ax <= ay && ax <= az {
        Vector3::x()
    } else if ay <= az {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let u = e.cross(&axis).normalize();
    (u, e.cross(&u))
}

/// The pair-plane test of the wrenches `w` (with their norms) by pivots; `None` where
/// the answer is not clear and the pair loop decides.
pub(super) fn plane_test_by_pivots(w: &[Vector3<f64>], norms: &[f64]) -> Option<PlaneTest> {
    let m = w.len();
    let scale = norms.iter().copied().fold(0.0, f64::max);
    // A NaN norm is skipped by `max`: every norm must be finite. Below `TINY` a norm's
    // squares underflow and lose their digits (so would the unit vectors built from
    // it): the pair loop decides.
    if !(scale > 1e-20 && scale < 1e20)
        || m < 4
        || !norms.iter().all(|&x| x.is_finite() && x >= TINY)
    {
        return None;
    }
    if !pairs_within_reach(w, norms, scale) {
        return None;
    }
    if holds_a_ball(w, scale) {
        return Some(PlaneTest::ForceClosure);
    }
    let margin = PIVOT_MARGIN * scale * scale;
    // The others in strides: the wrenches of one finger, and of neighbouring fingers
    // (the contacts come sorted along the boundary), are adjacent and alike, and a
    // spread of them spans sooner. The three that spanned around the previous pivot
    // go first (they usually span again).
    let stride = coprime_stride(m);
    let mut seeds = [usize::MAX; 3];
    for i in 0..m - 1 {
        let (u, v) = orthogonal_basis(&(w[i] / norms[i]));
        // The cone [r, l] (r clockwise of l, angle below pi) and its borders' indices.
        let mut cone: Option<(Vector2<f64>, usize, Vector2<f64>, usize)> = None;
        let mut spans = false;
        let strides = (1..m).scan(i, |j, _| {
            *j += stride;
            if *j >= m {
                *j -= m;
            }
            Some(*j)
        });
        let order = seeds
            .into_iter()
            .filter(|&j| j < m && j != i)
            .chain(strides);
        for j in order {
            let x = &w[j];
            let p = Vector2::new(u.dot(x), v.dot(x));
            if p.norm_squared() <= DEPENDENT * DEPENDENT * norms[j] * norms[j] {
                // Parallel to the pivot within rounding: it lies on every line
                // through the origin, and leaving it out of the cone only makes
                // spanning harder.
                continue;
            }
            let Some((r, r_index, l, l_index)) = cone.as_mut() else {
                cone = Some((p, j, p, j));
                continue;
            };
            let (from_r, to_l) = (cross(r, &p), cross(&p, l));
            if from_r >= 0.0 && to_l >= 0.0 {
                continue;
            }
            if from_r < 0.0 && to_l < 0.0 {
                // In the opposite cone: r, l and p positively span the plane, if
                // clearly so.
                if from_r < -margin && to_l < -margin && cross(r, l) > margin {
                    spans = true;
                    seeds = [*r_index, *l_index, j];
                    break;
                }
                // Not clearly: leave it out of the cone (a later vector may still
                // give a clear triple; if none does, the border's plane will not
                // separate and the pair loop decides).
                continue;
            }
            if from_r < 0.0 {
                (*r, *r_index) = (p, j);
            } else {
                (*l, *l_index) = (p, j);
            }
        }
        if spans {
            continue;
        }
        // Every projection lies in the cone as far as the pass shows: the plane
        // through the pivot and a border of the cone should separate.
        let (_, r_index, _, l_index) = cone?;
        if let Some(test) = separating(w, norms, i, [r_index, l_index]) {
            return Some(test);
        }
        // The pass left some projection out (a cone of angle near pi, as when
        // several contacts share the pivot's edge): decide by the projections in
        // angular order.
        match by_angles(w, i, (u, v), margin, scale)? {
            Angles::Span => continue,
            Angles::Gap(borders) => return separating(w, norms, i, borders),
        }
    }
    Some(PlaneTest::ForceClosure)
}

/// Whether the pair loop's tolerance for the plane of every pair `(i < j)` is within
/// the margin's reach: the projection `p_j` of `w_j` orthogonal to `w_i` is at least
/// [`PARALLEL_LIMIT`] `|w_j -+ w_i|` long, or the pair loop's own test finds the pair
/// dependent (and skips it).
fn pairs_within_reach(w: &[Vector3<f64>], norms: &[f64], scale: f64) -> bool {
    // `|w_j -+ w_i|^2` is at most `|w_i|^2 + |w_j|^2` (the sign keeps the angle
    // between them at most a right angle), so a projection longer than this needs no
    // comparison with it; `|w_j|^2 - (e_i . w_j)^2`, its square, is within a few
    // units in the last place of `|w_j|^2` of the truth.
    let surely_long =
        PARALLEL_LIMIT * PARALLEL_LIMIT * 2.0 * scale * scale + 16.0 * f64::EPSILON * scale * scale;
    // The components and squared norms side by side, so that the usual case (every
    // pair of a pivot surely long) is one branch-free pass per pivot.
    const ROOM: usize = 32;
    let m = w.len();
    let (mut x, mut y, mut z, mut squares) = ([0.0; ROOM], [0.0; ROOM], [0.0; ROOM], [0.0; ROOM]);
    let fits = m <= ROOM;
    if fits {
        for (j, (v, n)) in w.iter().zip(norms).enumerate() {
            (x[j], y[j], z[j], squares[j]) = (v.x, v.y, v.z, n * n);
        }
    }
    for i in 0..m {
        let e = w[i] / norms[i];
        if fits {
            // As `e.dot(&w[j])` and the test below, step for step.
            let mut all_long = true;
            for j in i + 1..m {
                let along = e.x * x[j] + e.y * y[j] + e.z * z[j];
                all_long &= squares[j] - along * along >= surely_long;
            }
            if all_long {
                continue;
            }
        }
        for j in i + 1..m {
            let along = e.dot(&w[j]);
            if norms[j] * norms[j] - along * along >= surely_long {
                continue;
            }
            // As the pair loop: `d = w_i x (w_j -+ w_i)`, whose norm is
            // `|w_i| |p_j|`.
            let delta = if w[i].dot(&w[j]) >= 0.0 {
                w[j] - w[i]
            } else {
                w[j] + w[i]
            };
            let d = w[i].cross(&delta).norm_squared();
            let scale_ij = PLANE_TOLERANCE * norms[i] * norms[j];
            if d <= scale_ij * scale_ij {
                continue;
            }
            // `(PARALLEL_LIMIT |w_i| |w_j -+ w_i|)^2`, squared last so that a tiny
            // `w_i` does not underflow alone; a bound that underflows all the same
            // proves nothing, and the pair loop decides.
            let least = (PARALLEL_LIMIT * norms[i] * delta.norm()).powi(2);
            if !(least >= 1e20 * f64::MIN_POSITIVE && d >= least) {
                return false;
            }
        }
    }
    true
}

/// How many of the tetrahedra that held a ball a thread remembers.
const REMEMBERED: usize = 8;

thread_local! {
    /// The four wrenches (by index) of the tetrahedra that last held a ball on this
    /// thread, the latest first: a search (a GA's generation, a batch) tests many
    /// alike grasps, and one of the same fours usually holds one again. Only where to
    /// look first: each use is checked.
    static LAST_BALLS: std::cell::RefCell<[[usize; 4]; REMEMBERED]> =
        const { std::cell::RefCell::new([[usize::MAX; 4]; REMEMBERED]) };
}

/// Whether four of the wrenches hold a ball around the origin ([`holds_ball`]): most
/// force-closure grasps, settled at once. The fours that held one last on this thread
/// are tried first (the one that holds moves to the front), then the tetrahedron
/// Wolfe's algorithm ends on.
fn holds_a_ball(w: &[Vector3<f64>], scale: f64) -> bool {
    LAST_BALLS.with_borrow_mut(|remembered| {
        let found = remembered
            .iter()
            .position(|four| four.iter().all(|&i| i < w.len()) && holds_ball(w, *four, scale));
        let (four, last) = match found {
            Some(0) => return true,
            Some(k) => (remembered[k], k),
            None => match enclosing_tetrahedron(w) {
                Some(four) if holds_ball(w, four, scale) => (four, REMEMBERED - 1),
                _ => return false,
            },
        };
        remembered.copy_within(0..last, 1);
        remembered[0] = four;
        true
    })
}

/// Whether the tetrahedron of the wrenches `four` holds the ball of radius
/// [`BALL_CERTIFICATE`] `scale` around the origin (`scale`: the largest norm of all
/// the wrenches), certainly despite rounding.
///
/// The origin is inside when the four volumes `det(b, c, d)`, `-det(a, c, d)`,
/// `det(a, b, d)`, `-det(a, b, c)` (its barycentric weights times the tetrahedron's
/// volume) share a sign, and its distance from the face opposite `a` is
/// `|det(b, c, d)| / |(c - b) x (d - b)|`. The computed determinants are within
/// `1e-14 scale^3` of the truth and the face normals within `1e-14 scale^2` (a few
/// units in the last place of terms of those sizes), so each face is checked with
/// those slacks against it.
///
/// Why the ball decides as the pair loop would: for every direction `n`, some wrench
/// has `n . w >= r |n|` and some `n . w <= -r |n|` (the points `+-r n / |n|` are in
/// the hull). The pair loop tests the plane with the computed normal `d` of each pair
/// `i, j`; its tolerance for a wrench `w_l` is at most `1e-12 |d| |w_l|` plus a
/// rounding term of `1e-14 sqrt 2 |w_i| |w_j -+ w_i| |w_l|`, which
/// [`pairs_within_reach`] (checked before) keeps below `1.5e-11 |d| max|w|`; the
/// computed sides are within `1e-15 |d| max|w|`, and `w_i`, `w_j` themselves within
/// `1e-12 |d| max|w|` of the plane. So with `r` at `1e-9 max|w|` every pair that the
/// pair loop does not skip as dependent has wrenches clearly on both sides, and some
/// pair is independent (wrenches within `1e-12` of one line hold no such ball): the
/// pair loop finds force closure.
fn holds_ball(w: &[Vector3<f64>], four: [usize; 4], scale: f64) -> bool {
    let [a, b, c, d] = four.map(|i| w[i]);
    let radius = BALL_CERTIFICATE * scale;
    let volume_slack = 1e-14 * scale * scale * scale;
    let normal_slack = 1e-14 * scale * scale;
    let faces = [
        (b, c, d, 1.0),
        (a, c, d, -1.0),
        (a, b, d, 1.0),
        (a, b, c, -1.0),
    ];
    let mut sign = 0.0;
    for (p, q, r, orientation) in faces {
        let volume = orientation * p.dot(&q.cross(&r));
        let normal = (q - p).cross(&(r - p)).norm();
        if !(volume.abs() - volume_slack > radius * (normal + normal_slack)) {
            return false;
        }
        let side = volume.signum();
        if sign != 0.0 && side != sign {
            return false;
        }
        sign = side;
    }
    true
}

/// A step through `0..m` that visits every index (coprime with `m`), about `m / 3`.
fn coprime_stride(m: usize) -> usize {
    let gcd = |mut a: usize, mut b: usize| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    (m / 3..m).find(|&k| k > 0 && gcd(k, m) == 1).unwrap_or(1)
}

/// The pair loop's answer for the first plane through the pivot `i` and one of
/// `borders` that has every wrench on one side, some strictly off it.
fn separating(
    w: &[Vector3<f64>],
    norms: &[f64],
    i: usize,
    borders: [usize; 2],
) -> Option<PlaneTest> {
    borders.into_iter().find_map(|border| {
        match pair_plane(w, norms, i.min(border), i.max(border)) {
            PairPlane::OneSide(test @ PlaneTest::Separated { .. }) => Some(test),
            _ => None,
        }
    })
}

/// What the projections in angular order show.
enum Angles {
    /// Every gap between neighbours is clearly below pi.
    Span,
    /// The neighbours (wrench indices) on either side of a gap of pi or more.
    Gap([usize; 2]),
}

/// The projections around the pivot `i`, at least [`LONG`] `max|w|` long, sorted by
/// angle: whether every gap between neighbours is clearly below pi (a gap that is
/// not is named, and the caller's check of its planes decides); `None` when fewer
/// than three are that long.
///
/// The polygon through the sorted projections is star-shaped around the origin and
/// inside their hull; a gap below a right angle between projections that long keeps
/// its edge `LONG max|w| / sqrt 2` from the origin, and a wider one whose cross
/// product exceeds `margin` (`PIVOT_MARGIN max|w|^2`) keeps it `margin / (2
/// max|w|)` away: the disc the force-closure claim needs.
fn by_angles(
    w: &[Vector3<f64>],
    i: usize,
    (u, v): (Vector3<f64>, Vector3<f64>),
    margin: f64,
    scale: f64,
) -> Option<Angles> {
    let long = LONG * scale;
    let mut stack = [(0.0f64, Vector2::zeros(), 0usize); 32];
    let mut heap = Vec::new();
    let mut count = 0;
    for (j, x) in w.iter().enumerate() {
        let p = Vector2::new(u.dot(x), v.dot(x));
        if j == i || !(p.norm_squared() >= long * long) {
            continue;
        }
        let entry = (p.y.atan2(p.x), p, j);
        if w.len() <= stack.len() {
            stack[count] = entry;
        } else {
            heap.push(entry);
        }
        count += 1;
    }
    let sorted = if w.len() <= stack.len() {
        &mut stack[..count]
    } else {
        &mut heap[..]
    };
    if sorted.len() < 3 {
        return None;
    }
    sorted.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut previous = sorted[sorted.len() - 1];
    let mut wrap = TAU;
    for &next in sorted.iter() {
        let gap = next.0 + wrap - previous.0;
        let clearly_below_pi = gap <= FRAC_PI_2 || gap < PI && cross(&previous.1, &next.1) > margin;
        if !clearly_below_pi {
            return Some(Angles::Gap([previous.2, next.2]));
        }
        (previous, wrap) = (next, 0.0);
    }
    Some(Angles::Span)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::plane::{plane_test_by_pairs, with_norms};
    use super::*;
    use crate::grasp::{contact::Contact, wrench::primitive_wrenches};
    use crate::test_support::{regular, signed_uniform};

    /// The distance from the origin to the plane through `p`, `q`, `r`, by the unit
    /// normal (independently of `holds_ball`'s determinants).
    fn distance_to_plane(p: Vector3<f64>, q: Vector3<f64>, r: Vector3<f64>) -> f64 {
        let n = (q - p).cross(&(r - p)).normalize();
        n.dot(&p).abs()
    }

    #[test]
    fn a_ball_is_held_exactly_when_the_origin_is_that_far_inside() {
        // A regular tetrahedron around the origin, moved so that the origin lies
        // `gap` from the face opposite its first vertex (negative: outside it).
        let base = [
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ]
        .map(Vector3::from);
        let towards_face = -base[0].normalize();
        for gap in [0.3, 1e-3, 5e-9, 2e-9, 5e-10, 1e-12, 0.0, -1e-6, -0.2] {
            // The face opposite vertex 0 is 1/sqrt 3 from the centre.
            let shift = towards_face * -(1.0 / 3f64.sqrt() - gap);
            let w: Vec<_> = base.iter().map(|x| x + shift).collect();
            let scale = w.iter().map(|x| x.norm()).fold(0.0, f64::max);
            let nearest = distance_to_plane(w[1], w[2], w[3]);
            assert!((nearest - gap.abs()).abs() < 1e-12, "{gap}: {nearest}");
            let expected = gap > 1.5 * BALL_CERTIFICATE * scale;
            let clearly_not = gap < 0.5 * BALL_CERTIFICATE * scale;
            let held = holds_ball(&w, [0, 1, 2, 3], scale);
            if expected {
                assert!(held, "gap {gap}");
            } else if clearly_not {
                assert!(!held, "gap {gap}");
            }
            // Any order of the four: the same answer.
            assert_eq!(held, holds_ball(&w, [2, 0, 3, 1], scale), "gap {gap}");
        }
    }

    #[test]
    fn the_ball_settles_most_spread_grasps_as_the_pair_loop_does() {
        // Grasps of 5 to 8 fingers on polygons, the contacts along the boundary in
        // order (as the GA gives them): the certificate, where it holds, agrees with
        // the pair loop, and it holds for most force-closure grasps.
        let mut next = signed_uniform(41);
        let (mut closed, mut held) = (0, 0);
        for case in 0..3000 {
            let fingers = 5 + case % 4;
            let polygon = regular([6, 10, 17][case % 3]);
            let n = polygon.n_edges();
            let mut s: Vec<f64> = (0..fingers).map(|_| 0.5 * (next() + 1.0)).collect();
            s.sort_by(f64::total_cmp);
            let contacts: Vec<_> = s
                .iter()
                .map(|&x| {
                    let (edge, t) = polygon.locate(x);
                    Contact::on_edge(&polygon, edge.min(n - 1), t.clamp(0.01, 0.99)).unwrap()
                })
                .collect();
            let w = primitive_wrenches(&polygon, &contacts, [0.1, 0.3, 0.8][case % 3]);
            let pairs = plane_test_by_pairs(&w) == PlaneTest::ForceClosure;
            let norms: Vec<f64> = w.iter().map(|x| x.norm()).collect();
            let scale = norms.iter().copied().fold(0.0, f64::max);
            let ball = pairs_within_reach(&w, &norms, scale) && holds_a_ball(&w, scale);
            if ball {
                assert!(
                    pairs,
                    "case {case}: a ball, but the pair loop finds a plane"
                );
                held += 1;
            }
            closed += usize::from(pairs);
            let decided = with_norms(&w, |norms| plane_test_by_pivots(&w, norms));
            if let Some(test) = decided {
                assert_eq!(test == PlaneTest::ForceClosure, pairs, "case {case}");
            }
        }
        assert!(closed > 1000, "{closed}");
        assert!(
            held * 10 >= closed * 9,
            "the ball held for {held} of {closed}"
        );
    }
}
