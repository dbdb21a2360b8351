//! The standard quality measures of the grasp literature: the L∞ epsilon, the wrench-hull volume, the grasp matrix's singular values and isotropy, the contact polygon's area and centroid offset, and the resistance to a given wrench.

use crate::error::{Error, Result};
use crate::geometry::points::{convex_hull, signed_area};
use crate::grasp::contact::Contact;
use crate::grasp::wrench::{normal_and_tangent_wrenches, WrenchFrame};
use nalgebra::{Matrix3, Point2, Vector3};

/// How the contact forces are bounded in [`resistance`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForceNorm {
    /// The normal forces sum to at most 1 (the L1 wrench space, `conv({0} ∪ W)`).
    L1,
    /// Each normal force is at most 1 (the L∞ wrench space, the Minkowski sum over
    /// the contacts of `conv({0} ∪ W_i)`).
    Inf,
}

impl ForceNorm {
    /// Parses `"l1"` or `"inf"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `norm` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::quality::ForceNorm;
    /// assert_eq!(ForceNorm::parse("inf").unwrap(), ForceNorm::Inf);
    /// assert!(ForceNorm::parse("l2").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<ForceNorm> {
        match name {
            "l1" => Ok(ForceNorm::L1),
            "inf" => Ok(ForceNorm::Inf),
            other => Err(Error::argument(
                "norm",
                format!("unknown norm {other:?}; expected \"l1\" or \"inf\""),
            )),
        }
    }
}

/// The primitive wrenches grouped by contact: `per` (2 with friction, 1 without)
/// consecutive wrenches per contact.
fn per_contact(w: &[Vector3<f64>], contacts: usize) -> usize {
    w.len().checked_div(contacts).unwrap_or(1).max(1)
}

/// The edge directions of the summands `conv({0} ∪ W_i)` of the L∞ wrench space.
fn inf_edges(w: &[Vector3<f64>], per: usize) -> Vec<Vector3<f64>> {
    let mut edges = Vec::with_capacity(w.len() * 2);
    for group in w.chunks(per) {
        edges.extend(group.iter().copied());
        if group.len() == 2 {
            edges.push(group[0] - group[1]);
        }
    }
    edges
}

/// Support function of the L∞ wrench space in direction `y`.
fn inf_support(w: &[Vector3<f64>], per: usize, y: &Vector3<f64>) -> f64 {
    w.chunks(per)
        .map(|g| g.iter().map(|x| y.dot(x)).fold(0.0, f64::max))
        .sum()
}

/// Support function of the L1 wrench space `conv({0} ∪ W)` in direction `y`.
fn l1_support(w: &[Vector3<f64>], y: &Vector3<f64>) -> f64 {
    w.iter().map(|x| y.dot(x)).fold(0.0, f64::max)
}

/// Candidate facet normals (unnormalised, either sign) of the wrench space: for L∞
/// the cross products of every two summand edges (every facet of a Minkowski sum is
/// spanned by two of its summands' edges); for L1 the normals of the planes through
/// every three points of `{0} ∪ W`.
fn candidate_normals(w: &[Vector3<f64>], per: usize, norm: ForceNorm) -> Vec<Vector3<f64>> {
    let mut out = Vec::new();
    match norm {
        ForceNorm::Inf => {
            let edges = inf_edges(w, per);
            for i in 0..edges.len() {
                for j in (i + 1)..edges.len() {
                    out.push(edges[i].cross(&edges[j]));
                }
            }
        }
        ForceNorm::L1 => {
            let mut q = Vec::with_capacity(w.len() + 1);
            q.push(Vector3::zeros());
            q.extend(w.iter().copied());
            for a in 0..q.len() {
                for b in (a + 1)..q.len() {
                    for c in (b + 1)..q.len() {
                        out.push((q[b] - q[a]).cross(&(q[c] - q[a])));
                    }
                }
            }
        }
    }
    let scale = w.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let floor = 1e-12 * scale * scale;
    out.retain(|n| n.norm() > floor);
    out
}

/// The L∞ epsilon: the radius of the largest origin-centred ball in the Minkowski
/// sum over the contacts of `conv({0} ∪ W_i)` (every finger pushing with normal
/// force up to 1 at once); 0 unless `force_closure`. Exact: the inradius is the
/// least support value over the facet normals, all among the candidates.
///
/// # Example
/// ```
/// use fcgrasp::quality::epsilon_inf;
/// use nalgebra::Vector3;
/// // Two opposite frictionless pushes along each axis: the sum is the cube [-1, 1]^3.
/// let w: Vec<_> = [[1., 0., 0.], [-1., 0., 0.], [0., 1., 0.], [0., -1., 0.], [0., 0., 1.], [0., 0., -1.]]
///     .iter().map(|x| Vector3::from(*x)).collect();
/// assert!((epsilon_inf(&w, 6, true) - 1.0).abs() < 1e-12);
/// ```
pub fn epsilon_inf(w: &[Vector3<f64>], contacts: usize, force_closure: bool) -> f64 {
    if !force_closure {
        return 0.0;
    }
    let per = per_contact(w, contacts);
    candidate_normals(w, per, ForceNorm::Inf)
        .iter()
        .flat_map(|n| [*n, -n])
        .map(|n| inf_support(w, per, &n) / n.norm())
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
}

