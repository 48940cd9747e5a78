//! The FMI 3.0 `fmi3LogMessageCallback` as a [`LogCallback`] of the shared logger: the same
//! categories and the same policy as FMI 2.0 (status messages on from the start, as the
//! Reference FMUs do, so a failed call always explains itself; events and calls follow
//! `loggingOn`).

use super::types::{fmi3InstanceEnvironment, fmi3LogMessageFn, fmi3Status};
use crate::logging::LogCallback;
use crate::status::Status;
use std::ffi::CStr;

pub struct Fmi3Callback {
    pub callback: fmi3LogMessageFn,
    pub env: fmi3InstanceEnvironment,
}

// SAFETY: the environment pointer is the importer's opaque cookie, handed back to its own
// callback; calls on one instance are never concurrent (the importer's FMI obligation).
unsafe impl Send for Fmi3Callback {}

impl LogCallback for Fmi3Callback {
    fn write(&self, status: Status, category: &CStr, message: &CStr) {
        // SAFETY: the importer's function, with pointers that live until it returns.
        unsafe {
            (self.callback)(
                self.env,
                fmi3Status::from(status),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
