//! A safe FMI 3.0 Co-Simulation instance of any [`Model`]: lifecycle, state machine, time bookkeeping, get/set
//! through the variable table, FMU states, derivatives and dependencies.
//!
//! It shares the 2.0 face's pieces rather than copying them: the value-reference index, the settability rules
//! (`check_settable`, with the 3.0 states mapped to the 2.0 ones they equal), the step rules (`check_step`),
//! FMU states and their serialization (a 3.0 state is stored as the 2.0 state it equals, so a serialized
//! state moves between the faces), the logger, statuses and the directional derivative.
//! Every public method that implements an FMI function goes through [`Instance::call`].

mod event_mode;
mod get_set;
mod queries;
mod stepping;

pub use event_mode::DiscreteStatesUpdate;

use super::boundary::UpdateCallback;
use super::state_table::{Func, State};
use crate::fmi2::instance::{check_settable, check_step, VarIndex};
use crate::fmi2::logger::{LogSink, Logger, ModelLog};
use crate::fmi2::state_table::State as State2;
use crate::fmi2::status::{Arg, CallResult, Failure, Status};
use crate::fmi2::{Experiment, InstantiationContext, Model};

/// The arguments of `fmi3InstantiateCoSimulation`, converted at the boundary.
pub struct InstantiateArgs<'a> {
    pub instance_name: Arg<&'a str>,
    pub instantiation_token: Arg<&'a str>,
    pub resource_path: Option<String>,
    pub logger: Option<Box<dyn LogSink>>,
    pub visible: bool,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    /// `requiredIntermediateVariables`: what the importer may get and set inside the callback.
    pub required_intermediate: Arg<Vec<u32>>,
    pub intermediate_update: Option<UpdateCallback>,
}

/// What `fmi3DoStep` reports besides its status.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepOutcome {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// One FMU instance.
pub struct Instance<M: Model> {
    logger: Logger,
    state: State,
    /// Where `fmi3ExitConfigurationMode` returns (`Instantiated` or `StepMode`).
    configured_from: State,
    model: M,
    experiment: Option<Experiment>,
    context: InstantiationContext,
    index: VarIndex,
    reads_prepared: bool,
    /// The C strings the last `fmi3GetString` handed out (valid until the next call on the instance).
    strings: Vec<std::ffi::CString>,
    /// The bytes the last `fmi3GetBinary` handed out (valid until the next call on the instance).
    binaries: Vec<Vec<u8>>,
    early_return_allowed: bool,
    event_mode_used: bool,
    /// The importer's `requiredIntermediateVariables` (3.0 value references), sorted.
    required_intermediate: Vec<u32>,
    intermediate_update: Option<UpdateCallback>,
    /// The `fmi3DoStep` under way (between its pieces, and while the importer's callback runs).
    step: Option<stepping::StepRun>,
}

