//! Where C meets Rust, and the only module of the layer with raw pointers: the one panic
//! boundary, the one state check, the pointer and string arguments turned into references
//! (NULL refused with a message), and the opaque handles the master holds (an instance:
//! `fmi2Component`, `fmi3Instance`; an FMU state: `fmi2FMUstate`, `fmi3FMUState`; all
//! `void*`): boxed values marked by a magic word, so that a foreign or freed pointer is
//! usually detected instead of used.

use crate::error::{FmiError, FmiResult};
use crate::instance::Instance;
use crate::mode::{FmiFunction, Mode};
use crate::model::FmuModel;
use crate::snapshot::Snapshot;
use crate::status::Status;
use std::any::Any;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The master's handle of an instance (`fmi2Component`, `fmi3Instance`).
pub type InstanceHandle = *mut c_void;
/// The master's handle of an FMU state (`fmi2FMUstate`, `fmi3FMUState`).
pub type StateHandle = *mut c_void;

/// Marks a live instance behind an instance handle ("2IROTORM").
const INSTANCE_MAGIC: u64 = 0x4d52_4f54_4f52_4932;
/// Marks a live FMU state behind a state handle ("MI2STATE").
const STATE_MAGIC: u64 = 0x4554_4154_5332_494d;

/// A value handed to the master as an opaque pointer. `magic` is the first field, so it
/// sits at the pointer whatever `T` is.
#[repr(C)]
struct Handle<T> {
    magic: u64,
    value: T,
}

impl<T> Handle<T> {
    fn into_raw(value: T, magic: u64) -> *mut c_void {
        Box::into_raw(Box::new(Handle { magic, value })) as *mut c_void
    }

    /// # Safety
    /// `p` must be NULL or a pointer from [`Handle::into_raw`] of this library.
    unsafe fn from_raw<'a>(p: *mut c_void, magic: u64) -> Option<&'a mut T> {
        if p.is_null() || (p as usize) % std::mem::align_of::<Handle<T>>() != 0 {
            return None;
        }
        // SAFETY: non-null, aligned; the caller guarantees it came from `into_raw`.
        let h = unsafe { &mut *(p as *mut Handle<T>) };
        (h.magic == magic).then_some(&mut h.value)
    }

    /// Frees a handle; clears the magic first, so a double free is usually detected.
    ///
    /// # Safety
    /// As for `from_raw`; `p` must not be used afterwards.
    unsafe fn free(p: *mut c_void, magic: u64) -> bool {
        // SAFETY: forwarded.
        if unsafe { Self::from_raw(p, magic) }.is_none() {
            return false;
        }
        // SAFETY: a live handle of type T from `into_raw`.
        let mut h = unsafe { Box::from_raw(p as *mut Handle<T>) };
        h.magic = 0;
        true
    }
}

/// A new instance as the master's handle.
pub fn new_instance<M: FmuModel>(instance: Instance<M>) -> InstanceHandle {
    Handle::into_raw(instance, INSTANCE_MAGIC)
}

/// Frees an instance, logging the call of the ABI's function `name` first; a foreign or
/// freed pointer is ignored.
///
/// # Safety
/// `c` must be NULL or a pointer from an instantiation function of this library, not used
/// afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: InstanceHandle, name: &str) {
    // SAFETY: forwarded.
    if let Some(inst) = unsafe { Handle::<Instance<M>>::from_raw(c, INSTANCE_MAGIC) } {
        inst.log_call(name);
        // SAFETY: checked live above.
        unsafe { Handle::<Instance<M>>::free(c, INSTANCE_MAGIC) };
    }
}

/// A new FMU state as the master's handle.
pub fn new_state(snapshot: Snapshot) -> StateHandle {
    Handle::into_raw(snapshot, STATE_MAGIC)
}

/// The snapshot behind a state handle.
///
/// # Safety
/// `p` must be NULL or a pointer from [`new_state`] not yet freed.
pub unsafe fn state<'a>(p: StateHandle) -> Result<&'a mut Snapshot, FmiError> {
    if p.is_null() {
        return Err(FmiError::error("argument FMUState must not be NULL"));
    }
    // SAFETY: forwarded.
    unsafe { Handle::<Snapshot>::from_raw(p, STATE_MAGIC) }
        .ok_or_else(|| FmiError::error("FMUstate is not an FMU state of this FMU"))
}

