//! Wolfe's minimum-norm point of the convex hull of a set of wrenches, and its distance from the origin.

use nalgebra::{Matrix3, Vector3};

/// The largest norm of the wrenches (0 for none).
pub(super) fn max_norm(w: &[Vector3<f64>]) -> f64 {
    w.iter().map(|x| x.norm()).fold(0.0, f64::max)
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

/// Four wrenches whose tetrahedron holds the origin, where Wolfe's algorithm ends on
/// one (it does when the origin lies inside `conv(W)`, unless rounding stops it
/// first); `None` where it ends elsewhere. A candidate, not a proof: the caller checks
/// the tetrahedron itself.
pub(super) fn enclosing_tetrahedron(w: &[Vector3<f64>]) -> Option<[usize; 4]> {
    if w.len() < 4 {
        return None;
    }
    let (x, simplex) = wolfe(w);
    (simplex.len == 4 && x == Vector3::zeros()).then_some(simplex.index)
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::{brute_force_distance, signed_uniform, v};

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
}
