//! The contract between the generic FMI 2.0 layer and a model: the layer knows nothing else about the model.
//!
//! A model is a plain Rust value (`Default` gives the parameter defaults) plus one static table of
//! [`Variable`]s. Each row declares a variable once: its FMI metadata and the accessor functions that
//! read and write it. The layer uses the table for get/set (checking causality and variability against the
//! current state), and the description writer uses the same table for `modelDescription.xml`.

use serde::{de::DeserializeOwned, Serialize};

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Result of a model operation that fails; the message is one sentence naming the variable, the value and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub message: String,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        Self { message: message.into() }
    }

    /// "`name` = `value` is invalid: `rule`."
    pub fn invalid(name: &str, value: impl std::fmt::Display, rule: &str) -> Self {
        Self::new(format!("{name} = {value} is invalid: {rule}."))
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

pub type ModelResult<T = ()> = Result<T, ModelError>;

/// How a model reports events that are not errors (warnings, information) to the importer.
pub trait Log {
    /// A problem of the call: logged as an `fmi2Warning` message, and the call returns `fmi2Warning`.
    /// `category` is one of the names in [`ModelInfo::log_categories`] or the layer's standard ones.
    fn warning(&mut self, category: &'static str, message: &str);
    /// A fact the importer should see as a warning message, while the call still returns `fmi2OK` (an advisory
    /// about the results, not a failure of the computation).
    fn advisory(&mut self, category: &'static str, message: &str);
    fn info(&mut self, category: &'static str, message: &str);
    /// Whether an `info` message in `category` would reach the importer (so the model can skip formatting it).
    fn enabled(&self, category: &'static str) -> bool;
}

/// A [`Log`] that drops everything (tests, benches).
pub struct NoLog;

impl Log for NoLog {
    fn warning(&mut self, _: &'static str, _: &str) {}
    fn advisory(&mut self, _: &'static str, _: &str) {}
    fn info(&mut self, _: &'static str, _: &str) {}
    fn enabled(&self, _: &'static str) -> bool {
        false
    }
}

/// Accessors and type-specific metadata of one variable.
///
/// The start value written to the description is read from `M::default()` through `get`, so the model's
/// defaults are declared once, in the model. `set` is `None` for variables nobody may set
/// (outputs, calculated parameters).
pub enum Kind<M: 'static> {
    Real {
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64) -> ModelResult>,
    },
    Integer {
        min: Option<i32>,
        max: Option<i32>,
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32) -> ModelResult>,
    },
    /// Read and written through `fmi2GetInteger`/`fmi2SetInteger`; `type_name` names an [`EnumType`].
    Enumeration {
        type_name: &'static str,
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32) -> ModelResult>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool) -> ModelResult>,
    },
    /// Read and written through `fmi2GetString`/`fmi2SetString` (a value holding a NUL character cannot be read).
    String {
        get: fn(&M) -> &str,
        set: Option<fn(&mut M, &str) -> ModelResult>,
    },
    /// FMI 3.0 only (`fmi3GetBinary`/`fmi3SetBinary`): the FMI 2.0 face and its description leave it out.
    Binary {
        get: fn(&M) -> &[u8],
        set: Option<fn(&mut M, &[u8]) -> ModelResult>,
    },
}

/// One row of the variable table.
pub struct Variable<M: 'static> {
    pub name: &'static str,
    /// Unique among the variables of the same base type (Real; Integer and Enumeration; Boolean; String;
    /// Binary) and below [`FMI3_VR_STRIDE`]; FMI 3.0 numbers it [`fmi3_value_reference`].
    pub value_reference: u32,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves `initial` out of the description (the standard's default for the combination).
    pub initial: Option<Initial>,
    pub kind: Kind<M>,
    /// For outputs and calculated parameters: the names of the parameters and inputs the value depends on at
    /// initialisation (`InitialUnknowns`). `None`: depends on all of them (attribute omitted).
    pub initial_dependencies: Option<&'static [&'static str]>,
    /// For outputs: the inputs it depends on directly (an input set at a communication point changes it at
    /// that point, before any step: `ModelStructure/Outputs` `dependencies`). Empty for everything else.
    pub dependencies: &'static [&'static str],
}

/// FMI base type used for value-reference look-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    /// FMI 3.0 only.
    Binary,
}

