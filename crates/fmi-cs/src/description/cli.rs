//! Bodies of the `model-description` and `fmu-package` binaries, generic over the model so the binaries
//! are three-line wrappers and the library needs no concrete model to compile.
//!
//! ```text
//! model-description [--fmi3] [--check] [PATH]   PATH defaults to modelDescription/modelDescription.xml
//!                                               (modelDescription/fmi3/modelDescription.xml with --fmi3)
//! fmu-package [--fmi3] [--lib PATH] [--binary PLATFORM PATH]... [--resources DIR] --out PATH [--description PATH]
//! ```

pub use super::platforms::{platform, platform3, platform_extension, platform_extension3};
use super::platforms::{PLATFORMS, PLATFORMS3};
use super::{documentation_html, guid, model_description_xml, model_description_xml3};
use crate::fmi2::Model;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Where the committed description lives, relative to the repository root.
pub const DEFAULT_DESCRIPTION_PATH: &str = "modelDescription/modelDescription.xml";
/// Where `--readme` writes the variable table when no PATH is given (the command the table's mark names).
pub const DEFAULT_VARIABLES_PAGE: &str = "docs/variables.md";

/// Where the committed FMI 3.0 description lives, relative to the repository root.
pub const DEFAULT_FMI3_DESCRIPTION_PATH: &str = "modelDescription/fmi3/modelDescription.xml";

/// The command that regenerates the committed description.
pub const REGENERATE: &str = "cargo run --bin model-description";

/// The FMI version a description or an FMU is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// Where the committed description of this standard lives, relative to the repository root.
    pub fn default_path(self) -> &'static str {
        match self {
            Standard::Fmi2 => DEFAULT_DESCRIPTION_PATH,
            Standard::Fmi3 => DEFAULT_FMI3_DESCRIPTION_PATH,
        }
    }

    /// The description of `M` for this standard (see [`generate`], [`generate3`]).
    pub fn generate<M: Model>(self) -> Result<String, String> {
        match self {
            Standard::Fmi2 => generate::<M>(),
            Standard::Fmi3 => generate3::<M>(),
        }
    }

    /// The platform name (FMI 2.0 directory or FMI 3.0 tuple) and library extension of this tool's own platform.
    pub fn native_platform(self) -> Option<(&'static str, &'static str)> {
        match self {
            Standard::Fmi2 => platform(),
            Standard::Fmi3 => platform3(),
        }
    }

    /// The shared-library extension of a platform name of this standard.
    pub fn extension(self, platform: &str) -> Option<&'static str> {
        match self {
            Standard::Fmi2 => platform_extension(platform),
            Standard::Fmi3 => platform_extension3(platform),
        }
    }

    fn known_platforms(self) -> &'static str {
        match self {
            Standard::Fmi2 => PLATFORMS,
            Standard::Fmi3 => PLATFORMS3,
        }
    }

    /// The option that selects this standard on the command line.
    fn option(self) -> &'static str {
        match self {
            Standard::Fmi2 => "",
            Standard::Fmi3 => " --fmi3",
        }
    }
}

/// The description of `M` with its content GUID, after checking that `M::guid()` returns that GUID
/// (otherwise `fmi2Instantiate` would reject the FMU's own description).
pub fn generate<M: Model>() -> Result<String, String> {
    let guid = guid::<M>();
    if M::guid() != guid {
        return Err(format!(
            "{}::guid() returns {} but the description's content GUID is {guid}; implement Model::guid with \
             vehicle_ride::description::braced_guid::<Self>() (cached in a OnceLock).",
            std::any::type_name::<M>(),
            M::guid()
        ));
    }
    Ok(model_description_xml::<M>(&guid))
}

/// The FMI 3.0 description of `M`, its `instantiationToken` the 2.0 description's content GUID (checked as in
/// [`generate`]), so that one library checks one token for both standards.
pub fn generate3<M: Model>() -> Result<String, String> {
    generate::<M>()?;
    Ok(model_description_xml3::<M>(M::guid()))
}

