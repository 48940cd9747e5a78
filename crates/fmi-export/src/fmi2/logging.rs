//! The FMI 2.0 logger of `fmi2CallbackFunctions` as a [`LogCallback`] of the shared
//! [`Logger`]. The logger is variadic; it is always called with a `"%s"` format and the
//! message as the single vararg, so no user text is ever interpreted as a format string.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2LoggerFn, fmi2Status};
use crate::logging::{LogCallback, Logger, c_string};
use crate::status::Status;
use std::ffi::{CStr, CString};

struct Fmi2Callback {
    callback: fmi2LoggerFn,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the environment pointer is the master's opaque cookie, handed back to its own
// logger; FMI allows calling an instance from any thread as long as calls are not
// concurrent, which is the master's obligation.
unsafe impl Send for Fmi2Callback {}

impl LogCallback for Fmi2Callback {
    fn write(&self, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the logger is the master's function; every pointer passed lives until
        // the call returns. The format is the constant "%s" and the single vararg is a
        // NUL-terminated string.
        unsafe {
            (self.callback)(
                self.env,
                self.instance_name.as_ptr(),
                fmi2Status::from(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// The logger of an FMI 2.0 instance: writes to the master's `callback` (nothing when it is
/// NULL) under `instance_name`, with the policy of [`Logger::new`].
pub fn logger(
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: &str,
    logging_on: bool,
    categories: &'static [&'static str],
) -> Logger {
    let fmi2 = callback.map(|callback| {
        Box::new(Fmi2Callback {
            callback,
            env,
            instance_name: c_string(instance_name),
        }) as Box<dyn LogCallback>
    });
    Logger::new(fmi2, logging_on, categories)
}
