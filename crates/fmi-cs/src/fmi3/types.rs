//! `#[repr(C)]` mirrors of the FMI 3.0 C types (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`).
//!
//! Arrays of `fmi3Boolean` the importer writes are read as bytes (`u8`, non-zero is true): a C `bool` array may
//! hold any byte, and an invalid Rust `bool` would be undefined behaviour. `fmi3Status` is only produced here.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use libc::c_char;
use std::ffi::c_void;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// A C `bool` passed by value (always 0 or 1 by the C rules).
pub type fmi3Boolean = bool;
/// An element of an `fmi3Boolean` array, read as a byte.
pub type fmi3BooleanByte = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (a C `bool`), as a byte.
pub type fmi3Clock = u8;

/// `fmi3Version`.
pub const fmi3Version: &std::ffi::CStr = c"3.0";

/// `fmi3Status`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

/// `fmi3DependencyKind` (only written by the FMU).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi3DependencyKind {
    fmi3Independent = 0,
    fmi3Constant = 1,
    fmi3Fixed = 2,
    fmi3Tunable = 3,
    fmi3Discrete = 4,
    fmi3Dependent = 5,
}

/// `fmi3IntervalQualifier` (only written by the FMU).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi3IntervalQualifier {
    fmi3IntervalNotYetKnown = 0,
    fmi3IntervalUnchanged = 1,
    fmi3IntervalChanged = 2,
}

/// `fmi3LogMessageCallback`: not variadic; the message is never a format.
pub type fmi3LogMessageCallback = unsafe extern "C" fn(
    instanceEnvironment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
);

/// `fmi3IntermediateUpdateCallback`.
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    instanceEnvironment: fmi3InstanceEnvironment,
    intermediateUpdateTime: fmi3Float64,
    intermediateVariableSetRequested: fmi3Boolean,
    intermediateVariableGetAllowed: fmi3Boolean,
    intermediateStepFinished: fmi3Boolean,
    canReturnEarly: fmi3Boolean,
    earlyReturnRequested: *mut fmi3Boolean,
    earlyReturnTime: *mut fmi3Float64,
);

pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment);
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();
