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

use super::boundary::{Callbacks, StateSlot};
use super::fmu_state::{self, FmuState, Snapshot};
use super::logger::{Logger, ModelLog};
use super::model::{BaseType, Causality, Experiment, Initial, Kind, Model, Variability, Variable};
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
    };
    if has_setter {
        Ok(())
    } else {
        Err("the model provides no setter for it")
    }
}

/// Value reference → table index, per base type, sorted for binary search.
struct VarIndex {
    real: Vec<(u32, usize)>,
    integer: Vec<(u32, usize)>,
    boolean: Vec<(u32, usize)>,
}

impl VarIndex {
    fn build<M>(variables: &[Variable<M>]) -> Result<Self, String> {
        let mut index = VarIndex { real: Vec::new(), integer: Vec::new(), boolean: Vec::new() };
        for (i, v) in variables.iter().enumerate() {
            match v.base_type() {
                BaseType::Real => index.real.push((v.value_reference, i)),
                BaseType::Integer => index.integer.push((v.value_reference, i)),
                BaseType::Boolean => index.boolean.push((v.value_reference, i)),
                BaseType::String => {}
            }
        }
        for (list, base) in
            [(&mut index.real, "Real"), (&mut index.integer, "Integer"), (&mut index.boolean, "Boolean")]
        {
            list.sort_unstable();
            if let Some(w) = list.windows(2).find(|w| w[0].0 == w[1].0) {
                return Err(format!(
                    "the model's variable table is invalid: {} and {} share the {base} value reference {}.",
                    variables[w[0].1].name, variables[w[1].1].name, w[0].0
                ));
            }
        }
        Ok(index)
    }

