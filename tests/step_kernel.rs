//! The blocked step kernel against the dense exact step it replaces: the same discretisation, with the
//! entries that the structure of `A` makes exactly zero set to zero and the zero blocks skipped.
//!
//! - The entries set to zero are rounding in the matrix exponential computed densely (≤ 1e-15 of the block's size),
//!   so the structure found from `A`'s graph is the true one.
//! - In every mode of docs/model/contact.md and for parameter sets that change the couplings (tyre damping, engine off, a curved
//!   damper), the kernel runs by blocks, and one step equals the dense step within the bound on reordering a sum of 31
//!   products (2·31·ε of the sum of their magnitudes).
//! - Over 200 000 steps (200 s at 1 ms) on a road of many wavelengths, in modes with the tyres on the road, the two
//!   trajectories stay within 1e-12 of each state's range: rounding differences do not grow (every mode there but
//!   the engine oscillator decays, and the oscillator's block is the same in both).

use vehicle_ride::ride::{
    augmented, augmented_affine, AxleMode, DamperCurve, DamperRegion, Discrete, Input, Matrices, Mode, State,
    StateSpace, StopState, VehicleParams, NA, NA1, NU, NX,
};

/// The tyre and stop modes of docs/model/contact.md on the straight damper, and each piece of a curved damper (docs/model/dampers.md) on the front
/// axle against each on the rear.
fn all_modes() -> Vec<Mode> {
    let axle = |k: usize| AxleMode {
        airborne: k % 2 == 1,
        stop: [StopState::Free, StopState::Bump, StopState::Rebound][k / 2],
        damper: DamperRegion::default(),
    };
    let pieces = [
        DamperRegion::CompressionLow,
        DamperRegion::CompressionHigh,
        DamperRegion::ReboundLow,
        DamperRegion::ReboundHigh,
    ];
    let damper = |d| AxleMode { damper: d, ..AxleMode::default() };
    let contact_and_stops = (0..36).map(|i| Mode { axles: [axle(i % 6), axle(i / 6)] });
    let curves = pieces.iter().flat_map(|&f| pieces.iter().map(move |&r| Mode { axles: [damper(f), damper(r)] }));
    contact_and_stops.chain(curves).collect()
}

fn variants() -> Vec<VehicleParams> {
    let d = VehicleParams::default();
    let mut damped_tyre = d.clone();
    damped_tyre.tire.damping = 300.0;
    let mut no_engine = d.clone();
    no_engine.engine.unbalance = 0.0;
    let mut curved = d.clone();
    curved.dampers = [DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 }; 2];
    vec![d, damped_tyre, no_engine, curved]
}

/// A state with every component of its own scale, deterministic.
fn some_state(seed: u64) -> State {
    let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    State::from_fn(|i, _| {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let r = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        r * [1e-2, 1e-1, 1.0][i % 3]
    })
}

#[test]
fn zeroed_entries_are_rounding_in_the_dense_exponential() {
    for p in variants() {
        for mode in all_modes() {
            let ss = StateSpace::new(&Matrices::for_mode(&p, mode), &p);
            for h in [1e-3, 3.7e-4, 1e-3 / (1u64 << 20) as f64] {
                let d = Discrete::new(&ss, h);
                let (phi, gu, gw) = if ss.is_affine() {
                    let e = augmented_affine(&ss, h).exp();
                    let _ = NA1;
                    (
                        e.fixed_view::<NX, NX>(0, 0).into_owned(),
                        e.fixed_view::<NX, NU>(0, NX).into_owned(),
                        e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
                    )
                } else {
                    let e = augmented(&ss, h).exp();
                    let _ = NA;
                    (
                        e.fixed_view::<NX, NX>(0, 0).into_owned(),
                        e.fixed_view::<NX, NU>(0, NX).into_owned(),
                        e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
                    )
                };
                // Where the kernel kept an entry it is the dense one, bit for bit; where it set 0 the dense one is
                // rounding.
                let check = |name: &str, mine: &[f64], dense: &[f64]| {
                    let scale = dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    for (a, b) in mine.iter().zip(dense) {
                        if *a == 0.0 {
                            assert!(b.abs() <= 1e-15 * scale, "{mode:?} h {h}: zeroed {name} entry {b:e} of {scale:e}");
                        } else {
                            assert_eq!(a.to_bits(), b.to_bits(), "{mode:?} h {h}: {name} entry changed");
                        }
                    }
                };
                check("Φ", d.phi.as_slice(), phi.as_slice());
                check("Γu", d.gamma_u.as_slice(), gu.as_slice());
                check("Γw", d.gamma_w.as_slice(), gw.as_slice());
            }
        }
    }
}