/// FMI 3.0 value references are unique across all types, FMI 2.0's only per base type: the 3.0 face numbers a
/// variable `offset + value_reference`, the offset by base type in steps of this (and 2.0 references stay below it).
pub const FMI3_VR_STRIDE: u32 = 10_000;

impl BaseType {
    /// The offset of this base type's FMI 3.0 value references: Real 0, Integer and Enumeration 10 000,
    /// Boolean 20 000, String 30 000, Binary 40 000.
    pub const fn fmi3_offset(self) -> u32 {
        FMI3_VR_STRIDE
            * match self {
                BaseType::Real => 0,
                BaseType::Integer => 1,
                BaseType::Boolean => 2,
                BaseType::String => 3,
                BaseType::Binary => 4,
            }
    }
}

/// The FMI 3.0 value reference of the independent variable `time`, which the 3.0 face adds itself (models declare
/// no time variable): past the five base types' ranges, because models use Real value reference 0.
pub const FMI3_TIME_VALUE_REFERENCE: u32 = 5 * FMI3_VR_STRIDE;

/// The FMI 3.0 value reference of `v`.
pub fn fmi3_value_reference<M>(v: &Variable<M>) -> u32 {
    v.base_type().fmi3_offset() + v.value_reference
}

impl<M> Variable<M> {
    /// A Real variable without unit, range, `initial` or dependencies, for a model's own table (refined with
    /// [`Variable::with_unit`], [`Variable::with_initial`], [`Variable::depending_on`]), so that no model writes
    /// out the whole row for each of its Reals.
    pub const fn real(
        name: &'static str,
        value_reference: u32,
        description: &'static str,
        causality: Causality,
        variability: Variability,
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64) -> ModelResult>,
    ) -> Self {
        Variable {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial: None,
            kind: Kind::Real { unit: None, display_unit: None, min: None, max: None, get, set },
            initial_dependencies: None,
            dependencies: &[],
        }
    }

    /// The unit (and display unit) of a Real; other kinds have none and are returned unchanged.
    pub const fn with_unit(mut self, unit: &'static str, display: Option<&'static str>) -> Self {
        if let Kind::Real { unit: u, display_unit: d, .. } = &mut self.kind {
            *u = Some(unit);
            *d = display;
        }
        self
    }

    pub const fn with_initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// The inputs an output depends on directly (`ModelStructure/Outputs`).
    pub const fn depending_on(mut self, dependencies: &'static [&'static str]) -> Self {
        self.dependencies = dependencies;
        self
    }

    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Real { .. } => BaseType::Real,
            Kind::Integer { .. } | Kind::Enumeration { .. } => BaseType::Integer,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
            Kind::Binary { .. } => BaseType::Binary,
        }
    }
}

/// An SI unit with its base-unit exponents and display units (`modelDescription.xml` `UnitDefinitions`).
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i8; 8],
    /// `value_in_base_units = factor * value_in_unit` (1 for coherent SI units; 1/60 for rpm).
    pub factor: f64,
    pub display_units: &'static [DisplayUnit],
}

/// `value_in_display_unit = factor * value_in_unit + offset`.
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// An enumeration type; items are numbered by their `value`.
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumItem],
}

