//! The committed modelDescription.xml is the one the variable table generates.

use drive_cycle::DriveCycle;
use fmi_cs::description::cli;

#[test]
fn committed_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file::<DriveCycle>(&path) {
        panic!("{e}\n(run `cargo run -p drive-cycle-fmu --bin drive-cycle-description` in fmus/drive-cycle)");
    }
}
