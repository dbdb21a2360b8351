//! The spacing and edge-margin limits of a synthesis run: their defaults on a polygon, their checks, and how far a grasp falls short of them.
//!
//! * **Spacing** of two contacts: the arc length between them along the boundary
//!   (the shorter way round). `min_spacing` is the least spacing a run allows.
//! * **Edge clearance** of a contact: the arc length from it to the nearer end of its
//!   edge, `min(t, 1 - t) l`. `edge_margin` is the least clearance a run allows, so an
//!   edge shorter than twice the margin holds no finger.
//!
//! A contact on the limit counts as too close when it is within [`LIMIT_SLACK`]
//! (relative) of it, so that a returned grasp clears its limits by a rounding error's
//! width whichever way they are measured (from `s`, from `t`, from the points).

use super::options::SolveSettings;
use crate::error::{Error, Result};
use crate::geometry::Polygon;

/// A grasp must clear its limits by this fraction of them.
pub const LIMIT_SLACK: f64 = 1e-9;

/// Without a finger width, the default `min_spacing` is this fraction of the perimeter.
pub const DEFAULT_SPACING_FRACTION: f64 = 0.01;

/// Without a finger width, the default `edge_margin` is this fraction of the median
/// edge length.
pub const DEFAULT_MARGIN_FRACTION: f64 = 0.05;

/// The limits of a run on one polygon, in the polygon's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Least arc length between two contacts (0: none).
    pub min_spacing: f64,
    /// Least arc length between a contact and either end of its edge (0: none).
    pub edge_margin: f64,
}

/// The median of the polygon's edge lengths (the mean of the middle two for an even
/// number of edges).
fn median_edge_length(polygon: &Polygon) -> f64 {
    let mut lengths: Vec<f64> = (0..polygon.n_edges())
        .map(|i| polygon.edge_length(i))
        .collect();
    lengths.sort_by(f64::total_cmp);
    let n = lengths.len();
    if n % 2 == 1 {
        lengths[n / 2]
    } else {
        0.5 * (lengths[n / 2 - 1] + lengths[n / 2])
    }
}

/// The default `min_spacing` on `polygon` for a finger of width `finger_width`: the
/// width when it is set (two fingers side by side), else 1 % of the perimeter.
///
/// # Example
/// ```
/// use fcgrasp::{synth::default_min_spacing, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// assert_eq!(default_min_spacing(&square, 0.0), 0.04);
/// assert_eq!(default_min_spacing(&square, 0.2), 0.2);
/// ```
pub fn default_min_spacing(polygon: &Polygon, finger_width: f64) -> f64 {
    if finger_width > 0.0 {
        finger_width
    } else {
        DEFAULT_SPACING_FRACTION * polygon.perimeter()
    }
}

/// The default `edge_margin` on `polygon` for a finger of width `finger_width`: half
/// the width when it is set (the finger's face stays on its edge), else 5 % of the
/// median edge length.
///
/// # Example
/// ```
/// use fcgrasp::{synth::default_edge_margin, Polygon};
/// let rectangle = Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]]).unwrap();
/// assert!((default_edge_margin(&rectangle, 0.0) - 0.15).abs() < 1e-15);
/// assert_eq!(default_edge_margin(&rectangle, 0.5), 0.25);
/// ```
pub fn default_edge_margin(polygon: &Polygon, finger_width: f64) -> f64 {
    if finger_width > 0.0 {
        0.5 * finger_width
    } else {
        DEFAULT_MARGIN_FRACTION * median_edge_length(polygon)
    }
}

/// Checks an edge margin on `polygon`: a finite number >= 0 that leaves an admissible
/// point on some edge (it must be below half the longest edge).
///
/// # Errors
/// [`Error::InvalidArgument`] naming `edge_margin` (and, when the margin is too large,
/// the longest edge and its length).
///
/// # Example
/// ```
/// use fcgrasp::{synth::check_edge_margin, Polygon};
/// let rectangle = Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]]).unwrap();
/// assert!(check_edge_margin(&rectangle, 1.9).is_ok());
/// let err = check_edge_margin(&rectangle, 2.0).unwrap_err().to_string();
/// assert!(err.contains("edge_margin") && err.contains("edge 0"), "{err}");
/// ```
pub fn check_edge_margin(polygon: &Polygon, edge_margin: f64) -> Result<()> {
    if !(edge_margin.is_finite() && edge_margin >= 0.0) {
        return Err(Error::argument(
            "edge_margin",
            format!("must be a finite number >= 0, got {edge_margin}"),
        ));
    }
    let (longest, length) = (0..polygon.n_edges())
        .map(|i| (i, polygon.edge_length(i)))
        .fold((0, 0.0), |best, e| if e.1 > best.1 { e } else { best });
    if edge_margin > 0.0 && 2.0 * edge_margin * (1.0 + LIMIT_SLACK) >= length {
        return Err(Error::argument(
            "edge_margin",
            format!(
                "{edge_margin} leaves no admissible point on any edge: the longest, edge {longest}, \
                 is {length} long, so the margin must be below {}",
                0.5 * length
            ),
        ));
    }
    Ok(())
}

