//! Snapping measured contacts onto the boundary: points within a given distance are projected, and moved off a convex corner by a small documented amount.

use super::contact::{Contact, BOUNDARY_TOLERANCE, VERTEX_TOLERANCE};
use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use nalgebra::Point2;

/// `snap=True` in Python: the snap distance as a fraction of `rho` (1 %).
pub const DEFAULT_SNAP_FRACTION: f64 = 0.01;
/// A point that projects onto a vertex (a convex corner, or within `1e-9` of an edge
/// length of one) is moved along the edge it projects onto to this parameter from
/// the vertex (`t = 1e-6` or `1 - 1e-6`), where the normal is defined.
pub const CORNER_OFFSET: f64 = 1e-6;

/// A user-given point snapped onto the boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snapped {
    /// The contact on the boundary.
    pub contact: Contact,
    /// Distance from the given point to the contact, in the polygon's units.
    pub distance: f64,
}

/// The contacts for measured points: each point within `snap` (in the polygon's
/// units; at least the boundary tolerance `1e-6 rho`) of the boundary is projected
/// onto its nearest edge, and one that lands on a vertex is moved [`CORNER_OFFSET`]
/// along that edge.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `snap` when it is negative or not finite;
/// [`Error::InvalidContact`] naming the point when it is not finite or farther than
/// `snap` from the boundary.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::snap_points, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let s = snap_points(&square, &[[0.5, -0.01], [1.0, 1.0]], 0.02).unwrap();
/// assert_eq!((s[0].contact.point.x, s[0].contact.point.y, s[0].distance), (0.5, 0.0, 0.01));
/// assert_eq!((s[1].contact.edge, s[1].contact.t), (1, 1.0 - 1e-6));
/// assert!(snap_points(&square, &[[0.5, 0.5]], 0.02).is_err());
/// ```
pub fn snap_points(polygon: &Polygon, points: &[[f64; 2]], snap: f64) -> Result<Vec<Snapped>> {
    if !(snap.is_finite() && snap >= 0.0) {
        return Err(Error::argument(
            "snap",
            format!(
                "must be a finite distance >= 0 in the polygon's units, got {}",
                short(snap)
            ),
        ));
    }
    let limit = snap.max(BOUNDARY_TOLERANCE * polygon.rho());
    points
        .iter()
        .enumerate()
        .map(|(i, &[x, y])| {
            if !(x.is_finite() && y.is_finite()) {
                return Err(Error::InvalidContact(format!(
                    "contact {i} is ({x}, {y}); coordinates must be finite numbers"
                )));
            }
            let given = Point2::new(x, y);
            let proj = polygon.project(given);
            if !(proj.distance <= limit) {
                return Err(Error::InvalidContact(format!(
                    "contact {i} at ({x}, {y}) is {} from the boundary, farther than the snap distance {}",
                    short(proj.distance),
                    short(limit)
                )));
            }
            let t = if proj.t < VERTEX_TOLERANCE {
                CORNER_OFFSET
            } else if proj.t > 1.0 - VERTEX_TOLERANCE {
                1.0 - CORNER_OFFSET
            } else {
                proj.t
            };
            let contact = Contact::on_edge(polygon, proj.edge, t)?;
            let distance = if t == proj.t {
                proj.distance
            } else {
                (contact.point - given).norm()
            };
            Ok(Snapped { contact, distance })
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::rectangle;

    #[test]
    fn points_off_a_convex_corner_go_just_beside_it() {
        let sq = rectangle(1.0, 1.0);
        // Outside the corner (1, 0): nearest boundary point is the vertex.
        let s = snap_points(&sq, &[[1.005, -0.005]], 0.01).unwrap();
        let c = s[0].contact;
        assert_eq!(c.edge, 0);
        assert!((c.t - (1.0 - CORNER_OFFSET)).abs() < 1e-15);
        assert!((s[0].distance - (c.point - Point2::new(1.005, -0.005)).norm()).abs() < 1e-15);
        // Points within the plain tolerance need no snap distance.
        assert!(snap_points(&sq, &[[0.3, 1e-8]], 0.0).is_ok());
        let err = snap_points(&sq, &[[0.3, 0.2]], 0.1)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("contact 0 at (0.3, 0.2) is 0.2 from the boundary"),
            "{err}"
        );
        assert!(snap_points(&sq, &[[0.3, 0.0]], -1.0).is_err());
    }
}
