//! The walk along the internal time grid: [`Simulation::advance_to`] takes whole cells and partial ones, exactly,
//! through the linear model or, where the model switches, through its modes one located switch at a time; the
//! mode changes, events and counters a switch makes; and what is checked at every grid point.

use super::dyadic::{dyadic_advance, dyadic_discrete, dyadic_pieces};
use super::event_search::{accelerations, find_switch, screen_clear};
use super::mode_cache::{Derived, ModeData};
use super::outputs::StepReport;
use super::switching::Limits;
use super::Simulation;
use crate::ride::comfort::Advisories;
use crate::ride::discretize::Discrete;
use crate::ride::half_car::Input;
use crate::ride::mode::{Boundary, DamperRegion, Event, EventKind, Mode, StopState, Watch};

impl Simulation {
    /// Advance to `target` (≥ the current time, checked by [`Self::check_target`]).
    pub fn advance_to(&mut self, target: f64) -> StepReport {
        let report = self.advance_on_grid(target);
        self.read_raw();
        report
    }

    fn advance_on_grid(&mut self, target: f64) -> StepReport {
        let mut report = StepReport::default();
        // A target this close to a grid point is that grid point, whatever the importer's rounding of time
        // (fmpy passes k·H, libcosim whole nanoseconds, others accumulate t += H).
        let snap = self.grid_snap(target);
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
                        if self.road.envelops() {
                            self.raw_next_at = Some(x_next);
                        }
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
                if self.road.envelops() {
                    self.advance_raw(reaches_grid, dt / (t_grid - self.t));
                }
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
                    self.push_grid_sample();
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

    /// The road's own heights along the same line in time as the tyres' (`fraction` of the way to grid point n+1).
    #[inline(never)]
    fn advance_raw(&mut self, reaches_grid: bool, fraction: f64) {
        if reaches_grid {
            (self.raw_t, self.raw_t_at) = (self.raw_next, self.raw_next_at);
        } else {
            self.read_raw();
            self.raw_t = [0, 1].map(|k| self.raw_t[k] + (self.raw_next[k] - self.raw_t[k]) * fraction);
        }
    }

    /// Reads the road's own heights still to be read (once for both where they are at the same distance).
    fn read_raw(&mut self) {
        let now = self.raw_t_at.take().map(|x| (x, self.road.own_heights(x)));
        if let Some((_, raw)) = now {
            self.raw_t = raw;
        }
        if let Some(x) = self.raw_next_at.take() {
            self.raw_next = match now {
                Some((x_now, raw)) if x_now == x => raw,
                _ => self.road.own_heights(x),
            };
        }
    }

    /// [`Self::integrate_switching`]'s answer for a whole grid cell that its first piece covers, taken without the
    /// general path's bookkeeping when the screen finds every boundary far (almost every step): the same step, the
    /// same screen, the same bits. `false`, with nothing changed, where the general path must take the cell.
    #[inline]
    pub(super) fn full_step_clear(&mut self, w: &Input) -> bool {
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
    pub(super) fn integrate_switching(&mut self, dt: f64, full: bool, w: &Input) {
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
    pub(super) fn switch(&mut self, watch: Watch, t: f64, limits: &Limits) {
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
    pub(super) fn settle(&mut self) {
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

    pub(super) fn new_advisories(&mut self) -> Advisories {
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

    pub(super) fn check_lift_off(&mut self) -> Option<(f64, usize, f64, f64)> {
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
pub(super) const MAX_SWITCHES_PER_STEP: usize = 1000;

pub(super) fn add_airborne(total: &mut [f64; 2], mode: Mode, dt: f64) {
    for (t, a) in total.iter_mut().zip(mode.axles) {
        if a.airborne {
            *t += dt;
        }
    }
}
