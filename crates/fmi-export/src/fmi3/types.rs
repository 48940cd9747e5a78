//! FMI 3.0 C types (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h` of FMI 3.0.2), as Rust
//! declares them. `fmi3Boolean` is C `bool`: it crosses the ABI as `u8` (never read as a
//! Rust `bool`, which any byte other than 0 and 1 would make undefined behaviour).
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use crate::status::Status;
use std::ffi::{c_char, c_void};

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
/// C `bool`, as a byte: 0 false, anything else true on input; 0 or 1 on output.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C `bool` (`fmi3ClockActive` = true), as a byte.
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status` (3.0 has no Pending).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<Status> for fmi3Status {
    fn from(s: Status) -> Self {
        match s {
            Status::Ok => fmi3Status::fmi3OK,
            Status::Warning => fmi3Status::fmi3Warning,
            Status::Discard => fmi3Status::fmi3Discard,
            Status::Error => fmi3Status::fmi3Error,
            Status::Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

/// `fmi3DependencyKind` as an integer (written only by functions this FMU refuses).
pub type fmi3DependencyKind = i32;
/// `fmi3IntervalQualifier` as an integer (clocks only: this FMU has none).
pub type fmi3IntervalQualifier = i32;

/// `fmi3LogMessageCallback`: not variadic, unlike FMI 2.0's logger.
pub type fmi3LogMessageFn =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
pub type fmi3LogMessageCallback = Option<fmi3LogMessageFn>;
/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
/// `fmi3ClockUpdateCallback` (Scheduled Execution, refused).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled Execution).
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

/// `fmi3Version` returned by fmi3GetVersion.
pub const VERSION: &std::ffi::CStr = c"3.0";
