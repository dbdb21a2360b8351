//! Approachability: whether a finger can reach a contact by moving in along the contact's outward normal without hitting the part.
//!
//! A finger is modelled as a straight rod of width `w` (a segment of length `w`
//! centred on the contact, along the edge) that slides towards the contact along
//! `-n` (the outward normal), from a distance `L` (the finger length; infinite by
//! default). In the contact's frame, with `a` the distance outward from the edge and
//! `b` the offset along the edge, the finger sweeps the region
//! `0 < a <= L, |b| <= w / 2`. The contact is **approachable** when no part of the
//! polygon's boundary lies in that region. Boundary points at `a <= delta`
//! (`delta = 1e-9 rho`) do not count: they are the contact's own edge and the
//! neighbours that meet it at a convex corner.
//!
//! * `w = 0`: the region is a ray (or a segment of length `L`), tested with parry's
//!   ray cast on the boundary polyline, from `delta` outside the contact.
//! * `w > 0`: every other edge is clipped exactly (Liang–Barsky) against the swept
//!   rectangle; a finger wider than a slot is blocked by the slot's walls even when
//!   the rays along its sides would pass.
//!
//! * **Corners.** A finger of width `w > 0` whose contact is closer than `w / 2`
//!   (along its edge) to a convex corner is not approachable either: its face would
//!   hang over the corner, where the part offers no support and the contact normal is
//!   not defined. A corner is convex when the boundary turns inward there (an interior
//!   angle below 180 degrees); a reflex corner blocks a wide finger through the swept
//!   region instead, and a vertex between collinear edges is no corner.
//!
//! On a convex polygon every contact is approachable for a finger of width 0 (any
//! length), and for a wider one every contact at least `w / 2` from both ends of its
//! edge.

use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;

/// Boundary points closer than this fraction of `rho` outside the contact's edge do
/// not block a finger.
pub const START_OFFSET: f64 = 1e-9;

crate::record! {
    /// The finger that approaches a contact.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Finger {
        /// How far from the contact obstacles block the finger, in the polygon's units (None: any distance).
        pub length: Option<f64> => "finger_length",
        /// Width of the finger, in the polygon's units (0: a line).
        pub width: f64 => "finger_width",
    }
}

impl Default for Finger {
    fn default() -> Self {
        Finger {
            length: None,
            width: 0.0,
        }
    }
}

impl Finger {
    /// Checks the finger's size.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `finger_length` unless it is `None` or a
    /// finite number > 0, or `finger_width` unless it is a finite number >= 0.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::approach::Finger;
    /// assert!(Finger { length: Some(1.0), width: 0.1 }.validate().is_ok());
    /// assert!(Finger { length: Some(0.0), width: 0.1 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if let Some(length) = self.length {
            if !(length.is_finite() && length > 0.0) {
                return Err(Error::argument(
                    "finger_length",
                    format!("must be a finite number > 0 (or None for unlimited), got {length}"),
                ));
            }
        }
        if !(self.width.is_finite() && self.width >= 0.0) {
            return Err(Error::argument(
                "finger_width",
                format!("must be a finite number >= 0, got {}", self.width),
            ));
        }
        Ok(())
    }
}

/// Clips the segment `p0 + u (p1 - p0)`, `u in [0, 1]`, in the contact frame against
/// `a >= a_min`, `a <= a_max`, `|b| <= half`; whether anything is left.
fn segment_meets_box(p0: (f64, f64), p1: (f64, f64), a_min: f64, a_max: f64, half: f64) -> bool {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let (da, db) = (p1.0 - p0.0, p1.1 - p0.1);
    // Each constraint as g0 + u g1 >= 0.
    let constraints = [
        (p0.0 - a_min, da),
        (a_max - p0.0, -da),
        (half - p0.1, -db),
        (p0.1 + half, db),
    ];
    for (g0, g1) in constraints {
        if g1 == 0.0 {
            if g0 < 0.0 {
                return false;
            }
        } else {
            let u = -g0 / g1;
            if g1 > 0.0 {
                lo = lo.max(u);
            } else {
                hi = hi.min(u);
            }
            if lo > hi {
                return false;
            }
        }
    }
    lo <= hi
}