    fn find(&self, base: BaseType, vr: u32) -> Option<usize> {
        let list = match base {
            BaseType::Real => &self.real,
            BaseType::Integer => &self.integer,
            BaseType::Boolean => &self.boolean,
            BaseType::String => return None,
        };
        list.binary_search_by_key(&vr, |e| e.0).ok().map(|k| list[k].1)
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
    index: VarIndex,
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
            return refuse("the instance name is empty; FMI 2.0 requires at least one non-white-space character.".into());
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
        let instance = Box::new(Self {
            logger,
            state: State::Instantiated,
            model: M::default(),
            experiment: None,
            resource_location: args.resource_location,
            index,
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

    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    // -----------------------------------------------------------------------------------------------------
    // The prologue
    // -----------------------------------------------------------------------------------------------------

    /// The state-table check, the body, and the failure handling, for every FMI function.
    pub fn call(&mut self, func: Func, body: impl FnOnce(&mut Self) -> CallResult) -> Status {
        if !func.allowed_in(self.state) {
            let message = func.not_allowed_message(self.state);
            return self.fail_with(Failure::error(message));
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
            s.experiment = None;
            s.transition(Func::Reset, State::Instantiated);
            Ok(Status::Ok)
        })
    }

    // -----------------------------------------------------------------------------------------------------
    // Get and set
    // -----------------------------------------------------------------------------------------------------

    fn variable(&self, base: BaseType, vr: u32) -> Result<&'static Variable<M>, Failure> {
        match self.index.find(base, vr) {
            Some(i) => Ok(&M::variables()[i]),
            None => {
                Err(Failure::error(format!("value reference {vr} is unknown: no {} variable has it.", base_name(base))))
            }
        }
    }

    fn check_lengths(vr: &[u32], n: usize) -> Result<(), Failure> {
        // The boundary builds both slices from the same nvr; this guards direct Rust callers.
        if vr.len() != n {
            return Err(Failure::error(format!("{} value references but {n} values were passed.", vr.len())));
        }
        Ok(())
    }

    fn get_values<T>(
        &mut self,
        func: Func,
        base: BaseType,
        vr: Arg<&[u32]>,
        value: Arg<&mut [T]>,
        read: impl Fn(&Kind<M>, &M) -> Option<T>,
    ) -> Status {
        self.call(func, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            for (&r, out) in vr.iter().zip(value.iter_mut()) {
                let v = s.variable(base, r)?;
                *out = read(&v.kind, &s.model).ok_or_else(|| {
                    Failure::error(format!("{} (value reference {r}) cannot be read as {}.", v.name, base_name(base)))
                })?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [f64]>) -> Status {
        self.get_values(Func::GetReal, BaseType::Real, vr, value, |k, m| match k {
            Kind::Real { get, .. } => Some(get(m)),
            _ => None,
        })
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables).
    pub fn get_integer(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [i32]>) -> Status {
        self.get_values(Func::GetInteger, BaseType::Integer, vr, value, |k, m| match k {
            Kind::Integer { get, .. } | Kind::Enumeration { get, .. } => Some(get(m)),
            _ => None,
        })
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [fmi2Boolean]>) -> Status {
        self.get_values(Func::GetBoolean, BaseType::Boolean, vr, value, |k, m| match k {
            Kind::Boolean { get, .. } => Some(if get(m) { fmi2True } else { fmi2False }),
            _ => None,
        })
    }

    /// `fmi2GetString`: the variable table has no String variables, so every value reference is unknown.
    pub fn get_string(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [fmi2String]>) -> Status {
        self.get_values(Func::GetString, BaseType::String, vr, value, |_, _| None)
    }

    /// Checks every value reference and settability first, then sets one by one.
    fn set_values<T: Copy>(
        &mut self,
        func: Func,
        base: BaseType,
        vr: Arg<&[u32]>,
        value: Arg<&[T]>,
        write: impl Fn(&'static Variable<M>, &mut M, T) -> Result<(), Failure>,
    ) -> Status {
        self.call(func, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            let mut targets = Vec::with_capacity(vr.len());
            for &r in vr {
                let v = s.variable(base, r)?;
                check_settable(v, s.state).map_err(|rule| {
                    Failure::error(format!(
                        "{} (value reference {r}) cannot be set in state {}: {rule}.",
                        v.name, s.state
                    ))
                })?;
                targets.push(v);
            }
            for (v, &x) in targets.into_iter().zip(value) {
                write(v, &mut s.model, x)?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vr: Arg<&[u32]>, value: Arg<&[f64]>) -> Status {
        self.set_values(Func::SetReal, BaseType::Real, vr, value, |v, m, x| match &v.kind {
            Kind::Real { min, max, set: Some(set), .. } => {
                if x.is_nan() {
                    return Err(Failure::error(format!("{} = NaN is invalid: a value must be a number.", v.name)));
                }
                if let Some(lo) = min {
                    if x < *lo {
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is below its min = {lo}.",
                            v.name
                        )));
                    }
                }
                if let Some(hi) = max {
                    if x > *hi {
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is above its max = {hi}.",
                            v.name
                        )));
                    }
                }
                set(m, x).map_err(Failure::from)
            }
            _ => Err(Failure::error(format!("{} cannot be set as Real.", v.name))),
        })
    }

