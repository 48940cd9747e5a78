//! The master's logger, wrapped, with the FMU's log categories: the [`Logger`] both ABIs
//! share writes to a [`LogCallback`], the master's callback of one ABI (FMI 2.0's variadic
//! logger in `fmi2::logging`, FMI 3.0's `fmi3LogMessageCallback` in `fmi3::logging`).

use crate::status::Status;
use crate::variables::ModelInfo;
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
pub fn category_of(status: Status) -> &'static str {
    match status {
        Status::Ok => LOG_EVENTS,
        Status::Warning => LOG_WARNING,
        Status::Discard => LOG_DISCARD,
        Status::Error => LOG_ERROR,
        Status::Fatal => LOG_FATAL,
    }
}

/// Converts arbitrary text to a C string (interior NULs become U+FFFD).
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

/// Where an enabled message goes: the master's callback of one ABI.
pub trait LogCallback: Send {
    fn write(&self, status: Status, category: &CStr, message: &CStr);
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
    /// A logger writing to `callback` (`None`: nothing is written). Status messages
    /// (warning, discard, error, fatal) are on from the start, so a failed call always
    /// explains itself (the Reference FMUs do the same for errors); events and calls follow
    /// `logging_on`. SetDebugLogging can switch any category.
    pub fn new(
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

    /// SetDebugLogging: `categories` empty = all. Unknown names: `Err(name)`, no change.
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
    pub fn log(&self, status: Status, message: &str) {
        self.log_in(status, category_of(status), message);
    }

    pub fn log_in(&self, status: Status, category: &str, message: &str) {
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
