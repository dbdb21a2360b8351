//! Contact points on a polygon's boundary, their frames (edge, parameter, normal, tangent) and the snapping of user-given points.

use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use crate::record;
use nalgebra::{Point2, Vector2};

/// Contacts closer than this fraction of the edge length to a vertex have no normal.
pub const VERTEX_TOLERANCE: f64 = 1e-9;
/// Whether parameter `t` along an edge is a contact's: within `[0, 1]` and not within
/// [`VERTEX_TOLERANCE`] of a vertex (false for NaN). The one rule of [`Contact::on_edge`]
/// and of the snapping of points.
#[inline]
pub(crate) fn off_vertex(t: f64) -> bool {
    (VERTEX_TOLERANCE..=1.0 - VERTEX_TOLERANCE).contains(&t)
}

/// A user-given contact may lie at most this fraction of `rho` off the boundary.
pub const BOUNDARY_TOLERANCE: f64 = 1e-6;

/// A point contact on an edge, with its frame.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Contact {
    /// Index of the edge in the caller's vertex order.
    pub edge: usize,
    /// Parameter along the edge, strictly inside `(0, 1)`.
    pub t: f64,
    /// Perimeter coordinate in `[0, 1)`.
    pub s: f64,
    /// The contact point on the boundary.
    pub point: Point2<f64>,
    /// Unit inward normal `n`.
    pub normal: Vector2<f64>,
    /// Unit edge direction `tau`.
    pub tangent: Vector2<f64>,
}

impl Contact {
    /// The contact at parameter `t` of edge `edge`.
    ///
    /// # Errors
    /// [`Error::InvalidContact`] when `edge` is out of range or `t` is not finite,
    /// outside `[0, 1]`, or within `1e-9` of an edge length of a vertex.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Contact, Polygon};
    /// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let c = Contact::on_edge(&square, 0, 0.5).unwrap();
    /// assert_eq!((c.point.x, c.point.y, c.s), (0.5, 0.0, 0.125));
    /// assert!(Contact::on_edge(&square, 0, 0.0).is_err());
    /// ```
    pub fn on_edge(polygon: &Polygon, edge: usize, t: f64) -> Result<Contact> {
        let n = polygon.n_edges();
        if edge >= n {
            return Err(Error::InvalidContact(format!(
                "edge {edge} does not exist; the polygon has {n} edges"
            )));
        }
        if !(0.0..=1.0).contains(&t) {
            return Err(Error::InvalidContact(format!(
                "parameter t = {t} on edge {edge} is outside [0, 1]"
            )));
        }
        if !off_vertex(t) {
            let vertex = if t < 0.5 {
                edge
            } else {
                polygon.next_vertex(edge)
            };
            return Err(Error::InvalidContact(format!(
                "the contact on edge {edge} at t = {t} is at vertex {vertex}, where the normal is undefined"
            )));
        }
        Ok(Contact::checked(
            polygon,
            edge,
            t,
            polygon.point_on_edge(edge, t),
        ))
    }

    /// The contact at an already validated place.
    fn checked(polygon: &Polygon, edge: usize, t: f64, point: Point2<f64>) -> Contact {
        Contact {
            edge,
            t,
            s: polygon.perimeter_coordinate(edge, t),
            point,
            normal: polygon.inward_normal(edge),
            tangent: polygon.edge_direction(edge),
        }
    }

    /// The contact at perimeter coordinate `s` (wrapped into `[0, 1)`).
    ///
    /// # Errors
    /// [`Error::InvalidContact`] when `s` is not finite or falls on a vertex.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Contact, Polygon};
    /// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// assert_eq!(Contact::at_perimeter(&square, 0.375).unwrap().edge, 1);
    /// ```
    pub fn at_perimeter(polygon: &Polygon, s: f64) -> Result<Contact> {
        if !s.is_finite() {
            return Err(Error::InvalidContact(format!(
                "perimeter coordinate {s} is not a finite number"
            )));
        }
        let (edge, t) = polygon.locate(s);
        Contact::on_edge(polygon, edge, t)
    }

