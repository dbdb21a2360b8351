//! Independent contact regions: how far each finger may land from its nominal point, along its own edge, with the grasp still force closure, certified exactly.
//!
//! Contact `i` on edge `e_i` at arc length `u_i` from the edge's first vertex sits
//! at `v_e + u_i tau`. Its primitive wrenches are `w(u_i) = w(0) + u_i h e_z` with the
//! same `h = cross(tau, n) / rho` for both cone edges (and, since `tau` and `n` are a
//! right- or left-handed pair on every edge of one polygon, the same `h = ±1 / rho`
//! for every contact). Force closure fails at some choice in a box
//! `prod_i [a_i, b_i]` iff some `y != 0` has `y . w <= 0` for every wrench of that
//! choice; for a fixed `y` the contacts decouple and `max_± y . w_i±(u_i)` is affine in
//! `u_i` with slope `y_z h`, so its least value over `[a_i, b_i]` is at `a_i` for every
//! contact when `y_z h > 0` and at `b_i` for every contact when `y_z h < 0`. Hence
//! **the whole box is force closure iff its two corners "every contact at its lower
//! end" and "every contact at its upper end" are** (docs/algorithms.md, "Independent
//! contact regions"), and the least epsilon over the box is the smaller of the two
//! corners' epsilons. Both corners are decided by
//! [`is_force_closure`](crate::closure::is_force_closure), with its tolerance.

use super::analyze::check_finger_count;
use crate::closure::{epsilon, is_force_closure};
use crate::error::{check_mu, Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{Contact, VERTEX_TOLERANCE};
use crate::grasp::wrench::{push_contact_wrenches, WrenchFrame};
use crate::record::{field, Column, Field, Kind, Value};
use nalgebra::{Point2, Vector2, Vector3};
use std::sync::atomic::{AtomicBool, Ordering};

mod search;
use search::{bisect, push_triple_roots, search_roots, ROOT_SEARCH_LIMIT};

/// A region stops this fraction of its edge's length short of each vertex (twice the
/// vertex tolerance, so that every point of it is a valid contact).
pub const REGION_VERTEX_MARGIN: f64 = 2.0 * VERTEX_TOLERANCE;

/// Each reported region end is placed this fraction of its critical distance closer
/// to the nominal contact than the critical end (where a corner of the box is on the
/// boundary of force closure), so that every corner is force closure with a margin
/// far above the test's 1e-12 tolerance.
pub const REGION_BACKOFF: f64 = 1e-6;

/// How the regions are grown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum RegionMode {
    /// Every region extends the same arc length `radius` either side of its contact
    /// (clipped at the edge's ends).
    Uniform,
    /// The uniform regions, then each end pushed outward in turn (contact order,
    /// lower end first) as far as the whole box stays force closure.
    Maximal,
}

impl RegionMode {
    /// Parses `"uniform"` or `"maximal"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `mode` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::quality::RegionMode;
    /// assert_eq!(RegionMode::parse("maximal").unwrap(), RegionMode::Maximal);
    /// assert!(RegionMode::parse("largest").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<RegionMode> {
        match name {
            "uniform" => Ok(RegionMode::Uniform),
            "maximal" => Ok(RegionMode::Maximal),
            other => Err(Error::argument(
                "mode",
                format!("unknown mode {other:?}; expected \"uniform\" or \"maximal\""),
            )),
        }
    }

    /// The mode's name.
    pub fn name(self) -> &'static str {
        match self {
            RegionMode::Uniform => "uniform",
            RegionMode::Maximal => "maximal",
        }
    }
}

/// A mode shows as its name.
impl Column for RegionMode {
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.push(field(name, Kind::Text, doc, null_means));
    }
    fn push(&self, out: &mut Vec<Value>) {
        out.push(Value::Text(self.name().to_string()));
    }
}

