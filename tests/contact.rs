//! Unilateral tyre contact and suspension stops (docs/model/contact.md) against independent answers: the linear model's own
//! stepping, a closed-form free flight, the bound on the tyre load, an energy balance, step-size independence and
//! a state saved in the air.

use nalgebra::{DMatrix, DVector};
use vehicle_ride::fmi2::fmu_state::{deserialize, serialize, Snapshot};
use vehicle_ride::fmi2::{Experiment, Model, NoLog, State as FmiState};
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{
    Discrete, EventKind, Generator, Input, LimitParams, Matrices, Road, RoadClass, RoadParams, Signal, Simulation,
    StateSpace, TireParams, VehicleParams, NQ,
};

const H: f64 = 0.001;
const G: f64 = 9.80665;

fn external() -> RoadParams {
    RoadParams { generator: Generator::External, ..RoadParams::default() }
}

fn linear() -> VehicleParams {
    VehicleParams { limits: LimitParams::linear(), ..VehicleParams::default() }
}

/// Static axle loads from the moments about the body CG, written out here (docs/model/vehicle.md#default-vehicle: 800.5 / 532.5 kg).
fn static_loads(p: &VehicleParams) -> [f64; 2] {
    let sprung = p.body_mass + p.engine_mass;
    let front = (p.rear_axle * sprung + p.engine_mount * p.engine_mass) / (p.front_axle + p.rear_axle);
    [(front + p.front_axle_mass) * G, (sprung - front + p.rear_axle_mass) * G]
}

/// With contact and stops off the run is the linear model stepped as before they existed: one cached Φ, Γu, Γw
/// on the grid, the road sampled per grid point. Bit for bit, on the default road for 20 s at 1 ms.
#[test]
fn linear_setting_steps_bit_for_bit_like_the_linear_model() {
    // The reference below steps the road's own heights: the point-contact tyre.
    let p = VehicleParams {
        tire: TireParams { enveloping: Enveloping::PointContact, ..TireParams::default() },
        ..linear()
    };
    let road_params = RoadParams::default();
    let v = 60.0 / 3.6;
    let mut sim = Simulation::new(&p, &road_params, H, 0.0, v, 0.0).unwrap();
    let ss = StateSpace::new(&Matrices::new(&p), &p);
    assert!(!ss.is_affine());
    let d = Discrete::new(&ss, H);
    assert!(d.gamma_c.is_none());
    let mut road = Road::new(&road_params, p.wheelbase()).unwrap();
    let mut x = *sim.state();
    let mut u = Input::from(road.heights(0.0, 0.0));
    let mut distance = 0.0;
    for n in 1..=20_000u64 {
        // Distance as the run keeps it: the speed times each cell's length, grid times being t0 + n·h.
        distance += v * (n as f64 * H - (n - 1) as f64 * H);
        let u_next = Input::from(road.heights(distance, 0.0));
        let w = (u_next - u) / H;
        x = d.step(&x, &u, &w);
        u = u_next;
        sim.advance_to(n as f64 * H);
        let same = sim.state().iter().zip(x.iter()).all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "state differs at step {n}");
    }
    assert!(
        sim.lift_off(),
        "the linear model's tyre pulls on this road (docs/model/vehicle.md), which sets tire.liftOff"
    );
    assert_eq!(sim.lift_off_count(), 0);
}

/// With contact and stops on, a run without a single switch is the linear run, bit for bit (class A: no tyre
/// comes near lifting, no suspension near a stop).
#[test]
fn a_run_without_switches_is_the_linear_run() {
    let road = RoadParams { class: RoadClass::A, ..RoadParams::default() };
    let run = |p: &VehicleParams| {
        let mut sim = Simulation::new(p, &road, H, 0.0, 60.0 / 3.6, 0.0).unwrap();
        let mut out = Vec::new();
        for k in 1..=3000 {
            sim.advance_to(k as f64 * 0.0073);
            out.push(sim.outputs().map(f64::to_bits));
            assert!(sim.take_events().is_empty());
        }
        out
    };
    assert_eq!(run(&VehicleParams::default()), run(&linear()));
}