/// `Ok` when the file at `path` equals the description generated from `M`'s table; otherwise a message
/// that names the file, the first differing line, and the command that regenerates it.
pub fn check_file<M: Model>(path: &Path) -> Result<(), String> {
    check_file_for::<M>(Standard::Fmi2, path)
}

/// [`check_file`] for the description of either standard.
pub fn check_file_for<M: Model>(standard: Standard, path: &Path) -> Result<(), String> {
    let generated = standard.generate::<M>()?;
    let committed = match std::fs::read_to_string(path) {
        Ok(s) => s,
        Err(e) => {
            return Err(format!(
                "{} cannot be read ({e}); run `{}` to write it from the variable table.",
                path.display(),
                regenerate(standard, path)
            ))
        }
    };
    if committed == generated {
        return Ok(());
    }
    Err(format!(
        "{} is out of date: it differs from what the variable table generates.\n{}\n\
         Run `{}` to regenerate it, then review `git diff {}`.",
        path.display(),
        first_difference(&committed, &generated),
        regenerate(standard, path),
        path.display()
    ))
}

/// [`REGENERATE`], with the standard's option and the path when it is not the default one.
fn regenerate(standard: Standard, path: &Path) -> String {
    match (standard.option(), path == Path::new(standard.default_path())) {
        ("", true) => REGENERATE.to_owned(),
        (option, true) => format!("{REGENERATE} --{option}"),
        (option, false) => format!("{REGENERATE} --{option} {}", path.display()),
    }
}

/// A short diff hint: the first line where the two texts differ.
fn first_difference(committed: &str, generated: &str) -> String {
    let mut c = committed.lines();
    let mut g = generated.lines();
    let mut line = 1;
    loop {
        match (c.next(), g.next()) {
            (Some(a), Some(b)) if a == b => line += 1,
            (None, None) => return "The files differ only in line endings or the final newline.".to_owned(),
            (a, b) => {
                return format!(
                "First difference at line {line} (committed {} lines, generated {}):\n  committed: {}\n  generated: {}",
                committed.lines().count(),
                generated.lines().count(),
                a.map(str::trim).unwrap_or("<end of file>"),
                b.map(str::trim).unwrap_or("<end of file>"),
            )
            }
        }
    }
}

fn fail(program: &str, message: impl std::fmt::Display) -> ExitCode {
    eprintln!("{program}: {message}");
    ExitCode::FAILURE
}

/// `model-description [--check] [PATH]`: writes the description of `M` to PATH (default
/// [`DEFAULT_DESCRIPTION_PATH`]), or with `--check` exits 1 when PATH differs from it.
pub fn model_description_main<M: Model>() -> ExitCode {
    const P: &str = "model-description";
    const USAGE: &str = "usage: model-description [--fmi3] [--check | --readme] [PATH]\n\
        Writes the FMI 2.0 modelDescription.xml generated from the variable table to PATH\n\
        (default modelDescription/modelDescription.xml); with --fmi3 the FMI 3.0 one (default\n\
        modelDescription/fmi3/modelDescription.xml); with --check, exits 1 if PATH differs;\n\
        with --readme, writes the variable table into PATH (default docs/variables.md) between its marks.";
    let mut standard = Standard::Fmi2;
    let mut check = false;
    let mut readme = false;
    let mut path: Option<PathBuf> = None;
    for arg in std::env::args_os().skip(1) {
        match arg.to_str() {
            Some("--check") => check = true,
            Some("--readme") => readme = true,
            Some("--fmi3") => standard = Standard::Fmi3,
            Some("-h" | "--help") => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            Some(s) if s.starts_with('-') => return fail(P, format!("unknown option {s}\n{USAGE}")),
            _ if path.is_some() => return fail(P, format!("more than one PATH\n{USAGE}")),
            _ => path = Some(arg.into()),
        }
    }
    if readme {
        // The variables page's table, between its marks.
        let path = path.unwrap_or_else(|| DEFAULT_VARIABLES_PAGE.into());
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => return fail(P, format!("{}: {e}", path.display())),
        };
        let Some(new) = super::markdown::splice(&text, &super::variables_markdown::<M>()) else {
            return fail(P, format!("{} has no variable-table marks ({})", path.display(), super::markdown::BEGIN));
        };
        if let Err(e) = std::fs::write(&path, new) {
            return fail(P, format!("{}: {e}", path.display()));
        }
        println!("wrote the variable table into {}", path.display());
        return ExitCode::SUCCESS;
    }
    let path = path.unwrap_or_else(|| standard.default_path().into());
    if check {
        return match check_file_for::<M>(standard, &path) {
            Ok(()) => {
                println!("{} is current", path.display());
                ExitCode::SUCCESS
            }
            Err(e) => fail(P, e),
        };
    }
    let xml = match standard.generate::<M>() {
        Ok(x) => x,
        Err(e) => return fail(P, e),
    };
    if std::fs::read_to_string(&path).is_ok_and(|old| old == xml) {
        println!("{} is unchanged", path.display());
        return ExitCode::SUCCESS;
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if let Err(e) = std::fs::create_dir_all(dir) {
            return fail(P, format!("cannot create {}: {e}", dir.display()));
        }
    }
    match std::fs::write(&path, xml) {
        Ok(()) => {
            println!("wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => fail(P, format!("cannot write {}: {e}", path.display())),
    }
}

/// The files of the FMU of `M` (archive path → bytes), sorted by path: the freshly generated
/// description, the shared library of the platform this tool was built for, the documentation.
pub fn fmu_entries<M: Model>(library: &[u8]) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let (platform, _) = platform().ok_or("no FMI 2.0 platform name for this target")?;
    fmu_entries_for::<M>(&[(platform, library)])
}

