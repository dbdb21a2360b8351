//! Planar wrenches of contact forces, the edges of Coulomb friction cones and the primitive wrenches of a grasp.

use super::contact::{snap, Contact};
use crate::geometry::{parameter_on_arc, Polygon};
use nalgebra::{Point2, Vector2, Vector3};
use std::ops::{Add, Mul, Sub};

/// The frame that turns forces into wrenches: the torque origin `c` and scale `rho`.
///
/// Its fields are read through [`WrenchFrame::centroid`] and [`WrenchFrame::rho`]:
/// the frame keeps `1 / rho` beside `rho`, so a frame is only ever made whole, by
/// [`WrenchFrame::new`] or [`WrenchFrame::of`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchFrame {
    /// Torque reference point (the polygon's area centroid).
    centroid: Point2<f64>,
    /// Torque scale (the polygon's `rho`).
    rho: f64,
    /// `1 / rho`, computed once: a torque is multiplied by it (a division costs
    /// several multiplications' time on the GA's hot path).
    inverse_rho: f64,
}

impl WrenchFrame {
    /// The frame of torque origin `centroid` and scale `rho`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::WrenchFrame;
    /// use nalgebra::Point2;
    /// let frame = WrenchFrame::new(Point2::new(1.0, 2.0), 4.0);
    /// assert_eq!((frame.centroid(), frame.rho()), (Point2::new(1.0, 2.0), 4.0));
    /// ```
    pub fn new(centroid: Point2<f64>, rho: f64) -> Self {
        WrenchFrame {
            centroid,
            rho,
            inverse_rho: 1.0 / rho,
        }
    }

    /// The torque reference point (a polygon's area centroid).
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Polygon, WrenchFrame};
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
    /// assert_eq!(WrenchFrame::of(&square).centroid(), square.centroid());
    /// ```
    pub fn centroid(&self) -> Point2<f64> {
        self.centroid
    }

    /// The torque scale (a polygon's `rho`).
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Polygon, WrenchFrame};
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
    /// assert_eq!(WrenchFrame::of(&square).rho(), square.rho());
    /// ```
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// The frame of a polygon.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{Polygon, WrenchFrame};
    /// use nalgebra::Point2;
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
    /// let frame = WrenchFrame::of(&square);
    /// // The centre (1, 1), and its distance sqrt 2 to the corners.
    /// assert!((frame.centroid() - Point2::new(1.0, 1.0)).norm() < 1e-12);
    /// assert!((frame.rho() - 2f64.sqrt()).abs() < 1e-12);
    /// ```
    pub fn of(polygon: &Polygon) -> Self {
        WrenchFrame::new(polygon.centroid(), polygon.rho())
    }

    /// Wrench `(f_x, f_y, cross(p - c, f) / rho)` of force `f` applied at `p` (the
    /// torque is multiplied by `1 / rho`, which may differ from the quotient in the
    /// last place).
    ///
    /// # Example
    /// ```
    /// use fcgrasp::WrenchFrame;
    /// use nalgebra::{Point2, Vector2};
    /// let frame = WrenchFrame::new(Point2::origin(), 2.0);
    /// let w = frame.wrench(Point2::new(1.0, 0.0), Vector2::new(0.0, 1.0));
    /// assert_eq!((w.x, w.y, w.z), (0.0, 1.0, 0.5));
    /// ```
    #[inline]
    pub fn wrench(&self, point: Point2<f64>, force: Vector2<f64>) -> Vector3<f64> {
        let r = point - self.centroid;
        // `+ 0.0` turns a negative zero torque into a positive one.
        Vector3::new(force.x, force.y, r.perp(&force) * self.inverse_rho + 0.0)
    }
}

