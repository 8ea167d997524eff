//! The whole Jacobian of the outputs with respect to the inputs, as a linearising importer asks for it (every output,
//! every input, in initialization and in step mode), through both faces (fmi2GetDirectionalDerivative and
//! fmi3GetDirectionalDerivative): answered for every seed, also where outputs are rounding noise about 0 (a car at
//! rest on a raised road), equal to central differences of the outputs where the model is linear, and still refused
//! for a dependence that is not affine.

#[path = "common/fmi2_instance.rs"]
mod fmi2_instance;
#[path = "common/fmi3_calls.rs"]
mod fmi3_calls;
#[path = "common/fmi3_instance.rs"]
mod fmi3_instance;
#[path = "common/seeds.rs"]
mod seeds;
use seeds::Seeds;

use fmi_cs::fmi2::{BaseType, Causality, Kind, Model, Variable};
use fmi_cs::fmi3::types::fmi3Status;
use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::fmi2Status;
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::Generator;

/// How the instance starts: the nonlinear defaults (unilateral contact and stops) or the linear model, on the
/// External road at `height` with the engine on or off.
#[derive(Clone, Copy, Debug)]
struct Setup {
    linear: bool,
    height: f64,
    engine: bool,
    /// 0: initialization mode; else step mode after this many steps of 0.25 s.
    steps: usize,
}

/// The setups: each model in both modes, at rest on a raised road (every acceleration and the pitch cancel to about
/// 0, the terms they add up do not) and with the engine shaking on the level road.
fn setups() -> Vec<Setup> {
    let mut all = Vec::new();
    for linear in [false, true] {
        for steps in [0, 3] {
            all.push(Setup { linear, height: 0.05, engine: false, steps });
            all.push(Setup { linear, height: 0.0, engine: true, steps });
        }
    }
    all
}

/// An FMI face of the FMU: instances set up by name, values got and set, `J · seed` by value references of its own.
trait Face: Sized {
    fn vr(v: &Variable<RideModel>) -> u32;
    /// An instance in initialization mode at t = 0.
    fn initializing() -> Self;
    fn set_enumeration(&self, vr: u32, x: i64);
    fn set_false(&self, vr: u32);
    /// Stays in initialization mode for `steps` = 0; else leaves it and takes `steps` steps of 0.25 s.
    fn advance(&self, steps: usize);
    fn get(&self, vrs: &[u32]) -> Vec<f64>;
    fn set(&self, vr: u32, x: f64);
    /// `J · seed`, or the failed call's status with the sentence it logged (where the face captures it).
    fn directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, String>;

    /// An instance started as `s` says.
    fn new(s: Setup) -> Self {
        let f = Self::initializing();
        let vr = |n| Self::vr(named(n));
        f.set_enumeration(vr("road.generator"), Generator::External as i64);
        for n in ["tire.unilateralContact", "suspension.stops"].iter().filter(|_| s.linear) {
            f.set_false(vr(n));
        }
        f.set(vr("road.heightInput"), s.height);
        if !s.engine {
            f.set(vr("engine.unbalance"), 0.0);
        }
        f.advance(s.steps);
        f
    }
}

fn named(name: &str) -> &'static Variable<RideModel> {
    RideModel::variable_named(name).unwrap_or_else(|| panic!("no variable {name}"))
}

struct Fmi2(fmi2_instance::Instance);

impl Face for Fmi2 {
    fn vr(v: &Variable<RideModel>) -> u32 {
        v.value_reference
    }
    fn initializing() -> Self {
        Fmi2(fmi2_instance::Instance::initializing(c"j"))
    }
    fn set_enumeration(&self, vr: u32, x: i64) {
        assert_eq!(unsafe { fmi2SetInteger(self.0 .0, &vr, 1, &(x as i32)) }, fmi2Status::fmi2OK);
    }
    fn set_false(&self, vr: u32) {
        assert_eq!(unsafe { fmi2SetBoolean(self.0 .0, &vr, 1, &0) }, fmi2Status::fmi2OK);
    }
    fn advance(&self, steps: usize) {
        if steps > 0 {
            assert_eq!(unsafe { fmi2ExitInitializationMode(self.0 .0) }, fmi2Status::fmi2OK);
        }
        for k in 0..steps {
            let status = unsafe { fmi2DoStep(self.0 .0, 0.25 * k as f64, 0.25, 1) };
            assert!(status == fmi2Status::fmi2OK || status == fmi2Status::fmi2Warning, "{status:?}");
        }
    }
    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut y = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.0 .0, vrs.as_ptr(), vrs.len(), y.as_mut_ptr()) }, fmi2Status::fmi2OK);
        y
    }
    fn set(&self, vr: u32, x: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.0 .0, &vr, 1, &x) }, fmi2Status::fmi2OK, "set {vr} = {x}");
    }
    fn directional(&self, u: &[u32], k: &[u32], seed: &[f64]) -> Result<Vec<f64>, String> {
        self.0.directional(u, k, seed).map_err(|s| format!("{s:?}"))
    }
}

