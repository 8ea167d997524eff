//! The FMU's run together with the values its getters read from it: the run can only be changed through
//! [`Run::get_mut`] or [`Run::start`], and both drop the stored values, so a store can never be older than the run.
//! A view ([`Run::with_reads`]) stores other values than the run's own on purpose: its getters read those.

use serde::{Deserialize, Serialize};

use crate::ride::{ComfortFigures, Signal, Simulation};

/// Every signal and the comfort figures of the run at one instant, evaluated at once ([`Run::prepare_reads`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reads {
    /// In [`Signal::ALL`] order, as [`Simulation::outputs`] gives them (the bits of [`Simulation::output`]).
    pub signals: [f64; Signal::ALL.len()],
    pub comfort: ComfortFigures,
}

/// The run (`None` before `fmi2ExitInitializationMode`) and, between a [`Run::prepare_reads`] and the next change
/// of the run, its [`Reads`]. Serialized and cloned as the run alone: FMU states, rate views, probes and copies
/// handed to Rust callers start without a store.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Run {
    sim: Option<Simulation>,
    #[serde(skip)]
    reads: Option<Reads>,
}

impl Clone for Run {
    fn clone(&self) -> Self {
        Self { sim: self.sim.clone(), reads: None }
    }
}

impl Run {
    /// A started run, without stored values.
    pub fn started(sim: Simulation) -> Self {
        Self { sim: Some(sim), reads: None }
    }

    /// A started run whose getters read `reads` instead of its own values, until it changes (the term-size view of
    /// [`crate::fmi2::Model::term_size_view`]).
    pub fn with_reads(sim: Simulation, reads: Reads) -> Self {
        Self { sim: Some(sim), reads: Some(reads) }
    }

    /// Replaces the run (and drops what was stored).
    pub fn start(&mut self, sim: Simulation) {
        *self = Self::started(sim);
    }

    pub fn get(&self) -> Option<&Simulation> {
        self.sim.as_ref()
    }

    /// The run, to change it: what was stored is dropped first.
    pub fn get_mut(&mut self) -> Option<&mut Simulation> {
        self.reads = None;
        self.sim.as_mut()
    }

    /// Evaluates and stores every signal and the comfort figures, if the run has started and nothing is stored.
    pub fn prepare_reads(&mut self) {
        if let (Some(sim), None) = (&self.sim, &self.reads) {
            self.reads = Some(Reads { signals: sim.outputs(), comfort: sim.comfort() });
        }
    }

    /// The stored values, if [`Run::prepare_reads`] was called since the run last changed.
    #[inline]
    pub fn reads(&self) -> Option<&Reads> {
        self.reads.as_ref()
    }
}
