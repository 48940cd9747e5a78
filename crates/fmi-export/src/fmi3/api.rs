//! Every FMI 3.0 Co-Simulation function, generic over the model type: C arguments are
//! what FMI 2.0 shares is `crate::calls`, given the 3.0 table ([`Fmi3Fn`]) and argument
//! names: the same [`Instance`] serves both ABIs (one parameter handling, one state
//! codec). `exports.rs` instantiates these for the one exported model type.
//!
//! What differs from FMI 2.0 lives here: fmi3EnterInitializationMode carries the
//! experiment (fmi2SetupExperiment); getters and setters take `nValues` (every variable of
//! these FMUs is a scalar, so it must equal `nValueReferences`); Boolean is a byte; types
//! the FMUs do not use (Float32, the 8/16/64-bit and unsigned integers, Binary, Clock)
//! accept empty requests and name the variable's real type otherwise; fmi3DoStep reports
//! through output arguments; the functions of modes these FMUs do not have refuse.
//!
//! # Safety
//! Every function here has the contract of the FMI 3.0 C function of the same name:
//! pointers are NULL or valid for the lengths given, and an instance is not used by two
//! threads at once.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::logging::Fmi3Callback;
use super::state_machine::Fmi3Fn;
use super::types::*;
use crate::boundary::{c_str, guard, instance_call, out, slice};
use crate::calls::{self, ArrayArgs, Instantiation};
use crate::error::{FmiError, FmiResult};
use crate::instance::Instance;
use crate::logging::{LogCallback, Logger};
use crate::model::FmuModel;
use crate::status::Status;
use std::path::PathBuf;

const OK: FmiResult = Ok(Status::Ok);

/// The argument names of the 3.0 getters and setters.
const ARGS: ArrayArgs = ArrayArgs {
    vr: "valueReferences",
    values: "values",
    orders: "orders",
};

pub fn get_version() -> fmi3String {
    VERSION.as_ptr()
}

fn logger<M: FmuModel>(
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    logging_on: fmi3Boolean,
) -> Logger {
    let fmi3 = log_message
        .map(|callback| Box::new(Fmi3Callback { callback, env }) as Box<dyn LogCallback>);
    Logger::new(fmi3, logging_on != fmi3False, M::INFO.log_categories)
}

pub unsafe fn instantiate_co_simulation<M: FmuModel>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        let logger = logger::<M>(instance_environment, log_message, logging_on);
        // SAFETY: NULL or a NUL-terminated string (FMI contract).
        let name = match unsafe { c_str(instance_name, "instanceName") } {
            Ok(n) if !n.trim().is_empty() => Ok(n.to_owned()),
            Ok(_) => Err("instanceName must have a character that is not white space".to_owned()),
            Err(e) => Err(e.message),
        };
        let refused = if event_mode_used != fmi3False {
            Some(
                "eventModeUsed = true is refused: this FMU has no Event Mode (hasEventMode=\"false\")"
                    .to_owned(),
            )
        } else if n_required_intermediate_variables != 0 {
            Some(format!(
                "nRequiredIntermediateVariables = {n_required_intermediate_variables}: no variable \
                 of this FMU has intermediateUpdate=\"true\" (providesIntermediateUpdate=\"false\")"
            ))
        } else {
            None
        };
        let resources = |logger: &Logger| {
            if resource_path.is_null() {
                return None;
            }
            let warn = |why: String| {
                logger.log(
                    Status::Warning,
                    &format!("fmi3InstantiateCoSimulation: {why}; continuing without resources"),
                );
                None
            };
            // SAFETY: non-null NUL-terminated string (FMI contract).
            match unsafe { c_str(resource_path, "resourcePath") } {
                Ok("") => None,
                Ok(p) if PathBuf::from(p).is_dir() => Some(PathBuf::from(p)),
                Ok(p) => warn(format!("resourcePath {p:?} is not a directory")),
                Err(e) => warn(e.message),
            }
        };
        // SAFETY: `instantiation_token` is NULL or a NUL-terminated string (FMI contract).
        unsafe {
            calls::instantiate::<M, _>(Instantiation {
                function: "fmi3InstantiateCoSimulation",
                logger,
                name,
                refused,
                token_arg: "instantiationToken",
                token: instantiation_token,
                resources,
            })
        }
    })
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: refused (NULL),
/// with the reason through `log_message`.
pub fn instantiate_refused<M: FmuModel>(
    function: &str,
    interface: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        logger::<M>(instance_environment, log_message, fmi3False).log(
            Status::Error,
            &format!(
                "{function}: this FMU implements Co-Simulation only (its modelDescription has \
                 no {interface} element)"
            ),
        );
        std::ptr::null_mut()
    })
}

pub unsafe fn free_instance<M: FmuModel>(c: fmi3Instance) {
    // SAFETY: forwarded (FMI contract).
    unsafe { calls::free_instance::<M, _>(Fmi3Fn::FreeInstance, c) }
}

