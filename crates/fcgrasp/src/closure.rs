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

use nalgebra::{Matrix3, Vector3};

mod signs;

/// Relative tolerance under which a wrench counts as lying on a plane through the
/// origin. A grasp is force closure only if the origin is interior by more than this.
pub const PLANE_TOLERANCE: f64 = 1e-12;
/// Relative distance from the origin to `conv(W)` under which equilibrium holds.
pub const EQUILIBRIUM_TOLERANCE: f64 = 1e-12;
/// Up to this many wrenches epsilon enumerates candidate facets directly; above it
/// uses parry's 3D convex hull.
pub const DIRECT_FACET_LIMIT: usize = 12;

fn max_norm(w: &[Vector3<f64>]) -> f64 {
    w.iter().map(|x| x.norm()).fold(0.0, f64::max)
}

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

/// What the pair-plane test found.
#[derive(Debug, Clone, Copy, PartialEq)]
enum PlaneTest {
    /// Every independent pair's plane has wrenches strictly on both sides.
    ForceClosure,
    /// The plane of `pair` has every wrench on its `side` (`1.0` or `-1.0` times the
    /// normal `w_i x w_j`), some strictly: a witness that is not force closure.
    Separated { pair: (usize, usize), side: f64 },
    /// Not force closure for another reason: fewer than 4 wrenches, no independent
    /// pair, or a plane with every wrench on it.
    Flat,
}

/// The pair-plane test behind [`is_force_closure`], with its witness.
fn plane_test(w: &[Vector3<f64>]) -> PlaneTest {
    let m = w.len();
    if m < 4 {
        return PlaneTest::Flat;
    }
    signs::plane_test_by_signs(w).unwrap_or_else(|| plane_test_by_pairs(w))
}

/// [`plane_test`] of at least 4 wrenches by trying the plane of each pair in turn,
/// with the tolerances.
fn plane_test_by_pairs(w: &[Vector3<f64>]) -> PlaneTest {
    let m = w.len();
    let mut stack = [0.0f64; 32];
    let heap: Vec<f64>;
    let norms: &[f64] = if m <= stack.len() {
        for (slot, x) in stack.iter_mut().zip(w) {
            *slot = x.norm();
        }
        &stack[..m]
    } else {
        heap = w.iter().map(|x| x.norm()).collect();
        &heap
    };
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
            let d = w[i].cross(&w[j]);
            // The cross product's rounding error scales with |w_i| |w_j|, not |d|:
            // nearly parallel pairs span a poorly determined plane.
            let scale_ij = PLANE_TOLERANCE * norms[i] * norms[j];
            if d.norm_squared() <= scale_ij * scale_ij {
                continue;
            }
            independent_pair = true;
            let (mut above, mut below) = (false, false);
            for (l, (x, &xn)) in w.iter().zip(norms).enumerate() {
                if l == i || l == j {
                    continue;
                }
                let side = d.dot(x);
                let tol = scale_ij * xn;
                if side > tol {
                    above = true;
                } else if side < -tol {
                    below = true;
                }
                if above && below {
                    break;
                }
            }
            if !(above && below) {
                return match (above, below) {
                    (true, _) => PlaneTest::Separated {
                        pair: (i, j),
                        side: 1.0,
                    },
                    (_, true) => PlaneTest::Separated {
                        pair: (i, j),
                        side: -1.0,
                    },
                    _ => PlaneTest::Flat,
                };
            }
        }
    }
    if independent_pair {
        PlaneTest::ForceClosure
    } else {
        PlaneTest::Flat
    }
}

/// Relative distance from the origin to `conv(W)` beyond which a separating plane's
/// witness is trusted without computing the distance (1000 times the equilibrium
/// tolerance, far above rounding).
const SEPARATION_CERTIFICATE: f64 = 1e3 * EQUILIBRIUM_TOLERANCE;

