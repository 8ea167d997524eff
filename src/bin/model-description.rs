//! Writes (or with `--check` verifies) `modelDescription/modelDescription.xml` from the variable table.
fn main() -> std::process::ExitCode {
    vehicle_ride::description::cli::model_description_main::<vehicle_ride::ride_fmu::RideModel>()
}
