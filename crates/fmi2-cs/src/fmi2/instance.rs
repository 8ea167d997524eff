//! A safe FMI 2.0 Co-Simulation instance of any [`Model`]: lifecycle, state machine, time bookkeeping,
//! get/set through the variable table, FMU states.
//!
//! Every public method that implements an FMI function goes through [`Instance::call`]: the state-table
//! check, then the body, then the failure handling (log the sentence prefixed with the function name;
//! `fmi2Error` puts the instance into state `Error`, `fmi2Fatal` into `Fatal`; `fmi2Discard` changes nothing).
//!
//! Rules this layer implements (FMI 2.0.4, Co-Simulation):
//! - `fmi2DoStep(t, h)`: `t` must equal the FMU's time [`Model::time`] within
//!   [`time_tolerance`]`(time) = 1e-9·max(1, |time|)`; `h` must be finite and `> 0`; with a stop time set by
//!   `fmi2SetupExperiment(stopTimeDefined = fmi2True)`, `t + h` must not exceed it by more than
//!   `time_tolerance(stop)`. The model then advances from `t` (the importer's value) by `h`.
//!   `noSetFMUStatePriorToCurrentPoint` is accepted and ignored.
//! - Settability (section 2.2.7 of the standard, restricted as below): outputs, calculated parameters, the
//!   independent variable and constants are never set. In `Instantiated`: inputs and variables with
//!   `initial = exact | approx`; in `InitializationMode`: inputs and variables with `initial = exact`; in
//!   `StepComplete`: inputs and `tunable` parameters. `initial` omitted means the standard's default for
//!   the causality/variability combination. Values outside a variable's `min`/`max`, NaN, and integers
//!   that are no item of an enumeration are rejected before the model's setter is called. All value
//!   references and settability rules of one call are checked before any value is set; a setter error
//!   (the model's sentence) can leave the values before it set.
//! - Values can be read in `InitializationMode` and after (not in `Instantiated`, per the state table).
//! - `fmi2SetupExperiment` not called: the experiment starts at the model's default start time, no stop
//!   time, no tolerance.

mod derivatives;
mod fmu_states;
mod get_set;

use super::boundary::{Callbacks, StateSlot};
use super::fmu_state::{self, FmuState, Snapshot};
use super::logger::{Logger, ModelLog};
use super::model::{
    BaseType, Causality, Experiment, Initial, InstantiationContext, Kind, Model, Variability, Variable,
};
use super::state_table::{Func, State};
use super::status::{Arg, CallResult, Failure, Status};
use super::types::{fmi2Boolean, fmi2False, fmi2Status, fmi2StatusKind, fmi2String, fmi2True, fmi2Type};

/// The tolerance of time comparisons: `1e-9·max(1, |t|)`.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

/// `initial` as written, or the standard's default for the causality/variability combination.
pub fn effective_initial<M>(v: &Variable<M>) -> Option<Initial> {
    v.initial.or(match (v.causality, v.variability) {
        (_, Variability::Constant) => Some(Initial::Exact),
        (Causality::Parameter, _) => Some(Initial::Exact),
        (Causality::CalculatedParameter | Causality::Output | Causality::Local, _) => Some(Initial::Calculated),
        (Causality::Input | Causality::Independent, _) => None,
    })
}

/// Whether `v` may be set in `state`; the error is the rule, as the end of a sentence.
pub fn check_settable<M>(v: &Variable<M>, state: State) -> Result<(), &'static str> {
    match v.causality {
        Causality::Output => return Err("outputs cannot be set"),
        Causality::CalculatedParameter => return Err("calculated parameters cannot be set"),
        Causality::Independent => return Err("the independent variable cannot be set"),
        _ => {}
    }
    if v.variability == Variability::Constant {
        return Err("constants cannot be set");
    }
    let input = v.causality == Causality::Input;
    let initial = effective_initial(v);
    let allowed = match state {
        State::Instantiated => {
            if input || matches!(initial, Some(Initial::Exact | Initial::Approx)) {
                Ok(())
            } else {
                Err("before initialization only inputs and variables with initial = exact or approx can be set")
            }
        }
        State::InitializationMode => {
            if input || initial == Some(Initial::Exact) {
                Ok(())
            } else {
                Err("in initialization mode only inputs and variables with initial = exact can be set")
            }
        }
        State::StepComplete => {
            if input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable) {
                Ok(())
            } else {
                Err("after initialization only inputs and tunable parameters can be set")
            }
        }
        _ => Err("no variable can be set in this state"),
    };
    allowed?;
    let has_setter = match &v.kind {
        Kind::Real { set, .. } => set.is_some(),
        Kind::Integer { set, .. } | Kind::Enumeration { set, .. } => set.is_some(),
        Kind::Boolean { set, .. } => set.is_some(),
        Kind::String { set, .. } => set.is_some(),
    };
    if has_setter {
        Ok(())
    } else {
        Err("the model provides no setter for it")
    }
}