/// Whether `finger` can reach `contact` along its outward normal (see the module docs).
///
/// # Example
/// ```
/// use fcgrasp::{approach::{is_approachable, Finger}, Contact, Polygon};
/// // A U: the slot x in [1, 2] is 2 deep; its inner walls face each other.
/// let u = Polygon::new(&[[0., 0.], [3., 0.], [3., 3.], [2., 3.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap();
/// let wall = Contact::on_edge(&u, 3, 0.5).unwrap(); // x = 2, y = 2: faces the other wall
/// let bottom = Contact::on_edge(&u, 4, 0.5).unwrap(); // slot bottom at (1.5, 1)
/// let finger = Finger::default();
/// assert!(!is_approachable(&u, &wall, &finger));
/// assert!(is_approachable(&u, &bottom, &finger));
/// // A finger wider than the slot cannot reach the bottom.
/// assert!(!is_approachable(&u, &bottom, &Finger { length: None, width: 1.5 }));
/// // One shorter than the gap between the walls reaches the wall.
/// assert!(is_approachable(&u, &wall, &Finger { length: Some(0.9), width: 0.0 }));
/// ```
pub fn is_approachable(polygon: &Polygon, contact: &Contact, finger: &Finger) -> bool {
    // A hole's boundary faces only the hole: an in-plane finger cannot get there.
    if polygon.n_holes() > 0 && polygon.ring_of(contact.edge) > 0 {
        return false;
    }
    if finger.width > 0.0 && overhangs_a_corner(polygon, contact, 0.5 * finger.width) {
        return false;
    }
    if polygon.is_convex() {
        return true;
    }
    let delta = START_OFFSET * polygon.rho();
    let outward = -contact.normal;
    let reach = finger.length.unwrap_or(f64::INFINITY);
    if finger.width == 0.0 {
        let origin = contact.point + outward * delta;
        let max = if reach.is_finite() {
            (reach - delta).max(0.0)
        } else {
            f64::MAX
        };
        return polygon.cast_ray(origin, outward, max).is_none();
    }
    let half = 0.5 * finger.width;
    let frame = |q: nalgebra::Point2<f64>| {
        let r = q - contact.point;
        (r.dot(&outward), r.dot(&contact.tangent))
    };
    (0..polygon.n_edges())
        .filter(|&j| j != contact.edge)
        .all(|j| {
            let (a, b) = polygon.edge(j);
            !segment_meets_box(frame(a), frame(b), delta, reach, half)
        })
}

/// Whether the vertex `v` (between edges `v - 1` and `v`) is a convex corner: the
/// boundary turns towards the inside there by more than `1e-12` radians.
fn is_convex_corner(polygon: &Polygon, v: usize) -> bool {
    let previous = polygon.previous_edge(v);
    let before = polygon.edge_direction(previous);
    let after = polygon.edge_direction(v);
    let turn = before.x * after.y - before.y * after.x;
    // The normals point into the material: left of a counter-clockwise ring.
    let left = polygon.inward_normal(previous);
    let ccw = left.x * before.y - left.y * before.x < 0.0;
    let inward = if ccw { turn } else { -turn };
    inward > 1e-12
}

/// Whether `contact` is closer than `half` (along its edge) to a convex corner at
/// either end of its edge.
fn overhangs_a_corner(polygon: &Polygon, contact: &Contact, half: f64) -> bool {
    let length = polygon.edge_length(contact.edge);
    (contact.t * length < half && is_convex_corner(polygon, contact.edge))
        || ((1.0 - contact.t) * length < half
            && is_convex_corner(polygon, polygon.next_vertex(contact.edge)))
}