unsafe fn call<M: FmuModel>(
    c: fmi3Instance,
    f: Fmi3Fn,
    body: impl FnOnce(&mut Instance<M>) -> FmiResult,
) -> fmi3Status {
    // SAFETY: forwarded (FMI contract).
    unsafe { instance_call::<M, _>(c, f, body) }.into()
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        calls::set_debug_logging::<M, _>(
            Fmi3Fn::SetDebugLogging,
            c,
            logging_on != fmi3False,
            n,
            categories,
        )
    }
    .into()
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::EnterInitializationMode, |inst| {
            inst.setup_experiment(
                (tolerance_defined != fmi3False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi3False).then_some(stop_time),
            )?;
            inst.enter_initialization_mode()
        })
    }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::ExitInitializationMode, |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn terminate<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe { call::<M>(c, Fmi3Fn::Terminate, |i| i.terminate()) }
}

pub unsafe fn reset<M: FmuModel>(c: fmi3Instance) -> fmi3Status {
    unsafe { call::<M>(c, Fmi3Fn::Reset, |i| i.reset()) }
}

/// Every variable is a scalar: one value per value reference.
fn check_n_values(n_value_references: usize, n_values: usize) -> Result<(), FmiError> {
    if n_values != n_value_references {
        return Err(FmiError::error(format!(
            "nValues = {n_values} but nValueReferences = {n_value_references} \
             (every variable of this FMU is a scalar)"
        )));
    }
    Ok(())
}

/// A get or set of a type no variable has: empty requests succeed; otherwise the first
/// value reference is named with its real type (or as unknown).
fn absent_type<M: FmuModel>(vrs: &[u32], ty: &str) -> FmiResult {
    let Some(&vr) = vrs.first() else { return OK };
    Err(FmiError::error(match M::INFO.variable(vr) {
        Some(v) => format!(
            "{} (vr {vr}) is {}, not {ty} (this FMU has no {ty} variables)",
            v.name,
            v.ty.fmi3_name()
        ),
        None => format!("value reference {vr} does not exist in this FMU"),
    }))
}

/// fmi3Get{Float64, Int32, String}: the shared getter with the instance's method.
macro_rules! getter {
    ($name:ident, $c:literal, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            let check = check_n_values(nvr, n_values);
            unsafe {
                calls::get::<M, _, $t>(
                    Fmi3Fn::Get($c),
                    c,
                    ARGS,
                    vr,
                    nvr,
                    values,
                    check,
                    |i, vr, v| i.$method(vr, v),
                )
            }
            .into()
        }
    };
}
getter!(get_float64, "fmi3GetFloat64", get_real, fmi3Float64);
getter!(get_int32, "fmi3GetInt32", get_integer, fmi3Int32);
getter!(get_string, "fmi3GetString", get_string, fmi3String);

/// fmi3GetBoolean: C `bool` bytes from the layer's 0/1 integers.
pub unsafe fn get_boolean<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let check = check_n_values(nvr, n_values);
    let get = |inst: &mut Instance<M>, vr: &[u32], values: &mut [fmi3Boolean]| {
        let mut ints = vec![0; vr.len()];
        let status = inst.get_boolean(vr, &mut ints)?;
        for (o, &b) in values.iter_mut().zip(&ints) {
            *o = if b != 0 { fmi3True } else { fmi3False };
        }
        Ok(status)
    };
    unsafe {
        calls::get::<M, _, fmi3Boolean>(
            Fmi3Fn::Get("fmi3GetBoolean"),
            c,
            ARGS,
            vr,
            nvr,
            values,
            check,
            get,
        )
    }
    .into()
}

/// fmi3Get{Float32, Int8, …, UInt64, Binary}: no variable has these types.
pub unsafe fn get_absent<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::Get(function), |_| {
            check_n_values(nvr, n_values)?;
            absent_type::<M>(slice(vr, nvr, "valueReferences")?, ty)
        })
    }
}

/// fmi3Set{Float64, Int32}: the shared setter with the instance's method.
macro_rules! setter {
    ($name:ident, $c:literal, $method:ident, $t:ty) => {
        pub unsafe fn $name<M: FmuModel>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            let check = check_n_values(nvr, n_values);
            unsafe {
                calls::set::<M, _, $t>(
                    Fmi3Fn::Set($c),
                    c,
                    ARGS,
                    vr,
                    nvr,
                    values,
                    check,
                    |i, vr, v| i.$method(vr, v),
                )
            }
            .into()
        }
    };
}
setter!(set_float64, "fmi3SetFloat64", set_real, fmi3Float64);
setter!(set_int32, "fmi3SetInt32", set_integer, fmi3Int32);

