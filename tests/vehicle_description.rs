//! The vehicle's committed description is what its table generates, and its identity survives the move of
//! the FMI layer into the fmi-cs crate: the GUID the library checks at `fmi2Instantiate` is the one in the
//! committed file, and `generationTool` still names this crate.

use vehicle_ride::description::cli;
use vehicle_ride::fmi2::Model;
use vehicle_ride::fmu::RideModel;

fn committed() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_DESCRIPTION_PATH);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The value of the attribute `name` in the `fmiModelDescription` element.
fn header_attribute(xml: &str, name: &str) -> String {
    let header = &xml[xml.find("<fmiModelDescription").expect("root element")..];
    let header = &header[..header.find('>').expect("end of the root tag")];
    let start = header.find(&format!(" {name}=\"")).unwrap_or_else(|| panic!("no {name} attribute")) + name.len() + 3;
    header[start..start + header[start..].find('"').expect("closing quote")].to_owned()
}

#[test]
fn committed_model_description_is_current() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file::<RideModel>(&path) {
        panic!("{e}\n(run `cargo run --bin model-description` from the repository root)");
    }
}

#[test]
fn the_guid_checked_at_instantiation_is_the_committed_one() {
    let xml = committed();
    assert_eq!(RideModel::guid(), header_attribute(&xml, "guid"));
    assert_eq!(header_attribute(&xml, "generationTool"), format!("vehicle-ride {}", env!("CARGO_PKG_VERSION")));
}

#[test]
fn committed_fmi3_model_description_is_current_and_carries_the_same_token() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(cli::DEFAULT_FMI3_DESCRIPTION_PATH);
    if let Err(e) = cli::check_file_for::<RideModel>(cli::Standard::Fmi3, &path) {
        panic!("{e}\n(run `cargo run --bin model-description -- --fmi3` from the repository root)");
    }
    let xml = std::fs::read_to_string(&path).unwrap();
    assert_eq!(header_attribute(&xml, "fmiVersion"), "3.0");
    assert_eq!(header_attribute(&xml, "instantiationToken"), RideModel::guid());
}
