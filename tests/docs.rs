//! The repository and the FMU point only at documentation they carry: every `docs/….md#anchor` in any file and
//! every "(documentation: ….md#anchor)" in a variable description names a page of docs/ and a heading of it, and
//! no file refers to a document outside the repository or to the model by an old section number.

use std::path::{Path, PathBuf};
use vehicle_ride::description::pages::page_anchors;
use vehicle_ride::fmu::RideModel;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// Folders that hold no source: build output, installed packages, caches.
const SKIP: &[&str] = &["target", ".git", "node_modules", ".venv", "build", "__pycache__", "study-out", "dist"];
/// A file that points outside the repository on purpose says so with this sentence.
const OUTSIDE_NOTE: &str = "This development note points outside the repository.";

fn text_files(dir: &Path, out: &mut Vec<(PathBuf, String)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            if !SKIP.contains(&name.as_str()) {
                text_files(&path, out);
            }
        } else if let Ok(text) = std::fs::read_to_string(&path) {
            out.push((path, text));
        }
    }
}

fn repository() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    text_files(Path::new(ROOT), &mut files);
    assert!(files.len() > 100, "only {} text files found under {ROOT}", files.len());
    files
}

/// `page#anchor` (page relative to `base`): `None` when it resolves, else what is wrong.
fn unresolved(base: &Path, reference: &str) -> Option<String> {
    let (page, anchor) = reference.split_once('#').map_or((reference, None), |(p, a)| (p, Some(a)));
    let Ok(text) = std::fs::read_to_string(base.join(page)) else {
        return Some(format!("{reference}: no page {}", base.join(page).display()));
    };
    let anchor = anchor?;
    let anchors = page_anchors(&text);
    (!anchors.iter().any(|a| a == anchor))
        .then(|| format!("{reference}: {page} has no heading #{anchor} ({anchors:?})"))
}

/// Every `docs/….md` or `docs/….md#anchor` in `text`.
fn docs_references(text: &str) -> Vec<&str> {
    let mut refs = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("docs/") {
        let tail = &rest[i..];
        let end = tail.find(|c: char| !(c.is_ascii_alphanumeric() || "_-./#".contains(c))).unwrap_or(tail.len());
        let candidate = tail[..end].trim_end_matches('.');
        let md = candidate.find(".md").map(|j| j + 3);
        if let Some(j) = md {
            let after = &candidate[j..];
            refs.push(if after.starts_with('#') { candidate } else { &candidate[..j] });
        }
        rest = &tail[5..];
    }
    refs
}

/// Every "(documentation: PAGE#ANCHOR)" in a description.
fn description_references(text: &str) -> Vec<&str> {
    text.match_indices("(documentation: ")
        .map(|(i, m)| {
            let tail = &text[i + m.len()..];
            &tail[..tail.find(')').unwrap_or(tail.len())]
        })
        .collect()
}

#[test]
fn every_docs_reference_in_the_repository_resolves() {
    let mut bad = Vec::new();
    let mut seen = 0;
    for (path, text) in repository() {
        let base =
            if path.starts_with(Path::new(ROOT).join("docs")) { path.parent().unwrap() } else { Path::new(ROOT) };
        for reference in docs_references(&text) {
            seen += 1;
            // A path under docs/ written from inside docs/ is relative to the root all the same.
            if let Some(problem) = unresolved(Path::new(ROOT), reference).and(unresolved(base, reference)) {
                bad.push(format!("{}: {problem}", path.display()));
            }
        }
    }
    assert!(seen > 100, "only {seen} references to docs/ found");
    assert!(bad.is_empty(), "references that name no page or heading:\n  {}", bad.join("\n  "));
}

#[test]
fn every_cited_section_of_a_variable_ships_with_the_fmu() {
    let docs = Path::new(ROOT).join("docs");
    let xml = std::fs::read_to_string(Path::new(ROOT).join("modelDescription/modelDescription.xml")).unwrap();
    let mut cited = 0;
    let mut bad = Vec::new();
    for v in <RideModel as vehicle_ride::fmi2::Model>::variables() {
        for reference in description_references(v.description) {
            cited += 1;
            if !reference.contains('#') {
                bad.push(format!("{}: {reference} names no section", v.name));
            }
            if let Some(problem) = unresolved(&docs, reference) {
                bad.push(format!("{}: {problem}", v.name));
            }
        }
    }
    // The XML is generated from the table, and its fmus/ siblings cite the same way if at all.
    assert_eq!(description_references(&xml).len(), cited, "the committed XML does not cite what the table cites");
    for (path, text) in repository() {
        if path.starts_with(Path::new(ROOT).join("fmus")) {
            for reference in description_references(&text) {
                if let Some(problem) = unresolved(&docs, reference) {
                    bad.push(format!("{}: {problem}", path.display()));
                }
            }
        }
    }
    assert!(cited >= 4, "only {cited} variable descriptions cite the documentation");
    assert!(bad.is_empty(), "descriptions citing what the FMU does not carry:\n  {}", bad.join("\n  "));
}

/// Lines that refer to the model by a section number of a document the user does not have; `§` is kept for the
/// clauses of a standard (ISO 2631-1 §8.2.3).
fn old_section_reference(line: &str) -> bool {
    let lower = line.to_lowercase();
    let spec = ["spec §", "spec section", "model spec", "spec.§"].iter().any(|p| lower.contains(p));
    spec || (line.contains('§') && !line.contains("ISO"))
}

#[test]
fn no_file_points_outside_the_repository() {
    let outside = [format!("..{}", "/shared"), format!("/work{}", "/shared"), format!("shared{}", "/spec")];
    let mut bad = Vec::new();
    for (path, text) in repository() {
        if text.contains(OUTSIDE_NOTE) || path.ends_with("tests/docs.rs") {
            continue;
        }
        for (n, line) in text.lines().enumerate() {
            if outside.iter().any(|o| line.contains(o.as_str())) || old_section_reference(line) {
                bad.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(bad.is_empty(), "lines pointing at documents outside the repository:\n  {}", bad.join("\n  "));
}

#[test]
fn the_reference_scanner_finds_what_it_should() {
    assert_eq!(
        docs_references("see docs/model/road.md#generators, docs/index.md. And docs/figures/a.png"),
        ["docs/model/road.md#generators", "docs/index.md"]
    );
    assert_eq!(description_references("x (documentation: model/a.md#b) y"), ["model/a.md#b"]);
    assert!(old_section_reference("as in spec §8") && old_section_reference("the §9 curve"));
    assert!(!old_section_reference("ISO 2631-1 §8.2.3"));
}
