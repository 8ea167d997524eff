//! Input interpolation, output derivatives and directional derivatives through the C API, each against an
//! independent answer: outputs that are each other's derivatives, exact integrals of ramps, and the
//! model's own stiffness, mass and tyre law.

mod common;
use common::vr;

use std::ptr::null_mut;

#[path = "common/fmi2_instance.rs"]
mod fmi2_instance;

use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::fmi2Status;
use vehicle_ride::ride::{Generator, VehicleParams};

const OK: fmi2Status = fmi2Status::fmi2OK;

type Fmu = fmi2_instance::Instance;

impl Fmu {
    fn new(external: bool) -> Self {
        let f = Fmu::initializing(c"d");
        if external {
            f.set_int("road.generator", Generator::External as i32);
        }
        f
    }
    fn set_int(&self, name: &str, v: i32) {
        assert_eq!(unsafe { fmi2SetInteger(self.0, &vr(name), 1, &v) }, OK, "{name}");
    }
    fn set(&self, name: &str, v: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.0, &vr(name), 1, &v) }, OK, "{name}");
    }
    fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.0, &vr(name), 1, &mut v) }, OK, "{name}");
        v
    }
    fn rate(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealOutputDerivatives(self.0, &vr(name), 1, &1, &mut v) }, OK, "{name}");
        v
    }
    fn set_rate(&self, name: &str, r: f64) {
        assert_eq!(unsafe { fmi2SetRealInputDerivatives(self.0, &vr(name), 1, &1, &r) }, OK, "{name}");
    }
    fn exit(&self) {
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.0) }, OK);
    }
    fn step(&self, t: f64, h: f64) {
        // Warnings (tyre lift-off, ISO 2631 advisories) are fine here.
        let s = unsafe { fmi2DoStep(self.0, t, h, 1) };
        assert!(s == OK || s == fmi2Status::fmi2Warning, "{s:?}");
    }
    fn ddv(&self, unknowns: &[&str], knowns: &[&str], seed: &[f64]) -> Result<Vec<f64>, fmi2Status> {
        let u: Vec<u32> = unknowns.iter().map(|n| vr(n)).collect();
        let k: Vec<u32> = knowns.iter().map(|n| vr(n)).collect();
        self.directional(&u, &k, seed)
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn output_derivatives_are_the_outputs_that_are_derivatives() {
    let f = Fmu::new(false);
    f.exit();
    let mut t = 0.0;
    for k in 1..=5 {
        let h = 0.0371 * k as f64;
        f.step(t, h);
        t += h;
        for (x, dx) in [
            ("body.heave", "body.heaveVelocity"),
            ("body.heaveVelocity", "body.heaveAcceleration"),
            ("body.pitch", "body.pitchRate"),
            ("body.pitchRate", "body.pitchAcceleration"),
            ("vehicle.distance", "vehicle.speed"),
        ] {
            assert!(close(f.rate(x), f.get(dx), 1e-10), "d({x})/dt = {} vs {dx} = {}", f.rate(x), f.get(dx));
        }
        // The jerk against a central difference of the acceleration over ±1 µs, on clones of the state.
        let mut state = null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(f.0, &mut state) }, OK);
        let jerk = f.rate("seat.acceleration");
        let a0 = f.get("seat.acceleration");
        f.step(t, 1e-6);
        let a1 = f.get("seat.acceleration");
        assert_eq!(unsafe { fmi2SetFMUstate(f.0, state) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(f.0, &mut state) }, OK);
        let fd = (a1 - a0) / 1e-6;
        assert!((jerk - fd).abs() <= 1e-3 * jerk.abs().max(1.0), "jerk {jerk} vs forward difference {fd}");
        assert_eq!(f.rate("comfort.seat.aw"), 0.0, "statistics change only at grid samples");
    }
    // Only first derivatives exist.
    let mut v = 0.0;
    let s = unsafe { fmi2GetRealOutputDerivatives(f.0, &vr("seat.acceleration"), 1, &2, &mut v) };
    assert_eq!(s, fmi2Status::fmi2Error);
}

