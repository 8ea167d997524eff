//! What the instances of one process share (the spectral road's segments, the discretisations) changes no output:
//! every Real output after every step of runs with the stores off (each instance computes everything itself, as
//! before the stores) equals, bit for bit, a first and a repeated instance with them on, instances on different
//! roads interleaved step by step in threads, and an instance restored from a serialized FMU state in a fresh
//! store. One test: the stores are the process's.
use std::ffi::c_void;
use std::ptr::null_mut;

#[path = "../benches/support/capi.rs"]
mod capi;
use capi::{real_output_vrs, vr, Fmu, OK};

use vehicle_ride::exports::{
    fmi2DeSerializeFMUstate, fmi2FreeFMUstate, fmi2GetFMUstate, fmi2SerializeFMUstate, fmi2SerializedFMUstateSize,
    fmi2SetFMUstate,
};
use vehicle_ride::ride::road::{clear_shared_segments, set_shared_segment_limit, shared_segments, DEFAULT_LIMIT_MIB};
use vehicle_ride::ride::{
    clear_shared_discretizations, set_shared_discretization_limit, shared_discretizations, SHARED_DISCRETE_LIMIT,
};

const H: f64 = 0.01;
const STEPS: usize = 600;

/// A run: road and speed, and a stiffness change at mid-run (a new discretisation, then the old one again).
#[derive(Clone, Copy, Debug)]
struct Case {
    seed: i32,
    class: i32,
    min_frequency: f64,
    speed: f64,
}

const CASES: [Case; 4] = [
    Case { seed: 1, class: 3, min_frequency: 0.011, speed: 16.0 },
    Case { seed: 2, class: 3, min_frequency: 0.011, speed: 16.0 },
    // Half-segments of 18 m: the run crosses some 30 of them.
    Case { seed: 1, class: 5, min_frequency: 0.5, speed: 30.0 },
    Case { seed: 3, class: 2, min_frequency: 0.5, speed: 9.0 },
];

struct Run {
    fmu: Fmu,
    outputs: Vec<u32>,
    bits: Vec<u64>,
    step: usize,
}

impl Run {
    fn new(case: Case) -> Run {
        let fmu = Fmu::initializing(None);
        unsafe {
            assert_eq!(vehicle_ride::exports::fmi2SetInteger(fmu.0, &vr("road.seed"), 1, &case.seed), OK);
            assert_eq!(vehicle_ride::exports::fmi2SetInteger(fmu.0, &vr("road.class"), 1, &case.class), OK);
        }
        fmu.set_real(vr("road.minFrequency"), case.min_frequency);
        fmu.set_real(vr("vehicle.speed"), case.speed);
        fmu.exit_init();
        Run { fmu, outputs: real_output_vrs(), bits: Vec::new(), step: 0 }
    }

    /// One communication step and every Real output after it.
    fn step(&mut self) {
        let k = vr("suspension.front.stiffness");
        if self.step == STEPS / 3 {
            self.fmu.set_real(k, 1.1 * self.fmu.get_real(k));
        } else if self.step == 2 * STEPS / 3 {
            self.fmu.set_real(k, self.fmu.get_real(k) / 1.1);
        }
        self.fmu.step(self.step as f64 * H, H);
        self.step += 1;
        let mut y = vec![0.0; self.outputs.len()];
        self.fmu.get_reals(&self.outputs, &mut y);
        self.bits.extend(y.iter().map(|v| v.to_bits()));
    }

    fn finish(mut self) -> Vec<u64> {
        while self.step < STEPS {
            self.step();
        }
        self.bits
    }
}

fn run(case: Case) -> Vec<u64> {
    Run::new(case).finish()
}

fn assert_same(what: &str, case: Case, got: &[u64], want: &[u64]) {
    assert_eq!(got.len(), want.len(), "{what}, {case:?}: length");
    let n = real_output_vrs().len();
    if let Some(i) = (0..got.len()).find(|&i| got[i] != want[i]) {
        panic!(
            "{what}, {case:?}: step {}, output {} is {} instead of {}",
            i / n,
            i % n,
            f64::from_bits(got[i]),
            f64::from_bits(want[i])
        );
    }
}