/// Checks a spacing for `fingers` fingers on `polygon`: a finite number >= 0 of at
/// most the perimeter over the number of fingers.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `min_spacing`.
///
/// # Example
/// ```
/// use fcgrasp::{synth::check_min_spacing, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// assert!(check_min_spacing(&square, 1.0, 4).is_ok());
/// assert!(check_min_spacing(&square, 1.5, 3).is_err());
/// ```
pub fn check_min_spacing(polygon: &Polygon, min_spacing: f64, fingers: usize) -> Result<()> {
    if !(min_spacing.is_finite() && min_spacing >= 0.0) {
        return Err(Error::argument(
            "min_spacing",
            format!("must be a finite number >= 0, got {min_spacing}"),
        ));
    }
    let most = polygon.perimeter() / fingers.max(1) as f64;
    if min_spacing > most {
        return Err(Error::argument(
            "min_spacing",
            format!(
                "must be at most the perimeter / fingers = {most} ({fingers} fingers do not fit \
                 farther apart), got {min_spacing}"
            ),
        ));
    }
    Ok(())
}

impl Limits {
    /// The limits of `options` on `polygon`: each given one, or its default (from the
    /// finger's width), checked.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `min_spacing` or `edge_margin` (a default that
    /// does not fit the polygon, from a wide finger, says so).
    pub fn resolve(polygon: &Polygon, options: &SolveSettings) -> Result<Limits> {
        let width = options.quality.finger.width;
        let default_note = |err: Error, what: &str| {
            match (err, width > 0.0) {
            (Error::InvalidArgument { name, message }, true) => Error::argument(
                name,
                format!("{message} (its default, from finger_width = {width}{what}; pass {name} to choose it)"),
            ),
            (err, _) => err,
        }
        };
        let min_spacing = match options.min_spacing {
            Some(given) => {
                check_min_spacing(polygon, given, options.fingers)?;
                given
            }
            None => {
                let value = default_min_spacing(polygon, width);
                check_min_spacing(polygon, value, options.fingers)
                    .map_err(|e| default_note(e, ""))?;
                value
            }
        };
        let edge_margin = match options.edge_margin {
            Some(given) => {
                check_edge_margin(polygon, given)?;
                given
            }
            None => {
                // A finger lowered from above touches at a point: it needs no face on
                // the edge, so its width sets no margin.
                let face = if options.approach == super::options::Approach::Top {
                    0.0
                } else {
                    width
                };
                let value = default_edge_margin(polygon, face);
                check_edge_margin(polygon, value).map_err(|e| default_note(e, " / 2"))?;
                value
            }
        };
        Ok(Limits {
            min_spacing,
            edge_margin,
        })
    }

    /// How far a grasp falls short of the limits: for each contact nearer an end of its
    /// edge than the margin and each pair of contacts nearer each other than the
    /// spacing, 1 plus the shortfall relative to the limit (so between 1 and 2). 0 when
    /// the grasp clears both. `contacts` are `(edge, t, s)`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::{synth::Limits, Polygon};
    /// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    /// let limits = Limits { min_spacing: 0.0, edge_margin: 0.1 };
    /// // 0.05 from a corner: half the margin short.
    /// let short = limits.shortfall(&square, &[(0, 0.05, 0.0125), (2, 0.5, 0.625)]);
    /// assert!((short - 1.5).abs() < 1e-9);
    /// ```
    pub fn shortfall(&self, polygon: &Polygon, contacts: &[(usize, f64, f64)]) -> f64 {
        self.shortfall_with(polygon, contacts, |_| false)
    }

