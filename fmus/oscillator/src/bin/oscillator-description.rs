//! `oscillator-description [--check] [PATH]`: writes (or checks) `modelDescription/modelDescription.xml`.

fn main() -> std::process::ExitCode {
    fmi_cs::description::cli::model_description_main::<oscillator::Oscillator>()
}
