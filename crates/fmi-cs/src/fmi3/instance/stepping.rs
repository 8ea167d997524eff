//! `fmi3DoStep` in pieces the boundary strings together, so that no borrow of the instance is held while the
//! importer's intermediate-update callback runs: [`Instance::step_begin`] checks and plans the step,
//! [`Instance::step_advance`] takes it to the next internal grid point (there the instance is in
//! `IntermediateUpdateMode` and the boundary calls the importer), [`Instance::step_resume`] takes the importer's
//! answer, and [`Instance::step_finish`] reports. Without a callback a step is one piece, as in FMI 2.0.

use super::*;
use crate::fmi3::boundary::{EarlyReturnRequest, IntermediatePoint};

/// A step under way, from `fmi3DoStep`'s start to its return.
#[derive(Clone, Copy, Debug)]
pub(super) struct StepRun {
    /// The importer's `currentCommunicationPoint` (the first piece is stepped from it, as a one-piece step is).
    current_time: f64,
    /// The importer's `communicationStepSize` (a one-piece step takes it as given: `(t + h) - t` may not be `h`).
    step: f64,
    /// Where the step ends: `currentCommunicationPoint + communicationStepSize`, or an event's time, or the time of
    /// an early return the importer asked for.
    end: f64,
    /// Whether `end` is earlier than the importer's step end.
    early: bool,
    /// `currentCommunicationPoint + communicationStepSize`, and the early return the importer asked for, if any.
    full_end: f64,
    requested_end: Option<f64>,
    /// Whether the step ends at an event (so an importer in event mode handles it there).
    at_event: bool,
    /// Whether the importer was called at the event the step ends at.
    event_told: bool,
    /// Events the pieces so far passed (counted by the model).
    events: usize,
    pieces: usize,
    /// An input was set inside the callback: events are searched again, one grid cell at a time.
    inputs_changed: bool,
    /// The worst status of the pieces so far (warnings from the model).
    worst: Status,
}

impl<M: Model> Instance<M> {
    /// Whether `fmi3DoStep` may return early at an event.
    fn returns_early_at_events(&self) -> bool {
        self.early_return_allowed && M::info().capabilities.might_return_early_from_do_step
    }

    /// Whether the importer may ask, in the callback, for an early return.
    fn importer_may_return_early(&self) -> bool {
        self.early_return_allowed && M::info().capabilities.can_return_early_after_intermediate_update
    }

    /// `fmi3DoStep`'s start: the out-arguments present, the rules of `fmi2DoStep` (the stop time set by
    /// `fmi3EnterInitializationMode`), and the step's end (the first event inside it, when the importer allows
    /// early return).
    pub fn step_begin(&mut self, current_time: f64, step: f64, out_arguments: Result<(), Failure>) -> Status {
        self.call(Func::DoStep, |s| {
            out_arguments?;
            let stop = s.experiment.and_then(|e| e.stop_time);
            check_step(current_time, step, s.model.time(), stop, "fmi3EnterInitializationMode")?;
            let full_end = current_time + step;
            // An event inside the step ends it there, when the importer allows it (the rest is the next step's).
            let event = s
                .returns_early_at_events()
                .then(|| s.model.early_return_time(step))
                .flatten()
                .filter(|&t| t > current_time && t < full_end);
            s.step = Some(StepRun {
                current_time,
                step,
                end: event.unwrap_or(full_end),
                early: event.is_some(),
                full_end,
                requested_end: None,
                at_event: event.is_some(),
                event_told: false,
                events: 0,
                pieces: 0,
                inputs_changed: false,
                worst: Status::Ok,
            });
            Ok(Status::Ok)
        })
    }

