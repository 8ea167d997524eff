//! The one unsafe boundary: the only module that turns raw pointers into references and calls the
//! importer's C callback, and the only one with `catch_unwind`.
//!
//! Conversions report unusable arguments as [`Failure`]s (wrapped in [`Arg`]) instead of failing at once,
//! so the instance first checks the state table and then reports the argument with the function's name.
//! A NULL array with length 0 is an empty slice (the standard allows `nvr = 0` with NULL arrays).

use std::any::Any;
use std::ffi::{c_void, CStr};
use std::marker::PhantomData;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::fmu_state::{FmuState, FmuStateSlot};
use super::instance::Instance;
use super::logger::LogSink;
use super::model::Model;
use super::state_table::Func;
use super::status::{Arg, Failure, Status};
use super::types::*;

/// Runs `$body` under `catch_unwind`; a panic becomes `$on_panic(message: String)`.
///
/// Every exported function body goes through this macro (directly or through [`with_instance`]), so no
/// panic unwinds into the importer's C frames.
#[macro_export]
#[doc(hidden)]
macro_rules! ffi_guard {
    ($on_panic:expr, $body:expr) => {
        match ::std::panic::catch_unwind(::std::panic::AssertUnwindSafe(|| $body)) {
            Ok(value) => value,
            Err(payload) => {
                let on_panic = $on_panic;
                on_panic($crate::fmi2::boundary::panic_message(&*payload))
            }
        }
    };
}
pub use crate::ffi_guard;

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_owned()
    }
}

// ---------------------------------------------------------------------------------------------------------
// Callbacks
// ---------------------------------------------------------------------------------------------------------

/// The importer's logger and its `componentEnvironment`, copied out of `fmi2CallbackFunctions`.
///
/// Holding one is the proof that the logger pointer is callable (see [`Callbacks::from_raw`]).
#[derive(Clone, Copy)]
pub struct Callbacks {
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
}

// SAFETY: the environment pointer is passed back to the importer verbatim and never dereferenced here. FMI 2.0
// lets an importer use an instance from any thread, one call at a time; the importer's logger must then be
// callable from that thread, which is the importer's part of the contract.
unsafe impl Send for Callbacks {}

impl Callbacks {
    /// Copies the logger and the environment; `None` when `functions` or its logger is NULL.
    ///
    /// # Safety
    /// `functions` is NULL or points to a readable `fmi2CallbackFunctions` whose `logger`, if not NULL, is a
    /// function with the `fmi2CallbackLogger` signature that stays callable as long as the instance lives.
    pub unsafe fn from_raw(functions: *const fmi2CallbackFunctions) -> Option<Self> {
        // SAFETY: the caller guarantees `functions` is NULL or valid for reads.
        let functions = unsafe { functions.as_ref() }?;
        Some(Self { logger: functions.logger?, environment: functions.componentEnvironment })
    }

    /// [`Callbacks::from_raw`] as the logger's sink.
    ///
    /// # Safety
    /// As [`Callbacks::from_raw`].
    pub unsafe fn sink_from_raw(functions: *const fmi2CallbackFunctions) -> Option<Box<dyn LogSink>> {
        // SAFETY: by the caller's contract.
        unsafe { Self::from_raw(functions) }.map(|c| Box::new(c) as Box<dyn LogSink>)
    }
}