/// An FMI 3.0 instance and the messages it logged.
struct Fmi3(fmi3_instance::Instance);

impl Face for Fmi3 {
    fn vr(v: &Variable<RideModel>) -> u32 {
        fmi3_calls::vr(v.name)
    }
    fn initializing() -> Self {
        Fmi3(fmi3_instance::Instance::initializing(c"j"))
    }
    fn set_enumeration(&self, vr: u32, x: i64) {
        assert_eq!(unsafe { fmi3SetInt64(self.0 .0, &vr, 1, &x, 1) }, fmi3Status::fmi3OK);
    }
    fn set_false(&self, vr: u32) {
        assert_eq!(unsafe { fmi3SetBoolean(self.0 .0, &vr, 1, &0, 1) }, fmi3Status::fmi3OK);
    }
    fn advance(&self, steps: usize) {
        self.0.advance(steps);
    }
    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        self.0.get(vrs)
    }
    fn set(&self, vr: u32, x: f64) {
        self.0.set(vr, x);
    }
    fn directional(&self, u: &[u32], k: &[u32], seed: &[f64]) -> Result<Vec<f64>, String> {
        let last = || self.0 .1.last().map_or("", String::as_str).to_owned();
        self.0.derivative(false, u, k, seed, u.len()).map_err(|s| format!("{s:?}: {}", last()))
    }
}

fn real(v: &Variable<RideModel>) -> bool {
    v.base_type() == BaseType::Real
}

/// The Real inputs (what a linearisation perturbs).
fn inputs() -> Vec<&'static Variable<RideModel>> {
    RideModel::variables().iter().filter(|v| real(v) && v.causality == Causality::Input).collect()
}

/// The Jacobian's unknowns: the Real outputs, and in initialization mode also the calculated parameters.
fn unknowns(init: bool) -> Vec<&'static Variable<RideModel>> {
    let unknown = |v: &Variable<RideModel>| {
        v.causality == Causality::Output || (init && v.causality == Causality::CalculatedParameter)
    };
    RideModel::variables().iter().filter(|v| real(v) && unknown(v)).collect()
}

fn vrs<F: Face>(vars: &[&Variable<RideModel>]) -> Vec<u32> {
    vars.iter().map(|v| F::vr(v)).collect()
}

/// Every output with respect to every input along `n` random seeds in each setup, on a fresh instance each (a
/// refusal is an error, which ends its instance): the refusals, with the setup and the sentence.
fn refusals<F: Face>(n: usize, rng: &mut Seeds) -> Vec<String> {
    let knowns = vrs::<F>(&inputs());
    let mut refused = Vec::new();
    for setup in setups() {
        let unknowns = vrs::<F>(&unknowns(setup.steps == 0));
        for _ in 0..n {
            let seed = rng.vector(knowns.len());
            if let Err(e) = F::new(setup).directional(&unknowns, &knowns, &seed) {
                refused.push(format!("{setup:?}, seed {seed:?}: {e}"));
            }
        }
    }
    refused
}

#[test]
fn the_whole_jacobian_is_answered_for_every_seed_through_fmi2() {
    let refused = refusals::<Fmi2>(25, &mut Seeds(0x9e37_79b9_7f4a_7c15));
    assert!(refused.is_empty(), "{} refusals: {refused:#?}", refused.len());
}

#[test]
fn the_whole_jacobian_is_answered_for_every_seed_through_fmi3() {
    let refused = refusals::<Fmi3>(25, &mut Seeds(0x2545_f491_4f6c_dd1d));
    assert!(refused.is_empty(), "{} refusals: {refused:#?}", refused.len());
}

