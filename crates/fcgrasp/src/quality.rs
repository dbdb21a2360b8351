//! Required friction, equilibrium forces, the focus, the paper's stability measures and Q1–Q3.

use crate::approach::{self, Finger};
use crate::closure::{self, closure_and_equilibrium, is_equilibrium};
use crate::contact::Contact;
use crate::error::{check_mu, Error, Result};
use crate::polygon::Polygon;
use crate::wrench::{normal_and_tangent_wrenches, push_primitive_wrenches, WrenchFrame};
use nalgebra::{Matrix2, Point2, Vector2, Vector3};

/// Most fingers a grasp may have.
pub const MAX_FINGERS: usize = 16;
/// A grasp that needs more friction than this is reported as needing infinite friction.
pub const MAX_REQUIRED_FRICTION: f64 = 1e6;

/// Settings of the paper's fitness and of the empirical measures (SPEC §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QualityOptions {
    /// Static penalty `U_s` for each failed static test (default 1.0).
    pub static_penalty: f64,
    /// Dynamic penalty `U_d` on the mean grasping margin (default 0.5).
    pub dynamic_penalty: f64,
    /// Q1's threshold `lambda` as a fraction of the edge length (default 0.1).
    pub margin_threshold: f64,
    /// Q3's finger extension `eta`; `None` means `rho`.
    pub finger_extension: Option<f64>,
    /// The finger that must reach each contact along its outward normal (for
    /// [`Analysis::approachable`] and the GA's approach check).
    pub finger: Finger,
}

impl Default for QualityOptions {
    fn default() -> Self {
        QualityOptions {
            static_penalty: 1.0,
            dynamic_penalty: 0.5,
            margin_threshold: 0.1,
            finger_extension: None,
            finger: Finger::default(),
        }
    }
}

impl QualityOptions {
    /// Checks every setting.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the setting that is negative or not finite.
    pub fn validate(&self) -> Result<()> {
        let finite_nonneg = |name: &'static str, value: f64| {
            if value.is_finite() && value >= 0.0 {
                Ok(())
            } else {
                Err(Error::argument(
                    name,
                    format!("must be a finite number >= 0, got {value}"),
                ))
            }
        };
        finite_nonneg("static_penalty", self.static_penalty)?;
        finite_nonneg("dynamic_penalty", self.dynamic_penalty)?;
        finite_nonneg("margin_threshold", self.margin_threshold)?;
        if let Some(eta) = self.finger_extension {
            if !(eta.is_finite() && eta > 0.0) {
                return Err(Error::argument(
                    "finger_extension",
                    format!("must be a finite number > 0, got {eta}"),
                ));
            }
        }
        self.finger.validate()
    }
}

/// Everything the analysis reports about one grasp (SPEC §3, §4 and §6).
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The contacts, in the caller's order.
    pub contacts: Vec<Contact>,
    /// Friction coefficient the grasp was analysed at.
    pub mu: f64,
    /// Origin in the interior of the wrench hull.
    pub force_closure: bool,
    /// Origin in the wrench hull.
    pub equilibrium: bool,
    /// Ferrari–Canny epsilon (0 unless force closure).
    pub epsilon: f64,
    /// Epsilon, or minus the distance from the origin to the wrench hull.
    pub signed_epsilon: f64,
    /// Least friction coefficient admitting an equilibrium (`inf` if none).
    pub required_friction: f64,
    /// Equilibrium forces at the required friction (normal parts summing to 1).
    pub forces: Option<Vec<Vector2<f64>>>,
    /// Where the lines of action of the equilibrium forces meet.
    pub focus: Option<Point2<f64>>,
    /// `|focus - c| / rho`, NaN without a focus.
    pub focus_offset: f64,
    /// Per finger grasping margin `|2 t - 1|`.
    pub margins: Vec<f64>,
    /// Per finger: whether the finger of [`QualityOptions::finger`] can reach the
    /// contact along its outward normal (always true on a convex polygon).
    pub approachable: Vec<bool>,
    /// Paper measure 1: every force can stay inside its friction cone (equilibrium at `mu`).
    pub force_arrangement_fit: bool,
    /// Paper measure 2: mean grasping margin.
    pub grasping_margin: f64,
    /// Paper measure 3: origin in the interior of the wrench hull (force closure).
    pub real_focus_fit: bool,
    /// The paper's fitness `U_s [1 unfit] + U_s [3 unfit] + U_d mean(m_i)`.
    pub paper_fitness: f64,
    /// Q1, the empirical grasping margin `sum q_i`.
    pub q1: f64,
    /// Q2, the force arrangement of a 3-finger grasp's equilibrium forces (NaN for
    /// other finger counts or when fewer than 3 forces are non-zero).
    pub q2: f64,
    /// Q3, the real focus deviation `|c - focus| / (eta mu / 2)` (NaN without a focus).
    pub q3: f64,
}