crate::record! {
    /// Independent contact regions of a grasp (docs/conventions.md §11): one segment
    /// of its own edge per contact such that every choice of one point per segment
    /// is force closure.
    #[derive(Debug, Clone, PartialEq)]
    pub struct ContactRegions {
        /// The nominal contacts, in the caller's order.
        pub contacts: Vec<Contact>,
        /// Friction coefficient the regions hold at.
        pub mu: f64,
        /// How the regions were grown: "uniform" (one radius) or "maximal" (each end pushed out in turn).
        pub mode: RegionMode,
        /// Whether the nominal grasp is force closure (otherwise every region is empty).
        pub force_closure: bool,
        /// Largest arc length r such that every choice of points within r of the nominal ones (clipped at the edges' ends) is force closure, in the polygon's units; 0 when not force closure; higher is better.
        pub radius: f64,
        /// Whether the regions fill their whole edges (up to the vertex margin): then radius is the least r that fills them.
        pub saturated: bool,
        /// Edge parameter of each region's lower end (k,), NaN when empty.
        pub t_low: Vec<f64>,
        /// Edge parameter of each region's upper end (k,), NaN when empty.
        pub t_high: Vec<f64>,
        /// Lower end point of each region (k, 2), NaN when empty.
        pub low_points: Vec<[f64; 2]>,
        /// Upper end point of each region (k, 2), NaN when empty.
        pub high_points: Vec<[f64; 2]>,
        /// Arc length of each region (k,), 0 when empty; higher is better.
        pub lengths: Vec<f64>,
        /// Least Ferrari–Canny epsilon over every choice of points in the regions (the smaller of the two extreme corners'), 0 when empty; higher is better.
        pub worst_epsilon: f64,
    }
}

/// One contact's place on its edge, in arc length from the edge's first vertex.
#[derive(Debug, Clone, Copy)]
struct Slot {
    start: Point2<f64>,
    tangent: Vector2<f64>,
    normal: Vector2<f64>,
    length: f64,
    /// The nominal contact's arc length.
    nominal: f64,
    /// The least and greatest arc length a region may reach.
    lowest: f64,
    highest: f64,
}

/// The contacts of a grasp as slots, and the wrench frame.
struct Grasp {
    frame: WrenchFrame,
    slots: Vec<Slot>,
    mu: f64,
}

impl Grasp {
    fn new(polygon: &Polygon, contacts: &[Contact], mu: f64) -> Grasp {
        let slots = contacts
            .iter()
            .map(|c| {
                let length = polygon.edge_length(c.edge);
                let (start, _) = polygon.edge(c.edge);
                Slot {
                    start,
                    tangent: c.tangent,
                    normal: c.normal,
                    length,
                    nominal: c.t * length,
                    lowest: REGION_VERTEX_MARGIN * length,
                    highest: (1.0 - REGION_VERTEX_MARGIN) * length,
                }
            })
            .collect();
        Grasp {
            frame: WrenchFrame::of(polygon),
            slots,
            mu,
        }
    }

    /// The primitive wrenches with contact `i` at arc length `u[i]`.
    fn wrenches_at(&self, u: &[f64], out: &mut Vec<Vector3<f64>>) {
        out.clear();
        for (slot, &ui) in self.slots.iter().zip(u) {
            let point = slot.start + slot.tangent * ui;
            push_contact_wrenches(&self.frame, point, slot.normal, slot.tangent, self.mu, out);
        }
    }

    /// Whether the grasp with contact `i` at `u[i]` is force closure.
    fn closure_at(&self, u: &[f64], buffer: &mut Vec<Vector3<f64>>) -> bool {
        self.wrenches_at(u, buffer);
        is_force_closure(buffer)
    }

    /// Every radius in `(0, full)` where the uniform box's force closure may change:
    /// where a region reaches its edge's end, and the roots of the triple products of
    /// each corner's wrenches, which are affine in `r` between those ends.
    fn uniform_candidates(&self, full: f64) -> Vec<f64> {
        let k = self.slots.len();
        let mut candidates: Vec<f64> = Vec::with_capacity(16 * k);
        let (mut w0, mut w1) = (Vec::with_capacity(2 * k), Vec::with_capacity(2 * k));
        let mut u = vec![0.0; k];
        let mut ends: Vec<f64> = Vec::with_capacity(k + 2);
        for upper in [false, true] {
            ends.clear();
            Vec::push(&mut ends, 0.0);
            Vec::push(&mut ends, full);
            for s in &self.slots {
                let end = if upper {
                    s.highest - s.nominal
                } else {
                    s.nominal - s.lowest
                };
                if end > 0.0 && end < full {
                    Vec::push(&mut ends, end);
                    Vec::push(&mut candidates, end);
                }
            }
            ends.sort_unstable_by(f64::total_cmp);
            self.corner(ends[0], upper, &mut u);
            self.wrenches_at(&u, &mut w1);
            for pair in ends.windows(2) {
                if pair[1] > pair[0] {
                    std::mem::swap(&mut w0, &mut w1);
                    self.corner(pair[1], upper, &mut u);
                    self.wrenches_at(&u, &mut w1);
                    push_triple_roots(&w0, &w1, pair[0], pair[1], &mut candidates);
                }
            }
        }
        candidates
    }

