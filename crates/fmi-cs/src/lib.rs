//! fmi-cs: export a Rust model as an FMI 2.0 and an FMI 3.0 Co-Simulation FMU from one table.
//!
//! [`fmi2`] is the layer an importer talks to (C types, the one unsafe boundary, the state table, statuses,
//! logging, serialized FMU states and [`export_fmi2!`]); [`description`] writes `modelDescription.xml`,
//! the HTML documentation and a Markdown variable table from the same variable table, and packages the
//! `.fmu`. [`fmi3`] is the FMI 3.0 face of the same model ([`export_fmi3!`]), sharing the 2.0 face's value
//! index, rules, FMU states, logger and pointer helpers. A model implements [`fmi2::Model`]; the crate knows
//! nothing else about it. See README.md.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod description;
pub mod fmi2;
pub mod fmi3;
