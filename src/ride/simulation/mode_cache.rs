//! What a run derives from its parameters and internal step and never stores: per mode of the model its state
//! space, exact discretisations, output matrices and what the switch search reads, each mode built when the run
//! first enters it and dropped when a parameter changes.

use super::dyadic::DYADIC_LEVELS;
use super::event_search::{Block, Switching, NB};
use super::switching::{Limits, Screen};
use crate::ride::discretize::{Discrete, DiscreteCache};
use crate::ride::half_car::{Matrices, OutputMap, OutputMatrix, Outputs, Quantity, StateSpace, NU};
use crate::ride::mode::{Mode, Watch};
use crate::ride::params::VehicleParams;
use crate::ride::run_statistics::{N_STATISTICS, STATISTICS_SIGNALS};
use crate::ride::signal::Signal;

/// Everything derived from the parameters and the internal step; rebuilt, never stored.
#[derive(Clone, Debug)]
pub(super) struct Derived {
    /// The linear model's tyre loads (the lift-off check of the linear setting).
    pub(super) front_tire: OutputMap,
    pub(super) rear_tire: OutputMap,
    /// Static axle loads, N.
    pub(super) static_loads: [f64; 2],
    /// The modes visited so far, by [`Mode::index`]: built when first entered (docs/model/contact.md), kept until a parameter
    /// changes.
    pub(super) modes: Vec<Option<Box<ModeData>>>,
    pub(super) limits: Limits,
}

impl Derived {
    pub(super) fn new(p: &VehicleParams, h: f64) -> Self {
        let base = ModeData::new(p, h, Mode::BASE);
        let outs = Outputs::new(&base.ss, p);
        let mut modes: Vec<Option<Box<ModeData>>> = (0..Mode::COUNT).map(|_| None).collect();
        modes[0] = Some(Box::new(base));
        Self {
            front_tire: outs.map(Quantity::FrontTireLoad),
            rear_tire: outs.map(Quantity::RearTireLoad),
            static_loads: p.static_axle_loads(),
            modes,
            limits: Limits::new(p),
        }
    }

    pub(super) fn base(&self) -> &ModeData {
        self.modes[0].as_deref().expect("the linear mode is built with the rest")
    }

    /// The data of `mode`, built on first use.
    pub(super) fn mode(&mut self, p: &VehicleParams, h: f64, mode: Mode) -> &mut ModeData {
        self.modes[mode.index()].get_or_insert_with(|| Box::new(ModeData::new(p, h, mode)))
    }

    /// Modes built so far.
    pub(super) fn modes_built(&self) -> usize {
        self.modes.iter().filter(|m| m.is_some()).count()
    }

    /// A copy with the linear mode and `mode` only, without their dyadic sub-steps: what a view that is read, never
    /// stepped, needs (a rough drive builds hundreds of modes of up to 37 discretisations each).
    pub(super) fn for_reading(&self, mode: Mode) -> Self {
        let lean = |md: &ModeData| {
            Box::new(ModeData {
                ss: md.ss.clone(),
                discrete: md.discrete.clone(),
                outputs: md.outputs.clone(),
                sampled: md.sampled.clone(),
                max_piece: md.max_piece,
                dyadic: (0..=DYADIC_LEVELS).map(|_| None).collect(),
                switching: md.switching.clone(),
            })
        };
        let mut modes: Vec<Option<Box<ModeData>>> = (0..Mode::COUNT).map(|_| None).collect();
        for i in [0, mode.index()] {
            modes[i] = self.modes[i].as_deref().map(lean);
        }
        Self { modes, ..self.clone_without_modes() }
    }

    pub(super) fn clone_without_modes(&self) -> Self {
        Self {
            front_tire: self.front_tire.clone(),
            rear_tire: self.rear_tire.clone(),
            static_loads: self.static_loads,
            modes: Vec::new(),
            limits: self.limits,
        }
    }
}

/// One linear mode: its state space, exact discretisations, output maps and what the switch search needs.
#[derive(Clone, Debug)]
pub(super) struct ModeData {
    pub(super) ss: StateSpace,
    pub(super) discrete: DiscreteCache,
    /// Row `i`: signal `i` of [`Signal::ALL`].
    pub(super) outputs: OutputMatrix,
    /// The signals sampled at every grid point of the comfort window ([`SAMPLED`]), as one matrix evaluated in one
    /// pass: the same maps as those rows of `outputs`, so the same bits.
    pub(super) sampled: OutputMatrix,
    /// Longest piece the switch search takes at once: ρ·T ≤ 1/2 with ρ the largest |eigenvalue| of the block,
    /// so that no switching function can turn twice unseen between its samples.
    pub(super) max_piece: f64,
    /// Exact steps of `h/2ᵏ`, k = 1 … [`DYADIC_LEVELS`], built on first use: any time inside a step is reached
    /// by at most that many of them, so a located switch costs mat-vecs, not matrix exponentials.
    pub(super) dyadic: Vec<Option<Box<Discrete>>>,
    pub(super) switching: Switching,
}

/// The signals taken at every grid point of the comfort window: the two weighted ones of the comfort figures, then
/// [`STATISTICS_SIGNALS`] (sixteen rows: four full groups of the output matrix).
pub(super) const SAMPLED: [Signal; 2 + N_STATISTICS] = {
    let mut all = [Signal::WeightedSeat; 2 + N_STATISTICS];
    all[1] = Signal::WeightedPitch;
    let mut i = 0;
    while i < N_STATISTICS {
        all[2 + i] = STATISTICS_SIGNALS[i];
        i += 1;
    }
    all
};

/// Where the tyre loads are in [`SAMPLED`] (they are floored as their outputs are).
pub(super) const SAMPLED_TIRE_LOADS: [(usize, Signal); 2] = [(10, Signal::FrontTireLoad), (11, Signal::RearTireLoad)];
const _: () = assert!(
    matches!(SAMPLED[SAMPLED_TIRE_LOADS[0].0], Signal::FrontTireLoad)
        && matches!(SAMPLED[SAMPLED_TIRE_LOADS[1].0], Signal::RearTireLoad)
);

impl ModeData {
    pub(super) fn new(p: &VehicleParams, h: f64, mode: Mode) -> Self {
        let mats = Matrices::for_mode(p, mode);
        let ss = StateSpace::new(&mats, p);
        let outs = Outputs::for_mode(&ss, p, mode);
        let outputs = OutputMatrix::new(Signal::ALL.iter().map(|s| outs.map(s.quantity())).collect());
        let sampled = OutputMatrix::new(SAMPLED.iter().map(|s| outs.map(s.quantity())).collect());
        let block = Block {
            a: ss.a.fixed_view::<NB, NB>(0, 0).into_owned(),
            b: ss.b.fixed_view::<NB, NU>(0, 0).into_owned(),
            bw: ss.bw.fixed_view::<NB, NU>(0, 0).into_owned(),
            c0: ss.c0.fixed_rows::<NB>(0).into_owned(),
        };
        let rho = block.a.complex_eigenvalues().iter().map(|l| l.norm()).fold(0.0, f64::max);
        let max_piece = if rho > 0.0 { 0.5 / rho } else { f64::INFINITY };
        let dyadic = (0..=DYADIC_LEVELS).map(|_| None).collect();
        let limits = Limits::new(p);
        let watches: Vec<Watch> = limits.watches(mode).collect();
        let screen = Screen::new(&limits, mode, &watches);
        let switching = Switching { block, watches, screen };
        Self { discrete: DiscreteCache::new(&ss, h), ss, outputs, sampled, max_piece, dyadic, switching }
    }
}
