//! fcgrasp: force-closure point grasps on 2D polygons.
//!
//! The core of the fcgrasp Python package, usable from Rust on its own:
//!
//! * [`Polygon`]: validated simple polygons, their centroid, `rho`, perimeter
//!   coordinates and boundary projection;
//! * [`Contact`]: contacts with their inward normal and tangent;
//! * [`wrench`]: primitive wrenches of Coulomb friction cones;
//! * [`closure`]: equilibrium, force closure and the Ferrari–Canny epsilon;
//! * [`quality`]: required friction, equilibrium forces, focus, the paper's three
//!   stability measures and the empirical measures Q1–Q3;
//! * `outline` (cargo feature `image`): polygons from images.
//! * [`nguyen`]: Nguyen's frictionless 4-finger construction;
//! * [`three_force`]: the equilibrium analysis of three applied forces (Mishra);
//! * [`approach`]: whether a finger can reach a contact along its outward normal.
//!
//! # Example
//! ```
//! use fcgrasp::{analyze, contact::contacts_at_points, Polygon, QualityOptions};
//! let h = 3f64.sqrt() / 2.0;
//! let triangle = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap();
//! let mids = [[0.5, 0.0], [0.75, h / 2.0], [0.25, h / 2.0]];
//! let contacts = contacts_at_points(&triangle, &mids).unwrap();
//! let grasp = analyze(&triangle, &contacts, 0.3, &QualityOptions::default()).unwrap();
//! assert!(grasp.force_closure);
//! assert!(grasp.epsilon > 0.0);
//! ```
#![warn(missing_docs)]
// `!(x > y)` is deliberate throughout: it is true for NaN, which must be rejected.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod approach;
pub mod batch;
pub mod closure;
pub mod contact;
pub mod error;
pub mod ga;
pub mod nguyen;
#[cfg(feature = "image")]
pub mod outline;
mod partner;
pub mod polygon;
pub mod quality;
pub mod solve;
pub mod three_force;
pub mod wrench;

pub use contact::Contact;
pub use error::{Error, Result};
pub use polygon::Polygon;
pub use quality::{analyze, Analysis, QualityOptions};
pub use solve::{solve, solve_many, Approach, Objective, Solution, SolveOptions};
pub use wrench::{primitive_wrenches, WrenchFrame};
