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
pub(crate) use derivatives::directional_derivative;
mod fmu_states;
mod get_set;
mod settability;
mod status_queries;
pub(crate) mod var_index;

pub use settability::{check_settable, effective_initial};
pub(crate) use var_index::{base_name, VarIndex};

use super::fmu_state::{self, FmuState, FmuStateSlot, Snapshot};
use super::logger::{LogSink, Logger, ModelLog};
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

/// The rules of a step from `current_time` by `step` for an FMU at `time` (module docs), shared by both faces;
/// `stop_source` names the function that set the stop time.
pub fn check_step(
    current_time: f64,
    step: f64,
    time: f64,
    stop_time: Option<f64>,
    stop_source: &str,
) -> Result<(), Failure> {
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
    if let Some(stop) = stop_time {
        let end = current_time + step;
        if end > stop + time_tolerance(stop) {
            return Err(Failure::error(format!(
                "communicationStepSize = {step} is invalid: the step from {current_time} ends at {end}, after the stop time {stop} set by {stop_source}."
            )));
        }
    }
    Ok(())
}

/// The arguments of `fmi2Instantiate`, converted at the boundary.
pub struct InstantiateArgs<'a> {
    pub instance_name: Arg<&'a str>,
    pub fmu_type: fmi2Type,
    pub guid: Arg<&'a str>,
    pub resource_location: Option<String>,
    /// The importer's logger (`None`: messages go nowhere).
    pub callbacks: Option<Box<dyn LogSink>>,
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
            let stop = s.experiment.and_then(|e| e.stop_time);
            check_step(current_time, step, s.model.time(), stop, "fmi2SetupExperiment")?;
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
}