    /// The contact at a user-given point, which must lie on the boundary.
    ///
    /// `index` is the contact's position in the caller's list, used in messages.
    ///
    /// # Errors
    /// [`Error::InvalidContact`] when the point is not finite, lies farther than
    /// `1e-6 rho` from the boundary, or sits on a vertex.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Contact, Polygon};
    /// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let c = Contact::at_point(&square, 0, [1.0, 0.25]).unwrap();
    /// assert_eq!((c.edge, c.t), (1, 0.25));
    /// let err = Contact::at_point(&square, 2, [0.5, 0.5]).unwrap_err();
    /// assert!(err.to_string().contains("contact 2 at (0.5, 0.5) is 0.5 from the boundary"));
    /// ```
    pub fn at_point(polygon: &Polygon, index: usize, point: [f64; 2]) -> Result<Contact> {
        let [x, y] = point;
        match snap(polygon, point) {
            Ok(proj) => Ok(Contact::checked(polygon, proj.edge, proj.t, proj.point)),
            Err(Fault::NotFinite) => Err(Error::InvalidContact(format!(
                "contact {index} is ({x}, {y}); coordinates must be finite numbers"
            ))),
            Err(Fault::OffBoundary(distance)) => Err(Error::InvalidContact(format!(
                "contact {index} at ({x}, {y}) is {} from the boundary (tolerance {}); to project measured contacts onto the boundary, pass snap= a distance in the polygon's units, or snap=True for 1 % of rho",
                short(distance),
                short(BOUNDARY_TOLERANCE * polygon.rho())
            ))),
            Err(Fault::AtVertex { edge, t }) => {
                // `on_edge` words the vertex case.
                let reason = match Contact::on_edge(polygon, edge, t) {
                    Err(Error::InvalidContact(msg)) => msg,
                    _ => format!("the contact on edge {edge} at t = {t} is at a vertex"),
                };
                Err(Error::InvalidContact(format!(
                    "contact {index} at ({x}, {y}): {reason}"
                )))
            }
        }
    }
}

/// Why a point is not a contact; worded into a message only when it is reported.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Fault {
    NotFinite,
    OffBoundary(f64),
    AtVertex { edge: usize, t: f64 },
}

/// The one decision of whether a user-given point is a contact: finite, within
/// `1e-6 rho` of the boundary, and not within `1e-9` of an edge length of a vertex.
#[inline]
pub(crate) fn snap(polygon: &Polygon, point: [f64; 2]) -> std::result::Result<Snapped, Fault> {
    let [x, y] = point;
    if !x.is_finite() || !y.is_finite() {
        return Err(Fault::NotFinite);
    }
    let (edge, t, point) = polygon
        .project_within(Point2::new(x, y), BOUNDARY_TOLERANCE * polygon.rho())
        .map_err(Fault::OffBoundary)?;
    if !off_vertex(t) {
        return Err(Fault::AtVertex { edge, t });
    }
    Ok(Snapped { edge, t, point })
}

/// A point accepted by [`snap`]: the edge, parameter and boundary point it snaps to.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Snapped {
    /// The edge.
    pub(crate) edge: usize,
    /// The parameter along it.
    pub(crate) t: f64,
    /// The boundary point.
    pub(crate) point: Point2<f64>,
}

/// Contacts for a list of user-given points (see [`Contact::at_point`]).
///
/// # Errors
/// The first contact's error, naming its index.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// assert_eq!(cs[1].edge, 2);
/// ```
pub fn contacts_at_points(polygon: &Polygon, points: &[[f64; 2]]) -> Result<Vec<Contact>> {
    let mut contacts = Vec::with_capacity(points.len());
    contacts_at_points_into(polygon, points, &mut contacts)?;
    Ok(contacts)
}

/// [`contacts_at_points`] into a reused buffer (cleared first).
///
/// # Errors
/// As [`contacts_at_points`].
///
/// # Example
/// ```
/// use fcgrasp::{grasp::{contacts_at_points, contacts_at_points_into}, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let mut out = contacts_at_points(&square, &[[0.0, 0.5]]).unwrap();
/// contacts_at_points_into(&square, &[[0.5, 0.0], [1.0, 0.25]], &mut out).unwrap();
/// assert_eq!(out.len(), 2); // the earlier contact is gone
/// assert_eq!((out[0].edge, out[1].edge, out[1].t), (0, 1, 0.25));
/// let err = contacts_at_points_into(&square, &[[0.5, 0.0], [0.5, 0.5]], &mut out).unwrap_err();
/// assert!(err.to_string().contains("contact 1 at (0.5, 0.5)"));
/// ```
pub fn contacts_at_points_into(
    polygon: &Polygon,
    points: &[[f64; 2]],
    out: &mut Vec<Contact>,
) -> Result<()> {
    out.clear();
    for (i, &p) in points.iter().enumerate() {
        out.push(Contact::at_point(polygon, i, p)?);
    }
    Ok(())
}

