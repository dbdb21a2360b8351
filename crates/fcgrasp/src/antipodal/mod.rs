//! Every antipodal (parallel-jaw) grasp of a polygon, exactly: per pair of edges,
//! the region of contact parameters `(t_i, t_j)` where two jaws make a
//! force-closure grasp.
//!
//! Two contacts `a` on edge `i` and `b` on edge `j` are force closure exactly when
//! `b - a` lies strictly inside the friction cone at `a` and `a - b` inside the one
//! at `b` (jaws closing on the part, [`Direction::Close`]), or the mirrored
//! condition (jaws opening inside a slot or bore, [`Direction::Open`]). On a fixed
//! edge pair `d = b - a = v_j - v_i - t_i e_i + t_j e_j` is affine in `(t_i, t_j)`,
//! and each cone condition `|d · tau| < mu (d · n)` is two linear inequalities, so
//! the region is the unit square (less the edge margin) clipped by four
//! half-planes: a convex polygon, computed exactly. Edge pairs whose normals are
//! farther than `2 atan(mu)` from opposite hold no grasp and are skipped before any
//! clipping. The opening limits are conics in `(t_i, t_j)` (see [`limits`]): a
//! limited region is reported as a polygon inside it that misses at most
//! [`limits::AREA_LOSS`] of its area. With jaws of a width, or closing from outside
//! a non-convex part, a region is kept where [`reach`] certifies every grasp of it
//! reachable (the whole region, or else the cells of a 32 x 32 grid over it, merged
//! into rectangles).
//!
//! Each region's best grasp minimises the larger of the two angles between `ab`
//! and the cone axes. That angle depends only on the direction of `d`, which over a
//! region ranges over an interval of angles, so the best direction is the bisector
//! of the two axes clamped to that interval; the grasps of that direction form a
//! chord of the region, and of these the one farthest from the region's border
//! (in arc length along the two edges) is taken.

pub mod limits;
mod pair;
pub mod plane;
pub mod reach;

use crate::error::{check_mu, short, Error, Result};
use crate::geometry::Polygon;
use pair::{dot, pt, reachable_parts, region_record, Pair};
use plane::Pt;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Parts with at least this many edges are searched on rayon's pool.
pub const PARALLEL_EDGES: usize = 64;

/// Cells per side of the grid on which a region cut by reachability is certified.
pub const REACH_GRID: usize = 32;

/// A cell of that grid that is neither certified reachable nor certified blocked is
/// split into quarters, and so on, up to this many times: near the border of the
/// blocked set the grid is [`REACH_GRID`] `* 2^REACH_REFINE` (256) cells a side.
pub const REACH_REFINE: usize = 3;

crate::record! {
    /// The settings of [`antipodal_grasps`].
    #[derive(Debug, Clone, PartialEq)]
    pub struct AntipodalSettings {
        /// Friction coefficient at both jaws (>= 0).
        pub mu: f64,
        /// Largest jaw opening |b - a|, in the part's units (None: no limit).
        pub max_opening: Option<f64>,
        /// Smallest jaw opening |b - a|, in the part's units.
        pub min_opening: f64,
        /// Width of each jaw's pad, perpendicular to ab, in the part's units (0: a line).
        pub jaw_width: f64,
        /// Which jaw grasps: "close" (squeezing the part), "open" (pushing outward inside a slot) or "both".
        pub direction: String,
        /// "normal": keep only grasps the jaws can reach along ab; "none": no reachability check.
        pub approach: String,
        /// Smallest arc length between a contact and either end of its edge, in the part's units.
        pub edge_margin: f64,
    }
}

impl Default for AntipodalSettings {
    fn default() -> Self {
        AntipodalSettings {
            mu: 0.3,
            max_opening: None,
            min_opening: 0.0,
            jaw_width: 0.0,
            direction: "close".to_string(),
            approach: "normal".to_string(),
            edge_margin: 0.0,
        }
    }
}

/// Which way the jaws push.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// The jaws close on the part from outside.
    Close,
    /// The jaws open inside a slot or bore and push outward.
    Open,
}

impl Direction {
    /// `"close"` or `"open"`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::antipodal::Direction;
    /// assert_eq!(Direction::Close.name(), "close");
    /// assert_eq!(Direction::Open.name(), "open");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Direction::Close => "close",
            Direction::Open => "open",
        }
    }
}

