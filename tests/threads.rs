//! Instances are independent across threads: 8 instances of the real model (`RideModel`), with 8 different road
//! seeds (and speeds), stepped in 8 threads at once give bit-identical outputs to the same 8 runs one after
//! another on one thread. Exercises the claims of `src/fmi2/mod.rs` ("no globals, `Instance<M>` is `Send`"):
//! the instances are created on the main thread and moved into the workers.
//!
//! Uses the safe `vehicle_ride::fmi2::Instance` API (the C exports are thin wrappers around it).

mod common;
use common::vr;

use std::sync::{Arc, Barrier};
use std::thread;

use vehicle_ride::fmi2::instance::InstantiateArgs;
use vehicle_ride::fmi2::types::fmi2Type;
use vehicle_ride::fmi2::{BaseType, Causality, Instance, Model, State, Status};
use vehicle_ride::fmu::RideModel;

const THREADS: usize = 8;
const STEPS: usize = 3000;
const H: f64 = 0.001;

fn real_outputs() -> Vec<u32> {
    RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .map(|v| v.value_reference)
        .collect()
}

fn new_instance(k: usize) -> Box<Instance<RideModel>> {
    let name = format!("thread{k}");
    let mut i = Instance::<RideModel>::instantiate(InstantiateArgs {
        instance_name: Ok(name.as_str()),
        fmu_type: fmi2Type::fmi2CoSimulation,
        guid: Ok(RideModel::guid()),
        resource_location: None,
        callbacks: None,
        visible: false,
        logging_on: false,
    })
    .expect("instantiate");
    let seed = k as i32 + 1;
    assert_eq!(i.set_integer(Ok(&[vr("road.seed")]), Ok(&[seed])), Status::Ok);
    assert_eq!(i.set_real(Ok(&[vr("vehicle.speed")]), Ok(&[10.0 + 2.5 * k as f64])), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

/// Steps one instance and records every Real output after every step, as bit patterns.
fn run(i: &mut Instance<RideModel>, outputs: &[u32], start: Option<&Barrier>) -> Vec<u64> {
    if let Some(b) = start {
        b.wait(); // all threads step at the same time
    }
    let speed = vr("vehicle.speed");
    let mut bits = Vec::with_capacity(STEPS * outputs.len());
    let mut y = vec![0.0; outputs.len()];
    let mut t = 0.0;
    for n in 0..STEPS {
        if n == STEPS / 2 {
            // an input change mid-run (rebuilds the discretisation)
            assert_eq!(i.set_real(Ok(&[speed]), Ok(&[20.0])), Status::Ok);
        }
        let s = i.do_step(t, H, true);
        assert!(matches!(s, Status::Ok | Status::Warning), "step {n}: {s:?}");
        t += H;
        assert_eq!(i.get_real(Ok(outputs), Ok(&mut y)), Status::Ok);
        bits.extend(y.iter().map(|x| x.to_bits()));
    }
    assert_eq!(i.state(), State::StepComplete);
    bits
}

#[test]
fn eight_threads_match_sequential_runs_bit_for_bit() {
    let outputs = real_outputs();
    assert!(outputs.len() >= 20, "{} Real outputs", outputs.len());

    let sequential: Vec<Vec<u64>> = (0..THREADS)
        .map(|k| {
            let mut i = new_instance(k);
            run(&mut i, &outputs, None)
        })
        .collect();

    let barrier = Arc::new(Barrier::new(THREADS));
    let handles: Vec<_> = (0..THREADS)
        .map(|k| {
            let mut i = new_instance(k); // made here, moved into the worker: Instance<M> is Send
            let outputs = outputs.clone();
            let barrier = Arc::clone(&barrier);
            thread::spawn(move || run(&mut i, &outputs, Some(&barrier)))
        })
        .collect();
    let parallel: Vec<Vec<u64>> = handles.into_iter().map(|h| h.join().expect("worker panicked")).collect();

    for k in 0..THREADS {
        assert_eq!(parallel[k].len(), STEPS * outputs.len());
        if let Some(n) = (0..parallel[k].len()).find(|&n| parallel[k][n] != sequential[k][n]) {
            panic!(
                "instance {k}: step {}, output vr {} differs: parallel {} vs sequential {}",
                n / outputs.len(),
                outputs[n % outputs.len()],
                f64::from_bits(parallel[k][n]),
                f64::from_bits(sequential[k][n])
            );
        }
        assert!(parallel[k].iter().all(|&b| f64::from_bits(b).is_finite()), "instance {k}: non-finite output");
    }
    // different seeds really give different runs (the comparison above is not vacuous)
    for k in 1..THREADS {
        assert_ne!(sequential[0], sequential[k], "instances 0 and {k} ran identically");
    }
    println!(
        "threads: {THREADS} instances x {STEPS} steps x {} outputs, parallel == sequential bit for bit",
        outputs.len()
    );
}
