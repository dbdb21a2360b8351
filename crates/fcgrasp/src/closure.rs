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
    let m = w.len();
    if m < 4 {
        return false;
    }
    let mut stack = [0.0f64; 64];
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
    let mut independent_pair = false;
    for i in 0..m {
        for j in (i + 1)..m {
            let d = w[i].cross(&w[j]);
            let dn = d.norm();
            if dn <= PLANE_TOLERANCE * norms[i] * norms[j] {
                continue;
            }
            independent_pair = true;
            let (mut above, mut below) = (false, false);
            for (x, &xn) in w.iter().zip(norms) {
                let side = d.dot(x);
                let tol = PLANE_TOLERANCE * dn * xn;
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
                return false;
            }
        }
    }
    independent_pair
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

/// Minimiser of `|sum_i a_i p_i|` over the affine hull of `points` (`sum a_i = 1`),
/// or `None` when the points are (numerically) affinely dependent.
fn affine_minimizer(points: &[Vector3<f64>]) -> Option<Vec<f64>> {
    let k = points.len();
    if k == 1 {
        return Some(vec![1.0]);
    }
    let p0 = points[0];
    let d: Vec<Vector3<f64>> = points[1..].iter().map(|p| p - p0).collect();
    let r = k - 1;
    let mut gram = Matrix3::<f64>::identity();
    let mut rhs = Vector3::<f64>::zeros();
    let mut trace = 0.0;
    for a in 0..r {
        for b in 0..r {
            gram[(a, b)] = d[a].dot(&d[b]);
        }
        rhs[a] = -d[a].dot(&p0);
        trace += gram[(a, a)];
    }
    let sub = gram.view((0, 0), (r, r)).clone_owned();
    let det = sub.determinant();
    if !(det.abs() > 1e-13 * trace.powi(r as i32)) {
        return None;
    }
    let beta = sub.lu().solve(&rhs.rows(0, r).clone_owned())?;
    let mut alpha = Vec::with_capacity(k);
    alpha.push(1.0 - beta.sum());
    alpha.extend(beta.iter());
    Some(alpha)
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
    let m = w.len();
    if m == 0 {
        return MinNormPoint {
            point: Vector3::zeros(),
            distance: f64::INFINITY,
            weights: Vec::new(),
        };
    }
    let scale = max_norm(w);
    let scale2 = scale * scale;
    let start = (0..m)
        .min_by(|&a, &b| w[a].norm_squared().total_cmp(&w[b].norm_squared()))
        .unwrap_or(0);
    let mut support: Vec<usize> = vec![start];
    let mut lambda: Vec<f64> = vec![1.0];
    let mut x = w[start];
    let combine = |support: &[usize], lambda: &[f64]| -> Vector3<f64> {
        support
            .iter()
            .zip(lambda)
            .fold(Vector3::zeros(), |acc, (&i, &l)| acc + w[i] * l)
    };
    'major: for _ in 0..(10 * m + 50) {
        let xx = x.norm_squared();
        if xx <= (1e-15 * scale).powi(2) {
            break;
        }
        let (j, xj) = (0..m)
            .map(|l| (l, x.dot(&w[l])))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((start, xx));
        if xx - xj <= 1e-15 * scale2 || support.contains(&j) || support.len() >= 4 {
            break;
        }
        support.push(j);
        lambda.push(0.0);
        for _ in 0..8 {
            let pts: Vec<Vector3<f64>> = support.iter().map(|&i| w[i]).collect();
            let Some(alpha) = affine_minimizer(&pts) else {
                // The new point is affinely dependent on the support: stop here.
                support.pop();
                lambda.pop();
                break 'major;
            };
            if alpha.iter().all(|&a| a > 1e-15) {
                lambda = alpha;
                x = combine(&support, &lambda);
                continue 'major;
            }
            let mut theta = 1.0f64;
            for (l, a) in lambda.iter().zip(&alpha) {
                if *a <= 1e-15 {
                    let denom = l - a;
                    if denom > 0.0 {
                        theta = theta.min(l / denom);
                    }
                }
            }
            for (l, a) in lambda.iter_mut().zip(&alpha) {
                *l = (1.0 - theta) * *l + theta * a;
            }
            // Drop the points whose weight reached zero (at least the smallest one).
            let smallest = (0..lambda.len())
                .min_by(|&a, &b| lambda[a].total_cmp(&lambda[b]))
                .unwrap_or(0);
            let mut keep_support = Vec::with_capacity(support.len());
            let mut keep_lambda = Vec::with_capacity(support.len());
            for (idx, (&s, &l)) in support.iter().zip(&lambda).enumerate() {
                if idx != smallest && l > 1e-15 {
                    keep_support.push(s);
                    keep_lambda.push(l);
                }
            }
            if keep_support.is_empty() {
                keep_support.push(support[smallest]);
                keep_lambda.push(1.0);
            }
            let total: f64 = keep_lambda.iter().sum();
            keep_lambda.iter_mut().for_each(|l| *l /= total);
            support = keep_support;
            lambda = keep_lambda;
            x = combine(&support, &lambda);
        }
    }
    let mut weights = vec![0.0; m];
    for (&i, &l) in support.iter().zip(&lambda) {
        weights[i] += l;
    }
    MinNormPoint {
        point: x,
        distance: x.norm(),
        weights,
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
    if w.is_empty() {
        return false;
    }
    is_force_closure(w) || min_norm_point(w).distance <= EQUILIBRIUM_TOLERANCE * max_norm(w)
}

