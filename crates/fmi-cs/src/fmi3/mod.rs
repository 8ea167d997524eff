//! The generic FMI 3.0 Co-Simulation face. It knows no model: it drives any [`Model`](crate::fmi2::Model) from
//! the same variable table as the 2.0 face, sharing its value index, settability and step rules, FMU states,
//! logger, statuses and the 2.0 boundary's pointer helpers.
//!
//! - [`types`]: `#[repr(C)]` mirrors of the FMI 3.0 C types.
//! - [`boundary`]: the 3.0 part of the unsafe boundary (logger callback, instances, binary arrays).
//! - [`exports`]: every `fmi3*` function, generic over the model, and [`export_fmi3!`](crate::export_fmi3).
//! - [`instance`]: the safe [`Instance`].
//! - [`state_table`]: the Co-Simulation state machine, checked in one place.
pub mod boundary;
mod export_macro;
pub mod exports;
pub mod instance;
pub mod state_table;
pub mod types;

pub use instance::{DiscreteStatesUpdate, Instance, InstantiateArgs, StepOutcome};
pub use state_table::{Func, State};

use crate::fmi2::{Causality, Kind, Variability, Variable};

/// Whether a variable has `intermediateUpdate = "true"` in a model that provides intermediate update: a
/// continuous-time (Float64, `continuous`) input or output, the only kind the standard allows.
pub fn intermediate_update<M>(v: &Variable<M>) -> bool {
    matches!(v.kind, Kind::Real { .. })
        && v.variability == Variability::Continuous
        && matches!(v.causality, Causality::Input | Causality::Output)
}