#[test]
fn one_blocked_step_equals_the_dense_step() {
    for p in variants() {
        for mode in all_modes() {
            let ss = StateSpace::new(&Matrices::for_mode(&p, mode), &p);
            for h in [1e-3, 3.7e-4, 1e-3 / (1u64 << 20) as f64] {
                let d = Discrete::new(&ss, h);
                assert!(d.is_blocked(), "{mode:?}: the structure of docs/model/vehicle.md should hold in every mode");
                for seed in 0..20 {
                    let x = some_state(seed);
                    let u = Input::new(0.01 * (seed as f64).sin(), -0.02);
                    let w = Input::new(0.3, 0.1 * (seed as f64).cos());
                    let (a, b) = (d.step(&x, &u, &w), d.step_dense(&x, &u, &w));
                    // Two sums of the same 31 products in different orders differ by at most 2·31·ε·Σ|terms|.
                    let terms = d.phi.abs() * x.abs()
                        + d.gamma_u.abs() * u.abs()
                        + d.gamma_w.abs() * w.abs()
                        + d.gamma_c.map_or(State::zeros(), |c| c.abs());
                    for i in 0..NX {
                        let bound = 2.0 * 31.0 * f64::EPSILON * terms[i];
                        let diff = (a[i] - b[i]).abs();
                        assert!(diff <= bound, "{mode:?} h {h} state {i}: {diff:e} > {bound:e}");
                    }
                }
            }
        }
    }
}

#[test]
fn long_runs_stay_together() {
    let h = 1e-3;
    for p in variants() {
        // Modes with both tyres on the road, where the motion decays to the road's forcing (a vehicle in free
        // flight drifts, and so does any difference between two roundings of it).
        let stops = |f, r| Mode {
            axles: [AxleMode { stop: f, ..AxleMode::default() }, AxleMode { stop: r, ..AxleMode::default() }],
        };
        for mode in [Mode::BASE, stops(StopState::Bump, StopState::Free), stops(StopState::Rebound, StopState::Bump)] {
            let ss = StateSpace::new(&Matrices::for_mode(&p, mode), &p);
            let d = Discrete::new(&ss, h);
            let (mut xa, mut xb) = (State::zeros(), State::zeros());
            let road = |t: f64| {
                let f = |x: f64| 0.01 * (x * 1.3).sin() + 0.004 * (x * 7.1).sin() + 0.001 * (x * 31.0).sin();
                Input::new(f(16.7 * t), f(16.7 * t - 2.7))
            };
            let mut lo = State::from_element(f64::INFINITY);
            let mut hi = State::from_element(f64::NEG_INFINITY);
            let mut worst = State::zeros();
            for n in 0..200_000u64 {
                let (t0, t1) = (n as f64 * h, (n + 1) as f64 * h);
                let (u0, u1) = (road(t0), road(t1));
                let w = (u1 - u0) / h;
                xa = d.step(&xa, &u0, &w);
                xb = d.step_dense(&xb, &u0, &w);
                lo = lo.inf(&xb);
                hi = hi.sup(&xb);
                worst = worst.sup(&(xa - xb).abs());
            }
            for i in 0..NX {
                let range = hi[i] - lo[i];
                assert!(worst[i] <= 1e-12 * range.max(1e-300), "{mode:?} state {i}: {:e} of range {range:e}", worst[i]);
            }
        }
    }
}
