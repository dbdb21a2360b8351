//! The objective "robust": maximise the independent-contact-region radius within the edges, ties broken by epsilon (docs/conventions.md §11).

use super::evaluator::contact_for_gene;
use super::options::SolveSettings;
use crate::closure::{epsilon, signed_epsilon};
use crate::geometry::Polygon;
use crate::quality::{contact_regions, RegionMode};
use nalgebra::Vector3;

/// Weight of epsilon in the robust objective: it only orders grasps whose radii
/// (over the perimeter) agree to about 1e-6.
pub const ROBUST_EPSILON_WEIGHT: f64 = 1e-6;

/// The robust objective of the grasp with perimeter coordinates `genes` and primitive
/// wrenches `wrenches`, minimised: `-(tolerance / perimeter) - 1e-6 epsilon` for a
/// force-closure grasp, and minus the signed epsilon (>= 0) otherwise, as the epsilon
/// objective, to guide the search towards force closure. The tolerance is the ICR
/// radius capped by every contact's distance to the ends of its edge: the slide every
/// finger can take in either direction and still be force closure on its own edge
/// (the radius alone, clipped at the edges, would reward fingers next to a vertex,
/// which a slide carries onto the next edge).
pub(super) fn robust_value(
    polygon: &Polygon,
    genes: &[f64],
    options: &SolveSettings,
    wrenches: &[Vector3<f64>],
) -> f64 {
    let eps = epsilon(wrenches);
    if !(eps > 0.0) {
        return -signed_epsilon(wrenches);
    }
    let contacts: Vec<_> = genes
        .iter()
        .map(|&s| contact_for_gene(polygon, s))
        .collect();
    let room = contacts
        .iter()
        .map(|c| c.t.min(1.0 - c.t) * polygon.edge_length(c.edge))
        .fold(f64::INFINITY, f64::min);
    let score = match contact_regions(polygon, &contacts, options.mu, RegionMode::Uniform, None) {
        Ok(r) => r.radius.min(room) / polygon.perimeter(),
        Err(_) => 0.0,
    };
    -score - ROBUST_EPSILON_WEIGHT * eps
}