    /// [`Limits::shortfall`], skipping the edge margin of the contacts on the edges
    /// for which `clears_margin(edge)` holds (each must then clear it, as
    /// [`Limits::clears_margin`] ensures). Inlined: a run's few contacts unroll.
    #[inline(always)]
    pub(crate) fn shortfall_with(
        &self,
        polygon: &Polygon,
        contacts: &[(usize, f64, f64)],
        clears_margin: impl Fn(usize) -> bool,
    ) -> f64 {
        let mut total = 0.0;
        if self.edge_margin > 0.0 {
            let needed = self.margin_needed();
            for &(edge, t, _) in contacts {
                if clears_margin(edge) {
                    continue;
                }
                let clearance = t.min(1.0 - t) * polygon.edge_length(edge);
                if clearance < needed {
                    total += 1.0 + (self.edge_margin - clearance).max(0.0) / self.edge_margin;
                }
            }
        }
        if self.min_spacing > 0.0 {
            let needed = self.min_spacing * (1.0 + LIMIT_SLACK);
            let perimeter = polygon.perimeter();
            let holes = polygon.n_holes() > 0;
            // Most grasps are spread out: one pass over the neighbours settles them.
            if holes || !neighbours_clear(contacts, perimeter, needed) {
                for (i, a) in contacts.iter().enumerate() {
                    for b in &contacts[i + 1..] {
                        let spacing = if holes {
                            // Along the ring both lie on (apart on different rings).
                            polygon.arc_between_points(a.0, a.2, b.0, b.2)
                        } else {
                            arc_between(a.2, b.2) * perimeter
                        };
                        if spacing < needed {
                            total += 1.0 + (self.min_spacing - spacing).max(0.0) / self.min_spacing;
                        }
                    }
                }
            }
        }
        total
    }

    /// The least clearance that counts as clear of the edge margin.
    fn margin_needed(&self) -> f64 {
        self.edge_margin * (1.0 + LIMIT_SLACK)
    }

    /// Whether every contact with parameter `t` in `[lowest, 1 - lowest]` (as computed)
    /// on an edge of length `length` clears the edge margin in [`Limits::shortfall`].
    /// Its clearance `min(t, 1 - t) length` is then at least
    /// `min(lowest, 1 - (1 - lowest)) length`, computed so, since every rounded
    /// operation is monotone; that is what is compared. True without a margin.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::Limits;
    /// let limits = Limits { min_spacing: 0.0, edge_margin: 0.1 };
    /// assert!(limits.clears_margin(1.0, 0.1 * (1.0 + 4e-9)));
    /// assert!(!limits.clears_margin(1.0, 0.05));
    /// ```
    pub fn clears_margin(&self, length: f64, lowest: f64) -> bool {
        if !(self.edge_margin > 0.0) {
            return true;
        }
        let least = lowest.min(1.0 - (1.0 - lowest)) * length;
        least >= self.margin_needed()
    }
}

/// Whether the contacts' perimeter coordinates (the `s` of `(edge, t, s)`, on a
/// polygon without holes) lie in `[0, 1)` and each step from one to the next, and the
/// wrap-around step from the last back to the first, is at least `needed` once scaled
/// by `perimeter` (`needed > 0`). Then every pair clears `needed` as
/// [`Limits::shortfall`] measures it, so that its pair loop can be skipped:
///
/// * the steps are positive, so the coordinates are sorted, `s_0 < ... < s_{k-1}`;
/// * for a pair `i < j`, its `d = s_j - s_i` (as computed; `|s_i - s_j|` is the same
///   number) is at least the step `s_{i+1} - s_i` and at most `s_{k-1} - s_0 < 1`,
///   because a rounded difference grows with its first operand and shrinks with its
///   second;
/// * so `d` and `1 - d` are at least the step and the wrap-around gap
///   `1 - (s_{k-1} - s_0)`, and their smaller one times `perimeter` (a rounded product
///   grows with its factor) at least `needed`.
///
/// Any NaN, or coordinates out of order, give `false` (the pair loop decides).
///
/// (Checked against the pair loop in the test `neighbours_that_clear_clear_every_pair`.)
#[inline(always)]
fn neighbours_clear(contacts: &[(usize, f64, f64)], perimeter: f64, needed: f64) -> bool {
    let (Some(first), Some(last)) = (contacts.first(), contacts.last()) else {
        return true;
    };
    let mut clear =
        first.2 >= 0.0 && last.2 < 1.0 && (1.0 - (last.2 - first.2)) * perimeter >= needed;
    for pair in contacts.windows(2) {
        clear &= (pair[1].2 - pair[0].2) * perimeter >= needed;
    }
    clear
}

