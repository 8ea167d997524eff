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