    /// The lower (or upper) corner of the uniform box of radius `r`, into `u`.
    fn corner(&self, r: f64, upper: bool, u: &mut [f64]) {
        for (slot, ui) in self.slots.iter().zip(u.iter_mut()) {
            *ui = if upper {
                (slot.nominal + r).min(slot.highest)
            } else {
                (slot.nominal - r).max(slot.lowest)
            };
        }
    }

    /// The uniform box of radius `r`, into `low` and `high`.
    fn uniform_box(&self, r: f64, low: &mut [f64], high: &mut [f64]) {
        for ((slot, lo), hi) in self.slots.iter().zip(low.iter_mut()).zip(high.iter_mut()) {
            *lo = (slot.nominal - r).max(slot.lowest);
            *hi = (slot.nominal + r).min(slot.highest);
        }
    }
}

/// The box certificate: every choice in `prod_i [low_i, high_i]` is force closure
/// iff the two corners `low` and `high` are (module docs).
fn box_is_force_closure(
    grasp: &Grasp,
    low: &[f64],
    high: &[f64],
    buffer: &mut Vec<Vector3<f64>>,
) -> bool {
    grasp.closure_at(low, buffer) && grasp.closure_at(high, buffer)
}

/// The independent contact regions of a grasp (see [`ContactRegions`] and the module
/// docs for the certificate).
///
/// `mode` [`RegionMode::Uniform`] finds the largest radius `r` (from the roots of the
/// corners' triple products, confirmed by the exact box test, else by bisection on
/// it to the resolution of doubles) and reports it less [`REGION_BACKOFF`] of
/// itself; [`RegionMode::Maximal`] then pushes each end outward in turn (contact
/// order, lower end first) as far as the box stays force closure, each by the same
/// search, so that afterwards no single end can move out. A grasp that is not force closure gets radius 0 and empty regions.
///
/// `cancel`, when given, is checked between the steps of the maximal mode.
///
/// # Errors
/// [`Error::InvalidArgument`] for a bad `mu` or a finger count outside 1..=16;
/// [`Error::Cancelled`] when `cancel` is set.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, Polygon};
/// use fcgrasp::quality::{contact_regions, RegionMode};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// let r = contact_regions(&square, &cs, 0.3, RegionMode::Uniform, None).unwrap();
/// // Two fingers slide the same way round the boundary: |(0.5 + r) - (0.5 - r)| < 0.3.
/// assert!((r.radius - 0.15).abs() < 1e-6);
/// ```
pub fn contact_regions(
    polygon: &Polygon,
    contacts: &[Contact],
    mu: f64,
    mode: RegionMode,
    cancel: Option<&AtomicBool>,
) -> Result<ContactRegions> {
    check_mu(mu)?;
    check_finger_count(contacts.len())?;
    let grasp = Grasp::new(polygon, contacts, mu);
    let k = contacts.len();
    let mut buffer = Vec::with_capacity(2 * k);
    let nominal: Vec<f64> = grasp.slots.iter().map(|s| s.nominal).collect();
    let force_closure = grasp.closure_at(&nominal, &mut buffer);
    if !force_closure {
        return Ok(ContactRegions {
            contacts: contacts.to_vec(),
            mu,
            mode,
            force_closure,
            radius: 0.0,
            saturated: false,
            t_low: vec![f64::NAN; k],
            t_high: vec![f64::NAN; k],
            low_points: vec![[f64::NAN; 2]; k],
            high_points: vec![[f64::NAN; 2]; k],
            lengths: vec![0.0; k],
            worst_epsilon: 0.0,
        });
    }
    let (mut low, mut high) = (nominal.clone(), nominal.clone());
    // The least radius that fills every edge.
    let full = grasp
        .slots
        .iter()
        .map(|s| (s.nominal - s.lowest).max(s.highest - s.nominal))
        .fold(0.0, f64::max);
    grasp.uniform_box(full, &mut low, &mut high);
    let saturated = box_is_force_closure(&grasp, &low, &high, &mut buffer);
    let radius = if saturated {
        full
    } else {
        let holds = |r| {
            grasp.uniform_box(r, &mut low, &mut high);
            box_is_force_closure(&grasp, &low, &high, &mut buffer)
        };
        let (certified, critical) = if 2 * k <= ROOT_SEARCH_LIMIT {
            let mut candidates = grasp.uniform_candidates(full);
            search_roots(full, 0.0, &mut candidates, holds)
        } else {
            bisect(0.0, full, holds)
        };
        let radius = certified.min(critical * (1.0 - REGION_BACKOFF));
        grasp.uniform_box(radius, &mut low, &mut high);
        radius
    };
    if mode == RegionMode::Maximal && !saturated {
        for i in 0..k {
            for upper in [false, true] {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return Err(Error::Cancelled);
                }
                push_end(&grasp, i, upper, &mut low, &mut high, &mut buffer);
            }
        }
    }
    let slots = &grasp.slots;
    let worst_epsilon = {
        grasp.wrenches_at(&low, &mut buffer);
        let at_low = epsilon(&buffer);
        grasp.wrenches_at(&high, &mut buffer);
        at_low.min(epsilon(&buffer))
    };
    let point = |s: &Slot, u: f64| {
        let p = s.start + s.tangent * u;
        [p.x, p.y]
    };
    Ok(ContactRegions {
        contacts: contacts.to_vec(),
        mu,
        mode,
        force_closure,
        radius,
        saturated,
        t_low: slots.iter().zip(&low).map(|(s, &u)| u / s.length).collect(),
        t_high: slots
            .iter()
            .zip(&high)
            .map(|(s, &u)| u / s.length)
            .collect(),
        low_points: slots.iter().zip(&low).map(|(s, &u)| point(s, u)).collect(),
        high_points: slots.iter().zip(&high).map(|(s, &u)| point(s, u)).collect(),
        lengths: low.iter().zip(&high).map(|(&a, &b)| b - a).collect(),
        worst_epsilon,
    })
}

