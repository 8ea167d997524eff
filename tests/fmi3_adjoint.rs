//! fmi3GetAdjointDerivative through the exported C API, against fmi3GetDirectionalDerivative (⟨v, J u⟩ =
//! ⟨Jᵀ v, u⟩ for random seeds) and against a central difference of the outputs, in initialization and step
//! mode; and its refusals of bad calls.

#[path = "common/fmi3_calls.rs"]
mod fmi3_calls;
#[path = "common/fmi3_instance.rs"]
mod fmi3_instance;
#[path = "common/seeds.rs"]
mod seeds;
use fmi3_calls::vr;
use seeds::Seeds;

use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Model};
use fmi_cs::fmi3::types::fmi3Status;
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::Generator;

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;

type Fmu = fmi3_instance::Instance;

impl Fmu {
    /// An instance in initialization mode at t = 0.
    fn new() -> Self {
        let f = Fmu::initializing(c"adj");
        // The road from road.heightInput, so that the outputs depend on it.
        let external = Generator::External as i64;
        assert_eq!(unsafe { fmi3SetInt64(f.0, &vr("road.generator"), 1, &external, 1) }, OK);
        f
    }
    fn directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, fmi3Status> {
        self.derivative(false, unknowns, knowns, seed, unknowns.len())
    }
    fn adjoint(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, fmi3Status> {
        self.derivative(true, unknowns, knowns, seed, knowns.len())
    }
}

/// The Real inputs, and in initialization mode also two parameters with initial exact on which much depends
/// affinely (the tyre's Rhyne stiffness is affine in the pressure; the static sag is affine in the body mass).
/// Not every exact parameter: the probes of a discrete one such as solver.internalStep leave its range.
fn knowns(init: bool) -> Vec<u32> {
    let inputs =
        RideModel::variables().iter().filter(|v| v.causality == Causality::Input && v.base_type() == BaseType::Real);
    let mut k: Vec<u32> = inputs.map(fmi3_value_reference).collect();
    if init {
        k.extend(["tire.pressure", "body.mass"].map(vr));
    }
    k
}

/// The Real outputs, and in initialization mode also the calculated parameters.
fn unknowns(init: bool) -> Vec<u32> {
    let vars = RideModel::variables().iter().filter(|v| v.base_type() == BaseType::Real);
    vars.filter(|v| v.causality == Causality::Output || (init && v.causality == Causality::CalculatedParameter))
        .map(fmi3_value_reference)
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// An instance in initialization mode (`steps` = 0) or in step mode after `steps` steps of 0.25 s.
fn at(steps: usize) -> Fmu {
    let f = Fmu::new();
    f.advance(steps);
    f
}

/// The unknowns for which the directional derivative answers along each of `seeds` and along each known's unit
/// vector (what the adjoint asks): it refuses an unknown that is not affine in the knowns here, and its
/// affinity test depends on the seed. A refusal is an fmi3Error, which ends its instance, so the next unknown
/// is asked of a fresh one.
fn accepted(steps: usize, unknowns: &[u32], knowns: &[u32], seeds: &[Vec<f64>]) -> Vec<u32> {
    let mut scratch = at(steps);
    let mut kept = Vec::new();
    for &i in unknowns {
        let along_seeds = seeds.iter().all(|u| scratch.directional(&[i], knowns, u).is_ok());
        if along_seeds && scratch.adjoint(&[i], knowns, &[1.0]).is_ok() {
            kept.push(i);
        } else {
            scratch = at(steps);
        }
    }
    kept
}

/// The probe step the directional derivative takes along `seed` from the knowns' values `x` (a thousandth of
/// each known's scale, over the seed).
fn probe_step(x: &[f64], seed: &[f64]) -> f64 {
    x.iter()
        .zip(seed)
        .filter(|(_, d)| **d != 0.0)
        .map(|(x, d)| 1e-3 * x.abs().max(1.0) / d.abs())
        .fold(f64::INFINITY, f64::min)
}

/// The rounding in a difference quotient (y(t) − y(0))/t of an unknown of magnitude |y|: values computed to a
/// few dozen ulps (64 here) of |y| each, over t.
fn slope_error(y: f64, t: f64) -> f64 {
    64.0 * f64::EPSILON * y.abs() / t
}

/// Checks the adjoint in the mode `at(steps)`: ⟨v, J u⟩ against ⟨Jᵀ v, u⟩ for five random seed pairs, and
/// Jᵀ v against a central difference of the outputs, each known set to x ± h on the instance.
fn check_adjoint(steps: usize, rng: &mut Seeds) {
    let init = steps == 0;
    let knowns = knowns(init);
    let seeds: Vec<Vec<f64>> = (0..5).map(|_| rng.vector(knowns.len())).collect();
    let candidates = unknowns(init);
    let unknowns = accepted(steps, &candidates, &knowns, &seeds);
    eprintln!("steps {steps}: {} of {} unknowns, {} knowns", unknowns.len(), candidates.len(), knowns.len());
    assert!(unknowns.len() * 3 >= candidates.len() * 2, "{} of {}", unknowns.len(), candidates.len());
    let f = at(steps);
    let (y, x) = (f.get(&unknowns), f.get(&knowns));
    let unit_steps: Vec<f64> = x.iter().map(|x| probe_step(&[*x], &[1.0])).collect();
    let mut worst: f64 = 0.0;
    for u in &seeds {
        let v = rng.vector(unknowns.len());
        let ju = f.directional(&unknowns, &knowns, u).unwrap_or_else(|e| panic!("{e:?}: {:?}", f.1.last()));
        let jtv = f.adjoint(&unknowns, &knowns, &v).unwrap_or_else(|e| panic!("{e:?}: {:?}", f.1.last()));
        let (a, b) = (dot(&v, &ju), dot(&jtv, u));
        // Each side's entries carry at most slope_error: J·u along the seed's step, Jᵀ·v along each unit step.
        let t = probe_step(&x, u);
        let tol: f64 = (y.iter().zip(&v))
            .map(|(y, v)| {
                let adjoint: f64 = unit_steps.iter().zip(u).map(|(tj, uj)| uj.abs() * slope_error(*y, *tj)).sum();
                v.abs() * (slope_error(*y, t) + adjoint)
            })
            .sum();
        assert!((a - b).abs() <= tol, "⟨v, J u⟩ = {a} vs ⟨Jᵀ v, u⟩ = {b}, tolerance {tol}");
        assert!(a.abs() > 1e3 * tol, "the Jacobian is not negligible here: ⟨v, J u⟩ = {a}, tolerance {tol}");
        worst = worst.max((a - b).abs() / tol);
    }
    // One adjoint against central differences of the outputs read from the instance (known j at x ± h, h the
    // unit probe step): exact for an affine dependence up to slope_error over h on each side.
    // In step mode this reads after a set without a step between, which the layer answers with the outputs at the
    // new inputs; FMI 3.0 does not allow an importer that sequence in step mode, so this is a test-only check.
    let v = rng.vector(unknowns.len());
    let jtv = f.adjoint(&unknowns, &knowns, &v).unwrap();
    for (j, &k) in knowns.iter().enumerate() {
        let h = unit_steps[j];
        f.set(k, x[j] + h);
        let up = f.get(&unknowns);
        f.set(k, x[j] - h);
        let down = f.get(&unknowns);
        f.set(k, x[j]);
        let fd: f64 = v.iter().zip(up.iter().zip(&down)).map(|(v, (p, m))| v * (p - m)).sum::<f64>() / (2.0 * h);
        let tol: f64 = v.iter().zip(&y).map(|(v, y)| v.abs() * 2.0 * slope_error(*y, h)).sum();
        assert!((fd - jtv[j]).abs() <= tol, "known {k}: Jᵀv = {} vs central difference {fd}, tolerance {tol}", jtv[j]);
        worst = worst.max((fd - jtv[j]).abs() / tol);
    }
    eprintln!("steps {steps}: worst error / tolerance {worst:.2e}");
}

#[test]
fn adjoint_in_initialization_mode_is_the_transposed_directional_derivative() {
    check_adjoint(0, &mut Seeds(0x9e37_79b9_7f4a_7c15));
}

#[test]
fn adjoint_in_step_mode_is_the_transposed_directional_derivative() {
    check_adjoint(3, &mut Seeds(0x2545_f491_4f6c_dd1d));
}

/// `call` on a fresh instance in step mode returns fmi3Error after logging one sentence containing `says`.
fn refused(says: &str, call: impl Fn(&Fmu) -> Result<Vec<f64>, fmi3Status>) {
    let f = at(1);
    let before = f.1.len();
    assert_eq!(call(&f), Err(ERROR), "{says}");
    let logged = &f.1[before..];
    assert_eq!(logged.len(), 1, "{logged:?}");
    assert!(logged[0].contains(says) && logged[0].trim_end().ends_with('.'), "{logged:?}");
    assert_eq!(logged[0].trim_end().matches(". ").count(), 0, "one sentence: {logged:?}");
}

#[test]
fn bad_adjoint_calls_are_errors_that_say_why() {
    let (heave, load) = (vr("body.heave"), vr("tire.front.load"));
    let (speed, height) = (vr("vehicle.speed"), vr("road.heightInput"));
    refused("NaN", |f| f.adjoint(&[heave, load], &[height], &[1.0, f64::NAN]));
    refused("inf", |f| f.adjoint(&[heave], &[height], &[f64::INFINITY]));
    // nSeed must be nUnknowns, nSensitivity nKnowns.
    refused("nSeed = 1", |f| f.derivative(true, &[heave, load], &[height], &[1.0], 1));
    refused("nSensitivity = 2", |f| f.derivative(true, &[heave], &[height], &[1.0], 2));
    // Knowns that are no continuous Real: an enumeration, a parameter in step mode, an output.
    refused("road.generator", |f| f.adjoint(&[heave], &[vr("road.generator")], &[1.0]));
    refused("body.mass", |f| f.adjoint(&[heave], &[speed, vr("body.mass")], &[1.0]));
    refused("body.pitch", |f| f.adjoint(&[heave], &[vr("body.pitch")], &[1.0]));
    // An unknown that is no output.
    refused("body.mass", |f| f.adjoint(&[vr("body.mass")], &[height], &[1.0]));
}