/// Checks the number of contacts.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `contacts` unless there are 1 to 16.
pub fn check_finger_count(k: usize) -> Result<()> {
    if (1..=MAX_FINGERS).contains(&k) {
        Ok(())
    } else {
        Err(Error::argument(
            "contacts",
            format!("a grasp needs 1 to {MAX_FINGERS} contacts, got {k}"),
        ))
    }
}

/// Primitive wrenches of the contacts' cones at friction `mu`, scaled by `1 / max(1, mu)`
/// (a positive scaling, which keeps membership of the origin and bounds the numbers).
fn cone_wrenches(pairs: &[(Vector3<f64>, Vector3<f64>)], mu: f64, out: &mut Vec<Vector3<f64>>) {
    out.clear();
    let scale = 1.0 / mu.max(1.0);
    for (n, t) in pairs {
        if mu > 0.0 {
            out.push((n + t * mu) * scale);
            out.push((n - t * mu) * scale);
        } else {
            out.push(*n);
        }
    }
}

/// The least friction coefficient at which the contacts admit an equilibrium, and the
/// equilibrium forces there (normal components summing to 1).
///
/// For two contacts, from the two-finger cone rule (SPEC §3: both forces lie on the
/// line through the contacts, so each contact needs the friction `tan` of the angle
/// between its normal and that line), which is exact at any friction. Otherwise
/// found by bisection on `mu` (equilibrium is monotone in `mu`) to a relative
/// precision of about 1e-13 of the equilibrium test; above about 1e3 the cone
/// wrenches become nearly coplanar and the bisection resolves the answer less finely
/// (about 1e-6 relative at 4e3, a few per cent at 1e5), never below the true value by
/// more than the equilibrium tolerance. `inf` and `None` beyond
/// [`MAX_REQUIRED_FRICTION`].
///
/// # Example
/// ```
/// use fcgrasp::{contact::contacts_at_points, quality::required_friction, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // Bottom at x = 0.25, top at x = 0.75: the line between them leans by atan(0.5).
/// let cs = contacts_at_points(&square, &[[0.25, 0.0], [0.75, 1.0]]).unwrap();
/// let (mu_star, forces) = required_friction(&square, &cs);
/// assert!((mu_star - 0.5).abs() < 1e-9);
/// assert!(forces.is_some());
/// ```
pub fn required_friction(
    polygon: &Polygon,
    contacts: &[Contact],
) -> (f64, Option<Vec<Vector2<f64>>>) {
    let frame = WrenchFrame::of(polygon);
    let pairs = normal_and_tangent_wrenches(&frame, contacts);
    let mut buf = Vec::with_capacity(2 * contacts.len());
    let mut holds = |mu: f64| {
        cone_wrenches(&pairs, mu, &mut buf);
        is_equilibrium(&buf)
    };
    if contacts.len() < 2 {
        return (f64::INFINITY, None);
    }
    let two_finger = if contacts.len() == 2 {
        two_finger_friction(&contacts[0], &contacts[1], polygon.rho())
    } else {
        None
    };
    let mu_star = if holds(0.0) {
        0.0
    } else if let Some(rule) = two_finger.filter(|&mu| mu > 0.0) {
        if !(rule <= MAX_REQUIRED_FRICTION) {
            return (f64::INFINITY, None);
        }
        // The rule is exact; the equilibrium test must agree at it (its tolerance
        // admits the rounding of the rule, or a hair above it).
        match [0.0, 1e-15, 1e-13, 1e-11]
            .iter()
            .map(|nudge| (rule * (1.0 + nudge)).min(MAX_REQUIRED_FRICTION))
            .find(|&mu| holds(mu))
        {
            Some(mu) => mu,
            None => bisect_required_friction(&mut holds),
        }
    } else {
        bisect_required_friction(&mut holds)
    };
    if !mu_star.is_finite() {
        return (f64::INFINITY, None);
    }
    (mu_star, Some(equilibrium_forces(&pairs, contacts, mu_star)))
}