/// The unit of a Real variable ("" without one), an angle counted as a length (the pitch moves the body's ends by
/// its angle times lever arms of about a metre).
fn unit(v: &Variable<RideModel>) -> String {
    match v.kind {
        Kind::Real { unit, .. } => unit.unwrap_or("").replace("rad", "m"),
        _ => unreachable!("a Real"),
    }
}

/// In the linear model, `J · seed` against central differences of the outputs read from the instance (each input at
/// x ± h along the seed, h = 1 mm of road and 1 mm/s of speed over the seed's largest entry), in each linear setup
/// along 10 seeds. Both are exact for an affine map up to the rounding of the terms an output adds up, over h: each
/// entry within 1e-9 of the largest derivative of its unit in these setups (at rest every acceleration is about 0,
/// and so are its derivatives; the terms are as large as with the car moving).
/// In step mode this reads after a set without a step between, which the layer answers with the outputs at the new
/// inputs (a test-only sequence: FMI 3.0 does not allow it to an importer in step mode).
fn matches_central_differences<F: Face>(rng: &mut Seeds) {
    let knowns = vrs::<F>(&inputs());
    // (setup, output, J·seed, central difference)
    let mut pairs = Vec::new();
    for setup in setups().into_iter().filter(|s| s.linear) {
        let outputs = unknowns(setup.steps == 0);
        let unknowns = vrs::<F>(&outputs);
        let f = F::new(setup);
        let x = f.get(&knowns);
        for _ in 0..10 {
            let seed = rng.vector(knowns.len());
            let jv = f.directional(&unknowns, &knowns, &seed).unwrap_or_else(|e| panic!("{setup:?}: {e}"));
            let h = 1e-3 / seed.iter().fold(0.0, |m: f64, d| m.max(d.abs()));
            let at = |sign: f64| {
                knowns.iter().zip(&x).zip(&seed).for_each(|((&k, x), d)| f.set(k, x + sign * h * d));
                f.get(&unknowns)
            };
            let (up, down) = (at(1.0), at(-1.0));
            knowns.iter().zip(&x).for_each(|(&k, &x)| f.set(k, x));
            let fd = up.iter().zip(&down).map(|(p, m)| (p - m) / (2.0 * h));
            pairs.extend(outputs.iter().zip(jv).zip(fd).map(|((v, j), d)| (setup, *v, j, d)));
        }
    }
    let largest = |u: &str| {
        let same = pairs.iter().filter(|(_, v, _, _)| unit(v) == u);
        same.fold(0.0, |m: f64, (_, _, j, d)| m.max(j.abs()).max(d.abs()))
    };
    assert!(largest("m/s2") > 1e3, "the axles' accelerations feel the road: {}", largest("m/s2"));
    for (setup, v, j, d) in &pairs {
        let tol = 1e-9 * largest(&unit(v));
        assert!((j - d).abs() <= tol, "{setup:?} {}: J·seed {j} vs central difference {d} (±{tol})", v.name);
    }
}

#[test]
fn the_jacobian_is_the_central_difference_in_the_linear_model_through_fmi2() {
    matches_central_differences::<Fmi2>(&mut Seeds(0x0123_4567_89ab_cdef));
}

#[test]
fn the_jacobian_is_the_central_difference_in_the_linear_model_through_fmi3() {
    matches_central_differences::<Fmi3>(&mut Seeds(0xfedc_ba98_7654_3210));
}

/// At the start with the engine shaking, the engine's periodic response and the body's heave (a few µm: as small as
/// the rounding noise the floor admits elsewhere is not) curve with the mount stiffness and the body mass: refused,
/// with the one sentence, through both faces.
#[test]
fn a_dependence_that_is_not_affine_is_still_refused() {
    let setup = Setup { linear: false, height: 0.0, engine: true, steps: 0 };
    for (output, parameter) in [("engine.mountTravel", "engine.mountStiffness"), ("body.heave", "body.mass")] {
        let f = Fmi3::new(setup);
        let y = f.get(&[Fmi3::vr(named(output))])[0];
        assert!(y.abs() < 1e-4, "{output} = {y} is small");
        let r = f.directional(&[Fmi3::vr(named(output))], &[Fmi3::vr(named(parameter))], &[1.0]);
        let says = format!("{output} does not depend affinely on the knowns here");
        assert!(r.as_ref().is_err_and(|e| e.starts_with("fmi3Error") && e.contains(&says)), "{output}: {r:?}");
        let f = Fmi2::new(setup);
        let r = f.directional(&[Fmi2::vr(named(output))], &[Fmi2::vr(named(parameter))], &[1.0]);
        assert_eq!(r, Err("fmi2Error".to_owned()), "{output}");
    }
}

