//! `profile.fileIndex` numbers exactly the tables in resources/, as its description says.

use fmi2_cs::fmi2::Model;
use road_profile::{RoadProfile, SHIPPED_PROFILES};

#[test]
fn the_selector_numbers_every_shipped_table_and_its_description_says_which() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".csv"))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = SHIPPED_PROFILES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(listed, on_disk, "{} and SHIPPED_PROFILES differ", dir.display());
    let selector = RoadProfile::variables().iter().find(|v| v.name == "profile.fileIndex").expect("profile.fileIndex");
    for (k, file) in SHIPPED_PROFILES.iter().enumerate() {
        let item = format!("{} = {file}", k + 1);
        assert!(selector.description.contains(&item), "{:?} lacks {item:?}", selector.description);
    }
}
