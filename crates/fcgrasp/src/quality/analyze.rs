//! The full analysis of one grasp (`analyze`, `Analysis`) and the finger-count check.

use super::friction::{grip_forces, required_friction};
use super::measures::{
    fitness_from_tests, focus, q1_grasping_margin, q2_force_arrangement, QualitySettings,
};
use crate::approach;
use crate::closure::{self, closure_and_equilibrium};
use crate::error::{check_mu, Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{contacts_at_points, Contact};
use crate::grasp::snap::snap_points;
use crate::grasp::wrench::{push_primitive_wrenches, WrenchFrame};
use nalgebra::{Point2, Vector2};

/// Most fingers a grasp may have.
pub const MAX_FINGERS: usize = 16;

crate::record! {
    /// Everything the analysis reports about one grasp (docs/conventions.md §3, §4
    /// and §6). Each field's doc is its one line in the Python docs and the CLI: what
    /// it is, its unit and which way is better.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Analysis {
        /// The contacts, in the caller's order.
        pub contacts: Vec<Contact>,
        /// Friction coefficient the grasp was analysed at.
        pub mu: f64,
        /// Force closure: the grasp resists any small wrench (origin inside the wrench hull); True is good.
        pub force_closure: bool,
        /// Equilibrium: the contact forces can balance (origin in the wrench hull); True is needed for force closure.
        pub equilibrium: bool,
        /// Ferrari–Canny epsilon (L1): the smallest wrench the grasp resists per unit of total normal force, 0 unless force closure; higher is better.
        pub epsilon: f64,
        /// Epsilon, or minus the distance from the origin to the wrench hull when not force closure; higher is better.
        pub signed_epsilon: f64,
        /// Least friction coefficient at which an equilibrium exists (inf if none); lower is better.
        pub required_friction: f64 => null_is_inf,
        /// Equilibrium forces at the required friction (k, 2), normal parts summing to 1 (NaN without an equilibrium).
        pub forces: Option<Vec<Vector2<f64>>> => nan_rows,
        /// Where the lines of action of the equilibrium forces meet (None when they are parallel).
        pub focus: Option<Point2<f64>>,
        /// Distance from the focus to the centroid over rho (NaN without a focus); lower is better.
        pub focus_offset: f64,
        /// Grasping margin of each finger |2t - 1| (k,): 0 at the edge midpoint, 1 at a vertex; lower is better.
        pub margins: Vec<f64>,
        /// Whether the finger can reach each contact along its outward normal (k,); always True on a convex polygon unless a finger of width w sits closer than w / 2 to a corner, never on a hole (from above instead in a solve with approach "top").
        pub approachable: Vec<bool>,
        /// Paper measure 1: every force can stay inside its friction cone (equilibrium at mu); True is fit.
        pub force_arrangement_fit: bool,
        /// Paper measure 2: the mean grasping margin, 0 (midpoints) to 1 (vertices); lower is better.
        pub grasping_margin: f64,
        /// Paper measure 3: origin in the interior of the wrench hull (force closure); True is fit.
        pub real_focus_fit: bool,
        /// The paper's fitness U_s [1 unfit] + U_s [3 unfit] + U_d mean(m_i), 0 at best; lower is better.
        pub paper_fitness: f64,
        /// Q1, the empirical grasping margin: sum of lambda/d_i - 1 over fingers nearer a vertex than lambda; lower is better.
        pub q1: f64,
        /// Q2, the force arrangement of a 3-finger grasp's equilibrium forces, 0 at 120 degrees apart (NaN otherwise); lower is better.
        pub q2: f64,
        /// Q3, the real focus deviation |c - focus| / (eta mu / 2) (NaN without a focus); lower is better.
        pub q3: f64,
        /// Epsilon (L-inf): the largest origin-centred ball when every finger may push with normal force up to 1 at once, 0 unless force closure; higher is better.
        pub epsilon_inf: f64,
        /// Volume of the L1 wrench hull conv(W) (normalised wrench units cubed); higher is better.
        pub volume: f64,
        /// Smallest singular value of the grasp matrix (3 x 2k, unit normal and tangential forces); higher is better.
        pub min_singular: f64,
        /// Isotropy of the grasp matrix, smallest over largest singular value, 0 to 1; higher is better.
        pub isotropy: f64,
        /// Area of the convex hull of the contact points, in the polygon's units squared; higher is better.
        pub contact_polygon_area: f64,
        /// Distance from the contacts' centroid to the polygon's centroid over rho; lower is better.
        pub contact_centroid_offset: f64,
        /// Equilibrium forces at mu that press every finger most (k, 2): the smallest normal force maximised, normal parts summing to 1 (NaN without an equilibrium at mu).
        pub grip_forces: Option<Vec<Vector2<f64>>> => nan_rows,
        /// Smallest finger's normal force in grip_forces, 0 to 1/k (NaN without an equilibrium at mu); higher is better: every finger presses.
        pub min_normal_force: f64,
        /// How far each given contact point was moved onto the boundary (k,), in the polygon's units: 0 on the boundary, at most snap= for measured points.
        pub snap_distances: Vec<f64>,
    }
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

/// Analyses a grasp: force closure, equilibrium, epsilon, required friction and its
/// forces, focus, the paper's three measures and fitness, and Q1–Q3.
///
/// # Errors
/// [`Error::InvalidArgument`] for a bad `mu`, a bad option or a finger count outside
/// 1..=16.
///
/// # Example
/// ```
/// use fcgrasp::{analyze, grasp::contacts_at_points, Polygon, QualitySettings};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// let a = analyze(&square, &cs, 0.3, &QualitySettings::default()).unwrap();
/// assert!(a.force_closure && a.paper_fitness == 0.0);
/// ```
pub fn analyze(
    polygon: &Polygon,
    contacts: &[Contact],
    mu: f64,
    options: &QualitySettings,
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
    let focus_offset = focus.map_or(f64::NAN, |f| (f - frame.centroid()).norm() / frame.rho());
    let margins: Vec<f64> = contacts.iter().map(|c| (2.0 * c.t - 1.0).abs()).collect();
    let approachable = approach::approachable(polygon, contacts, &options.finger);
    let grasping_margin = margins.iter().sum::<f64>() / margins.len() as f64;
    let paper_fitness = fitness_from_tests(equilibrium, force_closure, grasping_margin, options);
    let t: Vec<f64> = contacts.iter().map(|c| c.t).collect();
    let q1 = q1_grasping_margin(&t, options.margin_threshold);
    // Q2 is defined for three fingers (docs/conventions.md §4).
    let q2 = match &forces {
        Some(f) if contacts.len() == 3 => q2_force_arrangement(f),
        _ => f64::NAN,
    };
    let eta = options.finger_extension.unwrap_or(frame.rho());
    let q3 = focus.map_or(f64::NAN, |f| {
        let deviation = (frame.centroid() - f).norm();
        if mu > 0.0 {
            deviation / (eta * mu / 2.0)
        } else if deviation == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    });
    let standard = super::standard::measures(&frame, contacts, &w, force_closure);
    let grip_forces = grip_forces(polygon, contacts, mu);
    let min_normal_force = grip_forces.as_ref().map_or(f64::NAN, |f| {
        f.iter()
            .zip(contacts)
            .map(|(f, c)| f.dot(&c.normal))
            .fold(f64::INFINITY, f64::min)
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
        epsilon_inf: standard.epsilon_inf,
        volume: standard.volume,
        min_singular: standard.min_singular,
        isotropy: standard.isotropy,
        contact_polygon_area: standard.contact_polygon_area,
        contact_centroid_offset: standard.contact_centroid_offset,
        grip_forces,
        min_normal_force,
        snap_distances: vec![0.0; contacts.len()],
    })
}

/// [`analyze`] for user-given points: each point becomes its contact as
/// [`contacts_at_points`] makes it (within `1e-6 rho` of the boundary, off the
/// vertices) or, with `snap`, as [`snap_points`] makes it (within `snap` in the
/// polygon's units, moved off a corner), and `snap_distances` says how far each one
/// moved.
///
/// # Errors
/// As [`analyze`], [`contacts_at_points`] and [`snap_points`].
///
/// # Example
/// ```
/// use fcgrasp::{quality::analyze_points, Polygon, QualitySettings};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let measured = [[0.5, -0.004], [0.5, 1.003]];
/// let a = analyze_points(&square, &measured, 0.3, &QualitySettings::default(), Some(0.01)).unwrap();
/// assert!(a.force_closure);
/// assert!((a.snap_distances[0] - 0.004).abs() < 1e-15 && (a.snap_distances[1] - 0.003).abs() < 1e-15);
/// assert!(analyze_points(&square, &measured, 0.3, &QualitySettings::default(), None).is_err());
/// ```
pub fn analyze_points(
    polygon: &Polygon,
    points: &[[f64; 2]],
    mu: f64,
    options: &QualitySettings,
    snap: Option<f64>,
) -> Result<Analysis> {
    check_finger_count(points.len())?;
    let (contacts, snap_distances): (Vec<Contact>, Vec<f64>) = match snap {
        Some(distance) => snap_points(polygon, points, distance)?
            .into_iter()
            .map(|s| (s.contact, s.distance))
            .unzip(),
        None => {
            let contacts = contacts_at_points(polygon, points)?;
            let distances = contacts
                .iter()
                .zip(points)
                .map(|(c, &[x, y])| (c.point - Point2::new(x, y)).norm())
                .collect();
            (contacts, distances)
        }
    };
    Ok(Analysis {
        snap_distances,
        ..analyze(polygon, &contacts, mu, options)?
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::grasp::contact::contacts_at_points;

    fn analyse(vertices: &[[f64; 2]], points: &[[f64; 2]], mu: f64) -> Analysis {
        let p = Polygon::new(vertices).unwrap();
        let cs = contacts_at_points(&p, points).unwrap();
        analyze(&p, &cs, mu, &QualitySettings::default()).unwrap()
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
        let err = analyze(&p, &cs, 0.3, &QualitySettings::default()).unwrap_err();
        assert!(
            err.to_string().contains("1 to 16 contacts, got 17"),
            "{err}"
        );
    }
}