impl LogSink for Callbacks {
    /// Calls `logger(env, instance, status, category, "%s", message)`: the message is never a format.
    fn log(&self, instance: &CStr, status: fmi2Status, category: &CStr, message: &CStr) {
        // SAFETY: `from_raw`'s contract makes `logger` callable; every string is NUL-terminated and outlives
        // the call; the format "%s" consumes exactly the one `char*` argument passed after it.
        unsafe {
            (self.logger)(
                self.environment,
                instance.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// Arguments
// ---------------------------------------------------------------------------------------------------------

fn null_array(name: &str, len: usize) -> Failure {
    Failure::error(format!("argument {name} is NULL although its length is {len}."))
}

/// `(ptr, len)` as a slice; NULL with `len = 0` is the empty slice.
///
/// # Safety
/// If `ptr` is not NULL and `len > 0`, it points to `len` initialized, aligned `T` that stay valid and are not
/// written for the lifetime `'a`.
pub unsafe fn slice<'a, T>(ptr: *const T, len: usize, name: &str) -> Arg<&'a [T]> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(null_array(name, len));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for `len` reads.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// `(ptr, len)` as a mutable slice; NULL with `len = 0` is the empty slice.
///
/// # Safety
/// If `ptr` is not NULL and `len > 0`, it points to `len` aligned `T`, valid for reads and writes and not
/// otherwise accessed for the lifetime `'a`. (The contents are only written, never read, by the layer.)
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize, name: &str) -> Arg<&'a mut [T]> {
    if len == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(null_array(name, len));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for `len` reads and writes, unaliased.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

/// A byte buffer (`fmi2Byte` is `char`) as `&[u8]`.
///
/// # Safety
/// As [`slice()`].
pub unsafe fn bytes<'a>(ptr: *const fmi2Byte, len: usize, name: &str) -> Arg<&'a [u8]> {
    // SAFETY: `c_char` and `u8` have the same size and alignment; the caller's contract carries over.
    unsafe { slice(ptr.cast::<u8>(), len, name) }
}

/// A writable byte buffer as `&mut [u8]`.
///
/// # Safety
/// As [`slice_mut`].
pub unsafe fn bytes_mut<'a>(ptr: *mut fmi2Byte, len: usize, name: &str) -> Arg<&'a mut [u8]> {
    // SAFETY: `c_char` and `u8` have the same size and alignment; the caller's contract carries over.
    unsafe { slice_mut(ptr.cast::<u8>(), len, name) }
}

/// A C string as `&str`; NULL and invalid UTF-8 are failures.
///
/// # Safety
/// `ptr` is NULL or points to a NUL-terminated string that stays valid and unchanged for `'a`.
pub unsafe fn c_str<'a>(ptr: fmi2String, name: &str) -> Arg<&'a str> {
    if ptr.is_null() {
        return Err(Failure::error(format!("argument {name} is NULL.")));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(ptr) };
    s.to_str().map_err(|_| Failure::error(format!("argument {name} is not valid UTF-8.")))
}

/// An optional C string (NULL → `None`), with invalid UTF-8 replaced.
///
/// # Safety
/// As [`c_str`].
pub unsafe fn opt_c_string(ptr: fmi2String) -> Option<String> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(ptr) }.to_string_lossy().into_owned())
}

/// An array of `len` C strings; a NULL array (with `len > 0`) or element is a failure.
///
/// # Safety
/// As [`slice()`] for the array, and as [`c_str`] for each element.
pub unsafe fn c_str_array<'a>(ptr: *const fmi2String, len: usize, name: &str) -> Arg<Vec<&'a str>> {
    // SAFETY: forwarded contract.
    let items = unsafe { slice(ptr, len, name) }?;
    items
        .iter()
        .enumerate()
        // SAFETY: forwarded contract, for each element.
        .map(|(i, &p)| unsafe { c_str(p, &format!("{name}[{i}]")) })
        .collect()
}

/// A writable out-parameter; NULL is a failure.
///
/// # Safety
/// `ptr` is NULL or valid for reads and writes of one `T`, unaliased for `'a`.
pub unsafe fn out<'a, T>(ptr: *mut T, name: &str) -> Arg<&'a mut T> {
    // SAFETY: by the caller's contract.
    unsafe { ptr.as_mut() }.ok_or_else(|| Failure::error(format!("argument {name} is NULL.")))
}

// ---------------------------------------------------------------------------------------------------------
// Instances
// ---------------------------------------------------------------------------------------------------------

/// Hands an instance to the importer as its `fmi2Component`.
pub fn instance_into_raw<M: Model>(instance: Box<Instance<M>>) -> fmi2Component {
    Box::into_raw(instance).cast::<c_void>()
}

/// The instance behind `c`; `None` for NULL.
///
/// # Safety
/// `c` is NULL or was returned by [`instance_into_raw`] for the same `M`, is not freed, and no other
/// reference to the instance is alive (the importer calls an instance from one thread at a time).
pub unsafe fn instance_mut<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    // SAFETY: by the caller's contract.
    unsafe { c.cast::<Instance<M>>().as_mut() }
}

