//! Evaluating one measure on many grasps of the same polygon, in parallel.

use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{contacts_at_points_into, off_vertex, Contact};
use crate::grasp::wrench::{
    cones_per_contact, push_primitive_wrenches, push_wrenches_at_points, ArcRow, ConeRow,
    WrenchFrame,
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

    /// Writes the primitive wrenches of grasps `first..first + placed.len()` into
    /// `buffers.wrenches` (`fingers` times [`cones_per_contact`] a grasp), and whether
    /// each grasp's contacts are all valid into `placed` (a grasp that is not gets
    /// wrenches of no meaning; [`Placements::write_grasp`] says what is wrong). With
    /// `rows` (every edge's [`ArcRow`]), perimeter coordinates and `(edge, t)` pairs
    /// are placed in loops of independent steps: every contact's edge first, then
    /// every contact's wrenches.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn write_block(
        &self,
        polygon: &Polygon,
        frame: &WrenchFrame,
        rows: Option<&[ArcRow]>,
        first: usize,
        fingers: usize,
        mu: f64,
        placed: &mut [bool],
        buffers: &mut Buffers,
    ) {
        let Buffers {
            wrenches,
            scratch,
            located,
        } = buffers;
        let range = first * fingers..(first + placed.len()) * fingers;
        located.clear();
        match (*self, rows) {
            (Placements::Perimeter(s), Some(rows)) => {
                located.extend(s[range].iter().map(|&s| {
                    let (edge, arc) = polygon.edge_at(s);
                    (edge, arc, s.is_finite())
                }));
                write_located(
                    frame,
                    rows,
                    located,
                    fingers,
                    wrenches,
                    placed,
                    |(edge, arc, finite)| {
                        let t = rows[edge].parameter(arc);
                        (edge, t, finite & off_vertex(t))
                    },
                );
            }
            (Placements::Edges { edges, t }, Some(rows)) => {
                let n = rows.len();
                located.extend(
                    edges[range.clone()]
                        .iter()
                        .zip(&t[range])
                        .map(|(&edge, &t)| {
                            // An edge out of range is written as edge 0, and not measured.
                            let exists = edge < n;
                            (if exists { edge } else { 0 }, t, exists & off_vertex(t))
                        }),
                );
                write_located(frame, rows, located, fingers, wrenches, placed, |contact| {
                    contact
                });
            }
            _ => {
                let per_grasp = wrenches.len() / placed.len();
                let grasps = wrenches.chunks_exact_mut(per_grasp);
                for (j, (placed, grasp)) in placed.iter_mut().zip(grasps).enumerate() {
                    *placed = self
                        .write_grasp(polygon, frame, rows, first + j, fingers, mu, grasp, scratch)
                        .is_ok();
                }
            }
        }
    }

    /// Writes the primitive wrenches of grasp `index` (contacts `index * fingers ..`)
    /// into `slots` (`fingers` times [`cones_per_contact`] of them), or returns the
    /// first contact that is not valid. `rows`, when given, holds every edge's
    /// [`ArcRow`] (else each contact's is built for it); `scratch` is a buffer for
    /// the points' projection.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn write_grasp(
        &self,
        polygon: &Polygon,
        frame: &WrenchFrame,
        rows: Option<&[ArcRow]>,
        index: usize,
        fingers: usize,
        mu: f64,
        slots: &mut [Vector3<f64>],
        scratch: &mut Vec<Vector3<f64>>,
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
                scratch.clear();
                let grasp = &points[range];
                if !push_wrenches_at_points(polygon, frame, grasp, mu, scratch) {
                    // Some point is not a contact: the contacts say which and why.
                    let mut contacts = Vec::with_capacity(fingers);
                    grasp_contacts(polygon, index, grasp, &mut contacts)?;
                    scratch.clear();
                    push_primitive_wrenches(frame, &contacts, mu, scratch);
                }
                slots.copy_from_slice(scratch);
            }
            Placements::Perimeter(s) => {
                for (contact, (&s, slots)) in s[range]
                    .iter()
                    .zip(slots.chunks_exact_mut(cones))
                    .enumerate()
                {
                    // The same parameter as a block's `ArcRow::parameter`, bit for bit.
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
                let placed = edges[range.clone()].iter().zip(&t[range]);
                for (contact, ((&edge, &t), slots)) in
                    placed.zip(slots.chunks_exact_mut(cones)).enumerate()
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
/// into `slots`, from `rows` (every edge's [`ArcRow`]) when given.
#[inline(always)]
fn write_contact(
    polygon: &Polygon,
    frame: &WrenchFrame,
    rows: Option<&[ArcRow]>,
    mu: f64,
    edge: usize,
    t: f64,
    slots: &mut [Vector3<f64>],
) {
    match rows {
        Some(rows) => rows[edge].cone.write_wrenches(frame, t, slots),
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
    // Every edge's row, once, when the contacts placed by edge outnumber the edges.
    let rows = match placements {
        Placements::Points(_) => None,
        _ => (placements.len() >= polygon.n_edges()).then(|| ArcRow::table(polygon, mu)),
    };
    let per_grasp = fingers * cones_per_contact(mu);
    // The grasps `first..` into `slots`, [`PLACED_TOGETHER`] at a time: their wrenches
    // are written first, then measured, so that the placements (short, independent
    // chains of operations) overlap in the processor instead of each waiting for the
    // measure before it. A grasp that fails leaves `None`; returns the lowest such
    // index (`usize::MAX` for none).
    let run = |buffers: &mut Buffers, first: usize, slots: &mut [Option<T>]| -> usize {
        let mut bad = usize::MAX;
        for (block, slots) in slots.chunks_mut(PLACED_TOGETHER).enumerate() {
            let first = first + block * PLACED_TOGETHER;
            let mut placed = [false; PLACED_TOGETHER];
            let placed = &mut placed[..slots.len()];
            buffers
                .wrenches
                .resize(slots.len() * per_grasp, Vector3::zeros());
            placements.write_block(
                polygon,
                &frame,
                rows.as_deref(),
                first,
                fingers,
                mu,
                placed,
                buffers,
            );
            let grasps = buffers.wrenches.chunks_exact(per_grasp);
            for (j, ((slot, grasp), &placed)) in
                slots.iter_mut().zip(grasps).zip(&*placed).enumerate()
            {
                if placed {
                    *slot = Some(measure(grasp));
                } else {
                    bad = bad.min(first + j);
                }
            }
        }
        bad
    };
    let new_buffers = || Buffers {
        wrenches: Vec::with_capacity(PLACED_TOGETHER * per_grasp),
        scratch: Vec::with_capacity(per_grasp),
        located: Vec::with_capacity(PLACED_TOGETHER * fingers),
    };
    let mut values: Vec<Option<T>> = std::iter::repeat_with(|| None).take(grasps).collect();
    let first_bad = if grasps < SEQUENTIAL_GRASPS {
        run(&mut new_buffers(), 0, &mut values)
    } else {
        // The values straight into their places, a chunk of grasps per task (rayon's
        // per-item steps cost as much as a grasp's placement).
        let first_bad = AtomicUsize::new(usize::MAX);
        values
            .par_chunks_mut(PARALLEL_CHUNK)
            .enumerate()
            .for_each_init(new_buffers, |buffers, (chunk, slots)| {
                let bad = run(buffers, chunk * PARALLEL_CHUNK, slots);
                first_bad.fetch_min(bad, Ordering::Relaxed);
            });
        first_bad.into_inner()
    };
    if first_bad == usize::MAX {
        return Ok(values.into_iter().flatten().collect());
    }
    // The lowest failing grasp is placed again for its error (so that the error does
    // not depend on which thread found one first).
    let mut wrenches = vec![Vector3::zeros(); per_grasp];
    let rows = rows.as_deref();
    let scratch = &mut Vec::with_capacity(per_grasp);
    match placements.write_grasp(
        polygon,
        &frame,
        rows,
        first_bad,
        fingers,
        mu,
        &mut wrenches,
        scratch,
    ) {
        Err(err) => Err(err),
        // The same grasp gives the same answer: never reached.
        Ok(()) => Err(Error::argument(
            "contacts",
            format!("grasp {first_bad} failed on the thread pool but not again"),
        )),
    }
}

/// How many grasps [`evaluate_placed`] places before it measures them.
const PLACED_TOGETHER: usize = 8;

/// One task's buffers for [`evaluate_placed`].
struct Buffers {
    /// The wrenches of up to [`PLACED_TOGETHER`] grasps.
    wrenches: Vec<Vector3<f64>>,
    /// One grasp's wrenches, for the points' projection.
    scratch: Vec<Vector3<f64>>,
    /// Each contact's edge, its arc length or parameter, and whether it is valid so
    /// far (see [`Placements::write_block`]).
    located: Vec<(usize, f64, bool)>,
}

/// The wrenches of grasps of `fingers` contacts into `wrenches`, and whether each
/// grasp's contacts are all valid into `placed`, from what `contact` makes of each
/// entry of `located`: the contact's edge (of `rows`), parameter and validity. One
/// loop of independent steps; a grasp with a contact that is not valid gets wrenches
/// of no meaning.
#[inline(always)]
fn write_located(
    frame: &WrenchFrame,
    rows: &[ArcRow],
    located: &[(usize, f64, bool)],
    fingers: usize,
    wrenches: &mut [Vector3<f64>],
    placed: &mut [bool],
    contact: impl Fn((usize, f64, bool)) -> (usize, f64, bool),
) {
    let cones = wrenches.len() / located.len();
    for ((placed, located), wrenches) in placed
        .iter_mut()
        .zip(located.chunks_exact(fingers))
        .zip(wrenches.chunks_exact_mut(fingers * cones))
    {
        let mut valid = true;
        for (&located, slots) in located.iter().zip(wrenches.chunks_exact_mut(cones)) {
            let (edge, t, ok) = contact(located);
            valid &= ok;
            rows[edge].cone.write_wrenches(frame, t, slots);
        }
        *placed = valid;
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::closure::{is_force_closure, signed_epsilon};
    use crate::grasp::primitive_wrenches;
    use crate::test_support::{regular, u_shape, Lcg};

    /// `measure` of each grasp's contacts built one by one ([`Contact::at_perimeter`]
    /// or [`Contact::on_edge`]): the values the batch must give, or the first error.
    fn one_by_one<T>(
        polygon: &Polygon,
        contacts: impl Iterator<Item = Result<Contact>>,
        fingers: usize,
        mu: f64,
        measure: impl Fn(&[Vector3<f64>]) -> T,
    ) -> Result<Vec<T>> {
        let contacts: Vec<Contact> = contacts.collect::<Result<_>>()?;
        Ok(contacts
            .chunks(fingers)
            .map(|grasp| measure(&primitive_wrenches(polygon, grasp, mu)))
            .collect())
    }

    #[test]
    fn placed_blocks_give_the_values_of_contacts_placed_one_by_one() {
        let mut rng = Lcg::new(17);
        // From 1 grasp to 300: within a block and across blocks, below and above the
        // sequential limit; the one grasp has fewer contacts than either polygon has
        // edges, so it is placed without the rows.
        for polygon in [regular(8), u_shape()] {
            for (grasps, fingers, mu) in [
                (1, 3, 0.3),
                (7, 2, 0.0),
                (31, 3, 0.3),
                (70, 4, 1.0),
                (300, 3, 0.3),
            ] {
                let n = polygon.n_edges();
                let s: Vec<f64> = (0..grasps * fingers).map(|_| rng.signed() * 1.5).collect();
                let edges: Vec<usize> = (0..grasps * fingers)
                    .map(|_| rng.next_u64() as usize % n)
                    .collect();
                let t: Vec<f64> = (0..grasps * fingers)
                    .map(|_| 0.5 + 0.49 * rng.signed())
                    .collect();
                let at_s = s.iter().map(|&s| Contact::at_perimeter(&polygon, s));
                let on_edges = edges
                    .iter()
                    .zip(&t)
                    .map(|(&e, &t)| Contact::on_edge(&polygon, e, t));
                let expected_s = one_by_one(&polygon, at_s, fingers, mu, signed_epsilon).unwrap();
                let expected_e =
                    one_by_one(&polygon, on_edges, fingers, mu, is_force_closure).unwrap();
                let by_s = evaluate_placed(
                    &polygon,
                    Placements::Perimeter(&s),
                    fingers,
                    mu,
                    signed_epsilon,
                );
                let on_e = Placements::Edges {
                    edges: &edges,
                    t: &t,
                };
                let by_e = evaluate_placed(&polygon, on_e, fingers, mu, is_force_closure);
                // Bit for bit: the same wrenches.
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(
                    bits(&by_s.unwrap()),
                    bits(&expected_s),
                    "{grasps} x {fingers}"
                );
                assert_eq!(by_e.unwrap(), expected_e, "{grasps} x {fingers}");
            }
        }
    }

    #[test]
    fn a_block_with_bad_contacts_names_the_lowest_bad_grasp() {
        let polygon = regular(6);
        let mut rng = Lcg::new(3);
        let fingers = 3;
        let grasps = 100;
        let mut s: Vec<f64> = (0..grasps * fingers)
            .map(|_| 0.5 + 0.49 * rng.signed())
            .collect();
        let mut edges: Vec<usize> = (0..grasps * fingers)
            .map(|_| rng.next_u64() as usize % 6)
            .collect();
        let mut t: Vec<f64> = (0..grasps * fingers)
            .map(|_| 0.5 + 0.49 * rng.signed())
            .collect();
        // Grasp 41 has a contact on a vertex (s = 1/6) and grasp 40 one that is not a
        // number; grasp 40 has an edge that does not exist and grasp 13 one on a vertex.
        s[41 * fingers + 2] = 1.0 / 6.0;
        s[40 * fingers + 1] = f64::NAN;
        edges[40 * fingers] = 6;
        t[13 * fingers + 1] = 1.0;
        let error_of = |placements: Placements<'_>| {
            evaluate_placed(&polygon, placements, fingers, 0.3, is_force_closure)
                .unwrap_err()
                .to_string()
        };
        let err = error_of(Placements::Perimeter(&s));
        assert!(err.contains("grasp 40: contact 1 (s = NaN)"), "{err}");
        let err = error_of(Placements::Edges {
            edges: &edges,
            t: &t,
        });
        assert!(err.contains("grasp 13: contact 1 (edges = "), "{err}");
        t[13 * fingers + 1] = 0.5;
        let err = error_of(Placements::Edges {
            edges: &edges,
            t: &t,
        });
        assert!(
            err.contains("grasp 40: contact 0 (edges = 6, t = "),
            "{err}"
        );
    }
}
