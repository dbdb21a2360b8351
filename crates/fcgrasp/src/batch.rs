//! Evaluating one measure on many grasps of the same polygon, in parallel.

use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{contacts_at_points_into, off_vertex, Contact};
use crate::grasp::wrench::{
    cones_per_contact, push_primitive_wrenches, push_wrenches_at_points, ConeRow, WrenchFrame,
};
use nalgebra::Vector3;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

fn check_split(points: usize, fingers: usize) -> Result<()> {
    crate::quality::check_finger_count(fingers)?;
    if !points.is_multiple_of(fingers) {
        return Err(Error::argument(
            "contacts",
            format!("{points} points do not split into grasps of {fingers} contacts"),
        ));
    }
    Ok(())
}

/// The contacts of grasp `index` into `out`, with the grasp named in any error.
fn grasp_contacts(
    polygon: &Polygon,
    index: usize,
    grasp: &[[f64; 2]],
    out: &mut Vec<Contact>,
) -> Result<()> {
    contacts_at_points_into(polygon, grasp, out).map_err(|err| match err {
        Error::InvalidContact(msg) => Error::InvalidContact(format!("grasp {index}: {msg}")),
        other => other,
    })
}

/// Evaluates `measure` on the primitive wrenches of each grasp in `points`, which
/// holds `points.len() / fingers` grasps of `fingers` contact points each, in order.
///
/// Runs on rayon's pool; the results do not depend on the number of threads.
///
/// # Errors
/// [`Error::InvalidContact`] for the first (lowest-index) grasp with a bad contact,
/// naming the grasp; [`Error::InvalidArgument`] when `fingers` is 0 or does not divide
/// the number of points.
///
/// # Example
/// ```
/// use fcgrasp::{batch::evaluate, closure::is_force_closure, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let grasps = [[0.5, 0.0], [0.5, 1.0], [0.1, 0.0], [0.9, 1.0]];
/// let fc = evaluate(&square, &grasps, 2, 0.3, |w| is_force_closure(w)).unwrap();
/// assert_eq!(fc, vec![true, false]);
/// ```
pub fn evaluate<T, F>(
    polygon: &Polygon,
    points: &[[f64; 2]],
    fingers: usize,
    mu: f64,
    measure: F,
) -> Result<Vec<T>>
where
    T: Send,
    F: Fn(&[Vector3<f64>]) -> T + Sync,
{
    evaluate_placed(polygon, Placements::Points(points), fingers, mu, measure)
}

/// Batches of fewer grasps than this run on the calling thread: handing work to
/// rayon's pool and waiting for it costs microseconds, more than such a batch takes.
/// The results are the same either way.
pub const SEQUENTIAL_GRASPS: usize = 32;

/// A larger batch is split into tasks of this many grasps for rayon's pool (a few
/// tens of microseconds each: small against a batch, large against a task's cost).
const PARALLEL_CHUNK: usize = 256;

