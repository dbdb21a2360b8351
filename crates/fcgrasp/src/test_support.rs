//! Fixtures shared by the unit tests: the one pseudo-random generator, polygons and wrench clouds.

#![allow(clippy::unwrap_used)]

use crate::geometry::Polygon;
use nalgebra::Vector3;

/// The tests' one pseudo-random generator: Knuth's 64-bit LCG (MMIX constants).
#[derive(Debug, Clone)]
pub(crate) struct Lcg {
    state: u64,
}

impl Lcg {
    /// The generator whose state starts at `seed`.
    pub(crate) fn new(seed: u64) -> Lcg {
        Lcg { state: seed }
    }

    /// The next state.
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.state = self
            .state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.state
    }

    /// A number in [-1, 1) from the state's top 53 bits.
    pub(crate) fn signed(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// The `w x h` rectangle with a corner at the origin, counter-clockwise from it.
pub(crate) fn rectangle(w: f64, h: f64) -> Polygon {
    Polygon::new(&[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]).unwrap()
}

/// The regular `n`-gon inscribed in the unit circle, vertex 0 at `(1, 0)`.
pub(crate) fn regular(n: usize) -> Polygon {
    let v: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&v).unwrap()
}

/// A U: a 3 x 3 square with a 1-wide slot cut down to y = 1.
pub(crate) fn u_shape() -> Polygon {
    Polygon::new(&[
        [0., 0.],
        [3., 0.],
        [3., 3.],
        [2., 3.],
        [2., 1.],
        [1., 1.],
        [1., 3.],
        [0., 3.],
    ])
    .unwrap()
}

pub(crate) fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

/// A deterministic stream of numbers in [-1, 1) (see [`Lcg::signed`]).
pub(crate) fn signed_uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut lcg = Lcg::new(seed);
    move || lcg.signed()
}

pub(crate) fn octahedron() -> Vec<Vector3<f64>> {
    vec![
        v(1., 0., 0.),
        v(-1., 0., 0.),
        v(0., 1., 0.),
        v(0., -1., 0.),
        v(0., 0., 1.),
        v(0., 0., -1.),
    ]
}

/// Distance from the origin to triangle / segment / point, by an independent
/// route: clamped barycentric projection on every face of every subset.
pub(crate) fn brute_force_distance(w: &[Vector3<f64>]) -> f64 {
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

/// Wrench cloud `case` of the closure tests: 4 to 8 wrenches around the origin.
/// Every 4th has two pairs differing in their third coordinate only (4 wrenches
/// exactly on one plane, like the cone edges of two fingers on one edge); every
/// 6th has `w_2` within 1e-13..3e-12 (relative) of the plane of `w_0`, `w_1`
/// through the origin, where the signs' certificate must hand over to the
/// tolerances; every 5th has `w_2` on the segment `w_0 w_1`; every 7th is squashed
/// flat; the scale cycles through 1, 1e-6 and 1e6.
pub(crate) fn wrench_cloud(case: usize, next: &mut impl FnMut() -> f64) -> Vec<Vector3<f64>> {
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
