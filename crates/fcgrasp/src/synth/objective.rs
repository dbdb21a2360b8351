//! The objective of one individual: the paper's fitness or minus the signed epsilon, and the penalty per blocked finger.

use super::options::{Approach, Objective, SolveSettings};
use crate::closure::{closure_and_equilibrium, signed_epsilon};
use crate::geometry::Polygon;
use crate::quality::fitness_from_tests;
use nalgebra::Vector3;

impl SolveSettings {
    /// The penalty the GA adds per contact the finger cannot reach: more than the
    /// objective's whole range (`2 U_s + U_d` for the paper's fitness, `2 √2 √(1 +
    /// mu²)` bounds minus the signed epsilon), plus 1, so that a grasp with fewer
    /// blocked fingers always ranks better.
    ///
    /// # Example
    /// ```
    /// assert_eq!(fcgrasp::SolveSettings::default().blocked_finger_penalty(), 3.5);
    /// ```
    pub fn blocked_finger_penalty(&self) -> f64 {
        let range = match self.objective {
            Objective::Paper => 2.0 * self.quality.static_penalty + self.quality.dynamic_penalty,
            Objective::Epsilon => 2.0 * (2.0 * (1.0 + self.mu * self.mu)).sqrt(),
            // Minus the signed epsilon above, down to -1 - 1e-6 epsilon below.
            Objective::Robust => 2.0 * (2.0 * (1.0 + self.mu * self.mu)).sqrt() + 2.0,
        };
        range + 1.0
    }

    /// The penalty the GA adds per unit by which a grasp falls short of its spacing
    /// and edge-margin limits (between 1 and 2 units per contact or pair too close,
    /// see [`Limits::shortfall`](super::limits::Limits::shortfall)): the same as
    /// [`SolveSettings::blocked_finger_penalty`], more than the objective's whole
    /// range, so that every grasp that clears the limits ranks better than every grasp
    /// that does not.
    ///
    /// # Example
    /// ```
    /// let settings = fcgrasp::SolveSettings::default();
    /// assert_eq!(settings.limit_penalty(), settings.blocked_finger_penalty());
    /// ```
    pub fn limit_penalty(&self) -> f64 {
        self.blocked_finger_penalty()
    }
}

/// The penalty per blocked finger on `polygon`: [`SolveSettings::blocked_finger_penalty`]
/// when the approach check is on there, 0 without it.
pub(super) fn approach_penalty(polygon: &Polygon, options: &SolveSettings) -> f64 {
    match options.approach.resolve(polygon) {
        Approach::Normal | Approach::Top => options.blocked_finger_penalty(),
        _ => 0.0,
    }
}

/// The objective's value (without the approach penalty) of a grasp of `fingers`
/// contacts with primitive wrenches `wrenches` and grasping margins summing to
/// `margin`.
#[inline]
pub(super) fn objective_value(
    options: &SolveSettings,
    wrenches: &[Vector3<f64>],
    margin: f64,
    fingers: usize,
) -> f64 {
    match options.objective {
        Objective::Paper => {
            let (force_closure, equilibrium) = closure_and_equilibrium(wrenches);
            let mean_margin = margin / fingers as f64;
            fitness_from_tests(equilibrium, force_closure, mean_margin, &options.quality)
        }
        // Without the contacts (the evaluator passes them): the epsilon objective.
        Objective::Epsilon | Objective::Robust => -signed_epsilon(wrenches),
    }
}
