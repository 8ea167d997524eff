//! The linear modes of spec §8: per axle, the tyre on or off the road and the suspension free, on its bump stop or
//! on its rebound stop. Each mode is one affine system `ẋ = A x + B u + Bw u̇ + c`.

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

/// The mode of one axle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct AxleMode {
    /// The tyre has left the road.
    pub airborne: bool,
    pub stop: StopState,
}

/// The mode of the vehicle: one [`AxleMode`] per axle (front, rear).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Mode {
    pub axles: [AxleMode; 2],
}

impl Mode {
    /// Both tyres on the road, both suspensions free: the linear model of spec §1.
    pub const BASE: Mode = Mode { axles: [AxleMode { airborne: false, stop: StopState::Free }; 2] };
    /// Number of modes: (2 tyre × 3 stop states)² = 36.
    pub const COUNT: usize = 36;

    /// A dense index in `0..COUNT` (0 for [`Mode::BASE`]).
    pub fn index(&self) -> usize {
        let axle = |a: &AxleMode| usize::from(a.airborne) + 2 * a.stop as usize;
        axle(&self.axles[0]) + 6 * axle(&self.axles[1])
    }

    pub fn is_base(&self) -> bool {
        *self == Mode::BASE
    }
}

/// One boundary a mode can cross, per axle: the tyre's contact, the bump stop's, the rebound stop's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Boundary {
    Tyre,
    Bump,
    Rebound,
}

/// A boundary of one axle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Watch {
    /// 0 front, 1 rear.
    pub axle: usize,
    pub boundary: Boundary,
}

/// A physical event located inside a step.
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
        for f in 0..6 {
            for r in 0..6 {
                let axle = |k: usize| AxleMode {
                    airborne: k % 2 == 1,
                    stop: [StopState::Free, StopState::Bump, StopState::Rebound][k / 2],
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