/// Frees an FMU state.
///
/// # Safety
/// As for [`state`]; `p` must not be used afterwards.
pub unsafe fn free_state(p: StateHandle) -> Result<(), FmiError> {
    // SAFETY: forwarded; `state` checks it first.
    unsafe { state(p) }?;
    // SAFETY: checked live above.
    unsafe { Handle::<Snapshot>::free(p, STATE_MAGIC) };
    Ok(())
}

/// Text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_owned()
    }
}

/// Runs `body` for a function without an instance; a panic returns `fallback`.
pub fn guard<R>(fallback: R, body: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
}

/// Runs the body of an instance function: instance check, state check ("illegal call
/// sequence"), panic boundary, error mapping and logging. `f` is the function in its ABI's
/// state table (`fmi2::state_machine::Fmi2Fn`, `fmi3::state_machine::Fmi3Fn`), which also
/// says what state a failure enters.
///
/// # Safety
/// `c` must be NULL or a pointer returned by an instantiation function of this library and
/// not yet freed, not used concurrently by another thread (the master's FMI obligation).
pub unsafe fn instance_call<M: FmuModel, F: FmiFunction>(
    c: InstanceHandle,
    f: F,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> Status {
    // SAFETY: forwarded from the caller.
    let Some(inst) = (unsafe { Handle::<Instance<M>>::from_raw(c, INSTANCE_MAGIC) }) else {
        return Status::Error;
    };
    guard(Status::Error, || {
        inst.log_call(f.name());
        if !f.is_allowed_in(inst.mode()) {
            inst.log(
                Status::Error,
                &format!(
                    "{}: illegal call sequence: not allowed in state {} (allowed in: {})",
                    f.name(),
                    f.state_name(inst.mode()),
                    f.allowed_names()
                ),
            );
            if let Some(mode) = f.state_after_failure(Status::Error, None) {
                inst.set_mode(mode);
            }
            return Status::Error;
        }
        match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
            Ok(Ok(status)) => status,
            Ok(Err(e)) => {
                inst.log(e.status, &format!("{}: {}", f.name(), e.message));
                if let Some(mode) = f.state_after_failure(e.status, e.enter) {
                    inst.set_mode(mode);
                }
                e.status
            }
            Err(payload) => {
                let mode = f
                    .state_after_failure(Status::Error, Some(Mode::Error))
                    .unwrap_or(Mode::Error);
                inst.set_mode(mode);
                inst.log(
                    Status::Error,
                    &format!(
                        "{}: internal error (panic: {}); the instance is in the state {}, \
                         call Reset, SetFMUState or FreeInstance",
                        f.name(),
                        panic_message(payload.as_ref()),
                        f.state_name(mode)
                    ),
                );
                Status::Error
            }
        }
    })
}

/// `n` elements at `p`; NULL is allowed only for `n == 0`.
///
/// # Safety
/// If non-null, `p` must point to `n` readable elements valid for `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError::error(format!("argument {what} must not be NULL")));
    }
    // SAFETY: non-null, and the caller guarantees n readable elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; NULL is allowed only for `n == 0`.
///
/// # Safety
/// If non-null, `p` must point to `n` writable elements valid for `'a`, not aliased.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError::error(format!("argument {what} must not be NULL")));
    }
    // SAFETY: non-null, and the caller guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// One writable value at `p`.
///
/// # Safety
/// If non-null, `p` must be valid for writes for `'a`.
pub unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, FmiError> {
    // SAFETY: as_mut checks null; the caller guarantees validity otherwise.
    unsafe { p.as_mut() }
        .ok_or_else(|| FmiError::error(format!("argument {what} must not be NULL")))
}

/// A NUL-terminated UTF-8 string at `p`.
///
/// # Safety
/// If non-null, `p` must point to a NUL-terminated string valid for `'a`.
pub unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, FmiError> {
    if p.is_null() {
        return Err(FmiError::error(format!("argument {what} must not be NULL")));
    }
    // SAFETY: non-null and NUL-terminated per the caller.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| FmiError::error(format!("argument {what} is not valid UTF-8")))
}