/// [`is_approachable`] for each contact.
///
/// # Example
/// ```
/// use fcgrasp::{approach::{approachable, Finger}, Contact, Polygon};
/// // The U of `is_approachable`: the slot x in [1, 2] is 2 deep.
/// let u = Polygon::new(&[[0., 0.], [3., 0.], [3., 3.], [2., 3.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap();
/// let wall = Contact::on_edge(&u, 3, 0.5).unwrap(); // (2, 2): faces the wall x = 1
/// let bottom = Contact::on_edge(&u, 4, 0.5).unwrap(); // (1.5, 1): open upwards
/// let base = Contact::on_edge(&u, 0, 0.5).unwrap(); // (1.5, 0): open downwards
/// let reach = approachable(&u, &[wall, bottom, base], &Finger::default());
/// assert_eq!(reach, vec![false, true, true]);
/// ```
pub fn approachable(polygon: &Polygon, contacts: &[Contact], finger: &Finger) -> Vec<bool> {
    contacts
        .iter()
        .map(|c| is_approachable(polygon, c, finger))
        .collect()
}

/// How many of `contacts` the finger cannot reach.
///
/// # Example
/// ```
/// use fcgrasp::{approach::{blocked_count, Finger}, Contact, Polygon};
/// let u = Polygon::new(&[[0., 0.], [3., 0.], [3., 3.], [2., 3.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap();
/// let wall = Contact::on_edge(&u, 3, 0.5).unwrap(); // (2, 2): faces the wall x = 1
/// let bottom = Contact::on_edge(&u, 4, 0.5).unwrap(); // (1.5, 1): slot bottom, 1 wide
/// let base = Contact::on_edge(&u, 0, 0.5).unwrap(); // (1.5, 0): open downwards
/// let contacts = [wall, bottom, base];
/// // A line finger is stopped only by the facing wall.
/// assert_eq!(blocked_count(&u, &contacts, &Finger::default()), 1);
/// // A finger 1.5 wide does not fit in the slot either; the base (3 long) holds it.
/// assert_eq!(blocked_count(&u, &contacts, &Finger { length: None, width: 1.5 }), 2);
/// ```
pub fn blocked_count(polygon: &Polygon, contacts: &[Contact], finger: &Finger) -> usize {
    contacts
        .iter()
        .filter(|c| !is_approachable(polygon, c, finger))
        .count()
}

/// Whether a finger lowered from above (`approach="top"`, docs/conventions.md §7) can
/// touch `contact`: its tip, seen from above, is a disc of diameter `finger.width`
/// tangent to the boundary at the contact on the outside of the material (centred
/// `width / 2` along the outward normal), and the contact is reachable when that
/// disc overlaps no material: no boundary point is nearer its centre than
/// `width / 2` (less `1e-9 rho`). Contacts on a hole's boundary are reachable when
/// the finger fits in the hole there; a finger of width 0 reaches every contact.
///
/// # Example
/// ```
/// use fcgrasp::{approach::{is_reachable_from_above, Finger}, Contact, Polygon};
/// let outer = [[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]];
/// let bore = vec![[2.0, 2.0], [4.0, 2.0], [4.0, 4.0], [2.0, 4.0]]; // 2 across
/// let part = Polygon::with_holes(&outer, &[bore]).unwrap();
/// let inside = Contact::on_edge(&part, 4, 0.5).unwrap(); // (3, 2), on the bore
/// let finger = |width| Finger { length: None, width };
/// assert!(is_reachable_from_above(&part, &inside, &finger(1.5)));
/// assert!(!is_reachable_from_above(&part, &inside, &finger(2.5)));
/// ```
pub fn is_reachable_from_above(polygon: &Polygon, contact: &Contact, finger: &Finger) -> bool {
    let radius = 0.5 * finger.width;
    if radius == 0.0 {
        return true;
    }
    let centre = contact.point - contact.normal * radius;
    polygon.project(centre).distance + START_OFFSET * polygon.rho() >= radius
}

