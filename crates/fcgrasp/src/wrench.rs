//! Planar wrenches of contact forces and the primitive wrenches of Coulomb friction cones.

use crate::contact::Contact;
use crate::polygon::Polygon;
use nalgebra::{Point2, Vector2, Vector3};

/// The frame that turns forces into wrenches: the torque origin `c` and scale `rho`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchFrame {
    /// Torque reference point (the polygon's area centroid).
    pub centroid: Point2<f64>,
    /// Torque scale (the polygon's `rho`).
    pub rho: f64,
}

impl WrenchFrame {
    /// The frame of a polygon.
    pub fn of(polygon: &Polygon) -> Self {
        WrenchFrame {
            centroid: polygon.centroid(),
            rho: polygon.rho(),
        }
    }

    /// Wrench `(f_x, f_y, cross(p - c, f) / rho)` of force `f` applied at `p`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::WrenchFrame;
    /// use nalgebra::{Point2, Vector2};
    /// let frame = WrenchFrame { centroid: Point2::origin(), rho: 2.0 };
    /// let w = frame.wrench(Point2::new(1.0, 0.0), Vector2::new(0.0, 1.0));
    /// assert_eq!((w.x, w.y, w.z), (0.0, 1.0, 0.5));
    /// ```
    pub fn wrench(&self, point: Point2<f64>, force: Vector2<f64>) -> Vector3<f64> {
        let r = point - self.centroid;
        // `+ 0.0` turns a negative zero torque into a positive one.
        Vector3::new(force.x, force.y, r.perp(&force) / self.rho + 0.0)
    }
}

/// The primitive wrenches of a grasp, two per contact (`n + mu tau`, `n - mu tau`)
/// when `mu > 0`, one (`n`) when `mu = 0`, in contact order.
///
/// # Example
/// ```
/// use fcgrasp::{contact::contacts_at_points, primitive_wrenches, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let contacts = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// assert_eq!(primitive_wrenches(&square, &contacts, 0.3).len(), 4);
/// assert_eq!(primitive_wrenches(&square, &contacts, 0.0).len(), 2);
/// ```
pub fn primitive_wrenches(polygon: &Polygon, contacts: &[Contact], mu: f64) -> Vec<Vector3<f64>> {
    let mut out = Vec::with_capacity(2 * contacts.len());
    push_primitive_wrenches(&WrenchFrame::of(polygon), contacts, mu, &mut out);
    out
}

/// Appends the primitive wrenches to `out` (allocation-free form of [`primitive_wrenches`]).
pub fn push_primitive_wrenches(
    frame: &WrenchFrame,
    contacts: &[Contact],
    mu: f64,
    out: &mut Vec<Vector3<f64>>,
) {
    for c in contacts {
        push_contact_wrenches(frame, c.point, c.normal, c.tangent, mu, out);
    }
}

/// Appends the primitive wrenches of one contact at `point` with unit inward normal
/// `normal` and unit edge direction `tangent`.
#[inline]
pub(crate) fn push_contact_wrenches(
    frame: &WrenchFrame,
    point: Point2<f64>,
    normal: Vector2<f64>,
    tangent: Vector2<f64>,
    mu: f64,
    out: &mut Vec<Vector3<f64>>,
) {
    if mu > 0.0 {
        out.push(frame.wrench(point, normal + tangent * mu));
        out.push(frame.wrench(point, normal - tangent * mu));
    } else {
        out.push(frame.wrench(point, normal));
    }
}

/// The wrenches of each contact's unit normal and unit tangent forces, `(N_i, T_i)`:
/// any admissible force `a n + b tau` has wrench `a N_i + b T_i`.
pub fn normal_and_tangent_wrenches(
    frame: &WrenchFrame,
    contacts: &[Contact],
) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    contacts
        .iter()
        .map(|c| {
            (
                frame.wrench(c.point, c.normal),
                frame.wrench(c.point, c.tangent),
            )
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::contact::contacts_at_points;

    #[test]
    fn opposite_midpoints_of_square_have_zero_torque() {
        let sq = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
        let cs = contacts_at_points(&sq, &[[1.0, 0.0], [1.0, 2.0]]).unwrap();
        let w = primitive_wrenches(&sq, &cs, 0.0);
        assert_eq!(w[0], Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(w[1], Vector3::new(0.0, -1.0, 0.0));
    }

    #[test]
    fn friction_edges_carry_tangent_torque() {
        let sq = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
        let cs = contacts_at_points(&sq, &[[1.0, 0.0]]).unwrap();
        let w = primitive_wrenches(&sq, &cs, 0.5);
        // Force (0.5, 1) at (1, 0); r = (0, -1); cross = 0*1 - (-1)(0.5) = 0.5; rho = sqrt 2.
        let rho = 2f64.sqrt();
        assert!((w[0] - Vector3::new(0.5, 1.0, 0.5 / rho)).norm() < 1e-15);
        assert!((w[1] - Vector3::new(-0.5, 1.0, -0.5 / rho)).norm() < 1e-15);
    }
}
