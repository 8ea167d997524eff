//! The FMI 3.0 face steps VehicleRide bit for bit as the FMI 2.0 face: the default experiment through both
//! exported C APIs in one process, every output compared as bits after every step, at 1 ms and at odd steps.

use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};

use fmi_cs::fmi2::types::{fmi2Status, fmi2StatusKind, fmi2Type};
use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Kind, Model};
use fmi_cs::fmi3::types::fmi3Status;
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;

struct Outputs {
    real: Vec<u32>,
    integer: Vec<u32>,
    boolean: Vec<u32>,
}

fn outputs() -> Outputs {
    let of = |base: BaseType| -> Vec<u32> {
        RideModel::variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.base_type() == base)
            .map(|v| v.value_reference)
            .collect()
    };
    Outputs { real: of(BaseType::Real), integer: of(BaseType::Integer), boolean: of(BaseType::Boolean) }
}

/// Both faces from t = 0 to the default stop time in steps of `h` (the last one shortened to land on the stop).
fn compare(h: f64) -> usize {
    let guid = CString::new(RideModel::guid()).unwrap();
    let de = RideModel::info().default_experiment;
    let o = outputs();
    let (c2, c3): (*mut c_void, *mut c_void) = unsafe {
        (
            fmi2Instantiate(c"v2".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0),
            fmi3InstantiateCoSimulation(
                c"v3".as_ptr(),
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
            ),
        )
    };
    assert!(!c2.is_null() && !c3.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c2, 0, 0.0, de.start_time, 1, de.stop_time), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi3EnterInitializationMode(c3, false, 0.0, de.start_time, true, de.stop_time), fmi3Status::fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c3), fmi3Status::fmi3OK);
    }
    let vr3 = |base: BaseType, list: &[u32]| -> Vec<u32> {
        list.iter()
            .map(|&r| {
                let v = RideModel::variables().iter().find(|v| v.base_type() == base && v.value_reference == r);
                fmi3_value_reference(v.unwrap())
            })
            .collect()
    };
    let (r3, i3, b3) =
        (vr3(BaseType::Real, &o.real), vr3(BaseType::Integer, &o.integer), vr3(BaseType::Boolean, &o.boolean));
    let (mut t, mut steps) = (de.start_time, 0);
    // Up to the stop time within the layer's time tolerance (t accumulates rounding).
    while de.stop_time - t > 1e-9 * de.stop_time {
        let step = h.min(de.stop_time - t);
        let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
        unsafe {
            assert_eq!(fmi2DoStep(c2, t, step, 1), fmi2Status::fmi2OK);
            assert_eq!(fmi3DoStep(c3, t, step, true, &mut a, &mut b, &mut e, &mut last), fmi3Status::fmi3OK);
        }
        t += step;
        steps += 1;
        let (mut x2, mut x3) = (vec![0.0; o.real.len()], vec![0.0; o.real.len()]);
        let (mut n2, mut n3) = (vec![0; o.integer.len()], vec![0; o.integer.len()]);
        let (mut p2, mut p3) = (vec![0; o.boolean.len()], vec![0u8; o.boolean.len()]);
        unsafe {
            assert_eq!(fmi2GetReal(c2, o.real.as_ptr(), o.real.len(), x2.as_mut_ptr()), fmi2Status::fmi2OK);
            assert_eq!(fmi3GetFloat64(c3, r3.as_ptr(), r3.len(), x3.as_mut_ptr(), x3.len()), fmi3Status::fmi3OK);
            assert_eq!(fmi2GetInteger(c2, o.integer.as_ptr(), o.integer.len(), n2.as_mut_ptr()), fmi2Status::fmi2OK);
            // Int32 variables through fmi3GetInt32, enumerations through fmi3GetInt64.
            for (k, &r) in i3.iter().enumerate() {
                let v = RideModel::variables().iter().find(|v| fmi3_value_reference(v) == r).unwrap();
                if matches!(v.kind, Kind::Enumeration { .. }) {
                    let mut x = 0i64;
                    assert_eq!(fmi3GetInt64(c3, &r, 1, &mut x, 1), fmi3Status::fmi3OK);
                    n3[k] = i32::try_from(x).unwrap();
                } else {
                    assert_eq!(fmi3GetInt32(c3, &r, 1, &mut n3[k], 1), fmi3Status::fmi3OK);
                }
            }
            assert_eq!(fmi2GetBoolean(c2, o.boolean.as_ptr(), o.boolean.len(), p2.as_mut_ptr()), fmi2Status::fmi2OK);
            assert_eq!(fmi3GetBoolean(c3, b3.as_ptr(), b3.len(), p3.as_mut_ptr(), p3.len()), fmi3Status::fmi3OK);
        }
        for (k, (a, b)) in x2.iter().zip(&x3).enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "Real output {} at t = {t}: {a} (2.0) vs {b} (3.0)", o.real[k]);
        }
        assert_eq!(n2, n3, "Integer outputs at t = {t}");
        assert_eq!(p2.iter().map(|&p| p != 0).collect::<Vec<_>>(), p3.iter().map(|&p| p != 0).collect::<Vec<_>>());
        let mut last2 = f64::NAN;
        unsafe { fmi2GetRealStatus(c2, fmi2StatusKind::fmi2LastSuccessfulTime, &mut last2) };
        assert_eq!(last.to_bits(), last2.to_bits(), "lastSuccessfulTime is the 2.0 face's");
        assert!((last - t).abs() < 1e-9 * t.max(1.0), "lastSuccessfulTime {last} is the step's end {t}");
    }
    unsafe {
        fmi2FreeInstance(c2);
        fmi3FreeInstance(c3);
    }
    steps
}

#[test]
fn the_default_experiment_at_1_ms_is_bit_for_bit_the_fmi2_run() {
    assert_eq!(compare(0.001), 60_000);
}

#[test]
fn odd_communication_steps_are_bit_for_bit_the_fmi2_run() {
    assert!(compare(0.0137) > 4000);
    assert!(compare(0.4999) > 100);
}