/// The edges of a Coulomb friction cone of normal `n` and tangent `t` at friction
/// `mu`, passed to `push` in order: `n + t mu` and `n - t mu` when `mu > 0`, `n` alone
/// otherwise. The one formula of the cone edges, for forces (`Vector2`) and for
/// wrenches (`Vector3`, from the wrenches of the unit normal and tangent forces).
///
/// # Example
/// ```
/// use fcgrasp::grasp::wrench::cone_edges;
/// use nalgebra::Vector2;
/// let mut edges = Vec::new();
/// cone_edges(Vector2::new(0.0, 1.0), Vector2::new(1.0, 0.0), 0.5, |f| edges.push(f));
/// assert_eq!(edges, [Vector2::new(0.5, 1.0), Vector2::new(-0.5, 1.0)]);
/// ```
#[inline(always)]
pub fn cone_edges<V>(n: V, t: V, mu: f64, mut push: impl FnMut(V))
where
    V: Copy + Add<Output = V> + Sub<Output = V> + Mul<f64, Output = V>,
{
    if mu > 0.0 {
        push(n + t * mu);
        push(n - t * mu);
    } else {
        push(n);
    }
}

/// The primitive wrenches of a grasp, two per contact (`n + mu tau`, `n - mu tau`)
/// when `mu > 0`, one (`n`) when `mu = 0`, in contact order.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, primitive_wrenches, Polygon};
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
///
/// # Example
/// ```
/// use fcgrasp::{grasp::{contacts_at_points, push_primitive_wrenches}, Polygon, WrenchFrame};
/// use nalgebra::Vector3;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
/// let frame = WrenchFrame::of(&square);
/// let contacts = contacts_at_points(&square, &[[1.0, 0.0], [1.0, 2.0]]).unwrap();
/// let mut w = vec![Vector3::new(9.0, 9.0, 9.0)]; // kept: the wrenches are appended
/// push_primitive_wrenches(&frame, &contacts, 0.0, &mut w);
/// assert_eq!((w.len(), w[0]), (3, Vector3::new(9.0, 9.0, 9.0)));
/// // Without friction the inward normals, (0, 1) and (0, -1), through the centre: no torque.
/// assert!((w[1] - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
/// assert!((w[2] - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
/// // With friction two per contact; the first, force (0.5, 1) at (1, 0), lever (0, -1)
/// // from the centre: torque 0.5 / rho, rho = sqrt 2.
/// push_primitive_wrenches(&frame, &contacts, 0.5, &mut w);
/// assert_eq!(w.len(), 7);
/// assert!((w[3] - Vector3::new(0.5, 1.0, 0.5 / 2f64.sqrt())).norm() < 1e-12);
/// ```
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
    cone_edges(normal, tangent, mu, |force| {
        out.push(frame.wrench(point, force))
    });
}

/// What placing contacts on one edge needs, gathered once for many contacts: the
/// edge's first vertex and step as [`Polygon::point_on_edge`] uses them, and the
/// friction cone's edges as [`cone_edges`] builds them, so the wrenches written are
/// bit for bit those of [`push_contact_wrenches`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct ConeRow {
    /// The edge's first vertex.
    start: Point2<f64>,
    /// From the first vertex to the second.
    delta: Vector2<f64>,
    /// The cone's edges, `forces[..cones]` (2 with friction, else 1).
    forces: [Vector2<f64>; 2],
}

impl ConeRow {
    /// The row of edge `edge` of `polygon` at friction `mu`.
    #[inline]
    pub(crate) fn of(polygon: &Polygon, edge: usize, mu: f64) -> ConeRow {
        let (start, delta) = polygon.edge_start_and_delta(edge);
        let mut forces = [Vector2::zeros(); 2];
        let mut count = 0;
        cone_edges(
            polygon.inward_normal(edge),
            polygon.edge_direction(edge),
            mu,
            |force| {
                forces[count] = force;
                count += 1;
            },
        );
        ConeRow {
            start,
            delta,
            forces,
        }
    }

