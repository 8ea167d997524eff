//! VehicleRide: a 5-DOF half-vehicle ride-comfort model exported as an FMI 2.0 Co-Simulation FMU.
//!
//! Three rooms and a bridge: [`fmi2`] is a generic FMI layer that knows no vehicle, [`ride`] is the
//! physics and knows no FMI, [`description`] writes `modelDescription.xml` from a variable table.
//! The first and the last are the `fmi-cs` crate (crates/fmi-cs), re-exported here under their old paths.
#![deny(unsafe_op_in_unsafe_fn)]

pub use fmi_cs::{description, export_fmi2, fmi2};
pub mod fmu;
pub mod ride;

/// The FMI 2.0 and FMI 3.0 C APIs of `VehicleRide`, exported from the cdylib.
pub mod exports {
    fmi_cs::export_fmi2!(crate::fmu::RideModel);
    fmi_cs::export_fmi3!(crate::fmu::RideModel);
}
