//! dlopen/dlsym helpers shared by the C-ABI tests of every FMU built on the FMI layer:
//! this package's tests/fmi_abi.rs (rotor) and fmu_scripts/dc_motor/tests/fmi_abi.rs
//! (motor), which include it with `#[path]`, and the FMI 3.0 loader `tests/support3`
//! (with `#[macro_use]`, for [`fmu_api!`]). Not a test target itself (a subdirectory).
#![allow(dead_code, non_snake_case, clippy::type_complexity)]

use helical_gear_rotor::fmi::types::*;
use std::ffi::{CString, c_void};
use std::sync::{Arc, OnceLock};

pub type C = fmi2Component;
pub type Vr = *const fmi2ValueReference;

/// `fmu_api!(Table { symbol: fn type, … })`: the struct `Table` of the library's C
/// functions, each resolved by name at load and checked present (`Table::load(handle)`),
/// and `Table::COUNT`, the number of symbols.
macro_rules! fmu_api {
    ($api:ident { $($name:ident : $ty:ty),* $(,)? }) => {
        pub struct $api { $(pub $name: $ty,)* }
        impl $api {
            /// Every symbol, resolved from `lib` (a dlopen handle).
            ///
            /// # Safety
            /// `lib` exports these symbols with exactly these C signatures.
            unsafe fn load(lib: *mut c_void) -> $api {
                unsafe {
                    $api { $($name: {
                        let sym = CString::new(stringify!($name)).unwrap();
                        let p = libc::dlsym(lib, sym.as_ptr());
                        assert!(!p.is_null(), "symbol {} missing", stringify!($name));
                        std::mem::transmute::<*mut c_void, $ty>(p)
                    },)* }
                }
            }
            /// How many symbols the table resolves.
            pub const COUNT: usize = [$(stringify!($name)),*].len();
        }
    };
}

fmu_api!(Api {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> fmi2String,
    fmi2GetVersion: unsafe extern "C" fn() -> fmi2String,
    fmi2SetDebugLogging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
    fmi2FreeInstance: unsafe extern "C" fn(C),
    fmi2SetupExperiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2Terminate: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2Reset: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2GetReal: unsafe extern "C" fn(C, Vr, usize, *mut f64) -> fmi2Status,
    fmi2GetInteger: unsafe extern "C" fn(C, Vr, usize, *mut i32) -> fmi2Status,
    fmi2GetBoolean: unsafe extern "C" fn(C, Vr, usize, *mut i32) -> fmi2Status,
    fmi2GetString: unsafe extern "C" fn(C, Vr, usize, *mut fmi2String) -> fmi2Status,
    fmi2SetReal: unsafe extern "C" fn(C, Vr, usize, *const f64) -> fmi2Status,
    fmi2SetInteger: unsafe extern "C" fn(C, Vr, usize, *const i32) -> fmi2Status,
    fmi2SetBoolean: unsafe extern "C" fn(C, Vr, usize, *const i32) -> fmi2Status,
    fmi2SetString: unsafe extern "C" fn(C, Vr, usize, *const fmi2String) -> fmi2Status,
    fmi2GetFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SetFMUstate: unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> fmi2Status,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const i32, *const f64) -> fmi2Status,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const i32, *mut f64) -> fmi2Status,
    fmi2DoStep: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> fmi2Status,
    fmi2CancelStep: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2GetStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    fmi2GetRealStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> fmi2Status,
    fmi2GetIntegerStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> fmi2Status,
    fmi2GetBooleanStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> fmi2Status,
    fmi2GetStringStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
});

pub use fmi2Status::*;

pub fn library_path(file: &str) -> std::path::PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    // `cargo test` rebuilds the cdylib in deps/ (next to this binary) but only `cargo build`
    // copies it up to target/<profile>/: deps/ first, so the tested library is never stale.
    for dir in [deps, deps.parent().unwrap()] {
        let p = dir.join(file);
        if p.exists() {
            return p;
        }
    }
    panic!(
        "{file} not found next to {}; `cargo test` builds it (crate-type cdylib)",
        exe.display()
    );
}

/// The dlopen handle of the FMU library `file` next to the test binary.
pub fn open_library(file: &str) -> *mut c_void {
    let path = CString::new(library_path(file).to_str().unwrap()).unwrap();
    let lib = unsafe { libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    assert!(!lib.is_null(), "dlopen failed");
    lib
}

/// The test binary's one FMU library `file` (e.g. `libhelical_gear_rotor.so`), loaded once.
pub fn load_api(file: &str) -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| unsafe { Api::load(open_library(file)) })
}

pub use helical_gear_rotor::fmi::master::LogSink as Sink;

/// Callbacks that log into `sink`.
pub fn callbacks(sink: &Arc<Sink>) -> fmi2CallbackFunctions {
    helical_gear_rotor::fmi::master::callbacks(Some(sink))
}