/// Serializes the instance's state at mid-run and restores it into a new instance, which runs on.
fn restored_run(case: Case, clear_between: bool) -> Vec<u64> {
    let mut r = Run::new(case);
    while r.step < STEPS / 2 {
        r.step();
    }
    let mut state: *mut c_void = null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(r.fmu.0, &mut state), OK);
        assert_eq!(fmi2SerializedFMUstateSize(r.fmu.0, state, &mut size), OK);
    }
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(fmi2SerializeFMUstate(r.fmu.0, state, bytes.as_mut_ptr().cast(), size), OK);
        assert_eq!(fmi2FreeFMUstate(r.fmu.0, &mut state), OK);
    }
    if clear_between {
        clear_shared_segments();
        clear_shared_discretizations();
    }
    let mut other = Run::new(CASES[0]);
    let mut restored: *mut c_void = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(other.fmu.0, bytes.as_ptr().cast(), size, &mut restored), OK);
        assert_eq!(fmi2SetFMUstate(other.fmu.0, restored), OK);
        assert_eq!(fmi2FreeFMUstate(other.fmu.0, &mut restored), OK);
    }
    (other.bits, other.step) = (std::mem::take(&mut r.bits), r.step);
    other.finish()
}

#[test]
fn outputs_with_the_shared_stores_are_those_without() {
    set_shared_segment_limit(0);
    set_shared_discretization_limit(0);
    let alone: Vec<Vec<u64>> = CASES.iter().map(|&c| run(c)).collect();
    assert_eq!(shared_segments().entries + shared_discretizations().entries, 0);
    for k in 1..CASES.len() {
        assert_ne!(alone[0], alone[k], "cases 0 and {k} ran identically");
    }

    set_shared_segment_limit(DEFAULT_LIMIT_MIB << 20);
    set_shared_discretization_limit(SHARED_DISCRETE_LIMIT);
    clear_shared_segments();
    clear_shared_discretizations();
    let misses = || (shared_segments().misses, shared_discretizations().misses);
    let mut after_first = (0, 0);
    for what in ["first instance", "repeated instance"] {
        for (c, want) in CASES.iter().zip(&alone) {
            assert_same(what, *c, &run(*c), want);
        }
        let (segments, discretizations) = (shared_segments(), shared_discretizations());
        println!("after the {what}s: segments {segments:?}, discretisations {discretizations:?}");
        if what == "first instance" {
            after_first = misses();
        }
    }
    assert_eq!(misses(), after_first, "the repeated instances found everything the first ones made");
    assert!(shared_segments().hits > 0 && shared_discretizations().hits > 0);

    // Three threads, each with an instance of every case, stepped in turn.
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..3)
            .map(|t| {
                scope.spawn(move || {
                    let mut runs: Vec<(Case, Run)> = CASES.iter().map(|&c| (c, Run::new(c))).collect();
                    runs.rotate_left(t);
                    for _ in 0..STEPS {
                        for (_, r) in &mut runs {
                            r.step();
                        }
                    }
                    runs.into_iter().map(|(c, r)| (c, r.bits)).collect::<Vec<_>>()
                })
            })
            .collect();
        for w in workers {
            for (c, bits) in w.join().expect("a worker failed") {
                let k = CASES.iter().position(|x| x.seed == c.seed && x.class == c.class).unwrap();
                assert_same("interleaved in threads", c, &bits, &alone[k]);
            }
        }
    });
    assert_eq!(misses(), after_first, "instances in threads on roads and parameters run before found everything");

    for (c, want) in CASES.iter().zip(&alone) {
        assert_same("restored, stores warm", *c, &restored_run(*c, false), want);
        assert_same("restored, stores emptied", *c, &restored_run(*c, true), want);
    }
}
