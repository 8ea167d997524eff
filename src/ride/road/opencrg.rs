//! OpenCRG road (`road.generator = OpenCRG`): both wheels on one track of a measured surface, at lateral position
//! `road.crg.v`, the front wheel at u = `road.crg.uStart` + distance and the rear a wheelbase behind; beyond the
//! data in u, `road.crg.borderMode`. The file is read by the `crg` crate (also RoadProfile's reader); only the
//! heights along the track are held (8 bytes per cross section), shared between clones and FMU states by an `Arc`.
use std::path::Path;
use std::sync::Arc;

use crg::{BorderMode, Cursor, Keep, Track};
use serde::{Deserialize, Serialize};

use crate::ride::InvalidParameter;

/// The file `road.crg.file = ""` stands for: in the FMU's resources/.
pub const DEFAULT_CRG_FILE: &str = "opencrg/belgian_block.crg";

/// First u of the shipped Belgian block, m: what `road.crg.uStart` reads before a file is read (its start value).
pub const DEFAULT_FIRST_U: f64 = 730.0;

/// `road.crg.borderMode` from its FMI value: Keep = 1, Repeat = 2, Reflect = 3, Zero = 4.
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

/// The OpenCRG parameters (`road.crg.*`) and, once read, the track they select.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CrgParams {
    /// `road.crg.file`: absolute path, `file:` URI or a name in resources/; "" = [`DEFAULT_CRG_FILE`].
    pub file: String,
    /// `road.crg.data` (FMI 3.0 only): the bytes of an OpenCRG file; when not empty they are read instead of `file`.
    pub data: Vec<u8>,
    /// `road.crg.v`, m, left +.
    pub v: f64,
    /// `road.crg.uStart`, m; NaN (the default, never settable) = the data set's first u.
    pub u_start: f64,
    /// `road.crg.borderMode`.
    pub border: BorderMode,
    /// The heights along the track, read at the run's start ([`CrgParams::load`]); not serialized (the run's road
    /// carries its own copy).
    #[serde(skip)]
    pub track: Option<Arc<Track>>,
}

impl Default for CrgParams {
    fn default() -> Self {
        CrgParams {
            file: String::new(),
            data: Vec::new(),
            v: 0.0,
            u_start: f64::NAN,
            border: BorderMode::Keep,
            track: None,
        }
    }
}

impl PartialEq for CrgParams {
    fn eq(&self, other: &Self) -> bool {
        let same_track = match (&self.track, &other.track) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        self.file == other.file
            && self.data == other.data
            && self.v.to_bits() == other.v.to_bits()
            && self.u_start.to_bits() == other.u_start.to_bits()
            && self.border == other.border
            && same_track
    }
}

impl CrgParams {
    /// Reads the track at `v` from the CRG file at `path` and checks `u_start` against the data; the error is one
    /// sentence naming the file (or the variable).
    pub fn load(&mut self, path: &Path) -> Result<(), String> {
        let surface = crg::read_path(path, Keep::Track(self.v));
        self.take(surface, "road.crg.file", &path.display().to_string())
    }

    /// Reads the track at `v` from the bytes of `road.crg.data` (as [`CrgParams::load`] from a file).
    pub fn load_data(&mut self) -> Result<(), String> {
        let name = format!("road.crg.data ({} bytes)", self.data.len());
        let surface = crg::read(&mut self.data.as_slice(), &name, Keep::Track(self.v));
        self.take(surface, "road.crg.data", &name)
    }

    /// Keeps the track of `surface`, read from `source` (named by the variable `variable`), after checking
    /// `road.crg.v` and `u_start` against it.
    fn take(
        &mut self,
        surface: Result<crg::Surface, crg::CrgError>,
        variable: &str,
        source: &str,
    ) -> Result<(), String> {
        let surface = surface.map_err(|e| e.sentence(variable, "road.crg.v"))?;
        let track = surface.track(self.v).ok_or_else(|| format!("road.crg.v = {} lies outside the data.", self.v))?;
        let (u0, u1) = track.u_range();
        if !self.u_start.is_nan() && !(u0..=u1).contains(&self.u_start) {
            return Err(format!(
                "road.crg.uStart = {} m lies outside the data of {source} (u {u0} … {u1} m).",
                self.u_start
            ));
        }
        self.track = Some(Arc::new(track));
        Ok(())
    }