/// The shorter arc between perimeter coordinates `a` and `b`, as a fraction of the
/// perimeter (0 to 1/2).
///
/// # Example
/// ```
/// assert!((fcgrasp::synth::arc_between(0.9, 0.1) - 0.2).abs() < 1e-15);
/// ```
pub fn arc_between(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    // `rem_euclid` is a library call, and the identity below 1 (perimeter coordinates).
    let d = if d < 1.0 { d } else { d.rem_euclid(1.0) };
    d.min(1.0 - d)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::synth::ga::operators;
    use crate::test_support::regular;

    fn rectangle() -> Polygon {
        Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]).unwrap()
    }

    #[test]
    fn defaults_follow_the_finger_width() {
        let r = rectangle();
        let mut options = SolveSettings::default();
        let limits = Limits::resolve(&r, &options).unwrap();
        // Perimeter 6, median edge (1 + 2) / 2.
        assert!((limits.min_spacing - 0.06).abs() < 1e-15);
        assert!((limits.edge_margin - 0.075).abs() < 1e-15);
        options.quality.finger.width = 0.3;
        let limits = Limits::resolve(&r, &options).unwrap();
        assert_eq!((limits.min_spacing, limits.edge_margin), (0.3, 0.15));
    }

    #[test]
    fn a_wide_finger_says_its_defaults_do_not_fit() {
        let mut options = SolveSettings::default();
        options.quality.finger.width = 2.5;
        let err = Limits::resolve(&rectangle(), &options)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("min_spacing") && err.contains("finger_width"),
            "{err}"
        );
        options.min_spacing = Some(0.1);
        let err = Limits::resolve(&rectangle(), &options)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("edge_margin") && err.contains("edge 0"),
            "{err}"
        );
    }

    #[test]
    fn bad_limits_name_their_argument() {
        let r = rectangle();
        for (spacing, margin, name) in [
            (Some(-1.0), None, "min_spacing"),
            (Some(f64::NAN), None, "min_spacing"),
            (Some(2.01), None, "min_spacing"),
            (None, Some(-0.1), "edge_margin"),
            (None, Some(f64::INFINITY), "edge_margin"),
            (None, Some(1.0), "edge_margin"),
        ] {
            let options = SolveSettings {
                min_spacing: spacing,
                edge_margin: margin,
                ..SolveSettings::default()
            };
            let err = Limits::resolve(&r, &options).unwrap_err().to_string();
            assert!(err.contains(name), "{err}");
        }
        // The largest admissible values.
        let options = SolveSettings {
            min_spacing: Some(2.0),
            edge_margin: Some(0.99),
            ..SolveSettings::default()
        };
        assert!(Limits::resolve(&r, &options).is_ok());
    }

    #[test]
    fn an_edge_that_clears_its_margin_clears_it_for_every_contact_on_it() {
        // Margins from 1e-12 to nearly half the edge: wherever `clears_margin`
        // holds, no parameter in [lowest, 1 - lowest] (as the clamp gives them) falls
        // short, by the check `shortfall` makes.
        let square = regular(4);
        let length = square.edge_length(0);
        let mut lcg = crate::test_support::Lcg::new(3);
        let mut next = move || (lcg.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let mut cleared = 0;
        for k in 0..400 {
            let margin = length * 0.5 * 10f64.powf(-12.0 * next()) * (1.0 - 1e-6);
            let limits = Limits {
                min_spacing: 0.0,
                edge_margin: margin,
            };
            let held = margin * (1.0 + 4.0 * LIMIT_SLACK) / length;
            let lowest = if held < 0.5 { held.max(1e-6) } else { 1e-6 };
            if !limits.clears_margin(length, lowest) {
                continue;
            }
            cleared += 1;
            let top = 1.0 - lowest;
            let ts = [
                lowest,
                top,
                lowest.next_up(),
                top.next_down(),
                0.5,
                lowest + (top - lowest) * next(),
            ];
            for t in ts {
                let t = t.clamp(lowest, top);
                let short = limits.shortfall(&square, &[(0, t, square.perimeter_coordinate(0, t))]);
                assert_eq!(short, 0.0, "case {k}: margin {margin}, t = {t}");
            }
        }
        assert!(cleared > 300, "{cleared}");
        // A margin the clamp cannot keep (above half the edge) is never cleared.
        let wide = Limits {
            min_spacing: 0.0,
            edge_margin: 0.6 * length,
        };
        assert!(!wide.clears_margin(length, 1e-6));
    }

    #[test]
    fn shortfall_counts_each_contact_and_pair() {
        let square = regular(4);
        let l = square.edge_length(0);
        let limits = Limits {
            min_spacing: 0.1 * l,
            edge_margin: 0.1 * l,
        };
        let at = |edge: usize, t: f64| (edge, t, square.perimeter_coordinate(edge, t));
        assert_eq!(
            limits.shortfall(&square, &[at(0, 0.5), at(1, 0.5), at(2, 0.5)]),
            0.0
        );
        // One contact at 0.05 l from a vertex: half the margin short.
        let one = limits.shortfall(&square, &[at(0, 0.05), at(1, 0.5), at(2, 0.5)]);
        assert!((one - 1.5).abs() < 1e-9, "{one}");
        // Two contacts on one spot: a pair, a full spacing short.
        let two = limits.shortfall(&square, &[at(0, 0.5), at(0, 0.5), at(2, 0.5)]);
        assert!((two - 2.0).abs() < 1e-12, "{two}");
        // Across the wrap-around of the perimeter coordinate: 0.07 l apart.
        let spacing = Limits {
            edge_margin: 0.0,
            ..limits
        };
        let wrap = spacing.shortfall(&square, &[at(3, 0.95), at(0, 0.02), at(2, 0.5)]);
        assert!((wrap - 1.3).abs() < 1e-9, "{wrap}");
        let none = Limits {
            min_spacing: 0.0,
            edge_margin: 0.0,
        };
        assert_eq!(none.shortfall(&square, &[at(0, 1e-6), at(0, 1e-6)]), 0.0);
    }

    #[test]
    fn neighbours_that_clear_clear_every_pair() {
        // Where the one pass over the neighbours says every pair clears, the pair
        // loop (the definition) finds no pair short; sets built on the limit, across
        // the wrap-around, out of order, with repeats, 1 to 6 contacts.
        let hexagon = regular(6);
        let perimeter = hexagon.perimeter();
        let mut lcg = crate::test_support::Lcg::new(17);
        let mut next = move || (lcg.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let (mut fast, mut total_sets) = (0, 0);
        for case in 0..20_000 {
            let spacing = perimeter * 10f64.powf(-6.0 * next()) / 7.0;
            let needed = spacing * (1.0 + LIMIT_SLACK);
            let k = 1 + case % 6;
            let step = needed / perimeter;
            let mut s: Vec<f64> = Vec::with_capacity(k);
            let mut at = if case % 3 == 0 {
                1.0 - step * next() * k as f64
            } else {
                next()
            };
            for _ in 0..k {
                at = operators::wrap(at);
                s.push(at);
                // Steps of the limit, an ulp either side, or wider (as added up and
                // wrapped in floating point).
                let nudge = match (next() * 4.0) as u32 {
                    0 => step,
                    1 => step.next_up(),
                    2 => step.next_down(),
                    _ => step * (1.0 + 3.0 * next()),
                };
                at += nudge;
            }
            if case % 5 == 0 {
                s.swap(0, k - 1);
            }
            if case % 7 == 0 && k > 1 {
                s[1] = s[0];
            }
            let contacts: Vec<(usize, f64, f64)> = s.iter().map(|&x| (0, 0.5, x)).collect();
            total_sets += 1;
            if neighbours_clear(&contacts, perimeter, needed) {
                fast += 1;
                let mut pairs_short = 0.0;
                for (i, &(_, _, a)) in contacts.iter().enumerate() {
                    for &(_, _, b) in &contacts[i + 1..] {
                        if arc_between(a, b) * perimeter < needed {
                            pairs_short += 1.0;
                        }
                    }
                }
                assert_eq!(pairs_short, 0.0, "case {case}: {s:?}, spacing {spacing}");
            }
        }
        // The pass settles most sets, and leaves some to the loop.
        assert!(
            fast > total_sets / 4 && fast < total_sets,
            "{fast} of {total_sets}"
        );
        // NaN and coordinates out of [0, 1) are left to the pair loop.
        for bad in [[0.1, f64::NAN], [-0.1, 0.3], [0.2, 1.0]] {
            let contacts: Vec<_> = bad.iter().map(|&x| (0, 0.5, x)).collect();
            assert!(!neighbours_clear(&contacts, perimeter, 1e-3));
        }
    }
}
