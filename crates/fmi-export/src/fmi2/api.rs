//! Every FMI 2.0 Co-Simulation function, generic over the model type: what FMI 3.0 shares
//! is `crate::calls`, given the 2.0 table ([`Fmi2Fn`]) and argument names; what is 2.0's
//! alone (the callback struct, `fmuType`, the resource URI, the experiment set-up, the
//! status queries) is here. `exports.rs` instantiates these for the one exported model
//! type; unit tests instantiate them for test models.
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

use super::logging::logger;
use super::state_machine::Fmi2Fn;
use super::types::*;
use crate::boundary::{c_str, guard, instance_call, out, slice};
use crate::calls::{self, ArrayArgs, Instantiation};
use crate::error::{FmiError, FmiResult};
use crate::model::FmuModel;
use crate::status::Status;
use crate::uri::resource_path;

const OK: FmiResult = Ok(Status::Ok);

/// The argument names of the 2.0 getters and setters.
const ARGS: ArrayArgs = ArrayArgs {
    vr: "vr",
    values: "value",
    orders: "order",
};

/// An instance call with the 2.0 table, its status as `fmi2Status`.
unsafe fn call<M: FmuModel>(
    c: fmi2Component,
    f: Fmi2Fn,
    body: impl FnOnce(&mut crate::instance::Instance<M>) -> FmiResult,
) -> fmi2Status {
    // SAFETY: forwarded (FMI contract).
    unsafe { instance_call::<M, _>(c, f, body) }.into()
}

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
        let logger = logger(
            cbs.logger,
            cbs.componentEnvironment,
            name.as_deref().unwrap_or("?"),
            logging_on != fmi2False,
            M::INFO.log_categories,
        );
        let name = match name {
            Ok(n) if !n.is_empty() => Ok(n),
            Ok(_) => Err("instanceName must not be empty".to_owned()),
            Err(e) => Err(e.message),
        };
        let refused = match fmu_type {
            fmi2CoSimulation => None,
            fmi2ModelExchange => Some(
                "fmuType fmi2ModelExchange is refused: this FMU implements Co-Simulation only \
                 (its modelDescription has no ModelExchange element)"
                    .to_owned(),
            ),
            other => Some(format!("fmuType {other} is not an fmi2Type")),
        };
        let resources = |logger: &crate::logging::Logger| {
            if fmu_resource_location.is_null() {
                return None;
            }
            let warn = |why: String| {
                logger.log(
                    Status::Warning,
                    &format!("fmi2Instantiate: {why}; continuing without resources"),
                );
                None
            };
            // SAFETY: non-null NUL-terminated string (FMI contract).
            match unsafe { c_str(fmu_resource_location, "fmuResourceLocation") } {
                Ok("") => None,
                Ok(loc) => match resource_path(loc) {
                    Ok(p) => Some(p),
                    Err(e) => warn(format!("fmuResourceLocation not usable ({e})")),
                },
                Err(e) => warn(e.message),
            }
        };
        // SAFETY: `fmu_guid` is NULL or a NUL-terminated string (FMI contract).
        unsafe {
            calls::instantiate::<M, _>(Instantiation {
                function: "fmi2Instantiate",
                logger,
                name,
                refused,
                token_arg: "fmuGUID",
                token: fmu_guid,
                resources,
            })
        }
    })
}

pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    // SAFETY: forwarded (FMI contract).
    unsafe { calls::free_instance::<M, _>(Fmi2Fn::FreeInstance, c) }
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        calls::set_debug_logging::<M, _>(
            Fmi2Fn::SetDebugLogging,
            c,
            logging_on != fmi2False,
            n,
            categories,
        )
    }
    .into()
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
        call::<M>(c, Fmi2Fn::SetupExperiment, |inst| {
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
        call::<M>(c, Fmi2Fn::EnterInitializationMode, |i| {
            i.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Fmi2Fn::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe { call::<M>(c, Fmi2Fn::Terminate, |i| i.terminate()) }
}

pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe { call::<M>(c, Fmi2Fn::Reset, |i| i.reset()) }
}

/// fmi2Get{Real, Integer, Boolean, String}: the shared getter with the instance's method.
macro_rules! getter {
    ($name:ident, $f:ident, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe {
                calls::get::<M, _, $t>(Fmi2Fn::$f, c, ARGS, vr, nvr, value, Ok(()), |i, vr, v| {
                    i.$method(vr, v)
                })
            }
            .into()
        }
    };
}
getter!(get_real, GetReal, get_real, fmi2Real);
getter!(get_integer, GetInteger, get_integer, fmi2Integer);
getter!(get_boolean, GetBoolean, get_boolean, fmi2Boolean);
getter!(get_string, GetString, get_string, fmi2String);

/// fmi2Set{Real, Integer, Boolean}: the shared setter with the instance's method.
macro_rules! setter {
    ($name:ident, $f:ident, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            unsafe {
                calls::set::<M, _, $t>(Fmi2Fn::$f, c, ARGS, vr, nvr, value, Ok(()), |i, vr, v| {
                    i.$method(vr, v)
                })
            }
            .into()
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
    unsafe { calls::set_string::<M, _>(Fmi2Fn::SetString, c, ARGS, vr, nvr, value, Ok(())) }.into()
}

pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { calls::get_fmu_state::<M, _>(Fmi2Fn::GetFMUstate, c, state) }.into()
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { calls::set_fmu_state::<M, _>(Fmi2Fn::SetFMUstate, c, state) }.into()
}

pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { calls::free_fmu_state::<M, _>(Fmi2Fn::FreeFMUstate, c, state) }.into()
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        calls::serialized_fmu_state_size::<M, _>(Fmi2Fn::SerializedFMUstateSize, c, state, size)
    }
    .into()
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        calls::serialize_fmu_state::<M, _>(Fmi2Fn::SerializeFMUstate, c, state, buf.cast(), size)
    }
    .into()
}

pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        calls::deserialize_fmu_state::<M, _>(
            Fmi2Fn::DeSerializeFMUstate,
            c,
            buf.cast(),
            size,
            state,
        )
    }
    .into()
}

pub unsafe fn get_directional_derivative<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Fmi2Fn::GetDirectionalDerivative, |_| {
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
        call::<M>(c, Fmi2Fn::SetRealInputDerivatives, |inst| {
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
        calls::get_output_derivatives::<M, _>(
            Fmi2Fn::GetRealOutputDerivatives,
            c,
            ARGS,
            vr,
            nvr,
            order,
            value,
            Ok(()),
        )
    }
    .into()
}

pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        call::<M>(c, Fmi2Fn::DoStep, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    unsafe {
        call::<M>(c, Fmi2Fn::CancelStep, |_| {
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
        call::<M>(c, Fmi2Fn::GetStatus, |_| {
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
        call::<M>(c, Fmi2Fn::GetRealStatus, |inst| {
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
        call::<M>(c, Fmi2Fn::GetIntegerStatus, |_| {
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
        call::<M>(c, Fmi2Fn::GetBooleanStatus, |inst| {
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
        call::<M>(c, Fmi2Fn::GetStringStatus, |_| {
            out(value, "value")?;
            Err(not_available(kind, "a String"))
        })
    }
}