pub struct EnumItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// FMI capabilities of the Co-Simulation implementation (only what is implemented and tested is true).
#[derive(Clone, Copy, Debug, Default)]
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    /// FMI 3.0 `providesAdjointDerivatives`.
    pub provides_adjoint_derivatives: bool,
    /// FMI 3.0 `mightReturnEarlyFromDoStep`: the model may stop a step at an event.
    pub might_return_early_from_do_step: bool,
    /// FMI 3.0 `providesIntermediateUpdate`: every input and output is accessible in Intermediate Update Mode.
    pub provides_intermediate_update: bool,
    /// FMI 3.0 `canReturnEarlyAfterIntermediateUpdate`.
    pub can_return_early_after_intermediate_update: bool,
    /// FMI 3.0 `hasEventMode`.
    pub has_event_mode: bool,
    /// FMI 3.0 `fixedInternalStepSize` (s), where the model steps on a fixed internal grid.
    pub fixed_internal_step_size: Option<f64>,
}

impl Capabilities {
    /// What the layer gives every model: variable communication steps, and FMU states got, set and serialized
    /// (from the model's `Clone` and serde); no input interpolation, output or directional derivatives.
    pub const LAYER: Capabilities = Capabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
        provides_adjoint_derivatives: false,
        might_return_early_from_do_step: false,
        provides_intermediate_update: false,
        can_return_early_after_intermediate_update: false,
        has_event_mode: false,
        fixed_internal_step_size: None,
    };
}

/// `DefaultExperiment`.
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Static facts about a model, beside its variable table.
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    /// `generationTool`: the crate (and version) that writes the description, e.g.
    /// `concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION"))` in the model's crate.
    pub generation_tool: &'static str,
    pub capabilities: Capabilities,
    pub default_experiment: DefaultExperiment,
    pub units: &'static [Unit],
    pub enum_types: &'static [EnumType],
    /// (name, description) of the model's log categories; the layer adds its own FMI categories.
    pub log_categories: &'static [(&'static str, &'static str)],
}

/// The experiment as set by `fmi2SetupExperiment`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// What `fmi2Instantiate` was given, for the model: handed to [`Model::instantiated`] on every fresh model
/// (after `fmi2Instantiate` and after `fmi2Reset`).
#[derive(Clone, Debug, PartialEq)]
pub struct InstantiationContext {
    pub instance_name: String,
    /// The FMU's `resources/` folder, parsed from `fmuResourceLocation` by [`super::resources::resource_dir`];
    /// or why there is none (the end of a sentence, e.g. that the importer passed NULL), for the model to say
    /// when it needs a file.
    pub resource_dir: Result<std::path::PathBuf, String>,
}

