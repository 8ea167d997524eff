//! The linear modes of docs/model/contact.md: per axle, the tyre on or off the road and the suspension free, on its bump stop or
//! on its rebound stop, and its damper on one piece of its curve (docs/model/dampers.md). Each mode is one affine system
//! `ẋ = A x + B u + Bw u̇ + c`.

use serde::{Deserialize, Serialize};

/// Where an axle's suspension is relative to its stops.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum StopState {
    /// Between the stops.
    #[default]
    Free,
    /// Beyond the bump travel: the bump stop is compressed.
    Bump,
    /// Beyond the rebound travel: the rebound stop is compressed.
    Rebound,
}

/// The piece of the damper curve an axle is on (docs/model/dampers.md). Where the curve does not bend, neighbouring pieces are one
/// line and the run stays on the first: with r = 1, `CompressionLow` reaches down to −vk (then `ReboundHigh`); with
/// h = 1 the low pieces extend without end; with both, `CompressionLow` is the whole line.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum DamperRegion {
    /// 0 ≤ v ≤ vk (and the whole line where the curve does not bend): F = c·v.
    #[default]
    CompressionLow,
    /// v > vk: F = c·vk + c·h·(v − vk).
    CompressionHigh,
    /// −vk ≤ v < 0: F = c·r·v.
    ReboundLow,
    /// v < −vk: F = −c·r·vk + c·r·h·(v + vk).
    ReboundHigh,
}

impl DamperRegion {
    /// `(slope factor, force at v = 0 of the piece's line / (c·vk))`: F = c·(slope·v + offset·vk).
    pub fn line(self, r: f64, h: f64) -> (f64, f64) {
        match self {
            DamperRegion::CompressionLow => (1.0, 0.0),
            DamperRegion::CompressionHigh => (h, 1.0 - h),
            DamperRegion::ReboundLow => (r, 0.0),
            DamperRegion::ReboundHigh => (r * h, -r * (1.0 - h)),
        }
    }
}

/// The mode of one axle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct AxleMode {
    /// The tyre has left the road.
    pub airborne: bool,
    pub stop: StopState,
    pub damper: DamperRegion,
}

/// The mode of the vehicle: one [`AxleMode`] per axle (front, rear).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Mode {
    pub axles: [AxleMode; 2],
}

impl Mode {
    /// Both tyres on the road, both suspensions free: the linear model of docs/model/vehicle.md.
    pub const BASE: Mode =
        Mode { axles: [AxleMode { airborne: false, stop: StopState::Free, damper: DamperRegion::CompressionLow }; 2] };
    /// Modes per axle: 2 tyre × 3 stop × 4 damper states.
    pub const PER_AXLE: usize = 24;
    /// Number of modes: 24² = 576.
    pub const COUNT: usize = Self::PER_AXLE * Self::PER_AXLE;

    /// A dense index in `0..COUNT` (0 for [`Mode::BASE`]).
    pub fn index(&self) -> usize {
        let axle = |a: &AxleMode| usize::from(a.airborne) + 2 * a.stop as usize + 6 * a.damper as usize;
        axle(&self.axles[0]) + Self::PER_AXLE * axle(&self.axles[1])
    }

    pub fn is_base(&self) -> bool {
        *self == Mode::BASE
    }
}

/// One boundary a mode can cross, per axle: the tyre's contact, the bump stop's, the rebound stop's, and the damper
/// curve's bends at v = 0, v = +vk and v = −vk (docs/model/dampers.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Boundary {
    Tyre,
    Bump,
    Rebound,
    DamperZero,
    CompressionKnee,
    ReboundKnee,
}

/// A boundary of one axle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Watch {
    /// 0 front, 1 rear.
    pub axle: usize,
    pub boundary: Boundary,
}

/// A physical event located inside a step (a damper moving to another piece of its curve is counted, not listed:
/// with r ≠ 1 it happens every half engine period).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// Time of the switch, s.
    pub time: f64,
    /// 0 front, 1 rear.
    pub axle: usize,
    pub kind: EventKind,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventKind {
    /// The tyre left the road.
    LiftOff,
    /// The tyre touched the road again after `airborne` s in the air.
    Landing { airborne: f64 },
    /// The suspension reached its bump (true) or rebound (false) stop.
    StopContact { bump: bool },
    /// The suspension left its bump (true) or rebound (false) stop.
    StopRelease { bump: bool },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_are_dense_and_unique() {
        let mut seen = [false; Mode::COUNT];
        let regions = [
            DamperRegion::CompressionLow,
            DamperRegion::CompressionHigh,
            DamperRegion::ReboundLow,
            DamperRegion::ReboundHigh,
        ];
        for f in 0..Mode::PER_AXLE {
            for r in 0..Mode::PER_AXLE {
                let axle = |k: usize| AxleMode {
                    airborne: k % 2 == 1,
                    stop: [StopState::Free, StopState::Bump, StopState::Rebound][(k / 2) % 3],
                    damper: regions[k / 6],
                };
                let m = Mode { axles: [axle(f), axle(r)] };
                assert!(!seen[m.index()]);
                seen[m.index()] = true;
            }
        }
        assert!(seen.iter().all(|s| *s));
        assert_eq!(Mode::BASE.index(), 0);
    }
}