impl<M: Model> Instance<M> {
    /// `fmi3InstantiateCoSimulation`: `None` (after logging the reason) for a NULL or empty instance name, a NULL
    /// token or one other than [`Model::guid`], or event mode asked of a model without it.
    pub fn instantiate(args: InstantiateArgs<'_>) -> Option<Box<Self>> {
        let name = args.instance_name.as_ref().map(|s| *s).unwrap_or("");
        let logger = Logger::new(args.logger, name, M::info().log_categories, args.logging_on);
        let refuse = |message: String| {
            logger.log_status(Status::Error, &format!("fmi3InstantiateCoSimulation: {message}"));
            None
        };
        if let Err(f) = &args.instance_name {
            return refuse(f.message.clone());
        }
        if name.trim().is_empty() {
            return refuse("the instance name is empty; FMI 3.0 requires a non-empty instanceName.".into());
        }
        let token = match args.instantiation_token {
            Ok(t) => t,
            Err(f) => return refuse(f.message),
        };
        if token != M::guid() {
            return refuse(format!(
                "the instantiationToken \"{token}\" does not match this FMU's \"{}\" (the modelDescription.xml and the binary do not belong together).",
                M::guid()
            ));
        }
        if args.event_mode_used && !M::info().capabilities.has_event_mode {
            return refuse("eventModeUsed is true, but this FMU has no event mode (hasEventMode is false).".into());
        }
        let mut required_intermediate = match args.required_intermediate {
            Ok(r) => r,
            Err(f) => return refuse(f.message),
        };
        required_intermediate.sort_unstable();
        let index = match VarIndex::build(M::variables()) {
            Ok(i) => i,
            Err(message) => return refuse(message),
        };
        let _ = args.visible; // no user interface to show or hide
        let context = InstantiationContext {
            instance_name: name.to_owned(),
            resource_dir: resource_dir(args.resource_path.as_deref()),
        };
        let mut model = M::default();
        model.instantiated(&context);
        let instance = Box::new(Self {
            logger,
            state: State::Instantiated,
            configured_from: State::Instantiated,
            model,
            experiment: None,
            context,
            index,
            reads_prepared: false,
            strings: Vec::new(),
            binaries: Vec::new(),
            early_return_allowed: args.early_return_allowed,
            event_mode_used: args.event_mode_used,
            required_intermediate,
            intermediate_update: args.intermediate_update,
            step: None,
        });
        instance.event("fmi3InstantiateCoSimulation: instance created in state Instantiated.");
        Some(instance)
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn context(&self) -> &InstantiationContext {
        &self.context
    }

    pub fn early_return_allowed(&self) -> bool {
        self.early_return_allowed
    }

    /// The importer's intermediate-update callback, for the boundary to call between the pieces of a step.
    pub fn intermediate_update(&self) -> Option<UpdateCallback> {
        self.intermediate_update
    }

    /// Whether `fmi3FreeInstance` may free the instance now; not from inside its own intermediate-update callback
    /// (the step under way still uses it): then `Error`, with a sentence.
    pub fn may_free(&mut self) -> bool {
        if Func::FreeInstance.allowed_in(self.state) {
            return true;
        }
        let message = format!(
            "fmi3FreeInstance is not allowed in state {}: the instance is kept (fmi3DoStep is still running).",
            self.state
        );
        self.fail_with(Failure::error(message));
        false
    }

    // -----------------------------------------------------------------------------------------------------
    // The prologue
    // -----------------------------------------------------------------------------------------------------

    /// The state-table check, [`Model::prepare_reads`] before the first get after any other call, the body, and
    /// the failure handling (the sentence logged after the function's name; `Error` and `Fatal` change state).
    pub fn call(&mut self, func: Func, body: impl FnOnce(&mut Self) -> CallResult) -> Status {
        self.call_as(func, func.name(), 0, body)
    }

    /// [`Instance::call`] under the C name `name` (for the functions one [`Func`] stands for), telling
    /// [`Model::prepare_reads`] `values`.
    pub fn call_as(
        &mut self,
        func: Func,
        name: &str,
        values: usize,
        body: impl FnOnce(&mut Self) -> CallResult,
    ) -> Status {
        let reads = func.reads_values();
        if !reads {
            self.reads_prepared = false;
        }
        if !func.allowed_in(self.state) {
            let message = format!("{name} is not allowed in state {}.", self.state);
            return self.fail_with(Failure::error(message));
        }
        if reads && !self.reads_prepared {
            self.model.prepare_reads(values);
            self.reads_prepared = true;
        }
        match body(self) {
            Ok(status) => status,
            Err(failure) => {
                let message = format!("{name}: {}", failure.message);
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

    /// A panic (caught at the boundary) in `name`: state `Fatal`, and the message logged.
    pub fn fatal(&mut self, name: &str, panic_message: &str) {
        self.state = State::Fatal;
        self.logger.log_status(
            Status::Fatal,
            &format!("{name}: internal error (panic): {panic_message}; the instance can only be freed."),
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
        self.event("fmi3FreeInstance: instance freed.");
    }

    /// A function this FMU does not provide (Model Exchange, Scheduled Execution, clocks, event mode without
    /// `hasEventMode`): `fmi3Error` with `why`, in any state but `Fatal`.
    pub fn unavailable(&mut self, name: &str, why: &str) -> Status {
        self.call_as(Func::Unavailable, name, 0, |_| Err(Failure::error(why.to_owned())))
    }

    // -----------------------------------------------------------------------------------------------------
    // Lifecycle
    // -----------------------------------------------------------------------------------------------------

    /// `fmi3SetDebugLogging`.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: Arg<Vec<&str>>) -> Status {
        self.call(Func::SetDebugLogging, |s| {
            let categories = categories?;
            s.logger.set_debug_logging(logging_on, &categories).map_err(Failure::error)?;
            Ok(Status::Ok)
        })
    }

    /// `fmi3EnterInitializationMode`: the experiment's checks are those of `fmi2SetupExperiment`.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        self.call(Func::EnterInitializationMode, |s| {
            if !start_time.is_finite() {
                return Err(Failure::error(format!("startTime = {start_time} is invalid: it must be finite.")));
            }
            if let Some(stop) = stop_time.filter(|stop| !stop.is_finite() || *stop < start_time) {
                return Err(Failure::error(format!(
                    "stopTime = {stop} is invalid: it must be finite and not before startTime = {start_time}."
                )));
            }
            if let Some(tol) = tolerance.filter(|tol| !(tol.is_finite() && *tol > 0.0)) {
                return Err(Failure::error(format!("tolerance = {tol} is invalid: it must be finite and positive.")));
            }
            s.experiment = Some(Experiment { start_time, stop_time, tolerance });
            s.transition(Func::EnterInitializationMode, State::InitializationMode);
            Ok(Status::Ok)
        })
    }

    /// `fmi3ExitInitializationMode`: [`Model::exit_initialization`], then `EventMode` for an importer that uses
    /// event mode, else `StepMode`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        self.call(Func::ExitInitializationMode, |s| {
            let experiment = s.experiment.expect("the experiment is set on entering initialization mode");
            let mut log = ModelLog::new(&s.logger);
            s.model.exit_initialization(&experiment, &mut log)?;
            let worst = log.worst;
            let to = if s.event_mode_used { State::EventMode } else { State::StepMode };
            s.transition(Func::ExitInitializationMode, to);
            Ok(worst)
        })
    }

    /// `fmi3EnterConfigurationMode`: allowed, though the FMU has no structural parameters to set there.
    pub fn enter_configuration_mode(&mut self) -> Status {
        self.call(Func::EnterConfigurationMode, |s| {
            s.configured_from = s.state;
            s.transition(Func::EnterConfigurationMode, State::ConfigurationMode);
            Ok(Status::Ok)
        })
    }

    /// `fmi3ExitConfigurationMode`: back to the state configuration mode was entered from.
    pub fn exit_configuration_mode(&mut self) -> Status {
        self.call(Func::ExitConfigurationMode, |s| {
            s.transition(Func::ExitConfigurationMode, s.configured_from);
            Ok(Status::Ok)
        })
    }

    /// `fmi3Terminate`.
    pub fn terminate(&mut self) -> Status {
        self.call(Func::Terminate, |s| {
            s.transition(Func::Terminate, State::Terminated);
            Ok(Status::Ok)
        })
    }

    /// `fmi3Reset`: back to `Instantiated` with `M::default()`; name, logger and logging settings are kept.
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
    // Shared rules, in 3.0 states
    // -----------------------------------------------------------------------------------------------------

    /// The 2.0 state whose settability and FMU-state meaning this state has.
    fn as_fmi2(state: State) -> State2 {
        match state {
            State::Instantiated => State2::Instantiated,
            State::InitializationMode => State2::InitializationMode,
            State::StepMode | State::EventMode | State::IntermediateUpdateMode => State2::StepComplete,
            State::Error => State2::Error,
            State::Fatal => State2::Fatal,
            State::Terminated | State::ConfigurationMode => State2::Terminated,
        }
    }

    fn from_fmi2(state: State2) -> State {
        match state {
            State2::Instantiated => State::Instantiated,
            State2::InitializationMode => State::InitializationMode,
            State2::StepComplete | State2::StepInProgress | State2::StepFailed | State2::StepCanceled => {
                State::StepMode
            }
            State2::Terminated => State::Terminated,
            State2::Error => State::Error,
            State2::Fatal => State::Fatal,
        }
    }

    /// Whether `v` may be set now; the error is the rule, as the end of a sentence.
    fn settable(&self, v: &crate::fmi2::Variable<M>) -> Result<(), &'static str> {
        match self.state {
            State::ConfigurationMode => {
                Err("in configuration mode only structural parameters can be set, and this FMU has none")
            }
            State::IntermediateUpdateMode if !self.intermediate_input(v) => Err(
                "inside the intermediate-update callback only inputs with intermediateUpdate = true that the importer \
                 named in requiredIntermediateVariables can be set",
            ),
            state => check_settable(v, Self::as_fmi2(state)),
        }
    }

    /// Whether `v` is an input the importer may set inside its callback.
    fn intermediate_input(&self, v: &crate::fmi2::Variable<M>) -> bool {
        v.causality == crate::fmi2::Causality::Input
            && super::intermediate_update(v)
            && self.required_intermediate.binary_search(&crate::fmi2::fmi3_value_reference(v)).is_ok()
    }
}

/// `resourcePath` (FMI 3.0: an absolute path of the `resources/` folder with a trailing separator, or NULL).
fn resource_dir(path: Option<&str>) -> Result<std::path::PathBuf, String> {
    match path {
        None => Err("the importer passed no resource path (resourcePath is NULL)".into()),
        Some("") => Err("the importer passed an empty resource path".into()),
        Some(p) if p.starts_with("file:") => crate::fmi2::resources::resource_dir(Some(p)),
        Some(p) => Ok(std::path::PathBuf::from(p)),
    }
}