/// The two-finger cone rule: the least friction at which contacts `a` and `b` hold
/// each other in equilibrium. The two forces are opposite and on the line through
/// the contacts (direction `d`); both have a positive normal component, squeezing or
/// spreading, exactly when `d . n_a` and `d . n_b` have opposite signs, and then each
/// contact needs `|d x n| / |d . n|`, the `tan` of the angle between its normal and
/// the line; otherwise no friction suffices (infinite). `None` for contacts less
/// than `1e-9 rho` apart, whose line is not determined.
fn two_finger_friction(a: &Contact, b: &Contact, rho: f64) -> Option<f64> {
    let d = b.point - a.point;
    if !(d.norm() > 1e-9 * rho) {
        return None;
    }
    let (along_a, along_b) = (d.dot(&a.normal), d.dot(&b.normal));
    if !(along_a * along_b < 0.0) {
        return Some(f64::INFINITY);
    }
    let need = |normal: Vector2<f64>, along: f64| d.perp(&normal).abs() / along.abs();
    Some(need(a.normal, along_a).max(need(b.normal, along_b)))
}

/// [`required_friction`]'s bisection: the least `mu` at which `holds`, to about 1e-13
/// relative, or infinity beyond [`MAX_REQUIRED_FRICTION`] (`holds(0)` is false).
fn bisect_required_friction(holds: &mut impl FnMut(f64) -> bool) -> f64 {
    let mut hi = 1.0;
    while !holds(hi) {
        if hi >= MAX_REQUIRED_FRICTION {
            return f64::INFINITY;
        }
        hi = (hi * 2.0).min(MAX_REQUIRED_FRICTION);
    }
    let mut lo = if hi > 1.0 { hi / 2.0 } else { 0.0 };
    for _ in 0..200 {
        if hi - lo <= 1e-13 * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if holds(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Forces of the convex combination of primitive wrenches nearest the origin at `mu`.
fn equilibrium_forces(
    pairs: &[(Vector3<f64>, Vector3<f64>)],
    contacts: &[Contact],
    mu: f64,
) -> Vec<Vector2<f64>> {
    let mut w = Vec::with_capacity(2 * pairs.len());
    for (n, t) in pairs {
        if mu > 0.0 {
            w.push(n + t * mu);
            w.push(n - t * mu);
        } else {
            w.push(*n);
        }
    }
    let weights = closure::min_norm_point(&w).weights;
    contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            if mu > 0.0 {
                let (a, b) = (weights[2 * i], weights[2 * i + 1]);
                c.normal * (a + b) + c.tangent * (mu * (a - b))
            } else {
                c.normal * weights[i]
            }
        })
        .collect()
}

/// The point nearest (in weighted least squares, weights = force magnitudes) to the
/// lines of action of the non-zero forces; for 3 forces in equilibrium, their common
/// point. `None` with fewer than 2 non-zero forces or (nearly) parallel lines.
///
/// # Example
/// ```
/// use fcgrasp::quality::focus;
/// use nalgebra::{Point2, Vector2};
/// let points = [Point2::new(0.0, -1.0), Point2::new(-1.0, 0.0)];
/// let forces = [Vector2::new(0.0, 1.0), Vector2::new(1.0, 0.0)];
/// let f = focus(&points, &forces).unwrap();
/// assert!(f.coords.norm() < 1e-15);
/// ```
pub fn focus(points: &[Point2<f64>], forces: &[Vector2<f64>]) -> Option<Point2<f64>> {
    let largest = forces.iter().map(|f| f.norm()).fold(0.0, f64::max);
    if !(largest > 0.0) || points.is_empty() {
        return None;
    }
    let origin = points[0];
    let mut a = Matrix2::zeros();
    let mut b = Vector2::zeros();
    let mut used = 0;
    for (p, f) in points.iter().zip(forces) {
        let magnitude = f.norm();
        if magnitude <= 1e-9 * largest {
            continue;
        }
        used += 1;
        let u = f / magnitude;
        let projector = (Matrix2::identity() - u * u.transpose()) * magnitude;
        a += projector;
        b += projector * (p - origin);
    }
    let trace = a.trace();
    if used < 2 || !(a.determinant() > 1e-12 * trace * trace) {
        return None;
    }
    a.lu().solve(&b).map(|x| origin + x)
}

/// Q1 = `sum_i q_i`, `q_i = lambda / d_i - 1` when `d_i < lambda` (else 0), with `d_i`
/// the distance to the nearer end of the edge and `lambda = threshold * l_i`.
///
/// # Example
/// ```
/// assert_eq!(fcgrasp::quality::q1_grasping_margin(&[0.5, 0.05], 0.1), 1.0);
/// ```
pub fn q1_grasping_margin(t: &[f64], threshold: f64) -> f64 {
    t.iter()
        .map(|&t| {
            let d = t.min(1.0 - t);
            if d < threshold {
                threshold / d - 1.0
            } else {
                0.0
            }
        })
        .sum()
}

/// Q2 for three forces: `(pi^3 / 27) / prod_j (pi - phi_j) - 1`, `phi_j` the angles
/// between consecutive force directions; 0 for the ideal 120 degree spacing. NaN unless
/// exactly 3 non-zero forces are given.
///
/// # Example
/// ```
/// use nalgebra::Vector2;
/// let spaced: Vec<_> = (0..3).map(|i| {
///     let a = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
///     Vector2::new(a.cos(), a.sin())
/// }).collect();
/// assert!(fcgrasp::quality::q2_force_arrangement(&spaced).abs() < 1e-12);
/// ```
pub fn q2_force_arrangement(forces: &[Vector2<f64>]) -> f64 {
    use std::f64::consts::PI;
    let largest = forces.iter().map(|f| f.norm()).fold(0.0, f64::max);
    let mut angles: Vec<f64> = forces
        .iter()
        .filter(|f| f.norm() > 1e-9 * largest)
        .map(|f| f.y.atan2(f.x))
        .collect();
    if angles.len() != 3 {
        return f64::NAN;
    }
    angles.sort_by(f64::total_cmp);
    let gaps = [
        angles[1] - angles[0],
        angles[2] - angles[1],
        2.0 * PI - (angles[2] - angles[0]),
    ];
    let product: f64 = gaps.iter().map(|phi| PI - phi).product();
    if product > 0.0 {
        PI.powi(3) / 27.0 / product - 1.0
    } else {
        f64::INFINITY
    }
}

/// Analyses a grasp: force closure, equilibrium, epsilon, required friction and its
/// forces, focus, the paper's three measures and fitness, and Q1–Q3.
///
/// # Errors
/// [`Error::InvalidArgument`] for a bad `mu`, a bad option or a finger count outside
/// 1..=16.
///
/// # Example
/// ```
/// use fcgrasp::{analyze, contact::contacts_at_points, Polygon, QualityOptions};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// let a = analyze(&square, &cs, 0.3, &QualityOptions::default()).unwrap();
/// assert!(a.force_closure && a.paper_fitness == 0.0);
/// ```
pub fn analyze(
    polygon: &Polygon,
    contacts: &[Contact],
    mu: f64,
    options: &QualityOptions,
) -> Result<Analysis> {
    check_mu(mu)?;
    options.validate()?;
    check_finger_count(contacts.len())?;
    let frame = WrenchFrame::of(polygon);
    let mut w = Vec::with_capacity(2 * contacts.len());
    push_primitive_wrenches(&frame, contacts, mu, &mut w);
    let (force_closure, equilibrium) = closure_and_equilibrium(&w);
    let epsilon = if force_closure {
        closure::epsilon(&w)
    } else {
        0.0
    };
    let signed_epsilon = if force_closure {
        epsilon
    } else {
        closure::signed_epsilon(&w)
    };
    let (required_friction, forces) = required_friction(polygon, contacts);
    let points: Vec<Point2<f64>> = contacts.iter().map(|c| c.point).collect();
    let focus = forces.as_ref().and_then(|f| focus(&points, f));
    let focus_offset = focus.map_or(f64::NAN, |f| (f - frame.centroid).norm() / frame.rho);
    let margins: Vec<f64> = contacts.iter().map(|c| (2.0 * c.t - 1.0).abs()).collect();
    let approachable = approach::approachable(polygon, contacts, &options.finger);
    let grasping_margin = margins.iter().sum::<f64>() / margins.len() as f64;
    let paper_fitness = fitness_from_tests(equilibrium, force_closure, grasping_margin, options);
    let t: Vec<f64> = contacts.iter().map(|c| c.t).collect();
    let q1 = q1_grasping_margin(&t, options.margin_threshold);
    // Q2 is defined for three fingers (SPEC section 4).
    let q2 = match &forces {
        Some(f) if contacts.len() == 3 => q2_force_arrangement(f),
        _ => f64::NAN,
    };
    let eta = options.finger_extension.unwrap_or(frame.rho);
    let q3 = focus.map_or(f64::NAN, |f| {
        let deviation = (frame.centroid - f).norm();
        if mu > 0.0 {
            deviation / (eta * mu / 2.0)
        } else if deviation == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    });
    Ok(Analysis {
        contacts: contacts.to_vec(),
        mu,
        force_closure,
        equilibrium,
        epsilon,
        signed_epsilon,
        required_friction,
        forces,
        focus,
        focus_offset,
        margins,
        approachable,
        force_arrangement_fit: equilibrium,
        grasping_margin,
        real_focus_fit: force_closure,
        paper_fitness,
        q1,
        q2,
        q3,
    })
}

/// The paper's fitness from its parts: `U_s [not equilibrium] + U_s [not force
/// closure] + U_d mean margin`.
///
/// # Example
/// ```
/// use fcgrasp::{quality::fitness_from_tests, QualityOptions};
/// let o = QualityOptions::default();
/// assert_eq!(fitness_from_tests(true, false, 0.5, &o), 1.25);
/// ```
pub fn fitness_from_tests(
    equilibrium: bool,
    force_closure: bool,
    mean_margin: f64,
    options: &QualityOptions,
) -> f64 {
    let mut f = options.dynamic_penalty * mean_margin;
    if !equilibrium {
        f += options.static_penalty;
    }
    if !force_closure {
        f += options.static_penalty;
    }
    f
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::contact::contacts_at_points;

    fn analyse(vertices: &[[f64; 2]], points: &[[f64; 2]], mu: f64) -> Analysis {
        let p = Polygon::new(vertices).unwrap();
        let cs = contacts_at_points(&p, points).unwrap();
        analyze(&p, &cs, mu, &QualityOptions::default()).unwrap()
    }

    fn equilateral() -> Vec<[f64; 2]> {
        vec![[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]]
    }

    fn midpoints(v: &[[f64; 2]]) -> Vec<[f64; 2]> {
        (0..v.len())
            .map(|i| {
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]
            })
            .collect()
    }

    #[test]
    fn equilateral_midpoints_need_friction() {
        let v = equilateral();
        let m = midpoints(&v);
        for mu in [1e-3, 0.1, 0.3, 1.0] {
            assert!(analyse(&v, &m, mu).force_closure, "mu = {mu}");
        }
        let frictionless = analyse(&v, &m, 0.0);
        assert!(!frictionless.force_closure);
        assert!(frictionless.equilibrium);
        assert_eq!(frictionless.required_friction, 0.0);
        // The three normals meet at the centroid; forces are equal by symmetry.
        let f = frictionless.forces.unwrap();
        for fi in &f {
            assert!((fi.norm() - 1.0 / 3.0).abs() < 1e-9);
        }
        assert!(frictionless.focus_offset < 1e-9);
        assert!(analyse(&v, &m, 0.3).q2.abs() < 1e-9);
    }

    #[test]
    fn two_fingers_follow_the_cone_rule() {
        // Square side 1; bottom contact at x = a, top at x = b; the segment leans by
        // |b - a| against both vertical normals, so force closure iff |b - a| < mu.
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let mu = 0.3;
        for (a, b) in [(0.5, 0.5), (0.3, 0.5), (0.2, 0.49), (0.2, 0.51), (0.1, 0.9)] {
            let r = analyse(&sq, &[[a, 0.0], [b, 1.0]], mu);
            let inside = (b - a).abs() < mu;
            assert_eq!(r.force_closure, inside, "a = {a}, b = {b}");
            assert!((r.required_friction - (b - a).abs()).abs() < 1e-9);
        }
    }

    #[test]
    fn frictionless_needs_four_fingers() {
        let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        // Three frictionless fingers are never force closure.
        assert!(!analyse(&sq, &[[0.5, 0.0], [2.0, 1.3], [1.0, 2.0]], 0.0).force_closure);
        // Four: offsets that make the normals resist both torque senses.
        // Torques about (1, 1): bottom and top -0.5, right and left +0.5, and the four
        // wrenches (0, 1, -a), (0, -1, -a), (-1, 0, a), (1, 0, a) surround the origin.
        let four = [[0.5, 0.0], [1.5, 2.0], [2.0, 1.5], [0.0, 0.5]];
        assert!(analyse(&sq, &four, 0.0).force_closure);
        // Right at y = 0.5 and left at y = 1.5: every torque is -0.5, no balance.
        let four = [[0.5, 0.0], [1.5, 2.0], [2.0, 0.5], [0.0, 1.5]];
        let r = analyse(&sq, &four, 0.0);
        assert!(!r.force_closure && !r.equilibrium);
        // Midpoints are frictionless equilibrium but cannot resist torque.
        let mids = [[1.0, 0.0], [2.0, 1.0], [1.0, 2.0], [0.0, 1.0]];
        let r = analyse(&sq, &mids, 0.0);
        assert!(!r.force_closure && r.equilibrium);
    }

    #[test]
    fn opposite_midpoints_epsilon_by_hand() {
        // Fingers at the midpoints of the bottom and top edges of a w x h rectangle.
        // Primitive wrenches: A+- = (+-mu, 1, +-k) and B+- = (-+mu, -1, +-k), with
        // k = mu (h / 2) / rho. The maps (x, y, z) -> (-x, y, -z) and (x, -y, -z)
        // permute these four points transitively, so every face of their tetrahedron
        // is equally far from the origin. The face {A-, B+, B-} has normal
        // (B+ - A-) x (B- - A-) ~ (k, mu k, mu) and offset -mu k, so
        // epsilon = mu k / sqrt(k^2 (1 + mu^2) + mu^2)  (mu / sqrt(3 + mu^2) for a square).
        for (w, h) in [(1.0, 1.0), (4.0, 1.0), (1.0, 3.0)] {
            for mu in [0.1, 0.3, 1.0] {
                let rect = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]];
                let r = analyse(&rect, &[[w / 2.0, 0.0], [w / 2.0, h]], mu);
                let rho = (w * w + h * h).sqrt() / 2.0;
                let k = mu * (h / 2.0) / rho;
                let expected = mu * k / (k * k * (1.0 + mu * mu) + mu * mu).sqrt();
                assert!(r.force_closure);
                assert!(
                    (r.epsilon - expected).abs() < 1e-12 * expected,
                    "{w} x {h}, mu = {mu}: {} vs {expected}",
                    r.epsilon
                );
            }
        }
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let r = analyse(&square, &[[0.5, 0.0], [0.5, 1.0]], 1.0);
        assert!((r.epsilon - 0.5).abs() < 1e-12);
        assert_eq!(analyse(&square, &midpoints(&square), 0.0).epsilon, 0.0);
    }

    #[test]
    fn one_finger_never_balances() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let r = analyse(&square, &[[0.5, 0.0]], 0.3);
        assert!(!r.equilibrium && !r.force_closure);
        assert_eq!(r.required_friction, f64::INFINITY);
        assert!(r.forces.is_none() && r.focus.is_none() && r.focus_offset.is_nan());
        assert_eq!(r.paper_fitness, 2.0);
    }

    #[test]
    fn too_many_fingers_is_an_argument_error() {
        let p = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let cs: Vec<_> = (0..17)
            .map(|i| Contact::on_edge(&p, 0, (i as f64 + 0.5) / 17.0).unwrap())
            .collect();
        let err = analyze(&p, &cs, 0.3, &QualityOptions::default()).unwrap_err();
        assert!(
            err.to_string().contains("1 to 16 contacts, got 17"),
            "{err}"
        );
    }

    #[test]
    fn required_friction_just_below_the_cap_is_finite_issue_c() {
        // A 1e6 x 1 sliver; contacts at x = 1e5 (bottom) and 6.3e5 (top): the segment
        // leans by 5.3e5, the friction it needs.
        let p = Polygon::new(&[[0.0, 0.0], [1e6, 0.0], [1e6, 1.0], [0.0, 1.0]]).unwrap();
        let cs = contacts_at_points(&p, &[[1e5, 0.0], [6.3e5, 1.0]]).unwrap();
        // At such friction the cone wrenches are nearly coplanar and the equilibrium
        // test is only resolved to a few per cent of mu, but it can never pass below
        // the true value by more than its tolerance, and it must not give up at 2^19.
        let (mu, _) = required_friction(&p, &cs);
        assert!((5.3e5 * (1.0 - 1e-6)..1e6).contains(&mu), "{mu}");
    }

    #[test]
    fn two_fingers_at_high_friction_are_exact_wherever_the_polygon_is() {
        // A 1 x 1e-4 strip, contacts at x = 0.1 (bottom) and 0.9 (top): the segment
        // leans by 0.8 over 1e-4, so mu* = 8000 by hand. The bisection resolved such
        // grazing lines only to ~1e-6, and differently after a translation (found by
        // the Hypothesis invariance test); the two-finger rule is exact.
        let h = 1e-4;
        for (dx, dy) in [(0.0, 0.0), (0.0, 1.0), (3.0, -2.0), (-1e3, 7.0)] {
            let v = [[0.0, 0.0], [1.0, 0.0], [1.0, h], [0.0, h]].map(|[x, y]| [x + dx, y + dy]);
            let p = Polygon::new(&v).unwrap();
            let cs = contacts_at_points(&p, &[[0.1 + dx, dy], [0.9 + dx, h + dy]]).unwrap();
            let (mu, forces) = required_friction(&p, &cs);
            assert!(
                (mu / (0.8 / h) - 1.0).abs() < 1e-9,
                "shift ({dx}, {dy}): {mu}"
            );
            // And the equilibrium holds there: opposite forces along the segment.
            let f = forces.unwrap();
            assert!((f[0] + f[1]).norm() < 1e-9 * f[0].norm(), "{f:?}");
            let w = crate::primitive_wrenches(&p, &cs, mu);
            assert!(crate::closure::is_equilibrium(&w));
        }
    }

    #[test]
    fn two_fingers_whose_line_leaves_a_contact_never_balance() {
        // Both contacts on the bottom edge of a square: the line between them is
        // tangent to both, so no friction below 90 degrees holds them.
        let sq = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
        let cs = contacts_at_points(&sq, &[[0.2, 0.0], [0.7, 0.0]]).unwrap();
        assert_eq!(required_friction(&sq, &cs), (f64::INFINITY, None));
    }
}
