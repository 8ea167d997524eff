//! The FMI 3.0 part of the unsafe boundary: the importer's 3.0 logger, instances behind `fmi3Instance`, and the
//! binary arrays 3.0 adds. Slices, C strings, out-parameters and FMU-state slots are the 2.0 boundary's
//! (`crate::fmi2::boundary`): the pointer types are the same.

use std::ffi::{c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::Instance;
use super::types::*;
use crate::ffi_guard;
use crate::fmi2::boundary::slice;
use crate::fmi2::logger::LogSink;
use crate::fmi2::status::{Arg, Status};
use crate::fmi2::types::fmi2Status;
use crate::fmi2::Model;

/// The importer's `fmi3LogMessageCallback` and its `instanceEnvironment`.
#[derive(Clone, Copy)]
pub struct Callbacks {
    logger: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
}

// SAFETY: the environment pointer is passed back verbatim and never dereferenced here; FMI 3.0 lets an importer
// use an instance from any thread, one call at a time, and its logger must then be callable from that thread.
unsafe impl Send for Callbacks {}

impl Callbacks {
    /// The logger as a sink (`None` when it is NULL).
    ///
    /// # Safety
    /// `logger`, if not NULL, has the `fmi3LogMessageCallback` signature and stays callable while the instance lives.
    pub unsafe fn sink(
        logger: Option<fmi3LogMessageCallback>,
        environment: fmi3InstanceEnvironment,
    ) -> Option<Box<dyn LogSink>> {
        logger.map(|logger| Box::new(Self { logger, environment }) as Box<dyn LogSink>)
    }
}

impl LogSink for Callbacks {
    /// Calls `logMessage(env, status, category, message)` (3.0 passes no instance name and no format).
    fn log(&self, _instance: &CStr, status: fmi2Status, category: &CStr, message: &CStr) {
        let status = match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
        };
        // SAFETY: `sink`'s contract makes `logger` callable; both strings are NUL-terminated and outlive the call.
        unsafe { (self.logger)(self.environment, status, category.as_ptr(), message.as_ptr()) }
    }
}

/// The importer's `fmi3IntermediateUpdateCallback` and its `instanceEnvironment`.
#[derive(Clone, Copy)]
pub struct UpdateCallback {
    callback: fmi3IntermediateUpdateCallback,
    environment: fmi3InstanceEnvironment,
}

// SAFETY: as for `Callbacks`: the environment is passed back verbatim, from the thread that calls fmi3DoStep.
unsafe impl Send for UpdateCallback {}

/// What `fmi3DoStep` tells the importer at an intermediate point (the callback's arguments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntermediatePoint {
    pub time: f64,
    pub set_requested: bool,
    pub get_allowed: bool,
    pub step_finished: bool,
    pub can_return_early: bool,
}

/// The importer's answer: `Some(earlyReturnTime)` when it requested an early return.
pub type EarlyReturnRequest = Option<f64>;

impl UpdateCallback {
    /// # Safety
    /// `callback`, if not NULL, has the `fmi3IntermediateUpdateCallback` signature and stays callable while the
    /// instance lives.
    pub unsafe fn new(
        callback: Option<fmi3IntermediateUpdateCallback>,
        environment: fmi3InstanceEnvironment,
    ) -> Option<Self> {
        callback.map(|callback| Self { callback, environment })
    }

    /// Calls the importer at `point`. The caller holds no reference to the instance: the importer calls back into
    /// it from inside. `earlyReturnRequested` starts false and `earlyReturnTime` at the point's time, so an
    /// importer that writes neither requests nothing.
    pub fn call(&self, point: &IntermediatePoint) -> EarlyReturnRequest {
        // Read back as a byte: whatever the importer stores there is then a valid value.
        let (mut requested, mut time) = (0u8, point.time);
        // SAFETY: `new`'s contract makes the callback callable; both out-pointers are valid for the call and a C
        // `bool` is one byte.
        unsafe {
            (self.callback)(
                self.environment,
                point.time,
                point.set_requested,
                point.get_allowed,
                point.step_finished,
                point.can_return_early,
                (&mut requested as *mut u8).cast::<bool>(),
                &mut time,
            )
        };
        (requested != 0).then_some(time)
    }
}