/// A lower bound on the distance from the origin to `conv(W)`, from the witness of
/// the pair-plane test (0 when it proves nothing).
///
/// Every wrench lies on the closed `side` of the plane of `w_i, w_j` through the
/// origin, with `w_i`, `w_j` on it. Tilting the plane's unit normal `n` towards the
/// in-plane bisector `b` of `w_i`, `w_j` gives `y = n + e b`, for which
/// `y . w >= 0` for every wrench once `e` is small; then
/// `min_l y . w_l / |y|` bounds the distance of every point of `conv(W)` from below.
fn separation_bound(w: &[Vector3<f64>], (i, j): (usize, usize), side: f64) -> f64 {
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

/// Equilibrium of wrenches that the pair-plane test found not force closure.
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
pub fn closure_and_equilibrium(w: &[Vector3<f64>]) -> (bool, bool) {
    if w.is_empty() {
        return (false, false);
    }
    match plane_test(w) {
        PlaneTest::ForceClosure => (true, true),
        test => (false, equilibrium_after(w, test)),
    }
}

/// The point of `conv(W)` nearest the origin, with convex weights that produce it.
#[derive(Debug, Clone, PartialEq)]
pub struct MinNormPoint {
    /// The nearest point `sum_i weights[i] * W[i]`.
    pub point: Vector3<f64>,
    /// Its distance from the origin.
    pub distance: f64,
    /// Convex weights (non-negative, summing to 1), one per wrench.
    pub weights: Vec<f64>,
}

/// At most 4 affinely independent wrenches (a simplex of R^3) with convex weights.
#[derive(Debug, Clone, Copy)]
struct Simplex {
    index: [usize; 4],
    weight: [f64; 4],
    len: usize,
}

impl Simplex {
    fn point(&self, w: &[Vector3<f64>]) -> Vector3<f64> {
        (0..self.len).fold(Vector3::zeros(), |acc, i| {
            acc + w[self.index[i]] * self.weight[i]
        })
    }
}

/// Minimiser of `|sum_i a_i p_i|` over the affine hull of `points` (`sum a_i = 1`),
/// or `None` when the points are (numerically) affinely dependent.
fn affine_minimizer(points: &[Vector3<f64>]) -> Option<[f64; 4]> {
    let k = points.len();
    let mut alpha = [0.0; 4];
    if k == 1 {
        alpha[0] = 1.0;
        return Some(alpha);
    }
    let p0 = points[0];
    let mut d = [Vector3::zeros(); 3];
    for (slot, p) in d.iter_mut().zip(&points[1..]) {
        *slot = p - p0;
    }
    let r = k - 1;
    let mut beta = [0.0; 3];
    let trace: f64 = d[..r].iter().map(|x| x.norm_squared()).sum();
    if !(trace > 0.0) {
        return None;
    }
    // Fast path: normal equations, when they are well conditioned.
    let solved = match r {
        1 => {
            beta[0] = -d[0].dot(&p0) / trace;
            true
        }
        2 => {
            let g = nalgebra::Matrix2::new(
                d[0].norm_squared(),
                d[0].dot(&d[1]),
                d[1].dot(&d[0]),
                d[1].norm_squared(),
            );
            let ok = g.determinant() > 1e-8 * trace * trace;
            if ok {
                let b = g.try_inverse()? * nalgebra::Vector2::new(-d[0].dot(&p0), -d[1].dot(&p0));
                beta[..2].copy_from_slice(b.as_slice());
            }
            ok
        }
        _ => {
            let g = Matrix3::from_fn(|a, b| d[a].dot(&d[b]));
            let ok = g.determinant() > 1e-8 * trace * trace * trace;
            if ok {
                let b =
                    g.try_inverse()? * Vector3::new(-d[0].dot(&p0), -d[1].dot(&p0), -d[2].dot(&p0));
                beta.copy_from_slice(b.as_slice());
            }
            ok
        }
    };
    if !solved {
        // Ill-conditioned (a thin simplex): least squares by SVD of the edge matrix,
        // which does not square its condition number; give up only when singular.
        let solution = if r == 2 {
            let svd = nalgebra::Matrix3x2::from_columns(&[d[0], d[1]]).svd(true, true);
            if !(svd.singular_values.min() > 1e-14 * svd.singular_values.max()) {
                return None;
            }
            svd.solve(&-p0, 0.0).ok().map(|b| [b[0], b[1], 0.0])
        } else {
            let svd = Matrix3::from_columns(&[d[0], d[1], d[2]]).svd(true, true);
            if !(svd.singular_values.min() > 1e-14 * svd.singular_values.max()) {
                return None;
            }
            svd.solve(&-p0, 0.0).ok().map(|b| [b[0], b[1], b[2]])
        };
        beta = solution?;
    }
    alpha[0] = 1.0 - beta[..r].iter().sum::<f64>();
    alpha[1..k].copy_from_slice(&beta[..r]);
    Some(alpha)
}

/// The nearest point to the origin of `conv(support)` over the faces (subsets) of the
/// support whose affine minimiser is well conditioned and has positive weights.
fn nearest_face(w: &[Vector3<f64>], support: &Simplex) -> Option<Simplex> {
    let k = support.len;
    let mut best: Option<(f64, Simplex)> = None;
    for mask in 1u32..(1 << k) {
        let mut face = Simplex {
            index: [0; 4],
            weight: [0.0; 4],
            len: 0,
        };
        let mut pts = [Vector3::zeros(); 4];
        for bit in 0..k {
            if mask & (1 << bit) != 0 {
                face.index[face.len] = support.index[bit];
                pts[face.len] = w[support.index[bit]];
                face.len += 1;
            }
        }
        let Some(alpha) = affine_minimizer(&pts[..face.len]) else {
            continue;
        };
        if !alpha[..face.len].iter().all(|&a| a > 0.0) {
            continue;
        }
        face.weight[..face.len].copy_from_slice(&alpha[..face.len]);
        let norm = face.point(w).norm_squared();
        if best.as_ref().is_none_or(|(b, _)| norm < *b) {
            best = Some((norm, face));
        }
    }
    best.map(|(_, face)| face)
}

/// Wolfe's minimum-norm-point algorithm on `conv(W)` (non-empty `W`); allocation-free.
fn wolfe(w: &[Vector3<f64>]) -> (Vector3<f64>, Simplex) {
    let m = w.len();
    let scale = max_norm(w);
    let start = (0..m)
        .min_by(|&a, &b| w[a].norm_squared().total_cmp(&w[b].norm_squared()))
        .unwrap_or(0);
    let mut simplex = Simplex {
        index: [start, 0, 0, 0],
        weight: [1.0, 0.0, 0.0, 0.0],
        len: 1,
    };
    let mut x = w[start];
    'major: for _ in 0..(10 * m + 50) {
        let xx = x.norm_squared();
        if xx <= (1e-15 * scale).powi(2) {
            break;
        }
        let (j, xj) = (0..m)
            .map(|l| (l, x.dot(&w[l])))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((start, xx));
        // |x|^2 - x.w_j bounds |x| (|x| - distance): stop when x is within about
        // 1e-14 scale of the true distance.
        if xx - xj <= 1e-14 * scale * xx.sqrt()
            || simplex.index[..simplex.len].contains(&j)
            || simplex.len >= 4
        {
            break;
        }
        simplex.index[simplex.len] = j;
        simplex.weight[simplex.len] = 0.0;
        simplex.len += 1;
        for _ in 0..8 {
            let k = simplex.len;
            let mut pts = [Vector3::zeros(); 4];
            for (slot, &i) in pts.iter_mut().zip(&simplex.index[..k]) {
                *slot = w[i];
            }
            let Some(alpha) = affine_minimizer(&pts[..k]) else {
                // The support is (nearly) affinely dependent, so the affine solve is
                // ill-conditioned: take the nearest point of conv(support) from its
                // well-conditioned faces instead.
                match nearest_face(w, &simplex) {
                    Some(face) if face.point(w).norm_squared() < xx * (1.0 - 1e-15) => {
                        simplex = face;
                        x = simplex.point(w);
                        continue 'major;
                    }
                    _ => {
                        simplex.len -= 1;
                        break 'major;
                    }
                }
            };
            if alpha[..k].iter().all(|&a| a > 1e-15) {
                simplex.weight[..k].copy_from_slice(&alpha[..k]);
                // Four affinely independent points span R^3: their affine minimiser is
                // the origin itself, inside the tetrahedron (the combination would only
                // add rounding).
                x = if k == 4 {
                    Vector3::zeros()
                } else {
                    simplex.point(w)
                };
                continue 'major;
            }
            let mut theta = 1.0f64;
            for (l, a) in simplex.weight[..k].iter().zip(&alpha[..k]) {
                if *a <= 1e-15 {
                    let denom = l - a;
                    if denom > 0.0 {
                        theta = theta.min(l / denom);
                    }
                }
            }
            for (l, a) in simplex.weight[..k].iter_mut().zip(&alpha[..k]) {
                *l = (1.0 - theta) * *l + theta * a;
            }
            // Drop the points whose weight reached zero (at least the smallest one).
            let smallest = (0..k)
                .min_by(|&a, &b| simplex.weight[a].total_cmp(&simplex.weight[b]))
                .unwrap_or(0);
            let mut kept = Simplex {
                index: [0; 4],
                weight: [0.0; 4],
                len: 0,
            };
            for i in 0..k {
                if i != smallest && simplex.weight[i] > 1e-15 {
                    kept.index[kept.len] = simplex.index[i];
                    kept.weight[kept.len] = simplex.weight[i];
                    kept.len += 1;
                }
            }
            if kept.len == 0 {
                kept.index[0] = simplex.index[smallest];
                kept.weight[0] = 1.0;
                kept.len = 1;
            }
            let total: f64 = kept.weight[..kept.len].iter().sum();
            kept.weight[..kept.len].iter_mut().for_each(|l| *l /= total);
            simplex = kept;
            x = simplex.point(w);
        }
    }
    (x, simplex)
}

