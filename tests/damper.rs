//! Damper curves (docs/model/dampers.md) against independent answers: switch instants against the closed-form solution of the
//! mode before them (matrix exponential, bisection), the straight curve against the linear damper bit for bit,
//! the force output against the curve, the parameter rules and a state saved on a curved damper.

use vehicle_ride::fmi2::fmu_state::{deserialize, serialize, Snapshot};
use vehicle_ride::fmi2::{Experiment, Model, NoLog, State as FmiState};
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::{
    DamperCurve, DamperRegion, Discrete, Generator, Input, LimitParams, Matrices, RoadClass, RoadParams, Signal,
    Simulation, State, StateSpace, VehicleParams, NQ,
};

const H: f64 = 0.001;
const STEP_HEIGHT: f64 = 0.02;

fn external() -> RoadParams {
    RoadParams { generator: Generator::External, ..RoadParams::default() }
}

/// Contact and stops off, engine off: the damper is the only thing that can switch.
fn vehicle(curve: DamperCurve) -> VehicleParams {
    let mut p = VehicleParams { limits: LimitParams::linear(), dampers: [curve; 2], ..VehicleParams::default() };
    p.engine.unbalance = 0.0;
    p
}

/// Suspension compression velocity of axle 0 (front) or 1 (rear), m/s: travel = −zb − a·θ + zf, −zb + b·θ + zr.
fn suspension_velocity(p: &VehicleParams, x: &State, axle: usize) -> f64 {
    let arm = if axle == 0 { -p.front_axle } else { p.rear_axle };
    -x[NQ] + arm * x[NQ + 1] + x[NQ + 3 + axle]
}

fn front_velocity(p: &VehicleParams, x: &State) -> f64 {
    suspension_velocity(p, x, 0)
}

/// A car at rest (speed 0) whose front wheel steps up by 2 cm at t = 0: the front suspension compresses, then
/// rebounds. Returns the run right after the step and the road heights on the grid (the road does not depend on
/// the vehicle, so a probe run with the straight damper records them).
fn stepped_run(p: &VehicleParams) -> (Simulation, Vec<Input>) {
    let start = |p: &VehicleParams| {
        let mut sim = Simulation::new(p, &external(), H, 0.0, 0.0, 0.0).unwrap();
        sim.set_height_input(STEP_HEIGHT).unwrap();
        sim
    };
    let mut probe = start(&vehicle(DamperCurve::default()));
    let mut heights = vec![Input::from(probe.road_heights())];
    for k in 1..=500 {
        probe.advance_to(k as f64 * H);
        heights.push(Input::from(probe.road_heights()));
    }
    (start(p), heights)
}

/// The closed-form solution of the linear mode (the first piece of every curve) from `x0` at t = 0, the road on
/// a straight line between its grid heights: whole cells by one matrix exponential, the rest by another.
fn linear_solution(p: &VehicleParams, x0: &State, heights: &[Input], t: f64) -> State {
    let ss = StateSpace::new(&Matrices::new(p), p);
    let cell = Discrete::new(&ss, H);
    let n = (t / H).floor() as usize;
    let mut x = *x0;
    for k in 0..n {
        x = cell.step(&x, &heights[k], &((heights[k + 1] - heights[k]) / H));
    }
    let rest = t - n as f64 * H;
    if rest > 0.0 {
        x = Discrete::new(&ss, rest).step(&x, &heights[n], &((heights[n + 1] - heights[n]) / H));
    }
    x
}

/// The first time in (t_lo, t_hi] where `f` changes sign (f(t_lo) and f(t_hi) of opposite signs), by bisection
/// to 1e-13 s.
fn root(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let s_lo = f(lo) > 0.0;
    assert_ne!(s_lo, f(hi) > 0.0, "test premise: a sign change in the bracket");
    while hi - lo > 1e-13 {
        let m = 0.5 * (lo + hi);
        if (f(m) > 0.0) == s_lo {
            lo = m;
        } else {
            hi = m;
        }
    }
    hi
}

/// The first sample time (1 ms grid, up to 0.5 s) where `f` is ≤ 0, and the bracket before it.
fn bracket(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut t = 0.0;
    while t < 0.5 {
        if f(t + H) <= 0.0 {
            return (t, t + H);
        }
        t += H;
    }
    panic!("test premise: f reaches 0 within 0.5 s");
}

fn front_piece(sim: &Simulation) -> DamperRegion {
    sim.mode().axles[0].damper
}

