//! The tandem cam's parameters from the tyre: its unloaded radius, the cam's shape as ratios of it, and the cams'
//! spacing as a ratio of the static contact length (docs/model/tyre.md, where the sources are).
use serde::{Deserialize, Serialize};

use super::Cam;

/// How the tyre sees the road (`tire.enveloping`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Enveloping {
    /// The tyre spring sees the road height under the wheel centre.
    PointContact = 1,
    /// The tyre spring sees the mean height of two super-elliptical cams `l_s` apart (Schmeitz 2004).
    #[default]
    TandemCam = 2,
}

impl Enveloping {
    /// From its FMI value: PointContact = 1, TandemCam = 2.
    pub fn from_i32(v: i32) -> Option<Enveloping> {
        match v {
            1 => Some(Enveloping::PointContact),
            2 => Some(Enveloping::TandemCam),
            _ => None,
        }
    }
}

/// Cam half-length over r0 (MF-Swift `ELLIPS_LENGTH`).
pub const CAM_LENGTH_RATIO: f64 = 1.0;
/// Cam half-height over r0 (MF-Swift `ELLIPS_HEIGHT`).
pub const CAM_HEIGHT_RATIO: f64 = 1.0;
/// Cam exponent (MF-Swift `ELLIPS_ORDER`).
pub const CAM_EXPONENT: f64 = 1.8;
/// Distance between the two cams over the static contact length 2a (MF-Swift `ELLIPS_SHIFT`).
pub const CAM_SPACING_RATIO: f64 = 0.8;
/// Square-root term of the contact half-length (MF 6.1 `Q_RA1`).
pub const CONTACT_LENGTH_ROOT: f64 = 0.5;
/// Linear term of the contact half-length (MF 6.1 `Q_RA2`).
pub const CONTACT_LENGTH_LINEAR: f64 = 1.0;

/// Unloaded radius r0 = rim diameter / 2 + aspect ratio · width (m; 0.317 m for a 195/65R15).
pub fn unloaded_radius(rim_diameter: f64, aspect_ratio: f64, width: f64) -> f64 {
    rim_diameter / 2.0 + aspect_ratio * width
}

/// Half the static contact length, m, of a tyre of unloaded radius `r0` (m) deflected by `rho` = load / stiffness
/// (m): `a = r0·(Q_RA2·ρ/r0 + Q_RA1·√(ρ/r0))` (Magic Formula 6.1, Besselink, Schmeitz and Pacejka 2010).
pub fn contact_half_length(r0: f64, rho: f64) -> f64 {
    let d = rho / r0;
    r0 * (CONTACT_LENGTH_LINEAR * d + CONTACT_LENGTH_ROOT * d.sqrt())
}

/// What the tandem cam of each axle is: the cam (the same for both axles: it depends on the tyre's size only),
/// each axle's static contact length 2a and cam spacing l_s (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeParams {
    pub cam: Cam,
    /// Unloaded radius r0, m.
    pub radius: f64,
    /// Static contact length 2a of one tyre, [front, rear], m.
    pub contact_length: [f64; 2],
    /// Distance l_s between the two cams, [front, rear], m.
    pub spacing: [f64; 2],
}

impl EnvelopeParams {
    /// The cams of a tyre of `radius` r0 (m) with the cam ratios, for one tyre's static load `tyre_loads` (N, per
    /// axle: half the axle's) at vertical stiffness `stiffness` (N/m, one tyre).
    pub fn new(
        radius: f64,
        [length_ratio, height_ratio, exponent, spacing_ratio]: [f64; 4],
        tyre_loads: [f64; 2],
        stiffness: f64,
    ) -> EnvelopeParams {
        let cam = Cam { a: length_ratio * radius, b: height_ratio * radius, c: exponent };
        let contact_length = tyre_loads.map(|f| 2.0 * contact_half_length(radius, f / stiffness));
        EnvelopeParams { cam, radius, contact_length, spacing: contact_length.map(|l| spacing_ratio * l) }
    }

    /// How far behind and ahead of a wheel the cams reach, m: l_s/2 + a_e for the longer spacing.
    pub fn reach(&self) -> f64 {
        self.spacing[0].max(self.spacing[1]) / 2.0 + self.cam.a
    }
}
