//! An input that is held or ramped between communication points: `value + rate · (t − since)`.
//!
//! FMI Co-Simulation inputs are constant over a communication step unless the importer gives their time
//! derivatives (`fmi2SetRealInputDerivatives`, capability `canInterpolateInputs`); then they are linear.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    value: f64,
    since: f64,
    rate: f64,
    /// Lowest value the input can reach (a ramp that reaches it stays there): 0 for the speed, which
    /// does not reverse; −∞ for the others.
    floor: f64,
}

impl Ramp {
    pub fn new(value: f64, since: f64, floor: f64) -> Self {
        Self { value, since, rate: 0.0, floor }
    }

    /// Hold `value` from `t` on.
    pub fn set(&mut self, value: f64, t: f64) {
        *self = Self { value, since: t, rate: 0.0, floor: self.floor };
    }

    /// Change at `rate` per second from `t` on, starting from the value the input has at `t`.
    pub fn set_rate(&mut self, rate: f64, t: f64) {
        *self = Self { value: self.at(t), since: t, rate, floor: self.floor };
    }

    pub fn rate(&self) -> f64 {
        self.rate
    }

    pub fn at(&self, t: f64) -> f64 {
        if self.rate == 0.0 {
            self.value
        } else {
            (self.value + self.rate * (t - self.since)).max(self.floor)
        }
    }

    /// `∫ from a to b` of the input, exact for the ramp and its floor.
    pub fn integral(&self, a: f64, b: f64) -> f64 {
        let (va, vb) = (self.at(a), self.at(b));
        if self.rate >= 0.0 || vb > self.floor {
            if self.rate == 0.0 {
                return self.value * (b - a);
            }
            return 0.5 * (va + vb) * (b - a);
        }
        // Reaches the floor at ts within [a, b] (or before a).
        let ts = (self.since + (self.floor - self.value) / self.rate).clamp(a, b);
        0.5 * (va + self.floor) * (ts - a) + self.floor * (b - ts)
    }
}