/// With r = 2.5 (h = 1) on the front axle the front damper switches to its rebound piece where v falls through 0: the run is still
/// on the compression piece 1 ns before the closed-form instant and on the rebound piece 1 ns after it.
#[test]
fn the_switch_at_zero_velocity_is_located_at_the_closed_form_instant() {
    // The rear damper straight: its own switch would leave the linear mode before the front's.
    let mut p = vehicle(DamperCurve { rebound_ratio: 2.5, ..DamperCurve::default() });
    p.dampers[1] = DamperCurve::default();
    let (mut sim, heights) = stepped_run(&p);
    let x0 = *sim.state();
    assert_eq!(front_piece(&sim), DamperRegion::CompressionLow);
    let v = |t: f64| front_velocity(&p, &linear_solution(&p, &x0, &heights, t));
    assert!(v(1e-4) > 0.0, "test premise: the step compresses the front suspension first");
    let (lo, hi) = bracket(|t| if t == 0.0 { 1.0 } else { v(t) });
    let t_switch = root(v, lo, hi);
    sim.advance_to(t_switch - 1e-9);
    assert_eq!(front_piece(&sim), DamperRegion::CompressionLow, "switched before the closed-form {t_switch} s");
    assert_eq!(sim.damper_switch_count(), 0);
    sim.advance_to(t_switch + 1e-9);
    assert_eq!(front_piece(&sim), DamperRegion::ReboundLow, "not switched after the closed-form {t_switch} s");
    assert_eq!(sim.damper_switch_count(), 1, "only the front damper, once");
}

/// With h = 0.4 (r = 1) and the knee at half the peak compression velocity, the front damper leaves its low-speed
/// piece where v rises through vk: located to 1 ns against the closed form.
#[test]
fn the_switch_at_the_knee_is_located_at_the_closed_form_instant() {
    let straight = vehicle(DamperCurve::default());
    let (probe, heights) = stepped_run(&straight);
    let x0 = *probe.state();
    let v = |t: f64| front_velocity(&straight, &linear_solution(&straight, &x0, &heights, t));
    let peak = (1..30).map(|k| v(k as f64 * H)).fold(0.0, f64::max);
    let vk = 0.5 * peak;
    let p = vehicle(DamperCurve { high_speed_ratio: 0.4, knee_velocity: vk, ..DamperCurve::default() });
    let (mut sim, _) = stepped_run(&p);
    assert!(v(0.0) < vk);
    let (lo, hi) = bracket(|t| vk - v(t));
    let t_switch = root(|t| vk - v(t), lo, hi);
    sim.advance_to(t_switch - 1e-9);
    assert_eq!(front_piece(&sim), DamperRegion::CompressionLow, "switched before the closed-form {t_switch} s");
    sim.advance_to(t_switch + 1e-9);
    assert_eq!(front_piece(&sim), DamperRegion::CompressionHigh, "not switched after the closed-form {t_switch} s");
    assert_eq!(x0, *stepped_run(&p).0.state(), "the curve does not change the start");
}

/// r = 1 and h = 1 with any knee is one straight line: on a class E road at 80 km/h with contact, stops and the
/// engine on (so v crosses 0 and ±vk all the time), no damper switch and every output bit for bit the default run.
#[test]
fn a_straight_curve_never_switches_and_is_the_linear_damper() {
    let road = RoadParams { class: RoadClass::E, ..RoadParams::default() };
    let run = |vk: Option<f64>| {
        let mut p = VehicleParams::default();
        if let Some(vk) = vk {
            p.dampers = [DamperCurve { knee_velocity: vk, ..DamperCurve::default() }; 2];
        }
        let mut sim = Simulation::new(&p, &road, H, 0.0, 80.0 / 3.6, 0.0).unwrap();
        let mut out = Vec::new();
        let mut crossings = 0;
        let mut last = 0.0;
        for k in 1..=3000 {
            sim.advance_to(k as f64 * H);
            out.push(sim.outputs().map(f64::to_bits));
            let v = sim.rate_view().output(Signal::FrontTravel);
            crossings += usize::from((v > 0.0) != (last > 0.0));
            last = v;
        }
        assert_eq!(sim.damper_switch_count(), 0);
        (out, crossings, sim.modes_built())
    };
    let (base, crossings, modes) = run(None);
    assert!(crossings > 50, "test premise: the suspension velocity changes sign often ({crossings})");
    for vk in [0.01, 0.1, 0.37] {
        let (out, _, m) = run(Some(vk));
        assert_eq!(m, modes, "vk = {vk}: other modes built");
        assert!(out == base, "vk = {vk}: outputs differ from the default run");
    }
}

/// The curve from its definition, written apart from `DamperCurve::force` (the code under test): rate c in
/// compression and r·c in rebound up to the knee speed vk, h times that rate beyond it.
fn curve_force(curve: &DamperCurve, c: f64, v: f64) -> f64 {
    let rate = if v >= 0.0 { c } else { c * curve.rebound_ratio };
    let speed = v.abs();
    let below_knee = speed.min(curve.knee_velocity);
    let beyond_knee = (speed - curve.knee_velocity).max(0.0);
    v.signum() * rate * (below_knee + curve.high_speed_ratio * beyond_knee)
}

