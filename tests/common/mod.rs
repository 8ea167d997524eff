//! Helpers shared by the integration tests (each test crate includes this module: `mod common;`). The files beside
//! it serve one concern each (an FMI 2.0 or 3.0 instance through the C API, random seeds) and are included only by
//! the tests that use all of them, with `#[path = "common/<file>.rs"] mod <file>;`.

use vehicle_ride::fmi2::Model;
use vehicle_ride::fmu::RideModel;

/// The value reference of the variable `name` in the FMU's table.
pub fn vr(name: &str) -> u32 {
    RideModel::variable_named(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}
