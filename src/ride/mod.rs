//! The physics: a 5-DOF half vehicle on a random road. Plain Rust, SI units, no FMI types.
pub mod comfort;
mod error;
pub mod road;
pub mod spectrum;
pub use error::InvalidParameter;
mod discretize;
mod half_car;
mod mode;
mod output_matrix;
pub use mode::{AxleMode, Boundary, DamperRegion, Event, EventKind, Mode, StopState, Watch};
mod params;

pub use discretize::{
    augmented, augmented_affine, clear_shared_discretizations, set_shared_discretization_limit, shared_discretizations,
    Augmented, AugmentedAffine, Discrete, DiscreteCache, NA, NA1, SHARED_DISCRETE_LIMIT,
};
pub use half_car::{
    dof, suspension_row, Input, InputMatrix, Matrices, OutputMap, OutputMatrix, Outputs, Quantity, State, StateMatrix,
    StateSpace, NQ, NU, NX, N_WE, N_WK, OSC_COS, OSC_SIN, WE0, WK0,
};
pub use params::{
    rule_named, DamperCurve, EngineParams, LimitParams, Rule, TireParams, VehicleParams, GRAVITY,
    MAX_ENGINE_FREQUENCY_HZ, RULES,
};
mod ramp;
mod run_statistics;
mod shared_lru;
mod signal;
mod simulation;
pub mod tyre;
pub use shared_lru::StoreStats;

/// Gives the memory of the process-wide stores (road segments, tyre envelopes and tangent tables,
/// discretisations) back, entries and maps, for the library's unload, when nothing will read them again; an instance
/// still holding a value keeps it. Never blocks and never panics; `false` if a store was held by another thread and
/// left as it was.
pub fn release_shared_stores() -> bool {
    let segments = road::release_shared_segments();
    let envelopes = road::release_shared_envelopes();
    let tables = tyre::release_shared_tables();
    let discretizations = discretize::release_shared_discretizations();
    segments && envelopes && tables && discretizations
}

pub use road::{border_from_i32, border_to_i32, CrgParams, DEFAULT_CRG_FILE, DEFAULT_FIRST_U};
pub use road::{Generator, Road, RoadClass, RoadParams, MAX_FREQUENCY_LIMIT, MAX_WAVINESS, MIN_FREQUENCY_LIMIT};
pub use run_statistics::{Figure, RunStatistics, N_STATISTICS, STATISTICS_SIGNALS};
pub use signal::Signal;
pub use simulation::{
    check_height, check_internal_step, check_speed, engine_steady_state, ComfortFigures, Simulation, StepReport,
    MAX_INTERNAL_STEP,
};