/// The volume of the L1 wrench hull `conv(W)` (0 when `W` is flat).
///
/// # Example
/// ```
/// use fcgrasp::quality::wrench_volume;
/// use nalgebra::Vector3;
/// let octahedron: Vec<_> = [[1., 0., 0.], [-1., 0., 0.], [0., 1., 0.], [0., -1., 0.], [0., 0., 1.], [0., 0., -1.]]
///     .iter().map(|x| Vector3::from(*x)).collect();
/// assert!((wrench_volume(&octahedron) - 4.0 / 3.0).abs() < 1e-12);
/// ```
pub fn wrench_volume(w: &[Vector3<f64>]) -> f64 {
    if w.len() < 4 {
        return 0.0;
    }
    let points: Vec<_> = w.iter().map(|x| nalgebra::Point3::from(*x)).collect();
    let Ok((vertices, triangles)) = parry3d_f64::transformation::try_convex_hull(&points) else {
        return 0.0;
    };
    if vertices.is_empty() {
        return 0.0;
    }
    let o = vertices.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / vertices.len() as f64;
    let volume: f64 = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize].coords - o);
            a.cross(&b).dot(&c) / 6.0
        })
        .sum();
    volume.abs()
}

/// The singular values `(smallest, largest)` of the grasp matrix `G` (3 x 2k: each
/// contact's wrenches of its unit normal and unit tangential forces).
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, Polygon, WrenchFrame};
/// use fcgrasp::quality::grasp_singular_values;
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// let (low, high) = grasp_singular_values(&WrenchFrame::of(&square), &cs);
/// assert!((high - 2f64.sqrt()).abs() < 1e-12 && low > 0.0);
/// ```
pub fn grasp_singular_values(frame: &WrenchFrame, contacts: &[Contact]) -> (f64, f64) {
    let mut gram = Matrix3::zeros();
    for (n, t) in normal_and_tangent_wrenches(frame, contacts) {
        gram += n * n.transpose() + t * t.transpose();
    }
    let eigen = gram.symmetric_eigenvalues();
    let low = eigen.iter().copied().fold(f64::INFINITY, f64::min).max(0.0);
    let high = eigen.iter().copied().fold(0.0, f64::max);
    (low.sqrt(), high.sqrt())
}

/// The area of the convex hull of the contact points (Roa & Suárez's contact
/// polygon; 0 for fewer than 3 contacts or collinear ones).
pub fn contact_polygon_area(contacts: &[Contact]) -> f64 {
    let points: Vec<Point2<f64>> = contacts.iter().map(|c| c.point).collect();
    if points.len() < 3 {
        return 0.0;
    }
    signed_area(&convex_hull(points)).abs()
}

/// The distance from the contacts' centroid to the polygon's centroid, over `rho`.
pub fn contact_centroid_offset(frame: &WrenchFrame, contacts: &[Contact]) -> f64 {
    let k = contacts.len().max(1) as f64;
    let mean = contacts.iter().fold(Vector3::zeros(), |s, c| {
        s + Vector3::new(c.point.x, c.point.y, 0.0)
    }) / k;
    (Point2::new(mean.x, mean.y) - frame.centroid()).norm() / frame.rho()
}

/// Checks an external wrench: 3 finite numbers.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `wrench`.
pub fn check_wrench(wrench: &[f64]) -> Result<Vector3<f64>> {
    if wrench.len() != 3 || !wrench.iter().all(|x| x.is_finite()) {
        return Err(Error::argument(
            "wrench",
            format!("must be 3 finite numbers (f_x, f_y, torque / rho), got {wrench:?}"),
        ));
    }
    Ok(Vector3::new(wrench[0], wrench[1], wrench[2]))
}