/// [`is_reachable_from_above`] for each contact.
///
/// # Example
/// ```
/// use fcgrasp::{approach::{reachable_from_above, Finger}, Contact, Polygon};
/// let outer = [[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]];
/// let bore = vec![[2.0, 2.0], [4.0, 2.0], [4.0, 4.0], [2.0, 4.0]]; // 2 across
/// let part = Polygon::with_holes(&outer, &[bore]).unwrap();
/// let inside = Contact::on_edge(&part, 4, 0.5).unwrap(); // (3, 2), on the bore
/// let outside = Contact::on_edge(&part, 0, 0.5).unwrap(); // (3, 0), open below
/// let contacts = [inside, outside];
/// let finger = |width| Finger { length: None, width };
/// // A tip of radius 0.75 centred at (3, 2.75) is 1 from the bore's sides.
/// assert_eq!(reachable_from_above(&part, &contacts, &finger(1.5)), vec![true, true]);
/// // Radius 1.25, centred at (3, 3.25): the sides (1 away) cut into it.
/// assert_eq!(reachable_from_above(&part, &contacts, &finger(2.5)), vec![false, true]);
/// ```
pub fn reachable_from_above(polygon: &Polygon, contacts: &[Contact], finger: &Finger) -> Vec<bool> {
    contacts
        .iter()
        .map(|c| is_reachable_from_above(polygon, c, finger))
        .collect()
}

