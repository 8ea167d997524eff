//! What a run reports: every signal now (one or all in a pass), the signals sampled at every grid point of the
//! comfort window, the ISO 2631-1 figures of the seat and the per-call step report.

use super::mode_cache::{ModeData, SAMPLED, SAMPLED_TIRE_LOADS};
use super::Simulation;
use crate::ride::comfort::{overall, Advisories, ComfortReaction, RunningStatistics, WeightedRms};
use crate::ride::half_car::{Input, State};
use crate::ride::output_matrix::LANES;
use crate::ride::run_statistics::RunStatistics;
use crate::ride::signal::Signal;

/// What happened during an [`Simulation::advance_to`] that the caller should report.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    /// A tyre's dynamic load reached minus its static load for the first time in this run:
    /// `(time, axle 0 front / 1 rear, load N, static load N)`.
    pub lift_off: Option<(f64, usize, f64, f64)>,
    /// ISO 2631-1 criteria for the additional methods that became true for the first time in this run
    /// (checked once the record is at least one running-RMS window long).
    pub new_advisories: Advisories,
}

/// The ISO 2631-1 figures of the seat so far (since the comfort start time).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComfortFigures {
    /// Frequency-weighted RMS (Wk), m/s².
    pub aw: f64,
    /// Running RMS, linear integration over τ = 1 s, m/s².
    pub running_rms: f64,
    /// Maximum transient vibration value (largest running RMS), m/s².
    pub mtvv: f64,
    /// Vibration dose value, m/s^1.75.
    pub vdv: f64,
    pub crest_factor: f64,
    /// We-weighted RMS pitch acceleration, rad/s².
    pub pitch_aw: f64,
    /// a_v = √(aw² + (0.4 m/rad · pitch aw)²), m/s².
    pub overall: f64,
    pub reaction: ComfortReaction,
}

/// Where [`SAMPLED`] keeps what: the seat's and the pitch's weighted accelerations, then the run statistics' signals.
const _: () = assert!(matches!(SAMPLED[0], Signal::WeightedSeat) && matches!(SAMPLED[1], Signal::WeightedPitch));

/// The seat's and the pitch's comfort sums and the run statistics, which a grid sample goes into.
type Sinks<'a> = (&'a mut RunningStatistics, &'a mut WeightedRms, &'a mut RunStatistics);

/// [`Simulation::push_grid_sample`]'s evaluation and sums as one function, compiled also for AVX-512 and AVX2 (no
/// FMA: the same bits on every path), so that the signals stay in the registers they were evaluated in: stored as
/// vectors and read back at other offsets, they would wait for store forwarding.
#[multiversion::multiversion(targets("x86_64+avx512f+avx2", "x86_64+avx2"))]
fn push_sample(
    md: &ModeData,
    x: &State,
    u: &Input,
    w: &Input,
    linear_only: bool,
    floors: [Option<f64>; 2],
    (seat, pitch, statistics): Sinks,
) {
    const GROUPS: usize = SAMPLED.len() / LANES;
    let mut groups: [[f64; LANES]; GROUPS] = md.sampled.eval_whole_groups::<GROUPS>(x, u, w, linear_only);
    for ((i, _), floor) in SAMPLED_TIRE_LOADS.into_iter().zip(floors) {
        if let Some(floor) = floor {
            let y = &mut groups[i / LANES][i % LANES];
            *y = y.max(floor);
        }
    }
    seat.push(groups[0][0]);
    pitch.push(groups[0][1]);
    // The statistics' lanes by group, each read where its group's vector was stored (a read straddling two groups'
    // stores would wait for store forwarding).
    let [first, second] = &groups;
    let head: &[f64; LANES - 2] = first[2..].try_into().expect("the first group's last six");
    statistics.push_parts(head, second);
}