    /// Writes the primitive wrenches of the contact at parameter `t` into `slots`
    /// (one per cone edge: 2 with friction, 1 without).
    #[inline(always)]
    pub(crate) fn write_wrenches(&self, frame: &WrenchFrame, t: f64, slots: &mut [Vector3<f64>]) {
        let point = self.start + self.delta * t;
        if let [plus, minus] = slots {
            *plus = frame.wrench(point, self.forces[0]);
            *minus = frame.wrench(point, self.forces[1]);
        } else {
            for (slot, &force) in slots.iter_mut().zip(&self.forces) {
                *slot = frame.wrench(point, force);
            }
        }
    }
}

/// What placing contacts on one edge by their perimeter coordinates needs, gathered
/// once for many contacts: the edge's [`ConeRow`], and where its arc starts along the
/// boundary with its length and inverse ([`Polygon::edge_arc`],
/// [`Polygon::inverse_arc_length`]), so that [`ArcRow::parameter`] is the parameter
/// [`Polygon::locate`] computes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ArcRow {
    /// The edge's frame and friction cone.
    pub(crate) cone: ConeRow,
    /// Where the edge starts along the boundary and its length.
    pub(crate) arc: (f64, f64),
    /// `1 / length`, for [`parameter_on_arc`].
    pub(crate) inverse_length: f64,
}

impl ArcRow {
    /// The row of edge `edge` of `polygon` at friction `mu`.
    pub(crate) fn of(polygon: &Polygon, edge: usize, mu: f64) -> ArcRow {
        ArcRow {
            cone: ConeRow::of(polygon, edge, mu),
            arc: polygon.edge_arc(edge),
            inverse_length: polygon.inverse_arc_length(edge),
        }
    }

    /// The rows of every edge of `polygon` at friction `mu`.
    pub(crate) fn table(polygon: &Polygon, mu: f64) -> Vec<ArcRow> {
        (0..polygon.n_edges())
            .map(|edge| ArcRow::of(polygon, edge, mu))
            .collect()
    }

    /// The parameter along the edge of the point at arc length `arc` (of
    /// [`Polygon::edge_at`] on this edge): that of [`Polygon::locate`].
    #[inline(always)]
    pub(crate) fn parameter(&self, arc: f64) -> f64 {
        parameter_on_arc(arc, self.arc.0, self.inverse_length)
    }
}

/// Primitive wrenches per contact at friction `mu`: 2 (the cone's edges), or 1 (the
/// normal) without friction.
pub(crate) fn cones_per_contact(mu: f64) -> usize {
    if mu > 0.0 {
        2
    } else {
        1
    }
}

/// Appends the primitive wrenches (as [`push_primitive_wrenches`]) of the contacts at
/// `points`, without building [`Contact`]s: the batch path. Returns `false`, with
/// `out` in an unspecified state, when some point is not a valid contact; then
/// [`contacts_at_points`](super::contact::contacts_at_points) says which and why.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::wrench::push_wrenches_at_points, Polygon, WrenchFrame};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let frame = WrenchFrame::of(&square);
/// let mut w = Vec::new();
/// assert!(push_wrenches_at_points(&square, &frame, &[[0.5, 0.0], [0.5, 1.0]], 0.3, &mut w));
/// assert_eq!(w.len(), 4);
/// assert!(!push_wrenches_at_points(&square, &frame, &[[0.5, 0.5]], 0.3, &mut w));
/// ```
pub fn push_wrenches_at_points(
    polygon: &Polygon,
    frame: &WrenchFrame,
    points: &[[f64; 2]],
    mu: f64,
    out: &mut Vec<Vector3<f64>>,
) -> bool {
    for &p in points {
        let Ok(proj) = snap(polygon, p) else {
            return false;
        };
        push_contact_wrenches(
            frame,
            proj.point,
            polygon.inward_normal(proj.edge),
            polygon.edge_direction(proj.edge),
            mu,
            out,
        );
    }
    true
}

