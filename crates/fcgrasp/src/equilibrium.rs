//! Equilibrium of three applied forces of given directions (the paper's Mishra section).
//!
//! The analysis gives the rank of the 3 x 3 wrench matrix, `conv(w1, w2) ∩ lin(w3)`, the
//! origin in the relative interior of `conv(w1, w2, w3)` and the force magnitudes.
//!
//! The unit forces `u_i` applied at the contacts have wrenches
//! `w_i = (u_ix, u_iy, cross(p_i - c, u_i) / rho)`, the columns of `A`. Everything
//! follows from the null space of `A`:
//!
//! * rank 3: `A f = 0` only for `f = 0`; no equilibrium, no intersection;
//! * rank 2 (the three lines of action meet in one point, or are parallel): the null
//!   space is spanned by one `x`. `conv(w1, w2)` meets `lin(w3)` iff `x1, x2` have
//!   the same sign (a zero counts as either), the origin is in the relative interior
//!   of `conv(w1, w2, w3)` iff all three components have one strict sign, and an
//!   equilibrium with non-negative magnitudes exists iff all have one weak sign;
//! * rank 1 (all three forces on one line): `conv(w1, w2)` lies on `lin(w3)`; an
//!   equilibrium exists iff the forces do not all point the same way, and then it can
//!   have every magnitude positive.
//!
//! The rank counts singular values above [`RANK_TOLERANCE`] times the largest;
//! null-vector components within [`COMPONENT_TOLERANCE`] of the largest count as 0.

use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::grasp::wrench::WrenchFrame;
use nalgebra::{Matrix3, Vector2, Vector3};

/// Relative size under which a singular value of the wrench matrix counts as zero.
pub const RANK_TOLERANCE: f64 = 1e-10;
/// Relative size under which a component of the null vector counts as zero.
pub const COMPONENT_TOLERANCE: f64 = 1e-9;

crate::record! {
    /// What the three-force analysis reports.
    #[derive(Debug, Clone, PartialEq)]
    pub struct ThreeForceEquilibrium {
        /// The contacts, in the caller's order.
        pub contacts: Vec<Contact>,
        /// The unit force directions (3, 2).
        pub directions: [Vector2<f64>; 3],
        /// The wrench matrix A (3, 3): column i is the wrench of unit force i.
        pub wrenches: [Vector3<f64>; 3],
        /// Numerical rank of A (1, 2 or 3); 2 when the lines of action meet in one point.
        pub rank: usize,
        /// Whether conv(w1, w2) meets the line lin(w3).
        pub conv_meets_lin: bool,
        /// Whether the origin lies in the relative interior of conv(w1, w2, w3): an equilibrium with every magnitude positive.
        pub origin_in_interior: bool,
        /// Whether non-negative magnitudes, not all zero, balance the three forces.
        pub equilibrium: bool,
        /// Magnitudes (3,) >= 0 summing to 1 that balance, when they exist (all positive whenever origin_in_interior).
        pub magnitudes: Option<[f64; 3]>,
    }
}

/// Zeroes components within `COMPONENT_TOLERANCE` of the largest and returns the
/// signs (-1, 0, 1).
fn signs(x: &Vector3<f64>) -> [i8; 3] {
    let largest = x.amax();
    let mut out = [0i8; 3];
    for (slot, v) in out.iter_mut().zip(x.iter()) {
        if v.abs() > COMPONENT_TOLERANCE * largest {
            *slot = if *v > 0.0 { 1 } else { -1 };
        }
    }
    out
}