/// The vehicle matrices of docs/model/vehicle.md assembled independently (element energy), with the front tyre off the road:
/// `ẋ = A x + c` over the 10 vehicle states, with the rear road at height 0 and the engine off.
fn front_airborne_system(p: &VehicleParams) -> (DMatrix<f64>, DVector<f64>) {
    let (a, b, e) = (p.front_axle, p.rear_axle, p.engine_mount);
    let kt = 2.0 * p.tire.stiffness();
    let elements: [([f64; 5], f64, f64); 4] = [
        ([1.0, a, 0.0, -1.0, 0.0], p.front_stiffness, p.front_damping),
        ([1.0, -b, 0.0, 0.0, -1.0], p.rear_stiffness, p.rear_damping),
        ([-1.0, -e, 1.0, 0.0, 0.0], p.mount_stiffness, p.mount_damping),
        ([0.0, 0.0, 0.0, 0.0, 1.0], kt, p.tire.damping),
    ];
    let mut k = DMatrix::<f64>::zeros(5, 5);
    let mut c = DMatrix::<f64>::zeros(5, 5);
    for (d, kk, cc) in elements {
        let d = DVector::from_row_slice(&d);
        k += &d * d.transpose() * kk;
        c += &d * d.transpose() * cc;
    }
    let m = [p.body_mass, p.pitch_inertia, p.engine_mass, p.front_axle_mass, p.rear_axle_mass];
    let mut sys = DMatrix::<f64>::zeros(10, 10);
    let mut force = DVector::<f64>::zeros(10);
    for i in 0..5 {
        sys[(i, 5 + i)] = 1.0;
        for j in 0..5 {
            sys[(5 + i, j)] = -k[(i, j)] / m[i];
            sys[(5 + i, 5 + j)] = -c[(i, j)] / m[i];
        }
    }
    // Off the road the front axle carries minus its static load (the weight the road no longer holds).
    force[5 + 3] = -static_loads(p)[0] / p.front_axle_mass;
    (sys, force)
}

/// exp(Z) by a Taylor series with scaling and squaring (independent of nalgebra's Padé).
fn expm_taylor(z: &DMatrix<f64>) -> DMatrix<f64> {
    let norm = z.iter().map(|v| v.abs()).fold(0.0, f64::max) * z.nrows() as f64;
    let s = (norm.max(1.0).log2().ceil() as i32 + 4).max(0);
    let zs = z / 2f64.powi(s);
    let n = z.nrows();
    let mut term = DMatrix::<f64>::identity(n, n);
    let mut sum = term.clone();
    for k in 1..40 {
        term = &term * &zs / k as f64;
        sum += &term;
    }
    for _ in 0..s {
        sum = &sum * &sum;
    }
    sum
}

/// The closed-form flight `x(t) = exp([[A, c], [0, 0]] t) [x0; 1]`.
fn flight(sys: &DMatrix<f64>, force: &DVector<f64>, x0: &DVector<f64>, t: f64) -> DVector<f64> {
    let mut z = DMatrix::<f64>::zeros(11, 11);
    z.view_mut((0, 0), (10, 10)).copy_from(&(sys * t));
    z.view_mut((0, 10), (10, 1)).copy_from(&(force * t));
    let mut x = DVector::<f64>::zeros(11);
    x.rows_mut(0, 10).copy_from(x0);
    x[10] = 1.0;
    (expm_taylor(&z) * x).rows(0, 10).into_owned()
}

