//! The inradius of a force-closure wrench set: the nearest facet plane by every triple, by orientation signs or by parry's hull.

use super::plane::facet_plane;
use super::signs;
use nalgebra::Vector3;

/// Distance from the origin to the nearest facet plane of `conv(W)`, by enumerating
/// the planes through triples of wrenches that leave all others on one side.
/// Only meaningful when the origin is interior.
pub(super) fn inradius_by_triples(w: &[Vector3<f64>], scale: f64) -> f64 {
    if w.len() <= signs::SMALL_SET {
        inradius_by_orientations(w, scale)
    } else {
        inradius_by_every_triple(w, scale)
    }
}

/// [`inradius_by_triples`] testing the planes in enumeration order, skipping those no
/// nearer than the best facet so far.
pub(super) fn inradius_by_every_triple(w: &[Vector3<f64>], scale: f64) -> f64 {
    let m = w.len();
    let mut best = f64::INFINITY;
    let scale2 = scale * scale;
    for i in 0..m {
        for j in (i + 1)..m {
            for k in (j + 1)..m {
                let (normal, offset, eij, eik) = facet_plane(w[i], w[j], w[k]);
                let nn = normal.norm();
                if nn <= 1e-13 * scale2 {
                    continue;
                }
                let u = normal * (1.0 / nn);
                let h = offset / nn;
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
                if is_facet(w, u, h, tol) {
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
pub(super) fn is_facet_within_tolerance(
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
    is_facet(w, normal, h, tol)
}

/// The facet test: whether the plane `normal . x = h` has every wrench of `w` on one
/// side, wrenches within `tol` of it (in units of `normal . x`) counting as on it.
///
/// Branch-free: whether a plane is a facet is unpredictable, and the sides of a few
/// points cost less than a mispredicted early exit.
#[inline(always)]
fn is_facet(w: &[Vector3<f64>], normal: Vector3<f64>, h: f64, tol: f64) -> bool {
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
pub(super) fn inradius_by_orientations(w: &[Vector3<f64>], scale: f64) -> f64 {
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
pub(super) fn inradius_by_hull(w: &[Vector3<f64>], scale: f64) -> Option<f64> {
    let points: Vec<_> = w.iter().map(|x| nalgebra::Point3::from(*x)).collect();
    let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(&points).ok()?;
    let mut best = f64::INFINITY;
    for tri in triangles {
        let [a, b, c] = tri.map(|i| vertices[i as usize].coords);
        let (normal, offset, _, _) = facet_plane(a, b, c);
        let nn = normal.norm();
        if nn <= 1e-13 * scale * scale {
            continue;
        }
        best = best.min((offset / nn).abs());
    }
    best.is_finite().then_some(best)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::super::min_norm::max_norm;
    use super::*;
    use crate::test_support::{octahedron, signed_uniform, v};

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
    fn a_coplanar_four_goes_to_the_tolerant_test_at_every_scale() {
        // w0..w3 lie on the plane 0.7 x + 1.5 y = 1 (w2, w3 are w0, w1 moved along
        // z): a face of the hull, whose 4 triples have an orientation that is 0 up
        // to rounding. Exactly those 4 must get the tolerant test, on both paths.
        let base: Vec<_> = [
            [1.0, 0.2, 0.3],
            [-0.5, 0.9, 0.1],
            [1.0, 0.2, -0.8],
            [-0.5, 0.9, -0.6],
            [-0.4, -1.0, 0.2],
            [0.1, -0.2, 1.0],
        ]
        .iter()
        .map(|x| Vector3::from(*x))
        .collect();
        for scale in [1.0, 1e-6, 1e6, 1e15] {
            let w: Vec<_> = base.iter().map(|x| x * scale).collect();
            let calls = std::cell::RefCell::new(Vec::new());
            let raw = signs::epsilon_by_signs(&w, |normal, h, eij, eik, largest| {
                calls.borrow_mut().push(h);
                is_facet_within_tolerance(&w, normal, h, eij, eik, largest)
            });
            assert_eq!(calls.borrow().len(), 4, "scale {scale}");
            let largest = w.iter().map(|x| x.norm()).fold(0.0, f64::max);
            let unit: Vec<_> = w.iter().map(|x| x / largest).collect();
            calls.borrow_mut().clear();
            let nearest2 = signs::nearest_facet(&unit, |normal, h, eij, eik| {
                calls.borrow_mut().push(h);
                is_facet_within_tolerance(&unit, normal, h, eij, eik, 1.0)
            });
            assert_eq!(calls.borrow().len(), 4, "scale {scale}");
            // And the answer is the inradius (SciPy's ConvexHull: 0.32723824337).
            let expected = 0.3272382433732687 * scale;
            let r = raw.unwrap();
            assert!(
                (r - expected).abs() <= 1e-12 * expected,
                "{r} vs {expected}"
            );
            let r = nearest2.sqrt() * largest;
            assert!(
                (r - expected).abs() <= 1e-12 * expected,
                "{r} vs {expected}"
            );
        }
    }
}