/// Value reference → table index of one base type: a dense table indexed by the value reference when the
/// references are small (one load per look-up; FMI hosts look up every output after every step), else the
/// sorted list searched.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum VrLookup {
    /// `slots[vr]` is the table index, or [`VrLookup::NONE`].
    Dense(Vec<u32>),
    /// Sorted by value reference.
    Sorted(Vec<(u32, usize)>),
}

impl VrLookup {
    const NONE: u32 = u32::MAX;

    /// The dense table when it costs at most [`DENSE_SLOTS_PER_VARIABLE`] slots per variable (plus a small floor),
    /// else the sorted list. `sorted` is sorted and free of duplicates.
    fn new(sorted: Vec<(u32, usize)>) -> Self {
        let Some(&(max_vr, _)) = sorted.last() else { return VrLookup::Dense(Vec::new()) };
        let slots = max_vr as usize + 1;
        if slots > DENSE_FLOOR + DENSE_SLOTS_PER_VARIABLE * sorted.len()
            || sorted.iter().any(|e| e.1 >= Self::NONE as usize)
        {
            return VrLookup::Sorted(sorted);
        }
        let mut dense = vec![Self::NONE; slots];
        for (vr, i) in sorted {
            dense[vr as usize] = i as u32;
        }
        VrLookup::Dense(dense)
    }

    #[inline]
    pub(crate) fn find(&self, vr: u32) -> Option<usize> {
        match self {
            VrLookup::Dense(slots) => match slots.get(vr as usize) {
                Some(&i) if i != Self::NONE => Some(i as usize),
                _ => None,
            },
            VrLookup::Sorted(list) => list.binary_search_by_key(&vr, |e| e.0).ok().map(|k| list[k].1),
        }
    }
}

/// A dense look-up table may hold this many slots per variable, beyond [`DENSE_FLOOR`].
const DENSE_SLOTS_PER_VARIABLE: usize = 16;
const DENSE_FLOOR: usize = 1024;

/// Value reference → table index, per base type.
pub(crate) struct VarIndex {
    real: VrLookup,
    integer: VrLookup,
    boolean: VrLookup,
    string: VrLookup,
}

impl VarIndex {
    pub(crate) fn build<M>(variables: &[Variable<M>]) -> Result<Self, String> {
        let mut lists: [Vec<(u32, usize)>; 4] = Default::default();
        for (i, v) in variables.iter().enumerate() {
            lists[Self::slot(v.base_type())].push((v.value_reference, i));
        }
        for (list, base) in lists.iter_mut().zip(["Real", "Integer", "Boolean", "String"]) {
            list.sort_unstable();
            if let Some(w) = list.windows(2).find(|w| w[0].0 == w[1].0) {
                return Err(format!(
                    "the model's variable table is invalid: {} and {} share the {base} value reference {}.",
                    variables[w[0].1].name, variables[w[1].1].name, w[0].0
                ));
            }
        }
        let [real, integer, boolean, string] = lists.map(VrLookup::new);
        Ok(VarIndex { real, integer, boolean, string })
    }

    fn slot(base: BaseType) -> usize {
        match base {
            BaseType::Real => 0,
            BaseType::Integer => 1,
            BaseType::Boolean => 2,
            BaseType::String => 3,
        }
    }