/// A front wheel that runs off a 60 mm ledge flies as the closed form of its mode says until the gap closes; the
/// landing time is the root of the closed-form gap.
#[test]
fn a_lifted_wheel_follows_its_closed_form_free_flight_and_lands_at_its_root() {
    let mut p = VehicleParams::default();
    p.engine.unbalance = 0.0;
    let v = 5.0;
    let mut sim = Simulation::new(&p, &external(), H, 0.0, v, 0.0).unwrap();
    sim.advance_to(0.1);
    assert!(sim.state().iter().take(2 * NQ).all(|x| *x == 0.0), "at rest on the flat road");
    let drop = -0.06;
    sim.set_height_input(drop).unwrap();
    let events = sim.take_events();
    assert_eq!(events.len(), 1, "{events:?}");
    assert_eq!((events[0].time, events[0].axle, events[0].kind), (0.1, 0, EventKind::LiftOff));
    assert!(!sim.in_contact(0) && sim.in_contact(1));

    let (sys, force) = front_airborne_system(&p);
    let x0 = DVector::from_iterator(10, sim.state().iter().take(2 * NQ).copied());
    let kt = 2.0 * p.tire.stiffness();
    let static_front = static_loads(&p)[0];
    // Gap closes where the total tyre compression δ = Ws/kt + q − zf rises through 0.
    let compression = |t: f64| static_front / kt + drop - flight(&sys, &force, &x0, t)[3];
    let (mut lo, mut hi) = (0.0, 0.2);
    assert!(compression(1e-6) < 0.0 && compression(hi) > 0.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if compression(m) < 0.0 {
            lo = m
        } else {
            hi = m
        }
    }
    let landing = 0.1 + hi;

    let mut t = 0.1;
    let mut worst = 0.0f64;
    let mut landed = None;
    while landed.is_none() {
        t += 0.0007;
        sim.advance_to(t);
        for e in sim.take_events() {
            if e.kind != EventKind::LiftOff {
                assert_eq!(e.axle, 0, "{e:?}");
                landed = Some(e);
            }
        }
        if landed.is_none() {
            let exact = flight(&sys, &force, &x0, t - 0.1);
            let scale = exact.amax().max(1e-3);
            let got = DVector::from_iterator(10, sim.state().iter().take(2 * NQ).copied());
            worst = worst.max((got - exact).amax() / scale);
            assert_eq!(sim.output(Signal::FrontTireLoad), -static_front);
        }
    }
    let e = landed.unwrap();
    println!(
        "free flight: landing at {:.12} s (closed form {:.12} s), trajectory within {worst:.1e} of its scale",
        e.time, landing
    );
    assert!(worst < 1e-9, "trajectory differs from the closed form by {worst:e}");
    assert!((e.time - landing).abs() < 1e-9, "landing at {} s, closed-form root {landing} s", e.time);
    match e.kind {
        EventKind::Landing { airborne } => assert!((airborne - (landing - 0.1)).abs() < 1e-9),
        other => panic!("{other:?}"),
    }
    assert!(sim.in_contact(0));
    assert!((sim.airborne_time(0) - (e.time - 0.1)).abs() < 1e-12);
}

