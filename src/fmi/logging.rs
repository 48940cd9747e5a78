//! The master's logger, wrapped, with the FMU's log categories. FMI 2.0's variadic logger
//! is always called with a `"%s"` format and the message as the single vararg, so no user
//! text is ever interpreted as a format string; FMI 3.0's `fmi3LogMessageCallback` is a
//! [`LogCallback`] of `crate::fmi3`.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2LoggerFn, fmi2Status};
use super::variables::ModelInfo;
use std::ffi::{CStr, CString};

/// Log categories this layer writes to; each must be declared in `<LogCategories>`
/// (checked by a unit test).
pub const LOG_EVENTS: &str = "logEvents";
pub const LOG_WARNING: &str = "logStatusWarning";
pub const LOG_DISCARD: &str = "logStatusDiscard";
pub const LOG_ERROR: &str = "logStatusError";
pub const LOG_FATAL: &str = "logStatusFatal";
pub const LOG_CALLS: &str = "logCalls";

/// Every category this layer writes to: each FMU's modelDescription declares them.
pub const LAYER_CATEGORIES: [&str; 6] = [
    LOG_EVENTS,
    LOG_WARNING,
    LOG_DISCARD,
    LOG_ERROR,
    LOG_FATAL,
    LOG_CALLS,
];

/// The category a message of `status` goes to.
pub fn category_of(status: fmi2Status) -> &'static str {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => LOG_EVENTS,
        fmi2Status::fmi2Warning => LOG_WARNING,
        fmi2Status::fmi2Discard => LOG_DISCARD,
        fmi2Status::fmi2Error => LOG_ERROR,
        fmi2Status::fmi2Fatal => LOG_FATAL,
    }
}

/// Converts arbitrary text to a C string (interior NULs become U+FFFD).
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

/// Where an enabled message goes: the master's callback of one ABI.
pub trait LogCallback: Send {
    fn write(&self, status: fmi2Status, category: &CStr, message: &CStr);
}

/// The FMI 2.0 logger of `fmi2CallbackFunctions`.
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
    fn write(&self, status: fmi2Status, category: &CStr, message: &CStr) {
        // SAFETY: the logger is the master's function; every pointer passed lives until
        // the call returns. The format is the constant "%s" and the single vararg is a
        // NUL-terminated string.
        unsafe {
            (self.callback)(
                self.env,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

pub struct Logger {
    /// `None`: the master gave no logger (FMI 3.0 allows it); nothing is written.
    callback: Option<Box<dyn LogCallback>>,
    /// The FMU's `LogCategories` (`ModelInfo::log_categories`).
    categories: &'static [&'static str],
    /// One flag per entry of `categories`.
    enabled: Vec<bool>,
}

impl Logger {
    /// Status messages (warning, discard, error, fatal) are on from the start, so a failed
    /// call always explains itself (the Reference FMUs do the same for errors); events and
    /// calls follow `logging_on`. fmi2SetDebugLogging can switch any category.
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Self {
        let fmi2 = callback.map(|callback| {
            Box::new(Fmi2Callback {
                callback,
                env,
                instance_name: c_string(instance_name),
            }) as Box<dyn LogCallback>
        });
        Self::with_callback(fmi2, logging_on, categories)
    }

    /// A logger writing to `callback`, with the category policy of [`Logger::new`].
    pub fn with_callback(
        callback: Option<Box<dyn LogCallback>>,
        logging_on: bool,
        categories: &'static [&'static str],
    ) -> Self {
        let enabled = categories
            .iter()
            .map(|c| logging_on || [LOG_WARNING, LOG_DISCARD, LOG_ERROR, LOG_FATAL].contains(c))
            .collect();
        Self {
            callback,
            categories,
            enabled,
        }
    }

    pub fn is_enabled(&self, category: &str) -> bool {
        match self.categories.iter().position(|c| *c == category) {
            Some(i) => self.enabled[i],
            // An undeclared category cannot be switched off; it is never used (unit test).
            None => true,
        }
    }

    /// fmi2SetDebugLogging: `categories` empty = all. Unknown names: `Err(name)`, no change.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match self.categories.iter().position(|k| k == c) {
                Some(i) => idx.push(i),
                None => return Err((*c).to_owned()),
            }
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Logs `message` with `status` in the category of that status.
    pub fn log(&self, status: fmi2Status, message: &str) {
        self.log_in(status, category_of(status), message);
    }

    pub fn log_in(&self, status: fmi2Status, category: &str, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let Some(callback) = &self.callback else {
            return;
        };
        callback.write(status, &c_string(category), &c_string(message));
    }
}

/// The categories this layer writes to that `info` does not declare (none for a valid
/// FMU; each FMU's tests check its own modelDescription with it).
pub fn undeclared_categories(info: &ModelInfo) -> Vec<&'static str> {
    LAYER_CATEGORIES
        .into_iter()
        .filter(|c| !info.log_categories.contains(c))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn debug_logging_categories() {
        let mut l = Logger::new(
            None,
            std::ptr::null_mut(),
            "x",
            false,
            crate::fmi::tests::TEST_INFO.log_categories,
        );
        assert!(l.is_enabled(LOG_ERROR));
        assert!(!l.is_enabled(LOG_EVENTS));
        l.set_debug_logging(true, &[LOG_EVENTS]).unwrap();
        assert!(l.is_enabled(LOG_EVENTS) && !l.is_enabled(LOG_CALLS));
        assert_eq!(
            l.set_debug_logging(true, &[LOG_CALLS, "nope"]),
            Err("nope".into())
        );
        assert!(!l.is_enabled(LOG_CALLS), "no change on unknown category");
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.is_enabled(LOG_ERROR));
    }
}