    pub(crate) fn lookup(&self, base: BaseType) -> &VrLookup {
        match base {
            BaseType::Real => &self.real,
            BaseType::Integer => &self.integer,
            BaseType::Boolean => &self.boolean,
            BaseType::String => &self.string,
        }
    }

    #[inline]
    fn find(&self, base: BaseType, vr: u32) -> Option<usize> {
        self.lookup(base).find(vr)
    }
}

fn base_name(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "Real",
        BaseType::Integer => "Integer",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    }
}

/// The arguments of `fmi2Instantiate`, converted at the boundary.
pub struct InstantiateArgs<'a> {
    pub instance_name: Arg<&'a str>,
    pub fmu_type: fmi2Type,
    pub guid: Arg<&'a str>,
    pub resource_location: Option<String>,
    pub callbacks: Option<Callbacks>,
    pub visible: bool,
    pub logging_on: bool,
}

/// One FMU instance.
pub struct Instance<M: Model> {
    logger: Logger,
    state: State,
    model: M,
    experiment: Option<Experiment>,
    resource_location: Option<String>,
    context: InstantiationContext,
    index: VarIndex,
    /// [`Model::prepare_reads`] was called and no other call followed: the next `fmi2Get*` needs no new one.
    reads_prepared: bool,
    /// The C strings the last `fmi2GetString` handed out (FMI: valid until the next call on the instance).
    strings: Vec<std::ffi::CString>,
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate`: `None` (after logging the reason, when there is a logger) for a NULL instance name or
    /// GUID, a GUID other than [`Model::guid`], or an FMU type other than `fmi2CoSimulation`.
    pub fn instantiate(args: InstantiateArgs<'_>) -> Option<Box<Self>> {
        let name = args.instance_name.as_ref().map(|s| *s).unwrap_or("");
        let logger = Logger::new(args.callbacks, name, M::info().log_categories, args.logging_on);
        let refuse = |message: String| {
            logger.log_status(Status::Error, &format!("fmi2Instantiate: {message}"));
            None
        };
        if let Err(f) = &args.instance_name {
            return refuse(f.message.clone());
        }
        if name.trim().is_empty() {
            return refuse(
                "the instance name is empty; FMI 2.0 requires at least one non-white-space character.".into(),
            );
        }
        let guid = match args.guid {
            Ok(g) => g,
            Err(f) => return refuse(f.message),
        };
        if guid != M::guid() {
            return refuse(format!(
                "the GUID \"{guid}\" does not match this FMU's GUID \"{}\" (the modelDescription.xml and the binary do not belong together).",
                M::guid()
            ));
        }
        if args.fmu_type != fmi2Type::fmi2CoSimulation {
            let what = if args.fmu_type == fmi2Type::fmi2ModelExchange {
                "fmi2ModelExchange".to_owned()
            } else {
                format!("the unknown value {}", args.fmu_type.0)
            };
            return refuse(format!(
                "fmuType is {what}; {} supports fmi2CoSimulation only.",
                M::info().model_identifier
            ));
        }
        let index = match VarIndex::build(M::variables()) {
            Ok(i) => i,
            Err(message) => return refuse(message),
        };
        let _ = args.visible; // no user interface to show or hide
        let context = InstantiationContext {
            instance_name: name.to_owned(),
            resource_dir: super::resources::resource_dir(args.resource_location.as_deref()),
        };
        let mut model = M::default();
        model.instantiated(&context);
        let instance = Box::new(Self {
            logger,
            state: State::Instantiated,
            model,
            experiment: None,
            resource_location: args.resource_location,
            context,
            index,
            reads_prepared: false,
            strings: Vec::new(),
        });
        instance.event(&format!("fmi2Instantiate: instance created in state {}.", instance.state));
        Some(instance)
    }

    // -----------------------------------------------------------------------------------------------------
    // Accessors (for tests and for the bridge)
    // -----------------------------------------------------------------------------------------------------

    pub fn state(&self) -> State {
        self.state
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn experiment(&self) -> Option<&Experiment> {
        self.experiment.as_ref()
    }

    pub fn resource_location(&self) -> Option<&str> {
        self.resource_location.as_deref()
    }

    /// What the model was told at instantiation (the parsed resource folder).
    pub fn context(&self) -> &InstantiationContext {
        &self.context
    }

    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    // -----------------------------------------------------------------------------------------------------
    // The prologue
    // -----------------------------------------------------------------------------------------------------

    /// The state-table check, [`Model::prepare_reads`] before the first `fmi2Get*` after any other call, the
    /// body, and the failure handling, for every FMI function.
    pub fn call(&mut self, func: Func, body: impl FnOnce(&mut Self) -> CallResult) -> Status {
        self.call_reading(func, 0, body)
    }

    /// [`Instance::call`] for a get of `values` values: the number [`Model::prepare_reads`] is told.
    pub fn call_reading(&mut self, func: Func, values: usize, body: impl FnOnce(&mut Self) -> CallResult) -> Status {
        let reads = func.reads_values();
        if !reads {
            self.reads_prepared = false;
        }
        if !func.allowed_in(self.state) {
            let message = func.not_allowed_message(self.state);
            return self.fail_with(Failure::error(message));
        }
        if reads && !self.reads_prepared {
            self.model.prepare_reads(values);
            self.reads_prepared = true;
        }
        match body(self) {
            Ok(status) => status,
            Err(failure) => {
                let message = format!("{func}: {}", failure.message);
                self.fail_with(Failure { status: failure.status, message })
            }
        }
    }

    fn fail_with(&mut self, failure: Failure) -> Status {
        self.logger.log_status(failure.status, &failure.message);
        match failure.status {
            Status::Fatal => self.state = State::Fatal,
            Status::Error if self.state != State::Fatal => self.state = State::Error,
            _ => {}
        }
        failure.status
    }

    /// A panic (caught at the boundary) in `func`: state `Fatal`, and the message logged.
    pub fn fatal(&mut self, func: Func, panic_message: &str) {
        self.state = State::Fatal;
        self.logger.log_status(
            Status::Fatal,
            &format!("{func}: internal error (panic): {panic_message}; the instance can only be freed."),
        );
    }

    fn event(&self, message: &str) {
        self.logger.log(Status::Ok, "logEvents", message);
    }

    fn transition(&mut self, func: Func, to: State) {
        let from = self.state;
        self.state = to;
        if from != to {
            self.event(&format!("{func}: {from} -> {to}."));
        }
    }

    pub(crate) fn log_free(&self) {
        self.event("fmi2FreeInstance: instance freed.");
    }

    // -----------------------------------------------------------------------------------------------------
    // Common functions
    // -----------------------------------------------------------------------------------------------------

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: Arg<Vec<&str>>) -> Status {
        self.call(Func::SetDebugLogging, |s| {
            let categories = categories?;
            s.logger.set_debug_logging(logging_on, &categories).map_err(Failure::error)?;
            Ok(Status::Ok)
        })
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Status {
        self.call(Func::SetupExperiment, |s| {
            if !start_time.is_finite() {
                return Err(Failure::error(format!("startTime = {start_time} is invalid: it must be finite.")));
            }
            if let Some(stop) = stop_time {
                if !stop.is_finite() || stop < start_time {
                    return Err(Failure::error(format!(
                        "stopTime = {stop} is invalid: it must be finite and not before startTime = {start_time}."
                    )));
                }
            }
            if let Some(tol) = tolerance {
                if !(tol.is_finite() && tol > 0.0) {
                    return Err(Failure::error(format!(
                        "tolerance = {tol} is invalid: it must be finite and positive."
                    )));
                }
            }
            s.experiment = Some(Experiment { start_time, stop_time, tolerance });
            Ok(Status::Ok)
        })
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.call(Func::EnterInitializationMode, |s| {
            if s.experiment.is_none() {
                s.experiment = Some(Experiment {
                    start_time: M::info().default_experiment.start_time,
                    stop_time: None,
                    tolerance: None,
                });
            }
            s.transition(Func::EnterInitializationMode, State::InitializationMode);
            Ok(Status::Ok)
        })
    }

    /// `fmi2ExitInitializationMode`: [`Model::exit_initialization`], then `StepComplete`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        self.call(Func::ExitInitializationMode, |s| {
            let experiment = s.experiment.expect("the experiment is set on entering initialization mode");
            let mut log = ModelLog::new(&s.logger);
            s.model.exit_initialization(&experiment, &mut log)?;
            let worst = log.worst;
            s.transition(Func::ExitInitializationMode, State::StepComplete);
            Ok(worst)
        })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Status {
        self.call(Func::Terminate, |s| {
            s.transition(Func::Terminate, State::Terminated);
            Ok(Status::Ok)
        })
    }

    /// `fmi2Reset`: back to `Instantiated` with `M::default()`; name, logger and logging settings are kept.
    pub fn reset(&mut self) -> Status {
        self.call(Func::Reset, |s| {
            s.model = M::default();
            s.model.instantiated(&s.context);
            s.experiment = None;
            s.transition(Func::Reset, State::Instantiated);
            Ok(Status::Ok)
        })
    }

    // -----------------------------------------------------------------------------------------------------
    // Stepping
    // -----------------------------------------------------------------------------------------------------

    /// `fmi2DoStep` (rules in the module docs).
    pub fn do_step(&mut self, current_time: f64, step: f64, _no_set_fmu_state_prior: bool) -> Status {
        self.call(Func::DoStep, |s| {
            let time = s.model.time();
            if !current_time.is_finite() {
                return Err(Failure::error(format!(
                    "currentCommunicationPoint = {current_time} is invalid: it must be finite."
                )));
            }
            if !(step.is_finite() && step > 0.0) {
                return Err(Failure::error(format!(
                    "communicationStepSize = {step} is invalid: it must be finite and greater than 0."
                )));
            }
            let tol = time_tolerance(time);
            if (current_time - time).abs() > tol {
                return Err(Failure::error(format!(
                    "currentCommunicationPoint = {current_time} is invalid: it must equal the FMU's current time {time} (within {tol:e})."
                )));
            }
            if let Some(stop) = s.experiment.and_then(|e| e.stop_time) {
                let end = current_time + step;
                if end > stop + time_tolerance(stop) {
                    return Err(Failure::error(format!(
                        "communicationStepSize = {step} is invalid: the step from {current_time} ends at {end}, after the stop time {stop} set by fmi2SetupExperiment."
                    )));
                }
            }
            let mut log = ModelLog::new(&s.logger);
            s.model.do_step(current_time, step, &mut log)?;
            Ok(log.worst)
        })
    }

    /// `fmi2CancelStep`: never allowed (steps are synchronous, the instance is never in `StepInProgress`).
    pub fn cancel_step(&mut self) -> Status {
        self.call(Func::CancelStep, |_| {
            Err(Failure::error("there is no asynchronous step to cancel (fmi2DoStep never returns fmi2Pending)."))
        })
    }

    /// `fmi2GetStatus`: `fmi2DoStepStatus` and `fmi2PendingStatus` only make sense after `fmi2Pending`,
    /// which this FMU never returns: `fmi2Discard`.
    pub fn get_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2Status>) -> Status {
        self.call(Func::GetStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetStatus", kind))
        })
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the FMU's current time; other kinds `fmi2Discard`.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut f64>) -> Status {
        self.call(Func::GetRealStatus, |s| {
            let value = value?;
            if kind == fmi2StatusKind::fmi2LastSuccessfulTime {
                *value = s.model.time();
                Ok(Status::Ok)
            } else {
                Err(Self::unsupported_status_kind("fmi2GetRealStatus", kind))
            }
        })
    }

    /// `fmi2GetIntegerStatus`: no integer status kind is defined, `fmi2Discard`.
    pub fn get_integer_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut i32>) -> Status {
        self.call(Func::GetIntegerStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetIntegerStatus", kind))
        })
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated` is `fmi2False` (the layer's models never ask to stop the
    /// simulation; a step that cannot be done returns `fmi2Error`); other kinds `fmi2Discard`.
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2Boolean>) -> Status {
        self.call(Func::GetBooleanStatus, |_| {
            let value = value?;
            if kind == fmi2StatusKind::fmi2Terminated {
                *value = fmi2False;
                Ok(Status::Ok)
            } else {
                Err(Self::unsupported_status_kind("fmi2GetBooleanStatus", kind))
            }
        })
    }

