//! Grasp quality: required friction, the equilibrium forces and their focus, the paper's three stability measures and Q1–Q3.

mod analyze;
mod friction;
mod friction_roots;
mod measures;
mod simplex;

pub use analyze::{analyze, analyze_points, check_finger_count, Analysis, MAX_FINGERS};
pub use friction::{grip_forces, required_friction, MAX_REQUIRED_FRICTION};
pub use measures::{
    fitness_from_tests, focus, q1_grasping_margin, q2_force_arrangement, QualitySettings,
};

mod regions;
pub use regions::{
    contact_regions, ContactRegions, RegionMode, REGION_BACKOFF, REGION_VERTEX_MARGIN,
};

mod robust;
pub use robust::{check_uncertainty, robust_quality, RobustQuality, MAX_SAMPLES};

mod standard;
pub use standard::{
    check_wrench, contact_centroid_offset, contact_polygon_area, epsilon_inf, grasp_resistance,
    grasp_singular_values, resistance, wrench_volume, ForceNorm,
};