/// The files of the FMU of `M` with one shared library per platform (`(platform directory, bytes)`), sorted
/// by path. Refuses an unknown platform name, a platform given twice, and an empty list.
pub fn fmu_entries_for<M: Model>(binaries: &[(&str, &[u8])]) -> Result<BTreeMap<String, Vec<u8>>, String> {
    fmu_entries_with::<M>(Standard::Fmi2, binaries)
}

/// [`fmu_entries_for`] for either standard: the FMI 3.0 FMU takes its platforms as FMI 3.0 platform tuples
/// (`x86_64-linux`, see [`platform_extension3`]) and carries the 3.0 description; the rest is the same.
pub fn fmu_entries_with<M: Model>(
    standard: Standard,
    binaries: &[(&str, &[u8])],
) -> Result<BTreeMap<String, Vec<u8>>, String> {
    if binaries.is_empty() {
        return Err("no shared library to package".to_owned());
    }
    let id = M::info().model_identifier;
    let mut files = BTreeMap::new();
    files.insert("modelDescription.xml".to_owned(), standard.generate::<M>()?.into_bytes());
    for (platform, library) in binaries {
        let ext = standard
            .extension(platform)
            .ok_or_else(|| format!("unknown platform {platform:?} (known: {})", standard.known_platforms()))?;
        if files.insert(format!("binaries/{platform}/{id}.{ext}"), library.to_vec()).is_some() {
            return Err(format!("platform {platform} given twice"));
        }
    }
    files.insert("documentation/index.html".to_owned(), documentation_html::<M>().into_bytes());
    Ok(files)
}

/// The generated variable list's name in `documentation/` once the pages of [`add_documentation`] take `index.html`.
pub const VARIABLES_PAGE: &str = "variables.html";

/// Puts the Markdown pages under `dir` into the FMU's `documentation/` (see [`super::pages`]): `dir/index.md`
/// becomes the entry page `index.html`, the generated variable list moves to [`VARIABLES_PAGE`], which the
/// entry page must link, and a `variables.md` holding the generated Markdown table is left to it.
#[cfg(feature = "package")]
pub fn add_documentation(files: &mut BTreeMap<String, Vec<u8>>, dir: &Path) -> Result<(), String> {
    let variables = files.remove("documentation/index.html").ok_or("no generated documentation/index.html")?;
    let generated = std::collections::BTreeSet::from([VARIABLES_PAGE.to_owned()]);
    let pages = super::pages::render_folder(dir, &generated, super::markdown::BEGIN, super::html::CSS)
        .map_err(|e| format!("documentation {}: {e}", dir.display()))?;
    let index = pages.get("index.html").ok_or_else(|| format!("{} has no index.md", dir.display()))?;
    if !String::from_utf8_lossy(index).contains(&format!("href=\"{VARIABLES_PAGE}\"")) {
        return Err(format!("{}/index.md does not link the variable list (variables.md)", dir.display()));
    }
    for (name, bytes) in pages {
        files.insert(format!("documentation/{name}"), bytes);
    }
    files.insert(format!("documentation/{VARIABLES_PAGE}"), variables);
    Ok(())
}