/// Pushes the lower (or upper) end of region `i` outward as far as the box stays
/// force closure. Only the corner holding that end changes, so only it is tested.
fn push_end(
    grasp: &Grasp,
    i: usize,
    upper: bool,
    low: &mut [f64],
    high: &mut [f64],
    buffer: &mut Vec<Vector3<f64>>,
) {
    let slot = grasp.slots[i];
    let corner: &mut [f64] = if upper { high } else { low };
    let current = corner[i];
    let (limit, sign) = if upper {
        (slot.highest, 1.0)
    } else {
        (slot.lowest, -1.0)
    };
    // Distances outward from the current end.
    let room = (limit - current) * sign;
    if !(room > 0.0) {
        return;
    }
    corner[i] = limit;
    if grasp.closure_at(corner, buffer) {
        return;
    }
    let (certified, critical) = if buffer.len() <= ROOT_SEARCH_LIMIT {
        // The wrenches at the limit are in the buffer; those at the current end next.
        let at_limit = buffer.clone();
        corner[i] = current;
        grasp.wrenches_at(corner, buffer);
        let mut candidates: Vec<f64> = Vec::new();
        push_triple_roots(buffer, &at_limit, 0.0, room, &mut candidates);
        search_roots(room, (current - slot.nominal).abs(), &mut candidates, |d| {
            corner[i] = current + sign * d;
            grasp.closure_at(corner, buffer)
        })
    } else {
        bisect(0.0, room, |d| {
            corner[i] = current + sign * d;
            grasp.closure_at(corner, buffer)
        })
    };
    // Back off by a fraction of the critical end's distance from the nominal contact.
    let critical_distance = (current + sign * critical - slot.nominal).abs();
    let backed = critical_distance * (1.0 - REGION_BACKOFF);
    let current_distance = (current - slot.nominal).abs();
    let outward = (backed - current_distance).clamp(0.0, certified);
    corner[i] = current + sign * outward;
}

#[cfg(test)]
mod tests;