/// Runs `body` on the instance behind `c` under [`ffi_guard!`]: NULL → `fmi2Error` (nothing to log to);
/// a panic → `fmi2Fatal`, the instance is put into state `Fatal` and the panic is logged.
///
/// # Safety
/// As [`instance_mut`].
pub unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    ffi_guard!(
        |message: String| {
            // The body's borrow of the instance ended with the unwinding, so a new one is unique.
            // SAFETY: as for the body, by the caller's contract.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                if let Some(instance) = unsafe { instance_mut::<M>(c) } {
                    instance.fatal(func, &message);
                }
            }));
            fmi2Status::fmi2Fatal
        },
        {
            // SAFETY: by the caller's contract.
            match unsafe { instance_mut::<M>(c) } {
                None => fmi2Status::fmi2Error,
                Some(instance) => body(instance).to_fmi2(),
            }
        }
    )
}

/// Frees an instance (`fmi2FreeInstance`); NULL is ignored. FMU states the importer still holds stay valid.
///
/// # Safety
/// As [`instance_mut`]; `c` is not used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    ffi_guard!(|_message: String| (), {
        if !c.is_null() {
            // SAFETY: by the caller's contract, `c` came from `Box::into_raw` and is freed only here.
            let instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
            instance.log_free();
            drop(instance);
        }
    })
}

// ---------------------------------------------------------------------------------------------------------
// FMU states
// ---------------------------------------------------------------------------------------------------------

/// An `fmi2FMUstate` passed by value, as a reference to the state behind it.
///
/// # Safety
/// `p` is NULL or was produced by this layer for model `M` (through a [`StateSlot`]) and not freed.
pub unsafe fn fmu_state<'a, M: Model>(p: fmi2FMUstate, name: &str) -> Arg<&'a FmuState<M>> {
    // SAFETY: by the caller's contract.
    let state = unsafe { p.cast::<FmuState<M>>().as_ref() }
        .ok_or_else(|| Failure::error(format!("argument {name} is NULL.")))?;
    if !state.is_valid() {
        return Err(Failure::error(format!("argument {name} is not a live FMU state of this FMU.")));
    }
    Ok(state)
}

/// An `fmi2FMUstate*` in/out parameter (`fmi2GetFMUstate`, `fmi2FreeFMUstate`, `fmi2DeSerializeFMUstate`).
pub struct StateSlot<'a, M> {
    slot: &'a mut fmi2FMUstate,
    _model: PhantomData<M>,
}

impl<'a, M: Model> StateSlot<'a, M> {
    /// # Safety
    /// `p` is NULL or valid for reads and writes of one `fmi2FMUstate`, which is NULL or a live state made by
    /// this layer for model `M`.
    pub unsafe fn from_raw(p: *mut fmi2FMUstate, name: &str) -> Arg<Self> {
        // SAFETY: by the caller's contract.
        let slot = unsafe { out(p, name) }?;
        let this = Self { slot, _model: PhantomData };
        if let Some(state) = this.peek() {
            if !state.is_valid() {
                return Err(Failure::error(format!("*{name} is neither NULL nor a live FMU state of this FMU.")));
            }
        }
        Ok(this)
    }

    fn peek(&self) -> Option<&FmuState<M>> {
        // SAFETY: `from_raw`'s contract: NULL or a live state of model `M`.
        unsafe { self.slot.cast::<FmuState<M>>().as_ref() }
    }
}

impl<M: Model> FmuStateSlot<M> for StateSlot<'_, M> {
    fn is_empty(&self) -> bool {
        self.slot.is_null()
    }

    fn store(&mut self, state: FmuState<M>) {
        // SAFETY: `from_raw`'s contract: NULL or a live state of model `M`, uniquely ours during the call.
        match unsafe { self.slot.cast::<FmuState<M>>().as_mut() } {
            Some(existing) => *existing = state,
            None => *self.slot = Box::into_raw(Box::new(state)).cast::<c_void>(),
        }
    }

    fn free(&mut self) {
        if !self.slot.is_null() {
            // SAFETY: `from_raw`'s contract: a live state made by `Box::into_raw` in `store`.
            drop(unsafe { Box::from_raw(self.slot.cast::<FmuState<M>>()) });
            *self.slot = std::ptr::null_mut();
        }
    }
}