/// The resistance to an external wrench `wrench` on the part (in the frame
/// `(f_x, f_y, torque / rho)`): the largest `lambda >= 0` such that admissible contact
/// forces, bounded by `norm`, balance `lambda · wrench`, i.e. `-lambda · wrench` lies in
/// the wrench space; 0 when they cannot, `inf` for a zero wrench. By duality it is the
/// least `h(y) / (y · d)` over directions with `y · d > 0` (`d = -wrench`, `h` the wrench
/// space's support function), attained at a facet normal of the wrench space (or, when
/// the wrenches span only a plane, at a direction in or normal to that plane).
///
/// `w` holds `contacts` contacts' primitive wrenches in contact order.
///
/// # Example
/// ```
/// use fcgrasp::quality::{resistance, ForceNorm};
/// use nalgebra::Vector3;
/// let w: Vec<_> = [[1., 0., 0.], [-1., 0., 0.], [0., 1., 0.], [0., -1., 0.], [0., 0., 1.], [0., 0., -1.]]
///     .iter().map(|x| Vector3::from(*x)).collect();
/// let push = Vector3::new(-2.0, 0.0, 0.0);
/// assert!((resistance(&w, 6, push, ForceNorm::L1) - 0.5).abs() < 1e-12);
/// assert!((resistance(&w, 6, push, ForceNorm::Inf) - 0.5).abs() < 1e-12);
/// ```
pub fn resistance(
    w: &[Vector3<f64>],
    contacts: usize,
    wrench: Vector3<f64>,
    norm: ForceNorm,
) -> f64 {
    let d = -wrench;
    if d.norm() == 0.0 {
        return f64::INFINITY;
    }
    if w.is_empty() {
        return 0.0;
    }
    let per = per_contact(w, contacts);
    let support = |y: &Vector3<f64>| match norm {
        ForceNorm::L1 => l1_support(w, y),
        ForceNorm::Inf => inf_support(w, per, y),
    };
    let scale = w.iter().map(|x| x.norm()).fold(0.0, f64::max);
    // The plane the wrenches span, when they span only one.
    let mut widest = Vector3::zeros();
    for i in 0..w.len() {
        for j in (i + 1)..w.len() {
            let n = w[i].cross(&w[j]);
            if n.norm_squared() > widest.norm_squared() {
                widest = n;
            }
        }
    }
    let flat = w
        .iter()
        .all(|x| widest.dot(x).abs() <= 1e-12 * widest.norm() * scale);
    let mut candidates = candidate_normals(w, per, norm);
    if flat {
        if !(widest.norm() > 1e-12 * scale * scale) {
            // All wrenches on one line: no candidate normals; treat as not resisting.
            return 0.0;
        }
        let n = widest / widest.norm();
        if n.dot(&d).abs() > 1e-9 * d.norm() {
            return 0.0;
        }
        let in_plane: Vec<_> = candidate_edges(w, per, norm)
            .iter()
            .map(|e| n.cross(e))
            .collect();
        candidates = in_plane;
    }
    let mut best = f64::INFINITY;
    for y in candidates.iter().flat_map(|n| [*n, -n]) {
        let along = y.dot(&d);
        if along > 0.0 {
            best = best.min(support(&y).max(0.0) / along);
        }
    }
    if best.is_finite() {
        best
    } else {
        0.0
    }
}

/// The edges whose normals bound the wrench space's cells within a plane.
fn candidate_edges(w: &[Vector3<f64>], per: usize, norm: ForceNorm) -> Vec<Vector3<f64>> {
    match norm {
        ForceNorm::Inf => inf_edges(w, per),
        ForceNorm::L1 => {
            let mut out: Vec<_> = w.to_vec();
            for i in 0..w.len() {
                for j in (i + 1)..w.len() {
                    out.push(w[i] - w[j]);
                }
            }
            out
        }
    }
}

/// [`resistance`] of a grasp: its contacts' primitive wrenches at `mu` in `frame`.
///
/// # Errors
/// [`Error::InvalidArgument`] for a bad `mu` or `wrench`.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, Polygon, WrenchFrame};
/// use fcgrasp::quality::{grasp_resistance, ForceNorm};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// // Weight (0, -1) through the centroid: the bottom finger alone holds it.
/// let frame = WrenchFrame::of(&square);
/// let l1 = grasp_resistance(&frame, &cs, 0.3, &[0.0, -1.0, 0.0], ForceNorm::L1).unwrap();
/// assert!((l1 - 1.0).abs() < 1e-12);
/// ```
pub fn grasp_resistance(
    frame: &WrenchFrame,
    contacts: &[Contact],
    mu: f64,
    wrench: &[f64],
    norm: ForceNorm,
) -> Result<f64> {
    crate::error::check_mu(mu)?;
    let wrench = check_wrench(wrench)?;
    let mut w = Vec::with_capacity(2 * contacts.len());
    crate::grasp::wrench::push_primitive_wrenches(frame, contacts, mu, &mut w);
    Ok(resistance(&w, contacts.len(), wrench, norm))
}

/// The standard measures' fields of an [`Analysis`](super::Analysis) (the rest
/// left at their defaults for the caller to fill in).
pub(super) fn measures(
    frame: &WrenchFrame,
    contacts: &[Contact],
    w: &[Vector3<f64>],
    force_closure: bool,
) -> StandardMeasures {
    let (low, high) = grasp_singular_values(frame, contacts);
    StandardMeasures {
        epsilon_inf: epsilon_inf(w, contacts.len(), force_closure),
        volume: wrench_volume(w),
        min_singular: low,
        isotropy: if high > 0.0 { low / high } else { 0.0 },
        contact_polygon_area: contact_polygon_area(contacts),
        contact_centroid_offset: contact_centroid_offset(frame, contacts),
    }
}

/// The standard measures of one grasp.
pub(super) struct StandardMeasures {
    pub epsilon_inf: f64,
    pub volume: f64,
    pub min_singular: f64,
    pub isotropy: f64,
    pub contact_polygon_area: f64,
    pub contact_centroid_offset: f64,
}
