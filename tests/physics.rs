//! The half-vehicle physics against independent computations: element energy, eigenvalues, a Taylor-series
//! matrix exponential, the frequency response, and exact static equilibria.

use nalgebra::{Complex, DMatrix, SMatrix, SVector};
use vehicle_ride::ride::{
    augmented, dof, Discrete, Generator, Input, Matrices, RoadParams, Signal, Simulation, State, StateSpace,
    VehicleParams, NA, NQ, NX, OSC_COS,
};

type Mat5 = SMatrix<f64, 5, 5>;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// K from the potential energy `V = ½ Σ k Δ²`: each element contributes `k dᵀd` with `Δ = d·q` (docs/model/vehicle.md).
fn stiffness_from_energy(front: f64, rear: f64, mount: f64, tire: f64, p: &VehicleParams) -> Mat5 {
    let (a, b, e) = (p.front_axle, p.rear_axle, p.engine_mount);
    let rows: [([f64; 5], f64); 5] = [
        ([1.0, a, 0.0, -1.0, 0.0], front),  // Δf = zb + aθ − zf
        ([1.0, -b, 0.0, 0.0, -1.0], rear),  // Δr = zb − bθ − zr
        ([-1.0, -e, 1.0, 0.0, 0.0], mount), // Δm = ze − zb − eθ
        ([0.0, 0.0, 0.0, 1.0, 0.0], tire),  // front tyre zf − qf
        ([0.0, 0.0, 0.0, 0.0, 1.0], tire),  // rear tyre zr − qr
    ];
    let mut k = Mat5::zeros();
    for (d, kk) in rows {
        let d = SVector::<f64, 5>::from(d);
        k += d * d.transpose() * kk;
    }
    k
}

#[test]
fn stiffness_and_damping_are_symmetric_and_follow_from_the_element_energy() {
    let mut p = VehicleParams::default();
    p.tire.damping = 123.0;
    let m = Matrices::new(&p);
    let kt = 2.0 * p.tire.stiffness();
    assert_eq!(m.k, m.k.transpose());
    assert_eq!(m.c, m.c.transpose());
    let k_ref = stiffness_from_energy(p.front_stiffness, p.rear_stiffness, p.mount_stiffness, kt, &p);
    let c_ref = stiffness_from_energy(p.front_damping, p.rear_damping, p.mount_damping, 123.0, &p);
    assert!((m.k - k_ref).abs().max() <= 1e-9 * k_ref.abs().max(), "K\n{}\nvs\n{}", m.k, k_ref);
    assert!((m.c - c_ref).abs().max() <= 1e-9 * c_ref.abs().max());
    // Road enters through the tyres only.
    assert_eq!(m.kq[(dof::FRONT, 0)], kt);
    assert_eq!(m.kq[(dof::REAR, 1)], kt);
    assert_eq!(m.kq.iter().filter(|v| **v != 0.0).count(), 2);
    assert_eq!(m.cq[(dof::FRONT, 0)], 123.0);
    assert_eq!(m.cq.iter().filter(|v| **v != 0.0).count(), 2);
    // M is the diagonal of the masses.
    assert_eq!(m.m.diagonal(), SVector::<f64, 5>::from([1013.0, 1670.0, 160.0, 85.0, 75.0]));
}

#[test]
fn tyre_stiffness_follows_rhyne_law_at_the_papers_pressures() {
    // docs/model/tyre.md: 183.5 / 220.9 / 258.4 kN/m per tyre at 0.20 / 0.25 / 0.30 MPa for a 195/65R15.
    for (pressure, expected) in [(0.20e6, 183.5e3), (0.25e6, 220.9e3), (0.30e6, 258.4e3)] {
        let mut p = VehicleParams::default();
        p.tire.pressure = pressure;
        let k = p.tire.stiffness();
        assert!(close(k, expected, 0.5e-3), "{pressure} Pa: {k} N/m vs {expected}");
    }
}

#[test]
fn static_axle_loads_split_sixty_forty() {
    let p = VehicleParams::default();
    let [f, r] = p.static_axle_masses();
    assert!((f - 800.5).abs() < 0.05 && (r - 532.5).abs() < 0.05, "{f} {r}");
    assert!((f + r - 1333.0).abs() < 1e-9);
    assert!((p.front_axle_load_share() - 0.6005).abs() < 1e-4);
}

