//! The bodies of the functions FMI 2.0 and FMI 3.0 have in common, written once and
//! generic over the ABI's state table ([`FmiFunction`]): C arguments checked and turned
//! into slices and strings inside the one panic boundary ([`instance_call`]), then handed to
//! the [`Instance`]. `fmi2::api` and `fmi3::api` call these with their own function names,
//! argument names (for messages) and C types, and convert the [`Status`] to their own enum.
//!
//! # Safety
//! Every function here has the contract of the C functions it serves: pointers are NULL or
//! valid for the lengths given, and an instance is not used by two threads at once.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::boundary::{
    self, InstanceHandle, StateHandle, c_str, guard, instance_call, new_instance, new_state, out,
    slice, slice_mut,
};
use crate::error::{FmiError, FmiResult};
use crate::instance::Instance;
use crate::logging::Logger;
use crate::mode::FmiFunction;
use crate::model::FmuModel;
use crate::snapshot::Snapshot;
use crate::status::Status;
use std::ffi::c_char;
use std::path::PathBuf;

const OK: FmiResult = Ok(Status::Ok);

/// The C names of a getter's or setter's array arguments, for messages (FMI 2.0: `vr`,
/// `value`, `order`; FMI 3.0: `valueReferences`, `values`, `orders`).
#[derive(Clone, Copy, Debug)]
pub struct ArrayArgs {
    pub vr: &'static str,
    pub values: &'static str,
    pub orders: &'static str,
}

/// What an instantiation function received, decoded by its ABI: the function's C name, the
/// instance name (or why it is refused), a refusal the ABI found in its own arguments
/// (interface type, modes), the argument that carries the GUID (FMI 2.0 `fmuGUID`, FMI 3.0
/// `instantiationToken`) and its value, and the resources directory, found (and any
/// problem with it logged) once the instance is accepted.
pub struct Instantiation<R: FnOnce(&Logger) -> Option<PathBuf>> {
    pub function: &'static str,
    pub logger: Logger,
    pub name: Result<String, String>,
    pub refused: Option<String>,
    pub token_arg: &'static str,
    pub token: *const c_char,
    pub resources: R,
}

/// Logs `message` as an error of `function` and returns NULL: a refused instantiation.
pub fn refuse(logger: &Logger, function: &str, message: &str) -> InstanceHandle {
    logger.log(Status::Error, &format!("{function}: {message}"));
    std::ptr::null_mut()
}

/// The instance of `inst`, or NULL after a refusal logged through its logger: the checks
/// both ABIs make (instance name, the GUID against the model's) in one place.
///
/// # Safety
/// `inst.token` is NULL or a NUL-terminated string valid during this call.
pub unsafe fn instantiate<M: FmuModel, R: FnOnce(&Logger) -> Option<PathBuf>>(
    inst: Instantiation<R>,
) -> InstanceHandle {
    let Instantiation {
        function,
        logger,
        name,
        refused,
        token_arg,
        token,
        resources,
    } = inst;
    let name = match name {
        Ok(n) => n,
        Err(e) => return refuse(&logger, function, &e),
    };
    if let Some(why) = refused {
        return refuse(&logger, function, &why);
    }
    // SAFETY: forwarded from the caller.
    match unsafe { c_str(token, token_arg) } {
        Ok(t) if t == M::INFO.guid => {}
        Ok(t) => {
            return refuse(
                &logger,
                function,
                &format!(
                    "{token_arg} {t:?} does not match this FMU's GUID {:?} \
                     (the modelDescription.xml and the binary are from different builds)",
                    M::INFO.guid
                ),
            );
        }
        Err(e) => return refuse(&logger, function, &e.message),
    }
    let resources = resources(&logger);
    new_instance(Instance::<M>::new(name, logger, resources))
}

/// FreeInstance, logged as `f`; a foreign or freed handle is ignored.
pub unsafe fn free_instance<M: FmuModel, F: FmiFunction>(f: F, c: InstanceHandle) {
    // SAFETY: forwarded (FMI contract).
    guard((), || unsafe { boundary::free_instance::<M>(c, f.name()) })
}

/// SetDebugLogging: `n` category names at `categories` (none: all categories).
pub unsafe fn set_debug_logging<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            let ptrs = slice(categories, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in ptrs.iter().enumerate() {
                names.push(c_str(p, &format!("categories[{i}]"))?);
            }
            inst.set_debug_logging(logging_on, &names)
        })
    }
}

