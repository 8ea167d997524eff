//! The bridge between the FMI layer and the physics: the FMU's state and setters ([`RideModel`], in
//! `ride_model.rs`), the one table of its variables ([`variables`]), and here `impl Model`, which joins the
//! two (the table names `RideModel`'s accessors; `impl Model` hands the table to the layer).

mod ride_model;
mod run;
mod start_advisories;
mod start_probe;
mod term_sizes;
mod twins;
mod unload;
pub mod variables;

pub use ride_model::*;
use ride_model::{describe_event, model_error};
use start_probe::StartProbe;

/// Gets of at least this many values evaluate every output at once (callgrind: all 25 signals and the comfort
/// figures cost about as much as four outputs read one by one).
const BATCH_READS_FROM: usize = 4;
use run::{Reads, Run};

use std::sync::OnceLock;

use crate::fmi2::{Experiment, InstantiationContext, Log, Model, ModelError, ModelInfo, ModelResult, Variable};
use crate::ride::{check_height, check_internal_step, check_speed, Simulation};

impl Model for RideModel {
    fn info() -> &'static ModelInfo {
        &variables::INFO
    }

    fn guid() -> &'static str {
        // Inline, not a String: nothing of it is left on the heap when the library is unloaded.
        static GUID: OnceLock<crate::description::BracedGuid> = OnceLock::new();
        GUID.get_or_init(crate::description::braced_guid::<RideModel>).as_str()
    }

    fn variables() -> &'static [Variable<Self>] {
        variables::VARIABLES
    }

    /// 1: the first run; 2: the run carries its contact and stop mode, airborne times and event counters; 3: the
    /// damper curves and each damper's piece of its curve; 4: the run statistics of the outputs; 5: the OpenCRG
    /// parameters and track; 6: the pitch's comfort as its a_w sums alone; 7: the OpenCRG data bytes; 8: the enveloping
    /// tyre (its parameters, the cams' spacing and the raw road heights beside the effective ones); 9: which member of
    /// tire.enveloping's pair chose a value other than its start; 10: the raw road heights are the run's alone (the
    /// enveloping tyre keeps no copy).
    const STATE_VERSION: u32 = 10;

    fn instantiated(&mut self, context: &InstantiationContext) {
        self.resource_dir = context.resource_dir.clone();
    }

    /// The first tyre lift-off or touch-down, or stop contact or release, inside the step: located on a copy of the
    /// run stepped to the step's end (events at the run's time itself, already reached, do not count).
    fn early_return_time(&self, step: f64) -> Option<f64> {
        let sim = self.sim.get()?;
        let (now, target) = (sim.time(), sim.time() + step);
        sim.check_target(target).ok()?;
        let mut probe = sim.clone();
        probe.advance_to(target);
        let reached = fmi_cs::fmi2::time_tolerance(now);
        probe.take_events().into_iter().map(|e| e.time).find(|&t| t > now + reached && t < target - reached)
    }

    /// The run's next grid point, unless the run reaches `end` first (a grid point within the run's snap of `end`
    /// is `end`: `Simulation::advance_to` lands there).
    fn next_grid_point(&self, end: f64) -> Option<f64> {
        let sim = self.sim.get()?;
        let t = sim.next_grid_time();
        (t < end - sim.grid_snap(end)).then_some(t)
    }

    fn events_in_last_step(&self) -> usize {
        self.events_in_last_step
    }

    fn exit_initialization(&mut self, experiment: &Experiment, log: &mut dyn Log) -> ModelResult {
        self.start_time = experiment.start_time;
        // The OpenCRG file is read here, once (before, the getters of road heights answer NaN).
        self.load_crg()?;
        // Outputs read in initialisation mode built this start already (for the same inputs, or it is not taken).
        let sim = match StartProbe::take(self) {
            Some(sim) => sim,
            None => self.start(experiment.start_time).map_err(model_error)?,
        };
        self.sim.start(sim);
        if let Some(sentence) = start_advisories::unused_roughness(&self.road) {
            log.advisory("logStatusWarning", &sentence);
        }
        Ok(())
    }

    fn do_step(&mut self, _current_time: f64, step: f64, log: &mut dyn Log) -> ModelResult {
        let sim = self.sim.get_mut().ok_or_else(|| ModelError::new("the run has not been initialised"))?;
        // From the run's own time: the layer accepted current_time within its tolerance of it, and a host that
        // accumulates t += h drifts from the grid by more than the grid's snap, which would cost a partial step
        // (a matrix exponential) per call.
        let (start, target) = (sim.time(), sim.time() + step);
        sim.check_target(target).map_err(model_error)?;
        let report = sim.advance_to(target);
        // Status policy: physical events and ISO 2631 advisories are facts about the ride, not failures of the
        // call, so they leave fmi2DoStep at fmi2OK. Events go to logEvents; each advisory is logged once, as a
        // warning message.
        let events = sim.take_events();
        // An event at the step's start was the previous step's (an early return stopped there).
        let reached = fmi_cs::fmi2::time_tolerance(start);
        self.events_in_last_step = events.iter().filter(|e| e.time > start + reached).count();
        if log.enabled("logEvents") {
            for e in &events {
                log.info("logEvents", &describe_event(e));
            }
        }
        let a = report.new_advisories;
        for (flag, what) in [
            (a.crest_factor_above_9, "the seat's crest factor exceeds 9"),
            (a.mtvv_ratio_above_1_5, "MTVV/a_w exceeds 1.5"),
            (a.vdv_ratio_above_1_75, "VDV/(a_w T^(1/4)) exceeds 1.75"),
        ] {
            if flag {
                log.advisory(
                    "logStatusWarning",
                    &format!(
                        "ISO 2631-1 advisory at t = {} s: {what}, so the basic evaluation method (a_w) may underestimate \
                         the effects of vibration; see comfort.seat.mtvv and comfort.seat.vdv.",
                        sim.time()
                    ),
                );
            }
        }
        if let Some((t, axle, load, static_load)) = report.lift_off {
            let which = ["front", "rear"][axle];
            log.advisory(
                "logStatusWarning",
                &format!(
                    "Tyre lift-off at t = {t} s: the {which} dynamic tyre load {load:.1} N reached minus the static \
                     axle load ({static_load:.1} N); with tire.unilateralContact = false the linear tyre pulls the road \
                     down from here on (tire.liftOff is now true)."
                ),
            );
        }
        Ok(())
    }

    fn time(&self) -> f64 {
        self.sim.get().map_or(self.start_time, Simulation::time)
    }

    fn set_input_rate(&mut self, name: &'static str, rate: f64) -> ModelResult {
        match (name, self.sim.get_mut()) {
            ("vehicle.speed", Some(sim)) => sim.set_speed_rate(rate).map_err(model_error),
            ("vehicle.speed", None) => {
                self.speed_rate = rate;
                Ok(())
            }
            ("road.heightInput", Some(sim)) => sim.set_height_rate(rate).map_err(model_error),
            ("road.heightInput", None) => {
                self.height_rate = rate;
                Ok(())
            }
            _ => Err(ModelError::new(format!("{name} cannot be interpolated"))),
        }
    }

    fn rate_view(&self) -> Option<Self> {
        // Before the run (an error during initialisation): the rates at the start, like the getters' values.
        let view = match self.sim.get() {
            Some(sim) => sim.rate_view(),
            None => self.start(self.start_time).ok()?.rate_view(),
        };
        // Everything but the run is small; the run's view leaves out the road and the comfort buffers.
        Some(self.with_run(Run::started(view)))
    }

    fn term_size_view(&self) -> Option<Self> {
        let sim = match self.sim.get() {
            Some(sim) => sim.clone(),
            None => self.start(self.start_time).ok()?,
        };
        let reads = Reads { signals: term_sizes::signal_term_sizes(&sim), comfort: sim.comfort() };
        Some(self.with_run(Run::with_reads(sim, reads)))
    }

    fn prepare_reads(&mut self, values: usize) {
        if self.sim.get().is_none() {
            StartProbe::prepare(self);
        } else if values >= BATCH_READS_FROM {
            self.sim.prepare_reads();
        }
    }

    fn after_deserialize(&mut self) -> ModelResult {
        // Bytes with the right framing and checksum can still hold values no setter would have accepted.
        self.vehicle.validate().map_err(model_error)?;
        self.road.validate().map_err(model_error)?;
        check_internal_step(self.internal_step).map_err(model_error)?;
        check_speed(self.speed).map_err(model_error)?;
        check_height(self.height_input).map_err(model_error)?;
        if !(self.comfort_start.is_finite()
            && self.start_time.is_finite()
            && self.speed_rate.is_finite()
            && self.height_rate.is_finite())
        {
            return Err(ModelError::new("the FMU state is corrupt: a time or input rate is not a finite number."));
        }
        if let Some(sim) = self.sim.get_mut() {
            sim.validate().map_err(model_error)?;
            sim.rebuild();
        }
        Ok(())
    }
}