impl Simulation {
    pub fn comfort(&self) -> ComfortFigures {
        let seat = &self.seat_comfort;
        let aw = seat.aw();
        let pitch_aw = self.pitch_comfort.aw();
        let overall = overall(aw, pitch_aw);
        ComfortFigures {
            aw,
            running_rms: seat.running_rms(),
            mtvv: seat.mtvv(),
            vdv: seat.vdv(),
            crest_factor: seat.crest_factor(),
            pitch_aw,
            overall,
            reaction: ComfortReaction::from_aw(overall),
        }
    }

    /// The value of `signal` now.
    pub fn output(&self, signal: Signal) -> f64 {
        // `Signal::ALL` lists the signals in declaration order (checked by a test).
        let i = signal as usize;
        self.with_mode_data(|md| {
            let y = md.outputs.eval(i, &self.x, &self.u_t, &self.w, self.rate_only);
            match self.tire_load_floor(i) {
                Some(floor) => y.max(floor),
                None => y,
            }
        })
    }

    /// All signals now, in [`Signal::ALL`] order, in one pass over the mode's output matrix: each has the bits
    /// [`Simulation::output`] gives it.
    pub fn outputs(&self) -> [f64; Signal::ALL.len()] {
        self.with_mode_data(|md| {
            let mut y = [0.0; Signal::ALL.len()];
            md.outputs.eval_all(&self.x, &self.u_t, &self.w, self.rate_only, &mut y);
            for i in [Signal::FrontTireLoad as usize, Signal::RearTireLoad as usize] {
                if let Some(floor) = self.tire_load_floor(i) {
                    y[i] = y[i].max(floor);
                }
            }
            y
        })
    }

    /// Take the grid sample now: [`SAMPLED`] in one pass, each with the bits [`Simulation::output`] gives it, into
    /// the seat's and the pitch's comfort sums and the run statistics.
    pub(super) fn push_grid_sample(&mut self) {
        let floors = SAMPLED_TIRE_LOADS.map(|(_, signal)| self.tire_load_floor(signal as usize));
        let (x, u, w, linear_only) = (&self.x, &self.u_t, &self.w, self.rate_only);
        let sinks = (&mut self.seat_comfort, &mut self.pitch_comfort, &mut self.run_statistics);
        match self.derived.as_ref().and_then(|d| d.modes[self.mode.index()].as_deref()) {
            Some(md) => push_sample(md, x, u, w, linear_only, floors, sinks),
            None => push_sample(&ModeData::new(&self.params, self.h, self.mode), x, u, w, linear_only, floors, sinks),
        }
    }
    /// RMS, minimum and maximum of [`STATISTICS_SIGNALS`] over the grid samples of the comfort window so far (in a
    /// rate view: none, so every figure reads 0, their rate between grid samples).
    pub fn run_statistics(&self) -> &RunStatistics {
        &self.run_statistics
    }

    pub(super) fn with_mode_data<T>(&self, f: impl FnOnce(&ModeData) -> T) -> T {
        match self.derived.as_ref().and_then(|d| d.modes[self.mode.index()].as_deref()) {
            Some(md) => f(md),
            None => f(&ModeData::new(&self.params, self.h, self.mode)),
        }
    }

    /// For signal `i` of [`Signal::ALL`], if it is a tyre load of unilateral contact: its least value. A tyre never
    /// pulls: right at a located switch the contact mode's value can read a hair below. Rates are not floored.
    #[inline]
    pub(super) fn tire_load_floor(&self, i: usize) -> Option<f64> {
        let axle = match i {
            _ if self.rate_only || !self.params.limits.unilateral_contact => return None,
            i if i == Signal::FrontTireLoad as usize => 0,
            i if i == Signal::RearTireLoad as usize => 1,
            _ => return None,
        };
        // The run's cached loads where it has them: the same function of the same parameters.
        let loads = self.derived.as_ref().map_or_else(|| self.params.static_axle_loads(), |d| d.static_loads);
        Some(-loads[axle])
    }
}
