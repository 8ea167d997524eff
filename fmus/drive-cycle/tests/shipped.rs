//! `cycle.fileIndex` numbers exactly the tables in resources/, as its description says.

use drive_cycle::{DriveCycle, SHIPPED_CYCLES};
use fmu_tables::shipped::check_selector;

#[test]
fn the_selector_numbers_every_shipped_table_and_its_description_says_which() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    check_selector::<DriveCycle>(&dir, ".csv", SHIPPED_CYCLES, "cycle.fileIndex").unwrap();
}