    /// u of the front wheel at distance 0, m: `road.crg.uStart` if set, else the data's first u (before a file is
    /// read, the shipped Belgian block's, [`DEFAULT_FIRST_U`]).
    pub fn start_u(&self) -> f64 {
        match (&self.track, self.u_start.is_nan()) {
            (_, false) => self.u_start,
            (Some(t), true) => t.u_range().0,
            (None, true) => DEFAULT_FIRST_U,
        }
    }
}

/// Width (m) of the ramp that stands for a jump of the road in [`OpenCrg::vertices`].
pub const JUMP: f64 = 1e-8;

/// The road source: the track, where distance 0 is on it, the border mode, and where each wheel was last.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct OpenCrg {
    track: Arc<Track>,
    u_start: f64,
    border: BorderMode,
    /// Front and rear wheel's border periods: they only save work, so a restored state starts without them. Boxed,
    /// so that `Source` keeps its layout and the Spectral road's dispatch its three instructions.
    #[serde(skip)]
    cursors: Box<[Cursor; 2]>,
}

impl OpenCrg {
    pub fn new(p: &CrgParams) -> Result<OpenCrg, InvalidParameter> {
        let track = p.track.clone().ok_or_else(|| {
            InvalidParameter::new(
                "road.crg.file",
                format!("\"{}\"", p.file),
                "has not been read: an OpenCRG road is read at fmi2ExitInitializationMode",
            )
        })?;
        Ok(OpenCrg { u_start: p.start_u(), track, border: p.border, cursors: Default::default() })
    }

    #[inline]
    pub fn height(&self, x: f64) -> f64 {
        self.track.height(self.u_start + x, self.border)
    }

    /// [front, rear] heights, each wheel's lookup starting from its last border period (not inlined into
    /// `Road::heights_other`, whose prologue saves registers for every source; the lookups inline here).
    #[inline(never)]
    pub fn heights(&mut self, x_front: f64, x_rear: f64) -> [f64; 2] {
        let [front, rear] = &mut *self.cursors;
        [
            self.track.height_near(self.u_start + x_front, self.border, front),
            self.track.height_near(self.u_start + x_rear, self.border, rear),
        ]
    }

    /// The track and the border mode beyond its data, and the u (m) at distance 0.
    pub fn track(&self) -> (&Arc<Track>, BorderMode, f64) {
        (&self.track, self.border, self.u_start)
    }

    /// The vertices with u in `[u_lo, u_hi)` (m, the track's own u) of the piecewise-linear profile this track is
    /// (m, m): a height at every cross section, and where the border mode makes the road jump (Repeat's seams,
    /// Zero's ends) a second vertex [`JUMP`] m from the first, so the profile climbs the jump all but vertically.
    pub fn vertices(&self, u_lo: f64, u_hi: f64) -> Vec<(f64, f64)> {
        let (u0, du) = (self.track.u_range().0, self.track.increment());
        let last = self.track.heights().len() as i64 - 1;
        let [first_z, last_z] = [0, last as usize].map(|k| self.track.heights()[k]);
        let mut out = Vec::with_capacity(((u_hi - u_lo) / du) as usize + 4);
        let i0 = ((u_lo - u0) / du).ceil() as i64;
        for i in i0.. {
            let u = u0 + i as f64 * du;
            if u < u_lo {
                continue;
            }
            if u >= u_hi {
                break;
            }
            let z = self.track.height(u, self.border);
            match self.border {
                BorderMode::Repeat if last > 0 && i.rem_euclid(last) == 0 => {
                    out.push((u - JUMP, last_z));
                    out.push((u, first_z));
                }
                BorderMode::Zero if i == 0 => out.extend([(u - JUMP, 0.0), (u, z)]),
                BorderMode::Zero if i == last => out.extend([(u, z), (u + JUMP, 0.0)]),
                _ => out.push((u, z)),
            }
        }
        out
    }

    pub fn cached_samples(&self) -> usize {
        self.track.heights().len()
    }
}
