//! The tandem cam's w along a whole OpenCRG track, in the track's own u, made once per track and cam
//! ([`super::envelope_store`]): the wheels then only read it.
//!
//! Beyond the data the border mode makes the road periodic (Repeat: the data's length, Reflect: twice it), so w
//! is too and one period of it is all there is; or flat (Keep, Zero), so w is the flat height from two cam lengths
//! beyond the data on (the cam then rests on the flat road alone). Made in blocks of
//! [`BLOCK`](super::enveloped::BLOCK) m, each from the profile within a cam's length around it. Each axle's q_eff
//! is then made from it ([`TrackProfile::effective`]).
use crg::BorderMode;

use super::enveloped::BLOCK;
use super::opencrg::OpenCrg;
use super::track_effective::TrackProfile;
use crate::ride::tyre::{cam_envelope, Cam, Vertex};

/// w of the cam on the track of `road`, over one period or over the data and two cam lengths either side.
pub(super) fn track_envelope(road: &OpenCrg, cam: &Cam) -> TrackProfile {
    let (track, border, _) = road.track();
    let (u0, u1) = track.u_range();
    let length = u1 - u0;
    let heights = track.heights();
    let margin = 2.0 * cam.a;
    let (lo, hi, period, outside) = match border {
        BorderMode::Repeat if length > 0.0 => (u0, u1, Some(length), [f64::NAN; 2]),
        BorderMode::Reflect if length > 0.0 => (u0, u0 + 2.0 * length, Some(2.0 * length), [f64::NAN; 2]),
        BorderMode::Zero => (u0 - margin, u1 + margin, None, [0.0; 2]),
        _ => (u0 - margin, u1 + margin, None, [heights[0], heights[heights.len() - 1]]),
    };
    // The profile's vertices reach a cam's length and two increments beyond each block.
    let reach = cam.a + 2.0 * track.increment();
    let blocks = ((hi - lo) / BLOCK).ceil().max(1.0) as usize;
    let mut points: Vec<Vertex> = Vec::new();
    for j in 0..blocks {
        let y0 = lo + j as f64 * BLOCK;
        let y1 = if j + 1 == blocks { hi } else { lo + (j + 1) as f64 * BLOCK };
        let profile = road.vertices(y0 - reach, y1 + reach);
        let w = cam_envelope(&profile, y0, y1, cam);
        // Each block starts where the one before ends: one point there.
        let skip = usize::from(points.last().zip(w.first()).is_some_and(|(p, q)| p.0 == q.0));
        points.extend_from_slice(&w[skip..]);
    }
    debug_assert_eq!(points.first().map(|p| p.0), Some(lo));
    TrackProfile::new(&points, period, outside)
}
