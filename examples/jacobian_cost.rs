//! Cost of a whole-Jacobian request through fmi2GetDirectionalDerivative: every Real output (and in initialization
//! mode every calculated parameter) along a seed over both inputs, on the External road, in initialization mode and
//! in step mode after 3 steps of 0.25 s. Two starts: the engine shaking on the level road, where every output's
//! values alone show it affine, and at rest on a road 5 cm up, where the pitch and the accelerations cancel to about
//! 0 and the affinity test also reads the model's term sizes. Prints the mean time per call. Asserts nothing.
//!
//!   cargo run --profile test-opt --example jacobian_cost [-- CALLS]   (CALLS per case, default 200)

use std::ptr::null;
use std::time::Instant;

use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::{fmi2Status, fmi2Type};
use vehicle_ride::fmi2::{BaseType, Causality, Model};
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::Generator;

const OK: fmi2Status = fmi2Status::fmi2OK;

fn vr(name: &str) -> u32 {
    RideModel::variable_named(name).expect("a variable of the table").value_reference
}

fn main() {
    let calls: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(200);
    let guid = std::ffi::CString::new(RideModel::guid()).unwrap();
    let reals = |keep: &dyn Fn(Causality) -> bool| -> Vec<u32> {
        let vars = RideModel::variables().iter().filter(|v| v.base_type() == BaseType::Real && keep(v.causality));
        vars.map(|v| v.value_reference).collect()
    };
    let knowns = reals(&|c| c == Causality::Input);
    let seed = [0.37, -0.81];
    for (start, height, unbalance) in [("engine on, level road", 0.0, None), ("at rest, road 5 cm up", 0.05, Some(0.0))]
    {
        for steps in [0, 3] {
            let init = steps == 0;
            let unknowns = reals(&|c| c == Causality::Output || (init && c == Causality::CalculatedParameter));
            let mut out = vec![0.0; unknowns.len()];
            let c = unsafe {
                let c = fmi2Instantiate(c"j".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0);
                assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(fmi2SetInteger(c, &vr("road.generator"), 1, &(Generator::External as i32)), OK);
                assert_eq!(fmi2SetReal(c, &vr("road.heightInput"), 1, &height), OK);
                if let Some(u) = unbalance {
                    assert_eq!(fmi2SetReal(c, &vr("engine.unbalance"), 1, &u), OK);
                }
                if !init {
                    assert_eq!(fmi2ExitInitializationMode(c), OK);
                }
                for k in 0..steps {
                    let s = fmi2DoStep(c, 0.25 * k as f64, 0.25, 1);
                    assert!(s == OK || s == fmi2Status::fmi2Warning, "{s:?}");
                }
                c
            };
            let t0 = Instant::now();
            for _ in 0..calls {
                let (u, k) = (&unknowns, &knowns);
                let s = unsafe {
                    fmi2GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                assert_eq!(s, OK, "{start}, steps {steps}");
            }
            let per_call = t0.elapsed().as_secs_f64() / calls as f64;
            let mode = if init { "initialization" } else { "step" };
            println!("{start:24} {mode:15} {} unknowns: {:8.3} ms per call", unknowns.len(), per_call * 1e3);
            unsafe { fmi2FreeInstance(c) };
        }
    }
}
