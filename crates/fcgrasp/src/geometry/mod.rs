//! Planar geometry: validated simple polygons (with holes), projection onto their boundary and helpers on point lists.

mod beside;
pub mod points;
mod polygon;
mod project;
mod rings;
mod sweep;
mod validate;

pub(crate) use polygon::parameter_on_arc;
pub use polygon::{Polygon, PolygonFrame};
pub use project::{BoundaryProjection, DIRECT_PROJECTION_LIMIT};
pub use validate::{MAX_COORDINATE, MIN_SIZE};