/// Class E at 80 km/h, 60 s: the tyre load never goes below minus the static load, the contact flags agree with
/// the loads, the counts and airborne times add up, and the result does not depend on the communication step.
#[test]
fn rough_road_loads_flags_counts_and_step_independence() {
    let p = VehicleParams::default();
    let road = RoadParams { class: RoadClass::E, ..RoadParams::default() };
    let statics = static_loads(&p);
    let v = 80.0 / 3.6;
    let run = |steps: &[f64], t_end: f64| {
        let mut sim = Simulation::new(&p, &road, H, 0.0, v, 0.0).unwrap();
        let (mut t, mut i) = (0.0, 0);
        let mut rows = Vec::new();
        let mut events = Vec::new();
        while t < t_end - 1e-12 {
            t += steps[i % steps.len()];
            i += 1;
            sim.advance_to(t);
            events.extend(sim.take_events());
            rows.push((
                t,
                sim.outputs(),
                [sim.in_contact(0), sim.in_contact(1)],
                [sim.airborne_time(0), sim.airborne_time(1)],
            ));
        }
        (rows, events, sim)
    };
    let (rows, events, sim) = run(&[0.001], 60.0);
    let mut minimum = [f64::INFINITY; 2];
    for (t, out, contact, _) in &rows {
        for axle in 0..2 {
            let load = out[[Signal::FrontTireLoad, Signal::RearTireLoad][axle] as usize];
            minimum[axle] = minimum[axle].min(load);
            assert!(
                load >= -statics[axle] * (1.0 + 1e-12),
                "t = {t}: axle {axle} load {load} below −{}",
                statics[axle]
            );
            if !contact[axle] {
                assert_eq!(load, -statics[axle], "t = {t}: axle {axle} in the air carries nothing");
            }
        }
    }
    let lift_offs: Vec<_> = events.iter().filter(|e| e.kind == EventKind::LiftOff).collect();
    let landings: Vec<_> = events.iter().filter(|e| matches!(e.kind, EventKind::Landing { .. })).collect();
    assert_eq!(lift_offs.len() as u64, sim.lift_off_count());
    let stop_contacts = events.iter().filter(|e| matches!(e.kind, EventKind::StopContact { .. })).count();
    assert_eq!(stop_contacts as u64, sim.stop_contact_count());
    assert!(sim.lift_off_count() > 10 && sim.lift_off() && stop_contacts > 0, "class E at 80 km/h throws wheels");
    for axle in 0..2 {
        let flights: f64 = landings
            .iter()
            .filter(|e| e.axle == axle)
            .map(|e| if let EventKind::Landing { airborne } = e.kind { airborne } else { 0.0 })
            .sum();
        let still_up = if sim.in_contact(axle) {
            0.0
        } else {
            60.0 - lift_offs.iter().rev().find(|e| e.axle == axle).unwrap().time
        };
        assert!(
            (flights + still_up - sim.airborne_time(axle)).abs() < 1e-9,
            "axle {axle}: flights add up to the airborne time"
        );
        assert!(sim.airborne_time(axle) > 0.0 && sim.airborne_time(axle) < 30.0);
        let n = lift_offs.iter().filter(|e| e.axle == axle).count();
        println!(
            "class E, 80 km/h, 60 s, axle {axle}: {n} lift-offs, {:.3} s airborne, minimum dynamic load {:.1} N (static {:.1} N)",
            sim.airborne_time(axle),
            minimum[axle],
            statics[axle]
        );
    }
    println!("  {} stop engagements, {} modes visited", sim.stop_contact_count(), sim.modes_built());

    // Step-size independence over the first 8 s (every kind of event in it).
    let fine = &rows[..8000];
    let rms: Vec<f64> = (0..Signal::ALL.len())
        .map(|j| (fine.iter().map(|r| r.1[j] * r.1[j]).sum::<f64>() / fine.len() as f64).sqrt().max(1e-300))
        .collect();
    let fine_events: Vec<_> = events.iter().filter(|e| e.time <= 8.0).collect();
    for steps in [&[0.01][..], &[0.0073], &[0.0011, 0.0037, 0.0004, 0.01, 0.0022]] {
        let (other, other_events, _) = run(steps, 8.0);
        let mut compared = 0;
        for (t, out, contact, airborne) in &other {
            let k = (t / H).round() as usize;
            if (k as f64 * H - t).abs() > 1e-9 || k == 0 || k > fine.len() {
                continue;
            }
            let f = &fine[k - 1];
            for j in 0..Signal::ALL.len() {
                assert!(
                    (out[j] - f.1[j]).abs() <= 1e-9 * rms[j],
                    "{steps:?}: {:?} at {t}: {} vs {}",
                    Signal::ALL[j],
                    out[j],
                    f.1[j]
                );
            }
            assert_eq!(contact, &f.2, "{steps:?} at {t}");
            assert!((airborne[0] - f.3[0]).abs() < 1e-12 && (airborne[1] - f.3[1]).abs() < 1e-12);
            compared += 1;
        }
        assert!(compared > 100, "{steps:?}: only {compared} shared points");
        let other_events: Vec<_> = other_events.iter().filter(|e| e.time <= 8.0).collect();
        assert_eq!(other_events.len(), fine_events.len(), "{steps:?}");
        for (a, b) in other_events.iter().zip(&fine_events) {
            assert!(a.kind_matches(b) && (a.time - b.time).abs() < 1e-12, "{steps:?}: {a:?} vs {b:?}");
        }
    }
}

