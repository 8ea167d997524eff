//! `road-profile-package --lib PATH --resources resources --out PATH`: writes `RoadProfile.fmu`.

fn main() -> std::process::ExitCode {
    fmi_cs::description::cli::package_main::<road_profile::RoadProfile>()
}
