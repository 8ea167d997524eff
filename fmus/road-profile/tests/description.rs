//! The committed modelDescription.xml is the one the variable table generates.

use fmi_cs::description::cli;
use road_profile::RoadProfile;

#[test]
fn committed_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file::<RoadProfile>(&path) {
        panic!("{e}\n(run `cargo run -p road-profile-fmu --bin road-profile-description` in fmus/road-profile)");
    }
}
