//! fmi2-cs: export a Rust model as an FMI 2.0 Co-Simulation FMU.
//!
//! [`fmi2`] is the layer an importer talks to (C types, the one unsafe boundary, the state table, statuses,
//! logging, serialized FMU states and [`export_fmi2!`]); [`description`] writes `modelDescription.xml`,
//! the HTML documentation and a Markdown variable table from the same variable table, and packages the
//! `.fmu`. A model implements [`fmi2::Model`]; the crate knows nothing else about it. See README.md.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod description;
pub mod fmi2;