    /// Advances the step under way to the model's next internal grid point, or to the step's end. At a grid point
    /// inside the step (and at the event an early return stops at), when the importer gave a callback, the
    /// instance is left in `IntermediateUpdateMode` and `point` says what to tell the importer.
    pub fn step_advance(&mut self, callback: bool, point: &mut Option<IntermediatePoint>) -> Status {
        let Some(mut run) = self.step.take() else {
            return self.fail_with(Failure::error("fmi3DoStep: no step is under way (an internal error)."));
        };
        self.reads_prepared = false;
        let intermediate = callback && M::info().capabilities.provides_intermediate_update;
        let now = self.model.time();
        if run.inputs_changed && run.at_event && !run.event_told {
            // The step's first search saw the inputs as they were: its event is dropped, the cells ahead searched.
            run.end = run.requested_end.unwrap_or(run.full_end);
            (run.early, run.at_event) = (run.requested_end.is_some(), false);
        }
        let mut grid = if intermediate { self.model.next_grid_point(run.end) } else { None };
        let mut target = grid.unwrap_or(run.end);
        if run.inputs_changed && self.returns_early_at_events() && target > now {
            // The step's first search saw the inputs as they were; the cell ahead is searched with the new ones.
            if let Some(t) = self.model.early_return_time(target - now).filter(|&t| t > now && t < target) {
                (run.end, run.early, run.at_event, target, grid) = (t, true, true, t, None);
            }
        }
        if target > now {
            let (from, dt) = match run.pieces {
                0 if !run.early && grid.is_none() => (run.current_time, run.step),
                0 => (run.current_time, target - run.current_time),
                _ => (now, target - now),
            };
            let mut log = ModelLog::new(&self.logger);
            if let Err(e) = self.model.do_step(from, dt, &mut log) {
                let failure = Failure::from(e);
                return self.fail_with(Failure {
                    status: failure.status,
                    message: format!("fmi3DoStep: {}", failure.message),
                });
            }
            run.worst = run.worst.max(log.worst);
            run.events += self.model.events_in_last_step();
            run.pieces += 1;
        }
        let tell = if grid.is_some() {
            Some(self.importer_may_return_early())
        } else if intermediate && run.at_event && !run.event_told {
            run.event_told = true;
            Some(false)
        } else {
            None
        };
        if let Some(can_return_early) = tell {
            self.state = State::IntermediateUpdateMode;
            *point = Some(IntermediatePoint {
                time: self.model.time(),
                set_requested: true,
                get_allowed: true,
                step_finished: true,
                can_return_early,
            });
        }
        self.step = Some(run);
        Status::Ok
    }

    /// Back from the importer's callback: `StepMode` again, and an early return it asked for planned (at its
    /// `earlyReturnTime`, not before the time reached nor after the step's end). A call from inside the callback
    /// that failed the instance fails the step with the instance's status.
    pub fn step_resume(&mut self, request: EarlyReturnRequest) -> Status {
        match self.state {
            State::IntermediateUpdateMode => {}
            State::Fatal => return Status::Fatal,
            _ => {
                self.step = None;
                return Status::Error;
            }
        }
        self.state = State::StepMode;
        self.reads_prepared = false;
        let Some(run) = self.step.as_mut() else {
            return self.fail_with(Failure::error("fmi3DoStep: no step is under way (an internal error)."));
        };
        if let Some(t) = request
            .filter(|_| self.early_return_allowed && M::info().capabilities.can_return_early_after_intermediate_update)
        {
            let t = t.max(self.model.time());
            if t < run.end {
                (run.end, run.early, run.at_event, run.requested_end) = (t, true, false, Some(t));
            }
        }
        Status::Ok
    }

    /// The step's report: whether it ended early, whether an importer in event mode must handle an event, and the
    /// time reached. After a failed piece only the time reached.
    pub fn step_finish(&mut self, status: Status, out: &mut StepOutcome) -> Status {
        let time = self.model.time();
        let Some(run) = self.step.take() else {
            *out = StepOutcome { last_successful_time: time, ..StepOutcome::default() };
            return status;
        };
        if run.at_event {
            self.event(&format!("fmi3DoStep: returned early at the event at t = {time} s."));
        } else if run.early {
            self.event(&format!("fmi3DoStep: returned early at t = {time} s, as the importer asked."));
        }
        *out = StepOutcome {
            event_handling_needed: self.event_mode_used && (run.at_event || run.events > 0),
            terminate_simulation: false,
            early_return: run.early,
            last_successful_time: time,
        };
        status.max(run.worst)
    }

    /// An input was set inside the callback: the rest of the step searches its events with the new value.
    pub(super) fn inputs_set_inside_step(&mut self) {
        if let Some(run) = self.step.as_mut() {
            run.inputs_changed = true;
        }
    }
}