    /// `fmi2GetStringStatus`: `fmi2PendingStatus` only makes sense after `fmi2Pending`: `fmi2Discard`.
    pub fn get_string_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2String>) -> Status {
        self.call(Func::GetStringStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetStringStatus", kind))
        })
    }

    fn unsupported_status_kind(func: &str, kind: fmi2StatusKind) -> Failure {
        let name = match kind {
            fmi2StatusKind::fmi2DoStepStatus => "fmi2DoStepStatus",
            fmi2StatusKind::fmi2PendingStatus => "fmi2PendingStatus",
            fmi2StatusKind::fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
            fmi2StatusKind::fmi2Terminated => "fmi2Terminated",
            _ => return Failure::discard(format!("the status kind {} is unknown.", kind.0)),
        };
        Failure::discard(format!(
            "the status kind {name} is not provided by {func}: fmi2DoStep never returns fmi2Pending, so there is no pending step to report on."
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variable(base: BaseType, vr: u32) -> Variable<()> {
        let real = Variable::real("v", vr, "", Causality::Local, Variability::Continuous, |_| 0.0, None);
        let kind = match base {
            BaseType::Real => return real,
            BaseType::Integer => Kind::Integer { min: None, max: None, get: |_| 0, set: None },
            BaseType::Boolean => Kind::Boolean { get: |_| false, set: None },
            BaseType::String => Kind::String { get: |_| "", set: None },
        };
        Variable { kind, ..real }
    }

    /// The look-up as it was: binary search of the sorted list.
    fn searched(sorted: &[(u32, usize)], vr: u32) -> Option<usize> {
        sorted.binary_search_by_key(&vr, |e| e.0).ok().map(|k| sorted[k].1)
    }

    /// Dense tables for small value references, the sorted search for sparse huge ones; either way every declared
    /// value reference of every base type, its neighbours, everything up to past the largest and `u32::MAX` give
    /// the answer of the binary search.
    #[test]
    fn the_look_up_table_answers_as_the_binary_search() {
        let sets: [&[u32]; 6] = [
            &[],
            &[0],
            &[1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 100, 101, 137],
            &[7, 4, 9, 1000, 2],
            &[3, 1 << 20, u32::MAX - 1],
            &[u32::MAX],
        ];
        let bases = [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String];
        for (k, set) in sets.iter().enumerate() {
            // Each base type gets the set shifted by its position (wrapping), so the four lists differ.
            let table: Vec<Variable<()>> = bases
                .iter()
                .enumerate()
                .flat_map(|(b, &base)| set.iter().map(move |&vr| variable(base, vr.wrapping_add(b as u32))))
                .collect();
            let index = VarIndex::build(&table).expect("no duplicates");
            for base in bases {
                let mut sorted: Vec<(u32, usize)> = table
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.base_type() == base)
                    .map(|(i, v)| (v.value_reference, i))
                    .collect();
                sorted.sort_unstable();
                let dense = matches!(index.lookup(base), VrLookup::Dense(_));
                let small = sorted.last().is_none_or(|e| e.0 < 1 << 16);
                assert_eq!(dense, small, "set {k}, {base:?}: dense tables for small value references only");
                let max = sorted.last().map_or(0, |e| e.0);
                let probes = sorted
                    .iter()
                    .flat_map(|e| [e.0.wrapping_sub(1), e.0, e.0.wrapping_add(1)])
                    .chain((0..=max.min(5000)).chain([max.saturating_add(1), 1 << 16, u32::MAX - 1, u32::MAX]));
                for vr in probes {
                    assert_eq!(index.find(base, vr), searched(&sorted, vr), "set {k}, {base:?}, value reference {vr}");
                }
            }
        }
    }

    #[test]
    fn a_shared_value_reference_is_refused() {
        let table = [variable(BaseType::Real, 4), variable(BaseType::Integer, 4), variable(BaseType::Real, 4)];
        let message = VarIndex::build(&table).err().expect("a duplicate");
        assert!(message.contains("share the Real value reference 4"), "{message}");
    }
}