/// Undamped natural frequencies (Hz), ascending: eigenvalues of M^-½ K M^-½.
fn undamped(p: &VehicleParams) -> Vec<f64> {
    let m = Matrices::new(p);
    let s = m.m.diagonal().map(|v| 1.0 / v.sqrt());
    let sym = Mat5::from_fn(|i, j| s[i] * m.k[(i, j)] * s[j]);
    let mut f: Vec<f64> =
        sym.symmetric_eigen().eigenvalues.iter().map(|l| l.sqrt() / (2.0 * std::f64::consts::PI)).collect();
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn undamped_natural_frequencies_match_the_spec() {
    let expected = [1.198, 1.354, 10.33, 12.06, 12.71];
    let f = undamped(&VehicleParams::default());
    for (got, want) in f.iter().zip(expected) {
        assert!(close(*got, want, 1e-3), "{f:?} vs {expected:?}");
    }
}

#[test]
fn natural_frequencies_move_with_tyre_pressure_and_springs_as_the_spec_says() {
    let hop = |pressure: f64| {
        let mut p = VehicleParams::default();
        p.tire.pressure = pressure;
        let f = undamped(&p);
        (f[3], f[4])
    };
    let (a, b) = hop(0.20e6);
    assert!(close(a, 11.11, 1e-3) && close(b, 11.68, 1e-3), "{a} {b}");
    let (a, b) = hop(0.30e6);
    assert!(close(a, 12.95, 1e-3) && close(b, 13.67, 1e-3), "{a} {b}");
    for (scale, first) in [(0.75, 1.050), (1.25, 1.323)] {
        let mut p = VehicleParams::default();
        p.front_stiffness *= scale;
        p.rear_stiffness *= scale;
        let f = undamped(&p)[0];
        assert!(close(f, first, 1e-3), "springs ×{scale}: {f}");
    }
}

#[test]
fn damped_natural_frequencies_and_damping_ratios_match_the_spec() {
    let p = VehicleParams::default();
    let ss = StateSpace::new(&Matrices::new(&p), &p);
    let am = DMatrix::from_fn(2 * NQ, 2 * NQ, |i, j| ss.a[(i, j)]);
    let mut modes: Vec<(f64, f64)> = am
        .complex_eigenvalues()
        .iter()
        .filter(|l: &&Complex<f64>| l.im > 0.0)
        .map(|l| (l.norm() / (2.0 * std::f64::consts::PI), -l.re / l.norm()))
        .collect();
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    let expected = [(1.216, 0.259), (1.372, 0.276), (10.38, 0.094), (11.82, 0.286), (12.55, 0.216)];
    assert_eq!(modes.len(), 5, "{modes:?}");
    for ((f, z), (fe, ze)) in modes.iter().zip(expected) {
        assert!(close(*f, fe, 1e-3), "{modes:?}");
        assert!((z - ze).abs() <= 0.0015, "{modes:?}");
    }
}

/// exp(Z) by scaling and squaring of a Taylor series: independent of nalgebra's Padé approximant.
fn expm_taylor(z: &SMatrix<f64, NA, NA>) -> SMatrix<f64, NA, NA> {
    let squarings = 8;
    let zs = z / f64::from(1u32 << squarings);
    let mut term = SMatrix::<f64, NA, NA>::identity();
    let mut sum = term;
    for k in 1..30 {
        term = term * zs / k as f64;
        sum += term;
    }
    for _ in 0..squarings {
        sum = sum * sum;
    }
    sum
}

#[test]
fn discrete_step_equals_the_exponential_of_the_augmented_system() {
    let mut p = VehicleParams::default();
    p.tire.damping = 250.0; // exercise the road-rate input too
    let ss = StateSpace::new(&Matrices::new(&p), &p);
    for h in [0.001, 0.00037, 0.004] {
        let d = Discrete::new(&ss, h);
        let e = expm_taylor(&augmented(&ss, h));
        let x = State::from_fn(|i, _| (i as f64 * 0.37).sin() * 1e-2);
        let u = Input::new(0.012, -0.007);
        let w = Input::new(0.3, -0.45);
        let mut xuw = SVector::<f64, NA>::zeros();
        xuw.fixed_rows_mut::<NX>(0).copy_from(&x);
        xuw.fixed_rows_mut::<2>(NX).copy_from(&u);
        xuw.fixed_rows_mut::<2>(NX + 2).copy_from(&w);
        let want = (e * xuw).fixed_rows::<NX>(0).into_owned();
        let got = d.step(&x, &u, &w);
        let scale = want.abs().max();
        assert!((got - want).abs().max() <= 1e-12 * scale, "h = {h}: {}", (got - want).abs().max() / scale);
        let phi_ref = e.fixed_view::<NX, NX>(0, 0).into_owned();
        assert!((d.phi - phi_ref).abs().max() <= 1e-12 * phi_ref.abs().max());
    }
}

/// The first-order hold is exact: compare with a fine RK4 integration of ẋ = Ax + Bu(t) + Bw u̇, u linear.
#[test]
fn first_order_hold_is_exact_for_a_linear_input() {
    let mut p = VehicleParams::default();
    p.tire.damping = 250.0;
    let ss = StateSpace::new(&Matrices::new(&p), &p);
    let h = 0.002;
    let x0 = State::from_fn(|i, _| if i < NX - 2 { (i as f64).cos() * 1e-3 } else { [1.0, 0.0][i - (NX - 2)] });
    let u0 = Input::new(0.01, -0.02);
    let w = Input::new(2.0, 1.5);
    let f = |t: f64, x: &State| ss.a * x + ss.b * (u0 + w * t) + ss.bw * w;
    let n = 20_000;
    let dt = h / n as f64;
    let mut x = x0;
    for i in 0..n {
        let t = i as f64 * dt;
        let k1 = f(t, &x);
        let k2 = f(t + dt / 2.0, &(x + k1 * (dt / 2.0)));
        let k3 = f(t + dt / 2.0, &(x + k2 * (dt / 2.0)));
        let k4 = f(t + dt, &(x + k3 * dt));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    let exact = Discrete::new(&ss, h).step(&x0, &u0, &w);
    let err = (exact - x).abs().max() / x.abs().max();
    assert!(err < 1e-10, "FOH vs RK4: {err}");
}

fn external() -> RoadParams {
    RoadParams { generator: Generator::External, ..RoadParams::default() }
}

#[test]
fn flat_road_and_engine_off_stay_at_rest_exactly() {
    let mut p = VehicleParams::default();
    p.engine.unbalance = 0.0;
    let mut sim = Simulation::new(&p, &external(), 0.001, 0.0, 16.0, 0.0).unwrap();
    for k in 1..=2000 {
        sim.advance_to(k as f64 * 0.0073);
    }
    assert!(sim.state().iter().take(2 * NQ).all(|v| *v == 0.0), "{}", sim.state());
    for s in Signal::ALL {
        if s != Signal::EngineForce {
            assert_eq!(sim.output(s), 0.0, "{s:?}");
        }
    }
}

#[test]
fn a_raised_road_starts_and_stays_in_static_equilibrium() {
    let mut p = VehicleParams::default();
    p.engine.unbalance = 0.0;
    let h = 0.05;
    let mut sim = Simulation::new(&p, &external(), 0.001, 0.0, 10.0, h).unwrap();
    for k in 0..=100 {
        sim.advance_to(k as f64 * 0.01);
        // Rigid lift: every mass up by h, no pitch, no load, no acceleration.
        for s in [Signal::BodyHeave, Signal::EngineHeave, Signal::FrontAxleHeave, Signal::RearAxleHeave] {
            assert!((sim.output(s) - h).abs() < 1e-14, "{s:?} {}", sim.output(s));
        }
        for s in
            [Signal::Pitch, Signal::SeatAcceleration, Signal::FrontTireLoad, Signal::RearTireLoad, Signal::FrontTravel]
        {
            assert!(sim.output(s).abs() < 1e-9, "{s:?} {}", sim.output(s));
        }
    }
}

/// The engine's response starts periodic: after one period the state is back, and the seat amplitude equals
/// the frequency response |(K − ω²M + jωC)⁻¹ e₃|·Uω² at the seat.
#[test]
fn engine_response_starts_in_its_periodic_steady_state() {
    let p = VehicleParams::default();
    let omega = p.engine.omega();
    let period = 2.0 * std::f64::consts::PI / omega;
    let h = period / 40.0;
    let mut sim = Simulation::new(&p, &external(), h, 0.0, 0.0, 0.0).unwrap();
    let x0 = *sim.state();
    let mut peak: f64 = 0.0;
    for k in 1..=40 {
        sim.advance_to(k as f64 * h);
        peak = peak.max(sim.output(Signal::SeatAcceleration).abs());
    }
    let drift = (sim.state() - x0).abs().max() / x0.abs().max();
    assert!(drift < 1e-9, "state after one period differs by {drift}");
    // Frequency response.
    let m = Matrices::new(&p);
    let dyn_stiff =
        DMatrix::from_fn(5, 5, |i, j| Complex::new(m.k[(i, j)] - omega * omega * m.m[(i, j)], omega * m.c[(i, j)]));
    let mut f = nalgebra::DVector::from_element(5, Complex::new(0.0, 0.0));
    f[dof::ENGINE] = Complex::new(p.engine.amplitude(), 0.0);
    let q = dyn_stiff.lu().solve(&f).unwrap();
    let seat = (q[dof::BODY] + q[dof::PITCH] * p.seat) * (-omega * omega);
    // Sampled peak of a sine at 40 points per period is within 1 − cos(π/40) of the amplitude.
    let amp = seat.norm();
    assert!(peak <= amp * (1.0 + 1e-9) && peak >= amp * (std::f64::consts::PI / 40.0).cos() - 1e-9, "{peak} vs {amp}");
    assert!((sim.output(Signal::EngineForce) - p.engine.amplitude()).abs() < 1e-6 * p.engine.amplitude());
    let _ = OSC_COS;
}

/// Communication points between grid points split an exact step into two: shared times agree.
#[test]
fn results_do_not_depend_on_the_communication_step() {
    let p = VehicleParams::default();
    let road = RoadParams::default();
    let run = |steps: &[f64]| {
        let mut sim = Simulation::new(&p, &road, 0.001, 0.0, 16.0, 0.0).unwrap();
        let mut t = 0.0;
        let mut i = 0;
        let mut out = Vec::new();
        while t < 2.0 - 1e-12 {
            t += steps[i % steps.len()];
            i += 1;
            sim.advance_to(t);
            out.push((t, sim.outputs()));
        }
        out
    };
    let fine = run(&[0.001]);
    let coarse = run(&[0.0073]);
    let varied = run(&[0.0011, 0.0037, 0.0004, 0.01, 0.0022]);
    let rms: Vec<f64> = (0..Signal::ALL.len())
        .map(|j| (fine.iter().map(|(_, o)| o[j] * o[j]).sum::<f64>() / fine.len() as f64).sqrt())
        .collect();
    let mut compared = 0;
    for other in [&coarse, &varied] {
        for (t, o) in other.iter() {
            if let Some((_, f)) = fine.iter().find(|(tf, _)| (tf - t).abs() < 1e-9) {
                for j in 0..Signal::ALL.len() {
                    assert!((o[j] - f[j]).abs() <= 1e-9 * rms[j].max(1e-300), "{:?} at {t}", Signal::ALL[j]);
                }
                compared += 1;
            }
        }
    }
    assert!(compared > 20, "only {compared} shared points");
}

#[test]
fn invalid_parameters_are_named() {
    let p = VehicleParams { body_mass: -1.0, ..VehicleParams::default() };
    let e = p.validate().unwrap_err();
    assert_eq!(e.name, "body.mass");
    assert!(e.to_string().contains("-1"), "{e}");
    let mut p = VehicleParams::default();
    p.tire.pressure = f64::NAN;
    assert_eq!(p.validate().unwrap_err().name, "tire.pressure");
    let mut p = VehicleParams::default();
    p.engine.order = 0;
    assert_eq!(p.validate().unwrap_err().name, "engine.order");
    let road = RoadParams::default();
    for (h, v) in [(0.0, 10.0), (-0.001, 10.0), (f64::NAN, 10.0), (0.001, -1.0), (0.001, f64::INFINITY)] {
        let e = Simulation::new(&VehicleParams::default(), &road, h, 0.0, v, 0.0).unwrap_err();
        assert!(e.name == "solver.internalStep" || e.name == "vehicle.speed", "{e}");
    }
}