impl AntipodalSettings {
    /// The directions asked for.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `direction` unless it is "close", "open" or "both".
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{antipodal::{AntipodalSettings, Direction}, Error};
    /// assert_eq!(AntipodalSettings::default().directions().unwrap(), [Direction::Close]);
    /// let both = AntipodalSettings { direction: "both".to_string(), ..Default::default() };
    /// assert_eq!(both.directions().unwrap(), [Direction::Close, Direction::Open]);
    /// let bad = AntipodalSettings { direction: "sideways".to_string(), ..Default::default() };
    /// assert!(matches!(bad.directions(), Err(Error::InvalidArgument { name: "direction", .. })));
    /// ```
    pub fn directions(&self) -> Result<Vec<Direction>> {
        match self.direction.as_str() {
            "close" => Ok(vec![Direction::Close]),
            "open" => Ok(vec![Direction::Open]),
            "both" => Ok(vec![Direction::Close, Direction::Open]),
            other => Err(Error::argument(
                "direction",
                format!("must be \"close\", \"open\" or \"both\", got {other:?}"),
            )),
        }
    }

    /// Whether reachability is checked.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `approach` unless it is "normal" or "none".
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{antipodal::AntipodalSettings, Error};
    /// assert!(AntipodalSettings::default().checks_reach().unwrap()); // "normal"
    /// let none = AntipodalSettings { approach: "none".to_string(), ..Default::default() };
    /// assert!(!none.checks_reach().unwrap());
    /// let bad = AntipodalSettings { approach: "above".to_string(), ..Default::default() };
    /// assert!(matches!(bad.checks_reach(), Err(Error::InvalidArgument { name: "approach", .. })));
    /// ```
    pub fn checks_reach(&self) -> Result<bool> {
        match self.approach.as_str() {
            "normal" => Ok(true),
            "none" => Ok(false),
            other => Err(Error::argument(
                "approach",
                format!("must be \"normal\" or \"none\", got {other:?}"),
            )),
        }
    }

    /// Checks every setting against `polygon`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `mu`, `max_opening` (unless None or > 0),
    /// `min_opening` (unless finite, >= 0 and at most `max_opening`), `jaw_width`
    /// (unless finite and >= 0), `direction`, `approach`, or `edge_margin` (unless
    /// finite, >= 0 and leaving some point on the longest edge, whose index and
    /// length the message gives).
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{antipodal::AntipodalSettings, Polygon};
    /// let square = Polygon::new(&[[0., 0.], [1., 0.], [1., 1.], [0., 1.]]).unwrap();
    /// let bad = AntipodalSettings { max_opening: Some(0.0), ..Default::default() };
    /// assert!(bad.validate(&square).unwrap_err().to_string().contains("max_opening"));
    /// ```
    pub fn validate(&self, polygon: &Polygon) -> Result<()> {
        check_mu(self.mu)?;
        if let Some(max) = self.max_opening {
            if !(max > 0.0) {
                return Err(Error::argument(
                    "max_opening",
                    format!("must be a number > 0 (or None for no limit), got {max}"),
                ));
            }
        }
        if !(self.min_opening.is_finite() && self.min_opening >= 0.0) {
            return Err(Error::argument(
                "min_opening",
                format!("must be a finite number >= 0, got {}", self.min_opening),
            ));
        }
        if let Some(max) = self.max_opening {
            if self.min_opening > max {
                return Err(Error::argument(
                    "min_opening",
                    format!(
                        "is {}, above max_opening = {}",
                        short(self.min_opening),
                        short(max)
                    ),
                ));
            }
        }
        if !(self.jaw_width.is_finite() && self.jaw_width >= 0.0) {
            return Err(Error::argument(
                "jaw_width",
                format!("must be a finite number >= 0, got {}", self.jaw_width),
            ));
        }
        self.directions()?;
        self.checks_reach()?;
        let (longest, length) = (0..polygon.n_edges())
            .map(|k| (k, polygon.edge_length(k)))
            .fold((0, 0.0), |best, e| if e.1 > best.1 { e } else { best });
        if !(self.edge_margin.is_finite() && self.edge_margin >= 0.0) {
            return Err(Error::argument(
                "edge_margin",
                format!("must be a finite number >= 0, got {}", self.edge_margin),
            ));
        }
        if 2.0 * self.edge_margin > length {
            return Err(Error::argument(
                "edge_margin",
                format!(
                    "{} leaves no admissible point on any edge: the longest, edge {longest}, is {} long (at most {})",
                    short(self.edge_margin),
                    short(length),
                    short(0.5 * length)
                ),
            ));
        }
        Ok(())
    }
}

