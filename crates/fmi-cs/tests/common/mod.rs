//! Helpers shared by the layer's integration tests (each test crate includes this module: `mod common;`).

use fmi_cs::fmi2::{Capabilities, DefaultExperiment, ModelInfo};

/// The description of a toy model named `name` (its identifier too) with `capabilities`: version "1", the experiment
/// from 0 to 1 s in steps of 0.1 s, and nothing else (no description, author, licence, units, enumeration types or
/// log categories). A toy that needs more overrides fields: `ModelInfo { description: "…", ..toy_info(…) }`.
pub const fn toy_info(name: &'static str, capabilities: Capabilities) -> ModelInfo {
    ModelInfo {
        model_name: name,
        model_identifier: name,
        description: "",
        author: "",
        version: "1",
        license: "",
        capabilities,
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
        units: &[],
        enum_types: &[],
        generation_tool: fmi_cs::description::GENERATION_TOOL,
        log_categories: &[],
    }
}