/// The layer's status as `fmi3Status`.
pub fn to_fmi3(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3Status::fmi3OK,
        Status::Warning => fmi3Status::fmi3Warning,
        Status::Discard => fmi3Status::fmi3Discard,
        Status::Error => fmi3Status::fmi3Error,
        Status::Fatal => fmi3Status::fmi3Fatal,
    }
}

/// An `fmi3Status` as the layer's status.
pub fn to_status(s: fmi3Status) -> Status {
    match s {
        fmi3Status::fmi3OK => Status::Ok,
        fmi3Status::fmi3Warning => Status::Warning,
        fmi3Status::fmi3Discard => Status::Discard,
        fmi3Status::fmi3Error => Status::Error,
        fmi3Status::fmi3Fatal => Status::Fatal,
    }
}

/// An array of `n` binary values (`sizes[i]` bytes at `values[i]`).
///
/// # Safety
/// As `slice` for both arrays, and each `values[i]` valid for `sizes[i]` bytes (NULL allowed for size 0).
pub unsafe fn binary_array<'a>(sizes: *const usize, values: *const fmi3Binary, n: usize) -> Arg<Vec<&'a [u8]>> {
    // SAFETY: forwarded contract.
    let (sizes, values) = unsafe { (slice(sizes, n, "valueSizes")?, slice(values, n, "values")?) };
    sizes
        .iter()
        .zip(values)
        .enumerate()
        // SAFETY: forwarded contract, for each element.
        .map(|(i, (&len, &p))| unsafe { slice(p, len, &format!("values[{i}]")) })
        .collect()
}

/// Hands an instance to the importer as its `fmi3Instance`.
pub fn instance_into_raw<M: Model>(instance: Box<Instance<M>>) -> fmi3Instance {
    Box::into_raw(instance).cast::<c_void>()
}

/// # Safety
/// `c` is NULL or was returned by [`instance_into_raw`] for the same `M`, not freed, and used by one thread at a
/// time (so no other reference to the instance is alive).
pub unsafe fn instance_mut<'a, M: Model>(c: fmi3Instance) -> Option<&'a mut Instance<M>> {
    // SAFETY: by the caller's contract.
    unsafe { c.cast::<Instance<M>>().as_mut() }
}

/// Runs `body` on the instance behind `c` under `catch_unwind`: NULL → `fmi3Error`; a panic → `fmi3Fatal`, the
/// instance put into state `Fatal` and the panic logged under `name`.
///
/// # Safety
/// As [`instance_mut`].
pub unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi3Status {
    ffi_guard!(
        |message: String| {
            // The body's borrow ended with the unwinding, so a new one is unique.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as for the body, by the caller's contract.
                if let Some(instance) = unsafe { instance_mut::<M>(c) } {
                    instance.fatal(name, &message);
                }
            }));
            fmi3Status::fmi3Fatal
        },
        {
            // SAFETY: by the caller's contract.
            match unsafe { instance_mut::<M>(c) } {
                None => fmi3Status::fmi3Error,
                Some(instance) => to_fmi3(body(instance)),
            }
        }
    )
}

/// `fmi3FreeInstance`; NULL is ignored.
///
/// # Safety
/// As [`instance_mut`]; `c` is not used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    ffi_guard!(|_message: String| (), {
        // SAFETY: by the caller's contract; the borrow ends before the box is taken back.
        if let Some(instance) = unsafe { instance_mut::<M>(c) } {
            if !instance.may_free() {
                return;
            }
        }
        if !c.is_null() {
            // SAFETY: by the caller's contract, `c` came from `Box::into_raw` and is freed only here.
            let instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
            instance.log_free();
            drop(instance);
        }
    })
}
