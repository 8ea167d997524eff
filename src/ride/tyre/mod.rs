//! The enveloping tyre (docs/model/tyre.md): the tandem elliptical cam of Schmeitz (2004) that filters a road
//! profile into the effective height the tyre spring sees. Plain Rust, SI units (m), no FMI types.
//!
//! * [`Cam`]: one super-elliptical cam, its contour `e(ξ)` and the offset at which it touches a line of given
//!   slope;
//! * [`envelope`]: the exact rest height `w(Y)` of a cam on a piecewise-linear profile, as breakpoints;
//! * [`smooth`]: w on a smooth profile by the tangent map, with the cam's tangent points from a [`TangentTable`];
//! * [`EnvelopeParams`]: the cam and the tandem spacing from the tyre's size, load and stiffness.
mod cam;
pub mod envelope;
mod params;
mod piece;
pub mod smooth;
mod tangent_table;

pub use cam::Cam;
pub use envelope::{cam_envelope, interpolate_near, Vertex, CHORD_TOLERANCE};
pub use params::{
    contact_half_length, unloaded_radius, EnvelopeParams, Enveloping, CAM_EXPONENT, CAM_HEIGHT_RATIO, CAM_LENGTH_RATIO,
    CAM_SPACING_RATIO, CONTACT_LENGTH_LINEAR, CONTACT_LENGTH_ROOT,
};
pub use piece::LinearPiece;
pub use smooth::{contact_spacing, grid_spacing, tangent_map, CONTACT_TOLERANCE, GRID_TOLERANCE};
pub(crate) use tangent_table::release_shared_tables;
pub use tangent_table::{TangentTable, SLOPE_RANGE, TABLE_TOLERANCE};