/// How many of `contacts` a finger lowered from above cannot reach.
///
/// # Example
/// ```
/// use fcgrasp::{approach::{blocked_from_above_count, Finger}, Contact, Polygon};
/// let outer = [[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]];
/// let bore = vec![[2.0, 2.0], [4.0, 2.0], [4.0, 4.0], [2.0, 4.0]]; // 2 across
/// let part = Polygon::with_holes(&outer, &[bore]).unwrap();
/// let inside = Contact::on_edge(&part, 4, 0.5).unwrap(); // (3, 2), on the bore
/// let outside = Contact::on_edge(&part, 0, 0.5).unwrap(); // (3, 0), open below
/// let contacts = [inside, outside];
/// let finger = |width| Finger { length: None, width };
/// // Only the bore's contact, and only for a finger wider than the bore.
/// assert_eq!(blocked_from_above_count(&part, &contacts, &finger(2.5)), 1);
/// assert_eq!(blocked_from_above_count(&part, &contacts, &finger(1.5)), 0);
/// assert_eq!(blocked_from_above_count(&part, &contacts, &finger(0.0)), 0);
/// ```
pub fn blocked_from_above_count(polygon: &Polygon, contacts: &[Contact], finger: &Finger) -> usize {
    contacts
        .iter()
        .filter(|c| !is_reachable_from_above(polygon, c, finger))
        .count()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::u_shape;

    fn l_shape() -> Polygon {
        Polygon::new(&[[0., 0.], [2., 0.], [2., 1.], [1., 1.], [1., 3.], [0., 3.]]).unwrap()
    }

    #[test]
    fn convex_parts_are_approachable_by_a_line_finger() {
        let sq = Polygon::new(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]).unwrap();
        let c = Contact::on_edge(&sq, 0, 1e-6).unwrap();
        assert!(is_approachable(&sq, &c, &Finger::default()));
    }

    #[test]
    fn a_wide_finger_overhangs_a_convex_corner_within_half_its_width() {
        // Both orientations; a 0.4-wide finger needs 0.2 of its edge on each side.
        let ccw = Polygon::new(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]).unwrap();
        let cw = Polygon::new(&[[0., 0.], [0., 1.], [1., 1.], [1., 0.]]).unwrap();
        let finger = Finger {
            length: None,
            width: 0.4,
        };
        for sq in [ccw, cw] {
            for (t, ok) in [
                (0.05, false),
                (0.19, false),
                (0.21, true),
                (0.5, true),
                (0.81, false),
                (0.95, false),
            ] {
                let c = Contact::on_edge(&sq, 1, t).unwrap();
                assert_eq!(is_approachable(&sq, &c, &finger), ok, "t {t}");
            }
        }
    }

    #[test]
    fn collinear_vertices_and_reflex_corners_are_no_convex_corners() {
        // A square with a vertex in the middle of its bottom side: edges 0 and 1 are
        // collinear, so a finger across (1, 0) sits flat on the side.
        let sq = Polygon::new(&[[0., 0.], [1., 0.], [2., 0.], [2., 2.], [0., 2.]]).unwrap();
        let finger = Finger {
            length: None,
            width: 0.4,
        };
        let c = Contact::on_edge(&sq, 0, 0.95).unwrap();
        assert!(is_approachable(&sq, &c, &finger));
        // The L's reflex corner at (1, 1): edge 2 runs from (2, 1) to (1, 1); the wall
        // x = 1 rises above it, so the box check blocks it, not the corner rule.
        let l = l_shape();
        assert!(!is_convex_corner(&l, 3));
        assert!(is_convex_corner(&l, 2));
        // Near the convex corner (2, 1) of edge 2: blocked by the corner rule only.
        let near = Contact::on_edge(&l, 2, 0.05).unwrap();
        assert!(is_approachable(&l, &near, &Finger::default()));
        assert!(!is_approachable(&l, &near, &finger));
    }

    #[test]
    fn u_inner_walls_are_blocked_over_their_whole_height() {
        let u = u_shape();
        for t in [1e-6, 0.1, 0.5, 0.9, 1.0 - 1e-6] {
            for edge in [3, 5] {
                let c = Contact::on_edge(&u, edge, t).unwrap();
                assert!(
                    !is_approachable(&u, &c, &Finger::default()),
                    "edge {edge} t {t}"
                );
            }
        }
        // Outer walls and the tops of the arms are free.
        for edge in [0, 1, 2, 6, 7] {
            let c = Contact::on_edge(&u, edge, 0.5).unwrap();
            assert!(is_approachable(&u, &c, &Finger::default()), "edge {edge}");
        }
    }

    #[test]
    fn slot_bottom_is_blocked_only_for_wide_fingers() {
        let u = u_shape();
        // Slot bottom: edge 4 from (2, 1) to (1, 1); x = 2 - t.
        for t in [0.01, 0.3, 0.5, 0.99] {
            let c = Contact::on_edge(&u, 4, t).unwrap();
            assert!(is_approachable(&u, &c, &Finger::default()));
            // Width 0.4: the finger spans x +- 0.2, so it fits iff 1.2 <= x <= 1.8.
            let x = 2.0 - t;
            let fits = (1.2..=1.8).contains(&x);
            assert_eq!(
                is_approachable(
                    &u,
                    &c,
                    &Finger {
                        length: None,
                        width: 0.4
                    }
                ),
                fits,
                "t {t}"
            );
            // Short fingers are blocked by the walls too: the walls start at the bottom.
            assert_eq!(
                is_approachable(
                    &u,
                    &c,
                    &Finger {
                        length: Some(0.1),
                        width: 0.4
                    }
                ),
                fits
            );
        }
    }

    #[test]
    fn l_inner_corner_needs_width_to_block() {
        let l = l_shape();
        // Edge 2 from (2, 1) to (1, 1): x = 2 - t; the arm's wall is x = 1.
        for t in [0.5, 0.8, 0.95] {
            let c = Contact::on_edge(&l, 2, t).unwrap();
            assert!(is_approachable(&l, &c, &Finger::default()));
            let x = 2.0 - t;
            assert_eq!(
                is_approachable(
                    &l,
                    &c,
                    &Finger {
                        length: None,
                        width: 0.3
                    }
                ),
                x >= 1.15,
                "t {t}"
            );
        }
    }

    #[test]
    fn ray_and_swept_box_agree_for_thin_fingers() {
        let u = u_shape();
        for edge in 0..u.n_edges() {
            for t in [0.05, 0.5, 0.95] {
                let c = Contact::on_edge(&u, edge, t).unwrap();
                let ray = is_approachable(&u, &c, &Finger::default());
                let thin = is_approachable(
                    &u,
                    &c,
                    &Finger {
                        length: None,
                        width: 1e-9,
                    },
                );
                assert_eq!(ray, thin, "edge {edge} t {t}");
            }
        }
    }

    #[test]
    fn finger_size_is_validated() {
        assert!(Finger {
            length: None,
            width: -1.0
        }
        .validate()
        .is_err());
        assert!(Finger {
            length: Some(f64::NAN),
            width: 0.0
        }
        .validate()
        .is_err());
        let msg = Finger {
            length: Some(-2.0),
            width: 0.0,
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(msg.contains("finger_length"), "{msg}");
    }
}
