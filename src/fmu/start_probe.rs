//! Before the run (initialisation mode) the getters answer from the simulation the run would start as. Building
//! one generates the road's first segments and the matrix exponentials (≈ 70 M instructions), so
//! [`crate::fmi2::Model::prepare_reads`] builds it once, and a getter uses it only while every input of the start
//! is what it was built from (compared on each get): it cannot answer for other parameters.

use super::RideModel;
use crate::ride::{RoadParams, Simulation, VehicleParams};

/// What [`RideModel::start`] starts from.
#[derive(Debug)]
struct StartInputs {
    vehicle: VehicleParams,
    road: RoadParams,
    /// internal step, start time, speed, height input, comfort start, speed rate, height rate (as bits: −0 ≠ +0).
    scalars: [u64; 7],
}

impl StartInputs {
    fn scalars(m: &RideModel) -> [u64; 7] {
        [m.internal_step, m.start_time, m.speed, m.height_input, m.comfort_start, m.speed_rate, m.height_rate]
            .map(f64::to_bits)
    }

    fn of(m: &RideModel) -> Self {
        Self { vehicle: m.vehicle.clone(), road: m.road.clone(), scalars: Self::scalars(m) }
    }

    fn matches(&self, m: &RideModel) -> bool {
        self.scalars == Self::scalars(m) && self.vehicle == m.vehicle && self.road == m.road
    }
}

/// The start simulation and what it was built from; cloned and serialized as nothing (a copy builds its own).
#[derive(Debug, Default)]
pub struct StartProbe(Option<Box<(StartInputs, Simulation)>>);

impl Clone for StartProbe {
    fn clone(&self) -> Self {
        Self(None)
    }
}

impl StartProbe {
    /// The start simulation of `m`, if one was built from `m`'s inputs as they are now.
    pub fn get(&self, m: &RideModel) -> Option<&Simulation> {
        self.0.as_deref().filter(|(inputs, _)| inputs.matches(m)).map(|(_, sim)| sim)
    }

    /// Builds `m`'s start simulation unless the one held is `m`'s (nothing if the start fails: the getters then
    /// answer as they do without a probe).
    pub fn prepare(m: &mut RideModel) {
        if m.probe.get(m).is_none() {
            m.probe = Self(m.start(m.start_time).ok().map(|sim| Box::new((StartInputs::of(m), sim))));
        }
    }

    /// The start simulation of `m` as the run's start, if one was built from `m`'s inputs as they are now (the
    /// getters only read it, so it is what [`RideModel::start`] would build); the probe is empty afterwards.
    pub fn take(m: &mut RideModel) -> Option<Simulation> {
        let (inputs, sim) = *m.probe.0.take()?;
        inputs.matches(m).then_some(sim)
    }
}