/// The point of `conv(W)` nearest the origin (Wolfe's minimum-norm-point algorithm).
///
/// Terminates in a bounded number of steps on any input; for an empty `W` it returns
/// an infinite distance.
///
/// # Example
/// ```
/// use fcgrasp::closure::min_norm_point;
/// use nalgebra::Vector3;
/// let segment = [Vector3::new(1.0, -1.0, 2.0), Vector3::new(1.0, 1.0, 2.0)];
/// let nearest = min_norm_point(&segment);
/// assert!((nearest.distance - 5f64.sqrt()).abs() < 1e-12);
/// assert!((nearest.weights[0] - 0.5).abs() < 1e-12);
/// ```
pub fn min_norm_point(w: &[Vector3<f64>]) -> MinNormPoint {
    if w.is_empty() {
        return MinNormPoint {
            point: Vector3::zeros(),
            distance: f64::INFINITY,
            weights: Vec::new(),
        };
    }
    let (x, simplex) = wolfe(w);
    let mut weights = vec![0.0; w.len()];
    for i in 0..simplex.len {
        weights[simplex.index[i]] += simplex.weight[i];
    }
    MinNormPoint {
        point: x,
        distance: x.norm(),
        weights,
    }
}

/// Distance from the origin to `conv(W)` (infinite for an empty `W`), without the weights.
pub fn hull_distance(w: &[Vector3<f64>]) -> f64 {
    if w.is_empty() {
        return f64::INFINITY;
    }
    wolfe(w).0.norm()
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

/// Distance from the origin to the nearest facet plane of `conv(W)`, by enumerating
/// the planes through triples of wrenches that leave all others on one side.
/// Only meaningful when the origin is interior.
fn inradius_by_triples(w: &[Vector3<f64>], scale: f64) -> f64 {
    if w.len() <= signs::SMALL_SET {
        inradius_by_orientations(w, scale)
    } else {
        inradius_by_every_triple(w, scale)
    }
}

/// [`inradius_by_triples`] testing the planes in enumeration order, skipping those no
/// nearer than the best facet so far.
fn inradius_by_every_triple(w: &[Vector3<f64>], scale: f64) -> f64 {
    let m = w.len();
    let mut best = f64::INFINITY;
    let scale2 = scale * scale;
    for i in 0..m {
        for j in (i + 1)..m {
            let eij = w[j] - w[i];
            for k in (j + 1)..m {
                let eik = w[k] - w[i];
                let normal = eij.cross(&eik);
                let nn = normal.norm();
                if nn <= 1e-13 * scale2 {
                    continue;
                }
                let u = normal * (1.0 / nn);
                let h = u.dot(&w[i]);
                if !(h.abs() < best) {
                    // Facet or not, this plane cannot lower the minimum (or it
                    // overflowed to NaN).
                    continue;
                }
                // Rounding in u grows as the triple gets thinner: its direction is
                // off by about eps |e_ij| |e_ik| / |normal| (not scale^2 / |normal|,
                // which for a small triple beside one huge wrench would put every
                // wrench "on" the plane).
                let tol = 1e-13 * scale * (eij.norm() * eik.norm() / nn).max(1.0);
                // Branch-free: whether a plane is a facet is unpredictable, and the
                // sides of a few points cost less than a mispredicted early exit.
                let (mut highest, mut lowest) = (f64::NEG_INFINITY, f64::INFINITY);
                for x in w {
                    let side = u.dot(x);
                    highest = if side > highest { side } else { highest };
                    lowest = if side < lowest { side } else { lowest };
                }
                if !(highest - h > tol && lowest - h < -tol) {
                    best = h.abs();
                }
            }
        }
    }
    best
}

/// Whether the plane `normal . x = h` through `w_i` (with edges `eij`, `eik` to
/// `w_j`, `w_k`) has every wrench of `w` on one side, wrenches within rounding of it
/// counting as on it: the facet test of the plane searches, for wrenches whose
/// largest norm is `scale`.
fn is_facet_within_tolerance(
    w: &[Vector3<f64>],
    normal: Vector3<f64>,
    h: f64,
    eij: Vector3<f64>,
    eik: Vector3<f64>,
    scale: f64,
) -> bool {
    let nn2 = normal.norm_squared();
    let scale2 = scale * scale;
    // |normal| <= 1e-13 scale^2 is no plane.
    if !(nn2 > 1e-26 * (scale2 * scale2)) {
        return false;
    }
    // Rounding in the normal's direction grows as the triple gets thinner: about
    // eps |e_ij| |e_ik| / |normal| (relative to the unit normal), times |normal|.
    let span = (eij.norm_squared() * eik.norm_squared()).sqrt();
    let tol = 1e-13 * scale * nn2.sqrt().max(span);
    let (mut highest, mut lowest) = (f64::NEG_INFINITY, f64::INFINITY);
    for x in w {
        let side = normal.dot(x);
        highest = if side > highest { side } else { highest };
        lowest = if side < lowest { side } else { lowest };
    }
    !(highest - h > tol && lowest - h < -tol)
}

/// [`inradius_by_triples`] for 4 to 8 wrenches, from the signs of the orientations of
/// every 4 of them (see [`signs::nearest_facet`]). The wrenches are first scaled to a
/// largest norm of 1, which keeps every product in range.
fn inradius_by_orientations(w: &[Vector3<f64>], scale: f64) -> f64 {
    let inverse = 1.0 / scale;
    let mut unit = [Vector3::zeros(); signs::SMALL_SET];
    for (slot, x) in unit.iter_mut().zip(w) {
        *slot = x * inverse;
    }
    let unit = &unit[..w.len()];
    let nearest2 = signs::nearest_facet(unit, |normal, h, eij, eik| {
        is_facet_within_tolerance(unit, normal, h, eij, eik, 1.0)
    });
    nearest2.sqrt() * scale
}

/// Distance from the origin to the nearest facet plane of parry's hull of `W`.
fn inradius_by_hull(w: &[Vector3<f64>], scale: f64) -> Option<f64> {
    let points: Vec<_> = w.iter().map(|x| nalgebra::Point3::from(*x)).collect();
    let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(&points).ok()?;
    let mut best = f64::INFINITY;
    for tri in triangles {
        let [a, b, c] = tri.map(|i| vertices[i as usize].coords);
        let normal = (b - a).cross(&(c - a));
        let nn = normal.norm();
        if nn <= 1e-13 * scale * scale {
            continue;
        }
        best = best.min((normal.dot(&a) / nn).abs());
    }
    best.is_finite().then_some(best)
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
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z)
    }

    /// A deterministic stream of numbers in [-1, 1) (a 64-bit LCG).
    fn signed_uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    fn octahedron() -> Vec<Vector3<f64>> {
        vec![
            v(1., 0., 0.),
            v(-1., 0., 0.),
            v(0., 1., 0.),
            v(0., -1., 0.),
            v(0., 0., 1.),
            v(0., 0., -1.),
        ]
    }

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
    fn hull_path_agrees_with_triples() {
        // A deterministic cloud of 20 points around the origin.
        let mut pts = octahedron();
        let mut next = signed_uniform(12345u64);
        for _ in 0..14 {
            pts.push(v(next(), next(), next()));
        }
        let scale = max_norm(&pts);
        let a = inradius_by_triples(&pts, scale);
        let b = inradius_by_hull(&pts, scale).unwrap();
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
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

    /// Distance from the origin to triangle / segment / point, by an independent
    /// route: clamped barycentric projection on every face of every subset.
    fn brute_force_distance(w: &[Vector3<f64>]) -> f64 {
        let seg = |a: Vector3<f64>, b: Vector3<f64>| {
            let ab = b - a;
            let t = (-a.dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            (a + ab * t).norm()
        };
        // Carathéodory: the origin is in conv(W) iff it is in some tetrahedron.
        let det = |a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>| a.dot(&b.cross(&c));
        for i in 0..w.len() {
            for j in (i + 1)..w.len() {
                for k in (j + 1)..w.len() {
                    for l in (k + 1)..w.len() {
                        let (a, b, c, d) = (w[i], w[j], w[k], w[l]);
                        let signs = [
                            det(b - a, c - a, d - a),
                            det(b, c, d),
                            det(a, d, c),
                            det(a, b, d),
                            det(a, c, b),
                        ];
                        let total = signs[0];
                        if total.abs() > 1e-12 && signs[1..].iter().all(|x| x * total >= 0.0) {
                            return 0.0;
                        }
                    }
                }
            }
        }
        let mut best = w.iter().map(|p| p.norm()).fold(f64::INFINITY, f64::min);
        for i in 0..w.len() {
            for j in (i + 1)..w.len() {
                best = best.min(seg(w[i], w[j]));
                for k in (j + 1)..w.len() {
                    // Projection onto the plane, kept only when inside the triangle.
                    let (a, b, c) = (w[i], w[j], w[k]);
                    let n = (b - a).cross(&(c - a));
                    if n.norm() < 1e-12 {
                        continue;
                    }
                    let q = n * (a.dot(&n) / n.norm_squared());
                    let inside = [(a, b), (b, c), (c, a)]
                        .iter()
                        .all(|(p, r)| (r - p).cross(&(q - p)).dot(&n) >= 0.0);
                    if inside {
                        best = best.min(q.norm());
                    }
                }
            }
        }
        best
    }

    #[test]
    fn wolfe_matches_brute_force_on_clouds_off_the_origin() {
        let mut next = signed_uniform(99u64);
        for case in 0..2000 {
            let m = 1 + case % 9;
            let shift = v(next(), next(), next()) * 1.5;
            // Some clouds are squashed flat to provoke nearly degenerate supports.
            let flat = if case % 3 == 0 { 1e-7 } else { 1.0 };
            let pts: Vec<_> = (0..m)
                .map(|_| v(next(), next(), next() * flat) + shift)
                .collect();
            let expected = brute_force_distance(&pts);
            let got = min_norm_point(&pts).distance;
            if expected > 1e-9 {
                assert!(
                    (got - expected).abs() <= 1e-9 * expected.max(1.0),
                    "case {case}: {got} vs {expected}"
                );
            } else {
                assert!(got < 1e-9, "case {case}: {got} vs {expected}");
            }
        }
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
            let pts = test_cloud(case, &mut next);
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

    /// Cloud `case` of the sign tests' checks: 4 to 8 wrenches around the origin.
    /// Every 4th has two pairs differing in their third coordinate only (4 wrenches
    /// exactly on one plane, like the cone edges of two fingers on one edge); every
    /// 6th has `w_2` within 1e-13..3e-12 (relative) of the plane of `w_0`, `w_1`
    /// through the origin, where the signs' certificate must hand over to the
    /// tolerances; every 5th has `w_2` on the segment `w_0 w_1`; every 7th is squashed
    /// flat; the scale cycles through 1, 1e-6 and 1e6.
    fn test_cloud(case: usize, next: &mut impl FnMut() -> f64) -> Vec<Vector3<f64>> {
        let m = 4 + case % 5;
        let scale = [1.0, 1e-6, 1e6][case % 3];
        let flat = if case.is_multiple_of(7) { 1e-9 } else { 1.0 };
        let mut pts: Vec<_> = (0..m)
            .map(|_| v(next(), next(), next() * flat) * scale)
            .collect();
        if case % 4 == 1 {
            pts[2] = v(pts[0].x, pts[0].y, next() * scale);
            pts[3] = v(pts[1].x, pts[1].y, next() * scale);
        }
        if case % 6 == 5 {
            let normal = pts[0].cross(&pts[1]).normalize();
            let offset = 1e-13 * (1.0 + 29.0 * next().abs()) * scale;
            pts[2] = pts[0] * next() + pts[1] * next() + normal * offset;
        }
        if case % 5 == 3 {
            pts[2] = pts[0] + (pts[1] - pts[0]) * next().abs();
        }
        pts
    }

    #[test]
    fn answers_do_not_change_with_extreme_scales() {
        // Scaling by a power of two is exact (short of subnormals), and every test is
        // scale invariant: force closure and epsilon at 2^-300 .. 2^300, where the
        // sign tests hand over to the tolerant searches, are those at scale 1.
        let mut next = signed_uniform(13u64);
        let mut closed = 0;
        for case in 0..3000 {
            let pts = test_cloud(case, &mut next);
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

    #[test]
    fn sign_test_agrees_with_the_pair_planes() {
        // The branch-free sign test (or its fallback) decides as the tolerant
        // pair-plane loop does, and its witness plane has every wrench on its side.
        let mut next = signed_uniform(12u64);
        let (mut closed, mut separated) = (0, 0);
        for case in 0..6000 {
            let pts = test_cloud(case, &mut next);
            let (fast, by_pairs) = (plane_test(&pts), plane_test_by_pairs(&pts));
            assert_eq!(
                fast == PlaneTest::ForceClosure,
                by_pairs == PlaneTest::ForceClosure,
                "case {case}"
            );
            match fast {
                PlaneTest::ForceClosure => closed += 1,
                PlaneTest::Separated { pair: (i, j), side } => {
                    separated += 1;
                    assert!(i < j && j < pts.len(), "case {case}");
                    let normal = pts[i].cross(&pts[j]) * side;
                    let s = max_norm(&pts);
                    let tol = 1e-12 * s * s * s;
                    assert!(pts.iter().all(|x| normal.dot(x) >= -tol), "case {case}");
                    assert!(pts.iter().any(|x| normal.dot(x) > tol), "case {case}");
                }
                PlaneTest::Flat => assert_eq!(by_pairs, PlaneTest::Flat, "case {case}"),
            }
        }
        assert!(
            closed > 800 && separated > 2000,
            "{closed} closed, {separated} separated"
        );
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

    #[test]
    fn nearly_parallel_pair_does_not_hide_a_separating_plane_issue_a() {
        // Two fingers on one edge of a rotated square at huge friction: all normal
        // parts point the same way, so no closure (found by the SciPy cross-check).
        let (c, s) = (0.5f64.cos(), 0.5f64.sin());
        let rot = |x: f64, y: f64| [c * x - s * y, s * x + c * y];
        let sq =
            crate::Polygon::new(&[rot(0., 0.), rot(1., 0.), rot(1., 1.), rot(0., 1.)]).unwrap();
        let cs = crate::contact::contacts_at_points(&sq, &[rot(0.3, 0.), rot(0.6, 0.)]).unwrap();
        for mu in [0.3, 1e3, 524288.0] {
            let w = crate::primitive_wrenches(&sq, &cs, mu);
            assert!(!is_force_closure(&w), "mu = {mu}");
            assert_eq!(epsilon(&w), 0.0);
        }
        assert_eq!(crate::quality::required_friction(&sq, &cs).0, f64::INFINITY);
    }
}
