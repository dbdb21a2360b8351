//! The quality settings and measures: the focus, the grasping margins Q1, the force arrangement Q2 and the paper's fitness.

use crate::approach::Finger;
use crate::error::{Error, Result};
use nalgebra::{Matrix2, Point2, Vector2};

crate::record! {
    /// Settings of the paper's fitness and of the empirical measures (docs/conventions.md §4).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct QualitySettings {
        /// The paper's static penalty U_s for each failed static test.
        pub static_penalty: f64,
        /// The paper's dynamic penalty U_d on the mean grasping margin.
        pub dynamic_penalty: f64,
        /// Q1's threshold lambda, as a fraction of the edge length.
        pub margin_threshold: f64,
        /// Q3's finger extension eta, in the polygon's units (None: rho).
        pub finger_extension: Option<f64>,
        /// The finger that must reach each contact along its outward normal (the
        /// analysis's `approachable` and the GA's approach check).
        pub finger: Finger => flatten,
    }
}

impl Default for QualitySettings {
    fn default() -> Self {
        QualitySettings {
            static_penalty: 1.0,
            dynamic_penalty: 0.5,
            margin_threshold: 0.1,
            finger_extension: None,
            finger: Finger::default(),
        }
    }
}

impl QualitySettings {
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

/// The paper's fitness from its parts: `U_s [not equilibrium] + U_s [not force
/// closure] + U_d mean margin`.
///
/// # Example
/// ```
/// use fcgrasp::{quality::fitness_from_tests, QualitySettings};
/// let o = QualitySettings::default();
/// assert_eq!(fitness_from_tests(true, false, 0.5, &o), 1.25);
/// ```
pub fn fitness_from_tests(
    equilibrium: bool,
    force_closure: bool,
    mean_margin: f64,
    options: &QualitySettings,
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
