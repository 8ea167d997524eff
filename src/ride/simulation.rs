//! A run of the half vehicle on its road: the fixed internal time grid, exact steps between grid points,
//! and the outputs.
//!
//! Time is computed, not accumulated: grid point `n` is at `t0 + n·h`. The road is sampled once per grid
//! point (at the distance the front wheel has then reached) and is linear in time between grid points,
//! so a communication point between two grid points splits one exact step into two exact steps over the
//! same input line: results at shared times do not depend on how an importer chooses its steps.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::comfort::{overall, Advisories, ComfortReaction, RunningStatistics};
use super::discretize::DiscreteCache;
use nalgebra::{SMatrix, SVector};

use super::discretize::Discrete;
use super::half_car::{
    dof, Input, Matrices, OutputMap, OutputMatrix, Outputs, Quantity, State, StateSpace, NQ, NU, NX, OSC_COS, OSC_SIN,
};
use super::mode::{Boundary, DamperRegion, Event, EventKind, Mode, StopState, Watch};
use super::params::VehicleParams;
use super::ramp::Ramp;
use super::road::{Generator, Road, RoadParams};
use super::run_statistics::{RunStatistics, N_STATISTICS, STATISTICS_SIGNALS};
use super::InvalidParameter;

/// The signals a run reports, each a linear function of state and road input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    BodyHeave,
    BodyHeaveVelocity,
    BodyHeaveAcceleration,
    Pitch,
    PitchRate,
    PitchAcceleration,
    SeatAcceleration,
    EngineHeave,
    EngineAcceleration,
    EngineForce,
    MountTravel,
    FrontAxleHeave,
    FrontAxleAcceleration,
    RearAxleHeave,
    RearAxleAcceleration,
    FrontTravel,
    RearTravel,
    FrontTireLoad,
    RearTireLoad,
    WeightedSeat,
    WeightedPitch,
    FrontStopForce,
    RearStopForce,
    FrontDamperForce,
    RearDamperForce,
}

impl Signal {
    pub const ALL: [Signal; 25] = [
        Signal::BodyHeave,
        Signal::BodyHeaveVelocity,
        Signal::BodyHeaveAcceleration,
        Signal::Pitch,
        Signal::PitchRate,
        Signal::PitchAcceleration,
        Signal::SeatAcceleration,
        Signal::EngineHeave,
        Signal::EngineAcceleration,
        Signal::EngineForce,
        Signal::MountTravel,
        Signal::FrontAxleHeave,
        Signal::FrontAxleAcceleration,
        Signal::RearAxleHeave,
        Signal::RearAxleAcceleration,
        Signal::FrontTravel,
        Signal::RearTravel,
        Signal::FrontTireLoad,
        Signal::RearTireLoad,
        Signal::WeightedSeat,
        Signal::WeightedPitch,
        Signal::FrontStopForce,
        Signal::RearStopForce,
        Signal::FrontDamperForce,
        Signal::RearDamperForce,
    ];

    pub fn quantity(self) -> Quantity {
        use dof::*;
        use Quantity as Q;
        match self {
            Signal::BodyHeave => Q::Position(BODY),
            Signal::BodyHeaveVelocity => Q::Velocity(BODY),
            Signal::BodyHeaveAcceleration => Q::Acceleration(BODY),
            Signal::Pitch => Q::Position(PITCH),
            Signal::PitchRate => Q::Velocity(PITCH),
            Signal::PitchAcceleration => Q::Acceleration(PITCH),
            Signal::SeatAcceleration => Q::SeatAcceleration,
            Signal::EngineHeave => Q::Position(ENGINE),
            Signal::EngineAcceleration => Q::Acceleration(ENGINE),
            Signal::EngineForce => Q::EngineForce,
            Signal::MountTravel => Q::MountTravel,
            Signal::FrontAxleHeave => Q::Position(FRONT),
            Signal::FrontAxleAcceleration => Q::Acceleration(FRONT),
            Signal::RearAxleHeave => Q::Position(REAR),
            Signal::RearAxleAcceleration => Q::Acceleration(REAR),
            Signal::FrontTravel => Q::FrontTravel,
            Signal::RearTravel => Q::RearTravel,
            Signal::FrontTireLoad => Q::FrontTireLoad,
            Signal::RearTireLoad => Q::RearTireLoad,
            Signal::WeightedSeat => Q::WeightedSeat,
            Signal::WeightedPitch => Q::WeightedPitch,
            Signal::FrontStopForce => Q::FrontStopForce,
            Signal::RearStopForce => Q::RearStopForce,
            Signal::FrontDamperForce => Q::FrontDamperForce,
            Signal::RearDamperForce => Q::RearDamperForce,
        }
    }
}

/// Everything derived from the parameters and the internal step; rebuilt, never stored.
#[derive(Clone, Debug)]
struct Derived {
    /// The linear model's tyre loads (the lift-off check of the linear setting).
    front_tire: OutputMap,
    rear_tire: OutputMap,
    /// Static axle loads, N.
    static_loads: [f64; 2],
    /// The modes visited so far, by [`Mode::index`]: built when first entered (docs/model/contact.md), kept until a parameter
    /// changes.
    modes: Vec<Option<Box<ModeData>>>,
    limits: Limits,
}

