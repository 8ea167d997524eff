//! Event mode (FMI 3.0.2, section 4.2.2): for a model with `hasEventMode` whose importer passed
//! `eventModeUsed = true`. The layer's models have no discrete states an event changes (tyre and stop events are
//! located inside the continuous step), so an event iteration is one `fmi3UpdateDiscreteStates` that reports
//! nothing to update, and the run continues exactly as without it.

use super::*;

/// What `fmi3UpdateDiscreteStates` reports, besides its status.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiscreteStatesUpdate {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub nominals_of_continuous_states_changed: bool,
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

impl<M: Model> Instance<M> {
    fn require_event_mode(&self) -> Result<(), Failure> {
        if !M::info().capabilities.has_event_mode {
            return Err(Failure::error(
                "this FMU has no event mode (hasEventMode is false): events end steps early instead.",
            ));
        }
        if !self.event_mode_used {
            return Err(Failure::error(
                "the importer passed eventModeUsed = false to fmi3InstantiateCoSimulation, so event mode is not available.",
            ));
        }
        Ok(())
    }

    /// `fmi3EnterEventMode` (from `StepMode`).
    pub fn enter_event_mode(&mut self) -> Status {
        self.call(Func::EnterEventMode, |s| {
            s.require_event_mode()?;
            s.transition(Func::EnterEventMode, State::EventMode);
            Ok(Status::Ok)
        })
    }

    /// `fmi3EnterStepMode` (from `EventMode`).
    pub fn enter_step_mode(&mut self) -> Status {
        self.call(Func::EnterStepMode, |s| {
            s.require_event_mode()?;
            s.transition(Func::EnterStepMode, State::StepMode);
            Ok(Status::Ok)
        })
    }

    /// `fmi3UpdateDiscreteStates`: nothing to update, no next time event.
    pub fn update_discrete_states(&mut self, out: Arg<&mut DiscreteStatesUpdate>) -> Status {
        self.call(Func::UpdateDiscreteStates, |s| {
            let out = out?;
            s.require_event_mode()?;
            *out = DiscreteStatesUpdate::default();
            Ok(Status::Ok)
        })
    }

    /// `fmi3EvaluateDiscreteStates`: there are no discrete states to evaluate.
    pub fn evaluate_discrete_states(&mut self) -> Status {
        self.call(Func::EvaluateDiscreteStates, |s| {
            s.require_event_mode()?;
            Ok(Status::Ok)
        })
    }
}
