//! The OpenCRG source (`profile.source = OpenCRG`): one wheel track of a CRG surface, read by the `crg` crate
//! (VehicleRide's reader), with VehicleRide's `road.crg.*` rules: the file is an absolute path, a `file:` URI or a
//! name in the FMU's resources/; the track lies at lateral position `crg.v`; distance 0 is at u = `crg.uStart`
//! (unset: the data's first u); beyond the data in u, `crg.borderMode`.

use std::path::{Path, PathBuf};

use crg::{BorderMode, Keep, Track};
use fmi_cs::fmi2::{resources, ModelError, ModelResult};
use serde::{Deserialize, Serialize};

/// The Belgian block, in this FMU's resources/ (packed there by fmu-build from the repository's resources/).
pub const DEFAULT_CRG_FILE: &str = "opencrg/belgian_block.crg";

/// First u of the shipped Belgian block, m: what `crg.uStart` reads before a file is read.
pub const DEFAULT_FIRST_U: f64 = 730.0;

/// The CRG files in this FMU's resources/, numbered from 1 by `crg.fileIndex` in this order.
pub const SHIPPED_CRG_FILES: &[&str] = &[DEFAULT_CRG_FILE];

/// `crg.borderMode` from its FMI value, VehicleRide's `road.crg.borderMode` numbering: Keep = 1, Repeat = 2,
/// Reflect = 3, Zero = 4.
pub fn border_from_i32(v: i32) -> Option<BorderMode> {
    Some(match v {
        1 => BorderMode::Keep,
        2 => BorderMode::Repeat,
        3 => BorderMode::Reflect,
        4 => BorderMode::Zero,
        _ => return None,
    })
}

/// The FMI value of a border mode (inverse of [`border_from_i32`]).
pub fn border_to_i32(b: BorderMode) -> i32 {
    match b {
        BorderMode::Keep => 1,
        BorderMode::Repeat => 2,
        BorderMode::Reflect => 3,
        BorderMode::Zero => 4,
    }
}

/// The `crg.*` parameters and, once read, the track they select.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CrgSource {
    /// `crg.file`; "" stands for [`DEFAULT_CRG_FILE`], as VehicleRide's `road.crg.file = ""` does.
    pub file: String,
    /// `crg.v`, m, left +.
    pub v: f64,
    /// `crg.uStart`, m; NaN (the default, never settable) = the data's first u.
    pub u_start: f64,
    /// `crg.borderMode`.
    pub border: BorderMode,
    /// The heights along the track, read at fmi2ExitInitializationMode; `None` until then and after any change.
    pub track: Option<Track>,
}

impl Default for CrgSource {
    fn default() -> Self {
        CrgSource {
            file: DEFAULT_CRG_FILE.to_owned(),
            v: 0.0,
            u_start: f64::NAN,
            border: BorderMode::Keep,
            track: None,
        }
    }
}

impl CrgSource {
    /// Reads the track at `v` from the file `crg.file` names and checks `u_start` against the data; the error is
    /// one sentence naming the variable and the file.
    pub fn load(&mut self, resource_dir: &Result<PathBuf, String>) -> ModelResult {
        let path = resolve(resource_dir, &self.file)?;
        self.track = Some(read_track(&path, self.v, self.u_start)?);
        Ok(())
    }

    /// u at distance 0, m: `crg.uStart` if set, else the data's first u (before a file is read, the Belgian
    /// block's).
    pub fn start_u(&self) -> f64 {
        match (&self.track, self.u_start.is_nan()) {
            (_, false) => self.u_start,
            (Some(t), true) => t.u_range().0,
            (None, true) => DEFAULT_FIRST_U,
        }
    }

    /// z(uStart + distance, v), m: VehicleRide's OpenCRG road under its front wheel, operation for operation.
    pub fn height(&self, distance: f64) -> Option<f64> {
        let start = self.start_u();
        self.track.as_ref().map(|t| t.height(start + distance, self.border))
    }

    /// The distances of the data's first and last cross sections, m.
    pub fn span(&self) -> Option<(f64, f64)> {
        let (u0, u1) = self.track.as_ref()?.u_range();
        Some((u0 - self.start_u(), u1 - self.start_u()))
    }
}

/// The track at `v` of the CRG file at `path`, with `u_start` (NaN: unset) inside its data.
fn read_track(path: &Path, v: f64, u_start: f64) -> ModelResult<Track> {
    let surface = crg::read_path(path, Keep::Track(v)).map_err(|e| ModelError::new(e.sentence("crg.file", "crg.v")))?;
    let track = surface.track(v).ok_or_else(|| ModelError::invalid("crg.v", v, "it lies outside the data"))?;
    let (u0, u1) = track.u_range();
    if !u_start.is_nan() && !(u0..=u1).contains(&u_start) {
        return Err(ModelError::new(format!(
            "crg.uStart = {u_start} m lies outside the data of {} (u {u0} … {u1} m).",
            path.display()
        )));
    }
    Ok(track)
}

/// The path `crg.file = name` stands for: a `file:` URI, an absolute path or a name in resources/ ("" is
/// [`DEFAULT_CRG_FILE`]). Without a resources folder (fmusim passes NULL) a name is refused with a sentence.
pub fn resolve(resource_dir: &Result<PathBuf, String>, name: &str) -> ModelResult<PathBuf> {
    if let Some(rest) = name.strip_prefix("file:") {
        return resources::resource_dir(Some(name)).map_err(|why| {
            ModelError::new(format!("crg.file = \"{}\" is not a usable file: URI: {why}.", rest.escape_debug()))
        });
    }
    let name = if name.is_empty() { DEFAULT_CRG_FILE } else { name };
    if Path::new(name).is_absolute() {
        return Ok(PathBuf::from(name));
    }
    match resource_dir {
        Ok(dir) => Ok(dir.join(name)),
        Err(why) => Err(ModelError::new(format!(
            "crg.file = \"{}\" names a file in the FMU's resources folder, but there is none: {why}; give an \
             absolute path instead.",
            name.escape_debug()
        ))),
    }
}