    /// `fmi2SetInteger` (Integer and Enumeration variables).
    pub fn set_integer(&mut self, vr: Arg<&[u32]>, value: Arg<&[i32]>) -> Status {
        self.set_values(Func::SetInteger, BaseType::Integer, vr, value, |v, m, x| match &v.kind {
            Kind::Integer { min, max, set: Some(set), .. } => {
                if let Some(lo) = min {
                    if x < *lo {
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is below its min = {lo}.",
                            v.name
                        )));
                    }
                }
                if let Some(hi) = max {
                    if x > *hi {
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is above its max = {hi}.",
                            v.name
                        )));
                    }
                }
                set(m, x).map_err(Failure::from)
            }
            Kind::Enumeration { type_name, set: Some(set), .. } => {
                if let Some(t) = M::info().enum_types.iter().find(|t| t.name == *type_name) {
                    if !t.items.iter().any(|i| i.value == x) {
                        let items: Vec<String> = t.items.iter().map(|i| format!("{}={}", i.name, i.value)).collect();
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is no item of the enumeration {type_name} ({}).",
                            v.name,
                            items.join(", ")
                        )));
                    }
                }
                set(m, x).map_err(Failure::from)
            }
            _ => Err(Failure::error(format!("{} cannot be set as Integer.", v.name))),
        })
    }

    /// `fmi2SetBoolean` (any non-zero value is true).
    pub fn set_boolean(&mut self, vr: Arg<&[u32]>, value: Arg<&[fmi2Boolean]>) -> Status {
        self.set_values(Func::SetBoolean, BaseType::Boolean, vr, value, |v, m, x| match &v.kind {
            Kind::Boolean { set: Some(set), .. } => set(m, x != fmi2False).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as Boolean.", v.name))),
        })
    }

    /// `fmi2SetString`: the variable table has no String variables, so every value reference is unknown.
    pub fn set_string(&mut self, vr: Arg<&[u32]>, value: Arg<Vec<&str>>) -> Status {
        self.call(Func::SetString, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            for &r in vr {
                s.variable(BaseType::String, r)?;
            }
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

    // -----------------------------------------------------------------------------------------------------
    // Derivatives
    // -----------------------------------------------------------------------------------------------------

    fn require(&self, on: bool, capability: &str) -> Result<(), Failure> {
        if on {
            Ok(())
        } else {
            Err(Failure::error(format!("this FMU does not support it ({capability} is false).")))
        }
    }

    fn check_order(order: i32, name: &str) -> Result<(), Failure> {
        if order == 1 {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "order {order} for {name} is not supported: only first derivatives (order 1) are."
            )))
        }
    }

    /// `fmi2SetRealInputDerivatives`: first derivatives of continuous Real inputs, used over the next steps.
    pub fn set_real_input_derivatives(&mut self, vr: Arg<&[u32]>, order: Arg<&[i32]>, value: Arg<&[f64]>) -> Status {
        self.call(Func::SetRealInputDerivatives, |s| {
            s.require(M::info().capabilities.can_interpolate_inputs, "canInterpolateInputs")?;
            let (vr, order, value) = (vr?, order?, value?);
            Self::check_lengths(vr, value.len())?;
            Self::check_lengths(vr, order.len())?;
            let mut targets = Vec::with_capacity(vr.len());
            for ((&r, &o), &x) in vr.iter().zip(order).zip(value) {
                let v = s.variable(BaseType::Real, r)?;
                if v.causality != Causality::Input || v.variability != Variability::Continuous {
                    return Err(Failure::error(format!("{} is not a continuous input: it has no input derivative.", v.name)));
                }
                Self::check_order(o, v.name)?;
                if !x.is_finite() {
                    return Err(Failure::error(format!("der({}) = {x} is invalid: it must be a finite number.", v.name)));
                }
                targets.push((v.name, x));
            }
            for (name, x) in targets {
                s.model.set_input_rate(name, x)?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetRealOutputDerivatives`: first time derivatives of Real outputs at the current time.
    pub fn get_real_output_derivatives(&mut self, vr: Arg<&[u32]>, order: Arg<&[i32]>, value: Arg<&mut [f64]>) -> Status {
        self.call(Func::GetRealOutputDerivatives, |s| {
            s.require(M::info().capabilities.max_output_derivative_order >= 1, "maxOutputDerivativeOrder > 0")?;
            let (vr, order, value) = (vr?, order?, value?);
            Self::check_lengths(vr, value.len())?;
            Self::check_lengths(vr, order.len())?;
            let view = s.model.rate_view().ok_or_else(|| Failure::error("no output derivatives are available now."))?;
            for ((&r, &o), out) in vr.iter().zip(order).zip(value.iter_mut()) {
                let v = s.variable(BaseType::Real, r)?;
                if v.causality != Causality::Output {
                    return Err(Failure::error(format!("{} is not an output: it has no output derivative.", v.name)));
                }
                Self::check_order(o, v.name)?;
                let Kind::Real { get, .. } = &v.kind else { unreachable!("a Real value reference is a Real variable") };
                *out = get(&view);
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetDirectionalDerivative`: `dvUnknown = J · dvKnown` for the Jacobian of the unknowns (outputs, or in
    /// initialization mode also calculated parameters) with respect to the knowns (inputs, or in
    /// initialization mode also parameters with initial exact).
    ///
    /// Computed exactly where the dependence is affine, which holds for every output of a linear model with
    /// respect to its inputs: the model is probed at two points along the seed (`k + t·seed`, `k + 2t·seed`)
    /// on clones; an affine map gives `y(2t) − y(0) = 2 (y(t) − y(0))` to rounding, and then
    /// `(y(t) − y(0))/t` is its exact directional derivative. A dependence that is not affine is refused
    /// with an error rather than approximated.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: Arg<&[u32]>,
        knowns: Arg<&[u32]>,
        seed: Arg<&[f64]>,
        out: Arg<&mut [f64]>,
    ) -> Status {
        self.call(Func::GetDirectionalDerivative, |s| {
            s.require(M::info().capabilities.provides_directional_derivative, "providesDirectionalDerivative")?;
            let (unknowns, knowns, seed, out) = (unknowns?, knowns?, seed?, out?);
            Self::check_lengths(knowns, seed.len())?;
            Self::check_lengths(unknowns, out.len())?;
            let init = s.state == State::InitializationMode;
            let mut readers = Vec::with_capacity(unknowns.len());
            for &r in unknowns {
                let v = s.variable(BaseType::Real, r)?;
                let ok = v.causality == Causality::Output || (init && v.causality == Causality::CalculatedParameter);
                let Kind::Real { get, .. } = &v.kind else { unreachable!("a Real value reference is a Real variable") };
                if !ok {
                    return Err(Failure::error(format!("{} is not an unknown of the Jacobian (an output{}).", v.name,
                        if init { " or calculated parameter" } else { "" })));
                }
                readers.push(*get);
            }
            let mut writers = Vec::with_capacity(knowns.len());
            for (&r, &d) in knowns.iter().zip(seed) {
                let v = s.variable(BaseType::Real, r)?;
                let ok = v.causality == Causality::Input
                    || (init && v.causality == Causality::Parameter && effective_initial(v) == Some(Initial::Exact));
                let Kind::Real { get, set: Some(set), .. } = &v.kind else {
                    return Err(Failure::error(format!("{} cannot be a known of the Jacobian: it cannot be set.", v.name)));
                };
                if !ok {
                    return Err(Failure::error(format!("{} is not a known of the Jacobian (an input{}).", v.name,
                        if init { " or exact parameter" } else { "" })));
                }
                if !d.is_finite() {
                    return Err(Failure::error(format!("the seed for {} is {d}: it must be a finite number.", v.name)));
                }
                writers.push((v.name, *get, *set, d));
            }
            if writers.iter().all(|w| w.3 == 0.0) {
                out.iter_mut().for_each(|o| *o = 0.0);
                return Ok(Status::Ok);
            }
            // Step along the seed: a thousandth of each known's scale.
            let t = writers
                .iter()
                .filter(|w| w.3 != 0.0)
                .map(|(_, get, _, d)| 1e-3 * get(&s.model).abs().max(1.0) / d.abs())
                .fold(f64::INFINITY, f64::min);
            let probe = |k: f64| -> Result<Vec<f64>, Failure> {
                let mut m = s.model.clone();
                for (name, get, set, d) in &writers {
                    let x = get(&s.model) + k * t * d;
                    set(&mut m, x).map_err(|e| Failure::error(format!("probing {name} = {x}: {e}")))?;
                }
                Ok(readers.iter().map(|get| get(&m)).collect())
            };
            let y0: Vec<f64> = readers.iter().map(|get| get(&s.model)).collect();
            let (y1, y2) = (probe(1.0)?, probe(2.0)?);
            for (i, ((a, b), c)) in y0.iter().zip(&y1).zip(&y2).enumerate() {
                let residual = (c - a - 2.0 * (b - a)).abs();
                if residual > 1e-9 * (a.abs() + b.abs() + c.abs()) {
                    let name = M::variables()[s.index.find(BaseType::Real, unknowns[i]).expect("checked")].name;
                    return Err(Failure::error(format!(
                        "{name} does not depend affinely on the knowns here, so no exact directional derivative is provided."
                    )));
                }
                out[i] = (b - a) / t;
            }
            Ok(Status::Ok)
        })
    }

    // -----------------------------------------------------------------------------------------------------
    // FMU states
    // -----------------------------------------------------------------------------------------------------

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot { state: self.state, experiment: self.experiment, model: self.model.clone() }
    }

    fn restore(&mut self, func: Func, snapshot: Snapshot<M>) {
        self.model = snapshot.model;
        self.experiment = snapshot.experiment;
        self.transition(func, snapshot.state);
    }

    /// `fmi2GetFMUstate`: a new state, or the one in the slot overwritten.
    pub fn get_fmu_state(&mut self, slot: Arg<StateSlot<'_, M>>) -> Status {
        self.call(Func::GetFMUstate, |s| {
            let mut slot = slot?;
            slot.store(FmuState::new(s.snapshot()));
            Ok(Status::Ok)
        })
    }

    /// `fmi2SetFMUstate`: restores the model, the experiment and the state-machine state.
    pub fn set_fmu_state(&mut self, state: Arg<&FmuState<M>>) -> Status {
        self.call(Func::SetFMUstate, |s| {
            let state = state?;
            s.restore(Func::SetFMUstate, state.snapshot.clone());
            Ok(Status::Ok)
        })
    }

    /// `fmi2FreeFMUstate`: frees the state and sets `*FMUstate = NULL`; an empty slot is fine.
    pub fn free_fmu_state(&mut self, slot: Arg<StateSlot<'_, M>>) -> Status {
        self.call(Func::FreeFMUstate, |_| {
            slot?.free();
            Ok(Status::Ok)
        })
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_fmu_state_size(&mut self, state: Arg<&FmuState<M>>, size: Arg<&mut usize>) -> Status {
        self.call(Func::SerializedFMUstateSize, |_| {
            let state = state?;
            let size = size?;
            *size = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?.len();
            Ok(Status::Ok)
        })
    }

    /// `fmi2SerializeFMUstate`: the buffer must hold at least `fmi2SerializedFMUstateSize` bytes.
    pub fn serialize_fmu_state(&mut self, state: Arg<&FmuState<M>>, buffer: Arg<&mut [u8]>) -> Status {
        self.call(Func::SerializeFMUstate, |_| {
            let state = state?;
            let buffer = buffer?;
            let bytes = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?;
            if buffer.len() < bytes.len() {
                return Err(Failure::error(format!(
                    "size = {} is too small: the serialized FMU state has {} bytes (see fmi2SerializedFMUstateSize).",
                    buffer.len(),
                    bytes.len()
                )));
            }
            buffer[..bytes.len()].copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }

    /// `fmi2DeSerializeFMUstate`: checks the bytes, calls [`Model::after_deserialize`], and stores the state in
    /// the slot (a new state, or the one in the slot overwritten). The instance itself is unchanged.
    pub fn deserialize_fmu_state(&mut self, bytes: Arg<&[u8]>, slot: Arg<StateSlot<'_, M>>) -> Status {
        self.call(Func::DeSerializeFMUstate, |_| {
            let bytes = bytes?;
            let mut slot = slot?;
            let mut snapshot = fmu_state::deserialize::<M>(bytes).map_err(Failure::error)?;
            snapshot.model.after_deserialize()?;
            slot.store(FmuState::new(snapshot));
            Ok(Status::Ok)
        })
    }
}