crate::record! {
    /// One region of antipodal grasps on a pair of edges, with its best grasp.
    #[derive(Debug, Clone, PartialEq)]
    pub struct AntipodalRegion {
        /// The two edges (i, j), i < j: contact a on edge i, b on edge j.
        pub edges: Vec<usize>,
        /// "close" (the jaws squeeze the part) or "open" (they push outward).
        pub direction: String,
        /// The region's polygon (m, 2) in (t_i, t_j), counter-clockwise; every point inside is force closure.
        pub polygon: Vec<[f64; 2]>,
        /// Its area in the (t_i, t_j) plane.
        pub area: f64,
        /// Whether the polygon is the whole region on this edge pair (no opening limit or reachability cut it).
        pub exact: bool,
        /// The best grasp's parameters (t_i, t_j).
        pub t: Vec<f64>,
        /// The best grasp's contacts a, b (2, 2).
        pub contacts: Vec<[f64; 2]>,
        /// The best grasp's jaw opening |b - a|, in the part's units.
        pub opening: f64,
        /// The larger of the best grasp's two angles between ab and the cone axes, in radians (smaller is better).
        pub angle: f64,
        /// The best grasp's required friction: tan of its angle (the two-finger cone rule).
        pub required_friction: f64 => null_is_inf,
        /// The best grasp's Ferrari-Canny epsilon at mu.
        pub epsilon: f64,
        /// The best grasp's distance to the region's border, in arc length along the two edges.
        pub margin: f64,
    }
}

/// What [`antipodal_grasps`] returns: the settings and the regions, best first.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AntipodalGrasps {
    /// The settings used.
    pub settings: AntipodalSettings,
    /// The regions, by their best grasp's angle (to 1e-12 rad; then widest margin first).
    pub regions: Vec<AntipodalRegion>,
}

/// The regions by their best grasp's angle (angles within 1e-12 rad tie, rounding,
/// and go to the widest margin), then edges, direction and parameters; a stable
/// sort. The keys are computed once and an index sorted, so that the records (and
/// their comparison of strings and vectors) move and compare once, not per step.
fn best_first(regions: Vec<AntipodalRegion>) -> Vec<AntipodalRegion> {
    /// Rounded angle, margin, edges, whether opening, parameters.
    type Key = (f64, f64, [usize; 2], bool, [f64; 2]);
    let keys: Vec<Key> = regions
        .iter()
        .map(|r| {
            (
                (r.angle * 1e12).round(),
                r.margin,
                [r.edges[0], r.edges[1]],
                r.direction == Direction::Open.name(),
                [r.t[0], r.t[1]],
            )
        })
        .collect();
    let mut order: Vec<usize> = (0..regions.len()).collect();
    order.sort_unstable_by(|&x, &y| {
        let (a, b) = (&keys[x], &keys[y]);
        a.0.total_cmp(&b.0)
            .then(b.1.total_cmp(&a.1))
            .then(a.2.cmp(&b.2))
            .then(a.3.cmp(&b.3))
            .then(a.4[0].total_cmp(&b.4[0]))
            .then(a.4[1].total_cmp(&b.4[1]))
            .then(x.cmp(&y))
    });
    let mut slots: Vec<Option<AntipodalRegion>> = regions.into_iter().map(Some).collect();
    order.iter().filter_map(|&k| slots[k].take()).collect()
}

