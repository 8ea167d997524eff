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
use super::half_car::{
    dof, Input, Matrices, OutputMap, Outputs, Quantity, State, StateSpace, NQ, NX, OSC_COS, OSC_SIN,
};
use super::params::{VehicleParams, GRAVITY};
use super::ramp::Ramp;
use super::road::{Generator, Road, RoadParams};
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
}

impl Signal {
    pub const ALL: [Signal; 21] = [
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
        }
    }
}

/// Everything derived from the parameters and the internal step; rebuilt, never stored.
#[derive(Clone, Debug)]
struct Derived {
    ss: StateSpace,
    outputs: Vec<OutputMap>,
    discrete: DiscreteCache,
    front_tire: OutputMap,
    rear_tire: OutputMap,
    /// Static axle loads, N.
    static_loads: [f64; 2],
}

impl Derived {
    fn new(p: &VehicleParams, h: f64) -> Self {
        let mats = Matrices::new(p);
        let ss = StateSpace::new(&mats, p);
        let outs = Outputs::new(&ss, p);
        let outputs = Signal::ALL.iter().map(|s| outs.map(s.quantity())).collect();
        let [mf, mr] = p.static_axle_masses();
        Self {
            discrete: DiscreteCache::new(&ss, h),
            front_tire: outs.map(Quantity::FrontTireLoad),
            rear_tire: outs.map(Quantity::RearTireLoad),
            ss,
            outputs,
            static_loads: [mf * GRAVITY, mr * GRAVITY],
        }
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
    lift_off: bool,
    /// Comfort figures count grid samples from this time on, s.
    comfort_start: f64,
    seat_comfort: RunningStatistics,
    pitch_comfort: RunningStatistics,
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
        let x = initial_state(params, &derived.ss, &u0, t0);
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
            comfort_start: t0,
            seat_comfort: RunningStatistics::new(internal_step),
            pitch_comfort: RunningStatistics::new(internal_step),
            advisories_reported: Advisories::default(),
            derived: Some(derived),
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
            .chain(self.x.iter().copied())
            .chain(self.u_t.iter().copied())
            .chain(self.w.iter().copied())
            .all(f64::is_finite);
        if !finite || self.road.wheelbase() != self.params.wheelbase() {
            return Err(InvalidParameter::new("FMU state", "corrupt", "its run has non-finite values or a road that does not fit the vehicle"));
        }
        self.check_target(self.t)
    }

    /// Rebuild what is not stored (after deserialization); idempotent.
    pub fn rebuild(&mut self) {
        if self.derived.is_none() {
            self.derived = Some(Derived::new(&self.params, self.h));
        }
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
        let derived = self.derived.clone().unwrap_or_else(|| Derived::new(&self.params, self.h));
        let x_rate = derived.ss.a * self.x + derived.ss.b * self.u_t + derived.ss.bw * self.w;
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
            comfort_start: self.comfort_start,
            seat_comfort: RunningStatistics::new(self.h),
            pitch_comfort: RunningStatistics::new(self.h),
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
        match &self.derived {
            Some(d) => d.outputs[i].eval(&self.x, &self.u_t, &self.w),
            None => Derived::new(&self.params, self.h).outputs[i].eval(&self.x, &self.u_t, &self.w),
        }
    }

    /// All signals now, in [`Signal::ALL`] order.
    pub fn outputs(&self) -> [f64; Signal::ALL.len()] {
        let fresh;
        let d = match &self.derived {
            Some(d) => d,
            None => {
                fresh = Derived::new(&self.params, self.h);
                &fresh
            }
        };
        std::array::from_fn(|i| d.outputs[i].eval(&self.x, &self.u_t, &self.w))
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
                let (x, u_t) = (self.x, self.u_t);
                let Derived { ss, discrete, .. } = self.derived();
                let x_new = if full { discrete.full.step(&x, &u_t, &w) } else { discrete.partial(ss, dt).step(&x, &u_t, &w) };
                self.x = x_new;
                self.w = w;
                self.distance += self.speed.integral(self.t, end);
                self.u_t = if reaches_grid { u_next } else { self.u_t + w * dt };
            }
            if reaches_grid {
                self.n += 1;
                self.u_next = None;
                self.on_grid = true;
                self.t = t_grid;
                if report.lift_off.is_none() {
                    report.lift_off = self.check_lift_off();
                }
                if t_grid >= self.comfort_start - snap {
                    let seat = self.output(Signal::WeightedSeat);
                    let pitch = self.output(Signal::WeightedPitch);
                    self.seat_comfort.push(seat);
                    self.pitch_comfort.push(pitch);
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
        Err(InvalidParameter::new("vehicle.speed", v, "must be a finite number from 0 to 150 m/s (the vehicle does not reverse)"))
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

