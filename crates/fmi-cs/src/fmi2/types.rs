//! `#[repr(C)]` mirrors of the FMI 2.0 C types (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
//!
//! Enumerations the importer passes *in* (`fmi2Type`, `fmi2StatusKind`) are transparent wrappers around
//! `c_int` with associated constants, not Rust enums: an importer can pass any integer, and an out-of-range
//! value in a Rust enum would be undefined behaviour. `fmi2Status` is only ever produced by this crate, so it
//! is a real `#[repr(C)]` enum.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use libc::{c_char, c_int, c_uint, c_void, size_t};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2TypesPlatform`.
pub const fmi2TypesPlatform: &std::ffi::CStr = c"default";
/// `fmi2Version`.
pub const fmi2Version: &std::ffi::CStr = c"2.0";

/// `fmi2Status`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

/// `fmi2Type` (an `int`-sized C enum).
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct fmi2Type(pub c_int);

impl fmi2Type {
    pub const fmi2ModelExchange: Self = Self(0);
    pub const fmi2CoSimulation: Self = Self(1);
}

/// `fmi2StatusKind` (an `int`-sized C enum).
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct fmi2StatusKind(pub c_int);

impl fmi2StatusKind {
    pub const fmi2DoStepStatus: Self = Self(0);
    pub const fmi2PendingStatus: Self = Self(1);
    pub const fmi2LastSuccessfulTime: Self = Self(2);
    pub const fmi2Terminated: Self = Self(3);
}

/// `fmi2CallbackLogger`: a C variadic function. The layer always calls it as
/// `logger(env, instanceName, status, category, "%s", message)`.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    componentEnvironment: fmi2ComponentEnvironment,
    instanceName: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);

pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(nobj: size_t, size: size_t) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status);

/// `fmi2CallbackFunctions`. Every function pointer may be NULL (`None`).
///
/// The layer uses only `logger` and `componentEnvironment`: memory comes from Rust's allocator, not from
/// `allocateMemory`/`freeMemory` (the standard asks FMUs to use them; we document that we do not), and
/// `stepFinished` is never called because `fmi2DoStep` never returns `fmi2Pending`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}
