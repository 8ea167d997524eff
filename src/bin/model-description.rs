//! `model-description [--check] [PATH]`: writes `modelDescription/modelDescription.xml` from the variable
//! table, or with `--check` exits 1 when the file differs. See `vehicle_ride::description::cli`.

fn main() -> std::process::ExitCode {
    vehicle_ride::description::cli::model_description_main::<vehicle_ride::fmu::RideModel>()
}