/// Where the contacts of a batch are: `B` grasps of `fingers` contacts each, grasp
/// after grasp (row-major `(B, k)` data).
#[derive(Debug, Clone, Copy)]
pub enum Placements<'a> {
    /// Points on the boundary (within `1e-6 rho`), projected onto it
    /// ([`Contact::at_point`]).
    Points(&'a [[f64; 2]]),
    /// Perimeter coordinates `s`, wrapped into `[0, 1)` ([`Contact::at_perimeter`]):
    /// no projection.
    Perimeter(&'a [f64]),
    /// Edge indices and parameters `t` along them ([`Contact::on_edge`]): no
    /// projection. Both slices have the same length.
    Edges {
        /// The edge of each contact.
        edges: &'a [usize],
        /// The parameter of each contact along its edge.
        t: &'a [f64],
    },
}

impl Placements<'_> {
    /// The number of contacts.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::batch::Placements;
    /// assert_eq!(Placements::Points(&[[0.5, 0.0], [0.5, 1.0]]).len(), 2);
    /// assert_eq!(Placements::Perimeter(&[0.1, 0.4, 0.6, 0.9]).len(), 4);
    /// let edges = Placements::Edges { edges: &[0, 1, 2], t: &[0.5, 0.5, 0.5] };
    /// assert_eq!(edges.len(), 3);
    /// ```
    pub fn len(&self) -> usize {
        match self {
            Placements::Points(points) => points.len(),
            Placements::Perimeter(s) => s.len(),
            Placements::Edges { edges, .. } => edges.len(),
        }
    }

    /// Whether there are no contacts.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::batch::Placements;
    /// assert!(Placements::Perimeter(&[]).is_empty());
    /// assert!(Placements::Edges { edges: &[], t: &[] }.is_empty());
    /// assert!(!Placements::Points(&[[0.5, 0.0]]).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The primitive wrenches of grasp `index` (contacts `index * fingers ..`) into
    /// `out` (its contents replaced), or the first contact that is not valid.
    /// `rows`, when given, holds every edge's [`ConeRow`] (else each contact's is
    /// built for it).
    #[allow(clippy::too_many_arguments)]
    fn wrenches_of(
        &self,
        polygon: &Polygon,
        frame: &WrenchFrame,
        rows: Option<&[ConeRow]>,
        index: usize,
        fingers: usize,
        mu: f64,
        out: &mut Vec<Vector3<f64>>,
    ) -> Result<()> {
        let range = index * fingers..(index + 1) * fingers;
        let contact_error = |contact: usize, what: String, err: Error| match err {
            Error::InvalidContact(msg) => {
                Error::InvalidContact(format!("grasp {index}: contact {contact} ({what}): {msg}"))
            }
            other => other,
        };
        // The contacts of `Contact::at_perimeter` and `Contact::on_edge` (the same
        // point, normal and tangent), without building them; those say what is wrong
        // with a contact that is not valid. Every slot is written.
        let cones = cones_per_contact(mu);
        match *self {
            Placements::Points(points) => {
                out.clear();
                let grasp = &points[range];
                if !push_wrenches_at_points(polygon, frame, grasp, mu, out) {
                    // Some point is not a contact: the contacts say which and why.
                    let mut contacts = Vec::with_capacity(fingers);
                    grasp_contacts(polygon, index, grasp, &mut contacts)?;
                    out.clear();
                    push_primitive_wrenches(frame, &contacts, mu, out);
                }
            }
            Placements::Perimeter(s) => {
                out.resize(fingers * cones, Vector3::zeros());
                for (contact, (&s, slots)) in
                    s[range].iter().zip(out.chunks_exact_mut(cones)).enumerate()
                {
                    let (edge, t) = polygon.locate(s);
                    if !(s.is_finite() && off_vertex(t)) {
                        let err = Contact::at_perimeter(polygon, s).err().unwrap_or_else(|| {
                            Error::InvalidContact(format!("perimeter coordinate {s}"))
                        });
                        return Err(contact_error(contact, format!("s = {s}"), err));
                    }
                    write_contact(polygon, frame, rows, mu, edge, t, slots);
                }
            }
            Placements::Edges { edges, t } => {
                let n = polygon.n_edges();
                out.resize(fingers * cones, Vector3::zeros());
                let placed = edges[range.clone()].iter().zip(&t[range]);
                for (contact, ((&edge, &t), slots)) in
                    placed.zip(out.chunks_exact_mut(cones)).enumerate()
                {
                    if !(edge < n && off_vertex(t)) {
                        let err = Contact::on_edge(polygon, edge, t).err().unwrap_or_else(|| {
                            Error::InvalidContact(format!("edge {edge}, t = {t}"))
                        });
                        return Err(contact_error(
                            contact,
                            format!("edges = {edge}, t = {t}"),
                            err,
                        ));
                    }
                    write_contact(polygon, frame, rows, mu, edge, t, slots);
                }
            }
        }
        Ok(())
    }
}

/// The primitive wrenches of the contact at parameter `t` of `edge` (both valid)
/// into `slots`, from `rows` (every edge's [`ConeRow`]) when given.
#[inline(always)]
fn write_contact(
    polygon: &Polygon,
    frame: &WrenchFrame,
    rows: Option<&[ConeRow]>,
    mu: f64,
    edge: usize,
    t: f64,
    slots: &mut [Vector3<f64>],
) {
    match rows {
        Some(rows) => rows[edge].write_wrenches(frame, t, slots),
        None => ConeRow::of(polygon, edge, mu).write_wrenches(frame, t, slots),
    }
}