/// A model the generic FMI layer can drive.
///
/// Everything the model is (parameters, state, caches) is in the value itself: the layer implements
/// `fmi2GetFMUstate` with `Clone` and serialization with serde, and runs several instances side by side.
pub trait Model: Default + Clone + Serialize + DeserializeOwned + Send + 'static {
    fn info() -> &'static ModelInfo;
    /// The GUID written into the description and checked by `fmi2Instantiate`
    /// (derived from the description's content by `crate::description::guid`).
    fn guid() -> &'static str;
    fn variables() -> &'static [Variable<Self>];

    /// Version of the model's serde encoding in serialized FMU states: bump it on any change to the fields the
    /// model serializes, so that a state saved by an older build is refused with a sentence instead of misread
    /// (the GUID follows only the variables).
    const STATE_VERSION: u32 = 1;

    /// The variable called `name` in [`Model::variables`] (for scripts, tests and benchmarks that go by name).
    fn variable_named(name: &str) -> Option<&'static Variable<Self>> {
        Self::variables().iter().find(|v| v.name == name)
    }

    /// Called by `fmi2ExitInitializationMode`: check all parameters together, build what the run needs and
    /// set the initial state at `experiment.start_time`.
    fn exit_initialization(&mut self, experiment: &Experiment, log: &mut dyn Log) -> ModelResult;

    /// Advance from the current time `current_time` (already checked by the layer against [`Model::time`])
    /// to `current_time + step` (`step > 0`, checked by the layer).
    fn do_step(&mut self, current_time: f64, step: f64, log: &mut dyn Log) -> ModelResult;

    /// Current simulation time (the last communication point reached).
    fn time(&self) -> f64;

    /// Called on the fresh `M::default()` by `fmi2Instantiate` and `fmi2Reset` (before any value is set). Default:
    /// nothing; a model that reads files keeps `context.resource_dir` here.
    fn instantiated(&mut self, context: &InstantiationContext) {
        let _ = context;
    }

    /// Called after an FMU state was restored by deserialization (caches skipped by serde may be rebuilt here).
    fn after_deserialize(&mut self) -> ModelResult {
        Ok(())
    }

    /// Called by the layer before the first `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean` or `fmi2GetString`
    /// that follows any other call on the instance (decided in `Instance::call`), so that a model can evaluate all
    /// its outputs at once and answer its getters from what it stored. Default: nothing.
    ///
    /// The layer calls nothing on the model between this hook and the getters, but it is called on the instance's
    /// own model and on the directional derivative's probes only (after their knowns are set), never on a
    /// [`Model::rate_view`], a term-size view or a snapshot, and a direct Rust caller may never call it: a model
    /// that stores values must make every `&mut` path that changes what the getters read drop them, so that its
    /// getters answer the same with and without the store.
    ///
    /// `values` is how many values the first of those gets asks for (0 if its array is NULL): a host reading one
    /// or two outputs per step gains nothing from evaluating all of them, and a model may skip the work then.
    fn prepare_reads(&mut self, values: usize) {
        let _ = values;
    }

    /// `fmi2SetRealInputDerivatives` (first order): the Real input `name` changes at `rate` per second from
    /// the current communication point on, until it (or its rate) is set again. Default: not interpolated.
    fn set_input_rate(&mut self, name: &'static str, rate: f64) -> ModelResult {
        let _ = rate;
        Err(ModelError::new(format!("{name} cannot be interpolated by this model")))
    }

    /// FMI 3.0 early return: the time of the first event inside the step from the current time by `step`, where the
    /// model would have `fmi3DoStep` stop (it then steps to that time only and reports `earlyReturn`). Asked before
    /// each step only when the importer allows early return and `might_return_early_from_do_step` is true.
    /// Default: `None`, never early.
    fn early_return_time(&self, step: f64) -> Option<f64> {
        let _ = step;
        None
    }

    /// FMI 3.0 intermediate update: the model's next internal grid point after its current time and before `end`
    /// (s), where `fmi3DoStep` stops to call the importer's intermediate-update callback. A grid point within the
    /// model's own rounding of `end` is `end` itself (`None`). Asked only when `provides_intermediate_update` is
    /// true and the importer gave a callback. Default: `None`, no points inside a step.
    fn next_grid_point(&self, end: f64) -> Option<f64> {
        let _ = end;
        None
    }

    /// FMI 3.0 event mode: how many events (those [`Model::early_return_time`] would stop at) the last
    /// [`Model::do_step`] passed or stopped at; `fmi3DoStep` then sets `eventHandlingNeeded` for an importer that
    /// uses event mode. Default: 0.
    fn events_in_last_step(&self) -> usize {
        0
    }

    /// `fmi2GetRealOutputDerivatives` (first order): a model whose Real outputs read, through the table's
    /// getters, as the time derivatives of this model's outputs now. `None`: not provided.
    fn rate_view(&self) -> Option<Self> {
        None
    }

    /// For the affinity test of the directional derivative: a model whose Real outputs read, through the table's
    /// getters, as the size of what each is computed from now: the sum of the absolute values of the terms it
    /// adds up (in its unit, at least its own magnitude). An output's rounding error is a few dozen ulps of that
    /// size, however near 0 the terms cancel to. `None` (the default): each output's own magnitude.
    fn term_size_view(&self) -> Option<Self> {
        None
    }
}
