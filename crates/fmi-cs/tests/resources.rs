//! `fmuResourceLocation` parsing: the URI forms importers pass, percent-decoding, and the refusals.

use fmi_cs::fmi2::resources::resource_dir;
use std::path::PathBuf;

fn dir(location: &str) -> PathBuf {
    resource_dir(Some(location)).unwrap_or_else(|e| panic!("{location}: {e}"))
}

#[test]
fn file_uris_in_their_usual_spellings_name_the_same_folder() {
    for uri in [
        "file:///tmp/fmu/resources",
        "file:/tmp/fmu/resources",
        "file://localhost/tmp/fmu/resources",
        "FILE:///tmp/fmu/resources",
        "file:///tmp/fmu/resources?x=1",
    ] {
        assert_eq!(dir(uri), PathBuf::from("/tmp/fmu/resources"), "{uri}");
    }
    // A trailing slash (fmpy and libcosim write one) stays, and joins like any folder.
    assert_eq!(dir("file:///tmp/fmu/resources/").join("a.csv"), PathBuf::from("/tmp/fmu/resources/a.csv"));
}

#[test]
fn percent_encoded_bytes_are_decoded_as_utf8() {
    assert_eq!(dir("file:///tmp/my%20fmu/r%C3%A9sources"), PathBuf::from("/tmp/my fmu/résources"));
    assert_eq!(dir("file:///tmp/100%25/resources"), PathBuf::from("/tmp/100%/resources"));
    let e = resource_dir(Some("file:///tmp/%FF/resources")).unwrap_err();
    assert!(e.contains("not UTF-8"), "{e}");
}

#[test]
fn windows_drive_letters_lose_the_uri_slash() {
    assert_eq!(dir("file:///C:/Users/me/fmu/resources"), PathBuf::from("C:/Users/me/fmu/resources"));
    assert_eq!(dir("file:/D:/x%20y"), PathBuf::from("D:/x y"));
    assert_eq!(dir("file:///c|/old/form"), PathBuf::from("c:/old/form"));
    // Not a drive: a folder whose name starts with a letter and a colon-free rest keeps its slash.
    assert_eq!(dir("file:///Ca/x"), PathBuf::from("/Ca/x"));
}

#[test]
fn plain_paths_are_taken_as_they_are() {
    assert_eq!(dir("/tmp/fmu/resources"), PathBuf::from("/tmp/fmu/resources"));
    assert_eq!(dir("relative/resources"), PathBuf::from("relative/resources"));
    // No decoding outside URIs: a % in a path is a character.
    assert_eq!(dir("/tmp/a%20b"), PathBuf::from("/tmp/a%20b"));
    // A drive letter is no URI scheme.
    assert_eq!(dir("C:\\fmu\\resources"), PathBuf::from("C:\\fmu\\resources"));
}

#[test]
fn null_empty_remote_and_foreign_locations_say_why() {
    let null = resource_dir(None).unwrap_err();
    assert!(null.contains("NULL"), "{null}");
    assert!(resource_dir(Some("  ")).unwrap_err().contains("empty"));
    let remote = resource_dir(Some("file://server/share/resources")).unwrap_err();
    assert!(remote.contains("host server"), "{remote}");
    let http = resource_dir(Some("http://example.org/resources")).unwrap_err();
    assert!(http.contains("http URI"), "{http}");
    assert!(resource_dir(Some("file://")).unwrap_err().contains("empty path"));
}
