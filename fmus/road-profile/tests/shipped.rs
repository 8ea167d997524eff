//! `profile.fileIndex` numbers exactly the tables in resources/ and `crg.fileIndex` the CRG files fmu-build packs
//! beside them from the repository's resources/, as their descriptions say.

use fmu_tables::shipped::check_selector;
use road_profile::opencrg::SHIPPED_CRG_FILES;
use road_profile::{RoadProfile, SHIPPED_PROFILES};

#[test]
fn the_selector_numbers_every_shipped_table_and_its_description_says_which() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    check_selector::<RoadProfile>(&dir, ".csv", SHIPPED_PROFILES, "profile.fileIndex").unwrap();
}

#[test]
fn the_crg_selector_numbers_every_shipped_crg_file() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../resources");
    check_selector::<RoadProfile>(&dir, ".crg", SHIPPED_CRG_FILES, "crg.fileIndex").unwrap();
}