/// A list of contacts shows as six columns: `n_fingers` and, per contact, the
/// point, the edge, `t`, `s` and the inward normal (the tangent follows from the
/// edge and is not shown).
impl record::Column for Vec<Contact> {
    fn describe(
        name: &'static str,
        _doc: &'static str,
        _null_means: f64,
        out: &mut Vec<record::Field>,
    ) {
        let nan = f64::NAN;
        out.extend([
            record::field(
                "n_fingers",
                record::Kind::Count,
                "Number of fingers (contacts) k.",
                nan,
            ),
            record::field(
                name,
                record::Kind::Points,
                "Contact points (k, 2), in the polygon's units.",
                nan,
            ),
            record::field(
                "edges",
                record::Kind::Indices,
                "Edge of each contact (k,), in the caller's vertex order.",
                nan,
            ),
            record::field(
                "t",
                record::Kind::Floats,
                "Parameter of each contact along its edge (k,), in (0, 1).",
                nan,
            ),
            record::field(
                "s",
                record::Kind::Floats,
                "Perimeter coordinate of each contact (k,), in [0, 1).",
                nan,
            ),
            record::field(
                "normals",
                record::Kind::Points,
                "Unit inward normal at each contact (k, 2).",
                nan,
            ),
        ]);
    }
    fn push(&self, out: &mut Vec<record::Value>) {
        out.extend([
            record::Value::Count(self.len()),
            record::Value::Points(self.iter().map(|c| [c.point.x, c.point.y]).collect()),
            record::Value::Indices(self.iter().map(|c| c.edge).collect()),
            record::Value::Floats(self.iter().map(|c| c.t).collect()),
            record::Value::Floats(self.iter().map(|c| c.s).collect()),
            record::Value::Points(self.iter().map(|c| [c.normal.x, c.normal.y]).collect()),
        ]);
    }
}

/// An optional list of contacts (a construction that may not reach its contacts)
/// shows as two columns: the points and their `t`.
impl record::Column for Option<Vec<Contact>> {
    fn describe(
        name: &'static str,
        doc: &'static str,
        null_means: f64,
        out: &mut Vec<record::Field>,
    ) {
        out.extend([
            record::Field {
                optional: true,
                ..record::field(name, record::Kind::Points, doc, null_means)
            },
            record::Field {
                optional: true,
                ..record::field(
                    "t",
                    record::Kind::Floats,
                    "Parameter of each contact along its edge, in (0, 1).",
                    null_means,
                )
            },
        ]);
    }
    fn push(&self, out: &mut Vec<record::Value>) {
        match self {
            None => out.extend([record::Value::Missing, record::Value::Missing]),
            Some(contacts) => out.extend([
                record::Value::Points(contacts.iter().map(|c| [c.point.x, c.point.y]).collect()),
                record::Value::Floats(contacts.iter().map(|c| c.t).collect()),
            ]),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::rectangle;

    fn square() -> Polygon {
        rectangle(1.0, 1.0)
    }

    #[test]
    fn contact_at_vertex_is_rejected() {
        let err = Contact::at_point(&square(), 1, [1.0, 0.0]).unwrap_err();
        assert!(err.to_string().contains("vertex"), "{err}");
    }

    #[test]
    fn contact_slightly_off_boundary_is_snapped() {
        let c = Contact::at_point(&square(), 0, [0.3, -1e-8]).unwrap();
        assert_eq!(c.point, Point2::new(0.3, 0.0));
        assert_eq!(c.normal, Vector2::new(0.0, 1.0));
    }

    #[test]
    fn perimeter_wraps_around() {
        let a = Contact::at_perimeter(&square(), 0.3).unwrap();
        let b = Contact::at_perimeter(&square(), 2.3).unwrap();
        let c = Contact::at_perimeter(&square(), -0.7).unwrap();
        assert!((a.point - b.point).norm() < 1e-12 && (a.point - c.point).norm() < 1e-12);
    }
}