impl Derived {
    fn new(p: &VehicleParams, h: f64) -> Self {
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

    fn base(&self) -> &ModeData {
        self.modes[0].as_deref().expect("the linear mode is built with the rest")
    }

    /// The data of `mode`, built on first use.
    fn mode(&mut self, p: &VehicleParams, h: f64, mode: Mode) -> &mut ModeData {
        self.modes[mode.index()].get_or_insert_with(|| Box::new(ModeData::new(p, h, mode)))
    }

    /// Modes built so far.
    fn modes_built(&self) -> usize {
        self.modes.iter().filter(|m| m.is_some()).count()
    }

    /// A copy with the linear mode and `mode` only, without their dyadic sub-steps: what a view that is read, never
    /// stepped, needs (a rough drive builds hundreds of modes of up to 37 discretisations each).
    fn for_reading(&self, mode: Mode) -> Self {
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

    fn clone_without_modes(&self) -> Self {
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
struct ModeData {
    ss: StateSpace,
    discrete: DiscreteCache,
    /// Row `i`: signal `i` of [`Signal::ALL`].
    outputs: OutputMatrix,
    /// The signals sampled at every grid point of the comfort window ([`SAMPLED`]), as one matrix evaluated in one
    /// pass: the same maps as those rows of `outputs`, so the same bits.
    sampled: OutputMatrix,
    /// Longest piece the switch search takes at once: ρ·T ≤ 1/2 with ρ the largest |eigenvalue| of the block,
    /// so that no switching function can turn twice unseen between its samples.
    max_piece: f64,
    /// Exact steps of `h/2ᵏ`, k = 1 … [`DYADIC_LEVELS`], built on first use: any time inside a step is reached
    /// by at most that many of them, so a located switch costs mat-vecs, not matrix exponentials.
    dyadic: Vec<Option<Box<Discrete>>>,
    switching: Switching,
}

/// What the switch search of one mode reads.
#[derive(Clone, Debug)]
struct Switching {
    /// The vehicle and engine-oscillator block (the first 12 states, on which no filter state acts): its Taylor
    /// series gives the exact solution anywhere inside a step, for locating switches.
    block: Block,
    /// The boundaries this mode can cross ([`Limits::watches`]), listed once: the search checks them.
    watches: Vec<Watch>,
    /// Their switching functions as the screen of every piece reads them.
    screen: Screen,
}

/// The signals taken at every grid point of the comfort window: the two weighted ones of the comfort figures, then
/// [`STATISTICS_SIGNALS`] (sixteen rows: four full groups of the output matrix).
const SAMPLED: [Signal; 2 + N_STATISTICS] = {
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
const SAMPLED_TIRE_LOADS: [(usize, Signal); 2] = [(10, Signal::FrontTireLoad), (11, Signal::RearTireLoad)];
const _: () = assert!(
    matches!(SAMPLED[SAMPLED_TIRE_LOADS[0].0], Signal::FrontTireLoad)
        && matches!(SAMPLED[SAMPLED_TIRE_LOADS[1].0], Signal::RearTireLoad)
);

/// Finest dyadic step `h/2³⁶` (1.5e-14 s at 1 ms): switching instants are resolved to it.
const DYADIC_LEVELS: u32 = 36;

/// The exact step of `h/2^level` (level 0: h).
fn dyadic_discrete<'a>(ss: &StateSpace, dyadic: &'a mut [Option<Box<Discrete>>], h: f64, level: u32) -> &'a Discrete {
    dyadic[level as usize].get_or_insert_with(|| Box::new(Discrete::new(ss, h / (1u64 << level) as f64)))
}

/// Levels of the dyadic pieces that make up `len` (≤ h), longest first, none longer than `max_piece`; what is left
/// below the finest level is dropped (< 1.5e-14 h).
fn dyadic_pieces(len: f64, h: f64, max_piece: f64) -> impl Iterator<Item = u32> {
    let quantum = h / (1u64 << DYADIC_LEVELS) as f64;
    let n = ((len / quantum).floor().max(0.0) as u64).min(1u64 << DYADIC_LEVELS);
    let mut coarsest = 0;
    while coarsest < DYADIC_LEVELS && h / (1u64 << coarsest) as f64 > max_piece {
        coarsest += 1;
    }
    (0..=DYADIC_LEVELS).flat_map(move |level| {
        let bit = 1u64 << (DYADIC_LEVELS - level);
        let pieces = if n & bit != 0 { 1u64 } else { 0 };
        // A piece longer than max_piece goes as 2^(coarsest − level) pieces of the coarsest level allowed.
        let (lv, count) = if level < coarsest { (coarsest, pieces << (coarsest - level)) } else { (level, pieces) };
        std::iter::repeat_n(lv, count as usize)
    })
}

/// The state after `tau` (rounded up to the finest dyadic level) from `x`, with the input `u0 + w·τ`, by exact
/// dyadic steps; and the time applied.
fn dyadic_advance(
    ss: &StateSpace,
    dyadic: &mut [Option<Box<Discrete>>],
    h: f64,
    x: &State,
    u0: &Input,
    w: &Input,
    tau: f64,
) -> (State, f64) {
    let quantum = h / (1u64 << DYADIC_LEVELS) as f64;
    let tau = (tau / quantum).ceil() * quantum;
    let mut x = *x;
    let mut applied = 0.0;
    for level in dyadic_pieces(tau, h, f64::INFINITY) {
        let u = u0 + w * applied;
        x = dyadic_discrete(ss, dyadic, h, level).step(&x, &u, w);
        applied += h / (1u64 << level) as f64;
    }
    (x, applied)
}

/// States of the vehicle and the engine oscillator.
const NB: usize = 2 * NQ + 2;
type BlockMatrix = SMatrix<f64, NB, NB>;
type BlockVector = SVector<f64, NB>;

#[derive(Clone, Debug)]
struct Block {
    a: BlockMatrix,
    b: SMatrix<f64, NB, NU>,
    bw: SMatrix<f64, NB, NU>,
    c0: BlockVector,
}

/// Terms of the Taylor series of the block's solution; with ρ·T ≤ 1/2 the remainder is below 0.5²¹/21! ≈ 1e-25.
const SERIES_TERMS: usize = 21;

impl ModeData {
    fn new(p: &VehicleParams, h: f64, mode: Mode) -> Self {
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

impl Block {
    /// Derivatives `x⁽ᵏ⁾(0)` of the block's exact solution from `x`, with the input `u + w·τ`.
    fn series(&self, x: &State, u: &Input, w: &Input) -> [BlockVector; SERIES_TERMS + 1] {
        let b = self;
        let mut d = [BlockVector::zeros(); SERIES_TERMS + 1];
        d[0] = x.fixed_rows::<NB>(0).into_owned();
        d[1] = b.a * d[0] + b.b * u + b.bw * w + b.c0;
        d[2] = b.a * d[1] + b.b * w;
        for k in 3..=SERIES_TERMS {
            d[k] = b.a * d[k - 1];
        }
        d
    }
}

/// The block state and its rate at `τ` from the series.
fn series_at(d: &[BlockVector; SERIES_TERMS + 1], tau: f64) -> (BlockVector, BlockVector) {
    let mut y = d[SERIES_TERMS];
    let mut dy = d[SERIES_TERMS];
    for k in (0..SERIES_TERMS).rev() {
        y = d[k] + y * (tau / (k + 1) as f64);
    }
    // ẏ(τ) = Σ d[k+1] τᵏ/k!
    for k in (0..SERIES_TERMS - 1).rev() {
        dy = d[k + 1] + dy * (tau / (k + 1) as f64);
    }
    (y, dy)
}

/// The switching quantities of one axle (docs/model/contact.md) at one instant.
#[derive(Clone, Copy, Debug)]
struct AxleSignals {
    /// Tyre force kt·δ + ct·δ̇ (total, N) and its rate.
    g: f64,
    dg: f64,
    /// kt·δ (N) and its rate.
    ktd: f64,
    dktd: f64,
    /// Suspension travel, compression + (m), its rate (the damper's velocity v, m/s) and v's rate (m/s²).
    s: f64,
    ds: f64,
    dds: f64,
}

/// Where the damper curve of one axle bends (docs/model/dampers.md), for the switch search.
#[derive(Clone, Copy, Debug)]
struct CurveBends {
    /// At v = 0 (r ≠ 1).
    zero: bool,
    /// At v = ±vk (h ≠ 1).
    knee: bool,
    /// vk, m/s.
    vk: f64,
}

/// Half-width of the band around v = 0 inside which the damper keeps its piece, m/s: a run at rest (v ≡ 0) does
/// not sit on its switching surface. Both pieces give 0 N there, so the force is the curve's to this velocity.
const DAMPER_ZERO_BAND: f64 = 1e-15;

/// What the switch search needs of the parameters.
#[derive(Clone, Copy, Debug)]
struct Limits {
    contact: bool,
    stops: bool,
    kt: f64,
    ct: f64,
    static_loads: [f64; 2],
    bump: [f64; 2],
    rebound: [f64; 2],
    a: f64,
    b: f64,
    curves: [CurveBends; 2],
    /// Some damper curve bends: the switch search needs the suspension accelerations.
    curved: bool,
}

impl Limits {
    fn new(p: &VehicleParams) -> Self {
        Self {
            contact: p.limits.unilateral_contact,
            stops: p.limits.stops,
            kt: 2.0 * p.tire.stiffness(),
            ct: p.tire.damping,
            static_loads: p.static_axle_loads(),
            bump: p.limits.bump_travel,
            rebound: p.limits.rebound_travel,
            a: p.front_axle,
            b: p.rear_axle,
            curves: p.dampers.map(|c| CurveBends {
                zero: c.bends_at_zero(),
                knee: c.bends_at_knee(),
                vk: c.knee_velocity,
            }),
            curved: p.dampers.iter().any(|c| c.is_curved()),
        }
    }

    /// Whether the switching functions' rates need the accelerations.
    fn needs_accelerations(&self) -> bool {
        self.ct != 0.0 || self.curved
    }

    /// From positions/velocities `y` (block state), the accelerations `acc` of the coordinates (only used with tyre
    /// damping or a curved damper), road `u` and its rate `w`.
    #[inline(always)]
    fn axle(&self, axle: usize, y: &[f64], acc: &[f64; NQ], u: &Input, w: &Input) -> AxleSignals {
        let i = [dof::FRONT, dof::REAR][axle];
        let (z, zd) = (y[i], y[NQ + i]);
        let ktd = self.static_loads[axle] + self.kt * (u[axle] - z);
        let dktd = self.kt * (w[axle] - zd);
        let (zb, th, zbd, thd) = (y[dof::BODY], y[dof::PITCH], y[NQ + dof::BODY], y[NQ + dof::PITCH]);
        // travel = −Δ: front −zb − aθ + zf, rear −zb + bθ + zr
        let arm = if axle == 0 { -self.a } else { self.b };
        AxleSignals {
            g: ktd + self.ct * (w[axle] - zd),
            dg: dktd - self.ct * acc[i],
            ktd,
            dktd,
            s: -zb + arm * th + z,
            ds: -zbd + arm * thd + zd,
            dds: -acc[dof::BODY] + arm * acc[dof::PITCH] + acc[i],
        }
    }

    /// The boundaries `mode` can cross.
    #[inline]
    fn watches(&self, mode: Mode) -> impl Iterator<Item = Watch> + '_ {
        (0..2).flat_map(move |axle| {
            let am = mode.axles[axle];
            let tyre = self.contact.then_some(Boundary::Tyre);
            let bump = (self.stops && am.stop != StopState::Rebound).then_some(Boundary::Bump);
            let rebound = (self.stops && am.stop != StopState::Bump).then_some(Boundary::Rebound);
            let c = self.curves[axle];
            // The bends next to the piece the damper is on (docs/model/dampers.md: only where the curve really bends).
            let (zero, comp_knee, reb_knee) = match am.damper {
                DamperRegion::CompressionLow => (c.zero, c.knee, c.knee && !c.zero),
                DamperRegion::CompressionHigh => (false, true, false),
                DamperRegion::ReboundLow => (true, false, c.knee),
                DamperRegion::ReboundHigh => (false, false, true),
            };
            let damper = [
                zero.then_some(Boundary::DamperZero),
                comp_knee.then_some(Boundary::CompressionKnee),
                reb_knee.then_some(Boundary::ReboundKnee),
            ];
            [tyre, bump, rebound].into_iter().chain(damper).flatten().map(move |boundary| Watch { axle, boundary })
        })
    }

    /// Switching function φ of `watch` in `mode` and its rate: the switch happens where φ falls to 0 or below.
    #[inline(always)]
    fn phi(&self, watch: Watch, mode: Mode, s: &AxleSignals) -> (f64, f64) {
        let am = mode.axles[watch.axle];
        let (bump, rebound) = (self.bump[watch.axle], self.rebound[watch.axle]);
        match watch.boundary {
            // On the road: the tyre force falls through 0. In the air: back on the road once both δ > 0 and
            // kt·δ + ct·δ̇ > 0, i.e. when min(kt·δ, kt·δ + ct·δ̇) rises through 0.
            Boundary::Tyre if !am.airborne => (s.g, s.dg),
            Boundary::Tyre if s.ktd <= s.g => (-s.ktd, -s.dktd),
            Boundary::Tyre => (-s.g, -s.dg),
            Boundary::Bump if am.stop == StopState::Bump => (s.s - bump, s.ds),
            Boundary::Bump => (bump - s.s, -s.ds),
            Boundary::Rebound if am.stop == StopState::Rebound => (-rebound - s.s, -s.ds),
            Boundary::Rebound => (s.s + rebound, s.ds),
            // Damper: φ is the velocity's distance to the bend, positive on the piece's own side.
            Boundary::DamperZero if am.damper == DamperRegion::ReboundLow => (DAMPER_ZERO_BAND - s.ds, -s.dds),
            Boundary::DamperZero => (s.ds + DAMPER_ZERO_BAND, s.dds),
            Boundary::CompressionKnee if am.damper == DamperRegion::CompressionHigh => {
                (s.ds - self.curves[watch.axle].vk, s.dds)
            }
            Boundary::CompressionKnee => (self.curves[watch.axle].vk - s.ds, -s.dds),
            Boundary::ReboundKnee if am.damper == DamperRegion::ReboundHigh => {
                (-self.curves[watch.axle].vk - s.ds, -s.dds)
            }
            Boundary::ReboundKnee => (s.ds + self.curves[watch.axle].vk, s.dds),
        }
    }
}

/// [`AxleSignals`] as the array the [`Screen`] indexes, in the field order (and a zero: eight, so that an index
/// masked to 0…7 needs no bounds check).
type SignalArray = [f64; 8];
const G: usize = 0;
const DG: usize = 1;
const KTD: usize = 2;
const DKTD: usize = 3;
const S: usize = 4;
const DS: usize = 5;
const DDS: usize = 6;

impl AxleSignals {
    #[inline(always)]
    fn values(&self) -> SignalArray {
        [self.g, self.dg, self.ktd, self.dktd, self.s, self.ds, self.dds, 0.0]
    }
}

/// One switching function of a mode as the screen reads it: φ = sign·S[value] + offset, φ' = sign·S[rate], with
/// S an axle's [`SignalArray`] and sign ±1: [`Limits::phi`]'s arithmetic (a − b is a + (−b) in IEEE), so the same
/// values, decided without a match per boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ScreenRow {
    axle: usize,
    value: usize,
    rate: usize,
    sign: f64,
    offset: f64,
}

/// The screen of one mode: a row per boundary on its list, two for a tyre in the air (its φ is the larger of
/// −kt·δ and −(kt·δ + ct·δ̇), each with its own rate; a piece is near if either is).
#[derive(Clone, Debug, PartialEq)]
struct Screen {
    rows: Vec<ScreenRow>,
}

impl Screen {
    fn new(limits: &Limits, mode: Mode, watches: &[Watch]) -> Self {
        let rows = watches.iter().flat_map(|&w| Self::rows_of(limits, mode, w)).collect();
        Self { rows }
    }

    /// [`Limits::phi`] of `watch` in `mode` as rows.
    fn rows_of(limits: &Limits, mode: Mode, watch: Watch) -> Vec<ScreenRow> {
        let axle = watch.axle;
        let am = mode.axles[axle];
        let (bump, rebound, vk) = (limits.bump[axle], limits.rebound[axle], limits.curves[axle].vk);
        let row = |value, rate, sign, offset| ScreenRow { axle, value, rate, sign, offset };
        match watch.boundary {
            Boundary::Tyre if !am.airborne => vec![row(G, DG, 1.0, 0.0)],
            Boundary::Tyre => vec![row(KTD, DKTD, -1.0, 0.0), row(G, DG, -1.0, 0.0)],
            Boundary::Bump if am.stop == StopState::Bump => vec![row(S, DS, 1.0, -bump)],
            Boundary::Bump => vec![row(S, DS, -1.0, bump)],
            Boundary::Rebound if am.stop == StopState::Rebound => vec![row(S, DS, -1.0, -rebound)],
            Boundary::Rebound => vec![row(S, DS, 1.0, rebound)],
            Boundary::DamperZero if am.damper == DamperRegion::ReboundLow => {
                vec![row(DS, DDS, -1.0, DAMPER_ZERO_BAND)]
            }
            Boundary::DamperZero => vec![row(DS, DDS, 1.0, DAMPER_ZERO_BAND)],
            Boundary::CompressionKnee if am.damper == DamperRegion::CompressionHigh => vec![row(DS, DDS, 1.0, -vk)],
            Boundary::CompressionKnee => vec![row(DS, DDS, -1.0, vk)],
            Boundary::ReboundKnee if am.damper == DamperRegion::ReboundHigh => vec![row(DS, DDS, -1.0, -vk)],
            Boundary::ReboundKnee => vec![row(DS, DDS, 1.0, vk)],
        }
    }

    /// Whether the piece of length `t` with signals `s0` at its start and `s1` at its end is far from every
    /// boundary: for each row, min φ > 2·max|φ'|·t, [`find_switch`]'s test. A tyre in the air is near here whenever
    /// it is near by its φ (for each end the larger value and that value's rate; if the rate with the larger
    /// magnitude is one row's, that row's test holds), so the search is entered at least as often as the test on
    /// φ itself asks (for finite signals).
    ///
    /// The test is spelt as four comparisons, which is the same answer for every input, NaN included (`min` and
    /// `max` pass over a NaN; a comparison with one is false; and max(2|d0|t, 2|d1|t) = 2·max(|d0|, |d1|)·t, rounding
    /// being monotone), without `min`'s and `max`'s NaN handling.
    #[inline]
    fn clear(&self, s0: &[SignalArray; 2], s1: &[SignalArray; 2], t: f64) -> bool {
        self.rows.iter().all(|r| {
            let (a, b) = (&s0[r.axle & 1], &s1[r.axle & 1]);
            let (v, k) = (r.value & 7, r.rate & 7);
            let (f0, f1) = (r.sign * a[v] + r.offset, r.sign * b[v] + r.offset);
            let (b0, b1) = (2.0 * (r.sign * a[k]).abs() * t, 2.0 * (r.sign * b[k]).abs() * t);
            !((f0 <= b0) | (f0 <= b1) | (f1 <= b0) | (f1 <= b1))
        })
    }
}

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

/// A run in progress.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Simulation {
    params: VehicleParams,
    road: Road,
    /// Internal step h, s.
    h: f64,
    /// Start time t0, s.
    t0: f64,
    /// Index of the last grid point at or before `t`.
    n: u64,
    /// Current time (a communication point), s.
    t: f64,
    /// Whether `t` is grid point `n` (as opposed to inside the cell after it).
    on_grid: bool,
    x: State,
    /// Road heights at grid point n+1, once sampled.
    u_next: Option<Input>,
    /// Road heights at `t` and their rate on the current cell.
    u_t: Input,
    w: Input,
    /// Distance travelled by the front wheel, m.
    distance: f64,
    /// Speed, m/s (input, held or ramped).
    speed: Ramp,
    /// Front road height for the External generator, m (input, held or ramped).
    height_input: Ramp,
    /// A tyre has left the road (with unilateral contact), or its dynamic load has reached minus its static load
    /// (in the linear setting).
    lift_off: bool,
    /// The mode of docs/model/contact.md (always the linear one with contact and stops off).
    mode: Mode,
    /// The boundary crossed at the current time, if any: it is not crossed back before the run has moved on.
    just_switched: Option<Watch>,
    /// Time each tyre has spent off the road, s.
    airborne_time: [f64; 2],
    /// When each tyre's present flight began, s.
    flight_start: [f64; 2],
    lift_off_count: u64,
    stop_contact_count: u64,
    /// Moves of either damper onto another piece of its curve since the start (docs/model/dampers.md).
    damper_switch_count: u64,
    /// Events since the last [`Simulation::take_events`].
    #[serde(skip)]
    events: Vec<Event>,
    /// A rate view ([`Simulation::rate_view`]): outputs read without their constant terms.
    #[serde(skip)]
    rate_only: bool,
    /// Comfort figures count grid samples from this time on, s.
    comfort_start: f64,
    seat_comfort: RunningStatistics,
    pitch_comfort: RunningStatistics,
    /// RMS, minimum and maximum of [`STATISTICS_SIGNALS`] over the same grid samples as the comfort figures.
    run_statistics: RunStatistics,
    advisories_reported: Advisories,
    #[serde(skip)]
    derived: Option<Derived>,
}

impl Simulation {
    /// Start a run at `t0` with the vehicle at rest in static equilibrium on the initial road heights,
    /// with the engine's periodic steady response already established (no start-up jolt).
    pub fn new(
        params: &VehicleParams,
        road: &RoadParams,
        internal_step: f64,
        t0: f64,
        speed: f64,
        height_input: f64,
    ) -> Result<Self, InvalidParameter> {
        params.validate()?;
        check_internal_step(internal_step)?;
        check_speed(speed)?;
        check_height(height_input)?;
        if !t0.is_finite() {
            return Err(InvalidParameter::new("startTime", t0, "must be a finite number"));
        }
        let mut road = Road::new(road, params.wheelbase())?;
        let u0 = Input::from(road.heights(0.0, height_input));
        let derived = Derived::new(params, internal_step);
        let x = initial_state(params, &derived.base().ss, &u0, t0);
        Ok(Self {
            params: params.clone(),
            road,
            h: internal_step,
            t0,
            n: 0,
            t: t0,
            on_grid: true,
            x,
            u_next: None,
            u_t: u0,
            w: Input::zeros(),
            distance: 0.0,
            speed: Ramp::new(speed, t0, 0.0),
            height_input: Ramp::new(height_input, t0, f64::NEG_INFINITY),
            lift_off: false,
            mode: Mode::BASE,
            just_switched: None,
            airborne_time: [0.0; 2],
            flight_start: [t0; 2],
            lift_off_count: 0,
            stop_contact_count: 0,
            damper_switch_count: 0,
            events: Vec::new(),
            rate_only: false,
            comfort_start: t0,
            seat_comfort: RunningStatistics::new(internal_step),
            pitch_comfort: RunningStatistics::new(internal_step),
            run_statistics: RunStatistics::default(),
            advisories_reported: Advisories::default(),
            derived: Some(derived),
        })
        .map(|mut sim: Simulation| {
            sim.settle();
            sim
        })
    }

    /// Check a run that did not come from [`Simulation::new`] (a deserialized FMU state): every parameter by
    /// its rule and every number finite, so a corrupt but well-formed state is refused, not run.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        self.params.validate()?;
        self.road.params().validate()?;
        check_internal_step(self.h)?;
        check_speed(self.speed.at(self.t))?;
        let finite = [self.t0, self.t, self.distance, self.comfort_start]
            .into_iter()
            .chain(self.airborne_time)
            .chain(self.flight_start)
            .chain(self.x.iter().copied())
            .chain(self.u_t.iter().copied())
            .chain(self.w.iter().copied())
            .all(f64::is_finite);
        let l = &self.params.limits;
        let mode_possible = self.mode.axles.iter().zip(&self.params.dampers).all(|(a, c)| {
            (l.unilateral_contact || !a.airborne) && (l.stops || a.stop == StopState::Free) && c.has_piece(a.damper)
        });
        if !finite
            || !mode_possible
            || !self.run_statistics.is_valid()
            || self.airborne_time.iter().any(|t| *t < 0.0)
            || self.road.wheelbase() != self.params.wheelbase()
        {
            return Err(InvalidParameter::new(
                "FMU state",
                "corrupt",
                "its run has non-finite values or a road that does not fit the vehicle",
            ));
        }
        self.check_target(self.t)
    }

    /// Rebuild what is not stored (after deserialization); idempotent.
    pub fn rebuild(&mut self) {
        if self.derived.is_none() {
            self.derived = Some(Derived::new(&self.params, self.h));
        }
        let (p, h, mode) = (&self.params, self.h, self.mode);
        self.derived.as_mut().expect("built above").mode(p, h, mode);
    }

    fn derived(&mut self) -> &mut Derived {
        self.rebuild();
        self.derived.as_mut().expect("rebuilt above")
    }

    /// Change tunable parameters; the discretisation is rebuilt only if they differ from those in force.
    pub fn set_params(&mut self, params: &VehicleParams) -> Result<(), InvalidParameter> {
        if *params != self.params {
            params.validate()?;
            if params.wheelbase() != self.params.wheelbase() {
                return Err(InvalidParameter::new(
                    "geometry.frontAxle",
                    params.front_axle,
                    "the wheelbase cannot change during a run (the road under the rear wheel depends on it)",
                ));
            }
            self.params = params.clone();
            self.derived = None;
            self.rebuild();
            // A new tyre rate moves the static compression, a new stop rate nothing of the modes' boundaries;
            // either way the mode must fit the state.
            self.settle();
        }
        Ok(())
    }

    /// A new speed acts from now on: a road sample already taken for the next grid point (at the distance the
    /// old speed predicted) is taken again.
    pub fn set_speed(&mut self, v: f64) -> Result<(), InvalidParameter> {
        check_speed(v)?;
        if v != self.speed.at(self.t) || self.speed.rate() != 0.0 {
            self.speed.set(v, self.t);
            self.u_next = None;
        }
        Ok(())
    }

    /// The speed changes at `a` m/s² from now on (until it is set again); it stops at 0, it does not reverse.
    pub fn set_speed_rate(&mut self, a: f64) -> Result<(), InvalidParameter> {
        if !a.is_finite() {
            return Err(InvalidParameter::new("der(vehicle.speed)", a, "must be a finite number"));
        }
        self.speed.set_rate(a, self.t);
        self.u_next = None;
        Ok(())
    }

    /// The External road height changes at `r` m/s from now on (until it is set again).
    pub fn set_height_rate(&mut self, r: f64) -> Result<(), InvalidParameter> {
        if !r.is_finite() {
            return Err(InvalidParameter::new("der(road.heightInput)", r, "must be a finite number"));
        }
        self.height_input.set_rate(r, self.t);
        self.refresh_external_front();
        Ok(())
    }

    /// Speed now, m/s.
    pub fn speed(&self) -> f64 {
        self.speed.at(self.t)
    }

    /// A run whose signals read as the time derivatives of this run's signals now: every signal is linear in
    /// `(x, u, u̇)`, so its rate is the same map applied to `(ẋ, u̇, 0)`; the distance reads as the speed; the
    /// comfort statistics, which change only at grid samples, read 0. The rate of the road input is that of
    /// the cell just integrated (a left derivative at grid points).
    pub fn rate_view(&self) -> Simulation {
        let mut derived = match &self.derived {
            Some(d) => d.for_reading(self.mode),
            None => Derived::new(&self.params, self.h),
        };
        let ss = &derived.mode(&self.params, self.h, self.mode).ss;
        let x_rate = ss.a * self.x + ss.b * self.u_t + ss.bw * self.w + ss.c0;
        let airborne_rate = self.mode.axles.map(|a| if a.airborne { 1.0 } else { 0.0 });
        // The view reads no road: an empty External record stands in for the generator and its caches.
        let detached = RoadParams { generator: Generator::External, ..self.road.params().clone() };
        Simulation {
            params: self.params.clone(),
            road: Road::new(&detached, self.road.wheelbase()).expect("the road's own parameters are valid"),
            h: self.h,
            t0: self.t0,
            n: self.n,
            t: self.t,
            on_grid: self.on_grid,
            x: x_rate,
            u_next: None,
            u_t: self.w,
            w: Input::zeros(),
            distance: self.speed.at(self.t),
            speed: self.speed,
            height_input: self.height_input,
            lift_off: self.lift_off,
            mode: self.mode,
            just_switched: self.just_switched,
            airborne_time: airborne_rate,
            flight_start: self.flight_start,
            lift_off_count: self.lift_off_count,
            stop_contact_count: self.stop_contact_count,
            damper_switch_count: self.damper_switch_count,
            events: Vec::new(),
            rate_only: true,
            comfort_start: self.comfort_start,
            seat_comfort: RunningStatistics::new(self.h),
            pitch_comfort: RunningStatistics::new(self.h),
            run_statistics: RunStatistics::default(),
            advisories_reported: self.advisories_reported,
            derived: Some(derived),
        }
    }

    /// External road: the front wheel is on the new height from now on (FMI: an input holds from the
    /// communication point at which it is set), and the rear wheel will see that height one wheelbase later.
    pub fn set_height_input(&mut self, h: f64) -> Result<(), InvalidParameter> {
        check_height(h)?;
        self.height_input.set(h, self.t);
        self.refresh_external_front();
        Ok(())
    }

    /// After the External input changed at `t`: the front wheel is on it now, and the newest road record (the
    /// wheel's current grid point, or the next one if already sampled) takes the new input's value there.
    fn refresh_external_front(&mut self) {
        if self.road.params().generator != Generator::External {
            return;
        }
        self.u_t[0] = self.height_input.at(self.t);
        let t_next = self.grid_time(self.n + 1);
        if let Some(u) = &mut self.u_next {
            u[0] = self.height_input.at(t_next);
            self.road.amend_external_front(u[0]);
        } else if self.on_grid {
            self.road.amend_external_front(self.u_t[0]);
        }
        // The tyre sees the new height at once: it may now be off the road, or on it.
        self.settle();
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    /// Comfort figures count from `t` on (before the run is advanced; default: the start time).
    pub fn set_comfort_start(&mut self, t: f64) -> Result<(), InvalidParameter> {
        if !t.is_finite() {
            return Err(InvalidParameter::new("comfort.startTime", t, "must be a finite number"));
        }
        self.comfort_start = t;
        Ok(())
    }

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

    pub fn distance(&self) -> f64 {
        self.distance
    }

    pub fn road_heights(&self) -> [f64; 2] {
        [self.u_t[0], self.u_t[1]]
    }

    pub fn lift_off(&self) -> bool {
        self.lift_off
    }

    pub fn state(&self) -> &State {
        &self.x
    }

    pub fn params(&self) -> &VehicleParams {
        &self.params
    }

    pub fn internal_step(&self) -> f64 {
        self.h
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

    /// [`SAMPLED`] now, in one pass: the bits [`Simulation::output`] gives each.
    fn sampled_signals(&self) -> [f64; SAMPLED.len()] {
        self.with_mode_data(|md| {
            let mut y = [0.0; SAMPLED.len()];
            md.sampled.eval_all(&self.x, &self.u_t, &self.w, self.rate_only, &mut y);
            for (i, signal) in SAMPLED_TIRE_LOADS {
                if let Some(floor) = self.tire_load_floor(signal as usize) {
                    y[i] = y[i].max(floor);
                }
            }
            y
        })
    }

    /// RMS, minimum and maximum of [`STATISTICS_SIGNALS`] over the grid samples of the comfort window so far (in a
    /// rate view: none, so every figure reads 0, their rate between grid samples).
    pub fn run_statistics(&self) -> &RunStatistics {
        &self.run_statistics
    }

    fn with_mode_data<T>(&self, f: impl FnOnce(&ModeData) -> T) -> T {
        match self.derived.as_ref().and_then(|d| d.modes[self.mode.index()].as_deref()) {
            Some(md) => f(md),
            None => f(&ModeData::new(&self.params, self.h, self.mode)),
        }
    }

    /// For signal `i` of [`Signal::ALL`], if it is a tyre load of unilateral contact: its least value. A tyre never
    /// pulls: right at a located switch the contact mode's value can read a hair below. Rates are not floored.
    #[inline]
    fn tire_load_floor(&self, i: usize) -> Option<f64> {
        let axle = match i {
            _ if self.rate_only || !self.params.limits.unilateral_contact => return None,
            i if i == Signal::FrontTireLoad as usize => 0,
            i if i == Signal::RearTireLoad as usize => 1,
            _ => return None,
        };
        Some(-self.params.static_axle_loads()[axle])
    }

    /// The mode of docs/model/contact.md now.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Whether the front (0) or rear (1) tyre touches the road now.
    pub fn in_contact(&self, axle: usize) -> bool {
        !self.mode.axles[axle].airborne
    }

    /// Time the front (0) or rear (1) tyre has spent off the road since the start, s (in a rate view: its rate).
    pub fn airborne_time(&self, axle: usize) -> f64 {
        self.airborne_time[axle]
    }

    /// Lift-offs of either tyre since the start.
    pub fn lift_off_count(&self) -> u64 {
        self.lift_off_count
    }

    /// Stop engagements (bump or rebound) of either axle since the start.
    pub fn stop_contact_count(&self) -> u64 {
        self.stop_contact_count
    }

    /// Moves of either damper onto another piece of its curve since the start (docs/model/dampers.md).
    pub fn damper_switch_count(&self) -> u64 {
        self.damper_switch_count
    }

    /// The events located since the last call, oldest first.
    pub fn take_events(&mut self) -> Vec<Event> {
        std::mem::take(&mut self.events)
    }

    /// Modes whose discretisation has been built since the parameters last changed.
    pub fn modes_built(&self) -> usize {
        self.derived.as_ref().map_or(0, Derived::modes_built)
    }

    fn grid_time(&self, n: u64) -> f64 {
        self.t0 + n as f64 * self.h
    }

    /// Whether `advance_to(target)` can be done: a finite target on a grid whose index stays exact.
    pub fn check_target(&self, target: f64) -> Result<(), InvalidParameter> {
        let steps = (target - self.t0) / self.h;
        if target.is_finite() && steps < MAX_GRID_STEPS {
            Ok(())
        } else {
            Err(InvalidParameter::new(
                "communication point",
                target,
                format!(
                    "the run can reach at most t0 + {MAX_GRID_STEPS:e} internal steps ({} s at solver.internalStep = {} s)",
                    self.t0 + MAX_GRID_STEPS * self.h,
                    self.h
                ),
            ))
        }
    }

    /// Advance to `target` (≥ the current time, checked by [`Self::check_target`]).
    pub fn advance_to(&mut self, target: f64) -> StepReport {
        let mut report = StepReport::default();
        // A target this close to a grid point is that grid point, whatever the importer's rounding of time
        // (fmpy passes k·H, libcosim whole nanoseconds, others accumulate t += H).
        let snap = 1e-6 * self.h + 4.0 * f64::EPSILON * target.abs();
        loop {
            let t_grid = self.grid_time(self.n + 1);
            let reaches_grid = target >= t_grid - snap;
            let end = if reaches_grid { t_grid } else { target };
            let full = self.on_grid && reaches_grid;
            let dt = if full { self.h } else { end - self.t };
            if dt > 0.0 {
                let u_next = match self.u_next {
                    Some(u) => u,
                    None => {
                        let x_next = self.distance + self.speed.integral(self.t, t_grid);
                        let u = Input::from(self.road.heights(x_next, self.height_input.at(t_grid)));
                        self.u_next = Some(u);
                        u
                    }
                };
                // The input runs on a straight line from its value now to the next grid sample.
                let w = (u_next - self.u_t) / if full { self.h } else { t_grid - self.t };
                if self.params.switches() {
                    if !(full && self.full_step_clear(&w)) {
                        self.integrate_switching(dt, full, &w);
                    }
                } else {
                    let (x, u_t) = (self.x, self.u_t);
                    let md = self.derived().modes[0].as_deref_mut().expect("the linear mode is always built");
                    let (ss, discrete) = (&md.ss, &mut md.discrete);
                    let x_new = if full {
                        discrete.full.step(&x, &u_t, &w)
                    } else {
                        discrete.partial(ss, dt).step(&x, &u_t, &w)
                    };
                    self.x = x_new;
                }
                self.w = w;
                self.distance += self.speed.integral(self.t, end);
                self.u_t = if reaches_grid { u_next } else { self.u_t + w * dt };
            }
            if reaches_grid {
                self.n += 1;
                self.u_next = None;
                self.on_grid = true;
                self.t = t_grid;
                if report.lift_off.is_none() && !self.params.limits.unilateral_contact {
                    report.lift_off = self.check_lift_off();
                }
                if t_grid >= self.comfort_start - snap {
                    let y = self.sampled_signals();
                    self.seat_comfort.push(y[0]);
                    self.pitch_comfort.push(y[1]);
                    let rest: &[f64; N_STATISTICS] = y[2..].try_into().expect("the statistics' signals follow");
                    self.run_statistics.push(rest);
                }
                // Reached: the run stays on the grid time, not the importer's rounding of it.
                if (target - t_grid).abs() <= snap {
                    report.new_advisories = self.new_advisories();
                    return report;
                }
            } else {
                self.t = target;
                self.on_grid = false;
                report.new_advisories = self.new_advisories();
                return report;
            }
        }
    }

    /// [`Self::integrate_switching`]'s answer for a whole grid cell that its first piece covers, taken without the
    /// general path's bookkeeping when the screen finds every boundary far (almost every step): the same step, the
    /// same screen, the same bits. `false`, with nothing changed, where the general path must take the cell.
    #[inline]
    fn full_step_clear(&mut self, w: &Input) -> bool {
        let Some(derived) = self.derived.as_mut() else { return false };
        let Some(md) = derived.modes[self.mode.index()].as_deref() else { return false };
        // `integrate_switching` takes the cell in one piece exactly when dt ≤ max_piece; where the two tests could
        // round apart, the general path decides.
        if self.just_switched.is_some() || self.h > md.max_piece {
            return false;
        }
        let u0 = self.u_t + w * 0.0;
        let x1 = md.discrete.full.step(&self.x, &u0, w);
        if !screen_clear(&derived.limits, &md.switching, &self.x, &x1, &u0, w, self.h) {
            return false;
        }
        self.x = x1;
        add_airborne(&mut self.airborne_time, self.mode, self.h);
        true
    }

    /// One step of `dt` (a whole cell if `full`) from the current time with the input `u_t + w·τ`, through the modes
    /// of docs/model/contact.md. Each piece is exact in its mode; where a switching function crosses 0 the instant is located on
    /// the exact solution (the block's Taylor series), the state is taken there by exact steps of dyadic lengths
    /// `h/2ᵏ` (matrix exponentials cached per mode), and the step is continued in the new mode.
    fn integrate_switching(&mut self, dt: f64, full: bool, w: &Input) {
        let (p, h) = (&self.params, self.h);
        let limits = self.derived.get_or_insert_with(|| Derived::new(p, h)).limits;
        let (t_start, u_start) = (self.t, self.u_t);
        let mut x = self.x;
        let mut done;
        let mut switches = 0;
        // Until the first switch the step is the grid's own: cached discretisations, as in the linear model.
        let first = {
            let mode = self.mode;
            let md = self.derived.as_mut().expect("built above").mode(p, h, mode);
            let ModeData { ss, discrete, max_piece, dyadic, switching, .. } = md;
            let pieces = (dt / *max_piece).ceil().max(1.0);
            let piece = dt / pieces;
            let d: &Discrete = if full && pieces == 1.0 { &discrete.full } else { discrete.partial(ss, piece) };
            let mut hit = None;
            for k in 0..pieces as usize {
                let offset = k as f64 * piece;
                let u0 = u_start + w * offset;
                let x1 = d.step(&x, &u0, w);
                match find_switch(&limits, mode, switching, &x, &x1, &u0, w, piece, self.just_switched) {
                    None => {
                        x = x1;
                        add_airborne(&mut self.airborne_time, mode, piece);
                        self.just_switched = None;
                    }
                    Some((tau, watch)) => {
                        let (x_at, applied) = dyadic_advance(ss, dyadic, h, &x, &u0, w, tau);
                        x = x_at;
                        add_airborne(&mut self.airborne_time, mode, applied);
                        hit = Some((offset + applied, watch));
                        break;
                    }
                }
            }
            hit
        };
        if let Some((at, watch)) = first {
            done = at;
            switches += 1;
            self.switch(watch, t_start + at, &limits);
            // The rest of the step in dyadic pieces, each searched, until no switch is left in it.
            'rest: loop {
                let mode = self.mode;
                let (p, h) = (&self.params, self.h);
                let md = self.derived.as_mut().expect("built above").mode(p, h, mode);
                let ModeData { ss, max_piece, dyadic, switching, .. } = md;
                let mut hit = None;
                for level in dyadic_pieces(dt - done, h, *max_piece) {
                    let len = h / (1u64 << level) as f64;
                    let u0 = u_start + w * done;
                    let x1 = dyadic_discrete(ss, dyadic, h, level).step(&x, &u0, w);
                    let found = if switches < MAX_SWITCHES_PER_STEP {
                        find_switch(&limits, mode, switching, &x, &x1, &u0, w, len, self.just_switched)
                    } else {
                        None
                    };
                    match found {
                        None => {
                            x = x1;
                            done += len;
                            add_airborne(&mut self.airborne_time, mode, len);
                            self.just_switched = None;
                        }
                        Some((tau, watch)) => {
                            let (x_at, applied) = dyadic_advance(ss, dyadic, h, &x, &u0, w, tau);
                            x = x_at;
                            done += applied;
                            add_airborne(&mut self.airborne_time, mode, applied);
                            hit = Some(watch);
                            break;
                        }
                    }
                }
                match hit {
                    Some(watch) => {
                        switches += 1;
                        self.switch(watch, t_start + done, &limits);
                    }
                    None => break 'rest,
                }
            }
        }
        self.x = x;
        let (p, h, mode) = (&self.params, self.h, self.mode);
        self.derived.as_mut().expect("built above").mode(p, h, mode);
    }

    /// Cross `watch`'s boundary at time `t`: the new mode, the counters and the event.
    fn switch(&mut self, watch: Watch, t: f64, limits: &Limits) {
        let axle = watch.axle;
        let am = &mut self.mode.axles[axle];
        let kind = match watch.boundary {
            Boundary::Tyre if !am.airborne => {
                am.airborne = true;
                self.lift_off = true;
                self.lift_off_count += 1;
                self.flight_start[axle] = t;
                EventKind::LiftOff
            }
            Boundary::Tyre => {
                am.airborne = false;
                EventKind::Landing { airborne: t - self.flight_start[axle] }
            }
            Boundary::Bump if am.stop == StopState::Bump => {
                am.stop = StopState::Free;
                EventKind::StopRelease { bump: true }
            }
            Boundary::Bump => {
                am.stop = StopState::Bump;
                self.stop_contact_count += 1;
                EventKind::StopContact { bump: true }
            }
            Boundary::Rebound if am.stop == StopState::Rebound => {
                am.stop = StopState::Free;
                EventKind::StopRelease { bump: false }
            }
            Boundary::Rebound => {
                am.stop = StopState::Rebound;
                self.stop_contact_count += 1;
                EventKind::StopContact { bump: false }
            }
            Boundary::DamperZero | Boundary::CompressionKnee | Boundary::ReboundKnee => {
                use DamperRegion::*;
                am.damper = match (watch.boundary, am.damper) {
                    (Boundary::DamperZero, ReboundLow) => CompressionLow,
                    (Boundary::DamperZero, _) => ReboundLow,
                    (Boundary::CompressionKnee, CompressionHigh) => CompressionLow,
                    (Boundary::CompressionKnee, _) => CompressionHigh,
                    (Boundary::ReboundKnee, ReboundHigh) if limits.curves[axle].zero => ReboundLow,
                    (Boundary::ReboundKnee, ReboundHigh) => CompressionLow,
                    _ => ReboundHigh,
                };
                self.damper_switch_count += 1;
                self.just_switched = Some(watch);
                return;
            }
        };
        self.just_switched = Some(watch);
        self.events.push(Event { time: t, axle, kind });
    }

    /// Make the mode fit the state now (at the start, after an input jump or a parameter change): every boundary
    /// already crossed is switched at the current time.
    fn settle(&mut self) {
        // A curve made straighter has lost pieces: start again from the first, the search below finds the right one.
        for (a, c) in self.mode.axles.iter_mut().zip(&self.params.dampers) {
            if !c.has_piece(a.damper) {
                a.damper = DamperRegion::CompressionLow;
            }
        }
        if !self.params.switches() {
            return;
        }
        let (p, h) = (&self.params, self.h);
        let limits = self.derived.get_or_insert_with(|| Derived::new(p, h)).limits;
        for _ in 0..MAX_SWITCHES_PER_STEP {
            let mode = self.mode;
            let (p, h) = (&self.params, self.h);
            let md = self.derived.get_or_insert_with(|| Derived::new(p, h)).mode(p, h, mode);
            let acc = accelerations(&md.switching.block, &self.x, &self.u_t, &self.w, &limits);
            let crossed = limits.watches(mode).find(|wt| {
                let sig = limits.axle(wt.axle, self.x.as_slice(), &acc, &self.u_t, &self.w);
                Some(*wt) != self.just_switched && limits.phi(*wt, mode, &sig).0 <= 0.0
            });
            match crossed {
                Some(wt) => self.switch(wt, self.t, &limits),
                None => break,
            }
        }
        let (p, h, mode) = (&self.params, self.h, self.mode);
        self.derived.get_or_insert_with(|| Derived::new(p, h)).mode(p, h, mode);
    }

    fn new_advisories(&mut self) -> Advisories {
        let seat = &self.seat_comfort;
        if seat.duration() < seat.tau() {
            return Advisories::default();
        }
        let now = seat.advisories();
        let done = &mut self.advisories_reported;
        let new = Advisories {
            crest_factor_above_9: now.crest_factor_above_9 && !done.crest_factor_above_9,
            mtvv_ratio_above_1_5: now.mtvv_ratio_above_1_5 && !done.mtvv_ratio_above_1_5,
            vdv_ratio_above_1_75: now.vdv_ratio_above_1_75 && !done.vdv_ratio_above_1_75,
        };
        done.crest_factor_above_9 |= now.crest_factor_above_9;
        done.mtvv_ratio_above_1_5 |= now.mtvv_ratio_above_1_5;
        done.vdv_ratio_above_1_75 |= now.vdv_ratio_above_1_75;
        new
    }

    fn check_lift_off(&mut self) -> Option<(f64, usize, f64, f64)> {
        if self.lift_off {
            return None;
        }
        let (x, u, w, t) = (self.x, self.u_t, self.w, self.t);
        let d = self.derived();
        let loads = [d.front_tire.eval(&x, &u, &w), d.rear_tire.eval(&x, &u, &w)];
        let statics = d.static_loads;
        for axle in 0..2 {
            if loads[axle] <= -statics[axle] {
                self.lift_off = true;
                return Some((t, axle, loads[axle], statics[axle]));
            }
        }
        None
    }
}

/// A guard against a run that switches without end inside one step (it never has; the search then rests).
const MAX_SWITCHES_PER_STEP: usize = 1000;

fn add_airborne(total: &mut [f64; 2], mode: Mode, dt: f64) {
    for (t, a) in total.iter_mut().zip(mode.axles) {
        if a.airborne {
            *t += dt;
        }
    }
}

/// Accelerations of the coordinates (needed only with tyre damping or a curved damper, where the switching
/// functions' rates depend on them; else zeros).
#[inline]
fn accelerations(b: &Block, x: &State, u: &Input, w: &Input, limits: &Limits) -> [f64; NQ] {
    if !limits.needs_accelerations() {
        return [0.0; NQ];
    }
    block_accelerations(b, x, u, w)
}

#[inline(never)]
fn block_accelerations(b: &Block, x: &State, u: &Input, w: &Input) -> [f64; NQ] {
    let y = x.fixed_rows::<NB>(0);
    std::array::from_fn(|i| {
        let r = NQ + i;
        (b.a.row(r) * y)[0] + (b.b.row(r) * u)[0] + (b.bw.row(r) * w)[0] + b.c0[r]
    })
}

/// The first switch inside the piece `[0, T]` from `x` (reaching `x1`) in `mode`, as `(τ, boundary)`.
///
/// Each boundary's function φ is sampled at both ends with its rate; only if it is across, or near enough that
/// it could dip across in between (min φ ≤ 2·max|φ'|·T), is the exact solution searched, on its Taylor series.
#[allow(clippy::too_many_arguments)]
fn find_switch(
    limits: &Limits,
    mode: Mode,
    sw: &Switching,
    x: &State,
    x1: &State,
    u0: &Input,
    w: &Input,
    t_piece: f64,
    just_switched: Option<Watch>,
) -> Option<(f64, Watch)> {
    if just_switched.is_none() && screen_clear(limits, sw, x, x1, u0, w, t_piece) {
        return None;
    }
    let block = &sw.block;
    let u1 = u0 + w * t_piece;
    let acc0 = accelerations(block, x, u0, w, limits);
    let acc1 = accelerations(block, x1, &u1, w, limits);
    let sig0 = [0, 1].map(|a| limits.axle(a, x.as_slice(), &acc0, u0, w));
    let sig1 = [0, 1].map(|a| limits.axle(a, x1.as_slice(), &acc1, &u1, w));
    search_switch(limits, mode, &sw.watches, block, x, u0, w, t_piece, just_switched, &sig0, &sig1)
}

/// Whether the piece `[0, T]` from `x` (reaching `x1`) is far from every boundary of its mode: [`Screen::clear`] of
/// the switching quantities at both ends. Almost every piece is: that answer stays in this small function, and the
/// search with its Taylor series (kilobytes of stack) is entered only for a piece that needs it (a boundary just
/// crossed is always searched; it is on the mode's list, docs/model/contact.md/docs/model/dampers.md).
#[inline]
fn screen_clear(limits: &Limits, sw: &Switching, x: &State, x1: &State, u0: &Input, w: &Input, t_piece: f64) -> bool {
    let u1 = u0 + w * t_piece;
    let acc0 = accelerations(&sw.block, x, u0, w, limits);
    let acc1 = accelerations(&sw.block, x1, &u1, w, limits);
    let s0 = [0, 1].map(|a| limits.axle(a, x.as_slice(), &acc0, u0, w).values());
    let s1 = [0, 1].map(|a| limits.axle(a, x1.as_slice(), &acc1, &u1, w).values());
    sw.screen.clear(&s0, &s1, t_piece)
}

/// [`find_switch`]'s search on the exact solution, for a piece near or across a boundary.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn search_switch(
    limits: &Limits,
    mode: Mode,
    watches: &[Watch],
    block: &Block,
    x: &State,
    u0: &Input,
    w: &Input,
    t_piece: f64,
    just_switched: Option<Watch>,
    sig0: &[AxleSignals; 2],
    sig1: &[AxleSignals; 2],
) -> Option<(f64, Watch)> {
    let mut series = None;
    let mut best: Option<(f64, Watch)> = None;
    for &watch in watches {
        let (f0, d0) = limits.phi(watch, mode, &sig0[watch.axle]);
        let (f1, d1) = limits.phi(watch, mode, &sig1[watch.axle]);
        let entered = just_switched == Some(watch);
        let near = f0.min(f1) <= 2.0 * d0.abs().max(d1.abs()) * t_piece;
        if !(entered || near) {
            continue;
        }
        let d = series.get_or_insert_with(|| block.series(x, u0, w));
        let f = |tau: f64| {
            let (y, dy) = series_at(d, tau);
            let u = u0 + w * tau;
            let acc = std::array::from_fn(|i| dy[NQ + i]);
            let sig = limits.axle(watch.axle, y.as_slice(), &acc, &u, w);
            limits.phi(watch, mode, &sig)
        };
        let limit = best.map_or(t_piece, |b| b.0);
        if let Some(tau) = first_crossing(&f, limit, entered) {
            if best.is_none_or(|b| tau < b.0) {
                best = Some((tau, watch));
            }
        }
    }
    best
}

/// Samples per piece in [`first_crossing`].
const SCAN: usize = 8;

/// The first τ in `[0, T]` where `f` (value, rate) falls to 0 or below from above. `entered`: the run has just
/// crossed this boundary the other way (f ≈ 0 at 0), so only a crossing after f has been positive counts.
fn first_crossing(f: &impl Fn(f64) -> (f64, f64), t_end: f64, entered: bool) -> Option<f64> {
    let (mut a, (mut fa, mut da)) = (0.0, f(0.0));
    if fa <= 0.0 && !entered {
        return Some(0.0);
    }
    let mut inside = !entered;
    for i in 1..=SCAN {
        let b = t_end * i as f64 / SCAN as f64;
        let (fb, db) = f(b);
        if !inside {
            // Just switched: wait for f to be clearly on this side, at a sample or at a maximum in between.
            if da > 0.0 && db < 0.0 {
                let m = extremum(f, a, b);
                if f(m).0 > 0.0 && fb <= 0.0 {
                    return Some(bisect(f, m, b));
                }
            }
            inside = fb > 0.0;
        } else if fb <= 0.0 {
            return Some(bisect(f, a, b));
        } else if da < 0.0 && db > 0.0 {
            let m = extremum(f, a, b);
            if f(m).0 <= 0.0 {
                return Some(bisect(f, a, m));
            }
        }
        (a, fa, da) = (b, fb, db);
    }
    let _ = fa;
    None
}

/// Where the rate of `f` changes sign in `[a, b]` (its sign differs at the ends), by bisection.
fn extremum(f: &impl Fn(f64) -> (f64, f64), mut a: f64, mut b: f64) -> f64 {
    let sa = f(a).1 > 0.0;
    // Only where the minimum is (for the sign of f there), not to the last bit.
    for _ in 0..24 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if (f(m).1 > 0.0) == sa {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The crossing in `[a, b]` with f(a) > 0 ≥ f(b), located to [`CROSSING_TOLERANCE`] (below the finest dyadic step)
/// by Newton steps on f's exact rate, kept inside the bracket (a bisection where a step leaves it): a handful of
/// series evaluations per switch instead of fifty. The returned τ has f(τ) ≤ 0, so the new mode starts on its own
/// side.
fn bisect(f: &impl Fn(f64) -> (f64, f64), mut a: f64, mut b: f64) -> f64 {
    let tol = CROSSING_TOLERANCE * b.abs().max(f64::MIN_POSITIVE);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..200 {
        let width = b - a;
        if width <= tol {
            break;
        }
        // Newton from the end nearer the root; a step of less than tol is made tol long so the bracket closes.
        let (x0, (f0, d0)) = if fa.0.abs() < fb.0.abs() { (a, fa) } else { (b, fb) };
        let mut x = x0 - f0 / d0;
        if !(x > a && x < b && x.is_finite()) {
            x = 0.5 * (a + b);
        } else if x - a < 0.5 * tol {
            x = a + 0.5 * tol;
        } else if b - x < 0.5 * tol {
            x = b - 0.5 * tol;
        }
        if x <= a || x >= b {
            break;
        }
        let fx = f(x);
        if fx.0 > 0.0 {
            (a, fa) = (x, fx);
        } else {
            (b, fb) = (x, fx);
        }
        // A Newton step that did not halve the bracket: halve it, so the worst case stays a bisection.
        if b - a > 0.5 * width {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            let fm = f(m);
            if fm.0 > 0.0 {
                (a, fa) = (m, fm);
            } else {
                (b, fb) = (m, fm);
            }
        }
    }
    b
}

/// Relative width (of the piece's time) to which a crossing is located: 2⁻⁴⁴, finer than the dyadic quantum 2⁻³⁶·h.
const CROSSING_TOLERANCE: f64 = 1.0 / (1u64 << 44) as f64;

/// Grid indices stay exact (and t0 + n·h advances) far below 2^53.
pub const MAX_GRID_STEPS: f64 = (1u64 << 50) as f64;

/// Internal step: (0, 0.1] s. The upper bound keeps the engine oscillator (≤ 500 Hz) meaningful... only
/// in the exact sense: any step is exact for the linear system, but outputs are reported on this grid.
pub fn check_internal_step(h: f64) -> Result<(), InvalidParameter> {
    if h.is_finite() && h > 0.0 && h <= 0.1 {
        Ok(())
    } else {
        Err(InvalidParameter::new("solver.internalStep", h, "must be greater than 0 and at most 0.1 s"))
    }
}

/// Speed: finite, ≥ 0, at most 150 m/s.
pub fn check_speed(v: f64) -> Result<(), InvalidParameter> {
    if v.is_finite() && (0.0..=150.0).contains(&v) {
        Ok(())
    } else {
        Err(InvalidParameter::new(
            "vehicle.speed",
            v,
            "must be a finite number from 0 to 150 m/s (the vehicle does not reverse)",
        ))
    }
}

/// External road height: finite, |h| ≤ 10 m.
pub fn check_height(h: f64) -> Result<(), InvalidParameter> {
    if h.is_finite() && h.abs() <= 10.0 {
        Ok(())
    } else {
        Err(InvalidParameter::new("road.heightInput", h, "must be a finite number between -10 and 10 m"))
    }
}

/// Static equilibrium on road heights `u0` plus the engine's periodic steady response at `t0`.
fn initial_state(p: &VehicleParams, ss: &StateSpace, u0: &Input, t0: f64) -> State {
    let mats = Matrices::new(p);
    let q0 = mats.static_position(u0);
    let omega = p.engine.omega();
    let (c, s) = ((omega * t0).cos(), (omega * t0).sin());
    let mut x = State::zeros();
    x.fixed_rows_mut::<NQ>(0).copy_from(&q0);
    x[OSC_COS] = c;
    x[OSC_SIN] = s;
    if let Some(t) = engine_steady_state(ss) {
        for (i, [tc, ts]) in t {
            x[i] += tc * c + ts * s;
        }
    }
    x
}

/// `T` with `x_rest = T·[c, s]` the periodic response of every state but the oscillator's (vehicle and
/// weighting filters) to the engine: `A_r T − T Ω = −E`, solved in vectorised form
/// `(I ⊗ A_r − Ωᵀ ⊗ I) vec T = −vec E`. `None` if the system is singular (undamped resonance).
pub fn engine_steady_state(ss: &StateSpace) -> Option<Vec<(usize, [f64; 2])>> {
    let rest: Vec<usize> = (0..NX).filter(|i| *i != OSC_COS && *i != OSC_SIN).collect();
    let n = rest.len();
    let omega = ss.a[(OSC_SIN, OSC_COS)];
    let e = |r: usize, k: usize| ss.a[(rest[r], [OSC_COS, OSC_SIN][k])];
    if (0..n).all(|r| e(r, 0) == 0.0 && e(r, 1) == 0.0) {
        return Some(rest.iter().map(|i| (*i, [0.0, 0.0])).collect());
    }
    // Ω = [[0, −ω], [ω, 0]]; Ωᵀ ⊗ I has blocks Ωᵀ[i][j]·I.
    let omega_t = [[0.0, omega], [-omega, 0.0]];
    let mut big = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for bi in 0..2 {
        for bj in 0..2 {
            for r in 0..n {
                for c in 0..n {
                    let kron_a = if bi == bj { ss.a[(rest[r], rest[c])] } else { 0.0 };
                    let kron_o = if r == c { omega_t[bi][bj] } else { 0.0 };
                    big[(bi * n + r, bj * n + c)] = kron_a - kron_o;
                }
            }
        }
    }
    let rhs = DVector::from_iterator(2 * n, (0..2).flat_map(|k| (0..n).map(move |r| (r, k))).map(|(r, k)| -e(r, k)));
    let sol = big.lu().solve(&rhs)?;
    if sol.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some(rest.iter().enumerate().map(|(r, i)| (*i, [sol[r], sol[n + r]])).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::params::DamperCurve;
    use crate::ride::AxleMode;

    /// Every mode of both axles (each axle's tyre, stop and damper states).
    fn all_modes() -> impl Iterator<Item = Mode> {
        let axle_modes: Vec<AxleMode> =
            [false, true]
                .into_iter()
                .flat_map(|airborne| {
                    [StopState::Free, StopState::Bump, StopState::Rebound].into_iter().flat_map(move |stop| {
                        use DamperRegion::*;
                        [CompressionLow, CompressionHigh, ReboundLow, ReboundHigh]
                            .into_iter()
                            .map(move |damper| AxleMode { airborne, stop, damper })
                    })
                })
                .collect();
        let pairs: Vec<Mode> =
            axle_modes.iter().flat_map(|&f| axle_modes.iter().map(move |&r| Mode { axles: [f, r] })).collect();
        pairs.into_iter()
    }

    /// Signals of every sign and magnitude, with exact ties (ktd = g, zeros) and NaNs among them.
    fn random_signals(seed: &mut u64) -> AxleSignals {
        let mut next = || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            let r = (*seed >> 11) as f64 / (1u64 << 53) as f64;
            match *seed % 11 {
                0 => 0.0,
                1 => 0.08,
                2 => f64::NAN,
                _ => (r - 0.5) * 10f64.powi((*seed % 9) as i32 - 4),
            }
        };
        let (ktd, other, tie) = (next(), next(), next());
        let g = if tie > 0.0 { ktd } else { other };
        AxleSignals { g, dg: next(), ktd, dktd: next(), s: next(), ds: next(), dds: next() }
    }

    /// The screen asks for the search on every piece [`Limits::phi`]'s near test asks for it (and, but for a tyre in
    /// the air, on no other), in every mode and for contact, stops, tyre damping and curved dampers alike.
    #[test]
    fn screen_decides_as_the_switching_functions() {
        let curved = DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 };
        let mut damped = VehicleParams::default();
        damped.tire.damping = 300.0;
        let settings = [
            VehicleParams::default(),
            VehicleParams { dampers: [curved; 2], ..VehicleParams::default() },
            VehicleParams { dampers: [curved; 2], ..damped.clone() },
            damped,
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let (mut near_seen, mut far_seen) = (0, 0);
        for p in &settings {
            let limits = Limits::new(p);
            for mode in all_modes() {
                let watches: Vec<Watch> = limits.watches(mode).collect();
                for &watch in &watches {
                    let screen = Screen::new(&limits, mode, &[watch]);
                    let airborne_tyre = watch.boundary == Boundary::Tyre && mode.axles[watch.axle].airborne;
                    for _ in 0..40 {
                        let s0 = [random_signals(&mut seed), random_signals(&mut seed)];
                        let s1 = [random_signals(&mut seed), random_signals(&mut seed)];
                        let t = 1e-3 * (seed % 5) as f64;
                        let (f0, d0) = limits.phi(watch, mode, &s0[watch.axle]);
                        let (f1, d1) = limits.phi(watch, mode, &s1[watch.axle]);
                        let near = f0.min(f1) <= 2.0 * d0.abs().max(d1.abs()) * t;
                        let clear = screen.clear(&s0.map(|s| s.values()), &s1.map(|s| s.values()), t);
                        let finite =
                            [s0[watch.axle], s1[watch.axle]].iter().all(|s| s.values().iter().all(|v| v.is_finite()));
                        if airborne_tyre {
                            // Which of its two functions is φ is decided by comparing them: a NaN leaves it undecided.
                            assert!(!(near && clear && finite), "{mode:?} {watch:?}: near by φ but screened out");
                        } else {
                            assert_eq!(near, !clear, "{mode:?} {watch:?}: φ ({f0}, {d0}) → ({f1}, {d1}) over {t}");
                        }
                        if near {
                            near_seen += 1;
                        } else {
                            far_seen += 1;
                        }
                    }
                }
            }
        }
        assert!(near_seen > 1000 && far_seen > 1000, "both answers tested: {near_seen} near, {far_seen} far");
    }
}
