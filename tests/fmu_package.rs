//! The multi-platform packaging of `fmu-package` (`--binary PLATFORM PATH`): one binary per FMI platform
//! directory, the right extension for each, reproducible bytes, and clear refusals.

use vehicle_ride::description::cli;
use vehicle_ride::fmu::RideModel;

const LINUX: &[u8] = b"\x7fELF linux64 stand-in";
const WINDOWS: &[u8] = b"MZ win64 stand-in";
const ARM: &[u8] = b"\x7fELF aarch64 stand-in";

fn three() -> Vec<(&'static str, &'static [u8])> {
    vec![("win64", WINDOWS), ("linux64", LINUX), ("aarch64-linux", ARM)]
}

#[test]
fn three_platforms_in_one_reproducible_fmu() {
    let files = cli::fmu_entries_for::<RideModel>(&three()).unwrap();
    let names: Vec<&str> = files.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "binaries/aarch64-linux/VehicleRide.so",
            "binaries/linux64/VehicleRide.so",
            "binaries/win64/VehicleRide.dll",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    assert_eq!(files["binaries/win64/VehicleRide.dll"], WINDOWS);
    assert_eq!(files["binaries/aarch64-linux/VehicleRide.so"], ARM);
    // The order the binaries are given in does not change the archive.
    let mut reversed = three();
    reversed.reverse();
    let a = cli::zip_bytes(&files).unwrap();
    let b = cli::zip_bytes(&cli::fmu_entries_for::<RideModel>(&reversed).unwrap()).unwrap();
    assert_eq!(a, b);
}

#[test]
fn native_entries_are_the_native_platform_alone() {
    let (platform, ext) = cli::platform().unwrap();
    let native = cli::fmu_entries::<RideModel>(LINUX).unwrap();
    let explicit = cli::fmu_entries_for::<RideModel>(&[(platform, LINUX)]).unwrap();
    assert_eq!(native, explicit);
    assert_eq!(cli::platform_extension(platform), Some(ext));
}

#[test]
fn unknown_duplicate_and_empty_are_refused() {
    let e = cli::fmu_entries_for::<RideModel>(&[("arm64", ARM)]).unwrap_err();
    assert!(e.contains("unknown platform \"arm64\"") && e.contains("aarch64-linux"), "{e}");
    let e = cli::fmu_entries_for::<RideModel>(&[("linux64", LINUX), ("linux64", ARM)]).unwrap_err();
    assert!(e.contains("linux64 given twice"), "{e}");
    let e = cli::fmu_entries_for::<RideModel>(&[]).unwrap_err();
    assert!(e.contains("no shared library"), "{e}");
}

/// With `--documentation docs` the FMU's documentation/ is the model's pages: index.html links the generated
/// variable list, every local link and image of every page is a file of the FMU, and the formulas are MathML.
#[test]
fn documentation_pages_ship_with_the_variable_list() {
    let mut files = cli::fmu_entries_for::<RideModel>(&three()).unwrap();
    let generated_list = files["documentation/index.html"].clone();
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    cli::add_documentation(&mut files, &docs).unwrap();
    assert_eq!(files["documentation/variables.html"], generated_list);
    let index = String::from_utf8(files["documentation/index.html"].clone()).unwrap();
    assert!(index.contains("href=\"variables.html\""), "index.html does not link the variable list");
    for page in ["vehicle", "tyre", "road", "discretisation", "comfort", "contact", "dampers", "verification"] {
        assert!(index.contains(&format!("href=\"model/{page}.html\"")), "index.html does not link model/{page}.html");
    }
    let mut links = 0;
    for (name, bytes) in files.iter().filter(|(n, _)| n.starts_with("documentation/") && n.ends_with(".html")) {
        let html = String::from_utf8_lossy(bytes);
        let dir = name.rsplit_once('/').unwrap().0;
        for attr in ["href=\"", "src=\""] {
            for (i, _) in html.match_indices(attr) {
                let url = &html[i + attr.len()..];
                let url = &url[..url.find('"').unwrap()];
                let path = url.split('#').next().unwrap();
                if path.is_empty() || url.contains("://") {
                    continue;
                }
                let mut parts: Vec<&str> = dir.split('/').collect();
                for part in path.split('/') {
                    match part {
                        ".." => {
                            parts.pop();
                        }
                        p => parts.push(p),
                    }
                }
                let target = parts.join("/");
                assert!(files.contains_key(&target), "{name} links {url}, which the FMU does not carry");
                links += 1;
            }
        }
        assert!(!html.contains("$$"), "{name} has a formula left unrendered");
    }
    assert!(links > 20, "only {links} local links in the documentation");
    let vehicle = String::from_utf8_lossy(&files["documentation/model/vehicle.html"]);
    assert!(
        vehicle.contains("<math") && !vehicle.contains("<merror"),
        "the formulas of model/vehicle.md are not clean MathML"
    );
}
