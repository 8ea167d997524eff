//! The bridge between the FMI layer and the physics: the FMU's state and setters ([`RideModel`], in
//! `ride_model.rs`) and the one table of its variables ([`variables`]).

mod ride_model;
pub mod variables;

pub use ride_model::*;