/// In step mode at rest, the road dropped 0.5 mm less than the front tyres' static compression: the tyres touch
/// it with 0.5 mm to spare, and the probes 1 and 2 mm further down lift them off. Through the unilateral contact
/// the front tyre load is not affine there: refused, through both faces. The linear tyre pulls as it pushes: the
/// load's derivative is the tyres' stiffness 2 k_t.
#[test]
fn the_tyre_load_across_the_contact_is_refused_and_the_linear_tyre_answered() {
    let p = vehicle_ride::ride::VehicleParams::default();
    let kt = 2.0 * p.tire.stiffness();
    let static_load = p.static_axle_loads()[0];
    let drop = -(static_load / kt - 0.5e-3);
    let (load, height) = (named("tire.front.load"), named("road.heightInput"));
    for linear in [false, true] {
        let setup = Setup { linear, height: 0.0, engine: false, steps: 3 };
        let (f3, f2) = (Fmi3::new(setup), Fmi2::new(setup));
        f3.set(Fmi3::vr(height), drop);
        f2.set(Fmi2::vr(height), drop);
        let touching = f3.get(&[Fmi3::vr(load)])[0];
        let want = kt * 0.5e-3 - static_load;
        assert!((touching - want).abs() < 1e-6 * static_load, "{touching} vs {want}: on the road, 0.5 mm to spare");
        let r3 = f3.directional(&[Fmi3::vr(load)], &[Fmi3::vr(height)], &[-1.0]);
        let r2 = f2.directional(&[Fmi2::vr(load)], &[Fmi2::vr(height)], &[-1.0]);
        if linear {
            for r in [r3, r2] {
                let d = r.expect("the linear tyre is affine")[0];
                assert!((d + kt).abs() <= 1e-9 * kt, "{d} vs -2 k_t = {}", -kt);
            }
        } else {
            let says = "tire.front.load does not depend affinely on the knowns here";
            assert!(r3.as_ref().is_err_and(|e| e.starts_with("fmi3Error") && e.contains(says)), "{r3:?}");
            assert_eq!(r2, Err("fmi2Error".to_owned()));
        }
    }
}

/// The value of the Real variable `name` of `m`.
fn value(m: &RideModel, name: &str) -> f64 {
    match named(name).kind {
        Kind::Real { get, .. } => get(m),
        _ => unreachable!("a Real"),
    }
}

/// At rest on a road 5 cm up, the pitch and the front axle's acceleration cancel to about 0, but the view reads the
/// size of their terms: the pitch is solved together with the heave, which is the road's 5 cm; the axle's
/// acceleration adds the tyres' 2 k_t h / m_axle from the road height to the opposite pull of their compression.
#[test]
fn the_term_sizes_are_those_of_the_terms_not_of_their_sum() {
    let mut m = RideModel::default();
    let Kind::Enumeration { set: Some(generator), .. } = named("road.generator").kind else { unreachable!() };
    generator(&mut m, Generator::External as i32).unwrap();
    for (name, x) in [("road.heightInput", 0.05), ("engine.unbalance", 0.0)] {
        let Kind::Real { set: Some(set), .. } = named(name).kind else { unreachable!("{name} is settable") };
        set(&mut m, x).unwrap();
    }
    let view = m.term_size_view().expect("the model sizes its terms");
    let p = vehicle_ride::ride::VehicleParams::default();
    let tyres = 2.0 * p.tire.stiffness() * 0.05 / p.front_axle_mass;
    let (pitch, accel) = ("body.pitch", "axle.front.acceleration");
    assert!(value(&m, pitch).abs() < 1e-15 && value(&m, accel).abs() < 1e-9, "at rest");
    assert!(value(&view, pitch) >= 0.05 && value(&view, pitch) < 0.1, "{}", value(&view, pitch));
    assert!(value(&view, accel) >= tyres && value(&view, accel) < 10.0 * tyres, "{} vs {tyres}", value(&view, accel));
    for v in unknowns(false) {
        assert!(value(&view, v.name) >= value(&m, v.name).abs(), "{}: a size is at least the value", v.name);
    }
}