/// Distance from the origin to the nearest facet plane of `conv(W)`, by enumerating
/// the planes through triples of wrenches that leave all others on one side.
/// Only meaningful when the origin is interior.
fn inradius_by_triples(w: &[Vector3<f64>], scale: f64) -> f64 {
    let m = w.len();
    let mut best = f64::INFINITY;
    let scale2 = scale * scale;
    for i in 0..m {
        for j in (i + 1)..m {
            let eij = w[j] - w[i];
            for k in (j + 1)..m {
                let normal = eij.cross(&(w[k] - w[i]));
                let nn = normal.norm();
                if nn <= 1e-13 * scale2 {
                    continue;
                }
                let u = normal / nn;
                let h = u.dot(&w[i]);
                // Rounding in u grows as the triple gets thinner.
                let tol = 1e-13 * scale * (scale2 / nn).max(1.0);
                let (mut above, mut below) = (false, false);
                for x in w {
                    let side = u.dot(x) - h;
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
                    best = best.min(h.abs());
                }
            }
        }
    }
    best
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
/// 0 when the grasp is not force closure.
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
    if !is_force_closure(w) {
        return 0.0;
    }
    let scale = max_norm(w);
    if w.len() > DIRECT_FACET_LIMIT {
        if let Some(r) = inradius_by_hull(w, scale) {
            return r;
        }
    }
    inradius_by_triples(w, scale)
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
    if is_force_closure(w) {
        return epsilon(w);
    }
    let distance = min_norm_point(w).distance;
    if distance <= EQUILIBRIUM_TOLERANCE * max_norm(w) {
        0.0
    } else {
        -distance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z)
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
        let tet = [v(1., 1., 1.), v(1., -1., -1.), v(-1., 1., -1.), v(-1., -1., 1.)];
        assert!(is_force_closure(&tet));
        // Regular tetrahedron with circumradius sqrt 3 has inradius sqrt(3)/3.
        assert!((epsilon(&tet) - 3f64.sqrt() / 3.0).abs() < 1e-12);
    }

    #[test]
    fn shifted_tetrahedron_has_negative_signed_epsilon() {
        let shift = v(0., 0., 2.0);
        let tet: Vec<_> = [v(1., 1., 1.), v(1., -1., -1.), v(-1., 1., -1.), v(-1., -1., 1.)]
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
        let pts = [v(1., 0., 0.), v(-1., 1., 0.), v(-1., -1., 0.), v(0., 0., 1.)];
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
        let mut state = 12345u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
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
}