/// [`evaluate`] for contacts given in any of the [`Placements`]: perimeter
/// coordinates and `(edge, t)` pairs skip the projection onto the boundary.
///
/// Batches of fewer than [`SEQUENTIAL_GRASPS`] grasps run on the calling thread,
/// larger ones on rayon's pool; the results do not depend on the number of threads.
///
/// # Errors
/// [`Error::InvalidContact`] for the first (lowest-index) grasp with a bad contact,
/// naming the grasp, the contact and its input; [`Error::InvalidArgument`] for a
/// negative or non-finite `mu`, when `fingers` is 0 or does not divide the number of
/// contacts, or when `edges` and `t` differ in length.
///
/// # Example
/// ```
/// use fcgrasp::{batch::{evaluate_placed, Placements}, closure::is_force_closure, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // Two 2-finger grasps: mid-bottom with mid-top, then (0.1, 0) with (0.9, 1).
/// let s = [0.125, 0.625, 0.025, 0.525];
/// let fc = evaluate_placed(&square, Placements::Perimeter(&s), 2, 0.3, is_force_closure).unwrap();
/// assert_eq!(fc, vec![true, false]);
/// let edges = [0, 2, 0, 2];
/// let t = [0.5, 0.5, 0.1, 0.1];
/// let on_edges = Placements::Edges { edges: &edges, t: &t };
/// assert_eq!(evaluate_placed(&square, on_edges, 2, 0.3, is_force_closure).unwrap(), fc);
/// let bad = evaluate_placed(&square, Placements::Perimeter(&[0.125, 0.25]), 2, 0.3, is_force_closure);
/// assert!(bad.unwrap_err().to_string().contains("grasp 0: contact 1 (s = 0.25)"));
/// ```
pub fn evaluate_placed<T, F>(
    polygon: &Polygon,
    placements: Placements<'_>,
    fingers: usize,
    mu: f64,
    measure: F,
) -> Result<Vec<T>>
where
    T: Send,
    F: Fn(&[Vector3<f64>]) -> T + Sync,
{
    crate::error::check_mu(mu)?;
    if let Placements::Edges { edges, t } = placements {
        if edges.len() != t.len() {
            return Err(Error::argument(
                "t",
                format!(
                    "{} parameters for {} edges; edges and t must have the same shape",
                    t.len(),
                    edges.len()
                ),
            ));
        }
    }
    check_split(placements.len(), fingers)?;
    let frame = WrenchFrame::of(polygon);
    let grasps = placements.len() / fingers;
    // Every edge's cone, once, when the contacts placed by edge outnumber the edges.
    let rows = match placements {
        Placements::Points(_) => None,
        _ => (placements.len() >= polygon.n_edges()).then(|| ConeRow::table(polygon, mu)),
    };
    let one = |wrenches: &mut Vec<Vector3<f64>>, index: usize| -> Result<T> {
        let rows = rows.as_deref();
        placements.wrenches_of(polygon, &frame, rows, index, fingers, mu, wrenches)?;
        Ok(measure(wrenches))
    };
    if grasps < SEQUENTIAL_GRASPS {
        let mut wrenches = Vec::with_capacity(2 * fingers);
        return (0..grasps).map(|index| one(&mut wrenches, index)).collect();
    }
    // The values straight into their places, a chunk of grasps per task (rayon's
    // per-item steps cost as much as a grasp's placement); a grasp that fails leaves
    // `None` and its index, and the lowest such index is evaluated again for its
    // error (so the error does not depend on which thread found one first).
    let first_bad = AtomicUsize::new(usize::MAX);
    let mut values: Vec<Option<T>> = std::iter::repeat_with(|| None).take(grasps).collect();
    values
        .par_chunks_mut(PARALLEL_CHUNK)
        .enumerate()
        .for_each_init(
            || Vec::with_capacity(2 * fingers),
            |wrenches, (chunk, slots)| {
                for (offset, slot) in slots.iter_mut().enumerate() {
                    let index = chunk * PARALLEL_CHUNK + offset;
                    match one(wrenches, index) {
                        Ok(value) => *slot = Some(value),
                        Err(_) => {
                            first_bad.fetch_min(index, Ordering::Relaxed);
                        }
                    }
                }
            },
        );
    match first_bad.into_inner() {
        usize::MAX => Ok(values.into_iter().flatten().collect()),
        index => match one(&mut Vec::with_capacity(2 * fingers), index) {
            Err(err) => Err(err),
            // The same grasp gives the same answer: never reached.
            Ok(_) => Err(Error::argument(
                "contacts",
                format!("grasp {index} failed on the thread pool but not again"),
            )),
        },
    }
}

/// Like [`evaluate`], but `measure` receives the contacts instead of the wrenches.
///
/// # Errors
/// As [`evaluate`].
///
/// # Example
/// ```
/// use fcgrasp::{batch::evaluate_contacts, quality::required_friction, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let mu = evaluate_contacts(&square, &[[0.25, 0.0], [0.75, 1.0]], 2, |c| required_friction(&square, c).0).unwrap();
/// assert!((mu[0] - 0.5).abs() < 1e-9);
/// ```
pub fn evaluate_contacts<T, F>(
    polygon: &Polygon,
    points: &[[f64; 2]],
    fingers: usize,
    measure: F,
) -> Result<Vec<T>>
where
    T: Send,
    F: Fn(&[Contact]) -> T + Sync,
{
    check_split(points.len(), fingers)?;
    let results: Vec<Result<T>> = points
        .par_chunks(fingers)
        .enumerate()
        .map_init(Vec::new, |contacts, (index, grasp)| {
            grasp_contacts(polygon, index, grasp, contacts)?;
            Ok(measure(contacts))
        })
        .collect();
    results.into_iter().collect()
}
