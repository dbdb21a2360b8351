//! Grasps: contacts on a polygon's boundary and the wrenches of their friction cones.

pub mod contact;
pub mod snap;
pub mod wrench;

pub use contact::{contacts_at_points, contacts_at_points_into, Contact};
pub use snap::{snap_points, Snapped, CORNER_OFFSET, DEFAULT_SNAP_FRACTION};
pub use wrench::{cone_edges, primitive_wrenches, push_primitive_wrenches, WrenchFrame};