/// At every 1 ms point of a class E ride at 80 km/h with r = 2.5, vk = 0.1, h = 0.4 the damper force output is the
/// curve at the suspension velocity (from the state's velocities), within 1e-9 of c·vk, on all four pieces of both axles.
#[test]
fn the_damper_force_output_is_the_curve_at_the_suspension_velocity() {
    let curve = DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 };
    let p = VehicleParams { dampers: [curve; 2], ..VehicleParams::default() };
    let road = RoadParams { class: RoadClass::E, ..RoadParams::default() };
    let mut sim = Simulation::new(&p, &road, H, 0.0, 80.0 / 3.6, 0.0).unwrap();
    let mut pieces = std::collections::HashSet::new();
    for k in 1..=3000 {
        sim.advance_to(k as f64 * H);
        let x = sim.state();
        for (axle, force) in [(0, Signal::FrontDamperForce), (1, Signal::RearDamperForce)] {
            let v = suspension_velocity(&p, x, axle);
            let c = p.damping(axle);
            let expected = curve_force(&curve, c, v);
            let got = sim.output(force);
            assert!(
                (got - expected).abs() <= 1e-9 * c * curve.knee_velocity,
                "t = {k} ms, axle {axle}: {got} vs {expected} N at v = {v}"
            );
            pieces.insert((axle, sim.mode().axles[axle].damper));
        }
    }
    assert_eq!(pieces.len(), 8, "test premise: every piece of both curves visited ({pieces:?})");
    assert!(sim.damper_switch_count() > 100);
}

/// r ≤ 0, vk ≤ 0, h < 0 and NaN are refused with the sentence naming the variable, the value and the rule.
#[test]
fn bad_curve_values_are_refused() {
    type Case = (&'static str, fn(&mut DamperCurve, f64), f64);
    let cases: [Case; 7] = [
        ("suspension.front.reboundRatio", |c, v| c.rebound_ratio = v, 0.0),
        ("suspension.front.reboundRatio", |c, v| c.rebound_ratio = v, -1.0),
        ("suspension.front.reboundRatio", |c, v| c.rebound_ratio = v, f64::NAN),
        ("suspension.front.kneeVelocity", |c, v| c.knee_velocity = v, 0.0),
        ("suspension.front.kneeVelocity", |c, v| c.knee_velocity = v, f64::INFINITY),
        ("suspension.front.highSpeedRatio", |c, v| c.high_speed_ratio = v, -0.1),
        ("suspension.front.highSpeedRatio", |c, v| c.high_speed_ratio = v, f64::NAN),
    ];
    for (name, set, value) in cases {
        let mut p = VehicleParams::default();
        set(&mut p.dampers[0], value);
        let e = p.validate().expect_err(name).to_string();
        assert!(e.contains(name) && e.contains(&value.to_string()) && e.contains("must be"), "{e}");
        assert!(p.check_one(name).is_err());
        let rear = name.replace("front", "rear");
        let mut q = VehicleParams::default();
        set(&mut q.dampers[1], value);
        assert!(q.validate().expect_err(&rear).to_string().contains(&rear));
    }
    let mut p = VehicleParams::default();
    p.dampers[0].high_speed_ratio = 0.0; // a damper that does not stiffen past the knee at all: allowed
    p.validate().unwrap();
}

/// A state saved on a curved damper restores exactly through the FMU's serialized state: the piece of each curve
/// and the switch count come with it, and the run continues bit for bit.
#[test]
fn a_state_saved_on_a_curved_damper_restores_exactly() {
    let mut m = RideModel::default();
    m.vehicle.dampers = [DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 }; 2];
    m.road.class = RoadClass::D;
    m.speed = 60.0 / 3.6;
    let exp = Experiment { start_time: 0.0, stop_time: None, tolerance: None };
    m.exit_initialization(&exp, &mut NoLog).unwrap();
    let piece = |m: &RideModel| m.simulation().unwrap().mode().axles[0].damper;
    let mut steps = 0;
    while piece(&m) != DamperRegion::ReboundHigh {
        m.do_step(m.time(), H, &mut NoLog).unwrap();
        steps += 1;
        assert!(steps < 30_000, "test premise: the front damper reaches its high-speed rebound piece");
    }
    let snap = Snapshot { state: FmiState::StepComplete, experiment: Some(exp), model: m.clone() };
    let mut restored = deserialize::<RideModel>(&serialize(&snap).unwrap()).unwrap().model;
    restored.after_deserialize().unwrap();
    let view = |m: &RideModel| {
        let s = m.simulation().unwrap();
        (s.outputs().map(f64::to_bits), s.mode(), s.damper_switch_count())
    };
    assert_eq!(view(&restored), view(&m));
    for _ in 0..2000 {
        m.do_step(m.time(), H, &mut NoLog).unwrap();
        restored.do_step(restored.time(), H, &mut NoLog).unwrap();
        assert_eq!(view(&m), view(&restored));
    }
}