/// A getter of `n` values of C type `T`: `check` (the ABI's own argument rule, e.g. FMI
/// 3.0's `nValues`), the arrays, then `get`.
pub unsafe fn get<M: FmuModel, F: FmiFunction, T>(
    f: F,
    c: InstanceHandle,
    args: ArrayArgs,
    vr: *const u32,
    n: usize,
    values: *mut T,
    check: Result<(), FmiError>,
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> FmiResult,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            check?;
            let vr = slice(vr, n, args.vr)?;
            let values = slice_mut(values, n, args.values)?;
            get(inst, vr, values)
        })
    }
}

/// A setter of `n` values of C type `T`, as [`get`].
pub unsafe fn set<M: FmuModel, F: FmiFunction, T>(
    f: F,
    c: InstanceHandle,
    args: ArrayArgs,
    vr: *const u32,
    n: usize,
    values: *const T,
    check: Result<(), FmiError>,
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> FmiResult,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            check?;
            let vr = slice(vr, n, args.vr)?;
            let values = slice(values, n, args.values)?;
            set(inst, vr, values)
        })
    }
}

/// SetString: the C strings decoded (NULL or invalid UTF-8 refused, naming the element).
pub unsafe fn set_string<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    args: ArrayArgs,
    vr: *const u32,
    n: usize,
    values: *const *const c_char,
    check: Result<(), FmiError>,
) -> Status {
    unsafe {
        set::<M, F, *const c_char>(f, c, args, vr, n, values, check, |inst, vr, ptrs| {
            let mut strs = Vec::with_capacity(ptrs.len());
            for (i, &p) in ptrs.iter().enumerate() {
                strs.push(c_str(p, &format!("{}[{i}]", args.values))?);
            }
            inst.set_string(vr, &strs)
        })
    }
}

/// GetFMUstate: a new state, or the state at `*state` overwritten when it is not NULL
/// (the standard: it was allocated by an earlier call).
pub unsafe fn get_fmu_state<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            let state = out(state, "FMUstate")?;
            let snapshot = inst.snapshot();
            if state.is_null() {
                *state = new_state(snapshot);
            } else {
                *boundary::state(*state)? = snapshot;
            }
            OK
        })
    }
}

pub unsafe fn set_fmu_state<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    state: StateHandle,
) -> Status {
    unsafe { instance_call::<M, _>(c, f, |inst| inst.restore(boundary::state(state)?)) }
}

/// FreeFMUstate: NULL-safe (a NULL pointer or a NULL state is a no-op); `*state` becomes
/// NULL.
pub unsafe fn free_fmu_state<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let Some(state) = state.as_mut() else {
                return OK;
            };
            if state.is_null() {
                return OK;
            }
            boundary::free_state(*state)?;
            *state = std::ptr::null_mut();
            OK
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    state: StateHandle,
    size: *mut usize,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let snapshot = boundary::state(state)?;
            let size = out(size, "size")?;
            *size = snapshot.to_bytes().len();
            OK
        })
    }
}

/// SerializeFMUstate into `size` bytes at `buf` (exactly SerializedFMUstateSize's).
pub unsafe fn serialize_fmu_state<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    state: StateHandle,
    buf: *mut u8,
    size: usize,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let bytes = boundary::state(state)?.to_bytes();
            if size != bytes.len() {
                return Err(FmiError::error(format!(
                    "size = {size} but the serialized FMU state has {} bytes (SerializedFMUStateSize)",
                    bytes.len()
                )));
            }
            let dst = slice_mut(buf, size, "serializedState")?;
            dst.copy_from_slice(&bytes);
            OK
        })
    }
}

/// DeSerializeFMUstate of `size` bytes at `buf`: every check of [`Snapshot::from_bytes`];
/// a new state, or the one at `*state` overwritten.
pub unsafe fn deserialize_fmu_state<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    buf: *const u8,
    size: usize,
    state: *mut StateHandle,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let bytes = slice(buf, size, "serializedState")?;
            let state = out(state, "FMUstate")?;
            let snapshot = Snapshot::from_bytes(bytes, M::INFO).map_err(|e| {
                FmiError::error(format!("the serialized FMU state is refused: {e}"))
            })?;
            if state.is_null() {
                *state = new_state(snapshot);
            } else {
                *boundary::state(*state)? = snapshot;
            }
            OK
        })
    }
}

/// GetRealOutputDerivatives (FMI 2.0) and GetOutputDerivatives (FMI 3.0).
pub unsafe fn get_output_derivatives<M: FmuModel, F: FmiFunction>(
    f: F,
    c: InstanceHandle,
    args: ArrayArgs,
    vr: *const u32,
    n: usize,
    order: *const i32,
    values: *mut f64,
    check: Result<(), FmiError>,
) -> Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            check?;
            let vr = slice(vr, n, args.vr)?;
            let order = slice(order, n, args.orders)?;
            let values = slice_mut(values, n, args.values)?;
            inst.get_real_output_derivatives(vr, order, values)
        })
    }
}
