//! A generic FMI 2.0 Co-Simulation layer. It knows no vehicle: it drives any [`Model`].
//!
//! - [`types`]: `#[repr(C)]` mirrors of the FMI 2.0 C types.
//! - [`boundary`]: the only raw-pointer code and `catch_unwind`.
//! - [`exports`]: every `fmi2*` function, generic over the model, and [`export_fmi2!`](crate::export_fmi2).
//! - [`instance`]: the safe [`Instance`]: lifecycle, time bookkeeping, get/set, FMU states.
//! - [`state_table`]: the Co-Simulation state machine, checked in one place.
//! - [`status`], [`logger`], [`fmu_state`]: ordered statuses, %-safe logging, serialized FMU states.
//! - [`resources`]: `fmuResourceLocation` (a file URI, a path or NULL) to the FMU's `resources/` folder.
//!
//! Memory: the layer allocates with Rust's allocator, not with the importer's `allocateMemory`/`freeMemory`
//! (FMI 2.0 asks FMUs to use them; NULL callbacks are therefore fine). There are no globals: every instance
//! is independent, and `Instance<M>` is `Send`.
mod model;
pub use model::*;

pub mod boundary;
mod export_macro;
pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod logger;
pub mod resources;
pub mod state_table;
pub mod status;
pub mod types;

pub use fmu_state::{FmuState, Snapshot};
pub use instance::{time_tolerance, Instance};
pub use logger::STANDARD_LOG_CATEGORIES;
pub use state_table::{Func, State};
pub use status::{Failure, Status};
