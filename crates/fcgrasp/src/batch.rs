//! Evaluating one measure on many grasps of the same polygon, in parallel.

use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{contacts_at_points_into, Contact};
use crate::grasp::wrench::{push_primitive_wrenches, push_wrenches_at_points, WrenchFrame};
use nalgebra::Vector3;
use rayon::prelude::*;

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
    crate::error::check_mu(mu)?;
    check_split(points.len(), fingers)?;
    let frame = WrenchFrame::of(polygon);
    let results: Vec<Result<T>> = points
        .par_chunks(fingers)
        .enumerate()
        .map_init(
            || Vec::with_capacity(2 * fingers),
            |wrenches, (index, grasp)| {
                wrenches.clear();
                if !push_wrenches_at_points(polygon, &frame, grasp, mu, wrenches) {
                    // Some point is not a contact: the contacts say which and why.
                    let mut contacts = Vec::with_capacity(fingers);
                    grasp_contacts(polygon, index, grasp, &mut contacts)?;
                    wrenches.clear();
                    push_primitive_wrenches(&frame, &contacts, mu, wrenches);
                }
                Ok(measure(wrenches))
            },
        )
        .collect();
    results.into_iter().collect()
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