trait SameEvent {
    fn kind_matches(&self, other: &Self) -> bool;
}

impl SameEvent for vehicle_ride::ride::Event {
    fn kind_matches(&self, other: &Self) -> bool {
        self.axle == other.axle && std::mem::discriminant(&self.kind) == std::mem::discriminant(&other.kind)
    }
}

/// Dampers at zero, stops off, engine off: over a bump that throws the front wheel, the work of the road on the
/// tyres equals the change of kinetic plus potential energy (springs, tyres, gravity).
#[test]
fn energy_balance_over_a_bump() {
    let mut p = VehicleParams::default();
    p.engine.unbalance = 0.0;
    p.front_damping = 0.0;
    p.rear_damping = 0.0;
    p.mount_damping = 0.0;
    p.limits.stops = false;
    let v = 15.0;
    let dt = 2.5e-5;
    // A 70 mm, 0.6 m long (1 − cos) bump, fed through road.heightInput.
    let bump = |x: f64| {
        if (1.0..1.6).contains(&x) {
            0.035 * (1.0 - (2.0 * std::f64::consts::PI * (x - 1.0) / 0.6).cos())
        } else {
            0.0
        }
    };
    let mut sim = Simulation::new(&p, &external(), H, 0.0, v, 0.0).unwrap();
    let kt = 2.0 * p.tire.stiffness();
    let statics = static_loads(&p);
    let m = [p.body_mass, p.pitch_inertia, p.engine_mass, p.front_axle_mass, p.rear_axle_mass];
    let energy = |sim: &Simulation| {
        let x = sim.state();
        let q = &x.as_slice()[..NQ];
        let qd = &x.as_slice()[NQ..2 * NQ];
        let kinetic: f64 = (0..NQ).map(|i| 0.5 * m[i] * qd[i] * qd[i]).sum();
        let (a, b, e) = (p.front_axle, p.rear_axle, p.engine_mount);
        let df = q[0] + a * q[1] - q[3];
        let dr = q[0] - b * q[1] - q[4];
        let dm = q[2] - q[0] - e * q[1];
        let springs = 0.5 * (p.front_stiffness * df * df + p.rear_stiffness * dr * dr + p.mount_stiffness * dm * dm);
        // Tyre and gravity about the static equilibrium: ½kt(δ − δs)² on the road, −Ws·δ + ½kt·δs² off it (δ the
        // total compression), plus Ws·q, which makes the road's power F·q̇ with F the total tyre force.
        let road = sim.road_heights();
        let tyres: f64 = (0..2)
            .map(|axle| {
                let delta_s = statics[axle] / kt;
                let delta = delta_s + road[axle] - q[3 + axle];
                let u = if delta > 0.0 {
                    0.5 * kt * (delta - delta_s).powi(2)
                } else {
                    -statics[axle] * delta + 0.5 * kt * delta_s * delta_s
                };
                u + statics[axle] * road[axle]
            })
            .sum();
        kinetic + springs + tyres
    };
    let e0 = energy(&sim);
    let mut work = 0.0;
    let mut t = 0.0;
    let mut prev = (sim.road_heights(), [sim.output(Signal::FrontTireLoad), sim.output(Signal::RearTireLoad)]);
    let mut peak = 0.0f64;
    let mut lifted = false;
    while t < 0.5 {
        // At each grid point the input continues from where it is, at the rate that reaches the bump's height one
        // grid point later (fmi2SetRealInputDerivatives): a continuous piecewise-linear road, as the FMU's record.
        let n = (t / H).round() as u64;
        if (t - n as f64 * H).abs() < 1e-12 {
            let (now, next) = (bump(v * n as f64 * H), bump(v * (n + 1) as f64 * H));
            sim.set_height_input(now).unwrap();
            sim.set_height_rate((next - now) / H).unwrap();
        }
        t += dt;
        sim.advance_to(t);
        lifted |= !sim.in_contact(0);
        let now = (sim.road_heights(), [sim.output(Signal::FrontTireLoad), sim.output(Signal::RearTireLoad)]);
        for (axle, static_load) in statics.iter().enumerate() {
            // Road velocity is constant between samples; the total force is Ws + dynamic load (trapezoid).
            let force = static_load + 0.5 * (prev.1[axle] + now.1[axle]);
            work += force * (now.0[axle] - prev.0[axle]);
        }
        prev = now;
        peak = peak.max((energy(&sim) - e0).abs());
    }
    let change = energy(&sim) - e0;
    println!(
        "energy over the bump: work of the road {work:.6} J, change of energy {change:.6} J, peak |ΔE| {peak:.3} J"
    );
    assert!(lifted, "test premise: the bump throws the front wheel");
    // The work by the trapezoid on 25 µs points: its error goes as dt² (measured: 1.8e-5 of the peak at 100 µs,
    // 1.4e-6 at 25 µs), so the bound is the quadrature's, not the FMU's.
    assert!((work - change).abs() < 1e-5 * peak, "work {work} J vs energy change {change} J (peak {peak} J)");
}

