//! Every FMI 2.0 Co-Simulation function, generic over the model type: C arguments are
//! checked and turned into slices here, inside the panic boundary, and handed to
//! [`Instance`]. `exports.rs` instantiates these for the one exported model type; unit
//! tests instantiate them for test models.
//!
//! # Safety
//! Every function here has the contract of the FMI 2.0 C function of the same name:
//! pointers are NULL or valid for the lengths given, and an instance is not used by two
//! threads at once.
#![allow(
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    non_upper_case_globals
)]

use super::boundary::{
    self, c_str, guard, instance_call, new_instance, new_state, out, slice, slice_mut,
};
use super::error::{FmiError, FmiResult};
use super::instance::Instance;
use super::logging::Logger;
use super::model::FmuModel;
use super::state_machine::{Fmi2Fn, FmiFunction};
use super::types::*;
use super::uri::resource_path;

const OK: FmiResult = Ok(fmi2Status::fmi2OK);

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    guard(std::ptr::null_mut(), || {
        // SAFETY: NULL or the master's struct, valid during this call; copied.
        let Some(cbs) = (unsafe { functions.as_ref() }).copied() else {
            return std::ptr::null_mut();
        };
        if cbs.logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: NULL or a NUL-terminated string (FMI contract).
        let name = unsafe { c_str(instance_name, "instanceName") }.map(str::to_owned);
        let logger = Logger::new(
            cbs.logger,
            cbs.componentEnvironment,
            name.as_deref().unwrap_or("?"),
            logging_on != fmi2False,
            M::INFO.log_categories,
        );
        let refuse = |msg: &str| {
            logger.log(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        let name = match name {
            Ok(n) if !n.is_empty() => n,
            Ok(_) => return refuse("instanceName must not be empty"),
            Err(e) => return refuse(&e.message),
        };
        match fmu_type {
            fmi2CoSimulation => {}
            fmi2ModelExchange => {
                return refuse(
                    "fmuType fmi2ModelExchange is refused: this FMU implements Co-Simulation only \
                     (its modelDescription has no ModelExchange element)",
                );
            }
            other => return refuse(&format!("fmuType {other} is not an fmi2Type")),
        }
        // SAFETY: as for instanceName.
        match unsafe { c_str(fmu_guid, "fmuGUID") } {
            Ok(g) if g == M::INFO.guid => {}
            Ok(g) => {
                return refuse(&format!(
                    "fmuGUID {g:?} does not match this FMU's GUID {:?} \
                     (the modelDescription.xml and the binary are from different builds)",
                    M::INFO.guid
                ));
            }
            Err(e) => return refuse(&e.message),
        }
        let resources = if fmu_resource_location.is_null() {
            None
        } else {
            // SAFETY: non-null NUL-terminated string (FMI contract).
            match unsafe { c_str(fmu_resource_location, "fmuResourceLocation") } {
                Ok("") => None,
                Ok(loc) => match resource_path(loc) {
                    Ok(p) => Some(p),
                    Err(e) => {
                        logger.log(
                            fmi2Status::fmi2Warning,
                            &format!(
                                "fmi2Instantiate: fmuResourceLocation not usable ({e}); continuing without resources"
                            ),
                        );
                        None
                    }
                },
                Err(e) => {
                    logger.log(
                        fmi2Status::fmi2Warning,
                        &format!(
                            "fmi2Instantiate: {}; continuing without resources",
                            e.message
                        ),
                    );
                    None
                }
            }
        };
        new_instance(Instance::<M>::new(name, logger, resources))
    })
}

pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    // SAFETY: forwarded (FMI contract).
    guard((), || unsafe { boundary::free_instance::<M>(c) })
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe { set_debug_logging_as::<M, _>(Fmi2Fn::SetDebugLogging, c, logging_on, n, categories) }
}