#[test]
fn a_speed_ramp_moves_the_vehicle_by_its_exact_integral() {
    let f = Fmu::new(false);
    f.set("vehicle.speed", 10.0);
    f.exit();
    f.set_rate("vehicle.speed", 2.0);
    f.step(0.0, 1.0);
    // ∫0^1 (10 + 2t) dt = 11 m.
    assert!(close(f.get("vehicle.distance"), 11.0, 1e-12), "{}", f.get("vehicle.distance"));
    // Braking to standstill: the vehicle stops, it does not reverse. From 12 m/s at −6 m/s² it stops after
    // 2 s and 12 m.
    f.set("vehicle.speed", 12.0);
    f.set_rate("vehicle.speed", -6.0);
    f.step(1.0, 5.0);
    assert!(close(f.get("vehicle.distance"), 23.0, 1e-12), "{}", f.get("vehicle.distance"));
    assert_eq!(f.rate("vehicle.distance"), 0.0);
}

#[test]
fn a_height_ramp_is_followed_by_the_front_wheel_and_replayed_by_the_rear() {
    let f = Fmu::new(true);
    f.set("vehicle.speed", 13.0);
    f.set("engine.unbalance", 0.0);
    f.exit();
    f.set_rate("road.heightInput", 0.01);
    let wheelbase = VehicleParams::default().wheelbase();
    let mut t = 0.0;
    for _ in 0..100 {
        f.step(t, 0.01);
        t += 0.01;
        assert!(close(f.get("road.front.height"), 0.01 * t, 1e-9), "{} at {t}", f.get("road.front.height"));
    }
    // The rear wheel is where the front was wheelbase/speed earlier.
    let lag = wheelbase / 13.0;
    assert!(close(f.get("road.rear.height"), 0.01 * (t - lag), 1e-6), "{}", f.get("road.rear.height"));
    assert!(close(f.rate("road.front.height"), 0.01, 1e-9));
}

#[test]
fn directional_derivatives_of_outputs_with_respect_to_inputs_are_exact() {
    let f = Fmu::new(true);
    f.exit();
    f.step(0.0, 0.5);
    let p = VehicleParams::default();
    let kt = 2.0 * p.tire.stiffness();
    let names = ["road.front.height", "tire.front.load", "axle.front.acceleration", "body.heave", "road.rear.height"];
    let d = f.ddv(&names, &["road.heightInput"], &[1.0]).unwrap();
    let want = [1.0, kt, kt / p.front_axle_mass, 0.0, 0.0];
    for ((n, got), w) in names.iter().zip(&d).zip(want) {
        assert!((got - w).abs() <= 1e-9 * w.abs().max(1.0), "d{n}/dh = {got}, want {w}");
    }
    // No output feels the speed at once; the seed scales the result.
    let d = f.ddv(&names, &["vehicle.speed", "road.heightInput"], &[3.0, 0.5]).unwrap();
    for ((n, got), w) in names.iter().zip(&d).zip(want) {
        assert!((got - 0.5 * w).abs() <= 1e-9 * w.abs().max(1.0), "{n}: {got}");
    }
    // A parameter is no known after initialisation.
    assert_eq!(f.ddv(&names, &["body.mass"], &[1.0]), Err(fmi2Status::fmi2Error));
}

#[test]
fn directional_derivatives_at_initialisation_where_the_model_is_affine() {
    let f = Fmu::new(true);
    // Rhyne's law is affine in the pressure: dk/dp = 0.00028 · √(W·D) [mm] · g [N/kgf] per kPa·mm → N/m per Pa.
    let p = VehicleParams::default();
    let root = (p.tire.width * 1000.0 * p.tire.rim_diameter * 1000.0).sqrt();
    let want = 0.00028 * root * 9.80665;
    let d = f.ddv(&["tire.stiffness"], &["tire.pressure"], &[1.0]).unwrap();
    assert!(close(d[0], want, 1e-9), "{} vs {want}", d[0]);
    // The static equilibrium is affine in the road height: the whole car rises with it.
    let d = f.ddv(&["body.heave", "axle.rear.heave", "body.pitch"], &["road.heightInput"], &[1.0]).unwrap();
    assert!(close(d[0], 1.0, 1e-9) && close(d[1], 1.0, 1e-9) && d[2].abs() < 1e-9, "{d:?}");
    // The engine's periodic response is not affine in the mount stiffness: refused, not approximated.
    let r = f.ddv(&["engine.mountTravel"], &["engine.mountStiffness"], &[1.0]);
    assert_eq!(r, Err(fmi2Status::fmi2Error), "{r:?}");
}
