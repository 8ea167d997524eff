//! A generic FMI 2.0 Co-Simulation layer. It knows no vehicle: it drives any [`Model`].
mod model;
pub use model::*;
