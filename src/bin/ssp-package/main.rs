//! `ssp-package --system DIR [--file PATH_IN_SSP=PATH]... --out PATH`: writes an SSP (System Structure and
//! Parameterization) package: the files under DIR (SystemStructure.ssd, parameter sets) plus each `--file`
//! (the FMUs, as `resources/<name>.fmu`), as a reproducible zip made like the FMUs (fmi-cs's packager). A .ssd or
//! .ssv that some SSP master would not run with every parameter bound (see `portable`) is refused.

mod portable;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

use vehicle_ride::description::cli::{add_tree, zip_bytes};

const USAGE: &str = "usage: ssp-package --system DIR [--file PATH_IN_SSP=PATH]... --out PATH";

fn run() -> Result<PathBuf, String> {
    let mut args = std::env::args().skip(1);
    let (mut system, mut out, mut extra) = (None, None, Vec::new());
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{arg} needs a value\n{USAGE}"));
        match arg.as_str() {
            "--system" => system = Some(PathBuf::from(value()?)),
            "--out" => out = Some(PathBuf::from(value()?)),
            "--file" => {
                let v = value()?;
                let (inside, path) =
                    v.split_once('=').ok_or_else(|| format!("--file {v}: expected PATH_IN_SSP=PATH"))?;
                extra.push((inside.to_owned(), PathBuf::from(path)));
            }
            "-h" | "--help" => return Err(USAGE.to_owned()),
            _ => return Err(format!("unexpected argument {arg}\n{USAGE}")),
        }
    }
    let (system, out) = (system.ok_or(USAGE)?, out.ok_or(USAGE)?);
    let mut files = BTreeMap::new();
    for entry in std::fs::read_dir(&system).map_err(|e| format!("{}: {e}", system.display()))? {
        let entry = entry.map_err(|e| e.to_string())?;
        let name = entry.file_name().into_string().map_err(|n| format!("{n:?} is not UTF-8"))?;
        // The system folder's tests and notes are not part of the package.
        if name == "SystemStructure.ssd" || name.ends_with(".ssv") {
            files.insert(name, std::fs::read(entry.path()).map_err(|e| e.to_string())?);
        } else if name == "parameters" {
            add_tree(&mut files, "parameters", &entry.path())?;
        }
    }
    if !files.contains_key("SystemStructure.ssd") {
        return Err(format!("{} holds no SystemStructure.ssd", system.display()));
    }
    let mut problems = Vec::new();
    for (name, bytes) in files.iter().filter(|(n, _)| n.ends_with(".ssd") || n.ends_with(".ssv")) {
        let text = std::str::from_utf8(bytes).map_err(|_| format!("{name} is not UTF-8"))?;
        problems.extend(portable::problems(name, text));
    }
    if !problems.is_empty() {
        return Err(format!("{} is not portable:\n{}", system.display(), problems.join("\n")));
    }
    for (inside, path) in extra {
        let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        files.insert(inside, bytes);
    }
    let bytes = zip_bytes(&files)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(&out, bytes).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(std::fs::canonicalize(&out).unwrap_or(out))
}

fn main() -> ExitCode {
    match run() {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("ssp-package: {e}");
            ExitCode::FAILURE
        }
    }
}