/// Every antipodal grasp region of `polygon` (see the module docs), best first.
///
/// `cancel`, when given, is checked once per edge (and per grid row of a region
/// cut by reachability): soon after it is set the call returns [`Error::Cancelled`].
/// Parts of [`PARALLEL_EDGES`] edges or more run on rayon's pool; the result does
/// not depend on the number of threads.
///
/// # Errors
/// Those of [`AntipodalSettings::validate`]; [`Error::Cancelled`].
///
/// # Example
/// ```
/// use fcgrasp::{antipodal::{antipodal_grasps, AntipodalSettings}, Polygon};
/// let rect = Polygon::new(&[[0., 0.], [2., 0.], [2., 1.], [0., 1.]]).unwrap();
/// let grasps = antipodal_grasps(&rect, &AntipodalSettings::default(), None).unwrap();
/// // The short sides (edges 1 and 3: the wider band, so the wider margin) and
/// // the long ones (0 and 2), both squeezed perpendicularly.
/// let pairs: Vec<_> = grasps.regions.iter().map(|r| r.edges.clone()).collect();
/// assert_eq!(pairs, [vec![1, 3], vec![0, 2]]);
/// assert!(grasps.regions[0].angle.abs() < 1e-12 && grasps.regions[0].epsilon > 0.0);
/// ```
pub fn antipodal_grasps(
    polygon: &Polygon,
    settings: &AntipodalSettings,
    cancel: Option<&AtomicBool>,
) -> Result<AntipodalGrasps> {
    settings.validate(polygon)?;
    let directions = settings.directions()?;
    // On a convex part every jaw reaches its contact (see `reach`'s own-edge rule).
    let reach = settings.checks_reach()? && !polygon.is_convex();
    let mu = settings.mu;
    let mut regions = Vec::new();
    if mu == 0.0 {
        return Ok(AntipodalGrasps {
            settings: settings.clone(),
            regions,
        });
    }
    let n = polygon.n_edges();
    let normals: Vec<Pt> = (0..n).map(|k| pt(polygon.inward_normal(k))).collect();
    // Cones of half-angle atan(mu) around n_i and -n_j overlap iff the angle
    // between n_i and -n_j is below 2 atan(mu).
    let cos_limit = (1.0 - mu * mu) / (1.0 + mu * mu) - 1e-12;
    let (min, max) = (
        settings.min_opening,
        settings.max_opening.unwrap_or(f64::INFINITY),
    );
    let limited = min > 0.0 || max.is_finite();
    let cancelled = || cancel.is_some_and(|c| c.load(Ordering::Relaxed));
    // The regions of the pairs (i, j > i).
    let row = |i: usize| -> Result<Vec<AntipodalRegion>> {
        if cancelled() {
            return Err(Error::Cancelled);
        }
        let mut scratch = Vec::with_capacity(16);
        let mut out = Vec::new();
        for j in i + 1..n {
            if -dot(normals[i], normals[j]) <= cos_limit {
                continue;
            }
            let pair = Pair::of(polygon, i, j);
            for &direction in &directions {
                let ring = pair.region(direction, mu, settings.edge_margin, &mut scratch);
                if ring.len() < 3 || !(plane::area(&ring) > 1e-15) {
                    continue;
                }
                let (parts, mut exact) = if limited {
                    match limits::limit(&ring, &pair.map, min, max) {
                        None => (vec![ring], true),
                        Some(parts) => (parts, false),
                    }
                } else {
                    (vec![ring], true)
                };
                let mut kept = Vec::new();
                for part in parts {
                    if reach {
                        let (pieces, cut) = reachable_parts(
                            polygon,
                            &pair,
                            direction,
                            part,
                            settings.jaw_width,
                            cancel,
                        )?;
                        exact &= !cut;
                        kept.extend(pieces);
                    } else {
                        kept.push(part);
                    }
                }
                let single = kept.len() == 1;
                for part in kept {
                    if let Some(r) =
                        region_record(polygon, &pair, direction, part, exact && single, mu)
                    {
                        out.push(r);
                    }
                }
            }
        }
        Ok(out)
    };
    // Large parts run on rayon's pool; the sort below makes the order independent
    // of the threads.
    let rows: Vec<Vec<AntipodalRegion>> = if n >= PARALLEL_EDGES {
        (0..n).into_par_iter().map(row).collect::<Result<_>>()?
    } else {
        (0..n).map(row).collect::<Result<_>>()?
    };
    regions.extend(rows.into_iter().flatten());
    Ok(AntipodalGrasps {
        settings: settings.clone(),
        regions: best_first(regions),
    })
}

#[cfg(test)]
mod tests;
