//! FMI platform names: FMI 2.0's platform directories (`linux64`) and FMI 3.0's platform tuples
//! (`x86_64-linux`), each with its shared-library extension.

/// The FMI 2.0 platform names the packager knows (for messages).
pub(super) const PLATFORMS: &str = "linux64, win64, darwin64, linux32, win32, darwin32, aarch64-linux";

/// The FMI 3.0 platform tuples the packager knows (for messages).
pub(super) const PLATFORMS3: &str =
    "x86_64-linux, x86_64-windows, x86_64-darwin, aarch64-linux, aarch64-darwin, x86-linux, x86-windows";

/// The FMI platform directory and shared-library extension of the platform this tool was built for.
pub fn platform() -> Option<(&'static str, &'static str)> {
    if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
        Some(("linux64", "so"))
    } else if cfg!(all(target_os = "macos", target_pointer_width = "64")) {
        Some(("darwin64", "dylib"))
    } else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
        Some(("win64", "dll"))
    } else {
        None
    }
}

/// The shared-library extension of an FMI platform directory: the six FMI 2.0 names, and `aarch64-linux`
/// (FMI 2.0 has no name for 64-bit ARM Linux; this is the FMI 3.0 platform tuple, which importers that know ARM
/// look for).
pub fn platform_extension(platform: &str) -> Option<&'static str> {
    match platform {
        "linux64" | "linux32" | "aarch64-linux" => Some("so"),
        "win64" | "win32" => Some("dll"),
        "darwin64" | "darwin32" => Some("dylib"),
        _ => None,
    }
}

/// The FMI 3.0 platform tuple and shared-library extension of the platform this tool was built for.
pub fn platform3() -> Option<(&'static str, &'static str)> {
    let x86_64 = cfg!(target_arch = "x86_64");
    let aarch64 = cfg!(target_arch = "aarch64");
    if cfg!(target_os = "linux") && x86_64 {
        Some(("x86_64-linux", "so"))
    } else if cfg!(target_os = "linux") && aarch64 {
        Some(("aarch64-linux", "so"))
    } else if cfg!(target_os = "windows") && x86_64 {
        Some(("x86_64-windows", "dll"))
    } else if cfg!(target_os = "macos") && x86_64 {
        Some(("x86_64-darwin", "dylib"))
    } else if cfg!(target_os = "macos") && aarch64 {
        Some(("aarch64-darwin", "dylib"))
    } else {
        None
    }
}

/// The shared-library extension of an FMI 3.0 platform tuple (`<arch>-<sys>`, the standard's names).
pub fn platform_extension3(tuple: &str) -> Option<&'static str> {
    match tuple {
        "x86_64-linux" | "aarch64-linux" | "x86-linux" => Some("so"),
        "x86_64-windows" | "x86-windows" => Some("dll"),
        "x86_64-darwin" | "aarch64-darwin" => Some("dylib"),
        _ => None,
    }
}
