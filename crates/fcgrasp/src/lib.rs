//! fcgrasp: force-closure point grasps on 2D polygons.
//!
//! The core of the fcgrasp Python package, usable from Rust on its own:
//!
//! * [`geometry`]: validated simple polygons ([`Polygon`]), their centroid, `rho`,
//!   perimeter coordinates and boundary projection;
//! * [`grasp`]: contacts ([`Contact`]) with their inward normal and tangent, and the
//!   primitive wrenches of their Coulomb friction cones;
//! * [`closure`]: equilibrium, force closure and the Ferrari–Canny epsilon;
//! * [`quality`]: required friction, equilibrium forces, focus, the paper's three
//!   stability measures and the empirical measures Q1–Q3;
//! * [`synth`]: grasp synthesis with the paper's genetic algorithm;
//! * [`batch`]: one measure on many grasps of a polygon, in parallel;
//! * [`nguyen`]: Nguyen's frictionless 4-finger construction;
//! * [`equilibrium`]: the equilibrium analysis of three applied forces (Mishra);
//! * [`approach`]: whether a finger can reach a contact along its outward normal;
//! * [`antipodal`]: every antipodal (parallel-jaw) grasp region of a polygon, exactly;
//! * `imaging` (cargo feature `image`): polygons from images;
//! * [`record`](mod@record): the field tables of the result and settings types, declared once
//!   with [`record!`] and read by the bindings.
//!
//! # Example
//! ```
//! use fcgrasp::{analyze, grasp::contacts_at_points, Polygon, QualitySettings};
//! let h = 3f64.sqrt() / 2.0;
//! let triangle = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap();
//! let mids = [[0.5, 0.0], [0.75, h / 2.0], [0.25, h / 2.0]];
//! let contacts = contacts_at_points(&triangle, &mids).unwrap();
//! let grasp = analyze(&triangle, &contacts, 0.3, &QualitySettings::default()).unwrap();
//! assert!(grasp.force_closure);
//! assert!(grasp.epsilon > 0.0);
//! ```
#![warn(missing_docs)]
// `!(x > y)` is deliberate throughout: it is true for NaN, which must be rejected.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod antipodal;
pub mod approach;
pub mod batch;
pub mod closure;
pub mod equilibrium;
pub mod error;
pub mod geometry;
pub mod grasp;
#[cfg(feature = "image")]
pub mod imaging;
pub mod nguyen;
pub mod quality;
pub mod record;
pub mod synth;
#[cfg(test)]
pub(crate) mod test_support;

pub use error::{Error, Result};
pub use geometry::{Polygon, PolygonFrame};
pub use grasp::{primitive_wrenches, Contact, WrenchFrame};
pub use quality::{analyze, Analysis, QualitySettings};
pub use synth::{solve, solve_many, Approach, Control, Objective, Solution, SolveSettings};
