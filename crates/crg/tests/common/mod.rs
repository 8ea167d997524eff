//! Where the OpenCRG data lives: the copy shipped with the FMU (resources/ of the vehicle FMU) and the text
//! examples copied beside these tests.
#![allow(dead_code)]
use std::path::PathBuf;

pub fn belgian_block() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../resources/opencrg/belgian_block.crg")
}

pub fn text_example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name)
}

pub fn text_examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(text_example(""))
        .expect("tests/data")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "crg"))
        .collect();
    v.sort();
    v
}
