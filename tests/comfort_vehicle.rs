//! ISO 2631-1 figures of the vehicle: the Wk filter integrated with the vehicle reproduces the analog
//! weighting of the seat's response to a pure engine sine, and the figures their closed forms.

use nalgebra::{Complex, DMatrix, DVector};
use vehicle_ride::ride::{dof, Generator, Matrices, RoadParams, Signal, Simulation, VehicleParams};

#[test]
fn signal_table_is_in_declaration_order() {
    for (i, s) in Signal::ALL.iter().enumerate() {
        assert_eq!(*s as usize, i, "{s:?}");
    }
}

/// Seat acceleration amplitude for a unit-less engine force `U ω²` at ω, from the dynamic stiffness.
fn seat_amplitude(p: &VehicleParams) -> f64 {
    let omega = p.engine.omega();
    let m = Matrices::new(p);
    let z = DMatrix::from_fn(5, 5, |i, j| Complex::new(m.k[(i, j)] - omega * omega * m.m[(i, j)], omega * m.c[(i, j)]));
    let mut f = DVector::from_element(5, Complex::new(0.0, 0.0));
    f[dof::ENGINE] = Complex::new(p.engine.amplitude(), 0.0);
    let q = z.lu().solve(&f).unwrap();
    ((q[dof::BODY] + q[dof::PITCH] * p.seat) * omega * omega).norm()
}

/// ISO 2631-1's Wk gain written out from the standard's formula (f1 0.4, f2 100, f3 = f4 12.5, Q4 0.63, f5 2.37,
/// Q5 0.91, f6 3.35, Q6 0.91), not from the crate's weighting code, so a wrong filter constant there cannot cancel.
fn iso_wk_gain(f: f64) -> f64 {
    let s = Complex::new(0.0, std::f64::consts::TAU * f);
    let w = |hz: f64| std::f64::consts::TAU * hz;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let r2 = std::f64::consts::SQRT_2;
    let hh = s * s / (s * s + r2 * w1 * s + w1 * w1);
    let hl = w2 * w2 / (s * s + r2 * w2 * s + w2 * w2);
    let ht = (s + w3) * (w4 * w4 / w3) / (s * s + w4 / 0.63 * s + w4 * w4);
    let hs = (s * s + w5 / 0.91 * s + w5 * w5) / (s * s + w6 / 0.91 * s + w6 * w6);
    (hh * hl * ht * hs).norm()
}

#[test]
fn engine_sine_gives_the_closed_form_comfort_figures() {
    // The vehicle and its filters start in the sine's periodic steady state and the record holds whole periods,
    // so every figure is exact up to rounding (measured ≤ 1e-12): 1e-9 leaves room for that and no more.
    const ROUNDING: f64 = 1e-9;
    for f in [2.0, 4.0, 8.0, 12.5, 25.0, 40.0, 60.0] {
        let mut p = VehicleParams::default();
        p.engine.order = 1;
        p.engine.speed = 60.0 * f;
        let road = RoadParams { generator: Generator::External, ..RoadParams::default() };
        let mut sim = Simulation::new(&p, &road, 0.001, 0.0, 10.0, 0.0).unwrap();
        let periods = (20.0 * f).round();
        let t_end = periods / f;
        sim.advance_to(t_end);
        let c = sim.comfort();
        let amplitude = seat_amplitude(&p) * iso_wk_gain(f);
        let aw = amplitude / 2f64.sqrt();
        // VDV of a sine: (∫ A⁴ sin⁴ dt)^¼ = A (3T/8)^¼; the record has whole periods.
        let vdv = amplitude * (3.0 * t_end / 8.0).powf(0.25);
        let rel = |x: f64, y: f64| (x / y - 1.0).abs();
        println!(
            "{f:5.1} Hz: a_w {:+.1e}, VDV {:+.1e}, running RMS {:+.1e}, MTVV {:+.1e}",
            c.aw / aw - 1.0,
            c.vdv / vdv - 1.0,
            c.running_rms / aw - 1.0,
            c.mtvv / aw - 1.0
        );
        assert!(rel(c.aw, aw) < ROUNDING, "{f} Hz: a_w {} vs {aw}", c.aw);
        assert!(rel(c.vdv, vdv) < ROUNDING, "{f} Hz: VDV {} vs {vdv}", c.vdv);
        // Sampled peak of a sine: at 1 kHz within 1 − cos(π f/1000) of the amplitude.
        let slack = 1.0 - (std::f64::consts::PI * f / 1000.0).cos();
        assert!(
            c.crest_factor <= 2f64.sqrt() * (1.0 + ROUNDING)
                && c.crest_factor >= 2f64.sqrt() * (1.0 - slack) * (1.0 - ROUNDING),
            "{f} Hz: crest {}",
            c.crest_factor
        );
        // A 1 s window holds whole periods of sin² (period 1/(2f)) at every f here: the running RMS is flat at a_w.
        assert!(rel(c.running_rms, aw) < ROUNDING && rel(c.mtvv, aw) < ROUNDING, "{f} Hz: {c:?}");
    }
}

#[test]
fn comfort_start_time_excludes_the_samples_before_it() {
    // Engine on only for the first second is not expressible; instead compare a run counted from 2 s with
    // the statistics of the same signal recomputed from the weighted samples after 2 s.
    let p = VehicleParams::default();
    let road = RoadParams::default();
    let mut counted = Simulation::new(&p, &road, 0.001, 0.0, 16.0, 0.0).unwrap();
    counted.set_comfort_start(2.0).unwrap();
    let mut sum2 = 0.0;
    let mut n = 0;
    for k in 1..=5000 {
        let t = k as f64 * 0.001;
        counted.advance_to(t);
        if k >= 2000 {
            let a = counted.output(Signal::WeightedSeat);
            sum2 += a * a;
            n += 1;
        }
    }
    let aw = (sum2 / n as f64).sqrt();
    let c = counted.comfort();
    assert!((c.aw - aw).abs() <= 1e-12 * aw, "{} vs {aw}", c.aw);
}

/// The running statistics take, at every grid point, exactly the weighted signals a reader gets: the figures equal
/// those of the same statistics fed from `output(WeightedSeat / WeightedPitch)` after each step, bit for bit, on a
/// class E drive that lifts the wheels and hits the stops (so the samples come from many modes).
#[test]
fn statistics_take_the_weighted_signals_a_reader_gets() {
    use vehicle_ride::ride::comfort::RunningStatistics;
    use vehicle_ride::ride::RoadClass;
    let p = VehicleParams::default();
    let road = RoadParams { class: RoadClass::E, ..RoadParams::default() };
    let h = 0.001;
    let mut sim = Simulation::new(&p, &road, h, 0.0, 80.0 / 3.6, 0.0).unwrap();
    let (mut seat, mut pitch) = (RunningStatistics::new(h), RunningStatistics::new(h));
    for k in 1..=20_000 {
        sim.advance_to(k as f64 * h);
        seat.push(sim.output(Signal::WeightedSeat));
        pitch.push(sim.output(Signal::WeightedPitch));
    }
    assert!(sim.lift_off_count() > 0 && sim.stop_contact_count() > 0, "the drive switches modes");
    let c = sim.comfort();
    let pairs = [
        (c.aw, seat.aw()),
        (c.vdv, seat.vdv()),
        (c.mtvv, seat.mtvv()),
        (c.crest_factor, seat.crest_factor()),
        (c.running_rms, seat.running_rms()),
        (c.pitch_aw, pitch.aw()),
    ];
    for (run, reader) in pairs {
        assert_eq!(run.to_bits(), reader.to_bits(), "{run} vs {reader}");
    }
}