/// The wrenches of each contact's unit normal and unit tangent forces, `(N_i, T_i)`:
/// any admissible force `a n + b tau` has wrench `a N_i + b T_i`.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::{contacts_at_points, wrench::normal_and_tangent_wrenches}, Polygon, WrenchFrame};
/// use nalgebra::Vector3;
/// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
/// let frame = WrenchFrame::of(&square);
/// // On the right side, lever (1, 0) from the centre (1, 1): normal (-1, 0), tangent (0, 1).
/// let contacts = contacts_at_points(&square, &[[2.0, 1.0]]).unwrap();
/// let (n, t) = normal_and_tangent_wrenches(&frame, &contacts)[0];
/// assert!((n - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
/// assert!((t - Vector3::new(0.0, 1.0, 1.0 / 2f64.sqrt())).norm() < 1e-12);
/// // The force 2 n + 0.5 tau has wrench 2 N + 0.5 T.
/// let c = &contacts[0];
/// let w = frame.wrench(c.point, c.normal * 2.0 + c.tangent * 0.5);
/// assert!((w - (n * 2.0 + t * 0.5)).norm() < 1e-12);
/// ```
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
    use crate::grasp::contact::contacts_at_points;
    use crate::test_support::rectangle;

    #[test]
    fn arc_rows_give_the_parameters_of_locate_bit_for_bit() {
        let polygon = crate::test_support::u_shape();
        let rows = ArcRow::table(&polygon, 0.3);
        for i in 0..=1000 {
            let s = i as f64 / 1000.0 + [0.0, 1e-9, -3e-7][i % 3];
            let (edge, arc) = polygon.edge_at(s);
            assert_eq!(
                (edge, rows[edge].parameter(arc)),
                polygon.locate(s),
                "s {s}"
            );
        }
    }

    #[test]
    fn cone_rows_write_the_wrenches_of_the_contacts_bit_for_bit() {
        let polygon = crate::test_support::u_shape();
        let frame = WrenchFrame::of(&polygon);
        for mu in [0.0, 1e-9, 0.3, 2.0] {
            let rows = ArcRow::table(&polygon, mu);
            for (edge, row) in rows.iter().enumerate() {
                let row = &row.cone;
                for t in [1e-6, 0.25, 0.5, 0.999] {
                    let mut expected = Vec::new();
                    push_contact_wrenches(
                        &frame,
                        polygon.point_on_edge(edge, t),
                        polygon.inward_normal(edge),
                        polygon.edge_direction(edge),
                        mu,
                        &mut expected,
                    );
                    let mut slots = vec![Vector3::zeros(); cones_per_contact(mu)];
                    row.write_wrenches(&frame, t, &mut slots);
                    assert_eq!(slots, expected, "mu {mu}, edge {edge}, t {t}");
                }
            }
        }
    }

    #[test]
    fn opposite_midpoints_of_square_have_zero_torque() {
        let sq = rectangle(2.0, 2.0);
        let cs = contacts_at_points(&sq, &[[1.0, 0.0], [1.0, 2.0]]).unwrap();
        let w = primitive_wrenches(&sq, &cs, 0.0);
        assert_eq!(w[0], Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(w[1], Vector3::new(0.0, -1.0, 0.0));
    }

    #[test]
    fn friction_edges_carry_tangent_torque() {
        let sq = rectangle(2.0, 2.0);
        let cs = contacts_at_points(&sq, &[[1.0, 0.0]]).unwrap();
        let w = primitive_wrenches(&sq, &cs, 0.5);
        // Force (0.5, 1) at (1, 0); r = (0, -1); cross = 0*1 - (-1)(0.5) = 0.5; rho = sqrt 2.
        let rho = 2f64.sqrt();
        assert!((w[0] - Vector3::new(0.5, 1.0, 0.5 / rho)).norm() < 1e-15);
        assert!((w[1] - Vector3::new(-0.5, 1.0, -0.5 / rho)).norm() < 1e-15);
    }
}