/// [`set_debug_logging`] for the ABI function `f`.
pub unsafe fn set_debug_logging_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            let ptrs = slice(categories, n, "categories")?;
            let mut names = Vec::with_capacity(n);
            for (i, &p) in ptrs.iter().enumerate() {
                names.push(c_str(p, &format!("categories[{i}]"))?);
            }
            inst.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::SetupExperiment, |inst| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::EnterInitializationMode, |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe { instance_call::<M, _>(c, Fmi2Fn::Terminate, |i| i.terminate()) }
}

pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe { instance_call::<M, _>(c, Fmi2Fn::Reset, |i| i.reset()) }
}

macro_rules! getter {
    ($name:ident, $f:ident, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                instance_call::<M, _>(c, Fmi2Fn::$f, |inst| {
                    let vr = slice(vr, nvr, "vr")?;
                    let value = slice_mut(value, nvr, "value")?;
                    inst.$method(vr, value)
                })
            }
        }
    };
}
getter!(get_real, GetReal, get_real, fmi2Real);
getter!(get_integer, GetInteger, get_integer, fmi2Integer);
getter!(get_boolean, GetBoolean, get_boolean, fmi2Boolean);
getter!(get_string, GetString, get_string, fmi2String);

macro_rules! setter {
    ($name:ident, $f:ident, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            unsafe {
                instance_call::<M, _>(c, Fmi2Fn::$f, |inst| {
                    let vr = slice(vr, nvr, "vr")?;
                    let value = slice(value, nvr, "value")?;
                    inst.$method(vr, value)
                })
            }
        }
    };
}
setter!(set_real, SetReal, set_real, fmi2Real);
setter!(set_integer, SetInteger, set_integer, fmi2Integer);
setter!(set_boolean, SetBoolean, set_boolean, fmi2Boolean);

pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::SetString, |inst| {
            let vr = slice(vr, nvr, "vr")?;
            let ptrs = slice(value, nvr, "value")?;
            let mut strs = Vec::with_capacity(nvr);
            for (i, &p) in ptrs.iter().enumerate() {
                strs.push(c_str(p, &format!("value[{i}]"))?);
            }
            inst.set_string(vr, &strs)
        })
    }
}

pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { get_fmu_state_as::<M, _>(Fmi2Fn::GetFMUstate, c, state) }
}

/// [`get_fmu_state`] for the ABI function `f`.
pub unsafe fn get_fmu_state_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |inst| {
            let state = out(state, "FMUstate")?;
            let snapshot = inst.snapshot();
            if state.is_null() {
                *state = new_state(snapshot);
            } else {
                // The standard: a non-NULL *FMUstate was allocated before and is overwritten.
                *boundary::state(*state)? = snapshot;
            }
            OK
        })
    }
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { set_fmu_state_as::<M, _>(Fmi2Fn::SetFMUstate, c, state) }
}

/// [`set_fmu_state`] for the ABI function `f`.
pub unsafe fn set_fmu_state_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    unsafe { instance_call::<M, _>(c, f, |inst| inst.restore(boundary::state(state)?)) }
}

pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { free_fmu_state_as::<M, _>(Fmi2Fn::FreeFMUstate, c, state) }
}

/// [`free_fmu_state`] for the ABI function `f`.
pub unsafe fn free_fmu_state_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            // NULL-safe: a NULL pointer or a NULL state is a no-op.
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

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe { serialized_fmu_state_size_as::<M, _>(Fmi2Fn::SerializedFMUstateSize, c, state, size) }
}

/// [`serialized_fmu_state_size`] for the ABI function `f`.
pub unsafe fn serialized_fmu_state_size_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let snapshot = boundary::state(state)?;
            let size = out(size, "size")?;
            *size = snapshot.to_bytes().len();
            OK
        })
    }
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe { serialize_fmu_state_as::<M, _>(Fmi2Fn::SerializeFMUstate, c, state, buf, size) }
}

