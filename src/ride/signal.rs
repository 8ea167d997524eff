//! The signals a run reports, in the order of the output matrix, and the quantity of the model each reads. Apart
//! from the run itself, so that what summarises signals (the run statistics) does not depend on the run.

use super::half_car::{dof, Quantity};

/// The signals a run reports, each a linear function of state and road input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    BodyHeave,
    BodyHeaveVelocity,
    BodyHeaveAcceleration,
    Pitch,
    PitchRate,
    PitchAcceleration,
    SeatAcceleration,
    EngineHeave,
    EngineAcceleration,
    EngineForce,
    MountTravel,
    FrontAxleHeave,
    FrontAxleAcceleration,
    RearAxleHeave,
    RearAxleAcceleration,
    FrontTravel,
    RearTravel,
    FrontTireLoad,
    RearTireLoad,
    WeightedSeat,
    WeightedPitch,
    FrontStopForce,
    RearStopForce,
    FrontDamperForce,
    RearDamperForce,
}

impl Signal {
    pub const ALL: [Signal; 25] = [
        Signal::BodyHeave,
        Signal::BodyHeaveVelocity,
        Signal::BodyHeaveAcceleration,
        Signal::Pitch,
        Signal::PitchRate,
        Signal::PitchAcceleration,
        Signal::SeatAcceleration,
        Signal::EngineHeave,
        Signal::EngineAcceleration,
        Signal::EngineForce,
        Signal::MountTravel,
        Signal::FrontAxleHeave,
        Signal::FrontAxleAcceleration,
        Signal::RearAxleHeave,
        Signal::RearAxleAcceleration,
        Signal::FrontTravel,
        Signal::RearTravel,
        Signal::FrontTireLoad,
        Signal::RearTireLoad,
        Signal::WeightedSeat,
        Signal::WeightedPitch,
        Signal::FrontStopForce,
        Signal::RearStopForce,
        Signal::FrontDamperForce,
        Signal::RearDamperForce,
    ];

    pub fn quantity(self) -> Quantity {
        use dof::*;
        use Quantity as Q;
        match self {
            Signal::BodyHeave => Q::Position(BODY),
            Signal::BodyHeaveVelocity => Q::Velocity(BODY),
            Signal::BodyHeaveAcceleration => Q::Acceleration(BODY),
            Signal::Pitch => Q::Position(PITCH),
            Signal::PitchRate => Q::Velocity(PITCH),
            Signal::PitchAcceleration => Q::Acceleration(PITCH),
            Signal::SeatAcceleration => Q::SeatAcceleration,
            Signal::EngineHeave => Q::Position(ENGINE),
            Signal::EngineAcceleration => Q::Acceleration(ENGINE),
            Signal::EngineForce => Q::EngineForce,
            Signal::MountTravel => Q::MountTravel,
            Signal::FrontAxleHeave => Q::Position(FRONT),
            Signal::FrontAxleAcceleration => Q::Acceleration(FRONT),
            Signal::RearAxleHeave => Q::Position(REAR),
            Signal::RearAxleAcceleration => Q::Acceleration(REAR),
            Signal::FrontTravel => Q::FrontTravel,
            Signal::RearTravel => Q::RearTravel,
            Signal::FrontTireLoad => Q::FrontTireLoad,
            Signal::RearTireLoad => Q::RearTireLoad,
            Signal::WeightedSeat => Q::WeightedSeat,
            Signal::WeightedPitch => Q::WeightedPitch,
            Signal::FrontStopForce => Q::FrontStopForce,
            Signal::RearStopForce => Q::RearStopForce,
            Signal::FrontDamperForce => Q::FrontDamperForce,
            Signal::RearDamperForce => Q::RearDamperForce,
        }
    }
}
