//! `fmu-package --lib PATH --out PATH [--description PATH]`: writes `VehicleRide.fmu` (reproducible zip),
//! refusing when the committed description is stale. See `vehicle_ride::description::cli`.

fn main() -> std::process::ExitCode {
    vehicle_ride::description::cli::package_main::<vehicle_ride::fmu::RideModel>()
}
