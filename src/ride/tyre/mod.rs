//! The enveloping tyre (docs/model/tyre.md): the tandem elliptical cam of Schmeitz (2004) that filters a road
//! profile into the effective height the tyre spring sees. Plain Rust, SI units (m), no FMI types.
//!
//! * [`Cam`]: one super-elliptical cam, its contour `e(ξ)` and the offset at which it touches a line of given
//!   slope;
//! * [`envelope`]: the exact rest height `w(Y)` of a cam on a piecewise-linear profile, as breakpoints;
//! * [`EnvelopeParams`]: the cam and the tandem spacing from the tyre's size, load and stiffness.
mod cam;
pub mod envelope;
mod params;

pub use cam::Cam;
pub use envelope::{cam_envelope, interpolate_near, Vertex, CHORD_TOLERANCE};
pub use params::{
    contact_half_length, unloaded_radius, EnvelopeParams, Enveloping, CAM_EXPONENT, CAM_HEIGHT_RATIO, CAM_LENGTH_RATIO,
    CAM_SPACING_RATIO, CONTACT_LENGTH_LINEAR, CONTACT_LENGTH_ROOT,
};
