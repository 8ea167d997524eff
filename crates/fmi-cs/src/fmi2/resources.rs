//! `fmuResourceLocation` → the FMU's `resources/` folder.
//!
//! FMI 2.0 passes a URI (RFC 3986), in practice a `file` URI: `file:///home/u/fmu/resources`,
//! `file:/home/u/fmu/resources`, `file://localhost/...`, on Windows `file:///C:/Users/u/fmu/resources`, with
//! reserved and non-ASCII bytes percent-encoded. fmusim passes NULL, and some tools pass a plain path; both are
//! handled here, NULL as an `Err` that the model reports when (and only if) it needs a file.

use std::path::PathBuf;

/// The folder `location` names, or why it names none (the end of a sentence: "... cannot be read: {reason}").
pub fn resource_dir(location: Option<&str>) -> Result<PathBuf, String> {
    let Some(location) = location else {
        return Err("the importer passed no resource location (fmuResourceLocation = NULL)".to_owned());
    };
    if location.trim().is_empty() {
        return Err("the importer passed an empty resource location (fmuResourceLocation = \"\")".to_owned());
    }
    let Some(scheme_end) = uri_scheme_end(location) else {
        // Not a URI: a plain path, taken as it is (no percent-decoding).
        return Ok(PathBuf::from(location));
    };
    let scheme = &location[..scheme_end];
    if !scheme.eq_ignore_ascii_case("file") {
        return Err(format!(
            "the resource location \"{location}\" is a {scheme} URI; only file URIs and plain paths name a folder"
        ));
    }
    let rest = &location[scheme_end + 1..];
    // file://host/path: only an empty host or localhost is this machine.
    let path = match rest.strip_prefix("//") {
        Some(after) => {
            let (host, path) = after.split_at(after.find('/').unwrap_or(after.len()));
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "the resource location \"{location}\" names the host {host}; only local file URIs name a folder"
                ));
            }
            path
        }
        None => rest,
    };
    // Query and fragment are not part of the path.
    let path = &path[..path.find(['?', '#']).unwrap_or(path.len())];
    let decoded = percent_encoding::percent_decode_str(path)
        .decode_utf8()
        .map_err(|_| format!("the resource location \"{location}\" decodes to a path that is not UTF-8"))?;
    if decoded.is_empty() {
        return Err(format!("the resource location \"{location}\" has an empty path"));
    }
    Ok(PathBuf::from(strip_drive_slash(&decoded)))
}

/// `/C:/x` (or `/C|/x`, the old form) → `C:/x`: a Windows drive letter after the URI path's leading slash.
fn strip_drive_slash(path: &str) -> String {
    let b = path.as_bytes();
    if b.len() >= 3 && b[0] == b'/' && b[1].is_ascii_alphabetic() && (b[2] == b':' || b[2] == b'|') {
        let rest = &path[3..];
        if rest.is_empty() || rest.starts_with('/') {
            return format!("{}:{rest}", &path[1..2]);
        }
    }
    path.to_owned()
}

/// The index of the `:` that ends a URI scheme (`ALPHA *( ALPHA / DIGIT / "+" / "-" / "." )`), if `s` starts
/// with one. One letter before the colon is a Windows drive (`C:\x`, `C:/x`), not a scheme.
fn uri_scheme_end(s: &str) -> Option<usize> {
    let colon = s.find(':')?;
    let scheme = &s[..colon];
    let mut chars = scheme.chars();
    let valid = chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'));
    (valid && colon >= 2).then_some(colon)
}
