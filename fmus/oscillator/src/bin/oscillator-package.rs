//! `oscillator-package --lib PATH --out PATH [--description PATH]`: writes `Oscillator.fmu`.

fn main() -> std::process::ExitCode {
    fmi_cs::description::cli::package_main::<oscillator::Oscillator>()
}