/// A state saved with a wheel in the air restores exactly: through the FMU's serialized state into a fresh
/// instance, the run continues bit for bit (mode, airborne times and counters included).
#[test]
fn a_state_saved_in_the_air_restores_exactly() {
    let mut m = RideModel::default();
    m.road.class = RoadClass::E;
    m.speed = 80.0 / 3.6;
    let exp = Experiment { start_time: 0.0, stop_time: None, tolerance: None };
    m.exit_initialization(&exp, &mut NoLog).unwrap();
    let mut t = 0.0;
    while m.in_contact(0) && m.in_contact(1) {
        m.do_step(t, 0.001, &mut NoLog).unwrap();
        t += 0.001;
        assert!(t < 30.0);
    }
    let snap = Snapshot { state: FmiState::StepComplete, experiment: Some(exp), model: m.clone() };
    let bytes = serialize(&snap).unwrap();
    let mut restored = deserialize::<RideModel>(&bytes).unwrap().model;
    restored.after_deserialize().unwrap();
    assert_eq!((restored.in_contact(0), restored.in_contact(1)), (m.in_contact(0), m.in_contact(1)));
    assert_eq!(restored.lift_off_count(), m.lift_off_count());
    let lift_offs_at_save = m.lift_off_count();
    let outputs = |m: &RideModel| {
        let s = m.simulation().unwrap();
        (
            s.outputs().map(f64::to_bits),
            [s.airborne_time(0).to_bits(), s.airborne_time(1).to_bits()],
            s.lift_off_count(),
            s.stop_contact_count(),
            s.mode(),
        )
    };
    for _ in 0..2000 {
        m.do_step(m.time(), 0.001, &mut NoLog).unwrap();
        restored.do_step(restored.time(), 0.001, &mut NoLog).unwrap();
        assert_eq!(outputs(&m), outputs(&restored));
    }
    // Without new lift-offs after the save, the counters compared above would not have been exercised.
    assert!(
        restored.lift_off_count() > lift_offs_at_save,
        "the continuation saw no lift-off after the save ({lift_offs_at_save} before it)"
    );
}
