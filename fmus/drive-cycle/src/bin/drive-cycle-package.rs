//! `drive-cycle-package --lib PATH --resources resources --out PATH`: writes `DriveCycle.fmu`.

fn main() -> std::process::ExitCode {
    fmi_cs::description::cli::package_main::<drive_cycle::DriveCycle>()
}