/// [`serialize_fmu_state`] for the ABI function `f`.
pub unsafe fn serialize_fmu_state_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let bytes = boundary::state(state)?.to_bytes();
            if size != bytes.len() {
                return Err(FmiError::error(format!(
                    "size = {size} but the serialized FMU state has {} bytes (SerializedFMUStateSize)",
                    bytes.len()
                )));
            }
            let dst = slice_mut(buf as *mut u8, size, "serializedState")?;
            dst.copy_from_slice(&bytes);
            OK
        })
    }
}

pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { de_serialize_fmu_state_as::<M, _>(Fmi2Fn::DeSerializeFMUstate, c, buf, size, state) }
}

/// [`de_serialize_fmu_state`] for the ABI function `f`.
pub unsafe fn de_serialize_fmu_state_as<M: FmuModel, F: FmiFunction>(
    f: F,
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, f, |_| {
            let bytes = slice(buf as *const u8, size, "serializedState")?;
            let state = out(state, "FMUstate")?;
            let snapshot = super::snapshot::Snapshot::from_bytes(bytes, M::INFO).map_err(|e| {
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

pub unsafe fn get_directional_derivative<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetDirectionalDerivative, |_| {
            Err(FmiError::error(
                "not provided by this FMU (providesDirectionalDerivative=\"false\")",
            ))
        })
    }
}

pub unsafe fn set_real_input_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::SetRealInputDerivatives, |inst| {
            let vr = slice(vr, nvr, "vr")?;
            let order = slice(order, nvr, "order")?;
            let value = slice(value, nvr, "value")?;
            inst.set_real_input_derivatives(vr, order, value)
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetRealOutputDerivatives, |inst| {
            let vr = slice(vr, nvr, "vr")?;
            let order = slice(order, nvr, "order")?;
            let value = slice_mut(value, nvr, "value")?;
            inst.get_real_output_derivatives(vr, order, value)
        })
    }
}

pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::DoStep, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::CancelStep, |_| {
            Err(FmiError::error(
                "this FMU computes steps synchronously (canRunAsynchronuously=\"false\"): nothing to cancel",
            ))
        })
    }
}

fn not_available(kind: fmi2StatusKind, what: &str) -> FmiError {
    let name = match kind {
        fmi2DoStepStatus => "fmi2DoStepStatus",
        fmi2PendingStatus => "fmi2PendingStatus",
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        fmi2Terminated => "fmi2Terminated",
        _ => return FmiError::error(format!("{kind} is not an fmi2StatusKind")),
    };
    FmiError::discard(format!(
        "status {name} is not available as {what}{}",
        match kind {
            fmi2DoStepStatus | fmi2PendingStatus => {
                " (only after fmi2DoStep returned fmi2Pending, which this synchronous FMU never does)"
            }
            fmi2Terminated => " (only after fmi2DoStep returned fmi2Discard)",
            _ => "",
        }
    ))
}

pub unsafe fn get_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetStatus, |_| {
            out(value, "value")?;
            Err(not_available(kind, "an fmi2Status"))
        })
    }
}

pub unsafe fn get_real_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetRealStatus, |inst| {
            let value = out(value, "value")?;
            if kind == fmi2LastSuccessfulTime {
                *value = inst.last_successful_time();
                return OK;
            }
            Err(not_available(kind, "a Real"))
        })
    }
}

pub unsafe fn get_integer_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetIntegerStatus, |_| {
            out(value, "value")?;
            Err(not_available(kind, "an Integer"))
        })
    }
}

pub unsafe fn get_boolean_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetBooleanStatus, |inst| {
            let value = out(value, "value")?;
            if kind == fmi2Terminated && inst.last_step_failed() {
                // The failed step was rolled back: the master may restore a state and retry.
                *value = fmi2False;
                return OK;
            }
            Err(not_available(kind, "a Boolean"))
        })
    }
}

pub unsafe fn get_string_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        instance_call::<M, _>(c, Fmi2Fn::GetStringStatus, |_| {
            out(value, "value")?;
            Err(not_available(kind, "a String"))
        })
    }
}
