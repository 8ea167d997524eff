//! Packages the built library, the description and its documentation as `VehicleRide.fmu`.
fn main() -> std::process::ExitCode {
    vehicle_ride::description::cli::package_main::<vehicle_ride::ride_fmu::RideModel>()
}
