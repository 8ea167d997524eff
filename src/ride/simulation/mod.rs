//! A run of the half vehicle on its road: the [`Simulation`] a caller drives, its inputs, parameters and state.
//!
//! Time is computed, not accumulated: grid point `n` is at `t0 + n·h`. The road is sampled once per grid
//! point (at the distance the front wheel has then reached) and is linear in time between grid points,
//! so a communication point between two grid points splits one exact step into two exact steps over the
//! same input line: results at shared times do not depend on how an importer chooses its steps.
//!
//! The stepping core lives beside this file, one concept each: the grid walk ([`grid`]), the per-mode cache
//! ([`mode_cache`]) with its dyadic sub-steps ([`dyadic`]), the switching functions and their screen
//! ([`switching`]), the search for the instant a boundary is crossed ([`event_search`]), what a run reports
//! ([`outputs`]), the input rules ([`input_checks`]) and the state a run starts from ([`initial_state`]).

mod dyadic;
mod event_search;
mod grid;
mod initial_state;
mod input_checks;
mod mode_cache;
mod outputs;
mod switching;

use serde::{Deserialize, Serialize};

use super::comfort::{Advisories, RunningStatistics, WeightedRms};
use super::half_car::{Input, State};
use super::mode::{Event, Mode, StopState, Watch};
use super::params::VehicleParams;
use super::ramp::Ramp;
use super::road::{Generator, Road, RoadParams};
use super::run_statistics::RunStatistics;
use super::InvalidParameter;

pub use initial_state::engine_steady_state;
use initial_state::initial_state;
pub use input_checks::{check_height, check_internal_step, check_speed, MAX_GRID_STEPS, MAX_INTERNAL_STEP};
use mode_cache::Derived;
pub use outputs::{ComfortFigures, StepReport};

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
    /// With a tandem cam ([`Road::envelops`]) `u_t` is what the tyres see; these are the road's own heights
    /// [front, rear] now and at grid point n+1, on the same straight line in time.
    raw_t: [f64; 2],
    raw_next: [f64; 2],
    /// The front wheel's distance where `raw_t` / `raw_next` are still to be read: outputs alone need them, so they
    /// are read once a run returns ([`Self::read_raw`]), or where a partial cell interpolates them.
    #[serde(skip)]
    raw_t_at: Option<f64>,
    #[serde(skip)]
    raw_next_at: Option<f64>,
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
    /// The pitch's a_w (its only comfort figure).
    pitch_comfort: WeightedRms,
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
        road.set_envelope(params.envelope());
        let u0 = Input::from(road.heights(0.0, height_input));
        let raw0 = if road.envelops() { road.own_heights(0.0) } else { [u0[0], u0[1]] };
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
            raw_t: raw0,
            raw_next: raw0,
            raw_t_at: None,
            raw_next_at: None,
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
            pitch_comfort: WeightedRms::default(),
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
            .chain(self.raw_t)
            .chain(self.raw_next)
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
            if self.road.envelops() {
                // A new pressure or load moves the contact length, so the cams' spacing: sampled anew from now on.
                self.road.set_envelope(params.envelope());
                self.u_next = None;
            }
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
            raw_t: [self.w[0], self.w[1]],
            raw_next: [self.w[0], self.w[1]],
            raw_t_at: None,
            raw_next_at: None,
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
            pitch_comfort: WeightedRms::default(),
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

    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// The road's heights [front, rear] under the wheels now, m.
    pub fn road_heights(&self) -> [f64; 2] {
        if self.road.envelops() {
            return self.raw_t;
        }
        [self.u_t[0], self.u_t[1]]
    }

    /// The heights [front, rear] the tyres see now (q_eff with a tandem cam, else the road's), m.
    pub fn effective_heights(&self) -> [f64; 2] {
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

    /// The next point of the internal grid after the current time, s.
    pub fn next_grid_time(&self) -> f64 {
        self.grid_time(self.n + 1)
    }

    /// How close a target must be to a grid point to be that grid point (the importer's rounding of time), s.
    pub fn grid_snap(&self, target: f64) -> f64 {
        1e-6 * self.h + 4.0 * f64::EPSILON * target.abs()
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
}
