//! The FMI 3.0 face against the FMI 2.0 face of the same library, in one process: an instance of each over the
//! same simulated time with the model's defaults in 10 ms communication steps, every Real output read after every
//! step, stepped in turn 50 communication steps at a time with the order swapped every round (so a drift of the
//! machine's speed falls on both alike). Prints each face's time per internal step, the 3.0/2.0 ratio and whether
//! both read the same bits. Asserts nothing about time. Run: `cargo bench --bench faces [-- SECONDS]`.

use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};
use std::time::Instant;

use fmi_cs::fmi2::types::{fmi2Status, fmi2Type};
use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Model};
use fmi_cs::fmi3::types::fmi3Status;
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;

const H: f64 = 0.01;
const CHUNK: usize = 50;

fn main() {
    let seconds: f64 = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(600.0);
    let guid = CString::new(RideModel::guid()).unwrap();
    let outputs: Vec<_> = RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .collect();
    let vr2: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let vr3: Vec<u32> = outputs.iter().map(|v| fmi3_value_reference(v)).collect();
    let (c2, c3): (*mut c_void, *mut c_void) = unsafe {
        let c2 = fmi2Instantiate(c"a".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0);
        let c3 = fmi3InstantiateCoSimulation(
            c"b".as_ptr(),
            guid.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert_eq!(fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi3EnterInitializationMode(c3, false, 0.0, 0.0, false, 0.0), fmi3Status::fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c3), fmi3Status::fmi3OK);
        (c2, c3)
    };
    let steps = (seconds / H).round() as usize;
    let (mut x2, mut x3) = (vec![0.0; vr2.len()], vec![0.0; vr3.len()]);
    let (mut t2, mut t3, mut s2, mut s3) = (0.0, 0.0, 0.0, 0.0);
    let (mut f2, mut f3) = (0u64, 0u64);
    let mut done = 0;
    let mut round = 0;
    while done < steps {
        let n = CHUNK.min(steps - done);
        for face in [round % 2, 1 - round % 2] {
            let start = Instant::now();
            for _ in 0..n {
                unsafe {
                    if face == 0 {
                        assert_eq!(fmi2DoStep(c2, t2, H, 1), fmi2Status::fmi2OK);
                        fmi2GetReal(c2, vr2.as_ptr(), vr2.len(), x2.as_mut_ptr());
                        t2 += H;
                    } else {
                        let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
                        assert_eq!(fmi3DoStep(c3, t3, H, true, &mut a, &mut b, &mut e, &mut last), fmi3Status::fmi3OK);
                        fmi3GetFloat64(c3, vr3.as_ptr(), vr3.len(), x3.as_mut_ptr(), x3.len());
                        t3 += H;
                    }
                }
                let (x, f) = if face == 0 { (&x2, &mut f2) } else { (&x3, &mut f3) };
                *f = x.iter().fold(*f, |f, v| f.rotate_left(5) ^ v.to_bits());
            }
            let dt = start.elapsed().as_secs_f64();
            if face == 0 {
                s2 += dt
            } else {
                s3 += dt
            }
        }
        done += n;
        round += 1;
    }
    // The model's default internal step (the grid it steps on; benches/fmu.rs counts the same way).
    let internal = 0.001;
    let per = |s: f64| s / (steps as f64 * H / internal) * 1e9;
    println!("{seconds} s simulated, {} communication steps of {H} s, internal step {internal} s", steps);
    println!("FMI 2.0 face: {:.1} ns per internal step", per(s2));
    println!("FMI 3.0 face: {:.1} ns per internal step", per(s3));
    println!("3.0 / 2.0: {:.3}", s3 / s2);
    println!("same bits read: {}", f2 == f3);
    unsafe {
        fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
}