/// Analyses three forces of the given directions applied at three contacts.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `contacts` unless there are exactly 3, or
/// `directions` unless there are 3 finite, non-zero directions (the message names
/// the bad one).
///
/// # Example
/// ```
/// use fcgrasp::{equilibrium::three_force_equilibrium, grasp::contacts_at_points, Polygon};
/// let h = 3f64.sqrt() / 2.0;
/// let triangle = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap();
/// let mids = [[0.5, 0.0], [0.75, h / 2.0], [0.25, h / 2.0]];
/// let cs = contacts_at_points(&triangle, &mids).unwrap();
/// // The inward normals at the midpoints meet at the centroid and balance.
/// let dirs: Vec<[f64; 2]> = cs.iter().map(|c| [c.normal.x, c.normal.y]).collect();
/// let r = three_force_equilibrium(&triangle, &cs, &dirs).unwrap();
/// assert_eq!(r.rank, 2);
/// assert!(r.conv_meets_lin && r.origin_in_interior);
/// let f = r.magnitudes.unwrap();
/// assert!(f.iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-12));
/// ```
pub fn three_force_equilibrium(
    polygon: &Polygon,
    contacts: &[Contact],
    directions: &[[f64; 2]],
) -> Result<ThreeForceEquilibrium> {
    if contacts.len() != 3 {
        return Err(Error::argument(
            "contacts",
            format!(
                "the three-force analysis needs exactly 3 contacts, got {}",
                contacts.len()
            ),
        ));
    }
    if directions.len() != 3 {
        return Err(Error::argument(
            "directions",
            format!(
                "needs one direction per contact (3), got {}",
                directions.len()
            ),
        ));
    }
    let mut units = [Vector2::zeros(); 3];
    for (i, (slot, d)) in units.iter_mut().zip(directions).enumerate() {
        let v = Vector2::new(d[0], d[1]);
        let norm = v.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(Error::argument(
                "directions",
                format!(
                    "direction {i} is ({}, {}); it must be a finite, non-zero vector",
                    short(d[0]),
                    short(d[1])
                ),
            ));
        }
        *slot = v / norm;
    }
    let frame = WrenchFrame::of(polygon);
    let wrenches = [0, 1, 2].map(|i| frame.wrench(contacts[i].point, units[i]));
    let a = Matrix3::from_columns(&wrenches);
    let svd = a.svd(false, true);
    let sigma = svd.singular_values;
    let largest = sigma.max();
    let rank = sigma
        .iter()
        .filter(|&&s| s > RANK_TOLERANCE * largest)
        .count()
        .max(1);
    let (conv_meets_lin, origin_in_interior, magnitudes) = match rank {
        3 => (false, false, None),
        2 => {
            let smallest = (0..3)
                .min_by(|&i, &j| sigma[i].total_cmp(&sigma[j]))
                .unwrap_or(2);
            let x: Vector3<f64> = match &svd.v_t {
                Some(v_t) => v_t.row(smallest).transpose(),
                None => Vector3::zeros(),
            };
            let s = signs(&x);
            let meets = s[0] * s[1] >= 0;
            let positive = s.iter().all(|&v| v >= 0);
            let negative = s.iter().all(|&v| v <= 0);
            let interior = s.iter().all(|&v| v == 1) || s.iter().all(|&v| v == -1);
            let magnitudes = if positive || negative {
                let mut f = [0.0; 3];
                for i in 0..3 {
                    f[i] = if s[i] == 0 { 0.0 } else { x[i].abs() };
                }
                let total: f64 = f.iter().sum();
                Some(f.map(|v| v / total))
            } else {
                None
            };
            (meets, interior, magnitudes)
        }
        _ => {
            // All wrenches on one line: w_i = sign_i |w_i| e.
            let reference = (0..3)
                .max_by(|&i, &j| wrenches[i].norm().total_cmp(&wrenches[j].norm()))
                .unwrap_or(0);
            let sign: Vec<bool> = wrenches
                .iter()
                .map(|w| w.dot(&wrenches[reference]) > 0.0)
                .collect();
            let ups = sign.iter().filter(|&&s| s).count();
            let downs = 3 - ups;
            if downs == 0 {
                (true, false, None)
            } else {
                // Magnitude 1 / (count |w_i|) on each side balances the two sides.
                let mut f = [0.0; 3];
                for i in 0..3 {
                    let group = if sign[i] { ups } else { downs };
                    f[i] = 1.0 / (group as f64 * wrenches[i].norm());
                }
                let total: f64 = f.iter().sum();
                (true, true, Some(f.map(|v| v / total)))
            }
        }
    };
    Ok(ThreeForceEquilibrium {
        contacts: contacts.to_vec(),
        directions: units,
        wrenches,
        rank,
        conv_meets_lin,
        origin_in_interior,
        equilibrium: magnitudes.is_some(),
        magnitudes,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::grasp::contact::contacts_at_points;
    use crate::test_support::rectangle;

    fn square() -> Polygon {
        rectangle(2.0, 2.0)
    }

    fn run(points: &[[f64; 2]], dirs: &[[f64; 2]]) -> ThreeForceEquilibrium {
        let p = square();
        let cs = contacts_at_points(&p, points).unwrap();
        three_force_equilibrium(&p, &cs, dirs).unwrap()
    }

    #[test]
    fn concurrent_forces_at_the_centre_balance() {
        // Bottom (1, 0) pushing up, and two forces from the top corners' sides
        // pointing at the centre (1, 1): left (0, 1.5) along (1, -0.5), right (2, 1.5)
        // along (-1, -0.5). Sum: (0, 1) a + (1, -0.5) b / |.| + (-1, -0.5) c / |.| = 0
        // gives b = c and a = (b + c) 0.5 / sqrt(1.25) = b / sqrt(1.25); a + 2 b = 1.
        let r = run(
            &[[1.0, 0.0], [0.0, 1.5], [2.0, 1.5]],
            &[[0.0, 1.0], [1.0, -0.5], [-1.0, -0.5]],
        );
        assert_eq!(r.rank, 2);
        assert!(r.conv_meets_lin && r.origin_in_interior);
        let f = r.magnitudes.unwrap();
        let b = 1.0 / (2.0 + 1.0 / 1.25f64.sqrt());
        assert!((f[1] - b).abs() < 1e-12 && (f[2] - b).abs() < 1e-12);
        assert!((f[0] - b / 1.25f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn reversing_one_force_breaks_equilibrium_but_keeps_the_line() {
        // As above with the bottom force pulling down: w1 lies on lin(-w1).
        let r = run(
            &[[1.0, 0.0], [0.0, 1.5], [2.0, 1.5]],
            &[[0.0, -1.0], [1.0, -0.5], [-1.0, -0.5]],
        );
        assert_eq!(r.rank, 2);
        // x ~ (-a, b, b): w2, w3 weights share a sign, so conv(w1, w2) meets lin(w3) fails.
        assert!(!r.conv_meets_lin);
        assert!(!r.origin_in_interior && r.magnitudes.is_none());
    }

    #[test]
    fn non_concurrent_forces_have_full_rank() {
        let r = run(
            &[[0.5, 0.0], [2.0, 1.5], [1.0, 2.0]],
            &[[0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]],
        );
        assert_eq!(r.rank, 3);
        assert!(!r.conv_meets_lin && !r.origin_in_interior && r.magnitudes.is_none());
    }

    #[test]
    fn two_opposite_forces_and_an_idle_third() {
        // (1, 0) up and (1, 2) down on one line; the third at (0, 1) pushing right
        // meets them at (1, 1) but cannot be balanced: its magnitude must be 0.
        let r = run(
            &[[1.0, 0.0], [1.0, 2.0], [0.0, 1.0]],
            &[[0.0, 1.0], [0.0, -1.0], [1.0, 0.0]],
        );
        assert_eq!(r.rank, 2);
        assert!(r.conv_meets_lin);
        assert!(!r.origin_in_interior);
        let f = r.magnitudes.unwrap();
        assert!((f[0] - 0.5).abs() < 1e-12 && (f[1] - 0.5).abs() < 1e-12 && f[2] == 0.0);
    }

    #[test]
    fn collinear_forces_have_rank_one() {
        let r = run(
            &[[1.0, 0.0], [1.0, 2.0], [1.0, 0.0]],
            &[[0.0, 1.0], [0.0, -1.0], [0.0, 2.0]],
        );
        assert_eq!(r.rank, 1);
        assert!(r.conv_meets_lin && r.origin_in_interior);
        let f = r.magnitudes.unwrap();
        assert!((f[1] - 0.5).abs() < 1e-12 && (f[0] - 0.25).abs() < 1e-12);
        let same = run(
            &[[1.0, 0.0], [1.0, 2.0], [1.0, 0.0]],
            &[[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]],
        );
        assert!(same.conv_meets_lin && !same.origin_in_interior && same.magnitudes.is_none());
    }

    #[test]
    fn bad_directions_are_named() {
        let p = square();
        let cs = contacts_at_points(&p, &[[1.0, 0.0], [1.0, 2.0], [0.0, 1.0]]).unwrap();
        let err =
            three_force_equilibrium(&p, &cs, &[[0.0, 1.0], [0.0, 0.0], [1.0, 0.0]]).unwrap_err();
        assert!(err.to_string().contains("direction 1 is (0, 0)"), "{err}");
        let err = three_force_equilibrium(&p, &cs[..2], &[[0.0, 1.0], [1.0, 0.0]]).unwrap_err();
        assert!(
            err.to_string().contains("exactly 3 contacts, got 2"),
            "{err}"
        );
    }
}