/// fmi3SetBoolean: C `bool` bytes (anything but 0 is true) as the layer's 0/1 integers.
pub unsafe fn set_boolean<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let check = check_n_values(nvr, n_values);
    let set = |inst: &mut Instance<M>, vr: &[u32], values: &[fmi3Boolean]| {
        let ints: Vec<i32> = values.iter().map(|&b| i32::from(b != fmi3False)).collect();
        inst.set_boolean(vr, &ints)
    };
    unsafe {
        calls::set::<M, _, fmi3Boolean>(
            Fmi3Fn::Set("fmi3SetBoolean"),
            c,
            ARGS,
            vr,
            nvr,
            values,
            check,
            set,
        )
    }
    .into()
}

pub unsafe fn set_string<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    let check = check_n_values(nvr, n_values);
    unsafe {
        calls::set_string::<M, _>(
            Fmi3Fn::Set("fmi3SetString"),
            c,
            ARGS,
            vr,
            nvr,
            values,
            check,
        )
    }
    .into()
}

/// fmi3Set{Float32, Int8, …, UInt64, Binary}: no variable has these types.
pub unsafe fn set_absent<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::Set(function), |_| {
            check_n_values(nvr, n_values)?;
            absent_type::<M>(slice(vr, nvr, "valueReferences")?, ty)
        })
    }
}

pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { calls::get_fmu_state::<M, _>(Fmi3Fn::GetFMUState, c, state) }.into()
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe { calls::set_fmu_state::<M, _>(Fmi3Fn::SetFMUState, c, state) }.into()
}

pub unsafe fn free_fmu_state<M: FmuModel>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { calls::free_fmu_state::<M, _>(Fmi3Fn::FreeFMUState, c, state) }.into()
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    unsafe {
        calls::serialized_fmu_state_size::<M, _>(Fmi3Fn::SerializedFMUStateSize, c, state, size)
    }
    .into()
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    state: fmi3FMUState,
    buf: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe { calls::serialize_fmu_state::<M, _>(Fmi3Fn::SerializeFMUState, c, state, buf, size) }
        .into()
}

pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi3Instance,
    buf: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        calls::deserialize_fmu_state::<M, _>(Fmi3Fn::DeserializeFMUState, c, buf, size, state)
    }
    .into()
}

pub unsafe fn get_output_derivatives<M: FmuModel>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    let check = check_n_values(nvr, n_values);
    unsafe {
        calls::get_output_derivatives::<M, _>(
            Fmi3Fn::GetOutputDerivatives,
            c,
            ARGS,
            vr,
            nvr,
            orders,
            values,
            check,
        )
    }
    .into()
}

/// fmi3DoStep: the step of FMI 2.0 (inputs held over the step: FMI 3.0 has no input
/// derivatives outside intermediate update), with the output arguments: never an event,
/// a request to terminate or an early return; `lastSuccessfulTime` the end of the step,
/// or its start after a discarded (rolled back) step.
pub unsafe fn do_step<M: FmuModel>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::DoStep, |inst| {
            let event = out(event_handling_needed, "eventHandlingNeeded")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let early = out(early_return, "earlyReturn")?;
            let last = out(last_successful_time, "lastSuccessfulTime")?;
            let result = inst.do_step(current_communication_point, communication_step_size);
            *event = fmi3False;
            *terminate = fmi3False;
            *early = fmi3False;
            *last = inst.last_successful_time();
            result
        })
    }
}

/// A function of a mode or capability this FMU does not have: fmi3Error with `why`.
pub unsafe fn unsupported<M: FmuModel>(
    c: fmi3Instance,
    function: &'static str,
    why: &'static str,
) -> fmi3Status {
    unsafe {
        call::<M>(c, Fmi3Fn::Unsupported(function), |_| {
            Err(FmiError::error(why))
        })
    }
}

/// Why each kind of unsupported function refuses.
pub const NO_EVENT_MODE: &str = "this FMU has no Event Mode (hasEventMode=\"false\"; eventModeUsed is refused at instantiation)";
pub const NO_CONFIGURATION: &str =
    "this FMU has no structural parameters, so there is no Configuration Mode";
pub const NO_CLOCKS: &str = "this FMU has no Clock variables";
pub const NO_DIRECTIONAL: &str =
    "not provided by this FMU (providesDirectionalDerivatives=\"false\")";
pub const NO_ADJOINT: &str = "not provided by this FMU (providesAdjointDerivatives=\"false\")";
pub const NO_DEPENDENCIES: &str = "not provided by this FMU (providesPerElementDependencies=\"false\"): \
     the dependencies are those of the modelDescription's ModelStructure";
pub const MODEL_EXCHANGE_ONLY: &str =
    "a Model Exchange function: this FMU implements Co-Simulation only";
pub const SCHEDULED_EXECUTION_ONLY: &str =
    "a Scheduled Execution function: this FMU implements Co-Simulation only";
