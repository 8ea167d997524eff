//! `cycle.fileIndex` numbers exactly the tables in resources/, as its description says.

use drive_cycle::{DriveCycle, SHIPPED_CYCLES};
use fmi2_cs::fmi2::Model;

#[test]
fn the_selector_numbers_every_shipped_table_and_its_description_says_which() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".csv"))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = SHIPPED_CYCLES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(listed, on_disk, "{} and SHIPPED_CYCLES differ", dir.display());
    let selector = DriveCycle::variables().iter().find(|v| v.name == "cycle.fileIndex").expect("cycle.fileIndex");
    for (k, file) in SHIPPED_CYCLES.iter().enumerate() {
        let item = format!("{} = {file}", k + 1);
        assert!(selector.description.contains(&item), "{:?} lacks {item:?}", selector.description);
    }
}