/// Adds every file under `dir` (recursively) to `files` as `prefix/relative/path` ('/'-separated); refuses
/// anything but folders and regular files, and names that are not UTF-8.
pub fn add_tree(files: &mut BTreeMap<String, Vec<u8>>, prefix: &str, dir: &Path) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        let path = entry.path();
        let name = entry.file_name().into_string().map_err(|n| format!("{n:?} in {} is not UTF-8", dir.display()))?;
        let key = format!("{prefix}/{name}");
        let kind = entry.file_type().map_err(|e| format!("{}: {e}", path.display()))?;
        if kind.is_dir() {
            add_tree(files, &key, &path)?;
        } else if kind.is_file() {
            let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            files.insert(key, bytes);
        } else {
            return Err(format!("{} is neither a file nor a folder (links are not packaged)", path.display()));
        }
    }
    Ok(())
}

/// A reproducible zip of `files`: in the map's (sorted) order, deflated, regular files only, mode 0644,
/// a fixed timestamp (1980-01-01 00:00, the zip epoch) and Unix as the creating system.
#[cfg(feature = "package")]
pub fn zip_bytes(files: &BTreeMap<String, Vec<u8>>) -> Result<Vec<u8>, String> {
    use std::io::Write as _;
    use zip::write::SimpleFileOptions;
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(9))
        .last_modified_time(zip::DateTime::default())
        .system(zip::System::Unix)
        .unix_permissions(0o644);
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, bytes) in files {
        zip.start_file(name.as_str(), options).map_err(|e| format!("zip entry {name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("zip entry {name}: {e}"))?;
    }
    Ok(zip.finish().map_err(|e| format!("zip: {e}"))?.into_inner())
}

/// `fmu-package [--lib PATH] [--binary PLATFORM PATH]... --out PATH [--description PATH]`: packages `M` as an
/// FMU (`--lib`: the library of the platform this tool runs on; `--binary`: one of any platform), refusing when
/// the committed description (default [`DEFAULT_DESCRIPTION_PATH`]) differs from the generated one.
/// Prints the FMU's absolute path.
#[cfg(feature = "package")]
pub fn package_main<M: Model>() -> ExitCode {
    const P: &str = "fmu-package";
    const USAGE: &str =
        "usage: fmu-package [--fmi3] [--lib PATH] [--binary PLATFORM PATH]... [--resources DIR] [--documentation DIR]\n\
        \x20      --out PATH [--description PATH]\n\
        Writes the FMU (modelDescription.xml generated from the variable table, the shared library\n\
        PATH as binaries/<platform>/<modelIdentifier>.<ext>, documentation/index.html) to --out.\n\
        --lib is the library of the platform this tool runs on; --binary PLATFORM PATH adds one of another\n\
        (linux64, win64, darwin64, linux32, win32, darwin32, aarch64-linux); give at least one.\n\
        --fmi3: an FMI 3.0 FMU (the 3.0 description, default modelDescription/fmi3/modelDescription.xml;\n\
        platforms as FMI 3.0 tuples: x86_64-linux, x86_64-windows, aarch64-linux, x86_64-darwin, ...).\n\
        --resources DIR: the files under DIR go into the FMU's resources/ folder.\n\
        --documentation DIR: the Markdown pages under DIR, rendered, are documentation/ (DIR/index.md its\n\
        index.html, linking variables.md), the generated variable list documentation/variables.html.\n\
        Refuses when the committed description (default modelDescription/modelDescription.xml) is out of date.";
    let mut lib: Option<PathBuf> = None;
    let mut out: Option<PathBuf> = None;
    let mut resources: Option<PathBuf> = None;
    let mut documentation: Option<PathBuf> = None;
    let mut description: Option<PathBuf> = None;
    let mut standard = Standard::Fmi2;
    let mut binaries: Vec<(String, PathBuf)> = Vec::new();
    let mut args = std::env::args_os().skip(1);
    while let Some(arg) = args.next() {
        let slot = match arg.to_str() {
            Some("-h" | "--help") => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            Some("--fmi3") => {
                standard = Standard::Fmi3;
                continue;
            }
            Some("--lib") => &mut lib,
            Some("--out") => &mut out,
            Some("--resources") => &mut resources,
            Some("--documentation") => &mut documentation,
            Some("--description") => match args.next() {
                Some(v) => {
                    description = Some(v.into());
                    continue;
                }
                None => return fail(P, format!("--description needs a PATH\n{USAGE}")),
            },
            Some("--binary") => match (args.next().and_then(|p| p.into_string().ok()), args.next()) {
                (Some(platform), Some(path)) => {
                    binaries.push((platform, path.into()));
                    continue;
                }
                _ => return fail(P, format!("--binary needs a PLATFORM and a PATH\n{USAGE}")),
            },
            _ => return fail(P, format!("unexpected argument {}\n{USAGE}", arg.to_string_lossy())),
        };
        match args.next() {
            Some(v) => *slot = Some(v.into()),
            None => return fail(P, format!("{} needs a PATH\n{USAGE}", arg.to_string_lossy())),
        }
    }
    let Some(out) = out else {
        return fail(P, format!("--out is required\n{USAGE}"));
    };
    if let Some(lib) = lib {
        match standard.native_platform() {
            Some((native, _)) => binaries.insert(0, (native.to_owned(), lib)),
            None => return fail(P, "no FMI platform name for this target: use --binary PLATFORM PATH"),
        }
    }
    if binaries.is_empty() {
        return fail(P, format!("give --lib or --binary\n{USAGE}"));
    }

    let description = description.unwrap_or_else(|| standard.default_path().into());
    if let Err(e) = check_file_for::<M>(standard, &description) {
        return fail(P, format!("refusing to package: {e}"));
    }
    let mut libraries = Vec::new();
    for (platform, path) in &binaries {
        match std::fs::read(path) {
            Ok(b) => libraries.push((platform.as_str(), b)),
            Err(e) => return fail(P, format!("cannot read the {platform} shared library {}: {e}", path.display())),
        }
    }
    let libraries: Vec<(&str, &[u8])> = libraries.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    let entries = fmu_entries_with::<M>(standard, &libraries)
        .and_then(|mut files| match &resources {
            Some(dir) => add_tree(&mut files, "resources", dir).map(|()| files),
            None => Ok(files),
        })
        .and_then(|mut files| match &documentation {
            Some(dir) => add_documentation(&mut files, dir).map(|()| files),
            None => Ok(files),
        });
    let bytes = match entries.and_then(|files| zip_bytes(&files)) {
        Ok(b) => b,
        Err(e) => return fail(P, e),
    };
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        if let Err(e) = std::fs::create_dir_all(dir) {
            return fail(P, format!("cannot create {}: {e}", dir.display()));
        }
    }
    // Write next to the target and rename, so a failed run never leaves a half-written FMU.
    let mut tmp = out.clone().into_os_string();
    tmp.push(".partial");
    let tmp = PathBuf::from(tmp);
    if let Err(e) = std::fs::write(&tmp, &bytes).and_then(|()| std::fs::rename(&tmp, &out)) {
        let _ = std::fs::remove_file(&tmp);
        return fail(P, format!("cannot write {}: {e}", out.display()));
    }
    match std::fs::canonicalize(&out) {
        Ok(abs) => println!("{}", abs.display()),
        Err(_) => println!("{}", out.display()),
    }
    ExitCode::SUCCESS
}
